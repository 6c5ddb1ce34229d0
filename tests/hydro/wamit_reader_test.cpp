#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>

#include <fmt/format.h>

#include "core/error.hpp"
#include "hydro/interpolation.hpp"
#include "hydro/io/wamit.hpp"
#include "test_support.hpp"

using namespace workability;

namespace {

constexpr double rho = 1025.0;
constexpr double g_tanker = 9.80665;

std::string tanker() { return (test::shared_data() / "hydro/wamit-tanker/tanker").string(); }

std::size_t index_of_period(const hydro::HydroDB& db, double period) {
  for (std::size_t k = 0; k < db.frequency_count(); ++k)
    if (std::abs(2 * std::numbers::pi / db.omega_rad_s[k] - period) < 1e-9) return k;
  ADD_FAILURE() << "period " << period << " not found";
  return 0;
}


}  // namespace

TEST(WamitReader, TankerIsDimensionalisedWithRhoGAndUlen) {
  WORKABILITY_REQUIRE_SHARED("hydro/wamit-tanker/tanker.1");
  const hydro::HydroDB db = hydro::read_wamit(tanker());
  ASSERT_EQ(db.frequency_count(), 58u);  // 60 periods in the .pot minus PER = -1 and 0
  ASSERT_EQ(db.heading_count(), 19u);
  EXPECT_DOUBLE_EQ(db.rho_kg_m3, rho);
  EXPECT_DOUBLE_EQ(db.g_m_s2, g_tanker);  // from tanker.out ("Gravity: 9.80665")
  EXPECT_TRUE(std::isinf(db.depth_m));     // HBOT = -1 in tanker.pot
  for (std::size_t k = 1; k < db.frequency_count(); ++k) EXPECT_GT(db.omega_rad_s[k], db.omega_rad_s[k - 1]);
  EXPECT_NEAR(db.heading_rad.back(), std::numbers::pi, 1e-12);

  // Rows of tanker.1 / .3 / .hst at T = 1.05 s, by hand: A = Abar rho, B = Bbar rho w, X = Xbar rho g.
  const std::size_t k = index_of_period(db, 1.05);
  const double w = 2 * std::numbers::pi / 1.05;
  EXPECT_NEAR(db.added_mass[k](0, 0), 1.431618e3 * rho, 1e-6);
  EXPECT_NEAR(db.radiation_damping[k](0, 0), 2.959514e1 * rho * w, 1e-6);
  EXPECT_NEAR(db.added_mass[k](2, 2), 1.890675e5 * rho, 1e-3);
  EXPECT_NEAR(db.radiation_damping[k](2, 2), 1.606953e2 * rho * w, 1e-6);
  const auto f = db.excitation_at(k, 18)(2);  // beta = 180 deg, heave
  EXPECT_NEAR(f.real(), -7.393099 * rho * g_tanker, 1e-6);
  EXPECT_NEAR(f.imag(), -2.097854e1 * rho * g_tanker, 1e-6);
  // .hst: C33 = Cbar rho g, C44 = Cbar rho g L^4; C46 is kept although C64 = 0 (not symmetrised).
  EXPECT_NEAR(db.hydrostatic_stiffness(2, 2), 1.022150e4 * rho * g_tanker, 1e-3);
  EXPECT_NEAR(db.hydrostatic_stiffness(3, 5), 3.746070e2 * rho * g_tanker, 1e-6);
  EXPECT_EQ(db.hydrostatic_stiffness(5, 3), 0.0);
  // PER = -1 is zero frequency, PER = 0 infinite frequency.
  ASSERT_TRUE(db.added_mass_zero && db.added_mass_infinite);
  EXPECT_NEAR((*db.added_mass_zero)(0, 0), 3.981569e3 * rho, 1e-6);
  EXPECT_NEAR((*db.added_mass_infinite)(2, 2), 1.893987e5 * rho, 1e-3);
  // .frc form 2: as given, including the file's M(2,6) = 0.
  EXPECT_DOUBLE_EQ(db.mass(0, 0), 94620210.0);
  EXPECT_DOUBLE_EQ(db.mass(2, 4), -371857425.30);
  EXPECT_DOUBLE_EQ(db.mass(1, 5), 0.0);
  EXPECT_DOUBLE_EQ(db.external_damping(3, 3), 1.56e9);
  EXPECT_DOUBLE_EQ(db.external_damping(0, 0), 4.1e5);
  EXPECT_TRUE(db.external_stiffness.isZero());
  EXPECT_NEAR(db.centre_of_gravity_m.x(), 3.93, 1e-12);
  EXPECT_NEAR(db.displaced_volume_m3, (92309.5 + 92313.2 + 92314.5) / 3, 1e-9);
}

namespace {
// Short-wave asymptote of the mean drift of a wall-sided hull (Faltinsen 1990, "Sea loads on
// ships and offshore structures", section 5.3): F = (rho g / 2) A^2 int_{L1} sin^2(theta + beta) n dl
// over the part L1 of the waterline the waves fall on, theta the waterline's angle to x. For
// beam seas (beta = 90 deg, waves towards +y) the sway force along +y from the waterline
// edges of tanker.gdf (z = 0), mirrored about y = 0 (ISY = 1).
double beam_sea_drift_asymptote_per_rho_g(const std::string& gdf) {
  std::ifstream in(gdf);
  std::string line;
  std::getline(in, line);
  std::getline(in, line);
  int isx = 0, isy = 0, n = 0;
  in >> isx >> isy;
  std::getline(in, line);
  in >> n;
  std::vector<double> v;
  for (double x; in >> x;) v.push_back(x);
  EXPECT_EQ(v.size(), 12u * static_cast<std::size_t>(n));
  EXPECT_EQ(isy, 1);
  double f = 0.0;
  for (std::size_t k = 0; 12 * (k + 1) <= v.size(); ++k)
    for (std::size_t a = 0; a < 4; ++a) {
      const std::size_t b = (a + 1) % 4;
      const double xa = v[12 * k + 3 * a], ya = v[12 * k + 3 * a + 1], za = v[12 * k + 3 * a + 2];
      const double xb = v[12 * k + 3 * b], yb = v[12 * k + 3 * b + 1], zb = v[12 * k + 3 * b + 2];
      if (std::abs(za) > 1e-6 || std::abs(zb) > 1e-6) continue;
      const double dx = xb - xa, dy = yb - ya, l = std::hypot(dx, dy);
      if (l < 1e-9) continue;
      // Each edge of the file's half (y >= 0) has a mirror on the weather side y <= 0, which
      // the waves from starboard fall on: sin^2(theta + 90 deg) = cos^2(theta), |n_y| = |dx| / l.
      const double c = dx / l;
      f += 0.5 * c * c * (std::abs(dx) / l) * l;
    }
  return f;
}
}  // namespace

TEST(WamitReader, TankerMeanDriftFromTheDotNine) {
  WORKABILITY_REQUIRE_SHARED("hydro/wamit-tanker/tanker.9");
  const hydro::HydroDB db = hydro::read_wamit(tanker());
  ASSERT_EQ(db.mean_drift.size(), db.frequency_count() * db.heading_count());
  EXPECT_NE(db.provenance.notes.find("mean drift from .9"), std::string::npos);
  // Rows of tanker.9 at T = 1.05 s, beta = 0, by hand: F = Fbar rho g ULEN (forces), rho g ULEN^2 (moments).
  const std::size_t k = index_of_period(db, 1.05);
  EXPECT_NEAR(db.mean_drift[k * db.heading_count() + 0](0), 3.245239 * rho * g_tanker, 1e-6);
  EXPECT_NEAR(db.mean_drift[k * db.heading_count() + 0](4), 9.076611e-1 * rho * g_tanker, 1e-6);
  // Physics: the drift pushes the ship the way the waves travel (head seas, beta = 180 deg:
  // towards -x; beam seas, 90 deg: towards +y) over the wave band, vanishes in long waves, and
  // in short beam waves is of the size of the wall-sided asymptote from the waterline.
  const std::size_t head = 18, beam = 9;
  ASSERT_NEAR(db.heading_rad[beam], std::numbers::pi / 2, 1e-12);
  double peak = 0.0;
  for (std::size_t iw = 0; iw < db.frequency_count(); ++iw)
    peak = std::max(peak, std::abs(db.mean_drift[iw * db.heading_count() + beam](1)));
  const double asymptote = beam_sea_drift_asymptote_per_rho_g(tanker() + ".gdf") * rho * g_tanker;
  for (std::size_t iw = 0; iw < db.frequency_count(); ++iw) {
    const double period = 2 * std::numbers::pi / db.omega_rad_s[iw];
    const auto& head_drift = db.mean_drift[iw * db.heading_count() + head];
    const auto& beam_drift = db.mean_drift[iw * db.heading_count() + beam];
    if (period > 3.0 && period < 12.0) {
      EXPECT_LT(head_drift(0), 0.0) << "T = " << period;
      EXPECT_GT(beam_drift(1), 0.0) << "T = " << period;
    }
    if (period > 25.0) {
      EXPECT_LT(std::abs(beam_drift(1)), 0.01 * peak) << "T = " << period;
    }
    if (period > 3.0 && period < 5.0) {
      // WAMIT's panels resolve these waves (lambda 14-39 m); below 3 s they do not.
      EXPECT_NEAR(beam_drift(1) / asymptote, 1.0, 0.25) << "T = " << period;
    }
  }
  std::printf("tanker beam-sea sway drift at T = 4.16 s: %.4g N/m^2; short-wave asymptote %.4g N/m^2\n",
              db.mean_drift[index_of_period(db, 4.16) * db.heading_count() + beam](1), asymptote);
}

TEST(WamitReader, FpsoFormOneMassFromVcgAndRadiiOfGyrationByHand) {
  WORKABILITY_REQUIRE_SHARED("hydro/wamit-fpso/fpso.frc");
  const hydro::HydroDB db = hydro::read_wamit((test::shared_data() / "hydro/wamit-fpso/fpso").string());
  // fpso.out: Volumes 97960.9 97961.0 97960.8; Center of Buoyancy x = 0.788631; fpso.frc:
  // VCG = -1, XPRDCT = diag(16.3, 54, 54); no density in form 1 nor in the .out: 1025.
  const double m = 1025.0 * 97960.9;
  const double xg = 0.788631, zg = -1.0;
  EXPECT_NEAR(db.mass(0, 0), m, 1e-6 * m);
  EXPECT_NEAR(db.mass(2, 2), m, 1e-6 * m);
  EXPECT_NEAR(db.mass(3, 3), m * 16.3 * 16.3, 1e-6 * m);
  EXPECT_NEAR(db.mass(4, 4), m * 54.0 * 54.0, 1e-6 * m);
  EXPECT_NEAR(db.mass(5, 5), m * 54.0 * 54.0, 1e-6 * m);
  // Couplings of a CG at (xg, 0, zg): M15 = M51 = m zg, M24 = M42 = -m zg, M26 = M62 = m xg, M35 = M53 = -m xg.
  EXPECT_NEAR(db.mass(0, 4), m * zg, 1e-6 * m);
  EXPECT_NEAR(db.mass(4, 0), m * zg, 1e-6 * m);
  EXPECT_NEAR(db.mass(1, 3), -m * zg, 1e-6 * m);
  EXPECT_NEAR(db.mass(1, 5), m * xg, 1e-6 * m);
  EXPECT_NEAR(db.mass(2, 4), -m * xg, 1e-6 * m);
  EXPECT_NEAR(db.mass(5, 1), m * xg, 1e-6 * m);
  EXPECT_NEAR(db.mass(3, 4), 0.0, 1e-9);
  EXPECT_NEAR(db.mass(0, 1), 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(db.g_m_s2, 9.81);
}

TEST(WamitReader, PotFilesInBothLayoutsGiveTheDepth) {
  const auto dir = test::temporary_folder("wamit_pot");
  // Alternative form 1 (IALTPOT = 1): header, ISOR, IRR, "HBOT XBODY...".
  test::write_file(dir / "a.pot", "header\n0\n0\n150.0 0 0 0 0\n0 1 0\n1 1\n1 1 1 1 1 1\n1\n5\n1\n0\n");
  EXPECT_DOUBLE_EQ(hydro::read_wamit_constants((dir / "a").string()).depth_m, 150.0);
  // Standard form: header, HBOT, "IRAD IDIFF", ...
  test::write_file(dir / "b.pot", "header\n-1\n1 1\n1\n5\n1\n0\n1\nb.gdf\n0 0 0 0\n1 1 1 1 1 1\n");
  EXPECT_TRUE(std::isinf(hydro::read_wamit_constants((dir / "b").string()).depth_m));
  test::write_file(dir / "c.pot", "header\n0\n1 1\n1\n5\n1\n0\n");
  EXPECT_EQ(test::input_error_message([&] { (void)hydro::read_wamit_constants((dir / "c").string()); }),
            (dir / "c.pot").string() + ": line 2: HBOT: water depth 0; expected > 0, or < 0 for infinite depth");
}

TEST(WamitReader, BadFilesNameTheFileLineAndField) {
  WORKABILITY_REQUIRE_SHARED("hydro/wamit-tanker/tanker.1");
  const auto dir = test::temporary_folder("wamit_bad");
  for (const char* ext : {"3", "hst", "frc", "out"})
    std::filesystem::copy_file(tanker() + "." + ext, dir / (std::string("t.") + ext));
  const auto prefix = (dir / "t").string();
  test::write_file(dir / "t.1", "  0.105000E+01     1     1  1.431618E+03  2.959514E+01\n  0.105000E+01     1     x  1.0E+03  2.0E+01\n");
  EXPECT_EQ(test::input_error_message([&] { (void)hydro::read_wamit(prefix); }), prefix + ".1: line 2: J: expected a number, got 'x'");
  test::write_file(dir / "t.1", "  0.105000E+01     7     1  1.431618E+03  2.959514E+01\n");
  EXPECT_EQ(test::input_error_message([&] { (void)hydro::read_wamit(prefix); }),
            prefix + ".1: line 1: I: expected a rigid-body mode 1..6, got 7 (generalised modes and several bodies are not supported)");
  test::write_file(dir / "t.1", "  0.105000E+01     1     1  1.431618E+03\n");
  EXPECT_EQ(test::input_error_message([&] { (void)hydro::read_wamit(prefix); }),
            prefix + ".1: line 1: B(I,J): expected at least 5 values on the line, found 4");
  // A .1 from another run (one period only) does not match the .3.
  test::write_file(dir / "t.1", "  0.105000E+01     1     1  1.431618E+03  2.959514E+01\n");
  EXPECT_EQ(test::input_error_message([&] { (void)hydro::read_wamit(prefix); }),
            prefix + ".3: 58 periods, but " + prefix + ".1 has 1; both must come from the same run");
  // A .3 row whose polar and Cartesian forms disagree (phase sign flipped).
  test::write_file(dir / "x.3", "  0.105000E+01  0.000000E+00     3  1.048163E+01 -1.433626E+01  1.015522E+01  2.595380E+00\n");
  EXPECT_EQ(test::input_error_message([&] { (void)hydro::read_wamit_complex_table((dir / "x.3").string()); }),
            (dir / "x.3").string() + ": line 1: Mod/Pha (10.48163, -14.33626 deg) disagree with Re/Im (10.15522, 2.59538)");
  // Form 1 without the .out: no displaced volume for the mass.
  test::write_file(dir / "f.frc", "FPSO\n1 0 1 1 0 0 0 0 1\n-1.00\n16.3 0 0\n0 54 0\n0 0 54\n0\n0\n");
  EXPECT_EQ(test::input_error_message([&] { (void)hydro::read_wamit_frc((dir / "f.frc").string(), 0, 1025.0, std::nullopt); }),
            (dir / "f.frc").string() +
                ": field VCG: alternative form 1 takes the mass from the displaced volume, but the .out with "
                "'Volumes (VOLX,VOLY,VOLZ)' was not found beside it");
  test::write_file(dir / "g.frc", "T\n1 0 1 1 0 0 0 0 1\n1025\n0 0 0\n1\n1 0 0 0 0 0\n0 1 0 0 0\n");
  EXPECT_EQ(test::input_error_message([&] { (void)hydro::read_wamit_frc((dir / "g.frc").string(), 0, 1025.0, std::nullopt); }),
            (dir / "g.frc").string() + ": line 7: mass matrix row 2: expected 6 values, found 5");
}

TEST(WamitWriter, RoundTripKeepsValuesAndPhase) {
  WORKABILITY_REQUIRE_SHARED("hydro/wamit-tanker/tanker.1");
  const hydro::HydroDB db = hydro::read_wamit(tanker());
  for (const double ulen : {1.0, 10.0}) {
    const auto dir = test::temporary_folder("wamit_round_trip");
    const auto prefix = (dir / "copy").string();
    const auto written = hydro::write_wamit(db, prefix, {.ulen_m = ulen});
    EXPECT_EQ(written.size(), 5u);
    hydro::WamitReadOptions options;
    options.g_m_s2 = db.g_m_s2;  // non-dimensional files do not carry g
    options.ulen_m = ulen;
    const hydro::HydroDB back = hydro::read_wamit(prefix, options);
    ASSERT_EQ(back.frequency_count(), db.frequency_count());
    ASSERT_EQ(back.heading_count(), db.heading_count());
    EXPECT_DOUBLE_EQ(back.rho_kg_m3, db.rho_kg_m3);
    EXPECT_TRUE(std::isinf(back.depth_m));
    for (std::size_t k = 0; k < db.frequency_count(); ++k) {
      EXPECT_NEAR(back.omega_rad_s[k], db.omega_rad_s[k], 1e-9 * db.omega_rad_s[k]);
      EXPECT_LE((back.added_mass[k] - db.added_mass[k]).cwiseAbs().maxCoeff(), 1e-8 * db.added_mass[k].cwiseAbs().maxCoeff());
      EXPECT_LE((back.radiation_damping[k] - db.radiation_damping[k]).cwiseAbs().maxCoeff(),
                1e-8 * db.radiation_damping[k].cwiseAbs().maxCoeff());
      for (std::size_t b = 0; b < db.heading_count(); ++b)
        for (int i = 0; i < 6; ++i) {
          const auto x = db.excitation_at(k, b)(i), y = back.excitation_at(k, b)(i);
          EXPECT_LE(std::abs(x - y), 1e-8 * std::abs(x) + 1e-6);
          if (std::abs(x) > 1.0) {
            EXPECT_NEAR(std::arg(y), std::arg(x), 1e-8);  // the phase survives
          }
        }
    }
    EXPECT_LE((back.hydrostatic_stiffness - db.hydrostatic_stiffness).cwiseAbs().maxCoeff(), 1e-8 * 1e11);
    EXPECT_LE((back.mass - db.mass).cwiseAbs().maxCoeff(), 1e-10 * db.mass.cwiseAbs().maxCoeff());
    EXPECT_EQ(back.external_damping, db.external_damping);
    ASSERT_TRUE(back.added_mass_zero && back.added_mass_infinite);
    EXPECT_LE((*back.added_mass_zero - *db.added_mass_zero).cwiseAbs().maxCoeff(), 1e-8 * 1e12);
  }
}

TEST(HydroInterpolation, LinearInFrequencyAndHeadingAndRefusesToExtrapolate) {
  WORKABILITY_REQUIRE_SHARED("hydro/wamit-tanker/tanker.1");
  const hydro::HydroDB db = hydro::read_wamit(tanker());
  const double w0 = db.omega_rad_s[10], w1 = db.omega_rad_s[11];
  const double b0 = db.heading_rad[3], b1 = db.heading_rad[4];
  const hydro::HydroDB mid = hydro::interpolate(db, {w0, 0.25 * w0 + 0.75 * w1}, {b0, 0.5 * (b0 + b1)});
  ASSERT_EQ(mid.frequency_count(), 2u);
  EXPECT_EQ(mid.added_mass[0], db.added_mass[10]);  // on a grid point: the value itself
  EXPECT_LE((mid.added_mass[1] - (0.25 * db.added_mass[10] + 0.75 * db.added_mass[11])).cwiseAbs().maxCoeff(), 1e-6);
  const auto expected = 0.25 * 0.5 * (db.excitation_at(10, 3) + db.excitation_at(10, 4)) +
                        0.75 * 0.5 * (db.excitation_at(11, 3) + db.excitation_at(11, 4));
  EXPECT_LE((mid.excitation_at(1, 1) - expected).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_EQ(mid.excitation_at(0, 0), db.excitation_at(10, 3));
  EXPECT_EQ(test::input_error_message([&] { (void)hydro::interpolate(db, {0.01}, {}); }),
            tanker() + ": omega = 0.01 rad/s: outside the available range 0.0383402 .. 5.98399 rad/s; refusing to extrapolate");
  EXPECT_EQ(test::input_error_message([&] { (void)hydro::interpolate(db, {}, {200 * std::numbers::pi / 180}); }),
            tanker() + ": heading = 200 deg: outside the available range 0 .. 180 deg; refusing to extrapolate");
}

// Hostile input (fuzz/): every malformed table is an InputError naming the file and line, and
// none allocates more than its rows justify.
TEST(WamitReader, HostileTablesAreInputErrors) {
  const auto dir = test::temporary_folder("wamit_hostile");
  const auto path = [&](const char* name) { return (dir / name).string(); };
  // A denormal period: 2 pi / PER is infinite, which matched no frequency of the axis.
  test::write_file(dir / "tiny.3", "1e-320 180 1 1 0 1 0\n");
  EXPECT_EQ(test::input_error_message([&] { (void)hydro::read_wamit_complex_table(path("tiny.3")); }),
            path("tiny.3") + ": line 1: PER: period 1e-320 s gives no finite frequency");
  test::write_file(dir / "beta.3", "10 1e308 1 1 0 1 0\n");
  EXPECT_EQ(test::input_error_message([&] { (void)hydro::read_wamit_complex_table(path("beta.3")); }),
            path("beta.3") + ": line 1: BETA: expected a wave heading in [-360, 360] deg, got 1e+308");
  // Scattered periods and headings: n rows would have asked for an n x n grid.
  std::string scattered;
  for (int k = 1; k <= 3; ++k) scattered += fmt::format("{} {} 1 1 0 1 0\n", k, 10 * k);
  test::write_file(dir / "scattered.3", scattered);
  EXPECT_EQ(test::input_error_message([&] { (void)hydro::read_wamit_complex_table(path("scattered.3")); }),
            path("scattered.3") + ": 3 periods x 3 headings need at least 9 rows, the file has 3: not a complete WAMIT table");
  test::write_file(dir / "drift.9", "10 1e308 1e308 1 1 0 1 0\n");
  EXPECT_EQ(test::input_error_message([&] { (void)hydro::read_wamit_mean_drift(path("drift.9"), {0.6}, {0.0}, 1025, 9.81, 1); }),
            path("drift.9") + ": line 1: BETA1: expected a wave heading in [-360, 360] deg, got 1e+308");
  // The .1 with a denormal period (the case's other files are never reached).
  test::write_file(dir / "c.1", "1e-320 1 1 1 1\n");
  test::write_file(dir / "c.frc", "c\n1 0 1 1 0 0 0 0 0\n1025\n0 0 0\n0\n0\n0\n");
  EXPECT_EQ(test::input_error_message([&] { (void)hydro::read_wamit(path("c")); }),
            path("c") + ".1: line 1: PER: period 1e-320 s gives no finite frequency");
}
