#include "workability/job_limits.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "core/csv.hpp"
#include "core/error.hpp"

namespace workability::operability {

namespace {

// Linear interpolation of ys over ascending xs at x (xs.front() <= x <= xs.back()).
double interpolate(const std::vector<double>& xs, const std::vector<double>& ys, double x) {
  if (xs.size() == 1) return ys.front();
  auto it = std::upper_bound(xs.begin(), xs.end(), x);
  std::size_t i = it == xs.begin() ? 0 : static_cast<std::size_t>(it - xs.begin()) - 1;
  i = std::min(i, xs.size() - 2);
  const double w = (x - xs[i]) / (xs[i + 1] - xs[i]);
  if (std::isinf(ys[i]) || std::isinf(ys[i + 1])) return w <= 0.0 ? ys[i] : (w >= 1.0 ? ys[i + 1] : std::max(ys[i], ys[i + 1]));
  return ys[i] + w * (ys[i + 1] - ys[i]);
}

std::vector<double> tz_of_states(const std::vector<climate::SeaStateClass>& states, const std::string& source) {
  std::vector<double> tz;
  for (std::size_t s = 0; s < states.size(); ++s) {
    if (!states[s].tz_s)
      throw InputError(source, fmt::format("state {}, column tz_s", s + 1),
                       "a job limit needs a representative Tz per sea state");
    tz.push_back(*states[s].tz_s);
  }
  return tz;
}

// The smallest H >= 0 with limit(Tz(H)) <= H on the piecewise-linear Tz(H) through (hs, tz).
std::pair<double, double> first_crossing(const std::vector<double>& hs, const std::vector<double>& tz,
                                         const std::vector<double>& period, const std::vector<double>& limit) {
  auto tz_at = [&](double h) {
    if (h <= hs.front()) return tz.front();
    if (h >= hs.back()) return tz.back();
    return interpolate(hs, tz, h);
  };
  std::vector<double> breaks{0.0};
  for (std::size_t i = 0; i < hs.size(); ++i) {
    breaks.push_back(hs[i]);
    if (i + 1 == hs.size() || tz[i + 1] == tz[i]) continue;
    for (const double p : period) {  // where the relation passes a period of the table
      const double w = (p - tz[i]) / (tz[i + 1] - tz[i]);
      if (w > 0.0 && w < 1.0) breaks.push_back(hs[i] + w * (hs[i + 1] - hs[i]));
    }
  }
  std::sort(breaks.begin(), breaks.end());
  auto g = [&](double h) { return interpolate(period, limit, tz_at(h)) - h; };
  double h0 = breaks.front(), g0 = g(h0);
  if (g0 <= 0.0) return {0.0, tz_at(0.0)};
  for (std::size_t i = 1; i < breaks.size(); ++i) {
    const double h1 = breaks[i], g1 = g(h1);
    if (g1 <= 0.0) {
      const double h = std::isinf(g0) ? h1 : h0 + g0 * (h1 - h0) / (g0 - g1);
      return {h, tz_at(h)};
    }
    h0 = h1;
    g0 = g1;
  }
  // Above the last state the relation holds its Tz: the limit there is the crossing.
  const double last = interpolate(period, limit, tz.back());
  return {last, tz.back()};
}

// The set's stop and resume limits along the table's periods at heading ih; the resume limit
// never above the stop limit.
std::pair<std::vector<double>, std::vector<double>> set_limit_curves(const LimitTable& table, std::size_t ih) {
  std::vector<double> stop, resume;
  for (std::size_t ip = 0; ip < table.period_s.size(); ++ip) {
    stop.push_back(table.set_stop_hs_m(ih, ip));
    resume.push_back(std::min(table.set_resume_hs_m(ih, ip), stop.back()));
  }
  return {stop, resume};
}

}  // namespace

std::vector<double> representative_hs_m(const std::vector<climate::SeaStateClass>& states) {
  std::vector<double> hs;
  for (std::size_t s = 0; s < states.size(); ++s) {
    const auto& c = states[s];
    if (std::isfinite(c.hs_upper_m)) hs.push_back(0.5 * (c.hs_lower_m + c.hs_upper_m));
    else if (s > 0) hs.push_back(c.hs_lower_m + 0.5 * (states[s - 1].hs_upper_m - states[s - 1].hs_lower_m));
    else hs.push_back(c.hs_lower_m + 0.5);
  }
  return hs;
}

std::vector<double> job_limit_periods(const std::vector<climate::SeaStateClass>& states) {
  std::vector<double> tz;
  for (const auto& s : states)
    if (s.tz_s) tz.push_back(*s.tz_s);
  std::sort(tz.begin(), tz.end());
  tz.erase(std::unique(tz.begin(), tz.end()), tz.end());
  std::vector<double> out;
  for (std::size_t i = 0; i < tz.size(); ++i) {
    out.push_back(tz[i]);
    if (i + 1 < tz.size())
      for (int k = 1; k <= 3; ++k) out.push_back(tz[i] + 0.25 * k * (tz[i + 1] - tz[i]));
  }
  return out;
}

JobLimit job_limit_on_states(const LimitTable& table, std::size_t ih, const std::vector<climate::SeaStateClass>& states,
                             const std::string& source) {
  const std::vector<double> tz = tz_of_states(states, source);
  const std::vector<double> hs = representative_hs_m(states);
  const auto [lo, hi] = std::minmax_element(tz.begin(), tz.end());
  if (table.period_s.empty() || *lo < table.period_s.front() - 1e-9 || *hi > table.period_s.back() + 1e-9)
    throw std::invalid_argument("job_limit_on_states: the table's periods must cover the states' Tz");
  const auto [stop, resume] = set_limit_curves(table, ih);
  JobLimit j;
  std::tie(j.stop_hs_m, j.stop_tz_s) = first_crossing(hs, tz, table.period_s, stop);
  std::tie(j.resume_hs_m, j.resume_tz_s) = first_crossing(hs, tz, table.period_s, resume);
  j.resume_hs_m = std::min(j.resume_hs_m, j.stop_hs_m);
  return j;
}

StepLimits step_limits(const LimitTable& table, std::size_t ih, const climate::series::TimeSeries& series,
                       const std::string& table_source) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  StepLimits out;
  out.stop_hs_m.assign(series.size(), nan);
  out.resume_hs_m.assign(series.size(), nan);
  if (series.tz_s.empty()) return out;
  const auto& p = table.period_s;
  const auto [stop, resume] = set_limit_curves(table, ih);
  for (std::size_t t = 0; t < series.size(); ++t) {
    if (!series.tz_s[t] || !series.hs_m[t]) continue;
    const double tz = *series.tz_s[t];
    if (tz < p.front() - 1e-9 || tz > p.back() + 1e-9)
      throw InputError(table_source, "column tz_s",
                       fmt::format("the series has Tz {:g} s at {}, outside the table's periods {:g}..{:g} s", tz,
                                   climate::series::format_utc(series.time_s(t)), p.front(), p.back()));
    out.stop_hs_m[t] = interpolate(p, stop, tz);
    out.resume_hs_m[t] = interpolate(p, resume, tz);
  }
  return out;
}

LimitTable read_limit_table(const std::string& path) {
  const auto table = csv::read_file(path);
  const auto c_h = table.column("heading_deg"), c_t = table.column("tz_s"), c_c = table.column("criterion");
  const auto c_s = table.column("limiting_hs_m"), c_r = table.column("resume_limiting_hs_m");
  std::map<std::pair<double, double>, std::pair<double, double>> cells;
  std::set<double> headings, periods;
  for (const auto& row : table.rows) {
    if (table.text(row, c_c) != "all") continue;
    const double h = table.number(row, c_h), t = table.number(row, c_t);
    if (!(t > 0.0)) throw InputError(path, fmt::format("line {}, column tz_s", row.line), "period must be > 0 s");
    double s = std::numeric_limits<double>::infinity(), r = s;  // not evaluated: no limit from this set
    if (!table.text(row, c_s).empty()) {
      s = table.number(row, c_s);
      r = table.text(row, c_r).empty() ? s : table.number(row, c_r);
      if (!(s > 0.0) || !(r > 0.0))
        throw InputError(path, fmt::format("line {}, column limiting_hs_m", row.line), "limits must be > 0 m");
    }
    if (!cells.emplace(std::pair{h, t}, std::pair{s, r}).second)
      throw InputError(path, fmt::format("line {}", row.line), fmt::format("heading {:g} deg, Tz {:g} s is given twice", h, t));
    headings.insert(h);
    periods.insert(t);
  }
  if (cells.empty()) throw InputError(path, "column criterion", "no rows for criterion 'all' (the set's limits)");
  if (cells.size() != headings.size() * periods.size())
    throw InputError(path, "", fmt::format("incomplete grid: {} headings x {} periods need {} rows for criterion 'all', "
                                           "the file has {}", headings.size(), periods.size(),
                                           headings.size() * periods.size(), cells.size()));
  LimitTable t;
  t.criteria = {"all"};
  t.status_reason = {""};
  for (const double h : headings) t.heading_rad.push_back(h * std::numbers::pi / 180.0);
  t.period_s.assign(periods.begin(), periods.end());
  for (const double h : headings)
    for (const double p : periods) {
      const auto& [s, r] = cells.at({h, p});
      t.stop_hs_m.push_back(std::isfinite(s) ? s : 0.0);
      t.resume_hs_m.push_back(std::isfinite(r) ? r : 0.0);
      t.status.push_back(std::isfinite(s) ? CellStatus::ok : CellStatus::not_evaluated);
    }
  t.energy_outside_raos.assign(t.period_s.size(), 0.0);
  return t;
}

std::size_t heading_index(const LimitTable& table, double heading_deg, const std::string& path) {
  std::string have;
  for (std::size_t ih = 0; ih < table.heading_rad.size(); ++ih) {
    const double d = table.heading_rad[ih] * 180.0 / std::numbers::pi;
    if (std::abs(d - heading_deg) < 1e-6) return ih;
    have += (have.empty() ? "" : ", ") + fmt::format("{:g}", d);
  }
  throw InputError(path, "column heading_deg", fmt::format("no heading {:g} deg in the table (it has {})", heading_deg, have));
}

}  // namespace workability::operability
