#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <tuple>

#include "climate/io/climate_reader.hpp"
#include "climate/rothkopf.hpp"
#include "climate/series/monthly_process.hpp"
#include "core/error.hpp"
#include "jobs/job_duration.hpp"
#include "jobs/job_rules.hpp"
#include "test_support.hpp"

using namespace workability;
using namespace workability::jobs;

namespace {

// The penalty of `text` (parse_penalty's syntax) set on a job model.
void apply_penalty(JobModel& job, const std::string& text) {
  const PenaltyRule rule = parse_penalty(text, "--penalty", "");
  job.penalty = rule.kind;
  job.penalty_h = rule.hours;
}

JobModel job_with_limits(std::size_t states, std::size_t stop_k, std::size_t resume_k, double work_h) {
  JobModel job;
  job.work_h = work_h;
  for (std::size_t s = 0; s < states; ++s) {
    job.stop_workable.push_back(s < stop_k);
    job.resume_workable.push_back(s < resume_k);
  }
  return job;
}

climate::SeaStateProcess northsea() {
  const auto c = climate::read_climate((test::source_dir() / "climates/northsea-marin1986").string());
  return climate::stationary_process(c.require_chain());
}

Eigen::VectorXd stationary(const climate::SeaStateProcess& p) {
  return climate::stationary_distribution(p.matrices.front());
}

}  // namespace

// ---- the path pricer on hand-written sequences ----------------------------------------------

TEST(DurationOnPath, NoPenaltyCountsWorkedStepsAndWaiting) {
  // States 0 workable, 1 not; dt 2 h; job 6 h = 3 steps. Path: 1 0 0 1 1 0 -> done at step 6.
  const JobModel job = job_with_limits(2, 1, 1, 6.0);
  const std::vector<int> path{1, 0, 0, 1, 1, 0, 0};
  const auto r = duration_on_path(job, path, 2.0);
  ASSERT_TRUE(r);
  EXPECT_DOUBLE_EQ(r->duration_h, 12.0);
  EXPECT_DOUBLE_EQ(r->waiting_h, 6.0);
  EXPECT_EQ(r->interruptions, 1);  // the initial wait is not an interruption
  EXPECT_DOUBLE_EQ(r->penalty_h, 0.0);
  EXPECT_DOUBLE_EQ(r->work_h + r->waiting_h + r->penalty_h, r->duration_h);
  EXPECT_FALSE(duration_on_path(job, std::vector<int>{0, 0, 1}, 2.0));  // path too short
}

TEST(DurationOnPath, PartialLastStep) {
  const JobModel job = job_with_limits(2, 1, 1, 5.0);  // 2.5 steps of 2 h
  const auto r = duration_on_path(job, std::vector<int>{0, 1, 0, 0}, 2.0);
  ASSERT_TRUE(r);
  EXPECT_DOUBLE_EQ(r->duration_h, 7.0);  // 4 steps, the last used for 1 h only
  EXPECT_DOUBLE_EQ(r->work_h + r->waiting_h + r->penalty_h, r->duration_h);
}

TEST(DurationOnPath, LostWorkRollsBackButNeverBelowZero) {
  JobModel job = job_with_limits(2, 1, 1, 8.0);  // 4 steps of 2 h
  const auto lost = parse_penalty("lost-work:4", "--penalty", "");
  job.penalty = lost.kind;
  job.penalty_h = lost.hours;
  // work 1 step, interrupt (roll back 2 steps, only 1 done -> 0), work 3, interrupt (lose 2 of 3), work 3.
  const std::vector<int> path{0, 1, 0, 0, 0, 1, 0, 0, 0, 0};
  const auto r = duration_on_path(job, path, 2.0);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->interruptions, 2);
  EXPECT_DOUBLE_EQ(r->penalty_h, 2.0 + 4.0);
  EXPECT_DOUBLE_EQ(r->duration_h, 2.0 * 9);  // progress: 1,0,1,2,3,1,2,3,4 at step 9
  EXPECT_DOUBLE_EQ(r->work_h + r->waiting_h + r->penalty_h, r->duration_h);
}

TEST(DurationOnPath, RestartDelayGivesNoProgressForTheFirstHoursAfterAnInterruption) {
  JobModel job = job_with_limits(2, 1, 1, 6.0);  // 3 steps
  const auto delay = parse_penalty("restart-delay:4", "--penalty", "");
  job.penalty = delay.kind;
  job.penalty_h = delay.hours;
  const std::vector<int> path{0, 1, 0, 0, 0, 0, 0};
  const auto r = duration_on_path(job, path, 2.0);
  ASSERT_TRUE(r);
  // step1 work(1), step2 interrupt, steps 3-4 delay, steps 5-6 work -> done at step 6
  EXPECT_DOUBLE_EQ(r->duration_h, 12.0);
  EXPECT_DOUBLE_EQ(r->penalty_h, 4.0);
  EXPECT_DOUBLE_EQ(r->work_h + r->waiting_h + r->penalty_h, r->duration_h);
}

TEST(DurationOnPath, HysteresisResumesOnlyWithinTheResumeLimit) {
  // States 0, 1, 2: stop limit 2 (states 0, 1 continue), resume limit 1 (only state 0 restarts).
  const JobModel job = job_with_limits(3, 2, 1, 6.0);
  // start in 1: may not start (resume needed); 0 starts; 1 continues; 2 stops; 1 does not resume; 0 resumes.
  const std::vector<int> path{1, 0, 1, 2, 1, 0, 0};
  const auto r = duration_on_path(job, path, 2.0);
  ASSERT_TRUE(r);
  EXPECT_DOUBLE_EQ(r->duration_h, 12.0);  // worked at steps 2, 3, 6
  EXPECT_EQ(r->interruptions, 1);
  EXPECT_DOUBLE_EQ(r->waiting_h, 6.0);
}

TEST(JobModel, ValidateNamesFieldValueAndRule) {
  JobModel job = job_with_limits(3, 1, 2, 240.0);  // resume wider than stop
  job.penalty = Penalty::lost_work;
  job.penalty_h = 5.0;
  const auto errors = validate(job, 2.0, 3);
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0], "the penalty, 5 h, must be a whole number of 2 h climate steps");
  EXPECT_NE(errors[1].find("state 2 may resume but not continue"), std::string::npos);
  EXPECT_TRUE(validate(job_with_limits(3, 2, 1, 240.0), 2.0, 3).empty());
  JobModel bad;
  EXPECT_THROW((void)parse_penalty("lost-work", "--penalty", ""), InputError);
  EXPECT_THROW((void)parse_penalty("late:3", "--penalty", ""), InputError);
  EXPECT_THROW((void)parse_penalty("restart-delay:-2", "--penalty", ""), InputError);
}

// ---- exact distribution against brute-force enumeration with the path pricer ----------------

TEST(ExactDistribution, EqualsEnumerationOfAllPathsWithThePathPricer) {
  // Three states, a dense matrix, a short job: enumerate every path of T steps, price each
  // with duration_on_path, and compare the probability of each duration with the DP.
  const Eigen::MatrixXd p = (Eigen::MatrixXd(3, 3) << 0.6, 0.3, 0.1, 0.2, 0.5, 0.3, 0.3, 0.3, 0.4).finished();
  climate::SeaStateProcess process = climate::stationary_process(climate::MarkovChain{1.0, p});
  const Eigen::VectorXd start = (Eigen::VectorXd(3) << 0.5, 0.3, 0.2).finished();
  for (const std::string penalty : {"none", "lost-work:2", "restart-delay:1"}) {
    JobModel job = job_with_limits(3, 2, 1, 3.5);  // 4 steps, last partial
    apply_penalty(job, penalty);
    const auto exact = exact_distribution(job, process, start, {1e-14, 12});
    const int T = 11;
    std::vector<double> pmf(T, 0.0);
    std::vector<int> path(T);
    std::function<void(int, double)> walk = [&](int t, double prob) {
      if (t == T) {
        if (auto r = duration_on_path(job, path, 1.0)) pmf[static_cast<std::size_t>(std::lround(r->duration_h + 0.5)) - 1] += prob;
        return;
      }
      for (int s = 0; s < 3; ++s) {
        path[static_cast<std::size_t>(t)] = s;
        walk(t + 1, prob * (t == 0 ? start(s) : p(path[static_cast<std::size_t>(t - 1)], s)));
      }
    };
    walk(0, 1.0);
    for (int k = 0; k < T; ++k) EXPECT_NEAR(exact.pmf.at(static_cast<std::size_t>(k)), pmf[static_cast<std::size_t>(k)], 1e-13) << penalty << " k=" << k;
    EXPECT_DOUBLE_EQ(exact.shortfall_h, 0.5);
  }
}

// ---- exact against the plain dynamic programme on every shipped chain ------------------------

// The reference: the rule table of job_rules.hpp applied cell by cell, (phase, state) -> next
// phase, then a dense product with the step's matrix; no columns, segments, sparse rows or
// skipped rows. Returns the pmf until the unfinished mass falls below 1e-12.
namespace {
std::vector<double> plain_dynamic_programme(const JobModel& job, const climate::SeaStateProcess& process,
                                            const Eigen::VectorXd& start) {
  const detail::RuleTable rules = detail::compile_rules(job, process.time_step_h);
  const int S = rules.states, Q = rules.phases;
  Eigen::MatrixXd mass = Eigen::MatrixXd::Zero(Q, S), after(Q, S);
  mass.row(rules.start_phase) = start.transpose();
  std::vector<double> pmf;
  for (std::size_t t = 0; t < 100'000 && mass.sum() >= 1e-12; ++t) {
    after.setZero();
    double finished = 0.0;
    for (int q = 0; q < Q; ++q)
      for (int s = 0; s < S; ++s) {
        const detail::Action& a = rules.at(q, s);
        (a.next_phase < 0 ? finished : after(a.next_phase, s)) += mass(q, s);
      }
    pmf.push_back(finished);
    mass = after * process.transition_after_step(t);
  }
  return pmf;
}
}  // namespace

TEST(ExactDistribution, EqualsThePlainDynamicProgrammeOnEveryShippedChainPenaltyAndHysteresis) {
  struct Case {
    std::string name;
    climate::SeaStateProcess process;
    int stop_k, resume_k;
  };
  std::vector<Case> cases;
  const auto marin = climate::read_climate((test::source_dir() / "climates/northsea-marin1986").string());
  cases.push_back({"marin", climate::stationary_process(marin.require_chain()), 3, 3});
  cases.push_back({"marin hysteresis", climate::stationary_process(marin.require_chain()), 3, 2});
  const auto nora3 = climate::read_climate((test::source_dir() / "climates/northsea-nora3-2000").string());
  ASSERT_TRUE(nora3.monthly.has_value());
  cases.push_back({"nora3", climate::stationary_process(nora3.require_chain()), 4, 4});
  cases.push_back({"nora3 from 15 March", climate::monthly_process(*nora3.monthly, 3, 15), 4, 3});
  for (const Case& c : cases) {
    const auto states = c.process.state_count();
    const Eigen::VectorXd start = climate::stationary_distribution(c.process.matrices.front());
    for (const std::string penalty : {"none", "lost-work:12", "restart-delay:6"}) {
      JobModel job = job_with_limits(states, static_cast<std::size_t>(c.stop_k), static_cast<std::size_t>(c.resume_k), 47.0);
      apply_penalty(job, penalty);
      const auto exact = exact_distribution(job, c.process, start, {1e-12, 100'000});
      const auto reference = plain_dynamic_programme(job, c.process, start);
      ASSERT_GT(reference.size(), 24u) << c.name;
      double worst = 0.0;
      for (std::size_t k = 0; k < std::max(exact.pmf.size(), reference.size()); ++k)
        worst = std::max(worst, std::abs((k < exact.pmf.size() ? exact.pmf[k] : 0.0) - (k < reference.size() ? reference[k] : 0.0)));
      EXPECT_LT(worst, 1e-12) << c.name << " " << penalty;
    }
  }
}

// ---- exact against Monte Carlo on the MARIN North Sea chain ----------------------------------

class ExactVersusMonteCarlo : public ::testing::TestWithParam<std::string> {};

TEST_P(ExactVersusMonteCarlo, MeanWithinThreeStandardErrorsAndP90Within2Percent) {
  const auto process = northsea();
  const auto start = stationary(process);
  JobModel job = job_with_limits(8, 3, 3, 240.0);  // Hs < 3 m workable
  apply_penalty(job, GetParam());
  const auto exact = exact_distribution(job, process, start);
  EXPECT_LT(exact.tail_mass, 1e-9);
  SimulationOptions options;
  options.realisations = 200'000;
  options.seed = 2026;
  const auto mc = simulate(job, process, start, options);
  EXPECT_NEAR(mc.mean_h, mean_h(exact), 3.0 * mc.standard_error_h) << GetParam();
  EXPECT_NEAR(quantile_h(mc.distribution, 0.9), quantile_h(exact, 0.9), 0.02 * quantile_h(exact, 0.9));
  EXPECT_NEAR(mc.std_h, std_h(exact), 0.02 * std_h(exact));
  EXPECT_NEAR(mc.distribution.mean_interruptions, exact.mean_interruptions, 0.03 * exact.mean_interruptions + 0.01);
  EXPECT_NEAR(mc.distribution.mean_waiting_h, exact.mean_waiting_h, 0.03 * exact.mean_waiting_h + 0.1);
  // Bookkeeping holds for the expectations too: mean elapsed = work + waiting + penalty.
  EXPECT_NEAR(mean_h(exact), job.work_h + exact.mean_waiting_h + exact.mean_penalty_h, 1e-6 * mean_h(exact));
}

INSTANTIATE_TEST_SUITE_P(Penalties, ExactVersusMonteCarlo,
                         ::testing::Values("none", "lost-work:24", "restart-delay:24"));

// The whole distribution, with hysteresis too: the Kolmogorov distance between the Monte Carlo
// and the exact CDF stays below the 1 % critical value 1.63 / sqrt(N) of the Kolmogorov-Smirnov
// test (conservative for a discrete law).
class MonteCarloDistribution : public ::testing::TestWithParam<std::tuple<std::string, int>> {};

TEST_P(MonteCarloDistribution, KolmogorovDistanceToTheExactCdfBelowTheOnePercentLevel) {
  const auto process = northsea();
  const auto start = stationary(process);
  const auto& [penalty, resume_k] = GetParam();
  JobModel job = job_with_limits(8, 3, static_cast<std::size_t>(resume_k), 120.0);
  apply_penalty(job, penalty);
  const auto exact = exact_distribution(job, process, start);
  SimulationOptions options;
  options.realisations = 200'000;
  options.seed = 11;
  const auto mc = simulate(job, process, start, options);
  double fe = 0.0, fm = 0.0, distance = 0.0;
  for (std::size_t k = 0; k < std::max(exact.pmf.size(), mc.distribution.pmf.size()); ++k) {
    fe += k < exact.pmf.size() ? exact.pmf[k] : 0.0;
    fm += k < mc.distribution.pmf.size() ? mc.distribution.pmf[k] : 0.0;
    distance = std::max(distance, std::abs(fe - fm));
  }
  EXPECT_LT(distance, 1.63 / std::sqrt(static_cast<double>(options.realisations))) << penalty << " resume " << resume_k;
  EXPECT_NEAR(mc.distribution.mean_penalty_h, exact.mean_penalty_h, 0.03 * exact.mean_penalty_h + 0.1) << penalty;
}

INSTANTIATE_TEST_SUITE_P(PenaltiesAndHysteresis, MonteCarloDistribution,
                         ::testing::Combine(::testing::Values("none", "lost-work:24", "restart-delay:12"),
                                            ::testing::Values(3, 2)));

TEST(Simulate, ResultsDoNotDependOnTheThreadCount) {
  const auto process = northsea();
  JobModel job = job_with_limits(8, 4, 3, 100.0);
  apply_penalty(job, "lost-work:12");
  SimulationOptions one;
  one.realisations = 20'000;
  one.threads = 1;
  SimulationOptions two = one;
  two.threads = 2;
  const auto a = simulate(job, process, stationary(process), one);
  const auto b = simulate(job, process, stationary(process), two);
  EXPECT_EQ(a.mean_h, b.mean_h);
  EXPECT_EQ(a.std_h, b.std_h);
  EXPECT_EQ(a.distribution.pmf, b.distribution.pmf);
  EXPECT_EQ(b.threads_used, 2);
}

TEST(ExactDistribution, PenaltiesAndHysteresisOnlyEverLengthenTheJob) {
  const auto process = northsea();
  const auto start = stationary(process);
  const JobModel base = job_with_limits(8, 3, 3, 240.0);
  const double m0 = mean_h(exact_distribution(base, process, start));
  JobModel zero = base;
  apply_penalty(zero, "lost-work:0");
  EXPECT_NEAR(mean_h(exact_distribution(zero, process, start)), m0, 1e-9);
  for (const std::string pen : {"lost-work:24", "restart-delay:24"}) {
    JobModel j = base;
    apply_penalty(j, pen);
    EXPECT_GT(mean_h(exact_distribution(j, process, start)), m0 + 10.0) << pen;
  }
  const JobModel hysteresis = job_with_limits(8, 3, 2, 240.0);
  EXPECT_GT(mean_h(exact_distribution(hysteresis, process, start)), m0);
  // All states workable: the job takes exactly its work.
  const auto always = exact_distribution(job_with_limits(8, 8, 8, 240.0), process, start);
  EXPECT_DOUBLE_EQ(mean_h(always), 240.0);
  EXPECT_DOUBLE_EQ(always.mean_interruptions, 0.0);
}

TEST(ExactDistribution, StartInAGivenState) {
  const auto process = northsea();
  const JobModel job = job_with_limits(8, 3, 3, 240.0);
  Eigen::VectorXd calm = Eigen::VectorXd::Zero(8), storm = Eigen::VectorXd::Zero(8);
  calm(0) = 1.0;
  storm(7) = 1.0;
  EXPECT_LT(mean_h(exact_distribution(job, process, calm)), mean_h(exact_distribution(job, process, storm)));
}

TEST(ExactVersusMonteCarloSeasonal, AScheduleOfTwoMatricesAgreesToo) {
  // A "seasonal" process alternating every 50 steps between the MARIN matrix and a rougher
  // one runs the step-by-step Monte Carlo engine; it must agree with the exact DP too.
  auto process = northsea();
  Eigen::MatrixXd rough = process.matrices.front();
  for (Eigen::Index i = 0; i + 1 < rough.rows(); ++i) {  // shift 0.03 of the stay upwards
    const double shift = std::min(0.03, rough(i, i));
    rough(i, i) -= shift;
    rough(i, i + 1) += shift;
  }
  process.matrices.push_back(rough);
  process.schedule.assign(100, 0);
  std::fill(process.schedule.begin() + 50, process.schedule.end(), 1);
  process.offset = 25;
  JobModel job = job_with_limits(8, 3, 2, 240.0);
  apply_penalty(job, "restart-delay:12");
  const auto start = stationary(process);
  const auto exact = exact_distribution(job, process, start);
  SimulationOptions options;
  options.realisations = 100'000;
  const auto mc = simulate(job, process, start, options);
  EXPECT_NEAR(mc.mean_h, mean_h(exact), 3.0 * mc.standard_error_h);
  EXPECT_NEAR(quantile_h(mc.distribution, 0.9), quantile_h(exact, 0.9), 0.02 * quantile_h(exact, 0.9));
  // The rougher season makes the job longer than the stationary MARIN climate alone.
  EXPECT_GT(mean_h(exact), mean_h(exact_distribution(job, northsea(), start)));
}
