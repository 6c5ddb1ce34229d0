// Jobs at a limiting Hs between a chain's class edges (docs/method.md, "Limits between class
// edges"): the refined chain keeps the original chain, hits its targets, reproduces the edge
// answers, and gives a job duration that follows the limit continuously and monotonically.
#include <gtest/gtest.h>

#include <cmath>

#include "climate/io/climate_reader.hpp"
#include "climate/limit_refinement.hpp"
#include "climate/rothkopf.hpp"
#include "core/parallel.hpp"
#include "jobs/job_runs.hpp"
#include "jobs/job_weather.hpp"
#include "job_fixtures.hpp"
#include "test_support.hpp"

using namespace workability;
using namespace workability::jobs;
using workability::test::job_of;

namespace {

climate::Climate marin() { return climate::read_climate((test::source_dir() / "climates/northsea-marin1986").string()); }

DurationDistribution exact_on(const JobModel& model, const JobWeather& w) {
  const JobModel job = job_on_weather(model, w, "test");
  return exact_distribution(job, climate::stationary_process(w.chain), climate::stationary_distribution(w.chain.transition));
}

// The refined matrix summed over the refined states of each original class.
Eigen::MatrixXd lumped(const Eigen::MatrixXd& q, const std::vector<std::size_t>& origin, Eigen::Index n) {
  Eigen::MatrixXd p = Eigen::MatrixXd::Zero(n, n);
  std::vector<int> count(static_cast<std::size_t>(n), 0);
  for (Eigen::Index i = 0; i < q.rows(); ++i) {
    const auto oi = static_cast<Eigen::Index>(origin[static_cast<std::size_t>(i)]);
    Eigen::VectorXd row = Eigen::VectorXd::Zero(n);
    for (Eigen::Index j = 0; j < q.cols(); ++j) row(static_cast<Eigen::Index>(origin[static_cast<std::size_t>(j)])) += q(i, j);
    // Every refined state of a class must leave it alike (lumpability): compare with the first.
    if (count[static_cast<std::size_t>(oi)]++ == 0) p.row(oi) = row.transpose();
    else EXPECT_LT((p.row(oi) - row.transpose()).cwiseAbs().maxCoeff(), 1e-13) << "refined state " << i;
  }
  return p;
}

}  // namespace

TEST(JobLimit, RefinedChainLumpsBackToTheOriginalChain) {
  const auto c = marin();
  const Eigen::MatrixXd& p = c.chain->transition;
  for (const auto& limits : {std::vector<double>{1.63, 1.2}, std::vector<double>{2.5, 1.5}, std::vector<double>{0.4, 0.3},
                             std::vector<double>{7.6, 7.2}}) {
    std::vector<std::string> notes;
    const Eigen::MatrixXd q = climate::refine_transition(p, c.states, limits, "test", "test", notes);
    const auto refined = climate::refined_states(c.states, limits);
    ASSERT_EQ(q.rows(), static_cast<Eigen::Index>(refined.states.size()));
    EXPECT_LT((q.rowwise().sum().array() - 1.0).abs().maxCoeff(), 1e-13);
    EXPECT_GE(q.minCoeff(), 0.0);
    EXPECT_LT((lumped(q, refined.original_state, p.rows()) - p).cwiseAbs().maxCoeff(), 1e-13) << limits[0];
    // Occurrences and crossing rates at every original limit are those of the original chain.
    const climate::LimitCharacteristics original(p, c.states, "test");
    for (std::size_t k = 1; k < c.states.size(); ++k) {
      const double edge = c.states[k].hs_lower_m;
      const auto [below, crossing] = test::fraction_and_crossings(q, refined.states, edge);
      EXPECT_NEAR(below, original.workable_fraction(edge), 1e-12) << "edge " << edge;
      EXPECT_NEAR(crossing, original.periods_per_step(edge), 1e-12) << "edge " << edge;
    }
  }
}

TEST(JobLimit, RefinedChainHasTheInterpolatedOccurrenceAndCrossingRateAtTheCut) {
  const auto c = marin();
  const climate::LimitCharacteristics ch(c.chain->transition, c.states, "test");
  for (const double h : {0.5, 1.06, 1.63, 2.17, 3.4, 6.9}) {
    std::vector<std::string> notes;
    const Eigen::MatrixXd q = climate::refine_transition(c.chain->transition, c.states, {h}, "test", "test", notes);
    EXPECT_TRUE(notes.empty()) << h << ": " << (notes.empty() ? "" : notes.front());
    const auto refined = climate::refined_states(c.states, {h});
    const auto [below, crossing] = test::fraction_and_crossings(q, refined.states, h);
    EXPECT_NEAR(below, ch.workable_fraction(h), 1e-12) << h;
    EXPECT_NEAR(crossing, ch.periods_per_step(h), 1e-12) << h;
  }
}

TEST(JobLimit, CharacteristicsAreExactAtTheEdgesAndMonotoneBetween) {
  const auto c = marin();
  const climate::LimitCharacteristics ch(c.chain->transition, c.states, "test");
  const auto edges = climate::threshold_characteristics(*c.chain);
  for (const auto& e : edges) {
    const double h = c.states[e.threshold_state].hs_lower_m;
    EXPECT_NEAR(ch.workable_fraction(h), e.workable_fraction, 1e-12);
    EXPECT_NEAR(ch.periods_per_step(h), e.workable_periods_per_step, 1e-12);
  }
  double previous = 0.0;
  for (double h = 0.01; h < 10.0; h += 0.01) {
    const double f = ch.workable_fraction(h);
    EXPECT_GE(f, previous - 1e-15) << h;
    EXPECT_LE(f, 1.0);
    EXPECT_GE(ch.periods_per_step(h), 0.0);
    previous = f;
  }
}

TEST(JobLimit, LimitOnAClassEdgeGivesTheStatesAnswerExactly) {
  const auto c = marin();
  for (const auto& model : {job_of(240.0), job_of(240.0, Penalty::restart_delay, 24.0), job_of(100.0, Penalty::lost_work, 12.0)}) {
    for (std::size_t k = 1; k <= 3; ++k) {
      const double h = static_cast<double>(k);  // 1 m classes: the edge above state k
      const auto at_states = exact_on(model, weather_on_states(c, k, k, false));
      const auto at_limit = exact_on(model, weather_at_limits(c, h, h));
      EXPECT_EQ(mean_h(at_states), mean_h(at_limit)) << k;
      EXPECT_EQ(quantile_h(at_states, 0.9), quantile_h(at_limit, 0.9)) << k;
      // Stop and resume limits on different edges.
      if (k >= 2) {
        const auto a = exact_on(model, weather_on_states(c, k, k - 1, false));
        const auto b = exact_on(model, weather_at_limits(c, h, h - 1.0));
        EXPECT_EQ(mean_h(a), mean_h(b)) << k;
      }
      // Continuity: just above and below the edge within 0.5 %.
      for (const double d : {-1e-3, 1e-3}) {
        const double m = mean_h(exact_on(model, weather_at_limits(c, h + d, h + d)));
        EXPECT_NEAR(m, mean_h(at_states), 0.005 * mean_h(at_states)) << h + d;
      }
    }
  }
}

TEST(JobLimit, MeanDurationFallsSmoothlyWithTheLimitOnTheMarinChain) {
  const auto c = marin();
  for (const auto& model : {job_of(240.0), job_of(240.0, Penalty::restart_delay, 24.0)}) {
    std::vector<double> mean(301);
    parallel_for(mean.size(), 0, [&](std::size_t i) {
      const double h = 0.01 * static_cast<double>(100 + i);
      mean[i] = mean_h(exact_on(model, weather_at_limits(c, h, h)));
    });
    double worst_step = 0.0, worst_at = 0.0;
    for (std::size_t i = 1; i < mean.size(); ++i) {
      const double h = 0.01 * static_cast<double>(100 + i);
      EXPECT_LE(mean[i], mean[i - 1] * (1.0 + 1e-12)) << "H = " << h;
      const double step = std::abs(mean[i] - mean[i - 1]) / mean[i - 1];
      if (step > worst_step) worst_step = step, worst_at = h;
    }
    EXPECT_LE(worst_step, 0.03) << "at H = " << worst_at;
    std::printf("penalty %s: largest change of the mean per 0.01 m: %.2f %% at %.2f m\n", to_string(model.penalty),
                100.0 * worst_step, worst_at);
  }
}

TEST(JobLimit, ResumeLimitBetweenEdgesShortensTheJobMonotonically) {
  const auto c = marin();
  const auto model = job_of(240.0, Penalty::restart_delay, 24.0);
  double previous = std::numeric_limits<double>::infinity();
  for (double h2 = 0.5; h2 <= 2.4 + 1e-9; h2 += 0.05) {
    const double m = mean_h(exact_on(model, weather_at_limits(c, 2.4, h2)));
    EXPECT_LE(m, previous * (1.0 + 1e-12)) << h2;
    previous = m;
  }
}

TEST(JobLimit, ExactAgreesWithMonteCarloOnTheRefinedChain) {
  const auto c = marin();
  const auto w = weather_at_limits(c, 1.63, 1.31);
  const auto model = job_on_weather(job_of(240.0, Penalty::restart_delay, 24.0), w, "test");
  const auto process = climate::stationary_process(w.chain);
  const Eigen::VectorXd start = climate::stationary_distribution(w.chain.transition);
  const auto exact = exact_distribution(model, process, start);
  SimulationOptions so;
  so.realisations = 200'000;
  so.seed = 11;
  const auto mc = simulate(model, process, start, so);
  EXPECT_NEAR(mc.mean_h, mean_h(exact), 3.0 * mc.standard_error_h);
  EXPECT_NEAR(quantile_h(mc.distribution, 0.9), quantile_h(exact, 0.9), 0.02 * quantile_h(exact, 0.9));
}

TEST(JobLimit, MonthlyChainsAreRefinedMonthByMonthAndLumpBackExactly) {
  auto c = marin();
  // Twelve different chains: MARIN's matrix made more persistent month by month.
  climate::MonthlyChains m;
  m.time_step_h = 2.0;
  m.origin = "test";
  const Eigen::Index n = c.chain->transition.rows();
  for (int k = 0; k < 12; ++k) {
    const double a = 0.03 * k;
    m.transition[static_cast<std::size_t>(k)] = (1.0 - a) * c.chain->transition + a * Eigen::MatrixXd::Identity(n, n);
  }
  c.monthly = m;
  const auto w = weather_at_limits(c, 1.7, 1.4, true);
  ASSERT_TRUE(w.monthly);
  const auto refined = climate::refined_states(c.states, {1.7, 1.4});
  for (std::size_t k = 0; k < 12; ++k)
    EXPECT_LT((lumped(w.monthly->transition[k], refined.original_state, n) - m.transition[k]).cwiseAbs().maxCoeff(), 1e-13) << k;
  // On class edges the seasonal job is the unrefined one, start month by start month.
  JobRequest request;
  request.start_months = {1, 6, 11};
  const Progress quiet{true};
  const auto model = job_of(240.0, Penalty::restart_delay, 24.0);
  const auto on_states = weather_on_states(c, 2, 1, false);
  const auto at_edges = weather_at_limits(c, 2.0, 1.0, true);
  const auto a = run_job(job_on_weather(model, on_states, "t"), on_states, request, quiet, "t");
  const auto b = run_job(job_on_weather(model, at_edges, "t"), at_edges, request, quiet, "t");
  ASSERT_EQ(a.size(), 3u);
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].mean_h, b[i].mean_h) << i;
  // Between the edges, every start month's job lies between the bracketing edges' jobs.
  const auto lower = weather_on_states(c, 1, 1, false), upper = weather_on_states(c, 2, 2, false);
  const auto mid = weather_at_limits(c, 1.5, 1.5, true);
  const auto rl = run_job(job_on_weather(model, lower, "t"), lower, request, quiet, "t");
  const auto ru = run_job(job_on_weather(model, upper, "t"), upper, request, quiet, "t");
  const auto rm = run_job(job_on_weather(model, mid, "t"), mid, request, quiet, "t");
  for (std::size_t i = 0; i < rm.size(); ++i) {
    EXPECT_LT(rm[i].mean_h, rl[i].mean_h) << i;
    EXPECT_GT(rm[i].mean_h, ru[i].mean_h) << i;
  }
}
