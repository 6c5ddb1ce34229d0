// Lines and fenders (docs/mooring.md, "Lines and fenders"): tensions and stiffness by hand, the
// fender's compression and friction, and the tanker on four lines in the time domain against the
// frequency domain with the lines' linearised stiffness (decay period and irregular seas).
#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "hydro/io/wamit.hpp"
#include "mooring/cummins.hpp"
#include "mooring/lines.hpp"
#include "mooring_test_support.hpp"
#include "test_support.hpp"

namespace mooring = workability::mooring;
namespace hydro = workability::hydro;
namespace waves = workability::waves;
using namespace workability::mooring::test;

namespace {
constexpr double pi = std::numbers::pi;
mooring::MooringLine line(const Eigen::Vector3d& fairlead, const Eigen::Vector3d& bollard, double l0, double ea) {
  mooring::MooringLine l;
  l.name = "l";
  l.fairlead_body_m = fairlead;
  l.bollard_earth_m = bollard;
  l.unstretched_length_m = l0;
  l.axial_stiffness_n = ea;
  l.breaking_load_n = 1e7;
  return l;
}
/// The tanker on its four taut lines (mooring_test_support.hpp).
std::vector<mooring::MooringLine> four_lines() { return four_taut_lines(1e7); }
}  // namespace

TEST(Lines, TensionsForcesAndStiffnessByHand) {
  mooring::MooringLine l = line({10.0, 5.0, 0.0}, {120.0, 5.0, 0.0}, 100.0, 1e8);
  EXPECT_DOUBLE_EQ(mooring::line_tension(l, 101.0), 1e6);
  EXPECT_DOUBLE_EQ(mooring::line_tension(l, 99.0), 0.0);  // slack
  // At rest the line is 110 m: T = EA 0.1 along +x, at y = 5 m: Mz = -5 T.
  const auto f = mooring::mooring_forces({l}, {}, hydro::Vector6::Zero(), hydro::Vector6::Zero());
  EXPECT_NEAR(f.generalised(0), 1e7, 1e-3);
  EXPECT_NEAR(f.generalised(1), 0.0, 1e-6);
  EXPECT_NEAR(f.generalised(5), -5.0 * 1e7, 1e-2);
  // Surge 1 m towards the bollard: 109 m, T = 9e6.
  hydro::Vector6 x = hydro::Vector6::Zero();
  x(0) = 1.0;
  EXPECT_NEAR(mooring::mooring_forces({l}, {}, x, hydro::Vector6::Zero()).line_tension_n[0], 9e6, 1e-3);
  // Stiffness: axial EA / L0 = 1e6 N/m; transverse the geometric T / l = 1e7 / 110.
  const auto k = mooring::mooring_stiffness({l}, {});
  EXPECT_NEAR(k(0, 0), 1e6, 1.0);
  EXPECT_NEAR(k(1, 1), 1e7 / 110.0, 1e-2);
  // A load-extension curve replaces EA, linear between its points and along its last slope.
  l.curve.push_back({{0.0, 0.05, 0.10}, {0.0, 1e6, 4e6}});
  EXPECT_NEAR(mooring::line_tension(l, 102.5), 0.5e6, 1e-6);
  EXPECT_NEAR(mooring::line_tension(l, 115.0), 7e6, 1e-3);
}

TEST(Lines, FenderPushesOnlyInCompressionAndFrictionOpposesSliding) {
  mooring::Fender f;
  f.name = "f";
  f.contact_body_m = {0.0, -20.0, 0.0};
  f.face_earth_m = {0.0, -20.0, 0.0};
  f.normal = {0.0, 1.0, 0.0};  // the quay on the starboard side, pushing to port
  f.deflection_m = {0.0, 0.5, 1.0};
  f.force_n = {0.0, 1e6, 3e6};
  f.friction = 0.2;
  hydro::Vector6 x = hydro::Vector6::Zero(), v = hydro::Vector6::Zero();
  x(1) = 0.1;  // away from the quay
  EXPECT_EQ(mooring::mooring_forces({}, {f}, x, v).fender_force_n[0], 0.0);
  x(1) = -0.25;  // into it
  v(0) = 1.0;    // sliding forward
  const auto pf = mooring::mooring_forces({}, {f}, x, v);
  EXPECT_NEAR(pf.fender_force_n[0], 0.5e6, 1e-6);
  EXPECT_NEAR(pf.generalised(1), 0.5e6, 1e-6);
  EXPECT_NEAR(pf.generalised(0), -0.2 * 0.5e6 * std::tanh(100.0), 1e-6);
  // The friction acts at the contact point, 20 m to starboard of the body's reference point
  // (which has moved with the body), against the forward sliding: Mz = x Fy - y Fx.
  EXPECT_NEAR(pf.generalised(5), -(-20.0) * (-0.2 * 0.5e6 * std::tanh(100.0)), 1e-3);
}

TEST(Lines, MooredTankerSurgeDecayHasTheFrequencyDomainsPeriod) {
  WORKABILITY_REQUIRE_SHARED("hydro/wamit-tanker/tanker.1");
  const auto db = hydro::read_wamit((workability::test::shared_data() / "hydro/wamit-tanker/tanker").string());
  mooring::CumminsModel m = mooring::cummins_model(db);
  m.damping.setZero();
  m.lines = four_lines();
  const hydro::Matrix6 k_lines = mooring::mooring_stiffness(m.lines, {});
  mooring::CumminsOptions o;
  o.duration_s = 400.0;
  o.initial_displacement(0) = 1.0;
  const auto res = mooring::simulate_cummins(m, {}, o);
  const std::vector<double> crossings = zero_upcrossings(res, 0);
  ASSERT_GE(crossings.size(), 4u);
  const double period = (crossings[3] - crossings[0]) / 3.0;
  // Frequency domain: the surge-heave-pitch block of -w^2 (M + A(w)) + C + K_lines singular.
  auto det = [&](double w) {
    const hydro::Matrix6 z = -w * w * (db.mass + interpolate(db, db.added_mass, w)) + db.hydrostatic_stiffness + k_lines;
    Eigen::Matrix3d b;
    const int dof[3] = {0, 2, 4};
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) b(r, c) = z(dof[r], dof[c]);
    return b.determinant();
  };
  double lo = 2 * pi / 80.0, hi = 2 * pi / 20.0;
  ASSERT_LT(det(lo) * det(hi), 0.0);
  for (int it = 0; it < 60; ++it) {
    const double w = 0.5 * (lo + hi);
    (det(w) * det(lo) > 0.0 ? lo : hi) = w;
  }
  std::printf("moored tanker surge decay: %.3f s; frequency domain %.3f s; line stiffness %.4g N/m\n", period, 2 * pi / lo,
              k_lines(0, 0));
  EXPECT_NEAR(k_lines(0, 0), 4.0 * 6.2e7 / 100.0, 0.01 * 4.0 * 6.2e7 / 100.0);
  EXPECT_NEAR(period / (2 * pi / lo), 1.0, 0.01);
  // The tensions are recorded at every output step: at the start, 1 m ahead, a forward line is
  // stretched 1 %, an aft one 3 %.
  ASSERT_EQ(res.line_tension_n.size(), res.time_s.size());
  EXPECT_NEAR(res.line_tension_n.front()[0], 6.2e7 * 0.01, 1.0);
  EXPECT_NEAR(res.line_tension_n.front()[1], 6.2e7 * 0.03, 1.0);
}

TEST(Lines, MooredTankerInIrregularSeasAgainstTheFrequencyDomain) {
  WORKABILITY_REQUIRE_SHARED("hydro/wamit-tanker/tanker.1");
  const auto db = hydro::read_wamit((workability::test::shared_data() / "hydro/wamit-tanker/tanker").string());
  mooring::CumminsModel m = mooring::cummins_model(db);
  m.lines = four_lines();
  const hydro::Matrix6 k_lines = mooring::mooring_stiffness(m.lines, {});
  waves::SpectrumParameters p;
  p.shape = waves::SpectrumShape::pierson_moskowitz;
  p.hs_m = 2.0;
  p.period_s = 10.0;
  p.period_kind = waves::PeriodKind::tp;
  std::size_t ib = 0;
  for (std::size_t k = 0; k < db.heading_count(); ++k)
    if (std::abs(db.heading_rad[k] - 140.0 * pi / 180.0) < 1e-6) ib = k;
  ASSERT_NEAR(db.heading_rad[ib], 140.0 * pi / 180.0, 1e-6);
  const auto comps = mooring::wave_components(db, ib, waves::make_spectrum(p), 0.25, 1.6, 300, 11u);
  mooring::CumminsOptions o;
  o.duration_s = 3.0 * 3600.0 + 600.0;
  o.ramp_s = 300.0;
  o.second_order = false;  // first order only: the frequency domain's linear response
  const auto res = mooring::simulate_cummins(m, comps, o);
  const hydro::Vector6 variance_fd = first_order_variance(db, comps, k_lines, db.external_damping);
  const hydro::Vector6 variance_td = record_variance(res, 600.0);
  for (int d = 0; d < 6; ++d) {
    const double ratio = std::sqrt(variance_td(d) / variance_fd(d));
    std::printf("moored tanker, waves from 40 deg off the bow, Hs 2 m Tp 10 s, DOF %d: significant %.4g (time) / %.4g (frequency) = %.4f\n",
                d + 1, 4 * std::sqrt(variance_td(d)), 4 * std::sqrt(variance_fd(d)), ratio);
  }
  // Measured: surge 0.998, heave 1.003, roll 1.011, pitch 1.003, yaw 1.013. Sway, held only by
  // the lines' geometric stiffness T / l (a period of minutes, hardly damped), keeps some of the
  // start-up (1.058) and is left out.
  for (int d : {0, 2, 3, 4, 5}) {
    EXPECT_NEAR(std::sqrt(variance_td(d) / variance_fd(d)), 1.0, 0.02) << d;
  }
}

TEST(Lines, MooredTankerSlowDriftAgainstNewmansDiscreteSpectrum) {
  WORKABILITY_REQUIRE_SHARED("hydro/wamit-tanker/tanker.9");
  const auto db = hydro::read_wamit((workability::test::shared_data() / "hydro/wamit-tanker/tanker").string());
  ASSERT_TRUE(db.added_mass_zero);
  mooring::CumminsModel m = mooring::cummins_model(db);
  m.lines = four_lines();
  // Extra linear surge damping, 10 % of critical, so that 3-hour records of the slow surge
  // settle (with the .frc's 4.1e5 N s/m alone, 1.3 %, one record holds some 20 independent
  // samples of it).
  const double k = mooring::mooring_stiffness(m.lines, {})(0, 0);
  const double mass = db.mass(0, 0) + (*db.added_mass_zero)(0, 0);
  const double b_extra = 0.2 * std::sqrt(k * mass);
  m.damping(0, 0) += b_extra;
  waves::SpectrumParameters p;
  p.shape = waves::SpectrumShape::pierson_moskowitz;
  p.hs_m = 3.0;
  p.period_s = 9.0;
  p.period_kind = waves::PeriodKind::tp;
  std::size_t head = 0;
  for (std::size_t i = 0; i < db.heading_count(); ++i)
    if (std::abs(db.heading_rad[i] - pi) < 1e-6) head = i;
  // Surge's receptance at the difference frequency mu, with A11 and B11 linear from (0, A(0), 0)
  // to the database's first frequency.
  auto surge_receptance = [&](double mu) {
    double a = 0.0, b = 0.0;
    if (mu < db.omega_rad_s.front()) {
      const double t = mu / db.omega_rad_s.front();
      a = (1.0 - t) * (*db.added_mass_zero)(0, 0) + t * db.added_mass.front()(0, 0);
      b = t * db.radiation_damping.front()(0, 0);
    } else {
      a = interpolate(db, db.added_mass, mu)(0, 0);
      b = interpolate(db, db.radiation_damping, mu)(0, 0);
    }
    return 1.0 / std::complex<double>(-mu * mu * (db.mass(0, 0) + a) + k, mu * (b + m.damping(0, 0)));
  };
  double mean_td = 0.0, mean_fd = 0.0, var_td = 0.0, var_fd = 0.0;
  const int seeds = 4;
  for (int seed = 1; seed <= seeds; ++seed) {
    const auto comps = mooring::wave_components(db, head, waves::make_spectrum(p), 0.25, 1.6, 300, static_cast<unsigned>(seed));
    ASSERT_EQ(comps.drift_per_amplitude_squared.size(), 300u);
    mooring::CumminsOptions o;
    o.duration_s = 3.0 * 3600.0 + 600.0;
    o.ramp_s = 300.0;
    o.output_step_s = 0.5;
    const auto res = mooring::simulate_cummins(m, comps, o);
    double sum = 0.0, sq = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < res.time_s.size(); ++i)
      if (res.time_s[i] >= 600.0) {
        sum += res.displacement[i](0);
        sq += res.displacement[i](0) * res.displacement[i](0);
        ++n;
      }
    mean_td += sum / static_cast<double>(n) / seeds;
    var_td += (sq / static_cast<double>(n) - (sum / static_cast<double>(n)) * (sum / static_cast<double>(n))) / seeds;
    // The same components: the mean drift sum a^2 D over the stiffness; the slow force's pairs
    // 2 w_i w_j cos((w_i - w_j) t + ...), w = a sqrt(D) (D < 0 in head seas: same sign for all),
    // each through the surge receptance; plus the first-order surge.
    double mean_force = 0.0, var = 0.0;
    std::vector<double> w(300);
    for (std::size_t c = 0; c < 300; ++c) {
      const double d = comps.drift_per_amplitude_squared[c](0);
      mean_force += comps.amplitude_m[c] * comps.amplitude_m[c] * d;
      w[c] = comps.amplitude_m[c] * std::sqrt(std::abs(d));
    }
    for (std::size_t i = 0; i < 300; ++i)
      for (std::size_t j = i + 1; j < 300; ++j) {
        const double mu = std::abs(comps.omega_rad_s[i] - comps.omega_rad_s[j]);
        var += 0.5 * std::pow(2.0 * w[i] * w[j], 2) * std::norm(surge_receptance(mu));
      }
    var += first_order_variance(db, comps, mooring::mooring_stiffness(m.lines, {}), m.damping)(0);
    mean_fd += mean_force / k / seeds;
    var_fd += var / seeds;
  }
  std::printf("moored tanker, head seas Hs 3 m Tp 9 s: mean surge %.4f m (time domain) / %.4f m (mean drift / k); surge std "
              "%.4f m / %.4f m (Newman, discrete) = %.3f\n",
              mean_td, mean_fd, std::sqrt(var_td), std::sqrt(var_fd), std::sqrt(var_td / var_fd));
  EXPECT_LT(mean_fd, 0.0);  // pushed astern
  EXPECT_NEAR(mean_td / mean_fd, 1.0, 0.03);
  EXPECT_NEAR(std::sqrt(var_td / var_fd), 1.0, 0.15);
}
