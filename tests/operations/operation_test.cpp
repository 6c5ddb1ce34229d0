// Operations made of steps (docs/method.md, "Operations made of steps"): each method held to
// a closed form, to the jobs engine, to another method or to an independent count.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include <fmt/format.h>

#include "climate/io/climate_reader.hpp"
#include "climate/series/series_statistics.hpp"
#include "jobs/job_duration.hpp"
#include "jobs/replay.hpp"
#include "jobs/seasonal_start.hpp"
#include "metocean_fixtures.hpp"
#include "operations/operation.hpp"
#include "operations/operation_engine.hpp"
#include "operations/operation_runs.hpp"
#include "operations/operation_weather.hpp"
#include "operations/step_limits.hpp"
#include "test_support.hpp"

using namespace workability;
using namespace workability::operations;

namespace {

climate::Climate marin() { return climate::read_climate((test::source_dir() / "climates/northsea-marin1986").string()); }

OperationStep interruptible(std::string name, double hours, double limit, jobs::PenaltyRule penalty = {}) {
  OperationStep s;
  s.name = std::move(name);
  s.kind = StepKind::interruptible;
  s.hours = hours;
  s.limit_hs_m = limit;
  s.resume_hs_m = limit;
  s.penalty = penalty;
  return s;
}

OperationStep window(std::string name, double hours, double contingency, double limit, double alpha = 1.0) {
  OperationStep s;
  s.name = std::move(name);
  s.kind = StepKind::window;
  s.hours = hours;
  s.contingency_h = contingency;
  s.limit_hs_m = limit;
  s.alpha = alpha;
  return s;
}

OperationStep wait(std::string name, double hours) {
  OperationStep s;
  s.name = std::move(name);
  s.kind = StepKind::wait;
  s.hours = hours;
  return s;
}

// The shipped example (operations/three-step-example.toml; docs/validation/operation_three_step_era5.md):
// 12 h set-up (2.5 m), a 24 h window step with 6 h contingency at 1.5 m, 48 h of work (2.0 m).
Operation three_step() { return read_operation((test::source_dir() / "operations/three-step-example.toml").string()); }

// A weather of two states on a chain: state 0 (Hs 0-1 m) workable at 1 m, state 1 not.
OperationWeather two_state(double a, double b, double dt) {
  OperationWeather w;
  w.chain.time_step_h = dt;
  w.chain.transition.resize(2, 2);
  w.chain.transition << 1 - a, a, b, 1 - b;
  climate::SeaStateClass lo, hi;
  lo.hs_lower_m = 0.0;
  lo.hs_upper_m = 1.0;
  hi.hs_lower_m = 1.0;
  w.states = {lo, hi};
  return w;
}

struct Stationary {
  climate::SeaStateProcess process;
  Eigen::VectorXd start;
};
Stationary stationary(const OperationWeather& w) {
  return {climate::stationary_process(w.chain), climate::stationary_distribution(w.chain.transition)};
}

}  // namespace

TEST(Operation, OneInterruptibleStepIsTheJobExactly) {
  const auto c = marin();
  for (const jobs::PenaltyRule penalty : {jobs::PenaltyRule{}, jobs::PenaltyRule{jobs::Penalty::lost_work, 8.0},
                                          jobs::PenaltyRule{jobs::Penalty::restart_delay, 6.0}}) {
    Operation op;
    op.steps = {interruptible("work", 240, 2.5, penalty)};
    const OperationWeather w = weather_at_limits(c, operation_limits(op), false);
    const OperationOnStates on = on_states(op, w, "test");
    const auto [process, start] = stationary(w);
    const OperationDistribution d = exact_distribution(on, process, start, WindowRule::current_state, current_state_starts(on, process, "test"));
    // The job engine step by step, as the operation engine goes (level passages agree to 1e-14).
    jobs::ExactOptions by_steps;
    by_steps.algorithm = jobs::ExactAlgorithm::time_steps;
    const jobs::DurationDistribution job = jobs::exact_distribution(on.steps[0].job, process, start, by_steps);
    ASSERT_EQ(d.completed.pmf.size(), job.pmf.size());
    double worst = 0.0;
    for (std::size_t k = 0; k < job.pmf.size(); ++k) worst = std::max(worst, std::abs(d.completed.pmf[k] - job.pmf[k]));
    EXPECT_LT(worst, 1e-15) << jobs::to_string(penalty.kind);
    EXPECT_NEAR(d.mean_waiting_h, job.mean_waiting_h, 1e-9 * job.mean_waiting_h);
    EXPECT_NEAR(d.mean_penalty_h, job.mean_penalty_h, 1e-9 * (1.0 + job.mean_penalty_h));
    EXPECT_NEAR(d.mean_interruptions, job.mean_interruptions, 1e-9 * (1.0 + job.mean_interruptions));
    EXPECT_DOUBLE_EQ(jobs::mean_h(conditional(d)), jobs::mean_h(job));
  }
}

TEST(Operation, OneInterruptibleStepReplaysAsTheJob) {
  WORKABILITY_REQUIRE_SHARED(test::nora3_file);
  const auto series = test::read_nora3();
  Operation op;
  op.steps = {interruptible("work", 72, 1.5, jobs::PenaltyRule{jobs::Penalty::lost_work, 12.0})};
  const OperationWeather w = weather_from_series(series, {0.0, 1.0, 2.0, 3.0}, operation_limits(op), false, "NORA3");
  const OperationOnStates on = on_states(op, w, "test");
  const auto r = replay(on, *w.history, 1);
  const jobs::ReplayResult job = jobs::replay(on.steps[0].job, *w.history);
  for (std::size_t m = 0; m < 13; ++m) {
    EXPECT_EQ(r[m].starts, job.by_month[m].starts) << m;
    EXPECT_EQ(r[m].censored, job.by_month[m].censored) << m;
    EXPECT_NEAR(r[m].mean_h, job.by_month[m].mean_h, 1e-12 * job.by_month[m].mean_h) << m;
    const auto& a = r[m].distribution.completed.pmf;
    const auto& b = job.by_month[m].distribution.pmf;
    ASSERT_EQ(a.size(), b.size()) << m;
    for (std::size_t k = 0; k < a.size(); ++k) EXPECT_NEAR(a[k], b[k], 1e-15) << m << " " << k;
    EXPECT_NEAR(r[m].distribution.mean_penalty_h, job.by_month[m].distribution.mean_penalty_h, 1e-9) << m;
  }
}

// A window step of n steps on a two-state chain (state 0 within the limit): with a threshold
// every state 0 passes, the current-state rule starts in every state 0, and the step ends at
// the first run of n workable steps. Waiting for such a run has a closed form (a renewal
// argument): from a step in state 0, m0 = n q^(n-1) + sum_{j=1}^{n-1} q^(j-1) a (j + m1), and
// from state 1, m1 = 1/b + m0, with q = 1 - a.
TEST(Operation, WindowStepOnTwoStateChainMatchesTheClosedForm) {
  const double a = 0.08, b = 0.2, dt = 2.0;
  const OperationWeather w = two_state(a, b, dt);
  for (const long n : {1L, 4L, 12L}) {
    Operation op;
    op.window_min_probability = 1e-6;
    op.steps = {window("lift", static_cast<double>(n) * dt, 6.0, 1.0)};
    const OperationOnStates on = on_states(op, w, "test");
    const auto [process, start] = stationary(w);
    jobs::ExactOptions eo;
    eo.tail_tolerance = 1e-15;  // the mean below is not truncated
    const OperationDistribution d = exact_distribution(on, process, start, WindowRule::current_state, current_state_starts(on, process, "test"), eo);
    const double q = 1.0 - a;
    double sum_p = 0.0, sum_jp = 0.0;
    for (long j = 1; j < n; ++j) {
      sum_p += std::pow(q, j - 1) * a;
      sum_jp += static_cast<double>(j) * std::pow(q, j - 1) * a;
    }
    const double qn = std::pow(q, n - 1);
    // m0 = n q^(n-1) + sum_jp + sum_p (1/b + m0)
    const double m0 = (static_cast<double>(n) * qn + sum_jp + sum_p / b) / (1.0 - sum_p);
    const double m1 = 1.0 / b + m0;
    const double pi0 = b / (a + b);
    const double mean_steps = pi0 * m0 + (1.0 - pi0) * m1;
    EXPECT_NEAR(jobs::mean_h(conditional(d)), mean_steps * dt, 1e-9 * mean_steps * dt) << n;
    // The shortest duration: started in state 0 and never cut: P = pi0 q^(n-1).
    EXPECT_NEAR(d.completed.pmf[static_cast<std::size_t>(n - 1)], pi0 * qn, 1e-14) << n;
    EXPECT_LT(d.completed.tail_mass, 1e-15);
  }
}

// With a perfect forecast the step starts at the first run of n_R workable steps and ends
// n_P steps later: its duration is the n_R-run waiting time less the contingency.
TEST(Operation, PerfectForecastWindowIsTheRunWaitingTimeLessTheContingency) {
  const double a = 0.08, b = 0.2, dt = 2.0;
  const OperationWeather w = two_state(a, b, dt);
  const long np = 6, nc = 3, nr = np + nc;
  // The closed form of the test above, for runs of n_R.
  const double q = 1.0 - a;
  double sum_p = 0.0, sum_jp = 0.0;
  for (long j = 1; j < nr; ++j) {
    sum_p += std::pow(q, j - 1) * a;
    sum_jp += static_cast<double>(j) * std::pow(q, j - 1) * a;
  }
  const double m0 = (static_cast<double>(nr) * std::pow(q, nr - 1) + sum_jp + sum_p / b) / (1.0 - sum_p);
  const double pi0 = b / (a + b);
  const double expected = (pi0 * m0 + (1.0 - pi0) * (1.0 / b + m0) - static_cast<double>(nc)) * dt;
  Operation op;
  op.window_rule = WindowRule::perfect_forecast;
  op.steps = {window("lift", static_cast<double>(np) * dt, static_cast<double>(nc) * dt, 1.0)};
  const OperationOnStates on = on_states(op, w, "test");
  const auto [process, start] = stationary(w);
  jobs::SimulationOptions so;
  so.realisations = 200'000;
  const OperationSimulation s = simulate(on, process, start, WindowRule::perfect_forecast, {}, so);
  EXPECT_NEAR(s.mean_h, expected, 3.0 * s.standard_error_h) << "expected " << expected;
  // The exact method, deciding through what it learns of the weather ahead, meets it to round-off.
  jobs::ExactOptions eo;
  eo.tail_tolerance = 1e-15;
  const OperationDistribution d = exact_distribution(on, process, start, WindowRule::perfect_forecast, {}, eo);
  EXPECT_NEAR(jobs::mean_h(conditional(d)), expected, 1e-9 * expected);
  EXPECT_NEAR(d.mean_waiting_h, expected - static_cast<double>(np) * dt, 1e-9 * expected);
  // The shortest duration: a window of n_R from the start.
  EXPECT_NEAR(d.completed.pmf[static_cast<std::size_t>(np - 1)], pi0 * std::pow(q, nr - 1), 1e-14);
  EXPECT_EQ(s.distribution.failed, 0.0);
  EXPECT_EQ(s.distribution.mean_penalty_h, 0.0);  // a perfect forecast never starts a window it cannot finish
}

TEST(Operation, ExactAndMonteCarloAgreeOnTheThreeStepExample) {
  const auto c = marin();
  for (const CutOff cut : {CutOff::restart, CutOff::fail}) {
    Operation op = three_step();
    op.cut_off = cut;
    op.steps.push_back(wait("demobilise", 10));
    op.steps[2].penalty = {jobs::Penalty::restart_delay, 4.0};
    const OperationWeather w = weather_at_limits(c, operation_limits(op), false);
    const OperationOnStates on = on_states(op, w, "test");
    const auto [process, start] = stationary(w);
    const StartTable starts = current_state_starts(on, process, "test");
    const OperationDistribution d = exact_distribution(on, process, start, WindowRule::current_state, starts);
    jobs::SimulationOptions so;
    so.realisations = 100'000;
    const OperationSimulation s = simulate(on, process, start, WindowRule::current_state, starts, so);
    const auto exact = conditional(d), mc = conditional(s.distribution);
    const double mean = jobs::mean_h(exact);
    EXPECT_NEAR(s.mean_h, mean, 3.0 * s.standard_error_h) << to_string(cut);
    EXPECT_NEAR(jobs::quantile_h(mc, 0.9), jobs::quantile_h(exact, 0.9), 0.02 * jobs::quantile_h(exact, 0.9)) << to_string(cut);
    const double n = static_cast<double>(s.realisations);
    EXPECT_NEAR(s.distribution.failed, d.failed, 3.0 * std::sqrt(d.failed * (1 - d.failed) / n) + 1e-12) << to_string(cut);
    for (std::size_t k = 0; k < op.steps.size(); ++k)
      EXPECT_NEAR(s.distribution.mean_step_h[k], d.mean_step_h[k], 0.03 * d.mean_step_h[k] + 0.5) << k;
    if (cut == CutOff::restart) {
      // Every realisation completes: elapsed = planned + waiting + penalty, and the steps'
      // times add up to the duration.
      EXPECT_EQ(d.failed, 0.0);
      EXPECT_NEAR(mean, op.planned_h() + d.mean_waiting_h + d.mean_penalty_h, 1e-6 * mean);
      EXPECT_NEAR(std::accumulate(d.mean_step_h.begin(), d.mean_step_h.end(), 0.0), mean, 1e-6 * mean);
      EXPECT_GT(d.mean_interruptions, 0.0);
    } else {
      EXPECT_GT(d.failed, 0.01);
    }
  }
}

// The perfect forecast, exact and by Monte Carlo: the three-step example, and two window steps
// in a row whose conditions on the weather ahead overlap (the second starts within the first's
// contingency, so what is known ahead combines).
TEST(Operation, PerfectForecastExactAgreesWithMonteCarlo) {
  const auto c = marin();
  Operation overlap;
  overlap.window_rule = WindowRule::perfect_forecast;
  overlap.steps = {interruptible("set-up", 6, 2.5), window("lift", 6, 8, 2.0), window("lower", 4, 10, 1.5),
                   interruptible("finish", 12, 2.0)};
  Operation example = three_step();
  example.window_rule = WindowRule::perfect_forecast;
  for (const Operation& op : {example, overlap}) {
    const OperationWeather w = weather_at_limits(c, operation_limits(op), false);
    const OperationOnStates on = on_states(op, w, "test");
    const auto [process, start] = stationary(w);
    const OperationDistribution d = exact_distribution(on, process, start, WindowRule::perfect_forecast, {});
    jobs::SimulationOptions so;
    so.realisations = 100'000;
    const OperationSimulation s = simulate(on, process, start, WindowRule::perfect_forecast, {}, so);
    const auto exact = conditional(d), mc = conditional(s.distribution);
    const double mean = jobs::mean_h(exact);
    EXPECT_NEAR(s.mean_h, mean, 3.0 * s.standard_error_h) << op.steps.size();
    EXPECT_NEAR(jobs::quantile_h(mc, 0.9), jobs::quantile_h(exact, 0.9), 0.02 * jobs::quantile_h(exact, 0.9)) << op.steps.size();
    EXPECT_NEAR(jobs::quantile_h(mc, 0.5), jobs::quantile_h(exact, 0.5), 0.02 * jobs::quantile_h(exact, 0.5)) << op.steps.size();
    EXPECT_NEAR(mean, op.planned_h() + d.mean_waiting_h + d.mean_penalty_h, 1e-6 * mean);
    EXPECT_NEAR(s.distribution.mean_waiting_h, d.mean_waiting_h, 0.03 * d.mean_waiting_h);
    for (std::size_t k = 0; k < op.steps.size(); ++k)
      EXPECT_NEAR(s.distribution.mean_step_h[k], d.mean_step_h[k], 0.03 * d.mean_step_h[k] + 0.5) << k;
    EXPECT_EQ(d.failed, 0.0);
    EXPECT_NEAR(d.mean_penalty_h, 0.0, 1e-12);
  }
}

// The current-state rule on a seasonal process: each month's decisions from its own matrix.
TEST(Operation, ExactAndMonteCarloAgreeOnMonthlyChains) {
  const auto c = climate::read_climate((test::source_dir() / "climates/northsea-nora3-2000").string());
  const Operation op = three_step();
  const OperationWeather w = weather_at_limits(c, operation_limits(op), true);
  const OperationOnStates on = on_states(op, w, "test");
  for (unsigned month : {1u, 7u}) {
    const auto process = climate::monthly_process(*w.monthly, month, 1);
    const Eigen::VectorXd start = jobs::month_start_probability(*w.monthly, month);
    const StartTable starts = current_state_starts(on, process, "test");
    for (const WindowRule rule : {WindowRule::current_state, WindowRule::perfect_forecast}) {
      const auto d = conditional(exact_distribution(on, process, start, rule, starts));
      jobs::SimulationOptions so;
      so.realisations = 50'000;
      const OperationSimulation s = simulate(on, process, start, rule, starts, so);
      EXPECT_NEAR(s.mean_h, jobs::mean_h(d), 3.0 * s.standard_error_h) << month << " " << to_string(rule);
      EXPECT_NEAR(jobs::quantile_h(conditional(s.distribution), 0.9), jobs::quantile_h(d, 0.9), 0.02 * jobs::quantile_h(d, 0.9))
          << month << " " << to_string(rule);
    }
  }
}

// Replay of a window step on the NORA3 2000 hourly series, against a count written here: from
// each start, wait for the first unbroken T_R = 30 h below 1.5 m, then work 24 h.
TEST(Operation, ReplayedWindowStepMatchesAnIndependentCountOnNora3) {
  WORKABILITY_REQUIRE_SHARED(test::nora3_file);
  const auto series = test::read_nora3();
  Operation op;
  op.window_rule = WindowRule::perfect_forecast;
  op.steps = {window("lift", 24, 6, 1.5)};
  const OperationWeather w = weather_from_series(series, {0.0, 1.0, 2.0}, operation_limits(op), false, "NORA3");
  const auto r = replay(on_states(op, w, "test"), *w.history, 1);
  // The count: calm[t] = Hs < 1.5 m; run[t] = calm steps from t on.
  const std::size_t T = series.size();
  std::vector<std::size_t> run(T + 1, 0);
  for (std::size_t t = T; t-- > 0;) run[t] = series.hs_m[t] && *series.hs_m[t] < 1.5 ? run[t + 1] + 1 : 0;
  std::size_t counted = 0, censored = 0;
  double sum = 0.0;
  for (std::size_t t = 0; t < T; ++t) {
    std::size_t u = t;
    while (u < T && run[u] < 30) ++u;
    if (u >= T) {
      ++censored;
      continue;
    }
    ++counted;
    sum += static_cast<double>(u - t + 24);
  }
  ASSERT_GT(counted, 1000u);
  EXPECT_EQ(r[0].starts, counted);
  EXPECT_EQ(r[0].censored, censored);
  EXPECT_NEAR(r[0].mean_h, sum / static_cast<double>(counted), 1e-9);
  EXPECT_EQ(r[0].distribution.mean_penalty_h, 0.0);
}

TEST(Operation, WaitStepsAddTheirHoursWhateverTheWeather) {
  const auto c = marin();
  Operation op;
  op.steps = {wait("transit", 20), interruptible("work", 24, 2.5), wait("return", 16)};
  const OperationWeather w = weather_at_limits(c, operation_limits(op), false);
  const OperationOnStates on = on_states(op, w, "test");
  const auto [process, start] = stationary(w);
  jobs::ExactOptions eo;
  eo.tail_tolerance = 1e-15;
  const OperationDistribution d = exact_distribution(on, process, start, WindowRule::current_state, current_state_starts(on, process, "test"), eo);
  Operation work_only;
  work_only.steps = {interruptible("work", 24, 2.5)};
  const OperationOnStates on2 = on_states(work_only, w, "test");
  const auto d2 = exact_distribution(on2, process, start, WindowRule::current_state, {}, eo);
  EXPECT_NEAR(jobs::mean_h(conditional(d)), jobs::mean_h(conditional(d2)) + 36.0, 1e-9);
  EXPECT_NEAR(d.mean_step_h[0], 20.0, 1e-9);
  EXPECT_NEAR(d.mean_step_h[2], 16.0, 1e-9);
}

TEST(Operation, AWindowThatNeverOpensIsRefusedNotWaitedFor) {
  const OperationWeather w = two_state(0.5, 0.5, 1.0);
  Operation op;
  op.steps = {window("lift", 40, 8, 1.0)};  // P(48 calm steps) = 0.5^47 from a calm step
  const OperationOnStates on = on_states(op, w, "ops.toml");
  const auto [process, start] = stationary(w);
  EXPECT_NE(test::input_error_message([&] { (void)current_state_starts(on, process, "ops.toml"); }).find("the window never opens"),
            std::string::npos);
  OperationRequest request;
  request.methods = {OperationMethod::monte_carlo};
  op.window_rule = WindowRule::perfect_forecast;
  const std::string message = test::input_error_message(
      [&] { (void)run_operation(on_states(op, w, "ops.toml"), w, request, Progress{true}, "ops.toml"); });
  EXPECT_NE(message.find("cannot hold a window of 48 h"), std::string::npos) << message;
}

TEST(Operation, StepsMustBeWholeTimeSteps) {
  const OperationWeather w = two_state(0.1, 0.1, 2.0);
  Operation op;
  op.steps = {interruptible("work", 13, 1.0)};
  const std::string m = test::input_error_message([&] { (void)on_states(op, w, "ops.toml"); });
  EXPECT_NE(m.find("13 h is not a whole number of the climate's 2 h time steps"), std::string::npos) << m;
}

TEST(OperationFile, ReadsTheShippedExample) {
  const Operation op = read_operation((test::source_dir() / "operations/three-step-example.toml").string());
  ASSERT_EQ(op.steps.size(), 3u);
  EXPECT_EQ(op.steps[1].kind, StepKind::window);
  EXPECT_DOUBLE_EQ(op.steps[1].reference_h(), 30.0);
  EXPECT_DOUBLE_EQ(op.steps[1].operational_limit_hs_m(), 1.5);
  EXPECT_DOUBLE_EQ(op.planned_h(), 84.0);
  EXPECT_EQ(op.window_rule, WindowRule::current_state);
}

TEST(OperationFile, AlphaTableGivesEachWindowStepTheValueOfItsPeriod) {
  const auto dir = test::temporary_folder("operation_alpha");
  const auto path = test::write_file(dir / "op.toml", R"(
[alpha_table]
t_pop_h = [12, 24, 48]
alpha = [0.8, 0.7, 0.6]
source = "example values"
[[step]]
name = "a"
kind = "window"
hours = 20
limit_hs_m = 2.0
[[step]]
name = "b"
kind = "window"
hours = 48
limit_hs_m = 2.0
alpha = 0.9
)");
  const Operation op = read_operation(path.string());
  EXPECT_DOUBLE_EQ(op.steps[0].alpha, 0.7);  // T_POP 20 h: the 24 h row
  EXPECT_DOUBLE_EQ(op.steps[1].alpha, 0.9);  // its own
  EXPECT_NEAR(op.steps[0].operational_limit_hs_m(), 1.4, 1e-12);
}

TEST(OperationFile, BadInputNamesTheFileAndField) {
  const auto dir = test::temporary_folder("operation_bad");
  auto message = [&](const std::string& text) {
    const auto path = test::write_file(dir / "op.toml", text);
    return test::input_error_message([&] { (void)read_operation(path.string()); });
  };
  EXPECT_NE(message("[[step]]\nname = \"x\"\nkind = \"hover\"\nhours = 2\nlimit_hs_m = 1\n").find("unknown step kind 'hover'"),
            std::string::npos);
  EXPECT_NE(message("[[step]]\nname = \"x\"\nkind = \"window\"\nhours = 2\nlimit_hs_m = 1\nalpha = 1.2\n").find("0 < alpha <= 1"),
            std::string::npos);
  EXPECT_NE(message("[[step]]\nname = \"x\"\nkind = \"window\"\nhours = 2\nlimit_hs_m = 1\nalpha = 0\n").find("0 < alpha <= 1"),
            std::string::npos);
  EXPECT_NE(message("[[step]]\nname = \"x\"\nkind = \"interruptible\"\nhours = 2\n").find("limit_hs_m"), std::string::npos);
  EXPECT_NE(message("name = \"x\"\n").find("no steps"), std::string::npos);
  EXPECT_NE(message("[[step]]\nname = \"a,b\"\nkind = \"wait\"\nhours = 2\n").find("name violates"), std::string::npos);
  EXPECT_NE(message("[[step]]\nname = \"x\"\nkind = \"wait\"\nhours = 2\nlimit_hs_m = 1\n").find("weather-independent"),
            std::string::npos);
  EXPECT_NE(message("[[step]]\nname = \"x\"\nkind = \"wait\"\nhours = 2\nvessel = \"a\"\n").find("weather-independent"),
            std::string::npos);
  // Two names that become one summary column.
  EXPECT_NE(message("[[step]]\nname = \"lift a\"\nkind = \"wait\"\nhours = 2\n[[step]]\nname = \"lift_a\"\nkind = \"wait\"\nhours = 2\n")
                .find("is used by an earlier step"),
            std::string::npos);
  EXPECT_NE(message("contingency_h = -6\n[[step]]\nname = \"x\"\nkind = \"wait\"\nhours = 2\n").find("field contingency_h"),
            std::string::npos);
}

// A limit from a limiting_hs.csv that does not depend on Tz meets any climate's Tz(Hs) relation
// at its own value: the step then runs exactly as with that limit given.
TEST(OperationFile, TableLimitsMeetTheClimateAtTheirValue) {
  const auto dir = test::temporary_folder("operation_table");
  std::string table = "heading_deg,tz_s,criterion,limiting_hs_m,resume_limiting_hs_m,status,governing_criterion\n";
  for (double tz = 2.0; tz <= 14.0; tz += 1.0) table += fmt::format("180,{},all,2.2,1.8,ok,roll\n", tz);
  test::write_file(dir / "limiting_hs.csv", table);
  const auto path = test::write_file(dir / "op.toml", "[[step]]\nname = 'work'\nkind = 'interruptible'\nhours = 48\n"
                                                      "limit_from = 'table'\nlimits_file = 'limiting_hs.csv'\nheading_deg = 180\n");
  Operation op = read_operation(path.string());
  const auto c = marin();
  const auto notes = resolve_table_limits(op, c.states, path.string());
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NEAR(op.steps[0].limit_hs_m, 2.2, 1e-12);
  EXPECT_NEAR(op.steps[0].resume_hs_m, 1.8, 1e-12);
  Operation given;
  given.steps = {interruptible("work", 48, 2.2)};
  given.steps[0].resume_hs_m = 1.8;
  const OperationWeather w = weather_at_limits(c, operation_limits(op), false);
  const auto [process, start] = stationary(w);
  const auto a = exact_distribution(on_states(op, w, "t"), process, start, WindowRule::current_state, {});
  const auto b = exact_distribution(on_states(given, w, "t"), process, start, WindowRule::current_state, {});
  EXPECT_EQ(a.completed.pmf, b.completed.pmf);
  // A vessel step cannot run outside a study.
  const auto v = test::write_file(dir / "v.toml", "[[step]]\nname = 'lift'\nkind = 'window'\nhours = 4\nlimit_from = 'vessel'\n");
  Operation ov = read_operation(v.string());
  EXPECT_TRUE(needs_vessel_limits(ov));
  EXPECT_NE(test::input_error_message([&] { (void)on_states(ov, w, "v.toml"); }).find("run the operation in a study"), std::string::npos);
}
