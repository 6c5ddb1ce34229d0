#include "mooring/berth_limits.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "core/csv.hpp"
#include "core/error.hpp"
#include "core/parallel.hpp"
#include "mooring/moored_run.hpp"

namespace workability::mooring {

namespace {

/// Each criterion's measure of one run, in the order of `names` (the motions' after the four
/// berth criteria).
std::vector<double> measures(const MooredRun& run, const Berth& berth, const std::vector<std::string>& names,
                             const std::vector<MotionCriterion>& motions) {
  std::vector<double> out;
  for (const std::string& n : names) {
    double m = 0.0;
    if (n == "surge_peak_to_peak") m = run.statistics[0].max - run.statistics[0].min;
    if (n == "sway_peak_to_peak") m = run.statistics[1].max - run.statistics[1].min;
    if (n == "line_utilisation")
      for (std::size_t l = 0; l < berth.lines.size(); ++l) m = std::max(m, run.statistics[6 + l].max / run.statistics[6 + l].breaking_load);
    if (n == "fender_force")
      for (std::size_t f = 0; f < berth.fenders.size(); ++f) m = std::max(m, run.statistics[6 + berth.lines.size() + f].max);
    if (n == "fender_utilisation")  // the record's forces are in kN
      for (std::size_t f = 0; f < berth.fenders.size(); ++f)
        m = std::max(m, run.statistics[6 + berth.lines.size() + f].max * 1e3 / rated_reaction_n(berth.fenders[f]));
    out.push_back(m);
  }
  for (const MotionCriterion& mc : motions) {
    // The record's statistics are in m and deg; the criterion in m and rad.
    const double std_si = run.statistics[static_cast<std::size_t>(mc.dof)].std * (mc.dof < 3 ? 1.0 : std::numbers::pi / 180.0);
    out.push_back(record_statistic(mc.statistic, std_si));
  }
  return out;
}
}  // namespace

BerthLimits berth_limiting_hs(const hydro::HydroDB& db, const Berth& berth, const BerthCriteria& c,
                              const BerthLimitRequest& r) {
  BerthLimits out;
  std::vector<double> limit;
  auto add = [&](const std::string& name, double value) {
    if (value > 0.0) {
      out.criterion_names.push_back(name);
      limit.push_back(value);
    }
  };
  add("surge_peak_to_peak", c.max_surge_peak_to_peak_m);
  add("sway_peak_to_peak", c.max_sway_peak_to_peak_m);
  add("line_utilisation", c.max_line_utilisation);
  add("fender_force", c.max_fender_force_kn);
  add("fender_utilisation", c.max_fender_utilisation);
  const std::size_t berth_criteria = out.criterion_names.size();
  for (const MotionCriterion& m : c.motions) {
    if (!(m.limit > 0.0) || m.dof < 0 || m.dof > 5)
      throw InputError("criteria", m.name, "a motion criterion needs a DOF 0..5 and a limit > 0");
    if (m.name == "all" || std::find(out.criterion_names.begin(), out.criterion_names.end(), m.name) != out.criterion_names.end())
      throw InputError("criteria", m.name, "a criterion's name must differ from the others' and from 'all' (it names rows of limiting_hs.csv)");
    out.criterion_names.push_back(m.name);
    limit.push_back(m.limit);
  }
  if (out.criterion_names.empty()) throw InputError("criteria", "", "no berth criterion given");
  const std::vector<std::string> berth_names(out.criterion_names.begin(), out.criterion_names.begin() + static_cast<std::ptrdiff_t>(berth_criteria));
  if (c.max_line_utilisation > 0.0 && berth.lines.empty())
    throw InputError("criteria", "line utilisation", "the berth has no lines");
  if (c.max_fender_force_kn > 0.0 && berth.fenders.empty())
    throw InputError("criteria", "fender force", "the berth has no fenders");
  if (c.max_fender_utilisation > 0.0 && berth.fenders.empty())
    throw InputError("criteria", "fender utilisation", "the berth has no fenders");
  for (std::size_t k = 0; k < r.tz_s.size(); ++k)
    if (!(r.tz_s[k] > 0.0) || (k > 0 && !(r.tz_s[k] > r.tz_s[k - 1])))
      throw InputError("--tz", "", "periods must be positive and ascending");
  if (r.headings_rad.empty() || r.headings_rad.size() > max_berth_headings)
    throw InputError("--heading-deg", "", fmt::format("{} headings; give 1 to {}", r.headings_rad.size(), max_berth_headings));
  // The directions every run uses, refused before any run when the database does not hold them.
  for (double h : r.headings_rad)
    out.headings_deg.push_back(checked_run_heading(db, h, r.spreading, r.seed) * 180.0 / std::numbers::pi);

  // One search per (heading, period), the grid's periods first, then the midpoints to check.
  struct Job {
    std::size_t heading;
    double tz;
  };
  std::vector<Job> jobs;
  for (std::size_t h = 0; h < r.headings_rad.size(); ++h)
    for (double tz : r.tz_s) jobs.push_back({h, tz});
  const std::size_t grid_jobs = jobs.size();
  if (r.check_interpolation)
    for (std::size_t h = 0; h < r.headings_rad.size(); ++h)
      for (std::size_t k = 1; k < r.tz_s.size(); ++k) jobs.push_back({h, 0.5 * (r.tz_s[k - 1] + r.tz_s[k])});
  std::vector<BerthLimitCell> cells(jobs.size());
  parallel_for(jobs.size(), r.threads, [&](std::size_t j) {
    const double tz = jobs[j].tz;
    auto run_at = [&](double hs) {
      MooredSeaState sea;
      sea.hs_m = hs;
      sea.tp_s = tp_over_tz * tz;
      sea.heading_rad = r.headings_rad[jobs[j].heading];
      sea.duration_s = r.duration_s;
      sea.seed = r.seed;
      sea.second_order = r.second_order;
      sea.spreading = r.spreading;
      return measures(run_moored(db, berth, sea, 0.5), berth, berth_names, c.motions);
    };
    BerthLimitCell cell;
    cell.heading_deg = out.headings_deg[jobs[j].heading];
    cell.tz_s = tz;
    const std::vector<double> at_max = run_at(r.hs_max_m);
    for (std::size_t i = 0; i < limit.size(); ++i) {
      if (at_max[i] <= limit[i]) {
        cell.limiting_hs_m.push_back(r.hs_max_m);
        cell.capped.push_back(true);
        continue;
      }
      // The measure grows with Hs (same phases, amplitudes in proportion): bisect.
      double lo = 0.0, hi = r.hs_max_m;
      while (hi - lo > r.tolerance_m) {
        const double mid = 0.5 * (lo + hi);
        (run_at(mid)[i] <= limit[i] ? lo : hi) = mid;
      }
      cell.limiting_hs_m.push_back(lo);
      cell.capped.push_back(false);
    }
    const auto worst = std::min_element(cell.limiting_hs_m.begin(), cell.limiting_hs_m.end());
    cell.all_hs_m = *worst;
    cell.governing = out.criterion_names[static_cast<std::size_t>(worst - cell.limiting_hs_m.begin())];
    cells[j] = std::move(cell);
  });
  out.cells.assign(cells.begin(), cells.begin() + static_cast<std::ptrdiff_t>(grid_jobs));
  const std::size_t nt = r.tz_s.size();
  for (std::size_t j = grid_jobs; j < jobs.size(); ++j) {
    // Midpoint k between grid periods k - 1 and k of the same heading.
    const std::size_t h = jobs[j].heading, k = (j - grid_jobs) % (nt - 1) + 1;
    InterpolationCheck ch;
    ch.heading_deg = cells[j].heading_deg;
    ch.tz_s = cells[j].tz_s;
    ch.direct_hs_m = cells[j].all_hs_m;
    ch.interpolated_hs_m = 0.5 * (cells[h * nt + k - 1].all_hs_m + cells[h * nt + k].all_hs_m);
    out.checks.push_back(ch);
  }
  return out;
}

std::string format_berth_limiting_hs_csv(const BerthLimits& b) {
  csv::Writer w({"heading_deg", "tz_s", "criterion", "limiting_hs_m", "resume_limiting_hs_m", "status", "governing_criterion"},
                csv::Precision::engineering);
  for (const auto& c : b.cells) {
    for (std::size_t i = 0; i < b.criterion_names.size(); ++i) {
      w.cell(c.heading_deg).cell(c.tz_s).cell(b.criterion_names[i]).cell(c.limiting_hs_m[i]).cell(c.limiting_hs_m[i]);
      w.cell(c.capped[i] ? "capped" : "ok").cell(std::string_view());
      w.end_row();
    }
    const bool all_capped = std::all_of(c.capped.begin(), c.capped.end(), [](bool x) { return x; });
    w.cell(c.heading_deg).cell(c.tz_s).cell("all").cell(c.all_hs_m).cell(c.all_hs_m);
    w.cell(all_capped ? "capped" : "ok").cell(c.governing);
    w.end_row();
  }
  return w.text();
}

std::string format_interpolation_check_csv(const BerthLimits& b) {
  csv::Writer w({"heading_deg", "tz_s", "direct_limiting_hs_m", "interpolated_limiting_hs_m", "difference_m"},
                csv::Precision::engineering);
  for (const auto& c : b.checks) {
    w.cell(c.heading_deg).cell(c.tz_s).cell(c.direct_hs_m).cell(c.interpolated_hs_m).cell(c.interpolated_hs_m - c.direct_hs_m);
    w.end_row();
  }
  return w.text();
}

}  // namespace workability::mooring
