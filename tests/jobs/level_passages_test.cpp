// The level-passage engine (docs/method.md section 7, "Long jobs by level passages") against
// the time-step engine, the reference, on every shipped chain with every penalty and with
// hysteresis; where it does not apply it says why, and `automatic` falls back to time steps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "climate/io/climate_reader.hpp"
#include "jobs/job_duration.hpp"
#include "jobs/level_passages.hpp"
#include "job_fixtures.hpp"
#include "test_support.hpp"

using namespace workability;
using namespace workability::jobs;

namespace {

ExactOptions with(ExactAlgorithm algorithm) {
  ExactOptions o;
  o.algorithm = algorithm;
  return o;
}

// Over the grid points both resolve (each ends where less than the tail tolerance is left, so
// one may stop a step or a few before the other).
double worst_difference(const DurationDistribution& a, const DurationDistribution& b) {
  return test::worst_difference(a.pmf, b.pmf);
}

struct Chain {
  std::string name;
  climate::SeaStateProcess process;
  std::size_t stop_k, resume_k;
};

std::vector<Chain> shipped_chains() {
  const auto marin = climate::read_climate((test::source_dir() / "climates/northsea-marin1986").string());
  const auto nora3 = climate::read_climate((test::source_dir() / "climates/northsea-nora3-2000").string());
  return {{"marin", climate::stationary_process(marin.require_chain()), 3, 3},
          {"marin hysteresis", climate::stationary_process(marin.require_chain()), 3, 2},
          {"nora3", climate::stationary_process(nora3.require_chain()), 4, 4},
          {"nora3 hysteresis", climate::stationary_process(nora3.require_chain()), 4, 3}};
}

}  // namespace

TEST(LevelPassages, EqualTheTimeStepEngineOnEveryShippedChainPenaltyAndHysteresis) {
  for (const Chain& c : shipped_chains()) {
    const Eigen::VectorXd start = climate::stationary_distribution(c.process.matrices.front());
    for (const std::string penalty : {"none", "lost-work:12", "lost-work:24", "restart-delay:6"}) {
      const JobModel job = test::job_with_limits(c.process.state_count(), c.stop_k, c.resume_k, 4001.0, penalty);
      const auto outcome = detail::level_passage_distribution(job, c.process, start, with(ExactAlgorithm::level_passages));
      ASSERT_TRUE(outcome.distribution.has_value()) << c.name << " " << penalty << ": " << outcome.reason;
      const DurationDistribution& fast = *outcome.distribution;
      const auto reference = exact_distribution(job, c.process, start, with(ExactAlgorithm::time_steps));
      const std::string label = c.name + " " + penalty;
      EXPECT_LT(worst_difference(fast, reference), 1e-12) << label;
      EXPECT_EQ(fast.shortfall_h, reference.shortfall_h) << label;
      EXPECT_NEAR(mean_h(fast), mean_h(reference), 1e-9 * mean_h(reference)) << label;
      EXPECT_NEAR(fast.mean_interruptions, reference.mean_interruptions, 1e-9 * (1.0 + reference.mean_interruptions)) << label;
      EXPECT_NEAR(fast.mean_waiting_h, reference.mean_waiting_h, 1e-9 * (1.0 + reference.mean_waiting_h)) << label;
      EXPECT_NEAR(fast.mean_penalty_h, reference.mean_penalty_h, 1e-9 * (1.0 + reference.mean_penalty_h)) << label;
      EXPECT_LT(fast.tail_mass, 1e-10) << label;
      EXPECT_LT(std::abs(fast.tail_mass - reference.tail_mass), 1e-10) << label;
      EXPECT_LE(outcome.floor_bound, 1e-12) << label;
      if (penalty.rfind("lost-work", 0) != 0) {
        EXPECT_EQ(outcome.floor_bound, 0.0) << label;  // progress never falls
      }
    }
  }
}

// With too few levels below, passages from low levels feel the floor of lost work and the
// distribution is wrong; the reported bound must cover the error: half the L1 distance (the
// total variation) is at most the probability that any passage differs from the table's.
TEST(LevelPassages, TheFloorBoundCoversTheErrorOfTooFewLevels) {
  const Chain c = shipped_chains().front();
  const Eigen::VectorXd start = climate::stationary_distribution(c.process.matrices.front());
  const JobModel job = test::job_with_limits(8, 3, 3, 2400.0, "lost-work:24");
  const auto reference = exact_distribution(job, c.process, start, with(ExactAlgorithm::time_steps));
  for (const long levels : {24L, 48L, 96L, 192L}) {
    const auto outcome = detail::level_passage_distribution(job, c.process, start, with(ExactAlgorithm::level_passages), levels);
    ASSERT_TRUE(outcome.distribution.has_value()) << outcome.reason;
    double l1 = 0.0;
    for (std::size_t k = 0; k < std::max(reference.pmf.size(), outcome.distribution->pmf.size()); ++k)
      l1 += std::abs((k < reference.pmf.size() ? reference.pmf[k] : 0.0) -
                     (k < outcome.distribution->pmf.size() ? outcome.distribution->pmf[k] : 0.0));
    EXPECT_LE(0.5 * l1, outcome.floor_bound + 1e-10) << levels;
    if (levels == 24) {
      EXPECT_GT(0.5 * l1, 1e-6);  // the floor is felt: the check has teeth
    }
  }
}

TEST(LevelPassages, ResultsDoNotDependOnTheThreadCount) {
  const Chain c = shipped_chains().front();
  const Eigen::VectorXd start = climate::stationary_distribution(c.process.matrices.front());
  const JobModel job = test::job_with_limits(8, 3, 3, 4000.0, "lost-work:24");
  ExactOptions one = with(ExactAlgorithm::level_passages), two = one;
  two.threads = 2;
  const auto a = exact_distribution(job, c.process, start, one), b = exact_distribution(job, c.process, start, two);
  EXPECT_EQ(a.pmf, b.pmf);
  EXPECT_EQ(a.mean_interruptions, b.mean_interruptions);
}

TEST(LevelPassages, SayWhyTheyDoNotApplyAndAutomaticFallsBackToTimeSteps) {
  const auto nora3 = climate::read_climate((test::source_dir() / "climates/northsea-nora3-2000").string());
  ASSERT_TRUE(nora3.monthly.has_value());
  const auto seasonal = climate::monthly_process(*nora3.monthly, 3, 15);
  const Eigen::VectorXd start = climate::stationary_distribution(seasonal.matrices.front());
  const JobModel job = test::job_with_limits(seasonal.state_count(), 4, 4, 2400.0, "lost-work:12");
  const auto outcome = detail::level_passage_distribution(job, seasonal, start, with(ExactAlgorithm::level_passages));
  EXPECT_FALSE(outcome.distribution.has_value());
  EXPECT_NE(outcome.reason.find("seasonal"), std::string::npos) << outcome.reason;
  EXPECT_THROW((void)exact_distribution(job, seasonal, start, with(ExactAlgorithm::level_passages)), std::invalid_argument);
  EXPECT_EQ(exact_distribution(job, seasonal, start).pmf, exact_distribution(job, seasonal, start, with(ExactAlgorithm::time_steps)).pmf);

  // A short job: the floor of lost work reaches most of it.
  const Chain c = shipped_chains().front();
  const Eigen::VectorXd calm = climate::stationary_distribution(c.process.matrices.front());
  const JobModel short_job = test::job_with_limits(8, 3, 3, 240.0, "lost-work:24");
  const auto short_outcome = detail::level_passage_distribution(short_job, c.process, calm, with(ExactAlgorithm::level_passages));
  EXPECT_FALSE(short_outcome.distribution.has_value());
  EXPECT_NE(short_outcome.reason.find("shorter than"), std::string::npos) << short_outcome.reason;
  EXPECT_EQ(exact_distribution(short_job, c.process, calm).pmf,
            exact_distribution(short_job, c.process, calm, with(ExactAlgorithm::time_steps)).pmf);
}

// Random chains of 2..6 states (some entries zero, some rows absorbing), random stop and resume
// limits, penalties and job lengths: level passages, wherever they apply, give the reference's
// distribution; where they do not, they say why instead of failing.
TEST(LevelPassages, AgreeWithTheReferenceOnRandomChains) {
  test::SplitMix uniform(12345);
  int applied = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const auto S = static_cast<Eigen::Index>(2 + static_cast<int>(uniform() * 5));
    Eigen::MatrixXd P(S, S);
    for (Eigen::Index i = 0; i < S; ++i) {
      for (Eigen::Index j = 0; j < S; ++j) P(i, j) = uniform() < 0.3 ? 0.0 : uniform();
      P(i, i) += 0.5;
      P(i, (i + 1) % S) += 0.05;  // a ring keeps the chain irreducible
      P(i, (i + S - 1) % S) += 0.05;
      if (trial % 10 == 3 && i == S - 1) P.row(i).setZero(), P(i, i) = 1.0;  // an absorbing storm
      P.row(i) /= P.row(i).sum();
    }
    climate::MarkovChain chain;
    chain.time_step_h = 1.0;
    chain.transition = P;
    const auto process = climate::stationary_process(chain);
    Eigen::VectorXd start = Eigen::VectorXd::Constant(S, 1.0 / static_cast<double>(S));
    const auto stop_k = static_cast<std::size_t>(1 + static_cast<int>(uniform() * static_cast<double>(S - 1)));
    const auto resume_k = static_cast<std::size_t>(1 + static_cast<int>(uniform() * static_cast<double>(stop_k)));
    const char* penalties[] = {"none", "lost-work:3", "lost-work:8", "restart-delay:4"};
    const std::string penalty = penalties[trial % 4];
    const JobModel job = test::job_with_limits(static_cast<std::size_t>(S), stop_k, std::min(resume_k, stop_k), 200.0 + 20.0 * trial, penalty);
    ExactOptions o = with(ExactAlgorithm::level_passages);
    o.max_steps = 10'000;
    const auto outcome = detail::level_passage_distribution(job, process, start, o);
    const std::string label = "trial " + std::to_string(trial) + " " + penalty;
    if (!outcome.distribution) {
      EXPECT_FALSE(outcome.reason.empty()) << label;
      continue;
    }
    ++applied;
    ExactOptions r = o;
    r.algorithm = ExactAlgorithm::time_steps;
    const auto reference = exact_distribution(job, process, start, r);
    EXPECT_LT(worst_difference(*outcome.distribution, reference), 1e-11) << label;
    EXPECT_NEAR(outcome.distribution->tail_mass, reference.tail_mass, 1e-9) << label;
  }
  EXPECT_GE(applied, 15);  // lost work on a weakly drifting chain is felt far up: those fall back
}
