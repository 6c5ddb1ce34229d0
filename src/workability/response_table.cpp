#include "workability/response_table.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/parallel.hpp"

namespace workability::operability {

namespace {

void require_grid(const std::vector<double>& v, std::size_t bound, const char* field, const char* what) {
  if (v.empty()) throw InputError("response table", field, fmt::format("no {} given", what));
  if (v.size() > bound) throw InputError("response table", field, fmt::format("{} {}; at most {}", v.size(), what, bound));
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]) || (i > 0 && !(v[i] > v[i - 1])))
      throw InputError("response table", field, fmt::format("{} must be ascending: {:g} at position {}", what, v[i], i + 1));
}

// The bracketing index k (v[k - 1] <= x <= v[k]) and weight; std::nullopt outside [v.front(), v.back()].
std::optional<std::pair<std::size_t, double>> bracket(const std::vector<double>& v, double x) {
  const double tolerance = 1e-9 * std::max(1.0, std::abs(v.back()));
  if (x < v.front() - tolerance || x > v.back() + tolerance) return std::nullopt;
  if (v.size() == 1) return std::pair<std::size_t, double>{0, 0.0};
  std::size_t k = 1;
  while (k + 1 < v.size() && v[k] < x) ++k;
  return std::pair<std::size_t, double>{k, std::clamp((x - v[k - 1]) / (v[k] - v[k - 1]), 0.0, 1.0)};
}

}  // namespace

std::optional<double> ResponseTable::at(std::size_t ic, double heading, double period, double hs) const {
  const auto bh = bracket(heading_rad, heading), bp = bracket(period_s, period);
  if (!bh || !bp || !(hs > 0.0) || hs > hs_m.back() * (1.0 + 1e-9)) return std::nullopt;
  // In Hs: the value per metre of Hs, linear between grid heights, held below the smallest.
  std::size_t ks = 0;
  double ts = 0.0;
  if (hs_m.size() > 1 && hs > hs_m.front()) {
    const auto b = bracket(hs_m, hs);
    ks = b->first;
    ts = b->second;
  }
  auto per_metre = [&](std::size_t ih, std::size_t ip) {
    if (hs_m.size() == 1 || hs <= hs_m.front()) return value[index(ih, ip, 0, ic)] / hs_m.front();
    return (1.0 - ts) * value[index(ih, ip, ks - 1, ic)] / hs_m[ks - 1] + ts * value[index(ih, ip, ks, ic)] / hs_m[ks];
  };
  // Plain copies, not structured bindings: clang 14 (the fuzz and sanitizer toolchain) cannot
  // capture a binding in a lambda.
  const std::size_t kh = bh->first, kp = bp->first;
  const double th = bh->second, tp = bp->second;
  auto along_period = [&](std::size_t ih) {
    if (period_s.size() == 1) return per_metre(ih, 0);
    return (1.0 - tp) * per_metre(ih, kp - 1) + tp * per_metre(ih, kp);
  };
  const double v = heading_rad.size() == 1 ? along_period(0) : (1.0 - th) * along_period(kh - 1) + th * along_period(kh);
  if (std::isnan(v)) return std::nullopt;
  return hs * v;
}

std::vector<double> check_axis(const std::vector<double>& v, std::size_t check_points) {
  std::vector<double> out;
  for (std::size_t c = 0; c < check_points; ++c) {
    if (v.size() == 1) {
      out.push_back(v.front());
      continue;
    }
    const std::size_t k = std::min(v.size() - 2, ((2 * c + 1) * (v.size() - 1)) / (2 * check_points));
    out.push_back(0.5 * (v[k] + v[k + 1]));
  }
  return out;
}

ResponseTable response_table(const CriterionStatistics& statistics, const std::vector<double>& hs_m,
                             std::size_t check_points, int threads) {
  require_grid(statistics.heading_rad(), max_table_headings, "headings", "headings");
  require_grid(statistics.period_s(), max_table_periods, "periods", "periods");
  require_grid(hs_m, max_table_heights, "hs_m", "wave heights");
  if (!(hs_m.front() > 0.0)) throw InputError("response table", "hs_m", fmt::format("wave heights must be > 0, got {:g}", hs_m.front()));
  const CriteriaSet& set = statistics.criteria();
  ResponseTable t;
  t.heading_rad = statistics.heading_rad();
  t.period_s = statistics.period_s();
  t.hs_m = hs_m;
  t.period_kind = statistics.options().period_kind;
  t.shape = statistics.options().shape;
  t.gamma = statistics.options().gamma;
  for (const auto& c : set.criteria) {
    t.criteria.push_back(c.name);
    t.units.push_back(c.unit);
    t.unit_to_si.push_back(c.unit_to_si);
    t.stop_limit.push_back(c.stop_limit);
  }
  const std::size_t nh = t.heading_rad.size(), np = t.period_s.size(), ns = hs_m.size(), nc = t.criteria.size();
  const double cells = static_cast<double>(nh) * static_cast<double>(np) * static_cast<double>(ns) * static_cast<double>(nc);
  if (cells > static_cast<double>(max_table_values))
    throw InputError("response table", "grid", fmt::format("{:.0f} values (headings x periods x heights x criteria); at most {}",
                                                           cells, max_table_values));
  t.value.assign(nh * np * ns * nc, std::numeric_limits<double>::quiet_NaN());
  std::vector<LimitDiagnostics> said(nh * np);
  parallel_for(nh * np, threads, [&](std::size_t cell) {
    const std::size_t ih = cell / np, ip = cell % np;
    for (std::size_t ic = 0; ic < nc; ++ic) {
      std::vector<std::string> messages;
      const SeaStateModel* model = nullptr;
      const auto route = statistics.route(ic, ih, ip, &model, messages);
      if (route == CriterionStatistics::Route::none) continue;
      for (std::size_t is = 0; is < ns; ++is)
        t.value[t.index(ih, ip, is, ic)] = statistics.value(route, model, ic, ih, ip, hs_m[is], messages);
      std::sort(messages.begin(), messages.end());
      messages.erase(std::unique(messages.begin(), messages.end()), messages.end());
      for (const auto& m : messages) said[cell].add(m);
    }
  });
  LimitDiagnostics diagnostics;
  for (const auto& d : said) diagnostics.merge(d);
  for (const auto& [kind, entry] : diagnostics.by_kind)
    t.notes.push_back(fmt::format("{} table cells said: {}", entry.first, entry.second));
  for (std::size_t ic = 0; ic < nc; ++ic)
    if (std::isnan(t.value[t.index(0, 0, 0, ic)]))
      t.notes.push_back(fmt::format("criterion {} ({}): not evaluated, no model for it here", t.criteria[ic],
                                    to_string(set.criteria[ic].response)));

  // Checks midway between grid points (in heading, period and Hs where the grid has two), spread
  // over the cells in turn, evaluated directly on a statistics object for those sea states.
  if (check_points > 0 && (np > 1 || ns > 1 || nh > 1)) {
    const std::vector<double> mid_h = check_axis(t.heading_rad, check_points), mid_p = check_axis(t.period_s, check_points),
                              mid_s = check_axis(hs_m, check_points);
    for (std::size_t c = 0; c < check_points; ++c) {
      const CriterionStatistics direct(statistics.raos(), set, {mid_h[c]}, {mid_p[c]}, statistics.options(),
                                       statistics.models(), statistics.sea_state_raos());
      for (std::size_t ic = 0; ic < nc; ++ic) {
        std::vector<std::string> ignored;
        const auto d = direct.value(ic, 0, 0, mid_s[c], ignored);
        const auto i = t.at(ic, mid_h[c], mid_p[c], mid_s[c]);
        if (!d || !i) continue;
        t.checks.push_back({t.criteria[ic], mid_h[c], mid_p[c], mid_s[c], *d, *i, t.stop_limit[ic]});
      }
    }
    // Relative to the direct value: for a linear response the same at every Hs, so it is also the
    // error in the Hs at which the criterion reaches its limit.
    double worst = 0.0;
    std::string where;
    for (const auto& ch : t.checks) {
      if (!(ch.direct > 0.0)) continue;
      const double e = std::abs(ch.interpolated / ch.direct - 1.0);
      if (e >= worst) {
        worst = e;
        where = fmt::format("{} at {:.1f} deg, period {:g} s, Hs {:g} m", ch.criterion, ch.heading_rad * 180.0 / 3.141592653589793,
                            ch.period_s, ch.hs_m);
      }
    }
    if (!t.checks.empty())
      t.notes.push_back(fmt::format("interpolation check: {} values midway between grid points; worst relative error {:.2f} % "
                                    "({})",
                                    t.checks.size(), 100.0 * worst, where));
  }
  return t;
}

}  // namespace workability::operability
