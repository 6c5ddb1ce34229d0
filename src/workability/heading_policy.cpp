#include "workability/heading_policy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "core/error.hpp"

namespace workability::operability {

namespace {

// Linear between two limits; an infinite one (no criterion limits there) governs nothing, so
// between a finite and an infinite limit the heading nearer the infinite one is unlimited.
double between(double a, double b, double w) {
  if (std::isinf(a) || std::isinf(b)) return w <= 0.0 ? a : (w >= 1.0 ? b : std::max(a, b));
  return a + w * (b - a);
}

}  // namespace

const char* to_string(HeadingPolicy p) {
  switch (p) {
    case HeadingPolicy::fixed: return "fixed";
    case HeadingPolicy::best: return "best";
    case HeadingPolicy::geographic: return "geographic";
  }
  return "?";
}

HeadingPolicy parse_heading_policy(const std::string& text, const std::string& file, const std::string& where) {
  if (text == "fixed") return HeadingPolicy::fixed;
  if (text == "best") return HeadingPolicy::best;
  if (text == "geographic") return HeadingPolicy::geographic;
  throw InputError(file, where, "expected fixed, best or geographic, got '" + text + "'");
}

BestHeadingLimits best_heading_limits(const LimitTable& t) {
  if (t.heading_rad.empty()) throw std::invalid_argument("best_heading_limits: a table without headings");
  BestHeadingLimits out;
  LimitTable& b = out.table;
  b.heading_rad = {std::numeric_limits<double>::quiet_NaN()};
  b.period_s = t.period_s;
  b.criteria = t.criteria;
  b.status_reason = t.status_reason;
  b.energy_outside_raos = t.energy_outside_raos;
  b.diagnostics = t.diagnostics;
  const std::size_t nc = t.criteria.size();
  b.stop_hs_m.resize(t.period_s.size() * nc);
  b.resume_hs_m.resize(t.period_s.size() * nc);
  b.status.resize(t.period_s.size() * nc);
  for (std::size_t ip = 0; ip < t.period_s.size(); ++ip) {
    // The first heading wins a tie, so the result does not depend on rounding between equals.
    std::size_t hs = 0, hr = 0;
    for (std::size_t ih = 1; ih < t.heading_rad.size(); ++ih) {
      if (t.set_stop_hs_m(ih, ip) > t.set_stop_hs_m(hs, ip)) hs = ih;
      if (t.set_resume_hs_m(ih, ip) > t.set_resume_hs_m(hr, ip)) hr = ih;
    }
    out.stop_heading.push_back(hs);
    for (std::size_t ic = 0; ic < nc; ++ic) {
      b.stop_hs_m[b.index(0, ip, ic)] = t.stop_hs_m[t.index(hs, ip, ic)];
      b.resume_hs_m[b.index(0, ip, ic)] = t.resume_hs_m[t.index(hr, ip, ic)];
      b.status[b.index(0, ip, ic)] = t.status[t.index(hs, ip, ic)];
    }
  }
  return out;
}

std::vector<double> best_heading_shares(const BestHeadingLimits& best, std::size_t heading_count,
                                        const climate::ScatterDiagram& scatter) {
  const LimitTable& t = best.table;
  if (t.period_s.size() != scatter.tz_centre_s.size())
    throw std::invalid_argument("best_heading_shares: the table's periods are not the scatter's Tz classes");
  std::vector<double> share(heading_count, 0.0);
  double total = 0.0;
  for (std::size_t ip = 0; ip < t.period_s.size(); ++ip) {
    const double limit = t.set_stop_hs_m(0, ip);
    for (std::size_t i = 0; i < scatter.hs_upper_m.size(); ++i)
      if (scatter.hs_upper_m[i] <= limit) {
        const double p = scatter.probability(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(ip));
        share[best.stop_heading[ip]] += p;
        total += p;
      }
  }
  if (total > 0.0)
    for (double& s : share) s /= total;
  return share;
}

double relative_wave_heading_rad(double wave_from_deg_true, double vessel_heading_deg_true) {
  // Waves from the bow's compass direction travel aft: beta = 180 deg. Compass angles turn
  // clockwise, beta counter-clockwise (x forward, y to port), so beta = psi - theta_from - 180.
  double beta = std::fmod(vessel_heading_deg_true - wave_from_deg_true - 180.0, 360.0);
  if (beta < 0.0) beta += 360.0;
  if (beta > 180.0) beta = 360.0 - beta;
  return beta * std::numbers::pi / 180.0;
}

GeographicStepLimits geographic_step_limits(const LimitTable& table, const climate::series::TimeSeries& series,
                                            double vessel_heading_deg_true, const std::string& table_source) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double>& h = table.heading_rad;
  if (h.empty() || !std::is_sorted(h.begin(), h.end()))
    throw std::invalid_argument("geographic_step_limits: headings must be ascending");
  std::vector<StepLimits> at_heading;
  for (std::size_t ih = 0; ih < h.size(); ++ih) at_heading.push_back(step_limits(table, ih, series, table_source));
  GeographicStepLimits out;
  out.limits.stop_hs_m.assign(series.size(), nan);
  out.limits.resume_hs_m.assign(series.size(), nan);
  out.relative_heading_rad.assign(series.size(), nan);
  if (series.direction_deg.empty()) return out;
  for (std::size_t t = 0; t < series.size(); ++t) {
    if (!series.direction_deg[t] || std::isnan(at_heading.front().stop_hs_m[t])) continue;
    const double beta = relative_wave_heading_rad(*series.direction_deg[t], vessel_heading_deg_true);
    out.relative_heading_rad[t] = beta;
    if (beta < h.front() - 1e-9 || beta > h.back() + 1e-9)
      throw InputError(table_source, "headings",
                       fmt::format("the wave direction {:g} deg at {} gives the relative heading {:.1f} deg, outside the "
                                   "headings {:g}..{:g} deg evaluated",
                                   *series.direction_deg[t], climate::series::format_utc(series.time_s(t)),
                                   beta * 180.0 / std::numbers::pi, h.front() * 180.0 / std::numbers::pi,
                                   h.back() * 180.0 / std::numbers::pi));
    std::size_t i = 0;
    while (i + 2 < h.size() && beta > h[i + 1]) ++i;
    const double w = h.size() == 1 ? 0.0 : std::clamp((beta - h[i]) / (h[i + 1] - h[i]), 0.0, 1.0);
    const std::size_t j = h.size() == 1 ? 0 : i + 1;
    const double stop = between(at_heading[i].stop_hs_m[t], at_heading[j].stop_hs_m[t], w);
    const double resume = between(at_heading[i].resume_hs_m[t], at_heading[j].resume_hs_m[t], w);
    out.limits.stop_hs_m[t] = stop;
    out.limits.resume_hs_m[t] = std::min(resume, stop);
  }
  return out;
}

}  // namespace workability::operability
