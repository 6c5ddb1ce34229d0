#include "workability/io/response_table_csv.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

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
  out += fmt::format("spectrum = {}\n", toml_string(waves::to_string(t.shape)));
  if (t.shape == waves::SpectrumShape::jonswap) out += fmt::format("gamma = {:g}\n", t.gamma);
  out += fmt::format("period = {}\n", toml_string(period_column(t.period_kind)));
  out += fmt::format("headings_deg = {}\nperiods_s = {}\nhs_m = {}\n", numbers(t.heading_rad, deg), numbers(t.period_s), numbers(t.hs_m));
  out += "criteria_names = [";
  for (std::size_t i = 0; i < t.criteria.size(); ++i) out += (i ? ", " : "") + toml_string(t.criteria[i]);
  out += "]\nnotes = [\n";
  for (const auto& n : p.notes) out += "  " + toml_string(n) + ",\n";
  for (const auto& n : t.notes) out += "  " + toml_string(n) + ",\n";
  return out + "]\n";
}

}  // namespace workability::operability
