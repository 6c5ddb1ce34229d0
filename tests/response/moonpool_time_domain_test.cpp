// The water column in the time domain (CVODE) against the frequency domain, the closed-form
// piston period, the energy balance per cycle and the amplitude dependence.
#include <gtest/gtest.h>

#include "moonpool_fixtures.hpp"

#include <cmath>
#include <numbers>

#include "response/moonpool/moonpool.hpp"
#include "response/moonpool/time_domain.hpp"
#include "response/moonpool/water_column.hpp"

using namespace workability::response::moonpool;

namespace {
constexpr double rho = 1025.0;
constexpr double g = 9.80665;
constexpr double one_percent = 0.01;

using workability::test::marin_moonpool;

// A regular wave with the keel pressure of the moonpool and a ship motion that is neither
// zero nor in phase with the wave, so that the coupling terms are exercised.
RegularWave wave_at(const WaterColumn& column, const Moonpool& m, double omega, double amplitude) {
  RegularWave w;
  w.omega_rad_s = omega;
  w.amplitude_m = amplitude;
  w.force_n_per_m = keel_pressure_force(m, column, Eigen::Vector2d(-8.0, 0.0), omega, std::numbers::pi);
  w.ship_vertical_m_per_m = std::polar(0.6, -0.7);
  return w;
}
}  // namespace

TEST(TimeDomainOptions, DefaultsAreValid) { EXPECT_TRUE(validate(TimeDomainOptions{}).empty()); }

TEST(TimeDomainOptions, ValidateNamesTheField) {
  TimeDomainOptions o;
  o.samples_per_period = 4;
  const auto problems = validate(o);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0], "samples_per_period = 4 violates samples_per_period >= 8");
}

TEST(MoonpoolTimeDomain, WithoutQuadraticDampingEqualsTheLinearFrequencyDomainSolution) {
  auto m = marin_moonpool();
  m.quadratic_loss_coefficient = 0.0;
  m.linear_damping_ratio = 0.08;
  auto column = make_water_column(m, rho, g);
  column.variable_mass = false;  // the same (linear) equation as the frequency domain
  const double w0 = column.natural_frequency_rad_s();
  // From rest and without shooting: the periodic state is reached by time marching alone, so
  // the answer owes nothing to the frequency-domain start.
  TimeDomainOptions from_rest;
  from_rest.start_from_rest = true;
  from_rest.shooting_iterations = 0;
  for (const double ratio : {0.5, 0.9, 1.0, 1.1, 1.6}) {
    const auto wave = wave_at(column, m, ratio * w0, 0.5);
    const auto td = simulate_regular_wave(column, wave, from_rest);
    ASSERT_EQ(td.termination, Termination::periodic) << td.message;
    EXPECT_GT(td.periods_simulated, 10) << "w/w0 = " << ratio;  // a real transient was marched out
    const auto fd = linear_relative_motion(column, wave, column.linear_damping);
    EXPECT_NEAR(td.relative_motion_rao, std::abs(fd), one_percent * std::abs(fd)) << "w/w0 = " << ratio;
    EXPECT_NEAR(std::remainder(td.phase_rad - std::arg(fd), 2 * std::numbers::pi), 0.0, 0.01) << "w/w0 = " << ratio;
  }
}

TEST(MoonpoolTimeDomain, FreeOscillationHasTheClosedFormPistonPeriod) {
  const auto m = marin_moonpool();
  auto column = make_water_column(m, rho, g);
  column.linear_damping = 0.0;
  column.quadratic_damping = 0.0;
  const double closed = 2.0 * std::numbers::pi * std::sqrt((4.4 + 0.46 * std::sqrt(std::numbers::pi * 9.0)) / g);
  column.variable_mass = false;
  const auto decay = simulate_free_decay(column, 0.5, 20.0 * closed);
  ASSERT_GE(decay.upward_zero_crossings_s.size(), 19u);
  EXPECT_NEAR(decay.mean_period_s, closed, 1e-5 * closed);
  // With the column length T + h the small-amplitude period is the same.
  column.variable_mass = true;
  const auto small = simulate_free_decay(column, 0.01, 20.0 * closed);
  EXPECT_NEAR(small.mean_period_s, closed, 1e-4 * closed);
}

TEST(MoonpoolTimeDomain, WorkByDampingEqualsWorkInputPerCycle) {
  const auto m = marin_moonpool();  // quadratic keel loss, default coefficient
  for (const bool variable : {false, true}) {
    auto column = make_water_column(m, rho, g);
    column.variable_mass = variable;
    for (const double ratio : {0.8, 1.0, 1.3}) {
      const auto r = simulate_regular_wave(column, wave_at(column, m, ratio * column.natural_frequency_rad_s(), 1.0));
      ASSERT_EQ(r.termination, Termination::periodic) << r.message;
      ASSERT_GT(r.work_damping_j, 0.0);
      EXPECT_NEAR(r.work_input_j + r.work_mass_change_j, r.work_damping_j, one_percent * r.work_damping_j)
          << "variable mass " << variable << ", w/w0 = " << ratio;
      // The damping work also follows from the first harmonic alone, (8/3) w^2 b2 |H|^3 (the
      // describing function's equal-energy statement), within the higher-harmonic content.
      const double h = std::abs(r.first_harmonic_m);
      const double w = ratio * column.natural_frequency_rad_s();
      EXPECT_NEAR(r.work_damping_j, 8.0 / 3.0 * w * w * column.quadratic_damping * h * h * h, 0.05 * r.work_damping_j);
    }
  }
}

TEST(MoonpoolTimeDomain, RelativeRaoAtResonanceFallsWithWaveAmplitude) {
  const auto m = marin_moonpool();
  const auto column = make_water_column(m, rho, g);
  const double w0 = column.natural_frequency_rad_s();
  double previous = std::numeric_limits<double>::infinity();
  for (const double a : {0.1, 0.5, 1.0}) {
    const auto wave = wave_at(column, m, w0, a);
    const auto r = simulate_regular_wave(column, wave);
    ASSERT_EQ(r.termination, Termination::periodic) << r.message;
    EXPECT_LT(r.relative_motion_rao, previous) << "amplitude " << a;
    previous = r.relative_motion_rao;
    // Second method: the describing-function solution of the same equation.
    const double dfm = std::abs(equivalent_linear_relative_motion(column, wave).relative_motion_m_per_m);
    EXPECT_NEAR(r.relative_motion_rao, dfm, 0.05 * dfm) << "amplitude " << a;
  }
}

TEST(MoonpoolTimeDomain, KeepsSamplesOfTheLastPeriods) {
  const auto m = marin_moonpool();
  const auto column = make_water_column(m, rho, g);
  TimeDomainOptions o;
  o.keep_samples = true;
  const auto r = simulate_regular_wave(column, wave_at(column, m, 1.0, 1.0), o);
  ASSERT_EQ(r.h_m.size(), static_cast<std::size_t>(o.samples_per_period * o.average_periods));
  double max_abs = 0.0;
  for (double h : r.h_m) max_abs = std::max(max_abs, std::abs(h));
  EXPECT_DOUBLE_EQ(max_abs, r.max_abs_h_m);
  EXPECT_GE(r.max_abs_h_m, 0.95 * std::abs(r.first_harmonic_m));
}
