// The stay sampler of the Monte Carlo engine (jobs/stay_sampler.hpp): its tables against the
// closed form of a stay in one state and against matrix powers Q^(L-1) R, and its draws against
// the fundamental matrix (I - Q)^-1 (mean length, exit law), long stays continued included.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "climate/io/climate_reader.hpp"
#include "core/random_streams.hpp"
#include "jobs/stay_sampler.hpp"
#include "test_support.hpp"

using namespace workability;
using workability::jobs::detail::StaySampler;

namespace {

Eigen::MatrixXd marin() {
  const auto c = climate::read_climate((test::source_dir() / "climates/northsea-marin1986").string());
  return c.require_chain().transition;
}

std::vector<bool> first_k(int states, int k) {
  std::vector<bool> set(static_cast<std::size_t>(states));
  for (int s = 0; s < states; ++s) set[static_cast<std::size_t>(s)] = s < k;
  return set;
}

}  // namespace

TEST(StaySampler, AStayInOneStateIsGeometric) {
  const Eigen::MatrixXd p = marin();
  // The set {state 1} alone: P(L, j) = P(1,1)^(L-1) P(1, j).
  std::vector<bool> set(8, false);
  set[1] = true;
  const StaySampler sampler(p, set);
  ASSERT_GT(sampler.horizon(1), 3u);
  for (std::uint64_t length = 1; length <= sampler.horizon(1); ++length)
    for (int j = 0; j < 8; ++j) {
      if (j == 1) continue;
      const double expected = std::pow(p(1, 1), static_cast<double>(length - 1)) * p(1, j);
      EXPECT_NEAR(sampler.tabulated(1, length, j), expected, 1e-15 * (1.0 + expected)) << length << " " << j;
    }
  // The horizon is the first length whose survival P(1,1)^L falls to the continuation level.
  const double survival = std::pow(p(1, 1), static_cast<double>(sampler.horizon(1)));
  EXPECT_LE(survival, StaySampler::continuation_probability);
  EXPECT_GT(survival / p(1, 1), StaySampler::continuation_probability);
}

TEST(StaySampler, TablesAreMatrixPowersOfTheChainWithinTheSet) {
  const Eigen::MatrixXd p = marin();
  const int k = 3;  // Hs < 3 m
  const StaySampler sampler(p, first_k(8, k));
  const Eigen::MatrixXd q = p.topLeftCorner(k, k), r = p.topRightCorner(k, 8 - k);
  for (int e = 0; e < k; ++e) {
    Eigen::MatrixXd power = Eigen::MatrixXd::Identity(k, k);  // Q^(L-1)
    for (std::uint64_t length = 1; length <= sampler.horizon(e); ++length) {
      const Eigen::RowVectorXd law = power.row(e) * r;
      for (int j = 0; j < 8 - k; ++j)
        EXPECT_NEAR(sampler.tabulated(e, length, k + j), law(j), 1e-15) << e << " " << length << " " << j;
      power = power * q;
    }
    EXPECT_EQ(sampler.tabulated(e, sampler.horizon(e) + 1, k), 0.0);  // continued beyond, not tabulated
  }
}

TEST(StaySampler, DrawsFollowTheFundamentalMatrixIncludingContinuedStays) {
  const Eigen::MatrixXd p = marin();
  // The set of states 1..5 (Hs 1-6 m): long stays, so that some draws are continued past the
  // horizon, and two ways out (down to state 0 and up to state 6) on the tri-diagonal chain.
  const std::vector<int> in = {1, 2, 3, 4, 5}, out = {0, 6, 7};
  std::vector<bool> set(8, false);
  for (const int s : in) set[static_cast<std::size_t>(s)] = true;
  const StaySampler sampler(p, set);
  const auto n = static_cast<Eigen::Index>(in.size());
  Eigen::MatrixXd q(n, n), r(n, static_cast<Eigen::Index>(out.size()));
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) q(i, j) = p(in[static_cast<std::size_t>(i)], in[static_cast<std::size_t>(j)]);
    for (std::size_t j = 0; j < out.size(); ++j) r(i, static_cast<Eigen::Index>(j)) = p(in[static_cast<std::size_t>(i)], out[j]);
  }
  const Eigen::MatrixXd fundamental = (Eigen::MatrixXd::Identity(n, n) - q).inverse();
  const Eigen::VectorXd mean = fundamental * Eigen::VectorXd::Ones(n);  // E[L] per entry
  const Eigen::VectorXd second = fundamental * (2.0 * mean - Eigen::VectorXd::Ones(n));  // E[L^2]
  const Eigen::MatrixXd exit_law = fundamental * r;
  for (Eigen::Index i = 0; i < n; ++i) {
    const int e = in[static_cast<std::size_t>(i)];
    auto engine = make_fast_engine(7, static_cast<std::uint64_t>(e));
    auto next32 = [&engine] { return static_cast<std::uint32_t>(engine()); };
    const int draws = 400'000;
    double sum = 0.0;
    std::vector<double> exits(8, 0.0);
    std::uint64_t beyond_horizon = 0;
    for (int d = 0; d < draws; ++d) {
      const auto stay = sampler.draw(e, UINT64_MAX, next32);
      sum += static_cast<double>(stay.length);
      ASSERT_FALSE(set.at(static_cast<std::size_t>(stay.exit)));
      exits[static_cast<std::size_t>(stay.exit)] += 1.0;
      beyond_horizon += stay.length > sampler.horizon(e) ? 1 : 0;
    }
    const double sd = std::sqrt(second(i) - mean(i) * mean(i));
    EXPECT_NEAR(sum / draws, mean(i), 4.0 * sd / std::sqrt(draws)) << "entry " << e;
    EXPECT_GT(beyond_horizon, 0u) << "entry " << e;
    for (std::size_t j = 0; j < out.size(); ++j) {
      const double pj = exit_law(i, static_cast<Eigen::Index>(j));
      EXPECT_NEAR(exits[static_cast<std::size_t>(out[j])] / draws, pj,
                  4.0 * std::sqrt(std::max(0.0, pj * (1 - pj)) / draws) + 1e-12)
          << "entry " << e << " exit " << out[j];
    }
  }
  // Both ways out are taken from the middle of the set.
  EXPECT_GT(exit_law(2, 0), 0.05);
  EXPECT_GT(exit_law(2, 1), 0.05);
}
