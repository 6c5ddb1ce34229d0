#include "mooring/moored_response_grid.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "mooring/io/berth_criteria.hpp"
#include "mooring/moored_run.hpp"
#include "waves/spectrum.hpp"

namespace workability::mooring {

namespace {
constexpr double deg = 180.0 / std::numbers::pi;

void require_ascending(const std::vector<double>& v, const char* option, const char* what) {
  if (v.empty()) throw InputError(option, "", fmt::format("no {} given", what));
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!(v[i] > 0.0) || (i > 0 && !(v[i] > v[i - 1])))
      throw InputError(option, "", fmt::format("{} must be positive and ascending: {:g} at position {}", what, v[i], i + 1));
}

GridValues values_of(const MooredRun& run, const Berth& berth) {
  GridValues g;
  for (int d = 0; d < 6; ++d) g.std[static_cast<std::size_t>(d)] = run.statistics[static_cast<std::size_t>(d)].std * (d < 3 ? 1.0 : 1.0 / deg);
  for (std::size_t l = 0; l < berth.lines.size(); ++l)
    g.line_utilisation = std::max(g.line_utilisation, run.statistics[6 + l].max / run.statistics[6 + l].breaking_load);
  for (std::size_t f = 0; f < berth.fenders.size(); ++f)  // the record's forces are in kN
    g.fender_utilisation =
        std::max(g.fender_utilisation, run.statistics[6 + berth.lines.size() + f].max * 1e3 / rated_reaction_n(berth.fenders[f]));
  return g;
}

GridValues blend(const GridValues& a, const GridValues& b, double t) {
  GridValues g;
  for (std::size_t d = 0; d < 6; ++d) g.std[d] = (1.0 - t) * a.std[d] + t * b.std[d];
  g.line_utilisation = (1.0 - t) * a.line_utilisation + t * b.line_utilisation;
  g.fender_utilisation = (1.0 - t) * a.fender_utilisation + t * b.fender_utilisation;
  return g;
}


/// The bracketing index k (v[k - 1] <= x <= v[k]) and weight, held at the ends.
std::pair<std::size_t, double> bracket(const std::vector<double>& v, double x) {
  if (v.size() == 1) return {0, 0.0};
  std::size_t k = 1;
  while (k + 1 < v.size() && v[k] < x) ++k;
  const double t = std::clamp((x - v[k - 1]) / (v[k] - v[k - 1]), 0.0, 1.0);
  return {k, t};
}
}  // namespace

std::optional<GridValues> MooredResponseGrid::at(double heading, double tz, double hs, bool* extrapolated) const {
  std::size_t ih = headings_rad.size();
  for (std::size_t k = 0; k < headings_rad.size(); ++k)
    if (std::abs(std::remainder(headings_rad[k] - heading, 2.0 * std::numbers::pi)) < 1e-6) ih = k;
  if (ih == headings_rad.size()) return std::nullopt;
  const std::size_t nt = tz_s.size(), nh = hs_m.size();
  // In Hs: the standard deviations linear on their value per metre of Hs (a linear system's is
  // constant; held beyond the grid); the line utilisation, which starts from its pretension at
  // Hs 0, linear in Hs from there through the grid's values and along the last slope beyond;
  // the fender utilisation the same way.
  auto along_hs = [&](std::size_t it) {
    const auto at_index = [&](std::size_t is) -> const GridValues& { return values[(ih * nt + it) * nh + is]; };
    GridValues out;
    const auto [k, t] = nh == 1 ? std::pair<std::size_t, double>{0, 0.0} : bracket(hs_m, hs);
    for (std::size_t d = 0; d < 6; ++d) {
      const double lo = at_index(nh == 1 ? 0 : k - 1).std[d] / hs_m[nh == 1 ? 0 : k - 1];
      const double hi = at_index(nh == 1 ? 0 : k).std[d] / hs_m[nh == 1 ? 0 : k];
      out.std[d] = hs * ((1.0 - t) * lo + t * hi);
    }
    // Utilisation nodes: (0, rest), then the grid's; piecewise linear, the last slope beyond.
    auto utilisation = [&](double rest, double GridValues::*member) {
      std::vector<double> x{0.0}, y{rest};
      for (std::size_t is = 0; is < nh; ++is) {
        x.push_back(hs_m[is]);
        y.push_back(at_index(is).*member);
      }
      std::size_t q = 1;
      while (q + 1 < x.size() && x[q] < hs) ++q;
      return y[q - 1] + (y[q] - y[q - 1]) * (hs - x[q - 1]) / (x[q] - x[q - 1]);
    };
    out.line_utilisation = utilisation(rest_line_utilisation, &GridValues::line_utilisation);
    out.fender_utilisation = utilisation(rest_fender_utilisation, &GridValues::fender_utilisation);
    return out;
  };
  if (extrapolated) *extrapolated = hs > hs_m.back() * (1.0 + 1e-9);
  if (nt == 1) return along_hs(0);
  const auto [k, t] = bracket(tz_s, tz);
  return blend(along_hs(k - 1), along_hs(k), t);
}

MooredResponseGrid moored_response_grid(const hydro::HydroDB& db, const Berth& berth, const MooredGridRequest& r,
                                        const Progress& progress) {
  require_ascending(r.tz_s, "tz_s", "periods");
  require_ascending(r.hs_m, "hs_m", "wave heights");
  if (r.headings_rad.empty()) throw InputError("headings_deg", "", "no heading given");
  // The grid scales what it holds with the sea state's Hs; free long waves at the berth do not
  // scale with it.
  if (berth.long_waves)
    throw InputError(berth.file.empty() ? berth.name : berth.file, "field long_waves",
                     "a grid of sea states scales the responses with Hs, and the berth's free long waves do not scale: "
                     "run them with `moored`, or leave [long_waves] out of the berth file for the grid");
  MooredResponseGrid g;
  {
    const PointForces at_rest = mooring_forces(berth.lines, berth.fenders, hydro::Vector6::Zero(), hydro::Vector6::Zero());
    for (std::size_t l = 0; l < berth.lines.size(); ++l)
      g.rest_line_utilisation = std::max(g.rest_line_utilisation, at_rest.line_tension_n[l] / berth.lines[l].breaking_load_n);
    for (std::size_t f = 0; f < berth.fenders.size(); ++f)
      g.rest_fender_utilisation = std::max(g.rest_fender_utilisation, at_rest.fender_force_n[f] / rated_reaction_n(berth.fenders[f]));
  }
  const bool short_crested = r.spreading.kind != waves::SpreadingKind::long_crested;
  // The grid keeps the headings as asked (the study's sea-state model meets them there); the
  // direction each run uses is checked before any run.
  g.headings_rad = r.headings_rad;
  std::vector<double> used_deg;
  for (double h : r.headings_rad) used_deg.push_back(checked_run_heading(db, h, r.spreading, r.seed) * deg);
  g.tz_s = r.tz_s;
  g.hs_m = r.hs_m;
  const std::size_t nb = g.headings_rad.size(), nt = g.tz_s.size(), nh = g.hs_m.size();
  // The checks: midway in Tz and in Hs between grid points, spread over the grid (the cell
  // centres taken in turn), per heading.
  struct Point {
    std::size_t ih;
    double tz, hs;
  };
  std::vector<Point> points;
  for (std::size_t ih = 0; ih < nb; ++ih)
    for (std::size_t it = 0; it < nt; ++it)
      for (std::size_t is = 0; is < nh; ++is) points.push_back({ih, g.tz_s[it], g.hs_m[is]});
  const std::size_t grid_runs = points.size();
  if (nt > 1 && nh > 1)
    for (std::size_t ih = 0; ih < nb; ++ih)
      for (std::size_t c = 0; c < r.check_points; ++c) {
        const std::size_t cells = (nt - 1) * (nh - 1);
        const std::size_t cell = std::min(cells - 1, ((2 * c + 1) * cells) / (2 * r.check_points));
        const std::size_t it = cell / (nh - 1), is = cell % (nh - 1);
        points.push_back({ih, 0.5 * (g.tz_s[it] + g.tz_s[it + 1]), 0.5 * (g.hs_m[is] + g.hs_m[is + 1])});
      }
  if (points.size() > max_grid_runs)
    throw InputError("moored grid", "", fmt::format("{} runs; at most {} (fewer headings, periods or heights)", points.size(), max_grid_runs));

  progress.say(fmt::format("moored grid: {} runs of {:g} h at {} ({} headings x {} periods x {} heights, {} checks) ...",
                           points.size(), r.duration_s / 3600.0, berth.name, nb, nt, nh, points.size() - grid_runs));
  std::vector<GridValues> out(points.size());
  std::vector<std::size_t> bound_pairs(points.size(), 0);
  std::atomic<std::size_t> done{0};
  parallel_for(points.size(), r.threads, [&](std::size_t i) {
    MooredSeaState sea;
    sea.hs_m = points[i].hs;
    sea.tp_s = tp_over_tz * points[i].tz;
    sea.heading_rad = g.headings_rad[points[i].ih];
    sea.duration_s = r.duration_s;
    sea.seed = r.seed;
    sea.second_order = r.second_order;
    sea.spreading = r.spreading;
    out[i] = values_of(run_moored(db, berth, sea, 0.5), berth);
    const std::size_t n = ++done;
    if (n % 50 == 0) progress.say(fmt::format("moored grid: {} of {} runs", n, points.size()));
  });
  g.values.assign(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(grid_runs));
  const char* names[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  for (std::size_t i = grid_runs; i < points.size(); ++i) {
    const GridValues interp = *g.at(g.headings_rad[points[i].ih], points[i].tz, points[i].hs);
    for (std::size_t d = 0; d <= 7; ++d) {
      GridCheck c;
      c.heading_deg = g.headings_rad[points[i].ih] * deg;
      c.tz_s = points[i].tz;
      c.hs_m = points[i].hs;
      if ((d == 6 && berth.lines.empty()) || (d == 7 && berth.fenders.empty())) continue;
      c.quantity = d < 6 ? std::string(names[d]) + "_std" : (d == 6 ? "line_utilisation" : "fender_utilisation");
      c.dof = d < 6 ? static_cast<int>(d) : (d == 6 ? -1 : -2);
      c.direct = d < 6 ? out[i].std[d] : (d == 6 ? out[i].line_utilisation : out[i].fender_utilisation);
      c.interpolated = d < 6 ? interp.std[d] : (d == 6 ? interp.line_utilisation : interp.fender_utilisation);
      g.checks.push_back(c);
    }
  }
  g.notes.push_back(fmt::format(
      "moored grid at {}: {} runs (headings {} deg, run at {} deg, Tz {} s, Hs {} m; Pierson-Moskowitz, Tp = 1.4049 Tz; {:g} h records "
      "after a 300 s start-up, seed {}{}); statistics interpolated linearly in Tz and, per metre of Hs, in Hs "
      "(docs/mooring.md, \"A moored vessel in a study\")",
      berth.name, grid_runs, fmt::join([&] {
        std::vector<double> d;
        for (double h : g.headings_rad) d.push_back(h * deg);
        return d;
      }(), ", "), fmt::join(used_deg, ", "), fmt::join(g.tz_s, ", "), fmt::join(g.hs_m, ", "), r.duration_s / 3600.0, r.seed,
      short_crested ? fmt::format("; short-crested, {} with exponent {:g}", waves::to_string(r.spreading.kind), r.spreading.exponent)
                    : std::string()));
  if (!g.checks.empty()) {
    // The worst error of each check as a share of the quantity's largest value on the grid
    // (per metre of Hs, times the check's Hs): a tiny response far off its resonance does not
    // make a large relative error count.
    double worst = 0.0;
    std::string where;
    for (const auto& c : g.checks) {
      double largest = 0.0;
      for (std::size_t i = 0; i < g.values.size(); ++i) {
        const GridValues& v = g.values[i];
        const double hs = g.hs_m[i % nh];
        const double q = c.dof == -1 ? v.line_utilisation
                         : c.dof == -2 ? v.fender_utilisation
                                       : v.std[static_cast<std::size_t>(c.dof)];
        largest = std::max(largest, q / hs);
      }
      largest *= c.hs_m;
      if (!(largest > 0.0)) continue;
      const double e = std::abs(c.interpolated - c.direct) / largest;
      if (e > worst) {
        worst = e;
        where = fmt::format("{} at {:g} deg, Tz {:g} s, Hs {:g} m: {:.4g} interpolated, {:.4g} simulated", c.quantity,
                            c.heading_deg, c.tz_s, c.hs_m, c.interpolated, c.direct);
      }
    }
    g.notes.push_back(fmt::format(
        "moored grid interpolation check: {} runs between grid points; worst error {:.1f} % of the quantity's largest value "
        "on the grid at that Hs ({})",
        points.size() - grid_runs, 100.0 * worst, where));
  }
  return g;
}

void require_moored_criteria(const operability::CriteriaSet& set) { (void)berth_criteria(set); }

namespace {
class MooredModel final : public operability::SeaStateModel {
 public:
  explicit MooredModel(std::shared_ptr<const MooredResponseGrid> g) : grid_(std::move(g)) {}

  std::optional<double> statistic(const operability::Criterion& c, double heading_rad, const waves::Spectrum& s,
                                  std::vector<std::string>& messages) const override {
    if (c.response != operability::Response::motion && c.response != operability::Response::line_utilisation &&
        c.response != operability::Response::fender_utilisation)
      return std::nullopt;
    // The spectrum's own Tz (the DNV relation, Tp / Tz = 1.40492 for Pierson-Moskowitz: the
    // grid's 1.4049 to 1e-5).
    const double tz = s.tz_s();
    if (tz < grid_->tz_s.front() * (1 - 1e-4) || tz > grid_->tz_s.back() * (1 + 1e-4))
      messages.push_back(fmt::format("moored grid: Tz {:.2f} s outside the grid's {:g} to {:g} s: the nearest period's responses used",
                                     tz, grid_->tz_s.front(), grid_->tz_s.back()));
    bool extrapolated = false;
    const auto v = grid_->at(heading_rad, tz, s.hs_m, &extrapolated);
    if (!v) return std::nullopt;
    if (extrapolated)
      messages.push_back(fmt::format("moored grid: Hs above the grid's {:g} m: responses per metre of Hs held from there",
                                     grid_->hs_m.back()));
    if (c.response == operability::Response::line_utilisation) return v->line_utilisation;  // record-max
    if (c.response == operability::Response::fender_utilisation) return v->fender_utilisation;
    return record_statistic(c.statistic.statistic, v->std[static_cast<std::size_t>(c.dof)]);
  }

 private:
  std::shared_ptr<const MooredResponseGrid> grid_;
};
}  // namespace

std::shared_ptr<const operability::SeaStateModel> moored_model(std::shared_ptr<const MooredResponseGrid> grid) {
  return std::make_shared<MooredModel>(std::move(grid));
}

}  // namespace workability::mooring
