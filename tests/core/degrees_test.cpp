#include <gtest/gtest.h>

#include <numbers>

#include "core/degrees.hpp"

using namespace workability;

TEST(Degrees, HeadingsGivenInDegreesComeBackAsGiven) {
  for (const double d : {0.0, 15.0, 22.5, 60.0, 75.0, 120.0, 150.0, 165.0, 180.0, 270.0})
    EXPECT_EQ(to_degrees(d * std::numbers::pi / 180.0), d) << d;
  EXPECT_EQ(to_degrees(1.0), 57.29578);
}
