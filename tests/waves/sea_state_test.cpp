#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <vector>

#include "core/error.hpp"
#include "waves/sea_state.hpp"
#include "waves/statistics.hpp"

using namespace workability;
using namespace workability::waves;

namespace {
constexpr double deg = std::numbers::pi / 180.0;

std::vector<double> directions_every(double step_deg) {
  std::vector<double> d;
  for (double a = 0.0; a < 360.0 - 1e-9; a += step_deg) d.push_back(a * deg);
  return d;
}

double sum(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); }

Spectrum jonswap(double hs, double tp) {
  SpectrumParameters p;
  p.hs_m = hs;
  p.period_s = tp;
  return make_spectrum(p);
}
}  // namespace

TEST(Spreading, WeightsSumToOneAndAreSymmetricAboutTheMean) {
  const auto dirs = directions_every(10.0);
  for (const Spreading sp : {Spreading{SpreadingKind::cos_2s, 1.0}, Spreading{SpreadingKind::cos_2s, 15.0},
                             Spreading{SpreadingKind::cos_n, 2.0}, Spreading{SpreadingKind::cos_n, 4.0},
                             Spreading{SpreadingKind::long_crested, 0.0}}) {
    const auto w = direction_weights(sp, 180.0 * deg, dirs);
    EXPECT_NEAR(sum(w), 1.0, 1e-14) << to_string(sp.kind);
    for (std::size_t j = 1; j < 18; ++j) EXPECT_NEAR(w[18 + j], w[18 - j], 1e-15) << to_string(sp.kind);
    EXPECT_EQ(*std::max_element(w.begin(), w.end()), w[18]);
  }
}

TEST(Spreading, CosNIsZeroBeyondNinetyDegrees) {
  const auto dirs = directions_every(15.0);
  const auto w = direction_weights({SpreadingKind::cos_n, 2.0}, 180.0 * deg, dirs);
  for (std::size_t j = 0; j < dirs.size(); ++j) {
    const double delta = std::abs(dirs[j] - std::numbers::pi);
    if (delta >= 0.5 * std::numbers::pi - 1e-9) {
      EXPECT_EQ(w[j], 0.0) << j;
    } else {
      EXPECT_GT(w[j], 0.0) << j;
    }
  }
  // cos^2 on 15 deg steps: weights cos^2(d) / sum, sum over d = 0, +-15, ..., +-75 = 1 + 2 * 2.5 = 6.
  EXPECT_NEAR(w[12], 1.0 / 6.0, 1e-14);
  EXPECT_NEAR(w[14], std::pow(std::cos(30.0 * deg), 2) / 6.0, 1e-14);
}

TEST(Spreading, FineDiscreteWeightsApproachTheNormalisedContinuousLaw) {
  // cos-2s: D(t) = Gamma(s+1) / (2 sqrt(pi) Gamma(s+1/2)) cos^{2s}(t/2), integral over the circle 1.
  const auto dirs = directions_every(1.0);
  for (double s : {1.0, 4.0, 10.0}) {
    const auto w = direction_weights({SpreadingKind::cos_2s, s}, 90.0 * deg, dirs);
    const double c = std::tgamma(s + 1.0) / (2.0 * std::sqrt(std::numbers::pi) * std::tgamma(s + 0.5));
    for (std::size_t j : {90u, 100u, 130u, 200u})
      EXPECT_NEAR(w[j] / (1.0 * deg), c * std::pow(std::cos(0.5 * (dirs[j] - 90.0 * deg)), 2.0 * s), 1e-9) << s;
  }
  // cos-n: D = Gamma(1 + n/2) / (sqrt(pi) Gamma(1/2 + n/2)) cos^n(t) on |t| < 90 deg (DNV-RP-C205 3.5.8).
  for (double n : {2.0, 6.0}) {
    const auto w = direction_weights({SpreadingKind::cos_n, n}, 0.0, dirs);
    const double c = std::tgamma(1.0 + n / 2.0) / (std::sqrt(std::numbers::pi) * std::tgamma(0.5 + n / 2.0));
    for (std::size_t j : {0u, 20u, 45u, 80u, 340u})
      EXPECT_NEAR(w[j] / (1.0 * deg), c * std::pow(std::cos(dirs[j]), n), 1e-9) << n;
  }
}

TEST(Spreading, LargeExponentApproachesLongCrested) {
  const auto dirs = directions_every(10.0);
  const auto omega = frequency_grid();
  // A response that depends on direction: |H|^2 = 1 + cos(beta) (any smooth function would do).
  Eigen::MatrixXd h2(static_cast<Eigen::Index>(omega.size()), static_cast<Eigen::Index>(dirs.size()));
  for (Eigen::Index j = 0; j < h2.cols(); ++j) h2.col(j).setConstant(1.0 + std::cos(dirs[static_cast<std::size_t>(j)]));
  const auto spectrum = jonswap(1.0, 8.0);
  const double mean = 150.0 * deg;
  const double m0_long = moments(omega, response_spectrum(h2, directional_spectrum(long_crested_sea(spectrum, mean), omega, dirs))).m0;
  double previous = std::numeric_limits<double>::infinity();
  for (double s : {1.0, 10.0, 100.0, 1000.0, 1e4}) {
    SeaState sea{{SeaComponent{spectrum, mean, {SpreadingKind::cos_2s, s}}}};
    const double m0 = moments(omega, response_spectrum(h2, directional_spectrum(sea, omega, dirs))).m0;
    const double difference = std::abs(m0 / m0_long - 1.0);
    EXPECT_LT(difference, previous) << s;
    previous = difference;
  }
  EXPECT_LT(previous, 1e-12);
  // Evaluated in logs: a huge exponent neither underflows to 0/0 nor loses the mean direction.
  const auto w = direction_weights({SpreadingKind::cos_n, 1e8}, mean, dirs);
  EXPECT_EQ(w[15], 1.0);
}

TEST(Spreading, LongCrestedBetweenDirectionsInterpolatesAndWrapsTheCircle) {
  const auto dirs = directions_every(10.0);
  auto w = direction_weights({}, 183.0 * deg, dirs);
  EXPECT_NEAR(w[18], 0.7, 1e-12);
  EXPECT_NEAR(w[19], 0.3, 1e-12);
  EXPECT_NEAR(sum(w), 1.0, 1e-15);
  w = direction_weights({}, 355.0 * deg, dirs);  // between 350 and 0 = 360
  EXPECT_NEAR(w[35], 0.5, 1e-12);
  EXPECT_NEAR(w[0], 0.5, 1e-12);
  w = direction_weights({}, -20.0 * deg, dirs);  // -20 deg is 340 deg
  EXPECT_EQ(w[34], 1.0);
  // A spread sea about 0 deg sees 350 deg and 10 deg alike.
  w = direction_weights({SpreadingKind::cos_2s, 3.0}, 0.0, dirs);
  EXPECT_NEAR(w[1], w[35], 1e-15);
}

TEST(Spreading, ImpossibleRequestsAreInputErrors) {
  try {
    (void)direction_weights({SpreadingKind::cos_n, 2.0}, 0.0, std::vector<double>{std::numbers::pi});
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "directions: no direction lies within the cos-n spreading about 0 deg: the 1 directions given must "
                 "cover the spread (cos-n: within 90 deg of the mean)");
  }
  EXPECT_THROW((void)direction_weights({SpreadingKind::cos_2s, 0.0}, 0.0, directions_every(10.0)), InputError);
  EXPECT_THROW((void)direction_weights({}, 0.0, std::vector<double>{}), InputError);
  EXPECT_THROW((void)direction_weights({}, 0.5, std::vector<double>{1.0}), InputError);
  EXPECT_EQ(validate(Spreading{SpreadingKind::cos_2s, -1.0}).at(0),
            "exponent = -1 violates 0 < exponent < inf (cos-2s spreading)");
  EXPECT_TRUE(validate(Spreading{}).empty());
  for (auto k : {SpreadingKind::long_crested, SpreadingKind::cos_2s, SpreadingKind::cos_n})
    EXPECT_EQ(parse_spreading_kind(to_string(k), "f", "w"), k);
  EXPECT_THROW((void)parse_spreading_kind("cos2", "f", "w"), InputError);
}

TEST(SeaState, TwoPeakSeaIsTheSumOfItsSystems) {
  const auto dirs = directions_every(15.0);
  const auto omega = frequency_grid();
  SpectrumParameters swell_p;
  swell_p.hs_m = 1.5;
  swell_p.period_s = 16.0;
  swell_p.gamma = 5.0;
  const SeaComponent wind{jonswap(2.0, 7.0), 180.0 * deg, {SpreadingKind::cos_n, 2.0}};
  const SeaComponent swell{make_spectrum(swell_p), 225.0 * deg, {SpreadingKind::cos_2s, 20.0}};
  const SeaState sea{{wind, swell}};
  const Eigen::MatrixXd s = directional_spectrum(sea, omega, dirs);
  const Eigen::MatrixXd s_wind = directional_spectrum(SeaState{{wind}}, omega, dirs);
  const Eigen::MatrixXd s_swell = directional_spectrum(SeaState{{swell}}, omega, dirs);
  EXPECT_LT((s - s_wind - s_swell).cwiseAbs().maxCoeff(), 1e-15);
  // Rows sum to the point spectra.
  const Eigen::VectorXd point = density(wind.spectrum, omega) + density(swell.spectrum, omega);
  EXPECT_LT((s.rowwise().sum() - point).cwiseAbs().maxCoeff(), 1e-14);
  // The total m0 is (Hs_wind^2 + Hs_swell^2) / 16 to the accuracy of the grid (0.5 %).
  const double m0 = moments(omega, s.rowwise().sum()).m0;
  EXPECT_NEAR(m0 / ((4.0 + 2.25) / 16.0), 1.0, 0.005);
  // Swell energy peaks in the swell's direction, wind-sea energy in the wind's.
  Eigen::Index row = 0, col = 0;
  (void)s_swell.maxCoeff(&row, &col);
  EXPECT_EQ(col, 15);
  (void)s_wind.maxCoeff(&row, &col);
  EXPECT_EQ(col, 12);
}

TEST(Spreading, FoldedWeightsOnAHalfCircleEqualFullCircleWeightsOfASymmetricResponse) {
  std::vector<double> half, full;
  for (int j = 0; j <= 4; ++j) half.push_back(45.0 * j * deg);
  for (int j = 0; j < 8; ++j) full.push_back(45.0 * j * deg);
  // |H|^2 symmetric about x: depends on |beta| only.
  const auto h2 = [](double b) { return 1.0 + std::cos(b) + 0.3 * std::cos(2.0 * b); };
  for (const Spreading sp : {Spreading{}, Spreading{SpreadingKind::cos_n, 2.0}, Spreading{SpreadingKind::cos_2s, 4.0}}) {
    for (double mean_deg : {180.0, 150.0, 200.0, 10.0}) {
      const auto wf = direction_weights(sp, mean_deg * deg, full);
      const auto wh = folded_direction_weights(sp, mean_deg * deg, half);
      EXPECT_NEAR(sum(wh), 1.0, 1e-14);
      double on_full = 0.0, on_half = 0.0;
      for (std::size_t j = 0; j < full.size(); ++j) on_full += wf[j] * h2(full[j]);
      for (std::size_t j = 0; j < half.size(); ++j) on_half += wh[j] * h2(half[j]);
      EXPECT_NEAR(on_half, on_full, 1e-14) << to_string(sp.kind) << " " << mean_deg;
    }
  }
  // cos^2 about head seas: 180 and the two 135s of the circle, folded: 1/2 and 1/2.
  const auto w = folded_direction_weights({SpreadingKind::cos_n, 2.0}, 180.0 * deg, half);
  EXPECT_NEAR(w[4], 0.5, 1e-15);
  EXPECT_NEAR(w[3], 0.5, 1e-15);
  EXPECT_THROW((void)folded_direction_weights({}, 0.0, std::vector<double>{0.0, 4.0}), InputError);
}
