// Validation of jobs at a limit between class edges (docs/validation/job_limit_marin.md and
// docs/validation/job_limit_series.md). The tests compute the tables, check what they claim and
// hold the committed CSV files to them (WORKABILITY_UPDATE_VALIDATION=1 rewrites the files).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>

#include <fmt/format.h>
#include <tuple>

#include <unsupported/Eigen/MatrixFunctions>

#include "climate/io/climate_reader.hpp"
#include "climate/io/series_reader.hpp"
#include "climate/limit_refinement.hpp"
#include "climate/rothkopf.hpp"
#include "climate/series/series_statistics.hpp"
#include "core/csv.hpp"
#include "core/error.hpp"
#include "core/parallel.hpp"
#include "jobs/job_runs.hpp"
#include "jobs/job_weather.hpp"
#include "jobs/replay.hpp"
#include "job_fixtures.hpp"
#include "metocean_fixtures.hpp"
#include "test_support.hpp"

using namespace workability;
using namespace workability::jobs;
using workability::test::job_of;
using namespace workability::climate::series;

namespace {

// Exact job on a chain with the states below `limit` workable (classes given by lower/upper).
DurationDistribution exact_on_chain(const JobModel& model, const Eigen::MatrixXd& p, double dt,
                                    const std::vector<climate::SeaStateClass>& classes, double limit) {
  JobModel job = model;
  for (const auto& c : classes) {
    job.stop_workable.push_back(c.hs_upper_m <= limit + 1e-9);
    job.resume_workable.push_back(c.hs_upper_m <= limit + 1e-9);
  }
  const climate::MarkovChain chain{dt, p};
  return exact_distribution(job, climate::stationary_process(chain), climate::stationary_distribution(p));
}

std::vector<climate::SeaStateClass> classes_of(const std::vector<double>& lower) {
  std::vector<climate::SeaStateClass> out;
  for (std::size_t i = 0; i < lower.size(); ++i) {
    climate::SeaStateClass c;
    c.label = std::to_string(i + 1);
    c.hs_lower_m = lower[i];
    c.hs_upper_m = i + 1 < lower.size() ? lower[i + 1] : std::numeric_limits<double>::infinity();
    out.push_back(c);
  }
  return out;
}

}  // namespace

// The MARIN chain's 240 h job as a curve of the limit, 1.0..3.0 m in 0.1 m steps.
TEST(JobLimitValidation, MarinChainJobAsACurveOfTheLimit) {
  const auto c = climate::read_climate((test::source_dir() / "climates/northsea-marin1986").string());
  const climate::LimitCharacteristics ch(c.chain->transition, c.states, "marin");
  const std::size_t n = 21;
  std::vector<std::array<double, 8>> rows(n);
  parallel_for(n, 0, [&](std::size_t i) {
    const double h = 1.0 + 0.1 * static_cast<double>(i);
    const auto w = weather_at_limits(c, h, h);
    const auto plain = exact_distribution(job_on_weather(job_of(240.0), w, "t"), climate::stationary_process(w.chain),
                                          climate::stationary_distribution(w.chain.transition));
    const auto delayed = exact_distribution(job_on_weather(job_of(240.0, Penalty::restart_delay, 24.0), w, "t"),
                                            climate::stationary_process(w.chain),
                                            climate::stationary_distribution(w.chain.transition));
    const double f = ch.workable_fraction(h), periods = ch.periods_per_step(h);
    rows[i] = {h, f, f / periods * c.chain->time_step_h, mean_h(plain), quantile_h(plain, 0.9), mean_h(delayed),
               quantile_h(delayed, 0.9), delayed.mean_interruptions};
  });
  csv::Writer w({"limit_hs_m", "workable_fraction", "mean_workable_period_h", "mean_h", "p90_h", "mean_h_restart_delay_24",
                 "p90_h_restart_delay_24", "mean_interruptions_restart_delay_24"});
  for (std::size_t i = 0; i < n; ++i) {
    for (double v : rows[i]) w.cell(v);
    w.end_row();
    if (i > 0) {
      EXPECT_LE(rows[i][3], rows[i - 1][3]);
      EXPECT_LE(rows[i][5], rows[i - 1][5]);
      EXPECT_GE(rows[i][5], rows[i][3]);  // a penalty never shortens the job
    }
  }
  // Long jobs with no penalty take about work / workable fraction (ergodic work rate).
  for (const auto& r : rows) EXPECT_NEAR(r[3], 240.0 / r[1], 0.25 * 240.0 / r[1]) << r[0];
  test::check_or_update_validation_table("job_limit_marin.csv", w.text());
}

namespace {

struct Candidate {
  std::string name;
  double workable_fraction = 0.0, mean_workable_period_h = 0.0, mean_h = 0.0, p90_h = 0.0;
  bool feasible = true;
  bool has_period = true;
  std::optional<std::pair<double, double>> against_fine_edge;  ///< (mean, P90) of the fine chain at the same edge
};

Candidate make(std::string name, double f, double period_h, double mean, double p90) {
  Candidate c;
  c.name = std::move(name);
  c.workable_fraction = f;
  c.mean_workable_period_h = period_h;
  c.mean_h = mean;
  c.p90_h = p90;
  return c;
}

// The comparison of docs/validation/job_limit_series.md for one series and one limit.
std::vector<Candidate> compare_candidates(const TimeSeries& series, const std::vector<double>& coarse_edges, double limit) {
  const double dt = series.time_step_h();
  const JobModel model = job_of(240.0);
  std::vector<Candidate> out;
  // Reference: the chain counted from the series with the limit among its class edges.
  std::vector<double> fine = coarse_edges;
  fine.insert(std::upper_bound(fine.begin(), fine.end(), limit), limit);
  {
    const auto states = classify(series, fine);
    const auto chain = full_chain(total_counts(count_transitions_by_month(states)), dt, "fine").chain;
    const auto classes = classes_of(fine);
    const auto [f, n] = test::fraction_and_crossings(chain.transition, classes, limit);
    const auto d = exact_on_chain(model, chain.transition, dt, classes, limit);
    out.push_back(make("counted with the limit among the edges (reference)", f, f / n * dt, mean_h(d), quantile_h(d, 0.9)));
  }
  const auto coarse_classes = classes_of(coarse_edges);
  const auto coarse = full_chain(total_counts(count_transitions_by_month(classify(series, coarse_edges))), dt, "coarse").chain;
  const climate::LimitCharacteristics ch(coarse.transition, coarse_classes, "coarse");
  const auto refined = climate::refined_states(coarse_classes, {limit});
  std::size_t k = 0;
  while (!(coarse_classes[k].hs_upper_m > limit)) ++k;
  const double fa = ch.workable_fraction(coarse_classes[k].hs_lower_m), fb = ch.workable_fraction(coarse_classes[k].hs_upper_m);
  const double fh = ch.workable_fraction(limit), x = fh - fa;
  auto add_chain = [&](const std::string& name, const Eigen::MatrixXd& p) {
    const auto [f, n] = test::fraction_and_crossings(p, refined.states, limit);
    const auto d = exact_on_chain(model, p, dt, refined.states, limit);
    out.push_back(make(name, f, f / n * dt, mean_h(d), quantile_h(d, 0.9)));
  };
  // A: the split with the interpolated crossing rate (the method of docs/method.md).
  std::vector<std::string> notes;
  add_chain("split with the interpolated crossing rate (chosen)",
            climate::refine_transition(coarse.transition, coarse_classes, {limit}, "A", "coarse", notes));
  // B: the neutral split (entries in proportion to the masses, no exchange): N linear in F.
  {
    const double r = x / ch.stationary()(static_cast<Eigen::Index>(k));
    const double neutral = (1.0 - r) * ch.periods_per_step(coarse_classes[k].hs_lower_m) + r * ch.periods_per_step(coarse_classes[k].hs_upper_m);
    add_chain("neutral split (crossing rate linear in F)",
              climate::split_state(coarse.transition, ch.stationary(), static_cast<Eigen::Index>(k), x, neutral, "B", notes));
  }
  // C: the job's result interpolated between the bracketing edges, duration x F linear in F.
  {
    const auto da = exact_on_chain(model, coarse.transition, dt, coarse_classes, coarse_classes[k].hs_lower_m);
    const auto db = exact_on_chain(model, coarse.transition, dt, coarse_classes, coarse_classes[k].hs_upper_m);
    const double w = (fh - fa) / (fb - fa);
    auto blend = [&](double a, double b) { return ((1.0 - w) * fa * a + w * fb * b) / fh; };
    Candidate c = make("result interpolated between the edges (duration x F linear in F)", fh, 0.0,
                       blend(mean_h(da), mean_h(db)), blend(quantile_h(da, 0.9), quantile_h(db, 0.9)));
    c.has_period = false;
    out.push_back(c);
  }
  // D and E: tri-diagonal chains from the occurrences and crossing rates at all edges (the
  // coarse ones and the limit): Rothkopf's chain at the series step, and the birth-death
  // generator with the same rates sampled at the step by the matrix exponential.
  {
    const std::size_t m = refined.states.size();
    Eigen::VectorXd f(static_cast<Eigen::Index>(m)), nflux(static_cast<Eigen::Index>(m - 1));
    for (std::size_t i = 0; i < m; ++i) {
      const double lo = ch.workable_fraction(refined.states[i].hs_lower_m);
      const double hi = std::isfinite(refined.states[i].hs_upper_m) ? ch.workable_fraction(refined.states[i].hs_upper_m) : 1.0;
      f(static_cast<Eigen::Index>(i)) = hi - lo;
      if (i + 1 < m) nflux(static_cast<Eigen::Index>(i)) = ch.periods_per_step(refined.states[i].hs_upper_m);
    }
    try {
      add_chain("Rothkopf split at the series step", climate::rothkopf_chain(f, nflux, dt, "D").transition);
    } catch (const InputError&) {
      Candidate c = make("Rothkopf split at the series step", 0, 0, 0, 0);
      c.feasible = false;
      out.push_back(c);
    }
    Eigen::MatrixXd q = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(m));
    for (Eigen::Index i = 0; i + 1 < static_cast<Eigen::Index>(m); ++i) {
      q(i, i + 1) = nflux(i) / f(i);
      q(i + 1, i) = nflux(i) / f(i + 1);
    }
    for (Eigen::Index i = 0; i < q.rows(); ++i) q(i, i) = -(q.row(i).sum() - q(i, i));
    Eigen::MatrixXd p = q.exp();
    for (Eigen::Index i = 0; i < p.rows(); ++i) p.row(i) /= p.row(i).sum();
    add_chain("birth-death generator sampled at the step", p);
  }
  // How far the coarse chain itself is from the fine one where both have an edge: the same job
  // at the bracketing edges a and b (no interpolation involved).
  {
    const auto fine_states = classify(series, fine);
    const auto fine_chain = full_chain(total_counts(count_transitions_by_month(fine_states)), dt, "fine").chain;
    for (const double edge : {coarse_classes[k].hs_lower_m, coarse_classes[k].hs_upper_m}) {
      const auto dc = exact_on_chain(model, coarse.transition, dt, coarse_classes, edge);
      const auto df = exact_on_chain(model, fine_chain.transition, dt, classes_of(fine), edge);
      const auto [f, n] = test::fraction_and_crossings(coarse.transition, coarse_classes, edge);
      Candidate c = make(fmt::format("coarse chain at its edge {:g} m against the fine chain there", edge), f, f / n * dt,
                         mean_h(dc), quantile_h(dc, 0.9));
      c.against_fine_edge = {mean_h(df), quantile_h(df, 0.9)};
      out.push_back(c);
    }
  }
  // The data itself: the workable fraction and mean calm period, and the replay of the job.
  {
    const auto stats = persistence(series, {limit}, false).front();
    const auto states = classify(series, fine);
    JobModel job = model;
    for (const auto& c : classes_of(fine)) {
      job.stop_workable.push_back(c.hs_upper_m <= limit + 1e-9);
      job.resume_workable.push_back(c.hs_upper_m <= limit + 1e-9);
    }
    const auto r = replay(job, states).by_month[0];
    out.push_back(make("the series itself (replay)", stats.calm_fraction, stats.calm.mean_h, r.mean_h, quantile_h(r.distribution, 0.9)));
  }
  return out;
}

}  // namespace

TEST(JobLimitValidation, CandidatesAgainstTheChainCountedWithTheLimitAmongItsEdges) {
  WORKABILITY_REQUIRE_SHARED(test::nora3_file);
  WORKABILITY_REQUIRE_SHARED(test::era5_file);
  // 1 m classes up to the last one the series still occupies (NORA3 2000 peaks at 4.67 m).
  const std::vector<std::tuple<std::string, TimeSeries, std::vector<double>>> sites{
      {"NORA3 2000", test::read_nora3(), {0.0, 1.0, 2.0, 3.0, 4.0}},
      {"ERA5 2000-2010", test::read_era5(), {0.0, 1.0, 2.0, 3.0, 4.0, 5.0}}};
  csv::Writer w({"series", "limit_hs_m", "candidate", "workable_fraction", "mean_workable_period_h", "mean_h", "p90_h",
                 "mean_error_pct", "p90_error_pct"});
  for (const auto& [name, series, coarse] : sites)
    for (const double limit : {1.3, 1.6, 2.5}) {
      const auto rows = compare_candidates(series, coarse, limit);
      const Candidate& ref = rows.front();
      for (const auto& c : rows) {
        w.cell(name).cell(limit).cell(c.name);
        if (!c.feasible) {
          w.cell("infeasible").cell("").cell("").cell("").cell("").cell("");
        } else {
          w.cell(c.workable_fraction);
          if (c.has_period) w.cell(c.mean_workable_period_h); else w.cell("");
          const double m0 = c.against_fine_edge ? c.against_fine_edge->first : ref.mean_h;
          const double p0 = c.against_fine_edge ? c.against_fine_edge->second : ref.p90_h;
          w.cell(c.mean_h).cell(c.p90_h).cell(100.0 * (c.mean_h / m0 - 1.0)).cell(100.0 * (c.p90_h / p0 - 1.0));
        }
        w.end_row();
      }
      // The chosen method: the job's mean within 2 % of the counted chain; its P90 no further
      // from it than the coarse chain itself is from the fine one at the bracketing edges, plus
      // 2 points (the coarse chain's shorter memory is not the interpolation's to remove).
      const Candidate& chosen = rows[1];
      EXPECT_NEAR(chosen.mean_h, ref.mean_h, 0.02 * ref.mean_h) << name << " " << limit;
      double edge_deficit = 0.0;
      for (const auto& c : rows)
        if (c.against_fine_edge) edge_deficit = std::max(edge_deficit, std::abs(c.p90_h / c.against_fine_edge->second - 1.0));
      EXPECT_LE(std::abs(chosen.p90_h / ref.p90_h - 1.0), edge_deficit + 0.02) << name << " " << limit;
    }
  test::check_or_update_validation_table("job_limit_series.csv", w.text());
}
