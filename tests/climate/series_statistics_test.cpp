#include <gtest/gtest.h>

#include <cmath>

#include "climate/sea_state_paths.hpp"
#include "climate/series/monthly_process.hpp"
#include "climate/series/series_statistics.hpp"
#include "core/error.hpp"
#include "test_support.hpp"

using namespace workability;
using namespace workability::climate;
using namespace workability::climate::series;

namespace {

// An hourly series from 2000-01-01 00:00 with the given Hs (NaN: missing).
TimeSeries hourly(const std::vector<double>& hs) {
  TimeSeries s;
  s.source = "hand-written";
  s.start_s = *parse_utc_time("2000-01-01 00:00");
  s.step_s = 3600;
  for (double h : hs) s.hs_m.push_back(std::isnan(h) ? std::nullopt : std::optional<double>(h));
  return s;
}

// A long state series drawn from a chain, as a single gap-free segment of hourly steps.
StateSeries simulated(const Eigen::MatrixXd& p, std::size_t steps, std::uint64_t seed) {
  SeaStateProcess process = stationary_process(MarkovChain{1.0, p});
  const auto states = simulate_states(process, 0, steps, seed, 0);
  StateSeries s;
  s.start_s = *parse_utc_time("2001-01-01 00:00");
  s.step_s = 3600;
  s.state_count = static_cast<std::size_t>(p.rows());
  StateSegment seg;
  seg.states = states;
  for (std::size_t t = 0; t < steps; ++t) seg.months.push_back(static_cast<std::uint8_t>(month_of(s.start_s + static_cast<std::int64_t>(t) * 3600)));
  s.segments.push_back(seg);
  return s;
}

Eigen::MatrixXd tridiagonal_example() {
  Eigen::MatrixXd p(3, 3);
  p << 0.9, 0.1, 0.0,  //
      0.2, 0.7, 0.1,   //
      0.0, 0.4, 0.6;
  return p;
}

const double gap = std::nan("");

}  // namespace

TEST(Resample, BlockMeanNeverFillsAGapAndBlockStartTakesTheFirstValue) {
  TimeSeries s = hourly({1, 2, 3, 4, 5, gap, 7});
  s.direction_deg = {350.0, 10.0, 90.0, std::nullopt, 0.0, 0.0, 0.0};
  const TimeSeries mean = resample(s, 7200, ResampleRule::block_mean);
  ASSERT_EQ(mean.size(), 3u);  // the trailing incomplete block is dropped
  EXPECT_EQ(mean.step_s, 7200);
  EXPECT_DOUBLE_EQ(*mean.hs_m[0], 1.5);
  EXPECT_DOUBLE_EQ(*mean.hs_m[1], 3.5);
  EXPECT_FALSE(mean.hs_m[2]);  // one hour of the block is missing
  EXPECT_NEAR(std::fmod(*mean.direction_deg[0] + 180.0, 360.0) - 180.0, 0.0, 1e-12);  // circular mean of 350 and 10
  EXPECT_DOUBLE_EQ(*mean.direction_deg[1], 90.0);  // mean of the available value
  const TimeSeries start = resample(s, 7200, ResampleRule::block_start);
  EXPECT_DOUBLE_EQ(*start.hs_m[1], 3.0);
  EXPECT_DOUBLE_EQ(*start.hs_m[2], 5.0);
  EXPECT_THROW((void)resample(s, 5400, ResampleRule::block_mean), InputError);
}

TEST(Classify, StatesFollowTheClassLimitsAndSegmentsSplitAtGaps) {
  const auto limits = parse_class_limits("0,1,2", "--classes", "");
  EXPECT_EQ(state_of(limits, 0.0), 0);
  EXPECT_EQ(state_of(limits, 0.999), 0);
  EXPECT_EQ(state_of(limits, 1.0), 1);  // a limit belongs to the class above
  EXPECT_EQ(state_of(limits, 9.0), 2);
  const StateSeries s = classify(hourly({0.5, 1.5, gap, gap, 2.5, 0.1}), limits);
  ASSERT_EQ(s.segments.size(), 2u);
  EXPECT_EQ(s.segments[0].states, (std::vector<int>{0, 1}));
  EXPECT_EQ(s.segments[1].first_slot, 4u);
  EXPECT_EQ(s.segments[1].states, (std::vector<int>{2, 0}));
  EXPECT_EQ(s.valid_slots(), 4u);
  // Transitions are counted within segments only: 0->1 and 2->0, not 1->2 across the gap.
  const Eigen::MatrixXd c = total_counts(count_transitions_by_month(s));
  EXPECT_EQ(c.sum(), 2.0);
  EXPECT_EQ(c(0, 1), 1.0);
  EXPECT_EQ(c(2, 0), 1.0);
  EXPECT_THROW((void)parse_class_limits("1,2,3", "--classes", ""), InputError);
  EXPECT_THROW((void)parse_class_limits("0,2,1", "--classes", ""), InputError);
}

TEST(FullChain, CountingRecoversTheGeneratingMatrix) {
  const Eigen::MatrixXd p = tridiagonal_example();
  const StateSeries s = simulated(p, 400'000, 7);
  const ChainEstimate e = full_chain(total_counts(count_transitions_by_month(s)), 1.0, "test");
  // Binomial standard error of each entry: sqrt(p (1 - p) / n_i) < 0.002 here.
  EXPECT_LT((e.chain.transition - p).cwiseAbs().maxCoeff(), 0.01);
  EXPECT_TRUE(e.notes.empty());
}

TEST(FullChain, SparseRowsArePooledAndUnobservedStatesStepTowardsTheData) {
  Eigen::MatrixXd counts(3, 3);
  counts << 50, 10, 0,  //
      4, 1, 0,          //
      0, 0, 0;
  MarkovChain pooled{1.0, tridiagonal_example()};
  const ChainEstimate e = full_chain(counts, 1.0, "month 2", &pooled);
  EXPECT_DOUBLE_EQ(e.chain.transition(0, 1), 10.0 / 60.0);
  EXPECT_EQ(e.chain.transition.row(1), pooled.transition.row(1));  // 5 transitions < 30
  EXPECT_EQ(e.chain.transition.row(2), pooled.transition.row(2));
  ASSERT_EQ(e.notes.size(), 2u);
  EXPECT_EQ(e.notes[0], "month 2: row 2 counted from 5 transitions (4 leaving the state; the rule asks 30 and 5); "
                       "the all-months row is used");
  const ChainEstimate alone = full_chain(counts, 1.0, "all months");
  EXPECT_DOUBLE_EQ(alone.chain.transition(1, 0), 0.8);  // kept, with a note
  EXPECT_DOUBLE_EQ(alone.chain.transition(2, 1), 1.0);  // never observed: steps down
  EXPECT_EQ(alone.notes.back(), "all months: state 3 never observed; its row steps to state 2 with probability 1");
  const Eigen::VectorXd pi = stationary_distribution(alone.chain.transition);
  EXPECT_NEAR(pi(2), 0.0, 1e-12);
}

TEST(TridiagonalChain, ReproducesAGeneratingTridiagonalChain) {
  const Eigen::MatrixXd p = tridiagonal_example();
  const StateSeries s = simulated(p, 400'000, 11);
  const ChainEstimate e = tridiagonal_chain(total_counts(count_transitions_by_month(s)), 1.0, "test");
  EXPECT_LT((e.chain.transition - p).cwiseAbs().maxCoeff(), 0.01);
  // Detailed balance: the data's frequencies are the chain's stationary distribution exactly.
  EXPECT_LT((stationary_distribution(e.chain.transition) - e.frequency).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(TridiagonalChain, ClassesSkippedInOneStepAreAnErrorNamingTheState) {
  Eigen::MatrixXd counts(3, 3);
  counts << 10, 0, 10,  //
      0, 1, 0,          //
      10, 0, 10;
  try {
    (void)tridiagonal_chain(counts, 1.0, "month 7");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("month 7: state 2: inconsistent with a tri-diagonal chain"), std::string::npos) << e.what();
  }
}

TEST(Persistence, RunsTouchingAGapOrAnEndAreCensored) {
  // threshold 1 m: segment 1 = calm calm storm storm storm calm | gap | segment 2 = calm storm calm calm
  const TimeSeries s = hourly({0.5, 0.5, 2, 2, 2, 0.5, gap, 0.5, 2, 0.5, 0.5});
  const auto stats = persistence(s, {1.0}, false);
  ASSERT_EQ(stats.size(), 1u);
  const PersistenceStatistics& p = stats[0];
  EXPECT_EQ(p.month, 0u);
  EXPECT_EQ(p.valid_slots, 10u);
  EXPECT_DOUBLE_EQ(p.calm_fraction, 0.6);
  EXPECT_EQ(p.calm.count, 0u);
  EXPECT_EQ(p.calm.censored, 4u);
  EXPECT_EQ(p.storm.count, 2u);  // 3 h and 1 h
  EXPECT_EQ(p.storm.censored, 0u);
  EXPECT_DOUBLE_EQ(p.storm.mean_h, 2.0);
  EXPECT_DOUBLE_EQ(p.storm.std_h, std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(p.storm.quantile_h(0.5), 1.0);
  EXPECT_DOUBLE_EQ(p.storm.quantile_h(0.9), 3.0);
}

TEST(Persistence, PeriodsBelongToTheMonthInWhichTheyBegin) {
  // 31 days of January with Hs 0.5, one stormy hour at 20:00 on 31 January, calm into February.
  std::vector<double> hs(24 * 33, 0.5);
  hs[24 * 30 + 20] = 3.0;
  const auto stats = persistence(hourly(hs), {1.0}, true);
  ASSERT_EQ(stats.size(), 13u);
  EXPECT_EQ(stats[1].month, 1u);
  EXPECT_EQ(stats[1].storm.count, 1u);
  EXPECT_EQ(stats[2].storm.count, 0u);
  EXPECT_EQ(stats[1].calm.censored, 2u);  // the calm after the storm begins on 31 January 21:00
  EXPECT_EQ(stats[2].calm.censored, 0u);
  EXPECT_EQ(stats[2].valid_slots, 48u);
}

TEST(SojournTimes, AreGeometricOnAMarkovChain) {
  const Eigen::MatrixXd p = tridiagonal_example();
  const StateSeries s = simulated(p, 400'000, 3);
  std::size_t censored = 0;
  for (int i = 0; i < 3; ++i) {
    const PeriodStatistics st = sojourn_times(s, i);
    censored += st.censored;
    const double stay = p(i, i);
    // Mean of a geometric law on 1, 2, ...: 1 / (1 - p_ii) steps; its standard error is
    // sqrt(p_ii) / (1 - p_ii) / sqrt(count).
    const double mean = 1.0 / (1.0 - stay);
    EXPECT_NEAR(st.mean_h, mean, 4.0 * std::sqrt(stay) / (1.0 - stay) / std::sqrt(static_cast<double>(st.count))) << i;
  }
  EXPECT_EQ(censored, 2u);  // the first and the last run of the record
}

TEST(Scatter, CountsFallInHalfOpenCellsAndOutsideValuesAreCounted) {
  TimeSeries s = hourly({0.2, 0.7, 0.7, 1.2, gap});
  s.tz_s = {3.5, 4.5, std::nullopt, 9.5, 4.0};
  const ScatterCounts c = scatter_counts(s, PeriodKind::tz, {0.0, 0.5, 1.0}, {3.0, 4.0, 5.0});
  EXPECT_EQ(c.count(0, 0), 1.0);
  EXPECT_EQ(c.count(1, 1), 1.0);
  EXPECT_EQ(c.count.sum(), 2.0);
  EXPECT_EQ(c.without_period, 1u);
  EXPECT_EQ(c.outside, 1u);  // Hs 1.2 m, Tz 9.5 s
  EXPECT_THROW((void)scatter_counts(s, PeriodKind::tp, {0.0, 1.0}, {0.0, 1.0}), InputError);
  EXPECT_EQ(default_edges(s.hs_m, 0.5), (std::vector<double>{0.0, 0.5, 1.0, 1.5}));
}

TEST(MonthlyProcess, SwitchesMatricesAtMonthBoundariesOfA365DayYear) {
  MonthlyChains chains;
  chains.time_step_h = 2.0;
  for (std::size_t m = 0; m < 12; ++m) chains.transition[m] = Eigen::MatrixXd::Identity(2, 2);
  const SeaStateProcess p = monthly_process(chains, 3, 1);
  ASSERT_EQ(p.schedule.size(), 4380u);
  EXPECT_EQ(p.offset, (31u + 28u) * 12u);
  EXPECT_EQ(p.schedule[31 * 12 - 1], 0);   // 31 January 22:00
  EXPECT_EQ(p.schedule[31 * 12], 1);       // 1 February 00:00
  EXPECT_EQ(p.schedule[4379], 11);
  EXPECT_EQ(p.schedule[p.offset], 2);      // the start step is in March
  EXPECT_EQ(step_of_year(3.0, 1, 2), 8u);
  EXPECT_THROW((void)steps_per_year(7.0, "x"), InputError);
}
