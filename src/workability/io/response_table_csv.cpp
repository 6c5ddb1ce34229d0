#include "workability/io/response_table_csv.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>
#include <numbers>

#include <fmt/format.h>

#include "core/csv.hpp"
#include "core/error.hpp"
#include "core/toml_file.hpp"

namespace workability::operability {

namespace {
constexpr double deg = 180.0 / std::numbers::pi;

const char* period_column(waves::PeriodKind k) { return k == waves::PeriodKind::tp ? "tp_s" : "tz_s"; }

// TOML basic strings: quotes and backslashes escaped, control characters dropped.
std::string toml_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) continue;
    out += c;
  }
  return out + "\"";
}

std::string numbers(const std::vector<double>& v, double scale = 1.0) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) out += fmt::format("{}{:.10g}", i ? ", " : "", v[i] * scale);
  return out + "]";
}
}  // namespace

std::string format_response_table_csv(const ResponseTable& t) {
  std::string out = fmt::format("heading_deg,{},hs_m,criterion,value,unit,stop_limit,utilisation\n", period_column(t.period_kind));
  for (std::size_t ih = 0; ih < t.heading_rad.size(); ++ih)
    for (std::size_t ip = 0; ip < t.period_s.size(); ++ip)
      for (std::size_t is = 0; is < t.hs_m.size(); ++is)
        for (std::size_t ic = 0; ic < t.criteria.size(); ++ic) {
          const double v = t.value[t.index(ih, ip, is, ic)];
          if (std::isnan(v)) continue;
          out += fmt::format("{:.6g},{:.6g},{:.6g},{},{:.6g},{},{:.6g},{:.4f}\n", t.heading_rad[ih] * deg, t.period_s[ip], t.hs_m[is],
                             t.criteria[ic], v / t.unit_to_si[ic], t.units[ic], t.stop_limit[ic] / t.unit_to_si[ic],
                             v / t.stop_limit[ic]);
        }
  return out;
}

std::string format_table_checks_csv(const ResponseTable& t) {
  std::string out = fmt::format("heading_deg,{},hs_m,criterion,direct,interpolated,unit,relative_error\n", period_column(t.period_kind));
  for (const auto& c : t.checks) {
    std::size_t ic = 0;
    while (ic < t.criteria.size() && t.criteria[ic] != c.criterion) ++ic;
    const double f = ic < t.criteria.size() ? t.unit_to_si[ic] : 1.0;
    const std::string unit = ic < t.criteria.size() ? t.units[ic] : "";
    out += fmt::format("{:.6g},{:.6g},{:.6g},{},{:.6g},{:.6g},{},{:.4f}\n", c.heading_rad * deg, c.period_s, c.hs_m, c.criterion,
                       c.direct / f, c.interpolated / f, unit, c.direct > 0.0 ? c.interpolated / c.direct - 1.0 : 0.0);
  }
  return out;
}

std::string format_table_manifest(const ResponseTable& t, const TableProvenance& p) {
  std::string out = "# A Workability response table (docs/response_table.md): what it was built from and with.\n";
  out += fmt::format("workability_version = {}\n", toml_string(WORKABILITY_VERSION));
  out += fmt::format("vessel = {}\ncriteria = {}\n", toml_string(p.vessel), toml_string(p.criteria_file));
  out += fmt::format("vessel_digest = {}\ncriteria_digest = {}\n", toml_string(p.vessel_digest), toml_string(p.criteria_digest));
  out += fmt::format("spectrum = {}\n", toml_string(waves::to_string(t.shape)));
  if (t.shape == waves::SpectrumShape::jonswap) out += fmt::format("gamma = {:g}\n", t.gamma);
  out += fmt::format("period = {}\n", toml_string(period_column(t.period_kind)));
  out += fmt::format("headings_deg = {}\nperiods_s = {}\nhs_m = {}\n", numbers(t.heading_rad, deg), numbers(t.period_s), numbers(t.hs_m));
  out += "criteria_names = [";
  for (std::size_t i = 0; i < t.criteria.size(); ++i) out += (i ? ", " : "") + toml_string(t.criteria[i]);
  out += "]\ncriteria_units = [";
  for (std::size_t i = 0; i < t.criteria.size(); ++i) out += (i ? ", " : "") + toml_string(t.units[i]);
  out += fmt::format("]\ncriteria_unit_to_si = {}\ncriteria_stop_limits_si = {}\n", numbers(t.unit_to_si), numbers(t.stop_limit));
  out += "notes = [\n";
  for (const auto& n : p.notes) out += "  " + toml_string(n) + ",\n";
  for (const auto& n : t.notes) out += "  " + toml_string(n) + ",\n";
  return out + "]\n";
}

}  // namespace workability::operability

// --- Reading a table back -------------------------------------------------------------------

namespace workability::operability {

namespace {

// The grid value `x` is at (within the rounding of the CSV's 6 significant digits), or none.
std::optional<std::size_t> grid_index(const std::vector<double>& grid, double x) {
  for (std::size_t i = 0; i < grid.size(); ++i)
    if (std::abs(grid[i] - x) <= 1e-5 * std::max(1.0, std::abs(grid[i]))) return i;
  return std::nullopt;
}

std::vector<double> grid_from(const TomlTable& m, const char* key, std::size_t bound, double scale) {
  std::vector<double> v = m.numbers(key);
  if (v.empty() || v.size() > bound)
    throw InputError(m.file(), m.field(key), fmt::format("{} values; a table has 1 to {}", v.size(), bound));
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i > 0 && !(v[i] > v[i - 1])) throw InputError(m.file(), m.field(key), "must be strictly ascending");
    v[i] *= scale;
  }
  return v;
}

}  // namespace

StoredTable read_response_table(const std::string& folder) {
  StoredTable out;
  out.folder = folder;
  const std::string manifest_path = folder + "/manifest.toml";
  const TomlTable m = TomlTable::read_file(manifest_path);
  m.check_keys({"workability_version", "vessel", "criteria", "vessel_digest", "criteria_digest", "spectrum", "gamma", "period",
                "headings_deg", "periods_s", "hs_m", "criteria_names", "criteria_units", "criteria_unit_to_si",
                "criteria_stop_limits_si", "notes"});
  ResponseTable& t = out.table;
  t.heading_rad = grid_from(m, "headings_deg", max_table_headings, 1.0 / deg);
  t.period_s = grid_from(m, "periods_s", max_table_periods, 1.0);
  t.hs_m = grid_from(m, "hs_m", max_table_heights, 1.0);
  if (!(t.hs_m.front() > 0.0)) throw InputError(manifest_path, m.field("hs_m"), "heights must be > 0 m");
  const std::string period = m.string("period");
  if (period != "tz_s" && period != "tp_s") throw InputError(manifest_path, m.field("period"), "expected \"tz_s\" or \"tp_s\", got \"" + period + "\"");
  t.period_kind = period == "tp_s" ? waves::PeriodKind::tp : waves::PeriodKind::tz;
  t.shape = waves::parse_spectrum_shape(m.string("spectrum"), manifest_path, m.field("spectrum"));
  if (t.shape == waves::SpectrumShape::jonswap) {
    // The DNV-RP-C205 relations the forecast uses (Tz/Tp) hold for 1 <= gamma <= 7.
    t.gamma = m.number("gamma");
    if (!(t.gamma >= 1.0 && t.gamma <= 7.0)) throw InputError(manifest_path, m.field("gamma"), fmt::format("{:g} violates 1 <= gamma <= 7", t.gamma));
  }
  t.criteria = m.strings("criteria_names");
  t.units = m.strings("criteria_units");
  t.unit_to_si = m.numbers("criteria_unit_to_si");
  t.stop_limit = m.numbers("criteria_stop_limits_si");
  if (t.criteria.empty()) throw InputError(manifest_path, m.field("criteria_names"), "no criteria");
  for (std::size_t c = 0; c < t.criteria.size(); ++c)
    if (std::find(t.criteria.begin(), t.criteria.begin() + static_cast<std::ptrdiff_t>(c), t.criteria[c]) != t.criteria.begin() + static_cast<std::ptrdiff_t>(c))
      throw InputError(manifest_path, m.field("criteria_names"), "criterion '" + t.criteria[c] + "' is named twice");
  for (const auto& [key, size] : {std::pair{"criteria_units", t.units.size()}, std::pair{"criteria_unit_to_si", t.unit_to_si.size()},
                                  std::pair{"criteria_stop_limits_si", t.stop_limit.size()}})
    if (size != t.criteria.size())
      throw InputError(manifest_path, m.field(key), fmt::format("{} entries for {} criteria", size, t.criteria.size()));
  for (std::size_t c = 0; c < t.criteria.size(); ++c)
    if (!(t.unit_to_si[c] > 0.0) || !(t.stop_limit[c] > 0.0))
      throw InputError(manifest_path, fmt::format("criterion '{}'", t.criteria[c]), "unit factor and stop limit must be > 0");
  const std::size_t cells = t.heading_rad.size() * t.period_s.size() * t.hs_m.size();
  if (cells * t.criteria.size() > max_table_values)
    throw InputError(manifest_path, "grid", fmt::format("{} cells x {} criteria is more than the {} values a table may hold", cells,
                                                        t.criteria.size(), max_table_values));
  out.provenance.vessel = m.string("vessel");
  out.provenance.criteria_file = m.string("criteria");
  out.provenance.vessel_digest = m.string("vessel_digest");
  out.provenance.criteria_digest = m.string("criteria_digest");
  out.provenance.notes = m.strings("notes");

  const std::string csv_path = folder + "/response_table.csv";
  const csv::Table csv = csv::read_file(csv_path);
  const std::string period_col = period;
  const std::size_t c_h = csv.column("heading_deg"), c_p = csv.column(period_col), c_hs = csv.column("hs_m");
  const std::size_t c_name = csv.column("criterion"), c_value = csv.column("value"), c_unit = csv.column("unit");
  const std::size_t c_stop = csv.column("stop_limit");
  t.value.assign(cells * t.criteria.size(), std::numeric_limits<double>::quiet_NaN());
  std::vector<std::size_t> rows_of(t.criteria.size(), 0);
  for (const auto& row : csv.rows) {
    const auto where = [&](const std::string& col) { return fmt::format("line {}, column {}", row.line, col); };
    const std::string& name = csv.text(row, c_name);
    const auto ic = static_cast<std::size_t>(std::find(t.criteria.begin(), t.criteria.end(), name) - t.criteria.begin());
    if (ic == t.criteria.size()) throw InputError(csv_path, where("criterion"), "criterion '" + name + "' is not in the manifest's criteria_names");
    const auto ih = grid_index(t.heading_rad, csv.number(row, c_h) / deg);
    const auto ip = grid_index(t.period_s, csv.number(row, c_p));
    const auto is = grid_index(t.hs_m, csv.number(row, c_hs));
    if (!ih || !ip || !is)
      throw InputError(csv_path, where(!ih ? "heading_deg" : !ip ? period_col : "hs_m"), "not a value of the manifest's grid");
    if (csv.text(row, c_unit) != t.units[ic])
      throw InputError(csv_path, where("unit"), fmt::format("'{}', the manifest says '{}'", csv.text(row, c_unit), t.units[ic]));
    const double stop = csv.number(row, c_stop) * t.unit_to_si[ic];
    if (std::abs(stop - t.stop_limit[ic]) > 1e-5 * t.stop_limit[ic])
      throw InputError(csv_path, where("stop_limit"), "disagrees with the manifest's criteria_stop_limits_si");
    const double v = csv.number(row, c_value);
    if (v < 0.0) throw InputError(csv_path, where("value"), fmt::format("{} is negative: a statistic of a response is >= 0", v));
    double& slot = t.value[t.index(*ih, *ip, *is, ic)];
    if (!std::isnan(slot)) throw InputError(csv_path, where("criterion"), "a second row for this sea state and criterion");
    slot = v * t.unit_to_si[ic];
    ++rows_of[ic];
  }
  for (std::size_t ic = 0; ic < t.criteria.size(); ++ic) {
    if (rows_of[ic] != 0 && rows_of[ic] != cells)
      throw InputError(csv_path, "criterion '" + t.criteria[ic] + "'",
                       fmt::format("values in {} of the {} sea states of the grid: a criterion has a value in every cell or in none",
                                   rows_of[ic], cells));
    if (rows_of[ic] == 0) t.notes.push_back(fmt::format("{}: not evaluated in the table (no rows)", t.criteria[ic]));
  }
  if (std::all_of(rows_of.begin(), rows_of.end(), [](std::size_t n) { return n == 0; }))
    throw InputError(csv_path, "", "the table holds no values: no criterion has a row");
  return out;
}

}  // namespace workability::operability
