#include "response/moonpool/moonpool_io.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include <fmt/format.h>

#include "core/csv.hpp"
#include "core/error.hpp"
#include "hydro/hull_extent.hpp"

namespace workability::response::moonpool {

Moonpool read_moonpool_table(const TomlTable& t, std::optional<double> default_keel_draught_m) {
  t.check_keys({"shape", "diameter_m", "length_m", "breadth_m", "station", "offset_m", "keel_draught_m", "kappa",
                "added_mass_kg", "quadratic_loss_coefficient", "linear_damping_ratio"});
  Moonpool m;
  const std::string shape = t.string("shape");
  const auto parsed = parse_moonpool_shape(shape);
  if (!parsed)
    throw InputError(t.file(), "field " + t.field("shape"),
                     "unknown shape '" + shape + "' (expected one of: circular, rectangular)");
  m.shape = *parsed;
  if (m.shape == MoonpoolShape::circular) {
    m.diameter_m = t.number("diameter_m");
    for (const char* key : {"length_m", "breadth_m"})
      if (t.contains(key))
        throw InputError(t.file(), "field " + t.field(key), "not used by a circular moonpool (give diameter_m only)");
  } else {
    m.length_m = t.number("length_m");
    m.breadth_m = t.number("breadth_m");
    if (t.contains("diameter_m"))
      throw InputError(t.file(), "field " + t.field("diameter_m"),
                       "not used by a rectangular moonpool (give length_m and breadth_m)");
  }
  m.station = t.number("station");
  m.offset_m = t.optional_number("offset_m").value_or(0.0);
  if (const auto draught = t.optional_number("keel_draught_m")) {
    m.keel_draught_m = *draught;
  } else if (default_keel_draught_m) {
    m.keel_draught_m = *default_keel_draught_m;
  } else {
    throw InputError(t.file(), "field " + t.field("keel_draught_m"), "missing (a number is required)");
  }
  m.kappa = t.optional_number("kappa").value_or(m.kappa);
  m.added_mass_kg = t.optional_number("added_mass_kg");
  m.quadratic_loss_coefficient = t.optional_number("quadratic_loss_coefficient").value_or(m.quadratic_loss_coefficient);
  m.linear_damping_ratio = t.optional_number("linear_damping_ratio").value_or(m.linear_damping_ratio);

  const auto problems = validate(m);
  if (!problems.empty()) {
    // validate() says "<field> = ...": name the same field as the file spells it.
    const std::string& message = problems.front();
    throw InputError(t.file(), "field " + t.field(message.substr(0, message.find(' '))), message);
  }
  return m;
}

std::optional<Moonpool> read_moonpool(const hydro::VesselModel& vessel) {
  if (!vessel.manifest) return std::nullopt;
  const auto table = vessel.manifest->optional_table("moonpool");
  if (!table) return std::nullopt;
  Moonpool m = read_moonpool_table(*table, vessel.draught_m);
  const std::string& file = table->file();
  auto field = [&](const char* key) { return "field " + table->field(key); };
  const bool circular = m.shape == MoonpoolShape::circular;
  const double half_length = 0.5 * (circular ? m.diameter_m : m.length_m);
  const double half_breadth = 0.5 * (circular ? m.diameter_m : m.breadth_m);
  const double x = hydro::station_to_x(m.station, vessel.lpp_m);
  if (x - half_length < -0.5 * vessel.lpp_m || x + half_length > 0.5 * vessel.lpp_m)
    throw InputError(file, field("station"),
                     fmt::format("a moonpool {:g} m long at station {:g} reaches outside the {:g} m between "
                                 "perpendiculars", 2.0 * half_length, m.station, vessel.lpp_m));
  if (m.keel_draught_m > vessel.draught_m * (1.0 + 1e-9))
    throw InputError(file, field("keel_draught_m"),
                     fmt::format("{:g} m opens below the keel (draught {:g} m)", m.keel_draught_m, vessel.draught_m));
  // Across: the opening and its offset inside the narrower of the sections at its two ends.
  const double dstation = 20.0 * half_length / vessel.lpp_m;
  const double room = std::min(hydro::max_half_breadth_at(vessel, m.station - dstation),
                               hydro::max_half_breadth_at(vessel, m.station + dstation));
  if (std::abs(m.offset_m) + half_breadth >= room)
    throw InputError(file, field(circular ? "diameter_m" : "breadth_m"),
                     fmt::format("a moonpool {:g} m wide at {:g} m off the centre line does not fit in the hull, "
                                 "whose half breadth there is {:.3g} m", 2.0 * half_breadth, m.offset_m, room));
  return m;
}

std::optional<Moonpool> read_moonpool(const TomlTable& manifest, std::optional<double> default_keel_draught_m) {
  const auto table = manifest.optional_table("moonpool");
  if (!table) return std::nullopt;
  return read_moonpool_table(*table, default_keel_draught_m);
}

std::string format_moonpool_response_csv(const MoonpoolResponse& r) {
  csv::Writer w({"period_s", "omega_rad_s", "heading_deg", "amplitude_m", "relative_motion_rao_m_per_m", "phase_deg",
                 "ship_vertical_rao_m_per_m", "max_relative_motion_m", "periods_simulated", "method"});
  constexpr double deg = 180.0 / std::numbers::pi;
  // Periods ascending: frequencies descending.
  std::vector<std::size_t> order(r.omega_rad_s.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return r.omega_rad_s[a] > r.omega_rad_s[b]; });
  for (std::size_t ia = 0; ia < r.amplitude_m.size(); ++ia)
    for (std::size_t ib = 0; ib < r.heading_rad.size(); ++ib)
      for (const std::size_t iw : order) {
        const auto& c = r.at(ia, iw, ib);
        const double w_rad_s = r.omega_rad_s[iw];
        w.cell(2.0 * std::numbers::pi / w_rad_s)
            .cell(w_rad_s)
            .cell(r.heading_rad[ib] * deg)
            .cell(r.amplitude_m[ia])
            .cell(std::abs(c.relative_motion_m_per_m))
            .cell(std::arg(c.relative_motion_m_per_m) * deg)
            .cell(std::abs(c.ship_vertical_m_per_m))
            .cell(c.max_abs_h_m)
            .cell(c.periods_simulated)
            .cell(c.describing_function_fallback ? "describing_function" : "time_domain");
        w.end_row();
      }
  return w.text();
}

}  // namespace workability::response::moonpool
