// The panel method in water of finite depth (docs/panel_method.md, "Finite water depth"):
//  - a vertical cylinder standing on the sea floor against MacCamy & Fuchs (1954), the
//    closed form of its diffraction force and overturning moment;
//  - the box barge with 5 m under its keel: the finite-depth Haskind relation (B from the
//    radiation problem against the excitation of the diffraction problem);
//  - deep water as the limit of a receding floor, against the deep-water solver;
//  - the refusals: a floor above the keel, the deep-water-only far-field drift.
#include <cmath>
#include <cstdio>
#include <numbers>

#include <boost/math/special_functions/bessel.hpp>
#include <boost/math/special_functions/bessel_prime.hpp>
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "hydro/io/vessel_reader.hpp"
#include "hydro/panel/flat_panel.hpp"
#include "hydro/panel/hull_mesh.hpp"
#include "hydro/panel/panel_method.hpp"
#include "hydro/strip/strip_theory.hpp"
#include "test_support.hpp"
#include "waves/dispersion.hpp"

namespace {

using namespace workability;
using namespace workability::hydro;
using Eigen::Vector3d;
constexpr double pi = std::numbers::pi;

// The port half (y >= 0) of a vertical cylinder of radius a from the surface to z = -depth,
// side panels only (the floor closes it), normals outward.
std::vector<panel::FlatPanel> column_port_half(double a, double depth, int around, int down) {
  std::vector<panel::FlatPanel> panels;
  for (int i = 0; i < around; ++i) {
    const double t0 = pi * i / around, t1 = pi * (i + 1) / around;
    for (int j = 0; j < down; ++j) {
      // Cosine spacing in depth: finer near the surface and the floor.
      auto zf = [&](int k) { return -depth * 0.5 * (1.0 - std::cos(pi * k / down)); };
      const double z0 = zf(j), z1 = zf(j + 1);
      const std::array<Vector3d, 4> v{Vector3d(a * std::cos(t0), a * std::sin(t0), z0),
                                      Vector3d(a * std::cos(t1), a * std::sin(t1), z0),
                                      Vector3d(a * std::cos(t1), a * std::sin(t1), z1),
                                      Vector3d(a * std::cos(t0), a * std::sin(t0), z1)};
      const double tm = 0.5 * (t0 + t1);
      panels.push_back(panel::make_panel(v, 4, Vector3d(std::cos(tm), std::sin(tm), 0.0)));
    }
  }
  return panels;
}

TEST(PanelFiniteDepth, BottomMountedColumnAgainstMacCamyFuchs) {
  // |F| = 4 rho g A tanh(kh) / (k^2 |H1'(ka)|) and, about the floor,
  // |M| = 4 rho g A (kh sinh kh - cosh kh + 1) / (k^3 cosh kh |H1'(ka)|) (MacCamy & Fuchs 1954;
  // linear diffraction, unit amplitude A). The database's pitch moment is about the origin on
  // the surface: h |F| - |M| (force and moment are in phase).
  const double a = 5.0, h = 10.0, rho = 1025.0, g = 9.81;
  PanelBody body;
  body.name = "column a 5 m, h 10 m";
  body.port_half = column_port_half(a, h, 24, 16);
  PanelMethodOptions o;
  o.omega_rad_s = {0.6, 1.0, 1.4};
  o.heading_rad = {0.0};
  o.rho_kg_m3 = rho;
  o.g_m_s2 = g;
  o.water_depth_m = h;
  const HydroDB db = panel_method_database(body, o);
  for (std::size_t iw = 0; iw < o.omega_rad_s.size(); ++iw) {
    const double w = o.omega_rad_s[iw];
    const double k = waves::wave_number(w, h, g), ka = k * a, kh = k * h;
    const double j1p = boost::math::cyl_bessel_j_prime(1, ka), y1p = boost::math::cyl_neumann_prime(1, ka);
    const double hp = std::hypot(j1p, y1p);
    const double force = 4.0 * rho * g * std::tanh(kh) / (k * k * hp);
    const double floor_moment = 4.0 * rho * g * (kh * std::sinh(kh) - std::cosh(kh) + 1.0) / (k * k * k * std::cosh(kh) * hp);
    const double ours_f = std::abs(db.excitation_at(iw, 0)(0)), ours_m = std::abs(db.excitation_at(iw, 0)(4));
    std::printf("column ka %.3f kh %.3f: surge force %.5g N against %.5g N (%.2f %%), moment %.5g against %.5g N m (%.2f %%)\n",
                ka, kh, ours_f, force, 100.0 * (ours_f / force - 1.0), ours_m, h * force - floor_moment,
                100.0 * (ours_m / (h * force - floor_moment) - 1.0));
    EXPECT_NEAR(ours_f / force, 1.0, 0.02) << "w " << w;
    EXPECT_NEAR(ours_m / (h * force - floor_moment), 1.0, 0.03) << "w " << w;
    // Side panels only, all horizontal normals: no heave force.
    EXPECT_LT(std::abs(db.excitation_at(iw, 0)(2)), 1e-9 * ours_f);
  }
}

MassProperties box_mass() {
  const auto v = read_vessel((test::source_dir() / "vessels/box-barge-100x20x5").string());
  StripTheoryOptions constants;
  constants.omega_rad_s = {1.0};
  constants.heading_rad = {0.0};
  return mass_properties(v, constants);
}
PanelBody box_body(double panel_size = 2.5) {
  const auto v = read_vessel((test::source_dir() / "vessels/box-barge-100x20x5").string());
  const MassProperties mp = box_mass();
  PanelBody body;
  body.name = "box-barge-100x20x5";
  body.port_half = panel::port_half_mesh(v, panel_size).panels;
  body.mass = mp.mass;
  body.hydrostatic_stiffness = mp.hydrostatic_stiffness;
  return body;
}

TEST(PanelFiniteDepth, HaskindRelationHoldsWithFiveMetresUnderTheKeel) {
  // B_jj = k / (8 pi rho g c_g) int_0^{2 pi} |F_j(b)|^2 db (Newman 1976), the finite-depth form
  // (c_g = g / 2w in deep water gives the deep relation). Checks the finite-depth incident
  // wave, the radiation condition and the Green function's far field together. Surge, whose
  // damping is small, converges with the mesh: -6.1 % at 2.5 m panels, -2.9 % at 2 m.
  const double h = 10.0;
  PanelMethodOptions o;
  o.omega_rad_s = {0.4, 0.7, 1.0};
  for (int d = 0; d <= 180; d += 5) o.heading_rad.push_back(d * pi / 180.0);
  o.g_m_s2 = 9.81;
  o.water_depth_m = h;
  const HydroDB db = panel_method_database(box_body(2.0), o);
  EXPECT_EQ(db.depth_m, h);
  const std::size_t nb = db.heading_rad.size();
  double worst = 0.0;
  for (std::size_t iw = 0; iw < db.omega_rad_s.size(); ++iw) {
    const double w = db.omega_rad_s[iw];
    const double k = waves::wave_number(w, h, o.g_m_s2), cg = waves::group_velocity(w, h, o.g_m_s2);
    for (const int dof : {0, 1, 2, 4, 5}) {
      double integral = 0.0;
      for (std::size_t ib = 0; ib < nb; ++ib)
        integral += (ib == 0 || ib + 1 == nb ? 1.0 : (ib % 2 ? 4.0 : 2.0)) * std::norm(db.excitation_at(iw, ib)(dof));
      integral *= (pi / static_cast<double>(nb - 1)) / 3.0 * 2.0;  // Simpson over 0..180 deg, twice by symmetry
      const double haskind = k / (8.0 * pi * db.rho_kg_m3 * o.g_m_s2 * cg) * integral;
      const double b = db.radiation_damping[iw](dof, dof);
      const double e = std::abs(haskind / b - 1.0);
      std::printf("box, 10 m of water, w %.1f rad/s, DOF %d: B %.5g, Haskind %.5g (%.2f %%)\n", w, dof + 1, b, haskind,
                  100.0 * (haskind / b - 1.0));
      worst = std::max(worst, e);
      EXPECT_LT(e, 0.05) << "w " << w << " dof " << dof + 1;
    }
  }
  std::printf("finite-depth Haskind relation, worst |B_Haskind / B - 1| = %.4f\n", worst);
}

TEST(PanelFiniteDepth, DeepWaterIsTheLimitOfARecedingFloor) {
  PanelMethodOptions o;
  o.omega_rad_s = {0.5, 0.9};
  o.heading_rad = {pi / 2, 3 * pi / 4};
  o.g_m_s2 = 9.81;
  const HydroDB deep = panel_method_database(box_body(), o);
  o.water_depth_m = 400.0;
  const HydroDB far = panel_method_database(box_body(), o);
  double worst = 0.0;
  for (std::size_t iw = 0; iw < 2; ++iw) {
    for (int d = 0; d < 6; ++d) {
      if (d == 3) continue;  // roll of a box about its waterline: a small difference (see the deep tests)
      const double a = deep.added_mass[iw](d, d), b = deep.radiation_damping[iw](d, d);
      worst = std::max({worst, std::abs(far.added_mass[iw](d, d) / a - 1.0), std::abs(far.radiation_damping[iw](d, d) / b - 1.0)});
      std::printf("w %.1f dof %d: A %.5g / %.5g, B %.5g / %.5g\n", o.omega_rad_s[iw], d + 1, far.added_mass[iw](d, d), a,
                  far.radiation_damping[iw](d, d), b);
      EXPECT_NEAR(far.added_mass[iw](d, d) / a, 1.0, 0.005) << iw << " " << d;
      EXPECT_NEAR(far.radiation_damping[iw](d, d) / b, 1.0, 0.005) << iw << " " << d;
    }
    for (std::size_t ib = 0; ib < 2; ++ib)
      for (int d : {1, 2, 4}) {
        if (ib == 0 && d == 4) continue;  // no pitch moment in beam seas
        const double fd = std::abs(deep.excitation_at(iw, ib)(d)), ff = std::abs(far.excitation_at(iw, ib)(d));
        worst = std::max(worst, std::abs(ff / fd - 1.0));
        EXPECT_NEAR(ff / fd, 1.0, 0.005) << iw << " " << ib << " " << d;
      }
  }
  std::printf("box, floor at 400 m against deep water: worst relative difference %.2e\n", worst);
}

TEST(PanelFiniteDepth, ShallowWaterRaisesTheBeamSeaSwayForceAndTheHeaveAddedMassUnderAKeel) {
  // The beam-sea sway force at low frequency grows as the water gets shallower (the wave's
  // horizontal velocity no longer decays with depth: more of it meets the side), and with
  // 2 m under a 5 m keel the heave added mass exceeds its deep-water value (the flow is
  // squeezed under the bottom). Between, at fixed frequency, A33 need not be monotone (30 m:
  // below the deep value, measured), so only the two ends are held.
  PanelMethodOptions o;
  o.omega_rad_s = {0.4};
  o.heading_rad = {pi / 2};
  o.g_m_s2 = 9.81;
  double previous_f2 = 0.0, deep_a33 = 0.0, a33 = 0.0;
  for (const double h : {400.0, 30.0, 10.0, 7.0}) {
    o.water_depth_m = h;
    const HydroDB db = panel_method_database(box_body(), o);
    a33 = db.added_mass[0](2, 2);
    const double f2 = std::abs(db.excitation_at(0, 0)(1));
    std::printf("box, w 0.4 rad/s, depth %5.0f m: A33 %.4g kg, beam-sea |F2| %.4g N\n", h, a33, f2);
    if (h == 400.0) deep_a33 = a33;
    EXPECT_GT(f2, previous_f2) << h;
    previous_f2 = f2;
  }
  EXPECT_GT(a33, 1.3 * deep_a33);
}

TEST(PanelFiniteDepth, RefusesAFloorAboveTheKeelAndTheDeepWaterDrift) {
  PanelMethodOptions o;
  o.omega_rad_s = {0.5};
  o.heading_rad = {0.0};
  o.water_depth_m = 4.0;  // the box draws 5 m
  EXPECT_THROW((void)panel_method_database(box_body(), o), InputError);
  o.water_depth_m = 20.0;
  o.mean_drift = true;
  EXPECT_THROW((void)panel_method_database(box_body(), o), InputError);
  o.mean_drift = false;
  o.water_depth_m = 0.0;
  EXPECT_THROW((void)panel_method_database(box_body(), o), InputError);
}

}  // namespace
