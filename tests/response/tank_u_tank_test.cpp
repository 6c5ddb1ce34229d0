// U-tube tank: coefficients, static GM loss against the free-surface closed form, natural
// frequency, the quadratic duct loss against the dissipated power, angle limits.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "response/tank/u_tank.hpp"

namespace tank = workability::response::tank;
using std::numbers::pi;

namespace {
// The MARIN tank of the 80 m DSV (method.md section 5): 8.0 m long, duct 0.8 m, wing tank width 2.5 m.
tank::UTankGeometry marin_tank() {
  tank::UTankGeometry t;
  t.wing_tank_width_m = 2.5;
  t.tank_length_m = 8.0;
  t.duct_height_m = 0.8;
  t.centre_distance_m = 13.0;
  t.fluid_height_m = 1.5;
  t.wing_tank_height_m = 4.0;
  t.duct_depth_below_roll_axis_m = 0.5;
  t.fluid_density_kg_m3 = 1025.0;
  t.linear_loss_mu_1_s = 0.05;
  t.quadratic_loss_coefficient = 1.5;
  return t;
}
constexpr double g = 9.80665;
}  // namespace

TEST(UTank, DefaultsAreInvalidAndTheMarinTankIsValid) {
  EXPECT_FALSE(tank::validate(tank::UTankGeometry{}).empty());
  EXPECT_TRUE(tank::validate(marin_tank()).empty());
  auto t = marin_tank();
  t.wing_tank_height_m = 1.0;
  const auto problems = tank::validate(t);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0], "wing_tank_height_m = 1 violates wing_tank_height_m > fluid_height_m (= 1.5)");
}

TEST(UTank, StaticGmLossEqualsTheFreeSurfaceClosedForm) {
  // Heel phi with the fluid surface level across both wing tanks: the fluid at athwartships
  // position y rises y phi, so the heeling moment is rho_t g t phi * 2 int y^2 dy over one wing
  // = rho_t g t phi (b_r W^2 / 2 + b_r^3 / 6). The U-tank model keeps the first term (the
  // connected column); the second is each wing's own free surface, (b_r/W)^2/3 relative.
  const auto t = marin_tank();
  const double volume = 3992.0, rho = 1025.0;
  const double br = t.wing_tank_width_m, W = t.centre_distance_m;
  const double connected = t.fluid_density_kg_m3 * g * t.tank_length_m * br * W * W / 2.0;
  const auto c = tank::tank_coefficients(t, g);
  EXPECT_NEAR(tank::tank_roll_impedance(c, 0.0, c.b_tau).real(), connected, 1e-9 * connected);
  EXPECT_NEAR(tank::tank_roll_impedance(c, 0.0, c.b_tau).imag(), 0.0, 1e-9 * connected);
  EXPECT_NEAR(tank::static_gm_loss_m(t, volume, rho), connected / (rho * g * volume), 1e-12);
  // Numerical integral of the moment of the moved fluid (midpoint rule over both wings).
  double integral = 0.0;
  const int n = 10000;
  for (int side = -1; side <= 1; side += 2)
    for (int i = 0; i < n; ++i) {
      const double y = side * (W / 2.0 - br / 2.0 + (i + 0.5) * br / n);
      integral += t.fluid_density_kg_m3 * g * t.tank_length_m * y * y * br / n;
    }
  EXPECT_NEAR(integral, connected * (1.0 + br * br / (3.0 * W * W)), 1e-6 * integral);
  // For the MARIN tank: GM loss = 1025 * 2.5 * 13^2 * 8 / 2 / (1025 * 3992) = 0.4233 m.
  EXPECT_NEAR(tank::static_gm_loss_m(t, volume, rho), 0.42334, 1e-5);
}

TEST(UTank, NaturalFrequencyIsWhereTheUndampedResponseIsUnbounded) {
  auto t = marin_tank();
  const double wt = tank::tank_natural_frequency(t, g);
  EXPECT_NEAR(wt, std::sqrt(g / (1.5 + 13.0 * 2.5 / 1.6)), 1e-12);
  const auto c = tank::tank_coefficients(t, g);
  EXPECT_NEAR(std::sqrt(c.c_tau / c.a_tau), wt, 1e-12);
  // With a small damping, |tau/phi| peaks at w_tau (scan on a fine grid).
  double best_w = 0.0, best = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const double w = 0.2 + i * 1e-4;
    const double a = std::abs(tank::tank_angle_per_roll(c, w, 1e-3 * c.c_tau));
    if (a > best) best = a, best_w = w;
  }
  EXPECT_NEAR(best_w, wt, 2e-4);
}

TEST(UTank, QuadraticDuctLossDissipatesThePowerOfThePressureLoss) {
  // Power lost in the duct: dp * volume flux = 1/2 rho K v_d^3 * (h_d t) with v_d = W b_r tau' / (2 h_d).
  const auto t = marin_tank();
  const auto c = tank::tank_coefficients(t, g);
  const double tau_dot = 0.03;
  const double vd = t.centre_distance_m * t.wing_tank_width_m * tau_dot / (2.0 * t.duct_height_m);
  const double power = 0.5 * t.fluid_density_kg_m3 * t.quadratic_loss_coefficient * vd * vd * vd * t.duct_height_m *
                       t.tank_length_m;
  EXPECT_NEAR(c.b_tau2 * tau_dot * tau_dot * tau_dot, power, 1e-9 * power);
}

TEST(UTank, AngleLimitIsSetByTheShallowerOfDryingAndOverflowing) {
  auto t = marin_tank();  // h0 1.5, height 4.0: drying first, 2 * 1.5 / 13
  EXPECT_NEAR(tank::tank_angle_limit_rad(t), 3.0 / 13.0, 1e-15);
  t.fluid_height_m = 3.0;  // overflow first: 2 * 1.0 / 13
  EXPECT_NEAR(tank::tank_angle_limit_rad(t), 2.0 / 13.0, 1e-15);
}
