// Job costs (jobs/job_cost.hpp; docs/method.md, "Job cost") against closed forms on a two-state
// chain (calm, rough): the waiting before the start and after an interruption are geometric, so
// the cost's distribution can be enumerated exactly and set against the exact mapping of the
// duration distribution and against Monte Carlo realisations that keep waiting and interruptions.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "jobs/job_cost.hpp"
#include "jobs/job_duration.hpp"
#include "job_fixtures.hpp"

using namespace workability;

namespace {

constexpr double a = 0.3;  // P(calm -> rough) per step
constexpr double b = 0.4;  // P(rough -> calm) per step
constexpr double pi_rough = a / (a + b);

climate::SeaStateProcess two_state_chain() {
  climate::MarkovChain c;
  c.time_step_h = 1.0;
  c.transition.resize(2, 2);
  c.transition << 1 - a, a, b, 1 - b;
  return climate::stationary_process(c);
}

jobs::JobModel calm_only_job(double hours) {
  jobs::JobModel j = test::job_of(hours);
  j.stop_workable = {true, false};
  j.resume_workable = {true, false};
  return j;
}

jobs::CostRates rates() {
  jobs::CostRates r;
  r.day_rate = 24'000.0;      // 1000 per hour
  r.standby_rate = 12'000.0;  // 500 per hour
  r.mobilisation = 5'000.0;
  r.demobilisation = 3'000.0;
  return r;
}

// P(W = k) of the waiting before the start, from the stationary distribution.
double start_wait(int k) { return k == 0 ? 1.0 - pi_rough : pi_rough * std::pow(1.0 - b, k - 1) * b; }
// P(W = k) of the waiting after an interruption (k >= 1: the interrupted step is the first).
double interruption_wait(int k) { return k == 0 ? 0.0 : std::pow(1.0 - b, k - 1) * b; }

double quantile_of(const std::map<double, double>& pmf, double p) {
  double c = 0.0;
  for (const auto& [v, q] : pmf) {
    c += q;
    if (c >= p - 1e-12) return v;
  }
  return NAN;
}

double cdf_at(const std::map<double, double>& pmf, double x) {
  double c = 0.0;
  for (const auto& [v, q] : pmf)
    if (v <= x + 1e-9) c += q;
  return c;
}

}  // namespace

// One hour of work without a penalty: the cost is 8000 + 1000 + 500 W with W the geometric
// waiting before the start, so it follows the duration and is mapped exactly.
TEST(JobCost, OneStepJobMatchesTheGeometricWaitingInClosedForm) {
  const auto job = calm_only_job(1.0);
  const auto r = rates();
  ASSERT_TRUE(jobs::cost_follows_duration(r, job));
  const Eigen::Vector2d start(1.0 - pi_rough, pi_rough);
  const auto d = jobs::exact_distribution(job, two_state_chain(), start);
  const auto c = jobs::cost_from_durations(r, job, d);
  EXPECT_EQ(c.method, "from durations");
  const double base = r.fixed() + r.day_rate / 24.0;
  EXPECT_NEAR(c.mean, base + r.standby() / 24.0 * pi_rough / b, 1e-6);
  // P50: W = 0 already has probability 1 - pi_rough > 0.5; P90: the first k with
  // P(W <= k) = 1 - pi_rough (1 - b)^k >= 0.9.
  ASSERT_GT(1.0 - pi_rough, 0.5);
  EXPECT_DOUBLE_EQ(jobs::quantile(c, 0.5), base);
  const int k90 = static_cast<int>(std::ceil(std::log(0.1 / pi_rough) / std::log(1.0 - b)));
  EXPECT_DOUBLE_EQ(jobs::quantile(c, 0.9), base + r.standby() / 24.0 * k90);
  for (std::size_t i = 0; i < c.value.size(); ++i) {
    const int w = static_cast<int>(std::lround((c.value[i] - base) / (r.standby() / 24.0)));
    EXPECT_NEAR(c.probability[i], start_wait(w), 1e-12) << "waiting " << w << " h";
  }
}

// Two hours of work with a cost per interruption: the cost depends on the waiting and the
// interruption, not on the duration alone. Mean exact from the exact engine's expectations;
// P50 and P90 from Monte Carlo against the enumerated distribution.
TEST(JobCost, InterruptionCostsByMonteCarloMatchTheEnumeratedDistribution) {
  const auto job = calm_only_job(2.0);
  auto r = rates();
  r.per_interruption = 2'000.0;
  ASSERT_FALSE(jobs::cost_follows_duration(r, job));
  EXPECT_THROW((void)jobs::cost_from_durations(r, job, {}), std::logic_error);
  const double hourly = r.standby() / 24.0;
  const double base = r.fixed() + r.day_rate / 24.0 * 2.0;
  // cost = base + 500 (W1 + W2) + 2000 N: the second step is interrupted with probability a.
  std::map<double, double> pmf;
  for (int i = 0; i < 400; ++i) {
    pmf[base + hourly * i] += start_wait(i) * (1.0 - a);
    for (int j = 1; j < 400; ++j) pmf[base + hourly * (i + j) + r.per_interruption] += start_wait(i) * a * interruption_wait(j);
  }
  const double mean = base + hourly * (pi_rough / b + a / b) + r.per_interruption * a;

  const Eigen::Vector2d start(1.0 - pi_rough, pi_rough);
  const auto exact = jobs::exact_distribution(job, two_state_chain(), start);
  EXPECT_NEAR(exact.mean_waiting_h, pi_rough / b + a / b, 1e-9);
  EXPECT_NEAR(exact.mean_interruptions, a, 1e-9);
  EXPECT_NEAR(jobs::mean_cost(r, job, exact), mean, 1e-6);

  jobs::SimulationOptions o;
  o.realisations = 200'000;
  o.keep_outcomes = true;
  const auto sim = jobs::simulate(job, two_state_chain(), start, o);
  ASSERT_EQ(sim.outcomes.size(), o.realisations);
  const auto c = jobs::cost_from_outcomes(r, job, sim.outcomes, 1.0);
  EXPECT_EQ(c.method, "monte-carlo");
  // The Monte Carlo mean within 4 standard errors of the closed form.
  double var = 0.0;
  for (const auto& [v, p] : pmf) var += p * (v - mean) * (v - mean);
  EXPECT_NEAR(c.mean, mean, 4.0 * std::sqrt(var / static_cast<double>(o.realisations)));
  for (const double p : {0.5, 0.9}) {
    const double q = quantile_of(pmf, p);
    // The level is not within sampling noise of a jump of the CDF, so the sample must find q.
    ASSERT_GT(cdf_at(pmf, q) - p, 0.005);
    ASSERT_LT(cdf_at(pmf, q - 1.0) - p, -0.005);
    EXPECT_DOUBLE_EQ(jobs::quantile(c, p), q) << "P" << 100 * p;
  }
}

TEST(JobCost, TheStandbyRateDefaultsToTheDayRateAndNegativeAmountsAreRefused) {
  jobs::CostRates r;
  r.day_rate = 1000.0;
  EXPECT_EQ(r.standby(), 1000.0);
  EXPECT_TRUE(jobs::validate(r).empty());
  r.day_rate = -1.0;
  const auto e = jobs::validate(r);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e.front(), "day_rate = -1 violates: a finite amount >= 0");
  // With the standby rate equal to the day rate the cost follows the duration even with a penalty.
  r.day_rate = 1000.0;
  auto job = test::job_of(10.0, jobs::Penalty::restart_delay, 2.0);
  EXPECT_TRUE(jobs::cost_follows_duration(r, job));
  r.standby_rate = 500.0;
  EXPECT_FALSE(jobs::cost_follows_duration(r, job));
  EXPECT_DOUBLE_EQ(jobs::cost_of(r, 10.0, 4.0, 2.0, 1.0), 1000.0 / 24.0 * 12.0 + 500.0 / 24.0 * 4.0);
}

TEST(JobCost, AMixtureWeighsValuesAndMeans) {
  jobs::CostDistribution x, y;
  x.value = {10.0, 20.0};
  x.probability = {0.5, 0.5};
  x.mean = 15.0;
  y.value = {20.0, 40.0};
  y.probability = {0.5, 0.5};
  y.mean = 30.0;
  const auto m = jobs::mixture({x, y}, {0.75, 0.25});
  ASSERT_EQ(m.value.size(), 3u);
  EXPECT_DOUBLE_EQ(m.probability[0], 0.375);
  EXPECT_DOUBLE_EQ(m.probability[1], 0.5);
  EXPECT_DOUBLE_EQ(m.probability[2], 0.125);
  EXPECT_DOUBLE_EQ(m.mean, 18.75);
  EXPECT_DOUBLE_EQ(jobs::quantile(m, 0.5), 20.0);
  EXPECT_DOUBLE_EQ(jobs::quantile(m, 0.9), 40.0);
}

TEST(JobDuration, AMixtureOfDistributionsOnOneGridMixesPmfAndExpectations) {
  jobs::DurationDistribution x, y;
  x.time_step_h = y.time_step_h = 2.0;
  x.pmf = {1.0};
  x.mean_waiting_h = 0.0;
  y.pmf = {0.0, 0.0, 1.0};
  y.mean_waiting_h = 4.0;
  const auto m = jobs::mixture({x, y}, {0.5, 0.5});
  ASSERT_EQ(m.pmf.size(), 3u);
  EXPECT_DOUBLE_EQ(jobs::mean_h(m), 0.5 * 2.0 + 0.5 * 6.0);
  EXPECT_DOUBLE_EQ(m.mean_waiting_h, 2.0);
  y.shortfall_h = 1.0;
  EXPECT_THROW((void)jobs::mixture({x, y}, {0.5, 0.5}), std::invalid_argument);
}
