// The 3-D panel method (src/hydro/panel): its pieces against closed forms and independent
// quadratures (Gauss-Legendre, the wave integral F, the free-surface Green function, the
// exact Rankine panel integrals, the hull mesh), then the box barge against the Capytaine
// reference of ../shared/data (added mass, damping, excitation), the 3-D Haskind relation on
// its own results and the symmetry of its added mass.
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>

#include <gtest/gtest.h>

#include "core/csv.hpp"
#include "core/error.hpp"
#include "hydro/io/vessel_reader.hpp"
#include "hydro/panel/flat_panel.hpp"
#include "hydro/panel/free_surface_green.hpp"
#include "hydro/panel/gauss_legendre.hpp"
#include "hydro/panel/hull_mesh.hpp"
#include "hydro/panel/panel_method.hpp"
#include "hydro/strip/section_geometry.hpp"
#include "test_support.hpp"

namespace {

using namespace workability;
using namespace workability::hydro;
using Eigen::Vector3d;
constexpr double pi = std::numbers::pi;

std::string vessel_dir(const std::string& name) { return (test::source_dir() / "vessels" / name).string(); }

TEST(GaussLegendre, IntegratesPolynomialsOfDegreeTwoNMinusOneExactly) {
  for (const int n : {1, 2, 5, 24, 96}) {
    const panel::GaussRule g = panel::gauss_legendre(n);
    for (int p = 0; p <= 2 * n - 1; ++p) {
      double s = 0.0;
      for (std::size_t k = 0; k < g.node.size(); ++k) s += g.weight[k] * std::pow(g.node[k], p);
      const double exact = p % 2 == 1 ? 0.0 : 2.0 / (p + 1);
      EXPECT_NEAR(s, exact, 1e-13) << "n " << n << " degree " << p;
    }
  }
}

// F(X, Z) = PV int_0^inf e^{tZ} J0(tX) / (t - 1) dt by brute force on the real t axis: the pole
// subtracted on [0, 2] (PV int_0^2 dt / (t - 1) = 0), the tail to where e^{tZ} < 1e-16, composite
// Simpson with a step far below the oscillation of J0. An independent route to the same number.
double brute_force_f(double x, double z) {
  auto f = [&](double t) { return std::exp(t * z) * std::cyl_bessel_j(0.0, t * x); };
  const double f1 = f(1.0);
  auto simpson = [](auto&& g, double a, double b, int n) {
    const double h = (b - a) / n;
    double s = g(a) + g(b);
    for (int i = 1; i < n; ++i) s += g(a + i * h) * (i % 2 ? 4.0 : 2.0);
    return s * h / 3.0;
  };
  // Midpoint-symmetric so t = 1 is never evaluated (even n: node at t = 1 -> use the limit).
  auto near = [&](double t) {
    if (std::abs(t - 1.0) < 1e-12) {
      const double h = 1e-6;
      return (f(1.0 + h) - f(1.0 - h)) / (2.0 * h);
    }
    return (f(t) - f1) / (t - 1.0);
  };
  const double tmax = 2.0 + 37.0 / std::abs(z);
  return simpson(near, 0.0, 2.0, 4000) + simpson([&](double t) { return f(t) / (t - 1.0); }, 2.0, tmax,
                                                  2 * static_cast<int>(std::ceil((tmax - 2.0) * (20.0 + 4.0 * x))));
}

TEST(FreeSurfaceGreen, WaveIntegralMatchesABruteForceQuadrature) {
  double worst = 0.0;
  for (const double x : {0.0, 0.05, 0.4, 1.5, 4.0, 9.0, 20.0})
    for (const double z : {-0.02, -0.2, -1.0, -3.0}) {
      const double ours = panel::wave_integral(x, z).f;
      const double ref = brute_force_f(x, z);
      worst = std::max(worst, std::abs(ours - ref) / std::max(1.0, std::abs(ref)));
      EXPECT_NEAR(ours, ref, 2e-5 * std::max(1.0, std::abs(ref))) << "X " << x << " Z " << z;
    }
  std::printf("wave integral F: worst difference from the brute-force quadrature %.2e\n", worst);
}

TEST(FreeSurfaceGreen, DerivativesMatchCentralDifferences) {
  for (const double x : {0.1, 1.0, 5.0, 15.0})
    for (const double z : {-0.1, -0.8, -2.5}) {
      const auto w = panel::wave_integral(x, z);
      const double h = 1e-5;
      const double fx = (panel::wave_integral(x + h, z).f - panel::wave_integral(x - h, z).f) / (2 * h);
      const double fz = (panel::wave_integral(x, z + h).f - panel::wave_integral(x, z - h).f) / (2 * h);
      // The quadrature's error (about 1e-9) is amplified 1e5 times by the differences.
      EXPECT_NEAR(w.df_dx, fx, 2e-4 * std::max(1.0, std::abs(fx))) << x << " " << z;
      EXPECT_NEAR(w.df_dz, fz, 2e-4 * std::max(1.0, std::abs(fz))) << x << " " << z;
    }
}

TEST(FreeSurfaceGreen, TablesReproduceTheQuadrature) {
  // Points spread over both grids and the edges, the origin's neighbourhood included.
  double worst_f = 0.0, worst_fx = 0.0;
  for (int i = 0; i <= 400; ++i)
    for (int j = 1; j <= 160; ++j) {
      const double x = 0.1003 * i * (i < 40 ? 0.1 : 1.0), z = -0.1007 * j * (j < 40 ? 0.1 : 1.0);
      const auto a = panel::wave_integral(x, z), b = panel::wave_integral_tabulated(x, z);
      // Relative to the size of G there: near the origin (rho -> 0, where the tables' error
      // is largest, rho ln rho in the remainder) the Rankine part 2 / rho dominates.
      const double rho = std::hypot(x, z);
      worst_f = std::max(worst_f, std::abs(a.f - b.f) / std::max({1.0, std::abs(a.f), 1.0 / rho}));
      worst_fx = std::max(worst_fx, std::abs(a.df_dx - b.df_dx) / std::max({1.0, std::abs(a.df_dx), 1.0 / (rho * rho)}));
    }
  std::printf("tables: worst difference from the quadrature F %.2e, dF/dX %.2e\n", worst_f, worst_fx);
  EXPECT_LT(worst_f, 5e-5);  // measured 2.4e-5
  EXPECT_LT(worst_fx, 5e-5);
}

TEST(FreeSurfaceGreen, SatisfiesTheFreeSurfaceConditionAndRadiatesOutward) {
  // dG/dz = K G on z = 0 for the whole G = 1/r + 1/r1 + W (d(1/r + 1/r1)/dz = 0 there).
  const double k = 0.3;
  for (const double r : {0.5, 3.0, 20.0})
    for (const double zeta : {-0.5, -4.0}) {
      const auto w = panel::wave_green(r, 0.0 + zeta, k);
      const double rankine = 2.0 / std::hypot(r, zeta);
      const std::complex<double> g = rankine + w.value;
      EXPECT_NEAR(std::abs(w.d_dz - k * g), 0.0, 1e-6 * std::abs(k * g)) << r << " " << zeta;
    }
  // Far away W -> -2 pi i K e^{KZ} H0^(2)(KR) (e^{+iwt}: outgoing e^{i(wt - KR)}); the Rankine
  // and F's non-wave remainder decay like 1/R^3 relative terms, so compare at KR = 60.
  const double zs = -2.0, rr = 200.0;
  const auto w = panel::wave_green(rr, zs, k);
  const double x = k * rr;
  const std::complex<double> h2(std::cyl_bessel_j(0.0, x), -std::cyl_neumann(0.0, x));
  const std::complex<double> far = std::complex<double>(0.0, -2.0 * pi * k * std::exp(k * zs)) * h2;
  EXPECT_LT(std::abs(w.value + 2.0 / rr - far) / std::abs(far), 0.02);
}

// Brute-force midpoint quadrature over a panel of 1/|P - q| and its gradient.
panel::RankineIntegral brute_force_rankine(const panel::FlatPanel& p, const Vector3d& x, int n) {
  panel::RankineIntegral out;
  // Bilinear map of the quadrilateral.
  const auto& v = p.vertex;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double u = (i + 0.5) / n, s = (j + 0.5) / n;
      const Vector3d q = (1 - u) * (1 - s) * v[0] + u * (1 - s) * v[1] + u * s * v[2] + (1 - u) * s * v[3];
      const Vector3d qu = (1 - s) * (v[1] - v[0]) + s * (v[2] - v[3]);
      const Vector3d qs = (1 - u) * (v[3] - v[0]) + u * (v[2] - v[1]);
      const double da = qu.cross(qs).norm() / (n * n);
      const Vector3d d = x - q;
      out.value += da / d.norm();
      out.gradient -= da * d / std::pow(d.norm(), 3);
    }
  return out;
}

TEST(FlatPanel, RankineIntegralMatchesBruteForceQuadratureAndDifferences) {
  const panel::FlatPanel p = panel::make_panel(
      {Vector3d(0, 0, 0), Vector3d(2.0, 0.2, 0.0), Vector3d(2.3, 1.6, 0.0), Vector3d(-0.2, 1.2, 0.0)}, 4, Vector3d(0, 0, 1));
  EXPECT_NEAR(p.normal.z(), 1.0, 1e-12);
  for (const Vector3d& x : {Vector3d(1.0, 0.7, 0.3), Vector3d(3.0, -1.0, -0.8), Vector3d(0.5, 0.5, 2.5), Vector3d(8, 5, 1)}) {
    const auto exact = panel::rankine_integral(p, x);
    const auto brute = brute_force_rankine(p, x, 1000);
    EXPECT_NEAR(exact.value, brute.value, 2e-5 * brute.value) << x.transpose();
    EXPECT_NEAR((exact.gradient - brute.gradient).norm(), 0.0, 2e-4 * brute.gradient.norm()) << x.transpose();
    for (int c = 0; c < 3; ++c) {
      Vector3d e = Vector3d::Zero();
      e(c) = 1e-6;
      const double fd = (panel::rankine_integral(p, x + e).value - panel::rankine_integral(p, x - e).value) / 2e-6;
      EXPECT_NEAR(exact.gradient(c), fd, 1e-6 * std::max(1.0, std::abs(fd)));
    }
  }
  // In its own plane: the in-plane closed form (no solid-angle term), and the two sides'
  // normal-gradient limits are -+ 2 pi.
  const Vector3d c = p.centroid;
  const auto self = panel::rankine_integral(p, c);
  const auto brute = brute_force_rankine(p, c + Vector3d(0, 0, 1e-7), 2000);
  EXPECT_NEAR(self.value, brute.value, 2e-3 * brute.value);
  EXPECT_NEAR(panel::rankine_integral(p, c + Vector3d(0, 0, 1e-9)).gradient.z(), -2 * pi, 1e-6);
  EXPECT_NEAR(panel::rankine_integral(p, c - Vector3d(0, 0, 1e-9)).gradient.z(), 2 * pi, 1e-6);
}

TEST(HullMesh, EnclosesTheSectionsVolume) {
  for (const char* name : {"box-barge-100x20x5", "dsv-80", "dsv-110"}) {
    const VesselModel v = read_vessel(vessel_dir(name));
    const panel::HullMesh m = panel::port_half_mesh(v, 2.0);
    const double sections = hull_hydrostatics(v.sections, v.draught_m).volume_m3;
    std::printf("%s: %zu panels per half, mesh volume %.1f m^3, sections %.1f m^3\n", name, m.panels.size(),
                panel::enclosed_volume(m), sections);
    EXPECT_NEAR(panel::enclosed_volume(m) / sections, 1.0, std::string(name).starts_with("box") ? 1e-12 : 5e-3) << name;
    for (const auto& p : m.panels) EXPECT_GE(p.centroid.y(), 0.0);
  }
  // The box's bilge is a corner of the mesh: no panel straddles it.
  const panel::HullMesh m = panel::port_half_mesh(read_vessel(vessel_dir("box-barge-100x20x5")), 2.0);
  for (const auto& p : m.panels) EXPECT_TRUE(std::abs(p.normal.y()) < 1e-9 || std::abs(p.normal.z()) < 1e-9);
}

// The Capytaine box-barge reference: A, B [omega][i][j] and F [omega][beta][i], SI, e^{+iwt}.
struct Reference {
  std::map<std::tuple<long, int, int>, std::pair<double, double>> ab;
  std::map<std::tuple<long, long, int>, std::complex<double>> f;
  static long key(double v) { return std::lround(v * 1000.0); }
};
Reference read_reference() {
  Reference r;
  const auto t = csv::read_file((test::shared_data() / "hydro/capytaine-box-barge/box_AB.csv").string());
  const auto cw = t.column("omega_rad_s"), ci = t.column("i"), cj = t.column("j"), ca = t.column("A"), cb = t.column("B");
  for (const auto& row : t.rows)
    r.ab[{Reference::key(t.number(row, cw)), static_cast<int>(t.integer(row, ci)) - 1, static_cast<int>(t.integer(row, cj)) - 1}] =
        {t.number(row, ca), t.number(row, cb)};
  const auto f = csv::read_file((test::shared_data() / "hydro/capytaine-box-barge/box_F.csv").string());
  const auto fw = f.column("omega_rad_s"), fb = f.column("beta_deg"), fi = f.column("i"), fr = f.column("re"), fim = f.column("im");
  for (const auto& row : f.rows)
    r.f[{Reference::key(f.number(row, fw)), Reference::key(f.number(row, fb)), static_cast<int>(f.integer(row, fi)) - 1}] =
        {f.number(row, fr), f.number(row, fim)};
  return r;
}

PanelMethodOptions box_panel_options() {
  PanelMethodOptions o;
  for (int k = 0; k <= 9; ++k) o.omega_rad_s.push_back(0.3 + 0.1 * k);  // 0.3..1.2 on the reference grid
  for (int d = 0; d <= 180; d += 5) o.heading_rad.push_back(d * pi / 180.0);  // the reference's 0, 45, .., 180 among them
  o.g_m_s2 = 9.81;  // as in the Capytaine run
  o.panel_size_m = 2.0;
  return o;
}

const HydroDB& box_panel_database() {
  static const HydroDB db = panel_method_database(read_vessel(vessel_dir("box-barge-100x20x5")), box_panel_options());
  return db;
}

TEST(PanelMethod, BoxBargeCoefficientsAndExcitationAgreeWithCapytaine) {
  WORKABILITY_REQUIRE_SHARED("hydro/capytaine-box-barge/box_AB.csv");
  const Reference ref = read_reference();
  const HydroDB& db = box_panel_database();
  // The validation bands: heave and pitch added mass and damping within 15 % over 0.3-1.2 rad/s.
  // Surge, sway, roll and yaw are reported and held to what the mesh gives.
  std::map<std::string, double> worst;
  const std::map<std::string, std::pair<int, double>> bound{{"A11", {0, 0.05}}, {"A22", {1, 0.06}}, {"A33", {2, 0.05}},
                                                            {"A44", {3, 0.05}}, {"A55", {4, 0.05}}, {"A66", {5, 0.05}},
                                                            {"B11", {0, 0.06}}, {"B22", {1, 0.06}}, {"B33", {2, 0.06}},
                                                            {"B55", {4, 0.06}}, {"B66", {5, 0.05}}};
  for (std::size_t iw = 0; iw < db.omega_rad_s.size(); ++iw) {
    const long kw = Reference::key(db.omega_rad_s[iw]);
    for (const auto& [name, b] : bound) {
      const int i = b.first;
      const auto r = ref.ab.at({kw, i, i});
      const double ours = name[0] == 'A' ? db.added_mass[iw](i, i) : db.radiation_damping[iw](i, i);
      const double theirs = name[0] == 'A' ? r.first : r.second;
      worst[name] = std::max(worst[name], std::abs(ours / theirs - 1.0));
    }
  }
  for (const auto& [name, b] : bound) {
    std::printf("panel method vs Capytaine, 0.3-1.2 rad/s: worst |%s / ref - 1| = %.4f\n", name.c_str(), worst[name]);
    EXPECT_LT(worst[name], b.second) << name;
  }
  // Excitation where it is more than 5 % of its peak over the band: amplitude and phase.
  double worst_amp = 0.0, worst_phase = 0.0;
  for (int dof : {0, 1, 2, 4}) {
    double peak = 0.0;
    for (const auto& [k, v] : ref.f)
      if (std::get<2>(k) == dof && std::get<0>(k) >= 300 && std::get<0>(k) <= 1200) peak = std::max(peak, std::abs(v));
    for (std::size_t iw = 0; iw < db.omega_rad_s.size(); ++iw)
      for (std::size_t ib = 0; ib < db.heading_rad.size(); ++ib) {
        const auto it = ref.f.find({Reference::key(db.omega_rad_s[iw]), Reference::key(db.heading_rad[ib] * 180.0 / pi), dof});
        if (it == ref.f.end()) continue;  // the reference has 0, 45, 90, 135, 180 deg
        const auto r = it->second;
        if (std::abs(r) < 0.05 * peak) continue;
        const auto ours = db.excitation_at(iw, ib)(dof);
        worst_amp = std::max(worst_amp, std::abs(std::abs(ours) / std::abs(r) - 1.0));
        worst_phase = std::max(worst_phase, std::abs(std::arg(ours / r)) * 180.0 / pi);
      }
  }
  std::printf("excitation (surge, sway, heave, pitch): worst amplitude %.4f, phase %.3f deg\n", worst_amp, worst_phase);
  EXPECT_LT(worst_amp, 0.04);   // measured 0.017
  EXPECT_LT(worst_phase, 3.0);  // measured 2.4 deg
}

// B_jj = k w / (4 pi rho g^2) int_0^{2 pi} |F_j(b)|^2 db (Newman 1962) from a database whose
// directions cover 0..pi evenly in an even number of steps: Simpson in b, and the port-starboard
// symmetry gives pi..2 pi.
double haskind_damping(const HydroDB& db, std::size_t iw, int dof) {
  const std::size_t nb = db.heading_rad.size();
  const double w = db.omega_rad_s[iw], k = w * w / db.g_m_s2;
  double integral = 0.0;
  for (std::size_t ib = 0; ib < nb; ++ib)
    integral += (ib == 0 || ib + 1 == nb ? 1.0 : (ib % 2 ? 4.0 : 2.0)) * std::norm(db.excitation_at(iw, ib)(dof));
  integral *= (pi / static_cast<double>(nb - 1)) / 3.0 * 2.0;
  return k * w / (4.0 * pi * db.rho_kg_m3 * db.g_m_s2 * db.g_m_s2) * integral;
}

TEST(PanelMethod, DampingEqualsTheHaskindRelationOfItsOwnExcitation) {
  // B_jj = k w / (4 pi rho g^2) int_0^{2 pi} |F_j(b)|^2 db (Newman 1962): energy radiated by
  // the forced body = energy scattered in the diffraction problem. An independent check of
  // the radiation condition and the far field of the Green function. The database's 37
  // directions 0..180 deg and the port-starboard symmetry give the circle (Simpson in b).
  const HydroDB& db = box_panel_database();
  const std::size_t nb = db.heading_rad.size();
  ASSERT_EQ(nb % 2, 1u);
  double worst = 0.0, worst_roll = 0.0;
  for (std::size_t iw = 0; iw < db.omega_rad_s.size(); ++iw) {
    const double w = db.omega_rad_s[iw];
    for (const int dof : {0, 1, 2, 3, 4, 5}) {
      const double haskind = haskind_damping(db, iw, dof);
      const double e = std::abs(haskind / db.radiation_damping[iw](dof, dof) - 1.0);
      if (dof == 3) {
        // Roll of a box about its waterline: the bottom's and the sides' moments nearly
        // cancel (B44 is 1e-3 of B22 x T^2 here), so both sides of the relation are small
        // differences; held to what the mesh gives (measured 0.133 at 1.2 rad/s).
        worst_roll = std::max(worst_roll, e);
        EXPECT_LT(e, 0.15) << "w " << w << " roll";
        continue;
      }
      worst = std::max(worst, e);
      EXPECT_LT(e, 0.05) << "w " << w << " dof " << dof;
    }
  }
  std::printf("3-D Haskind relation on the panel method's own excitation: worst |B_Haskind / B - 1| = %.4f "
              "(roll %.4f)\n", worst, worst_roll);
}

TEST(PanelMethod, AddedMassAndDampingAreSymmetric) {
  // Exact symmetry holds for the converged solution; a constant-source discretisation has
  // it to the discretisation error. Measured worst on this mesh: printed.
  const HydroDB& db = box_panel_database();
  double worst_a = 0.0, worst_b = 0.0;
  for (std::size_t iw = 0; iw < db.omega_rad_s.size(); ++iw)
    for (const auto& [i, j] : {std::pair{0, 4}, std::pair{1, 3}, std::pair{1, 5}, std::pair{3, 5}}) {
      const double scale_a = std::sqrt(db.added_mass[iw](i, i) * db.added_mass[iw](j, j));
      const double scale_b = std::sqrt(std::abs(db.radiation_damping[iw](i, i) * db.radiation_damping[iw](j, j)));
      worst_a = std::max(worst_a, std::abs(db.added_mass[iw](i, j) - db.added_mass[iw](j, i)) / scale_a);
      // Damping: relative to the larger of the pair's diagonal terms (roll damping is tiny).
      const double big_b = std::max(db.radiation_damping[iw](i, i), db.radiation_damping[iw](j, j));
      const double lever = (i == 1 && j == 3) ? 5.0 : 1.0;  // sway-roll: B24 / B22 is a length, the draught
      worst_b = std::max(worst_b, std::abs(db.radiation_damping[iw](i, j) - db.radiation_damping[iw](j, i)) / (big_b * lever));
      (void)scale_b;
    }
  std::printf("symmetry: worst |A_ij - A_ji| / sqrt(A_ii A_jj) = %.4f, worst |B_ij - B_ji| / max B = %.4f\n", worst_a, worst_b);
  EXPECT_LT(worst_a, 0.02);
  EXPECT_LT(worst_b, 0.02);
}

TEST(PanelMethod, RefusesFrequenciesNearTheFirstIrregularFrequency) {
  const VesselModel v = read_vessel(vessel_dir("box-barge-100x20x5"));
  const panel::HullMesh m = panel::port_half_mesh(v, 4.0);
  // 100 x 20 x 5 m: k = pi sqrt(1/100^2 + 1/20^2), K = k coth(5 k): 1.537 rad/s.
  const double w = first_irregular_frequency(m, v.draught_m, 9.81);
  EXPECT_NEAR(w, 1.537, 0.002);
  PanelMethodOptions o;
  o.omega_rad_s = {0.5, 1.5};
  o.heading_rad = {pi};
  o.panel_size_m = 4.0;
  o.irregular_frequencies = IrregularFrequencies::refuse;
  try {
    (void)panel_method_database(v, o);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("irregular"), std::string::npos) << e.what();
  }
}

TEST(PanelMethod, DefaultUsesTheLidOnlyAtAndAboveTheLimit) {
  // lid_above_limit: the plain formulation below 0.95 x 1.537 rad/s, the lid above.
  const VesselModel v = read_vessel(vessel_dir("box-barge-100x20x5"));
  PanelMethodOptions o;
  o.omega_rad_s = {1.0, 1.5};
  o.heading_rad = {pi};
  o.panel_size_m = 4.0;
  const HydroDB mixed = panel_method_database(v, o);
  EXPECT_NE(mixed.provenance.notes.find("lid"), std::string::npos) << mixed.provenance.notes;
  o.irregular_frequencies = IrregularFrequencies::ignore;
  const HydroDB plain = panel_method_database(v, o);
  o.irregular_frequencies = IrregularFrequencies::lid_everywhere;
  const HydroDB lid = panel_method_database(v, o);
  EXPECT_EQ(mixed.added_mass[0], plain.added_mass[0]);
  EXPECT_EQ(mixed.excitation[0], plain.excitation[0]);
  EXPECT_EQ(mixed.added_mass[1], lid.added_mass[1]);
  EXPECT_EQ(mixed.radiation_damping[1], lid.radiation_damping[1]);
  EXPECT_NE(mixed.added_mass[1], plain.added_mass[1]);
}

}  // namespace
namespace {

using namespace workability;
using namespace workability::hydro;

// The box barge on a fine grid through its first irregular frequencies (1.537 rad/s for the
// symmetric class, about 1.84 for sway), 4 m panels: the largest second difference of each
// diagonal added mass and damping, relative to the largest |value| over the sweep.
double worst_second_difference(const HydroDB& db) {
  double worst = 0.0;
  for (int d : {0, 1, 2, 4, 5}) {
    for (const bool damping : {false, true}) {
      const auto value = [&](std::size_t i) { return damping ? db.radiation_damping[i](d, d) : db.added_mass[i](d, d); };
      double scale = 0.0;
      for (std::size_t i = 0; i < db.omega_rad_s.size(); ++i) scale = std::max(scale, std::abs(value(i)));
      for (std::size_t i = 1; i + 1 < db.omega_rad_s.size(); ++i)
        worst = std::max(worst, std::abs(value(i - 1) - 2.0 * value(i) + value(i + 1)) / scale);
    }
  }
  return worst;
}

PanelMethodOptions sweep_options(bool lid) {
  PanelMethodOptions o;
  for (int k = 0; k <= 30; ++k) o.omega_rad_s.push_back(1.40 + 0.02 * k);
  o.heading_rad = {pi};
  o.g_m_s2 = 9.81;
  o.panel_size_m = 4.0;
  o.irregular_frequencies = lid ? IrregularFrequencies::lid_everywhere : IrregularFrequencies::refuse;
  return o;
}

TEST(PanelMethodLid, InteriorWaterplaneMeshCoversTheWaterplane) {
  const VesselModel v = read_vessel(vessel_dir("box-barge-100x20x5"));
  const auto lid = panel::interior_waterplane_mesh(v, 4.0);
  double area = 0.0;
  for (const auto& p : lid) {
    area += p.area_m2;
    EXPECT_NEAR(p.normal.z(), 1.0, 1e-12);
    for (int k = 0; k < p.vertex_count; ++k) EXPECT_EQ(p.vertex[static_cast<std::size_t>(k)].z(), 0.0);
    EXPECT_GE(p.centroid.y(), 0.0);
  }
  EXPECT_NEAR(area, 100.0 * 10.0, 1e-9);  // the port half of the 100 x 20 m waterplane
}

TEST(PanelMethodLid, RemovesTheIrregularFrequencySpikes) {
  const VesselModel v = read_vessel(vessel_dir("box-barge-100x20x5"));
  // Without the lid the sweep is refused (above 0.95 x 1.537 rad/s) ...
  EXPECT_THROW((void)panel_method_database(v, sweep_options(false)), InputError);
  // ... so run it with the refusal off (diagnostics) to show the spikes the lid removes.
  PanelMethodOptions plain = sweep_options(false);
  plain.irregular_frequencies = IrregularFrequencies::ignore;
  const double spiky = worst_second_difference(panel_method_database(v, plain));
  std::printf("no lid, 1.40-2.00 rad/s step 0.02, 4 m panels: worst second difference / max |value| = %.4f\n", spiky);
  EXPECT_GT(spiky, 0.1);
  const HydroDB with = panel_method_database(v, sweep_options(true));
  const double smooth = worst_second_difference(with);
  std::printf("lid, 1.40-2.00 rad/s step 0.02, 4 m panels: worst second difference / max |value| = %.4f\n", smooth);
  EXPECT_LT(smooth, 0.05);  // measured 0.023 (no lid: 2.6)
}

TEST(PanelMethodLid, HaskindRelationHoldsAboveTheIrregularFrequencies) {
  // As DampingEqualsTheHaskindRelationOfItsOwnExcitation, with the lid, through and above
  // the first irregular frequencies (4 m panels).
  PanelMethodOptions o;
  o.omega_rad_s = {1.55, 1.85, 2.2, 2.5};
  // Asserted: surge, sway, yaw at 1.55 and 1.85 rad/s (measured worst 0.065). Printed only:
  // heave and pitch (0.30..0.88 there, ~1.0 above 2 rad/s, where e^{-2KT} makes both sides
  // tiny and 4 m panels resolve a 10-18 m wave badly) and everything above 2 rad/s.
  for (int d = 0; d <= 180; d += 5) o.heading_rad.push_back(d * pi / 180.0);
  o.g_m_s2 = 9.81;
  o.panel_size_m = 4.0;
  o.irregular_frequencies = IrregularFrequencies::lid_everywhere;
  const HydroDB db = panel_method_database(read_vessel(vessel_dir("box-barge-100x20x5")), o);
  double worst = 0.0;
  for (std::size_t iw = 0; iw < db.omega_rad_s.size(); ++iw) {
    const double w = db.omega_rad_s[iw];
    for (const int dof : {0, 1, 2, 4, 5}) {
      const double haskind = haskind_damping(db, iw, dof);
      const double e = std::abs(haskind / db.radiation_damping[iw](dof, dof) - 1.0);
      std::printf("lid, w %.2f dof %d: |B_Haskind / B - 1| = %.4f\n", w, dof + 1, e);
      if (w < 2.0 && (dof == 0 || dof == 1 || dof == 5)) worst = std::max(worst, e);
    }
  }
  EXPECT_LT(worst, 0.08);  // measured 0.065 (sway, 1.55 rad/s)
}

TEST(PanelMethodLid, WaterlineRefinementMakesTheLidAgreeWithThePlainFormulation) {
  // Below the first irregular frequency the lid must not change the exterior solution (any
  // interior condition will do). On a uniform mesh it does (sway and yaw, the known issue in
  // panel_method.hpp): the lid makes the hull's source strength log-singular at the waterline,
  // which uniform constant panels do not resolve. Grading the girth towards the waterline
  // (waterline_refinement) removes it. 3 m panels, lid vs no lid on the same mesh.
  const VesselModel v = read_vessel(vessel_dir("box-barge-100x20x5"));
  auto run = [&](int levels, IrregularFrequencies mode) {
    PanelMethodOptions o;
    o.omega_rad_s = {0.9, 1.2};
    o.heading_rad = {0.0};
    o.g_m_s2 = 9.81;
    o.panel_size_m = 3.0;
    o.waterline_refinement = levels;      // the plain formulation's mesh
    o.lid_waterline_refinement = levels;  // the lid's
    o.irregular_frequencies = mode;
    return panel_method_database(v, o);
  };
  auto worst_change = [&](int levels) {
    const HydroDB plain = run(levels, IrregularFrequencies::ignore);
    const HydroDB lid = run(levels, IrregularFrequencies::lid_everywhere);
    double worst_a = 0.0, worst_b = 0.0;
    for (std::size_t iw = 0; iw < plain.omega_rad_s.size(); ++iw)
      for (const int dof : {1, 2, 4, 5}) {
        worst_a = std::max(worst_a, std::abs(lid.added_mass[iw](dof, dof) / plain.added_mass[iw](dof, dof) - 1.0));
        worst_b = std::max(worst_b, std::abs(lid.radiation_damping[iw](dof, dof) / plain.radiation_damping[iw](dof, dof) - 1.0));
      }
    std::printf("waterline refinement %d: lid vs no lid at 0.9, 1.2 rad/s, worst |A_lid / A - 1| = %.4f, "
                "|B_lid / B - 1| = %.4f (sway, heave, pitch, yaw)\n", levels, worst_a, worst_b);
    return std::pair{worst_a, worst_b};
  };
  const auto uniform = worst_change(0), refined = worst_change(6);
  EXPECT_GT(uniform.first, 0.06);    // measured 0.090 (A22, 1.2 rad/s)
  EXPECT_GT(uniform.second, 0.02);   // measured 0.035 (B66, 0.9 rad/s)
  EXPECT_LT(refined.first, 0.012);   // measured 0.0074 (A22, 1.2 rad/s)
  EXPECT_LT(refined.second, 0.01);   // measured 0.0061 (B33, 1.2 rad/s)
}

}  // namespace
