// Finite-depth dispersion (docs/method.md, "Waves in finite depth"): the relation itself, its
// shallow- and deep-water limits, and the group velocity's.
#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "waves/dispersion.hpp"

namespace waves = workability::waves;

TEST(Dispersion, SolvesTheRelationAtEveryDepth) {
  const double g = 9.81;
  for (double omega : {0.02, 0.1, 0.5, 1.0, 3.0})
    for (double h : {0.5, 5.0, 15.2, 100.0, 3000.0}) {
      const double k = waves::wave_number(omega, h, g);
      EXPECT_NEAR(g * k * std::tanh(k * h) / (omega * omega), 1.0, 1e-11) << omega << " rad/s, " << h << " m";
    }
}

TEST(Dispersion, ShallowAndDeepLimits) {
  const double g = 9.81;
  // kh = 0.02: k = w / sqrt(g h) (1 + (kh)^2 / 6 + ...), 7e-5 above.
  const double h = 15.0, omega = 0.02 * std::sqrt(g * h) / h;
  EXPECT_NEAR(waves::wave_number(omega, h, g) * std::sqrt(g * h) / omega, 1.0, 1e-4);
  EXPECT_NEAR(waves::group_velocity(omega, h, g) / std::sqrt(g * h), 1.0, 2e-4);
  // Deep: k = w^2 / g and c_g = g / (2 w).
  EXPECT_DOUBLE_EQ(waves::wave_number(1.0, std::numeric_limits<double>::infinity(), g), 1.0 / g);
  EXPECT_NEAR(waves::wave_number(1.0, 200.0, g), 1.0 / g, 1e-12);
  EXPECT_NEAR(waves::group_velocity(1.0, 200.0, g), 0.5 * g, 1e-9);
  EXPECT_THROW((void)waves::wave_number(0.0, 10.0), std::invalid_argument);
  EXPECT_THROW((void)waves::wave_number(1.0, -1.0), std::invalid_argument);
}
