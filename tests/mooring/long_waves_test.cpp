// Long waves at a berth (docs/mooring.md, "Long waves"): Hasselmann's bound-wave coefficients
// against an independent solution of the second-order free-surface problem and against the
// narrow-band set-down of Longuet-Higgins and Stewart; the long-wave force against the pressure
// integrated over the WAMIT tanker's mesh; a moored ship in one free long wave against the
// frequency domain.
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "hydro/io/wamit.hpp"
#include "hydro/io/wamit_gdf.hpp"
#include "mooring/cummins.hpp"
#include "mooring/long_waves.hpp"
#include "mooring_test_support.hpp"
#include "test_support.hpp"
#include "waves/dispersion.hpp"

namespace mooring = workability::mooring;
namespace hydro = workability::hydro;
namespace waves = workability::waves;
using workability::mooring::test::interpolate;
constexpr double pi = std::numbers::pi;

namespace {
/// The difference-frequency part of the second-order problem of two collinear waves of unit
/// amplitude, solved from the physics rather than Hasselmann's algebra: the combined
/// free-surface condition phi2_tt + g phi2_z = -d/dt |grad phi1|^2 - eta1 d/dz (phi1_tt + g phi1_z)
/// and eta2 = -(phi2_t + |grad phi1|^2 / 2 + eta1 phi1_tz) / g at z = 0, each first-order field
/// written out term by term, and the forcing's difference-frequency part taken by projection
/// over one common period (w1 = n1 dw, w2 = n2 dw). Returns {elevation, pressure head} per a1 a2.
mooring::BoundWaveCoefficients second_order_by_projection(int n1, int n2, double dw, double h, double g, double angle = 0.0) {
  const double w[2] = {n1 * dw, n2 * dw};
  double k[2], kt[2], amp[2], cx[2] = {1.0, std::cos(angle)}, cy[2] = {0.0, std::sin(angle)};
  for (int j = 0; j < 2; ++j) {
    k[j] = waves::wave_number(w[j], h, g);
    kt[j] = k[j] * std::tanh(k[j] * h);  // dZ/dz at z = 0 of cosh k(z + h) / cosh kh
    amp[j] = g / w[j];                   // phi1 = (g a / w) Z sin(theta), a = 1
  }
  const double big_w = w[0] - w[1];
  const double big_k = std::hypot(k[0] * cx[0] - k[1] * cx[1], k[0] * cy[0] - k[1] * cy[1]);  // |k1 - k2|
  const int samples = 20000;
  const double period = 2.0 * pi / dw;
  double forcing_sin = 0.0, quad_cos = 0.0;
  for (int s = 0; s < samples; ++s) {
    const double t = period * s / samples;
    double px = 0, py = 0, pz = 0, pxt = 0, pyt = 0, pzt = 0, eta = 0, dz_fs = 0, ptz = 0;
    for (int j = 0; j < 2; ++j) {
      const double th = -w[j] * t;  // x = 0
      px += amp[j] * k[j] * cx[j] * std::cos(th);
      py += amp[j] * k[j] * cy[j] * std::cos(th);
      pz += amp[j] * kt[j] * std::sin(th);
      pxt += amp[j] * k[j] * cx[j] * w[j] * std::sin(th);
      pyt += amp[j] * k[j] * cy[j] * w[j] * std::sin(th);
      pzt += -amp[j] * kt[j] * w[j] * std::cos(th);
      eta += std::cos(th);
      dz_fs += amp[j] * std::sin(th) * (-w[j] * w[j] * kt[j] + g * k[j] * k[j]);
      ptz += -amp[j] * kt[j] * w[j] * std::cos(th);
    }
    const double rhs = -2.0 * (px * pxt + py * pyt + pz * pzt) - eta * dz_fs;
    const double psi = -big_w * t;  // theta1 - theta2 at x = 0
    forcing_sin += rhs * std::sin(psi);
    quad_cos += -(0.5 * (px * px + py * py + pz * pz) + eta * ptz) / g * std::cos(psi);
  }
  forcing_sin *= 2.0 / samples;
  quad_cos *= 2.0 / samples;
  // phi2 = B cosh(K (z + h)) / cosh(K h) sin(psi): the operator gives B (g K tanh K h - W^2) sin psi.
  const double b = forcing_sin / (g * big_k * std::tanh(big_k * h) - big_w * big_w);
  mooring::BoundWaveCoefficients c;
  c.pressure_head = b * big_w / g;  // -(1/g) phi2_t
  c.elevation = c.pressure_head + quad_cos;
  return c;
}
}  // namespace

TEST(LongWaves, HasselmannsCoefficientsSolveTheSecondOrderProblem) {
  const double g = 9.81;
  struct Case {
    int n1, n2;
    double dw, h;
  } cases[] = {{11, 10, 0.05, 15.0}, {16, 14, 0.05, 15.0}, {8, 7, 0.1, 30.0}, {12, 11, 0.05, 100.0}};
  for (const Case& c : cases) {
    const auto ref = second_order_by_projection(c.n1, c.n2, c.dw, c.h, g);
    const auto got = mooring::bound_wave_coefficients(c.n1 * c.dw, c.n2 * c.dw, c.h, g);
    std::printf("bound wave, %.2f and %.2f rad/s in %g m: elevation %.6g (Hasselmann) / %.6g (projection), "
                "pressure head %.6g / %.6g [1/m]\n",
                c.n1 * c.dw, c.n2 * c.dw, c.h, got.elevation, ref.elevation, got.pressure_head, ref.pressure_head);
    EXPECT_LT(got.elevation, 0.0);  // a set-down under the group
    EXPECT_NEAR(got.elevation / ref.elevation, 1.0, 1e-6);
    EXPECT_NEAR(got.pressure_head / ref.pressure_head, 1.0, 1e-6);
  }
}

TEST(LongWaves, HasselmannsCoefficientsBetweenDirections) {
  // Two components 20, 60 and 120 deg apart in 15 m: the same independent projection with the
  // horizontal velocity in both directions.
  for (double deg : {20.0, 60.0, 120.0}) {
    const double angle = deg * pi / 180.0;
    const auto ref = second_order_by_projection(11, 10, 0.05, 15.0, 9.81, angle);
    const auto got = mooring::bound_wave_coefficients(0.55, 0.50, 15.0, 9.81, angle);
    std::printf("bound wave, 0.55 and 0.50 rad/s %.0f deg apart in 15 m: elevation %.6g / %.6g, pressure head %.6g / %.6g [1/m]\n",
                deg, got.elevation, ref.elevation, got.pressure_head, ref.pressure_head);
    EXPECT_NEAR(got.elevation, ref.elevation, 1e-6 * std::abs(ref.elevation) + 1e-9);
    EXPECT_NEAR(got.pressure_head, ref.pressure_head, 1e-6 * std::abs(ref.pressure_head) + 1e-9);
  }
  // Spread directions weaken the set-down: 60 deg apart it is a fraction of the collinear one.
  EXPECT_LT(std::abs(mooring::bound_wave_coefficients(0.55, 0.50, 15.0, 9.81, pi / 3).elevation),
            0.5 * std::abs(mooring::bound_wave_coefficients(0.55, 0.50, 15.0, 9.81).elevation));
}

TEST(LongWaves, NarrowBandLimitIsLonguetHigginsAndStewartsSetDown) {
  const double g = 9.81, h = 15.2;
  for (double kh : {0.3, 0.7, 1.5, 3.0}) {
    const double k = kh / h, w = std::sqrt(g * k * std::tanh(kh));
    const double eps = 1e-4;
    const double d = mooring::bound_wave_coefficients(w * (1 + eps), w * (1 - eps), h, g).elevation;
    const double lhs = mooring::narrow_band_set_down(w, h, g);
    std::printf("set-down at kh %.1f: %.6g (difference frequency, dw/w = 2e-4) / %.6g (Longuet-Higgins & Stewart) [1/m]\n",
                kh, d, lhs);
    EXPECT_NEAR(d / lhs, 1.0, 1e-3);
  }
}

TEST(LongWaves, ForceAgainstThePressureOnTheTankersMesh) {
  WORKABILITY_REQUIRE_SHARED("hydro/wamit-tanker/tanker.gdf");
  const std::string prefix = (workability::test::shared_data() / "hydro/wamit-tanker/tanker").string();
  const auto db = hydro::read_wamit(prefix);
  const auto mesh = hydro::read_wamit_gdf(prefix + ".gdf");
  mooring::LongWaveBody body = mooring::long_wave_body(db);
  body.added_mass_surge_kg = body.added_mass_sway_kg = 0.0;  // the mesh gives Froude-Krylov only
  // The hydrostatic pressure of a long wave of unit head, rho g e^{-i k.x}, on the mean wetted
  // surface: F = -int p n dS and its moment about the origin.
  auto mesh_force = [&](double kx, double ky) {
    hydro::ComplexVector6 f = hydro::ComplexVector6::Zero();
    for (int mirror = 0; mirror < (mesh.symmetric_in_y ? 2 : 1); ++mirror)
      for (const auto& p : mesh.panels) {
        Eigen::Vector3d r = p.centroid, n = p.normal;
        if (mirror) {
          r.y() = -r.y();
          n.y() = -n.y();
        }
        const std::complex<double> pr = db.rho_kg_m3 * db.g_m_s2 * std::polar(1.0, -(kx * r.x() + ky * r.y()));
        const Eigen::Vector3d m = r.cross(n);
        for (int d = 0; d < 3; ++d) {
          f(d) -= pr * n(d) * p.area_m2;
          f(3 + d) -= pr * m(d) * p.area_m2;
        }
      }
    return f;
  };
  std::printf("tanker long-wave equivalent length %.1f m (Lpp 246 m)\n", body.length_m);
  double worst_short = 0.0;
  for (double period : {300.0, 120.0, 60.0}) {
    const double k = waves::wave_number(2 * pi / period, 15.0, db.g_m_s2);
    for (double beta_deg : {180.0, 150.0, 90.0}) {
      const double kx = k * std::cos(beta_deg * pi / 180), ky = k * std::sin(beta_deg * pi / 180);
      const auto model = mooring::long_wave_force(body, kx, ky);
      const auto exact = mesh_force(kx, ky);
      for (int d : {0, 1, 2, 3, 4, 5}) {
        const double scale = std::abs(exact(d));
        if (scale < 1e-3 * std::abs(exact(d < 3 ? 2 : 4))) continue;  // a component the heading leaves out
        const double err = std::abs(model(d) - exact(d)) / scale;
        std::printf("  T %.0f s, beta %.0f deg, DOF %d: |model| %.4g, |mesh| %.4g, error %.2f %%\n", period, beta_deg,
                    d + 1, std::abs(model(d)), scale, 100 * err);
        // Yaw's moment over the length takes the waterplane's equivalent length for the
        // volume's: exact in beam waves (the arm of the centre of buoyancy), about 20 % high at
        // 150 deg (docs/mooring.md, "The force of a long wave").
        const bool oblique_yaw = d == 5 && beta_deg != 90.0;
        if (oblique_yaw) {
          EXPECT_LT(err, 0.25) << period << " s, " << beta_deg << " deg, yaw";
          continue;
        }
        if (period >= 120.0) {
          EXPECT_LT(err, 0.025) << period << " s, " << beta_deg << " deg, DOF " << d + 1;
        }
        if (period == 60.0) worst_short = std::max(worst_short, err);
      }
    }
  }
  std::printf("worst error at 60 s: %.1f %%\n", 100 * worst_short);
  EXPECT_LT(worst_short, 0.06);
}

TEST(LongWaves, MooredTankerInOneFreeLongWaveAgainstTheFrequencyDomain) {
  WORKABILITY_REQUIRE_SHARED("hydro/wamit-tanker/tanker.1");
  const auto db = hydro::read_wamit((workability::test::shared_data() / "hydro/wamit-tanker/tanker").string());
  mooring::CumminsModel m = mooring::cummins_model(db);
  // Four taut lines, fore and aft (surge stiffness 2.48e6 N/m); 10 % of critical in surge so that
  // the start settles.
  m.lines = mooring::test::four_taut_lines(1e7);
  const hydro::Matrix6 k_lines = mooring::mooring_stiffness(m.lines, {});
  const double surge_mass = m.inertia(0, 0);
  hydro::Matrix6 extra = hydro::Matrix6::Zero();
  extra(0, 0) = 0.2 * std::sqrt(k_lines(0, 0) * surge_mass);
  m.damping += extra;
  const double depth = 15.0, period = 100.0, w = 2 * pi / period, a = 0.1;
  const double k = waves::wave_number(w, depth, db.g_m_s2);
  const double beta = 160.0 * pi / 180.0;
  mooring::WaveComponents waves_in;
  mooring::SlowComponent c;
  c.omega_rad_s = w;
  c.force = mooring::long_wave_force(mooring::long_wave_body(db), k * std::cos(beta), k * std::sin(beta)) * a;
  waves_in.long_waves.push_back(c);
  mooring::CumminsOptions o;
  o.duration_s = 1500.0;
  o.output_step_s = 0.5;
  const auto res = mooring::simulate_cummins(m, waves_in, o);
  // The last 500 s (five periods) projected on e^{i w t}.
  std::complex<double> x_time = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < res.time_s.size(); ++i) {
    if (res.time_s[i] < 1000.0 - 1e-9) continue;
    if (res.time_s[i] > 1500.0 - 0.25) break;
    x_time += res.displacement[i](0) * std::polar(2.0, -w * res.time_s[i]);
    ++n;
  }
  x_time /= static_cast<double>(n);
  // Frequency domain at 100 s: A and B from the database's lowest frequency down (held), the same
  // force; the lines' linear stiffness.
  const hydro::ComplexMatrix6 z =
      (-w * w * (db.mass + (db.added_mass_zero ? *db.added_mass_zero : interpolate(db, db.added_mass, w))) +
       db.hydrostatic_stiffness + db.external_stiffness + k_lines)
          .cast<std::complex<double>>() +
      std::complex<double>(0.0, w) * (interpolate(db, db.radiation_damping, w) + db.external_damping + extra).cast<std::complex<double>>();
  const hydro::ComplexVector6 xi = z.partialPivLu().solve(c.force);
  std::printf("moored tanker in a 100 s free long wave, 0.1 m, 160 deg: surge %.5f m at %.2f deg (time) / %.5f m at %.2f deg (frequency)\n",
              std::abs(x_time), std::arg(x_time) * 180 / pi, std::abs(xi(0)), std::arg(xi(0)) * 180 / pi);
  EXPECT_NEAR(std::abs(x_time) / std::abs(xi(0)), 1.0, 0.01);
  EXPECT_NEAR(std::remainder(std::arg(x_time) - std::arg(xi(0)), 2 * pi), 0.0, 0.02);
}

TEST(LongWaves, BoundLongWavesOfASeaFollowItsGroups) {
  // A narrow sea of 40 equal components within 0.01 rad/s of 0.5 rad/s in 15 m: summed over its
  // pairs, the bound waves' variance is the set-down's, D^2 sum_{i > l} (a_i a_l)^2 / 2.
  const double h = 15.0;
  std::vector<double> om, amp, ph;
  const double m0 = 0.25 * 0.25;  // Hs 1 m
  const int nc = 40;
  const double w0 = 0.5, band = 0.01;
  for (int i = 0; i < nc; ++i) {
    om.push_back(w0 - 0.5 * band + band * (i + 0.5) / nc);
    amp.push_back(std::sqrt(2.0 * m0 / nc));
    ph.push_back(0.0);
  }
  const auto bound = mooring::bound_elevation(om, amp, ph, h, 1.0);
  double variance = 0.0;
  for (const auto& b : bound) variance += 0.5 * std::norm(b.amplitude_m);
  const double lhs = mooring::narrow_band_set_down(w0, h);
  // Pairs (i > l) of equal amplitudes: variance = sum over pairs of (D a^2)^2 / 2 = D^2 (2 m0 / nc)^2 nc (nc - 1) / 4.
  const double expected = lhs * lhs * std::pow(2.0 * m0 / nc, 2) * nc * (nc - 1) / 4.0;
  std::printf("narrow sea in 15 m: bound-wave std %.5f m against %.5f m from the set-down\n", std::sqrt(variance), std::sqrt(expected));
  EXPECT_NEAR(std::sqrt(variance / expected), 1.0, 0.01);
}

TEST(LongWaves, TheDefaultCutoffKeepsTheBoundWavesVariance) {
  // Pierson-Moskowitz Hs 1.5 m, Tp 12 s as the berth runs it (300 components, 0.25 to 1.6 rad/s)
  // in 15 m: the pairs under the cutoff (a head below that part of the largest pair's) carry
  // a small part of the pressure head's variance.
  const double h = 15.0, hs = 1.5, tp = 12.0, wp = 2 * pi / tp;
  std::vector<double> om, amp;
  const double dw = (1.6 - 0.25) / 300;
  for (int i = 0; i < 300; ++i) {
    const double w = 0.25 + dw * (i + 0.5);
    const double s = 5.0 / 16.0 * hs * hs * std::pow(wp, 4) / std::pow(w, 5) * std::exp(-1.25 * std::pow(wp / w, 4));
    om.push_back(w);
    amp.push_back(std::sqrt(2 * s * dw));
  }
  std::vector<double> heads;
  double largest = 0.0;
  for (std::size_t i = 0; i < om.size(); ++i)
    for (std::size_t l = 0; l < i; ++l) {
      if (om[i] - om[l] > mooring::BoundWaveOptions{}.omega_max_rad_s) continue;
      heads.push_back(mooring::bound_wave_coefficients(om[i], om[l], h).pressure_head * amp[i] * amp[l]);
      largest = std::max(largest, std::abs(heads.back()));
    }
  for (double cutoff : {1e-3, 3e-3, 1e-2, 3e-2}) {
    double kept = 0.0, dropped = 0.0;
    std::size_t n = 0;
    for (double x : heads) {
      if (std::abs(x) < cutoff * largest) {
        dropped += x * x;
      } else {
        kept += x * x;
        ++n;
      }
    }
    std::printf("bound-wave cutoff %.0e: %zu of %zu pairs kept, dropped variance %.3f %%\n", cutoff, n, heads.size(),
                100 * dropped / (kept + dropped));
    if (cutoff == mooring::BoundWaveOptions{}.relative_cutoff) {
      EXPECT_LT(dropped / (kept + dropped), 0.005);
    }
  }
}
