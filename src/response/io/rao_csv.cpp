#include "response/io/rao_csv.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <optional>
#include <sstream>

#include <fmt/format.h>

#include "core/csv.hpp"
#include "core/error.hpp"
#include "core/text_file.hpp"

namespace workability::response {
namespace {

constexpr double rad_to_deg = 180.0 / std::numbers::pi;

std::size_t find_or_add(std::vector<double>& axis, double value, double tolerance) {
  for (std::size_t k = 0; k < axis.size(); ++k)
    if (std::abs(axis[k] - value) <= tolerance * std::max(1.0, std::abs(value))) return k;
  axis.push_back(value);
  return axis.size() - 1;
}

}  // namespace

std::string format_rao_csv(const RaoSet& r) {
  const std::size_t nw = r.frequency_count(), nb = r.heading_count();
  if (r.rao.size() != nw * nb)
    throw InputError(r.source, "field rao", fmt::format("expected {} entries, got {}", nw * nb, r.rao.size()));
  std::string text = "# RAOs from " + (r.source.empty() ? std::string("(unknown)") : r.source) + "\n";
  text += fmt::format("# reference point x, y, z [m] = {}, {}, {}\n", csv::format_number(r.reference_point_m.x()),
                      csv::format_number(r.reference_point_m.y()), csv::format_number(r.reference_point_m.z()));
  text += "# amplitude: m/m (surge, sway, heave), deg/m (roll, pitch, yaw); phase_deg: e^{+iwt}, "
          "relative to the wave crest at the origin; heading_deg: propagation direction, 180 = head seas\n";
  csv::Writer w({"period_s", "omega_rad_s", "heading_deg", "dof", "amplitude", "phase_deg"});
  for (std::size_t ib = 0; ib < nb; ++ib)
    for (std::size_t iw = 0; iw < nw; ++iw) {
      const double omega = r.omega_rad_s[iw];
      for (int d = 0; d < hydro::dof_count; ++d) {
        const std::complex<double> x = r.at(iw, ib)(d);
        const double amplitude = std::abs(x) * (d >= 3 ? rad_to_deg : 1.0);
        const double phase = amplitude == 0.0 ? 0.0 : std::arg(x) * rad_to_deg;
        w.cell(2.0 * std::numbers::pi / omega).cell(omega).cell(r.heading_rad[ib] * rad_to_deg);
        w.cell(hydro::to_string(static_cast<hydro::Dof>(d))).cell(amplitude).cell(phase);
        w.end_row();
      }
    }
  return text + w.text();
}

RaoSet parse_rao_csv(const std::string& text, const std::string& path) {
  const csv::Table t = csv::parse(text, path);
  const std::size_t c_period = t.column("period_s"), c_omega = t.column("omega_rad_s"), c_heading = t.column("heading_deg"),
                    c_dof = t.column("dof"), c_amp = t.column("amplitude"), c_phase = t.column("phase_deg");
  if (t.rows.empty()) throw InputError(path, "", "no RAO rows");
  struct Entry {
    std::size_t iw, ib;
    int dof;
    std::complex<double> value;
    std::size_t line;
  };
  std::vector<double> omegas, headings;
  std::vector<Entry> entries;
  for (const auto& row : t.rows) {
    const std::string where = fmt::format("line {}", row.line);
    const double omega = t.number(row, c_omega);
    if (!(omega > 0.0)) throw InputError(path, where + ", column omega_rad_s", fmt::format("expected > 0, got {}", omega));
    const double period = t.number(row, c_period);
    if (std::abs(period * omega / (2.0 * std::numbers::pi) - 1.0) > 1e-6)
      throw InputError(path, where + ", column period_s",
                       fmt::format("{} s is not 2 pi / omega_rad_s = {} s", period, 2.0 * std::numbers::pi / omega));
    const double heading_deg = t.number(row, c_heading);
    if (std::abs(heading_deg) > 360.0)
      throw InputError(path, where + ", column heading_deg", fmt::format("expected degrees in [-360, 360], got {}", heading_deg));
    const auto dof = hydro::parse_dof(t.text(row, c_dof));
    if (!dof)
      throw InputError(path, where + ", column dof",
                       "expected one of surge, sway, heave, roll, pitch, yaw, got '" + t.text(row, c_dof) + "'");
    const double amplitude = t.number(row, c_amp);
    if (amplitude < 0.0) throw InputError(path, where + ", column amplitude", fmt::format("expected >= 0, got {}", amplitude));
    const double phase = t.number(row, c_phase);
    const int d = static_cast<int>(*dof);
    const double magnitude = d >= 3 ? amplitude / rad_to_deg : amplitude;
    entries.push_back({find_or_add(omegas, omega, 1e-9), find_or_add(headings, heading_deg, 1e-9), d,
                       std::polar(magnitude, phase / rad_to_deg), row.line});
  }
  // Sorted axes and the permutation from file order to sorted order.
  auto sorted_index = [](const std::vector<double>& axis) {
    std::vector<std::size_t> order(axis.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return axis[a] < axis[b]; });
    std::vector<std::size_t> rank(axis.size());
    for (std::size_t k = 0; k < order.size(); ++k) rank[order[k]] = k;
    return std::make_pair(order, rank);
  };
  const auto [ow, rw] = sorted_index(omegas);
  const auto [ob, rb] = sorted_index(headings);
  RaoSet r;
  for (std::size_t k : ow) r.omega_rad_s.push_back(omegas[k]);
  for (std::size_t k : ob) r.heading_rad.push_back(headings[k] / rad_to_deg);
  const std::size_t nb = r.heading_rad.size();
  // Each row's place in the grid, (omega, heading) cell * 6 + dof. Sorting the places finds a
  // repeated or a missing row before the grid is allocated: a file of scattered frequencies and
  // headings would otherwise ask for their product (gigabytes for a few thousand rows).
  std::vector<std::pair<std::size_t, std::size_t>> place(entries.size());  // (place, entry)
  for (std::size_t k = 0; k < entries.size(); ++k)
    place[k] = {(rw[entries[k].iw] * nb + rb[entries[k].ib]) * 6 + static_cast<std::size_t>(entries[k].dof), k};
  std::sort(place.begin(), place.end());
  // The repeat that comes first in the file (within equal places, entries are in file order).
  std::optional<std::size_t> repeat;
  for (std::size_t i = 1; i < place.size(); ++i)
    if (place[i].first == place[i - 1].first && (!repeat || place[i].second < *repeat)) repeat = place[i].second;
  if (repeat)
    throw InputError(path, fmt::format("line {}", entries[*repeat].line), "this (omega, heading, dof) appears a second time");
  // Distinct places are complete when they are 0, 1, 2, ...: the first gap is the missing row.
  const std::size_t grid = r.omega_rad_s.size() * nb * 6;
  std::size_t missing = 0;
  while (missing < place.size() && place[missing].first == missing) ++missing;
  if (missing < grid) {
    const std::size_t cell = missing / 6;
    throw InputError(path, "",
                     fmt::format("incomplete grid: no row for omega {} rad/s, heading {} deg, dof {}", r.omega_rad_s[cell / nb],
                                 r.heading_rad[cell % nb] * rad_to_deg, hydro::to_string(static_cast<hydro::Dof>(missing % 6))));
  }
  r.rao.assign(r.omega_rad_s.size() * nb, hydro::ComplexVector6::Zero());
  for (const auto& e : entries) r.rao[rw[e.iw] * nb + rb[e.ib]](e.dof) = e.value;
  r.source = path;
  return r;
}

RaoSet read_rao_csv(const std::string& path) {
  return parse_rao_csv(read_text_file(path, "an RAO CSV file"), path);
}

}  // namespace workability::response
