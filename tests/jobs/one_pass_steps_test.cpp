// The one-pass step engine (docs/method.md section 7, "One pass per step") against the reference
// engine, column by column, on every shipped chain (stationary and seasonal) with every penalty
// and with hysteresis, and on random chains; in one part of the rows and in two, on one thread
// and on two.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "climate/io/climate_reader.hpp"
#include "climate/io/series_reader.hpp"
#include "climate/series/series_statistics.hpp"
#include "core/interrupt.hpp"
#include "jobs/job_duration.hpp"
#include "jobs/job_rules.hpp"
#include "jobs/time_steps.hpp"
#include "job_fixtures.hpp"
#include "test_support.hpp"

using namespace workability;
using namespace workability::jobs;

namespace {

struct Case {
  JobModel job;
  const climate::SeaStateProcess* process = nullptr;
  Eigen::VectorXd start;
  long first_progress = 0;  // start the mass this many steps of progress in (as a level passage does)
  bool by_state = false;
  std::size_t max_steps = 1'000'000;
};

// How a case is run: the reference engine, or the one-pass engine in its own parts of the rows or
// in two parts always, on one thread or two.
struct Engine {
  bool by_columns = false;
  bool always_two_parts = false;
  int threads = 1;
};

detail::TimeStepsRun run(const Case& c, const Engine& engine) {
  const detail::RuleTable rules = detail::compile_rules(c.job, c.process->time_step_h);
  const int S = rules.states;
  const long levels = rules.phases / 2 / rules.steps_needed;
  Eigen::MatrixXd mass = Eigen::MatrixXd::Zero(rules.phases / 2, 2 * S);
  if (c.first_progress >= rules.steps_needed) throw std::invalid_argument("start beyond the job");
  for (int s = 0; s < S; ++s) mass(c.first_progress * levels, s) = c.start(s);
  detail::TimeStepsRequest request;
  request.first_progress = c.first_progress;
  request.finished_by_state = c.by_state;
  request.max_steps = c.max_steps;
  request.by_columns = engine.by_columns;
  request.always_two_parts = engine.always_two_parts;
  request.threads = engine.threads;
  return detail::run_time_steps(rules, *c.process, std::move(mass), request);
}

detail::TimeStepsRun run(const Case& c, bool by_columns) { return run(c, Engine{by_columns}); }

// Two parts of the rows give the same numbers on one thread as on two, to the bit.
void expect_identical_runs(const detail::TimeStepsRun& one, const detail::TimeStepsRun& two, const std::string& label) {
  EXPECT_EQ(one.row_parts, two.row_parts) << label;
  EXPECT_TRUE(one.finished == two.finished) << label;
  EXPECT_TRUE(one.finished_by_state == two.finished_by_state) << label;
  EXPECT_EQ(one.interruptions, two.interruptions) << label;
  EXPECT_EQ(one.waiting_steps, two.waiting_steps) << label;
  EXPECT_EQ(one.penalty_steps, two.penalty_steps) << label;
  EXPECT_EQ(one.remaining, two.remaining) << label;
}

// Both engines stop when less than the tail tolerance is unfinished; their sums round
// differently, so one may stop a step after the other.
void expect_same_run(const detail::TimeStepsRun& fast, const detail::TimeStepsRun& reference, const std::string& label) {
  EXPECT_LE(std::max(fast.finished.size(), reference.finished.size()) - std::min(fast.finished.size(), reference.finished.size()), 1u)
      << label;
  EXPECT_LT(test::worst_difference(fast.finished, reference.finished), 1e-14) << label;
  EXPECT_LT(test::worst_difference(fast.finished_by_state, reference.finished_by_state), 1e-14) << label;
  EXPECT_NEAR(fast.interruptions, reference.interruptions, 1e-12 * (1.0 + reference.interruptions)) << label;
  EXPECT_NEAR(fast.waiting_steps, reference.waiting_steps, 1e-12 * (1.0 + reference.waiting_steps)) << label;
  EXPECT_NEAR(fast.penalty_steps, reference.penalty_steps, 1e-12 * (1.0 + reference.penalty_steps)) << label;
  EXPECT_NEAR(fast.remaining, reference.remaining, 1e-11) << label;
}

// The case in two parts of the rows on one thread and on two: the same as the reference, and the
// two runs identical to the bit; returns the one-thread run.
detail::TimeStepsRun expect_same_in_two_parts(const Case& c, const detail::TimeStepsRun& reference, const std::string& label) {
  const auto one = run(c, Engine{false, true, 1}), two = run(c, Engine{false, true, 2});
  expect_same_run(one, reference, label + " in two parts");
  expect_identical_runs(one, two, label + " in two parts");
  return one;
}

}  // namespace

TEST(OnePassSteps, EqualTheReferenceOnEveryShippedChainPenaltyAndHysteresis) {
  const auto marin = climate::read_climate((test::source_dir() / "climates/northsea-marin1986").string());
  const auto nora3 = climate::read_climate((test::source_dir() / "climates/northsea-nora3-2000").string());
  ASSERT_TRUE(nora3.monthly.has_value());
  const auto marin_chain = climate::stationary_process(marin.require_chain());
  const auto nora3_chain = climate::stationary_process(nora3.require_chain());
  const auto nora3_march = climate::monthly_process(*nora3.monthly, 3, 15);  // seasonal: a matrix per month
  struct Chain {
    std::string name;
    const climate::SeaStateProcess* process;
    std::size_t stop_k, resume_k;
  };
  const std::vector<Chain> chains = {{"marin", &marin_chain, 3, 3},
                                     {"marin hysteresis", &marin_chain, 3, 2},
                                     {"nora3", &nora3_chain, 4, 4},
                                     {"nora3 hysteresis", &nora3_chain, 4, 3},
                                     {"nora3 from March", &nora3_march, 4, 4}};
  int one_pass = 0, two_parts = 0;
  for (const Chain& chain : chains)
    for (const std::string penalty : {"none", "lost-work:12", "lost-work:24", "restart-delay:6"})
      // 240 h; 7.5 h (a partial last step, every interrupted row falls to the floor); 1 h (one step).
      for (const double work_h : {240.0, 7.5, 1.0}) {
        Case c;
        c.process = chain.process;
        c.start = climate::stationary_distribution(chain.process->matrices.front());
        c.job = test::job_with_limits(chain.process->state_count(), chain.stop_k, chain.resume_k, work_h, penalty);
        const std::string label = chain.name + " " + penalty + " " + std::to_string(work_h) + " h";
        const auto fast = run(c, false), reference = run(c, true);
        EXPECT_FALSE(reference.one_pass) << label;
        EXPECT_TRUE(fast.one_pass) << label;
        one_pass += fast.one_pass ? 1 : 0;
        expect_same_run(fast, reference, label);
        EXPECT_GT(reference.finished.size(), 10u) << label;  // the comparison has teeth
        // The rows in two parts (docs/method.md section 7, "Two parts of the rows"), which
        // these chains are too small to take by themselves, on one thread and on two.
        two_parts += expect_same_in_two_parts(c, reference, label).row_parts == 2 ? 1 : 0;
      }
  EXPECT_EQ(one_pass, 60);
  EXPECT_EQ(two_parts, 20);  // the 240 h jobs: a 7.5 h or 1 h job has too few rows to part
}

// As a level passage runs them: mass that starts part-way up, split by the completing sea state.
TEST(OnePassSteps, EqualTheReferenceFromPartWayUpAndByState) {
  const auto marin = climate::read_climate((test::source_dir() / "climates/northsea-marin1986").string());
  const auto process = climate::stationary_process(marin.require_chain());
  for (const std::string penalty : {"none", "lost-work:24", "restart-delay:6"}) {
    Case c;
    c.process = &process;
    c.start = process.matrices.front().row(1).transpose();
    c.job = test::job_with_limits(8, 3, 3, 400.0, penalty);
    c.first_progress = std::lround(300.0 / process.time_step_h);  // three quarters up
    c.by_state = true;
    const auto fast = run(c, false), reference = run(c, true);
    EXPECT_TRUE(fast.one_pass) << penalty;
    ASSERT_EQ(fast.finished_by_state.size(), fast.finished.size() * 8) << penalty;
    expect_same_run(fast, reference, penalty);
    EXPECT_EQ(expect_same_in_two_parts(c, reference, penalty).row_parts, 2) << penalty;
  }
  // The per-row tally of interruptions the level passages' floor bound reads.
  const detail::RuleTable rules = detail::compile_rules(test::job_with_limits(8, 3, 3, 48.0, "lost-work:12"), process.time_step_h);
  Eigen::MatrixXd mass = Eigen::MatrixXd::Zero(rules.phases / 2, 16);
  mass(0, 0) = 1.0;
  detail::TimeStepsRequest tally;
  tally.interrupted_by_row = true;
  const auto fast = detail::run_time_steps(rules, process, mass, tally);
  tally.by_columns = true;
  const auto reference = detail::run_time_steps(rules, process, mass, tally);
  EXPECT_TRUE(fast.one_pass);
  ASSERT_EQ(fast.interrupted_by_row.size(), reference.interrupted_by_row.size());
  EXPECT_GT(reference.interrupted_by_row[12], 1e-3);
  EXPECT_LT(test::worst_difference(fast.interrupted_by_row, reference.interrupted_by_row), 1e-13);
  expect_same_run(fast, reference, "tally");
}

// Stopped by max_steps: the same number of steps and the same unfinished mass.
TEST(OnePassSteps, StopAtTheStepLimitAsTheReferenceDoes) {
  const auto marin = climate::read_climate((test::source_dir() / "climates/northsea-marin1986").string());
  const auto process = climate::stationary_process(marin.require_chain());
  for (const std::size_t limit : {std::size_t{1}, std::size_t{2}, std::size_t{3}, std::size_t{4}, std::size_t{50}}) {
    Case c;
    c.process = &process;
    c.start = climate::stationary_distribution(process.matrices.front());
    c.job = test::job_with_limits(8, 3, 3, 240.0, "lost-work:24");
    c.max_steps = limit;
    const auto fast = run(c, false), reference = run(c, true);
    EXPECT_TRUE(fast.one_pass);
    EXPECT_EQ(fast.finished.size(), limit);
    EXPECT_EQ(reference.finished.size(), limit);
    EXPECT_GT(fast.remaining, 0.5);
    expect_same_run(fast, reference, "limit " + std::to_string(limit));
    // Two threads sum steps ahead of the books (they close step t - 3 after summing step t): the
    // steps beyond the limit are dropped.
    const auto parted = expect_same_in_two_parts(c, reference, "limit " + std::to_string(limit));
    EXPECT_EQ(parted.row_parts, 2);
    EXPECT_EQ(parted.finished.size(), limit);  // and so the two-thread run's, identical to it
  }
}

// An interruption (Ctrl-C) stops a run on two threads as it does one on one: the thread that keeps
// the books throws, the other stops waiting for it, and both are joined.
TEST(OnePassSteps, InTwoPartsOnTwoThreadsStopWhenInterrupted) {
  const auto marin = climate::read_climate((test::source_dir() / "climates/northsea-marin1986").string());
  const auto process = climate::stationary_process(marin.require_chain());
  Case c;
  c.process = &process;
  c.start = climate::stationary_distribution(process.matrices.front());
  c.job = test::job_with_limits(8, 3, 3, 240.0, "lost-work:24");
  ASSERT_GT(run(c, false).finished.size(), 64u);  // the run looks for an interruption every 64 steps
  request_interrupt();
  EXPECT_THROW(run(c, Engine{false, true, 2}), Interrupted);
  clear_interrupt();
  EXPECT_EQ(run(c, Engine{false, true, 2}).row_parts, 2);  // and the next run is not affected
}

// A column's tiles start at the shift of the columns feeding it modulo 8 (so that their reads
// fall on cache lines), which is right only where no feeding column's shift is below it: a slot
// fed by lost work alone (shift -3, residue 5) must start at row 0. No validated job has such a
// slot today (it takes a state where work may resume but not go on), so the rules are compiled
// here without the check.
TEST(OnePassSteps, EqualTheReferenceWhereASlotIsFedByLostWorkAlone) {
  climate::SeaStateProcess process;
  process.time_step_h = 1.0;
  Eigen::MatrixXd P(2, 2);
  P << 0.7, 0.3, 0.4, 0.6;
  process.matrices.push_back(P);
  for (const char* penalty : {"lost-work:3", "lost-work:7"}) {  // residues 5 and 1
    Case c;
    c.process = &process;
    c.start = Eigen::VectorXd::Constant(2, 0.5);
    c.job = test::job_with_limits(2, 1, 2, 12.0, penalty);
    c.max_steps = 20'000;
    const auto fast = run(c, false), reference = run(c, true);
    EXPECT_TRUE(fast.one_pass) << penalty;
    expect_same_run(fast, reference, penalty);
  }
}

// Random chains of 2..9 states (dense or sparse, some rows absorbing), seasonal or not, random
// limits with and without hysteresis, penalties longer or shorter than the job.
TEST(OnePassSteps, EqualTheReferenceOnRandomChains) {
  test::SplitMix uniform(2024);
  auto random_matrix = [&](Eigen::Index S, double zeros, bool absorbing) {
    Eigen::MatrixXd P(S, S);
    for (Eigen::Index i = 0; i < S; ++i) {
      for (Eigen::Index j = 0; j < S; ++j) P(i, j) = uniform() < zeros ? 0.0 : uniform();
      P(i, i) += 0.5;
      if (absorbing && i == S - 1) P.row(i).setZero(), P(i, i) = 1.0;
      P.row(i) /= P.row(i).sum();
    }
    return P;
  };
  int two_parts = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const auto S = static_cast<Eigen::Index>(2 + static_cast<int>(uniform() * 8));
    climate::SeaStateProcess process;
    process.time_step_h = 1.0;
    const double zeros = trial % 2 == 0 ? 0.7 : 0.1;
    process.matrices.push_back(random_matrix(S, zeros, trial % 10 == 3));
    if (trial % 3 == 1) {  // seasonal: two matrices in turn, three steps each
      process.matrices.push_back(random_matrix(S, zeros, false));
      process.schedule = {0, 0, 0, 1, 1, 1};
      process.offset = static_cast<std::size_t>(trial % 6);
    }
    const auto stop_k = static_cast<std::size_t>(1 + static_cast<int>(uniform() * static_cast<double>(S - 1)));
    const auto resume_k = static_cast<std::size_t>(1 + static_cast<int>(uniform() * static_cast<double>(stop_k)));
    const char* penalties[] = {"none", "lost-work:3", "lost-work:40", "restart-delay:4", "lost-work:1"};
    const std::string penalty = penalties[trial % 5];
    Case c;
    c.process = &process;
    c.start = Eigen::VectorXd::Constant(S, 1.0 / static_cast<double>(S));
    c.job = test::job_with_limits(static_cast<std::size_t>(S), stop_k, std::min(resume_k, stop_k), 1.0 + std::floor(uniform() * 120.0), penalty);
    c.max_steps = 5'000;
    const std::string label = "trial " + std::to_string(trial) + " " + penalty + " " + std::to_string(c.job.work_h) + " h";
    const auto fast = run(c, false), reference = run(c, true);
    EXPECT_TRUE(fast.one_pass) << label;
    expect_same_run(fast, reference, label);
    two_parts += expect_same_in_two_parts(c, reference, label).row_parts == 2 ? 1 : 0;
  }
  EXPECT_GE(two_parts, 20);
}

// The hourly ERA5 South China Sea series of the shared data in 61 classes of 0.1 m (as
// `climate-from-series --dt 1h --classes 0,0.1,...,6.0` counts it), a sparse chain with a tail of
// some 17,000 steps, the case the one-pass engine is built for; workable Hs < 1.5 m, lost-work:24.
TEST(OnePassSteps, EqualTheReferenceOnTheHourlyEra5Chain) {
  const std::string relative = "metocean/ERA5_lon109.94_lat15.51_20000101_20101231.csv";
  WORKABILITY_REQUIRE_SHARED(relative);
  climate::series::SeriesReadOptions o;
  o.columns.hs = "swh";
  const auto series = climate::series::read_csv_series((test::shared_data() / relative).string(), o);
  std::vector<double> limits;
  for (int i = 0; i <= 60; ++i) limits.push_back(0.1 * i);
  const auto counts = climate::series::total_counts(climate::series::count_transitions_by_month(climate::series::classify(series, limits)));
  const auto chain = climate::series::full_chain(counts, 1.0, "all months").chain;
  const auto process = climate::stationary_process(chain);
  Case c;
  c.process = &process;
  c.start = climate::stationary_distribution(chain.transition);
  c.job = test::job_with_limits(process.state_count(), 15, 15, 240.0, "lost-work:24");
  const auto fast = run(c, false), reference = run(c, true);
  EXPECT_TRUE(fast.one_pass);
  EXPECT_GT(reference.finished.size(), 10'000u);
  expect_same_run(fast, reference, "era5");
  // A step of some 360 columns of 240 rows: the engine takes two parts of the rows by itself.
  EXPECT_EQ(fast.row_parts, 2);
  expect_identical_runs(fast, run(c, Engine{false, false, 2}), "era5 on two threads");
}
