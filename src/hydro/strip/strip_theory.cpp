#include "hydro/strip/strip_theory.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "core/parallel.hpp"
#include "core/error.hpp"
#include "hydro/strip/section_geometry.hpp"
#include "hydro/strip/section_hydrodynamics.hpp"

namespace workability::hydro {

namespace {

constexpr double pi = std::numbers::pi;
using cd = std::complex<double>;

// Filon-type weights (the oscillating factor is integrated exactly, the sectional values are
// linear between stations): int f(x) e^{-i a x} dx = sum_k w0_k f_k and
// int x f(x) e^{-i a x} dx = sum_k w1_k f_k. The second is exact for x times a linear f,
// as the hydrostatics' Simpson moments are, so that the long-wave pitch moment balances
// C35 exactly.
struct FilonWeights {
  std::vector<cd> w0, w1;
};
FilonWeights filon_weights(const std::vector<double>& x, double a) {
  using namespace std::complex_literals;
  FilonWeights fw;
  fw.w0.assign(x.size(), 0.0);
  fw.w1.assign(x.size(), 0.0);
  for (std::size_t k = 0; k + 1 < x.size(); ++k) {
    const double h = x[k + 1] - x[k];
    if (h <= 0.0) continue;
    const double th = a * h;
    // J_n = int_0^h t^n e^{-i a t} dt
    cd j0, j1, j2;
    if (std::abs(th) < 1.0) {
      // J_n = h^{n+1} sum_m (-i th)^m / (m! (n + m + 1)), no cancellation at small a.
      cd term = 1.0;
      j0 = j1 = j2 = 0.0;
      for (int m = 0; m < 30; ++m) {
        if (m > 0) term *= -1.0i * th / static_cast<double>(m);
        j0 += term / static_cast<double>(m + 1);
        j1 += term / static_cast<double>(m + 2);
        j2 += term / static_cast<double>(m + 3);
      }
      j0 *= h;
      j1 *= h * h;
      j2 *= h * h * h;
    } else {
      const cd em = std::exp(-1.0i * th);
      j0 = (1.0 - em) / (1.0i * a);
      j1 = h * em / (-1.0i * a) + j0 / (1.0i * a);
      j2 = h * h * em / (-1.0i * a) + 2.0 * j1 / (1.0i * a);
    }
    const cd e0 = std::exp(-1.0i * (a * x[k]));
    const double x0 = x[k];
    fw.w0[k] += e0 * (j0 - j1 / h);
    fw.w0[k + 1] += e0 * (j1 / h);
    fw.w1[k] += e0 * (x0 * (j0 - j1 / h) + (j1 - j2 / h));
    fw.w1[k + 1] += e0 * (x0 * j1 / h + j2 / h);
  }
  return fw;
}

struct Strip {
  double x = 0.0;
  std::optional<strip::SectionSolver> solver;  // empty: no immersed section at this station
  double area_m2 = 0.0;
};

std::vector<Strip> build_strips(const VesselModel& v, int panels, int gauss) {
  std::vector<Strip> strips;
  for (const auto& s : v.sections) {
    Strip st;
    st.x = s.x_m;
    const HalfContour c = immersed_half_contour(s, v.draught_m);
    const auto p = section_properties(c);
    st.area_m2 = p.area_m2;
    // Slivers (a stem) carry nothing and would make the panel system singular.
    if (c.panel_count() > 0 && p.area_m2 > 1e-6 * v.breadth_m * v.draught_m)
      st.solver.emplace(discretise(c, panels), gauss);
    strips.push_back(std::move(st));
  }
  return strips;
}

struct RadiationAtFrequency {
  Matrix6 a = Matrix6::Zero(), b = Matrix6::Zero();
  std::vector<strip::SectionCoefficients> sections;  // per strip (empty coefficients if no solver)
};

RadiationAtFrequency integrate_radiation(const std::vector<Strip>& strips, const std::vector<double>& weights,
                                         double omega, double k, double rho) {
  RadiationAtFrequency r;
  r.sections.resize(strips.size());
  for (std::size_t s = 0; s < strips.size(); ++s) {
    if (!strips[s].solver) continue;
    const auto c = strips[s].solver->radiation(omega, k, rho);
    const double w = weights[s], x = strips[s].x;
    auto add = [&](Matrix6& m, double c22, double c33, double c44, double c24) {
      m(1, 1) += w * c22;
      m(2, 2) += w * c33;
      m(3, 3) += w * c44;
      m(1, 3) += w * c24;
      m(3, 1) += w * c24;
      m(2, 4) -= w * x * c33;
      m(4, 2) -= w * x * c33;
      m(4, 4) += w * x * x * c33;
      m(1, 5) += w * x * c22;
      m(5, 1) += w * x * c22;
      m(3, 5) += w * x * c24;
      m(5, 3) += w * x * c24;
      m(5, 5) += w * x * x * c22;
    };
    add(r.a, c.a22, c.a33, c.a44, c.a24);
    add(r.b, c.b22, c.b33, c.b44, c.b24);
    r.sections[s] = c;
  }
  return r;
}

}  // namespace

const char* to_string(StripDamping d) {
  switch (d) {
    case StripDamping::haskind_3d: return "haskind_3d";
    case StripDamping::strip_2d: return "strip_2d";
  }
  return "?";
}

double lamb_k1(double a, double b) {
  // Lamb (1932), Hydrodynamics, art. 373: alpha0 = 2 (1 - e^2) / e^3 (artanh(e) - e),
  // k1 = alpha0 / (2 - alpha0); a sphere (e -> 0) gives 1/2.
  if (!(a > b)) return 0.5;
  const double e = std::sqrt(1.0 - (b * b) / (a * a));
  const double alpha0 = 2.0 * (1.0 - e * e) / (e * e * e) * (std::atanh(e) - e);
  return alpha0 / (2.0 - alpha0);
}

std::vector<std::string> validate(const StripTheoryOptions& o) {
  std::vector<std::string> m;
  if (o.omega_rad_s.empty()) m.push_back("omega_rad_s is empty (give at least one frequency)");
  for (std::size_t i = 0; i < o.omega_rad_s.size(); ++i) {
    if (!(o.omega_rad_s[i] > 0.0) || !std::isfinite(o.omega_rad_s[i]))
      m.push_back(fmt::format("omega_rad_s[{}] = {} violates 0 < omega < inf", i, o.omega_rad_s[i]));
    if (i > 0 && !(o.omega_rad_s[i] > o.omega_rad_s[i - 1]))
      m.push_back(fmt::format("omega_rad_s[{}] = {} is not above the previous {}", i,
                              o.omega_rad_s[i], o.omega_rad_s[i - 1]));
  }
  if (o.heading_rad.empty()) m.push_back("heading_rad is empty (give at least one direction)");
  for (std::size_t i = 0; i < o.heading_rad.size(); ++i) {
    if (!std::isfinite(o.heading_rad[i]))
      m.push_back(fmt::format("heading_rad[{}] is not finite", i));
    if (i > 0 && !(o.heading_rad[i] > o.heading_rad[i - 1]))
      m.push_back(fmt::format("heading_rad[{}] = {} is not above the previous {}", i,
                              o.heading_rad[i], o.heading_rad[i - 1]));
  }
  if (!(o.rho_kg_m3 > 0.0)) m.push_back(fmt::format("rho_kg_m3 = {} violates rho > 0", o.rho_kg_m3));
  if (!(o.g_m_s2 > 0.0)) m.push_back(fmt::format("g_m_s2 = {} violates g > 0", o.g_m_s2));
  if (o.panels_per_half_section < 4)
    m.push_back(fmt::format("panels_per_half_section = {} violates >= 4", o.panels_per_half_section));
  if (o.gauss_points < 1 || o.gauss_points > 4)
    m.push_back(fmt::format("gauss_points = {} violates 1 <= gauss_points <= 4", o.gauss_points));
  if (o.haskind_directions < 8)
    m.push_back(fmt::format("haskind_directions = {} violates >= 8", o.haskind_directions));
  if (o.threads < 0) m.push_back(fmt::format("threads = {} violates threads >= 0", o.threads));
  return m;
}

namespace {

MassProperties mass_properties_from(const VesselModel& v, const StripTheoryOptions& o, const std::vector<Strip>& strips,
                                    const std::vector<double>& weights) {
  const std::string file = v.folder.empty() ? v.name : v.folder + "/vessel.toml";
  const HullHydrostatics hs = hull_hydrostatics(v.sections, v.draught_m, v.lpp_m, v.breadth_m);
  if (!(hs.volume_m3 > 0.0)) throw InputError(file, "hull.sections", "the sections enclose no immersed volume");
  const double rho = o.rho_kg_m3, g = o.g_m_s2;
  MassProperties mp;
  const double m = rho * hs.volume_m3;
  mp.mass_kg = m;
  const double bm = hs.i_transverse_m4 / hs.volume_m3;
  const double zg = v.loading.kg_m ? *v.loading.kg_m - v.draught_m : hs.z_b_m + bm - *v.loading.gm_m;
  const double xg = hs.x_b_m;  // level trim: G above B
  mp.centre_of_gravity_m = Eigen::Vector3d(xg, 0.0, zg);
  mp.gm_m = hs.z_b_m + bm - zg;
  mp.gm_longitudinal_m = hs.z_b_m + hs.i_longitudinal_m4 / hs.volume_m3 - zg;
  if (!(mp.gm_m > 0.0))
    throw InputError(file, "field loading.kg_m",
                     fmt::format("the loading is unstable: GM = {:.3f} m from the sections (KG {:.3f} m)", mp.gm_m,
                                 zg + v.draught_m));

  Matrix6& c = mp.hydrostatic_stiffness;
  c(2, 2) = rho * g * hs.waterplane_area_m2;
  c(2, 4) = c(4, 2) = -rho * g * hs.waterplane_moment_m3;
  c(3, 3) = rho * g * hs.volume_m3 * mp.gm_m;
  c(4, 4) = rho * g * hs.volume_m3 * mp.gm_longitudinal_m;
  // C46 = -rho g V x_B + m g x_G vanishes with x_G = x_B (WAMIT manual, eq. 3.4 terms).

  // A44 at a frequency, from the sections.
  auto a44_at = [&](double omega) {
    return integrate_radiation(strips, weights, omega, omega * omega / g, rho).a(3, 3);
  };
  const double c44 = c(3, 3);
  if (v.loading.kxx_in_water_m) {
    const double kw = *v.loading.kxx_in_water_m;
    mp.kxx_in_water_m = kw;
    mp.roll_natural_frequency_rad_s = std::sqrt(c44 / (m * kw * kw));
    const double a44 = a44_at(mp.roll_natural_frequency_rad_s);
    const double kxx2 = kw * kw - a44 / m - zg * zg;
    if (!(kxx2 > 0.0))
      throw InputError(file, "field loading.kxx_in_water_m",
                       fmt::format("{} m is too small: the added roll inertia alone gives sqrt(A44/m) = {:.3f} m", kw,
                                   std::sqrt(std::max(a44 / m, 0.0))));
    mp.kxx_m = std::sqrt(kxx2);
  } else {
    mp.kxx_m = *v.loading.kxx_m;
    const double i44 = m * (mp.kxx_m * mp.kxx_m + zg * zg);
    double w = std::sqrt(c44 / i44);
    for (int it = 0; it < 30; ++it) {  // fixed point w = sqrt(C44 / (I44 + A44(w)))
      const double next = std::sqrt(c44 / (i44 + std::max(a44_at(w), 0.0)));
      const bool done = std::abs(next - w) < 1e-6 * w;
      w = next;
      if (done) break;
    }
    mp.roll_natural_frequency_rad_s = w;
    mp.kxx_in_water_m = std::sqrt(c44 / (m * w * w));
  }

  Matrix6& M = mp.mass;
  M(0, 0) = M(1, 1) = M(2, 2) = m;
  M(0, 4) = M(4, 0) = m * zg;    // surge from pitch: xi_1 + z_G theta_5
  M(1, 3) = M(3, 1) = -m * zg;   // sway from roll: xi_2 - z_G theta_4
  M(1, 5) = M(5, 1) = m * xg;
  M(2, 4) = M(4, 2) = -m * xg;
  M(3, 3) = m * (mp.kxx_m * mp.kxx_m + zg * zg);
  M(4, 4) = m * (v.loading.kyy_m * v.loading.kyy_m + xg * xg + zg * zg);
  M(5, 5) = m * (v.loading.kzz_m * v.loading.kzz_m + xg * xg);
  M(3, 5) = M(5, 3) = -m * xg * zg;  // product of inertia -int x z dm about the origin
  return mp;
}

}  // namespace

MassProperties mass_properties(const VesselModel& v, const StripTheoryOptions& o) {
  // Only the physical constants and the panelling matter here: validate with dummy grids.
  StripTheoryOptions checked = o;
  checked.omega_rad_s = {1.0};
  checked.heading_rad = {0.0};
  if (auto msgs = validate(checked); !msgs.empty()) throw std::invalid_argument("strip theory options: " + msgs.front());
  const auto strips = build_strips(v, o.panels_per_half_section, o.gauss_points);
  std::vector<double> xs;
  for (const auto& s : strips) xs.push_back(s.x);
  return mass_properties_from(v, o, strips, trapezoid_weights(xs));
}

HydroDB strip_theory_database(const VesselModel& v, const StripTheoryOptions& o) {
  using namespace std::complex_literals;
  if (auto msgs = validate(o); !msgs.empty()) throw std::invalid_argument("strip theory options: " + msgs.front());
  const double rho = o.rho_kg_m3, g = o.g_m_s2;
  const auto strips = build_strips(v, o.panels_per_half_section, o.gauss_points);
  std::vector<double> xs;
  for (const auto& s : strips) xs.push_back(s.x);
  const auto weights = trapezoid_weights(xs);
  const MassProperties mp = mass_properties_from(v, o, strips, weights);
  const HullHydrostatics hs = hull_hydrostatics(v.sections, v.draught_m, v.lpp_m, v.breadth_m);

  // Surge added mass: Lamb's k1 for the prolate spheroid of length Lpp whose midship circle
  // has the area of the double-body maximum section (2 x the immersed one).
  double max_area = 0.0;
  for (const auto& s : strips) max_area = std::max(max_area, s.area_m2);
  const double k1 = lamb_k1(0.5 * v.lpp_m, std::sqrt(2.0 * max_area / pi));
  const double a11 = k1 * rho * hs.volume_m3;

  HydroDB db;
  db.omega_rad_s = o.omega_rad_s;
  db.heading_rad = o.heading_rad;
  const std::size_t nw = db.omega_rad_s.size(), nb = db.heading_rad.size();
  db.added_mass.assign(nw, Matrix6::Zero());
  db.radiation_damping.assign(nw, Matrix6::Zero());
  db.excitation.assign(nw * nb, ComplexVector6::Zero());

  // Excitation at one direction, all six DOF (surge as in the header: (1 + k1) i k cos b
  // int e^{-i k x cos b} rho g int_A e^{kz - i k y sin b} dA dx).
  auto excitation_vector = [&](const RadiationAtFrequency& r, double k, double beta) {
    const auto fw = filon_weights(xs, k * std::cos(beta));
    ComplexVector6 f = ComplexVector6::Zero();
    cd mz = 0.0, my = 0.0;
    for (std::size_t s = 0; s < strips.size(); ++s) {
      if (!strips[s].solver) continue;
      const auto e = strips[s].solver->excitation(r.sections[s], k, std::sin(beta), rho, g);
      mz += fw.w0[s] * (rho * g) * e.pressure_area_moment_z;
      my += fw.w0[s] * (rho * g) * e.pressure_area_moment_y;
      f(0) += fw.w0[s] * (rho * g) * e.pressure_area_integral;
      f(1) += fw.w0[s] * e.sway;
      f(2) += fw.w0[s] * e.heave;
      f(3) += fw.w0[s] * e.roll;
      f(4) -= fw.w1[s] * e.heave;
      f(5) += fw.w1[s] * e.sway;
    }
    // Moments of the longitudinal Froude-Krylov force (the z n_x and -y n_x parts of n_5 and
    // n_6 that the sections do not see); they balance the V z_B term of C55 in long waves.
    const cd gradient = 1.0i * k * std::cos(beta);
    f(4) += gradient * mz;
    f(5) -= gradient * my;
    f(0) *= (1.0 + k1) * gradient;
    return f;
  };
  auto work = [&](std::size_t iw) {
    const double w = db.omega_rad_s[iw], k = w * w / g;
    RadiationAtFrequency r = integrate_radiation(strips, weights, w, k, rho);
    r.a(0, 0) = a11;
    // 3-D Haskind relation over the circle (trapezoid): surge always (no 2-D problem),
    // all DOF with StripDamping::haskind_3d. The hull is symmetric about y = 0:
    // F_i(-b) = +-F_i(b) (sway, roll, yaw odd), so the circle is twice the half circle
    // [0, pi] and the odd-even couplings vanish.
    const int nd = o.haskind_directions / 2;  // intervals on [0, pi]
    const double haskind_factor = k * w / (4.0 * pi * rho * g * g) * 2.0 * (pi / nd);
    if (o.damping == StripDamping::haskind_3d) {
      Matrix6 sum = Matrix6::Zero();
      for (int d = 0; d <= nd; ++d) {
        const ComplexVector6 f = excitation_vector(r, k, pi * d / nd);
        sum += ((d == 0 || d == nd) ? 0.5 : 1.0) * (f * f.adjoint()).real();
      }
      for (int i : {0, 2, 4})
        for (int j : {1, 3, 5}) sum(i, j) = sum(j, i) = 0.0;
      r.b = haskind_factor * sum;
    } else {
      double sum = 0.0;
      for (int d = 0; d <= nd; ++d) {
        const double beta = pi * d / nd;
        const auto fw = filon_weights(xs, k * std::cos(beta));
        cd f1 = 0.0;
        for (std::size_t s = 0; s < strips.size(); ++s)
          if (strips[s].solver) f1 += fw.w0[s] * (rho * g) * strips[s].solver->pressure_area_integral(k, std::sin(beta));
        f1 *= (1.0 + k1) * 1.0i * k * std::cos(beta);
        sum += ((d == 0 || d == nd) ? 0.5 : 1.0) * std::norm(f1);
      }
      r.b(0, 0) = haskind_factor * sum;
    }
    db.added_mass[iw] = r.a;
    db.radiation_damping[iw] = r.b;
    for (std::size_t ib = 0; ib < nb; ++ib) db.excitation_at(iw, ib) = excitation_vector(r, k, db.heading_rad[ib]);
  };
  parallel_for(nw, o.threads, work);

  // Infinite-frequency added mass (phi = 0 on the free surface).
  Matrix6 a_inf = integrate_radiation(strips, weights, 1.0, std::numeric_limits<double>::infinity(), rho).a;
  a_inf(0, 0) = a11;
  db.added_mass_infinite = a_inf;

  db.hydrostatic_stiffness = mp.hydrostatic_stiffness;
  db.mass = mp.mass;
  db.reference_point_m = Eigen::Vector3d::Zero();
  db.centre_of_gravity_m = mp.centre_of_gravity_m;
  db.displaced_volume_m3 = hs.volume_m3;
  db.rho_kg_m3 = rho;
  db.g_m_s2 = g;
  db.depth_m = std::numeric_limits<double>::infinity();
  double k_irr = std::numeric_limits<double>::infinity();
  for (const auto& s : strips)
    if (s.solver) k_irr = std::min(k_irr, strip::irregular_wave_number(s.solver->contour()));
  db.provenance.source = "strip theory: " + (v.folder.empty() ? v.name : v.folder);
  db.provenance.origin = DatabaseOrigin::strip_theory;
  db.provenance.notes = fmt::format(
      "Frank close-fit, {} panels per half section, deep water, zero speed; {} stations; "
      "damping {}; surge: Lamb k1 = {:.4f}, Froude-Krylov x (1 + k1), B11 by Haskind; GM {:.3f} m, GM_L {:.1f} m, "
      "dry kxx {:.3f} m, kxx in water {:.3f} m, uncoupled roll period {:.2f} s; first irregular "
      "frequency of the sections (rectangle estimate) {:.2f} rad/s",
      o.panels_per_half_section, strips.size(), to_string(o.damping), k1, mp.gm_m, mp.gm_longitudinal_m, mp.kxx_m, mp.kxx_in_water_m,
      2.0 * pi / mp.roll_natural_frequency_rad_s, std::sqrt(g * k_irr));
  return db;
}

}  // namespace workability::hydro
