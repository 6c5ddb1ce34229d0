// The Cummins equation (docs/mooring.md): retardation functions against the database they come
// from, A(inf) by Ogilvie against WAMIT's, energy conservation without damping, a heave decay
// against the frequency domain's natural period, and irregular-wave responses against the
// frequency domain on the same wave components.
#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "hydro/io/wamit.hpp"
#include "mooring/cummins.hpp"
#include "mooring/retardation.hpp"
#include "waves/sea_state.hpp"
#include "mooring_test_support.hpp"
#include "test_support.hpp"

namespace mooring = workability::mooring;
namespace hydro = workability::hydro;
namespace waves = workability::waves;
using namespace workability::mooring::test;

namespace {
constexpr double pi = std::numbers::pi;
hydro::HydroDB tanker() {
  return hydro::read_wamit((workability::test::shared_data() / "hydro/wamit-tanker/tanker").string());
}
std::size_t heading_index(const hydro::HydroDB& db, double heading) {
  for (std::size_t k = 0; k < db.heading_rad.size(); ++k)
    if (std::abs(db.heading_rad[k] - heading) < 1e-6) return k;
  ADD_FAILURE() << "no heading " << heading;
  return 0;
}
/// Linear interpolation of a database's A or B at w.
}  // namespace

TEST(Retardation, TankerKernelGivesItsDampingAndAddedMassBack) {
  WORKABILITY_REQUIRE_SHARED("hydro/wamit-tanker/tanker.1");
  const hydro::HydroDB db = tanker();
  ASSERT_TRUE(db.added_mass_infinite);
  const mooring::Retardation r = mooring::retardation_functions(db);
  EXPECT_EQ(r.added_mass_infinite_source, "database");
  // The kernel has died out at the end of the memory.
  for (int d : {0, 1, 2, 3, 4, 5}) {
    EXPECT_LT(std::abs(r.kernel.back()(d, d)), 0.02 * std::abs(r.kernel.front()(d, d))) << d;
  }
  // B and A back from the kernel at the wave frequencies that matter (0.3 to 1.2 rad/s).
  for (double w : {0.3, 0.5, 0.7, 0.9, 1.2}) {
    const auto b = mooring::damping_from_retardation(r, w), b_db = interpolate(db, db.radiation_damping, w);
    const auto a = mooring::added_mass_from_retardation(r, w), a_db = interpolate(db, db.added_mass, w);
    for (int d : {1, 2, 3, 4, 5}) {
      std::printf("tanker w %.1f DOF %d: B %.5g (db %.5g), A %.5g (db %.5g)\n", w, d + 1, b(d, d), b_db(d, d), a(d, d),
                  a_db(d, d));
      EXPECT_NEAR(a(d, d) / a_db(d, d), 1.0, 0.03) << w << " " << d;
      double peak = 0.0;
      for (const auto& bk : db.radiation_damping) peak = std::max(peak, bk(d, d));
      // Where the damping matters (above 5 % of its peak): within 5 % (measured: 0.6 %). Far
      // below its peak the 40 s memory cuts off the slow tail (yaw at 0.3 rad/s: -18 %).
      if (b_db(d, d) > 0.05 * peak) {
        EXPECT_NEAR(b(d, d) / b_db(d, d), 1.0, 0.05) << w << " " << d;
      }
    }
  }
  // Ogilvie's A(inf) against WAMIT's own (PER = 0) in heave, sway, pitch.
  for (int d : {1, 2, 4}) {
    std::printf("tanker A(inf) DOF %d: Ogilvie %.5g, WAMIT %.5g\n", d + 1, r.added_mass_infinite_ogilvie(d, d),
                (*db.added_mass_infinite)(d, d));
    EXPECT_NEAR(r.added_mass_infinite_ogilvie(d, d) / (*db.added_mass_infinite)(d, d), 1.0, 0.05) << d;
  }
}

TEST(Cummins, EnergyIsConservedWithoutDamping) {
  WORKABILITY_REQUIRE_SHARED("hydro/wamit-tanker/tanker.1");
  mooring::CumminsModel m = mooring::cummins_model(tanker());
  for (auto& k : m.retardation.kernel) k.setZero();
  m.damping.setZero();
  mooring::CumminsOptions o;
  o.duration_s = 200.0;
  o.initial_displacement(2) = 1.0;
  o.initial_displacement(4) = 0.01;
  const auto res = mooring::simulate_cummins(m, {}, o);
  // E = v' (M + A(inf)) v / 2 + x' C x / 2 at every step.
  const double e0 = 0.5 * o.initial_displacement.dot(m.stiffness * o.initial_displacement);
  double emax = 0.0;
  for (std::size_t i = 0; i < res.displacement.size(); ++i) {
    const hydro::Vector6& v = res.velocity[i];
    const double e = 0.5 * v.dot(m.inertia * v) + 0.5 * res.displacement[i].dot(m.stiffness * res.displacement[i]);
    emax = std::max(emax, std::abs(e / e0 - 1.0));
  }
  std::printf("energy drift without damping over 200 s (20 heave periods): %.3g\n", emax);
  EXPECT_LT(emax, 5e-5);  // measured 1.4e-5: Runge-Kutta's own dissipation
}

TEST(Cummins, RollDecayHasTheFrequencyDomainsNaturalPeriod) {
  WORKABILITY_REQUIRE_SHARED("hydro/wamit-tanker/tanker.1");
  const hydro::HydroDB db = tanker();
  mooring::CumminsModel m = mooring::cummins_model(db);
  m.damping.setZero();  // without the .frc's roll damping: radiation alone, a lightly damped roll
  mooring::CumminsOptions o;
  o.duration_s = 300.0;
  o.initial_displacement(3) = 0.1;
  const auto res = mooring::simulate_cummins(m, {}, o);
  const std::vector<double> crossings = zero_upcrossings(res, 3);
  ASSERT_GE(crossings.size(), 5u);
  const double period = (crossings[4] - crossings[0]) / 4.0;
  // Frequency domain: the w where the sway-roll-yaw block of -w^2 (M + A(w)) + C is singular
  // (roll couples with sway and yaw through the mass and the added mass).
  auto det = [&](double w) {
    const hydro::Matrix6 z = -w * w * (db.mass + interpolate(db, db.added_mass, w)) + db.hydrostatic_stiffness;
    Eigen::Matrix3d b;
    const int dof[3] = {1, 3, 5};
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) b(r, c) = z(dof[r], dof[c]);
    return b.determinant();
  };
  double lo = 2 * pi / 30.0, hi = 2 * pi / 6.0;
  ASSERT_LT(det(lo) * det(hi), 0.0);
  for (int it = 0; it < 60; ++it) {
    const double w = 0.5 * (lo + hi);
    (det(w) * det(lo) > 0.0 ? lo : hi) = w;
  }
  const double natural = 2 * pi / lo;
  std::printf("tanker roll decay: period %.3f s, frequency domain %.3f s\n", period, natural);
  EXPECT_NEAR(period / natural, 1.0, 0.01);
}

TEST(Cummins, IrregularWavesReproduceTheFrequencyDomain) {
  WORKABILITY_REQUIRE_SHARED("hydro/wamit-tanker/tanker.1");
  const hydro::HydroDB db = tanker();
  const mooring::CumminsModel m = mooring::cummins_model(db);
  const waves::Spectrum s = pierson_moskowitz(2.0, 10.0);
  for (double heading : {pi, pi / 2}) {
    const std::size_t ib = heading_index(db, heading);
    const auto comps = mooring::wave_components(db, ib, s, 0.25, 1.6, 300, 7u);
    mooring::CumminsOptions o;
    o.duration_s = 3.0 * 3600.0 + 300.0;
    o.ramp_s = 60.0;
    o.second_order = false;  // first order only: the frequency domain's linear response
    const auto res = mooring::simulate_cummins(m, comps, o);
    // The same components in the frequency domain: variance sum |xi_i|^2 a_i^2 / 2.
    const hydro::Vector6 variance_fd = first_order_variance(db, comps, hydro::Matrix6::Zero(), db.external_damping);
    const hydro::Vector6 variance_td = record_variance(res, 300.0);
    // Sway, surge and yaw have no restoring: the start-up leaves them drifting, so their
    // variance over a record is not the frequency domain's; the restored DOF are compared.
    // Measured: heave 1.012 (head) and 1.013 (beam), pitch 1.000, roll 1.005.
    for (int d : heading == pi ? std::vector<int>{2, 4} : std::vector<int>{2, 3}) {
      const double ratio = std::sqrt(variance_td(d) / variance_fd(d));
      std::printf("tanker Hs 2 m Tp 10 s heading %.0f deg DOF %d: significant %.4g (time domain) / %.4g (frequency domain) = %.4f\n",
                  heading * 180 / pi, d + 1, 4 * std::sqrt(variance_td(d)), 4 * std::sqrt(variance_fd(d)), ratio);
      EXPECT_NEAR(ratio, 1.0, 0.02) << heading << " " << d;
    }
  }
}

TEST(Cummins, ShortCrestedSeasReproduceTheFrequencyDomain) {
  // cos-2s (s = 8) about 150 deg: each component its own direction, its force the database's
  // excitation there (linear between headings, mirrored beyond 180 deg). The time domain against
  // the frequency domain on the same components (tight), and against the directional spectral
  // integral of the RAOs with the same spreading (looser: 2000 drawn directions, a handful of
  // them near the lightly damped roll resonance).
  WORKABILITY_REQUIRE_SHARED("hydro/wamit-tanker/tanker.1");
  const hydro::HydroDB db = tanker();
  const mooring::CumminsModel m = mooring::cummins_model(db);
  const waves::Spectrum s = pierson_moskowitz(2.0, 10.0);
  const waves::Spreading spreading{waves::SpreadingKind::cos_2s, 8.0};
  const double mean = 150.0 * pi / 180.0;
  const auto comps = mooring::wave_components_spread(db, mean, spreading, s, 0.25, 1.6, 2000, 7u);
  ASSERT_EQ(comps.heading_rad.size(), 2000u);
  double beyond = 0.0;
  for (double b : comps.heading_rad) beyond += b > pi ? 1.0 : 0.0;
  EXPECT_GT(beyond, 10.0);  // some directions lie beyond 180 deg: the mirror is used
  mooring::CumminsOptions o;
  o.duration_s = 3.0 * 3600.0 + 300.0;
  o.ramp_s = 60.0;
  o.second_order = false;
  const auto res = mooring::simulate_cummins(m, comps, o);
  const hydro::Vector6 variance_fd = first_order_variance(db, comps, hydro::Matrix6::Zero(), db.external_damping);
  const hydro::Vector6 variance_td = record_variance(res, 300.0);
  // The directional integral: sum over the database's headings of the folded spreading weights
  // times the long-crested variance on a fine frequency grid.
  const std::vector<double> weights = waves::folded_direction_weights(spreading, mean, db.heading_rad);
  hydro::Vector6 variance_spectral = hydro::Vector6::Zero();
  for (std::size_t ib = 0; ib < db.heading_count(); ++ib) {
    if (weights[ib] < 1e-9) continue;
    const auto fine = mooring::wave_components(db, ib, s, 0.25, 1.6, 2000, 3u);
    variance_spectral += weights[ib] * first_order_variance(db, fine, hydro::Matrix6::Zero(), db.external_damping);
  }
  for (int d : {2, 3, 4}) {
    const double same = std::sqrt(variance_td(d) / variance_fd(d)), spectral = std::sqrt(variance_td(d) / variance_spectral(d));
    std::printf("tanker, cos-2s s=8 about 150 deg, DOF %d: significant %.4g (time) / %.4g (same components) = %.4f; / %.4g "
                "(directional integral) = %.4f\n",
                d + 1, 4 * std::sqrt(variance_td(d)), 4 * std::sqrt(variance_fd(d)), same, 4 * std::sqrt(variance_spectral(d)),
                spectral);
    EXPECT_NEAR(same, 1.0, 0.02) << d;
    EXPECT_NEAR(spectral, 1.0, 0.10) << d;
  }
}

TEST(Cummins, DirectionsBeyondTheDatabaseAreMirroredShiftedOrTakenAcrossTheSeam) {
  WORKABILITY_REQUIRE_SHARED("hydro/wamit-tanker/tanker.1");
  const hydro::HydroDB db = tanker();  // headings 0 .. 180 deg
  const double w = 0.6, d = pi / 180.0;
  const auto at160 = mooring::excitation_at_direction(db, w, 160 * d);
  // 200 deg (and -160 deg, the same direction) is the mirror of 160 deg: surge, heave and pitch
  // kept, sway, roll and yaw of opposite sign.
  for (double b : {200.0, -160.0}) {
    const auto f = mooring::excitation_at_direction(db, w, b * d);
    for (int dof = 0; dof < 6; ++dof) {
      const double sign = (dof == 1 || dof == 3 || dof == 5) ? -1.0 : 1.0;
      EXPECT_NEAR(std::abs(f(dof) - sign * at160(dof)), 0.0, 1e-9 * std::abs(at160(dof)) + 1e-6) << b << " " << dof;
    }
  }
  // 160 deg plus a turn is 160 deg.
  EXPECT_NEAR(std::abs(mooring::excitation_at_direction(db, w, (160 + 360) * d)(2) - at160(2)), 0.0, 1e-6);
  // The same ship on a database around the whole circle (0 .. 350 deg, the other side written
  // as the mirror): across its seam, at 355 deg, the interpolation between 350 and 0 deg equals
  // the half-circle database's mirror of 5 deg.
  hydro::HydroDB full = db;
  full.heading_rad.clear();
  for (int b = 0; b < 360; b += 10) full.heading_rad.push_back(b * d);
  full.excitation.assign(db.omega_rad_s.size() * full.heading_rad.size(), hydro::ComplexVector6::Zero());
  for (std::size_t iw = 0; iw < db.omega_rad_s.size(); ++iw)
    for (std::size_t ib = 0; ib < full.heading_rad.size(); ++ib)
      full.excitation_at(iw, ib) = mooring::excitation_at_direction(db, db.omega_rad_s[iw], full.heading_rad[ib]);
  full.mean_drift.clear();
  const auto seam = mooring::excitation_at_direction(full, w, 355 * d);
  const auto mirror = mooring::excitation_at_direction(db, w, 355 * d);
  for (int dof = 0; dof < 6; ++dof)
    EXPECT_NEAR(std::abs(seam(dof) - mirror(dof)), 0.0, 1e-6 * std::abs(db.excitation_at(10, 0)(dof)) + 1e-3) << dof;
  EXPECT_THROW((void)mooring::excitation_at_direction(
                   [&] {
                     hydro::HydroDB part = db;  // 0 .. 90 deg only: 120 deg is beyond it
                     part.heading_rad.resize(10);
                     part.excitation.clear();
                     for (std::size_t iw = 0; iw < db.omega_rad_s.size(); ++iw)
                       for (std::size_t ib = 0; ib < 10; ++ib) part.excitation.push_back(db.excitation_at(iw, ib));
                     part.mean_drift.clear();
                     return part;
                   }(),
                   w, 120 * d),
               workability::InputError);
}
