#include "response/roll/roll_damping.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "response/roll/equivalent_linearisation.hpp"

namespace workability::response::roll {

namespace {

constexpr double pi = std::numbers::pi;
/// 8/(3 pi): the equivalent-linear factor of a quadratic damping in a sinusoid (Fourier).
constexpr double eq_factor = 8.0 / (3.0 * pi);

/// Horner evaluation; coefficients from the highest power down to the constant.
double poly(double x, std::initializer_list<double> coefficients) {
  double value = 0.0;
  for (double c : coefficients) value = value * x + c;
  return value;
}

void require_positive(double value, const char* name) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw std::invalid_argument(fmt::format("roll damping: {} = {} must be positive and finite", name, value));
}

// The checks both Ikeda entry points make (IkedaHull and SimplifiedIkedaInput share the names).
template <class Hull>
void require_valid_arguments(const Hull& hull, double phi_a, double w) {
  require_positive(hull.length_m, "length_m");
  require_positive(hull.beam_m, "beam_m");
  require_positive(hull.draught_m, "draught_m");
  require_positive(hull.block_coefficient, "block_coefficient");
  require_positive(hull.midship_coefficient, "midship_coefficient");
  require_positive(phi_a, "roll amplitude");
  require_positive(w, "omega");
}

DampingComponent make_component(std::string name, double b1, double b2, double phi_a, double w, double hat) {
  DampingComponent c;
  c.name = std::move(name);
  c.b1 = b1;
  c.b2 = b2;
  c.b44_eq = equivalent_damping_regular(NonlinearDamping{b1, b2, 0.0}, phi_a, w);  // Ikeda's parts have no cubic term
  c.b44_hat = c.b44_eq * hat;
  return c;
}

DampingComponent sum_components(const std::vector<DampingComponent>& components) {
  DampingComponent total;
  total.name = "total";
  for (const auto& c : components) {
    total.b1 += c.b1;
    total.b2 += c.b2;
    total.b3 += c.b3;
    total.b44_eq += c.b44_eq;
    total.b44_hat += c.b44_hat;
  }
  return total;
}

void check_range(std::vector<std::string>& warnings, const char* what, double value, double lo, double hi) {
  // A small tolerance so that a value on the limit (as in the published case) is inside.
  const double tol = 1e-9 * std::max(1.0, std::abs(hi - lo));
  if (value < lo - tol || value > hi + tol)
    warnings.push_back(fmt::format("{} = {:.4g} is outside the validity range {:g} .. {:g} of the simplified "
                                   "Ikeda method (Kawahara, Maekawa & Ikeda 2009); the result is an extrapolation",
                                   what, value, lo, hi));
}

/// Ikeda's empirical bilge radius of a section (Himeno 1981, eq. 59), limited to the section.
double bilge_radius(double beam, double draught, double area_coefficient) {
  const double h0 = beam / (2.0 * draught);
  const double sigma = std::min(area_coefficient, 0.999999);
  double r = 2.0 * draught * std::sqrt(std::max(0.0, h0 * (sigma - 1.0) / (pi - 4.0)));
  if (h0 >= 1.0 && r > draught) r = draught;
  if (h0 < 1.0 && r > beam / 2.0) r = beam / 2.0;
  return r;
}

/// Quadratic eddy coefficient per unit length of a round-bilged ship section, Ikeda (1978),
/// as restated by Himeno (1981) eqs. 28-36: B_E' = (4/(3 pi)) rho d^4 w phi_a C_R, so that
/// b2' = rho d^4 C_R / 2.
double ship_section_eddy_b2(const HullSection& s, double og, double rho) {
  const double d = s.draught_m;
  const double h0 = s.beam_m / (2.0 * d);
  const double sigma = std::clamp(s.area_m2 / (s.beam_m * d), 0.05, 0.999999);
  const LewisCoefficients lewis = lewis_coefficients(h0, sigma);
  const double a1 = lewis.a1;
  const double a3 = lewis.a3;
  const double m = (s.beam_m / 2.0) / (1.0 + a1 + a3);  // Lewis scale: half-beam = M (1 + a1 + a3)

  auto r_of = [&](double psi) {
    const double u = (1.0 + a1) * std::sin(psi) - a3 * std::sin(3.0 * psi);
    const double v = (1.0 - a1) * std::cos(psi) + a3 * std::cos(3.0 * psi);
    return m * std::sqrt(u * u + v * v);
  };
  // The point of maximum radius on the contour: at the keel (psi = 0) or at the bilge.
  double psi = 0.0;
  if (a3 != 0.0) {
    const double arg = a1 * (1.0 + a3) / (4.0 * a3);
    if (arg >= -1.0 && arg <= 1.0) {
      const double psi2 = 0.5 * std::acos(arg);
      if (r_of(psi2) > r_of(0.0)) psi = psi2;
    }
  }
  const double r_max = r_of(psi);

  const double f1 = 0.5 * (1.0 + std::tanh(20.0 * (sigma - 0.7)));
  const double f2 = 0.5 * (1.0 - std::cos(pi * sigma)) -
                    1.5 * (1.0 - std::exp(-5.0 * (1.0 - sigma))) * std::pow(std::sin(pi * sigma), 2);
  const double f3 = 1.0 + 4.0 * std::exp(-1.65e5 * std::pow(1.0 - sigma, 2));

  const double a = -2.0 * a3 * std::cos(5.0 * psi) + a1 * (1.0 - a3) * std::cos(3.0 * psi) +
                   ((6.0 - 3.0 * a1) * a3 * a3 + (a1 * a1 - 3.0 * a1) * a3 + a1 * a1) * std::cos(psi);
  const double b = -2.0 * a3 * std::sin(5.0 * psi) + a1 * (1.0 - a3) * std::sin(3.0 * psi) +
                   ((6.0 + 3.0 * a1) * a3 * a3 + (3.0 * a1 + a1 * a1) * a3 + a1 * a1) * std::sin(psi);
  const double h = 1.0 + a1 * a1 + 9.0 * a3 * a3 + 2.0 * a1 * (1.0 - 3.0 * a3) * std::cos(2.0 * psi) -
                   6.0 * a3 * std::cos(4.0 * psi);

  const double ogd = og / d;
  const double h0_prime = h0 / (1.0 - ogd);
  const double sigma_prime = (sigma - ogd) / (1.0 - ogd);
  const double gamma = std::sqrt(pi) * f3 * (r_max + 2.0 * m / h * std::sqrt(a * a + b * b)) /
                       (2.0 * d * (1.0 - ogd) * std::sqrt(h0_prime * sigma_prime));
  const double cp = 0.5 * (0.87 * std::exp(-gamma) - 4.0 * std::exp(-0.187 * gamma) + 3.0);

  const double rb = bilge_radius(s.beam_m, d, sigma) / d;
  const double cr = std::pow(r_max / d, 2) * cp *
                    ((1.0 - f1 * rb) * (1.0 - ogd - f1 * rb) + f2 * std::pow(h0 - f1 * rb, 2));
  return 0.5 * rho * std::pow(d, 4) * std::max(cr, 0.0);
}

}  // namespace

const DampingComponent& RollDampingResult::component(const std::string& name) const {
  for (const auto& c : components)
    if (c.name == name) return c;
  throw std::out_of_range("roll damping: no component named " + name);
}

double b44_hat_factor(double beam_m, double displaced_volume_m3, const FluidOptions& fluid) {
  return std::sqrt(beam_m / (2.0 * fluid.g_m_s2)) / (fluid.rho_kg_m3 * displaced_volume_m3 * beam_m * beam_m);
}

LewisCoefficients lewis_coefficients(double h0, double sigma) {
  // Journee & Massie (2001), Offshore Hydromechanics, eqs. 3.75-3.77 (closed form for a3, a1).
  const double q = (h0 - 1.0) / (h0 + 1.0);
  const double c1 = 3.0 + 4.0 * sigma / pi + (1.0 - 4.0 * sigma / pi) * q * q;
  const double a3 = (-c1 + 3.0 + std::sqrt(std::max(0.0, 9.0 - 2.0 * c1))) / c1;
  const double a1 = (1.0 + a3) * q;
  return {a1, a3};
}

double barge_eddy_b2_per_length(double beam_m, double draught_m, double og_m, double rho_kg_m3) {
  const double h0 = beam_m / (2.0 * draught_m);
  const double x = 1.0 - og_m / draught_m;
  // (2/pi) / (8/(3 pi)) = 3/4
  return 0.75 * rho_kg_m3 * std::pow(draught_m, 4) * (h0 * h0 + x) * (h0 * h0 + x * x);
}

RollDampingResult ikeda_roll_damping(const IkedaHull& hull, double phi_a, double w, double wave_b44,
                                     const FluidOptions& fluid) {
  require_valid_arguments(hull, phi_a, w);
  const double rho = fluid.rho_kg_m3;
  const double L = hull.length_m, B = hull.beam_m, d = hull.draught_m, cb = hull.block_coefficient;
  const double og = hull.og_m;
  const double volume = L * B * d * cb;
  const double hat = b44_hat_factor(B, volume, fluid);

  RollDampingResult result;
  result.method = "ikeda";
  result.roll_amplitude_rad = phi_a;
  result.omega_rad_s = w;

  // Friction: Kato (1958) as used by Ikeda (Himeno 1981 eqs. 7-9; ITTC 2.2.3). Laminar-dominated,
  // hence nearly linear; reported as linear at the amplitude and frequency asked.
  const double sf = L * (1.7 * d + cb * B);
  const double rf = ((0.887 + 0.145 * cb) * (sf / L) - 2.0 * og) / pi;
  const double rn = 0.512 * std::pow(rf * phi_a, 2) * w / fluid.kinematic_viscosity_m2_s;
  const double cf = 1.328 * std::pow(rn, -0.5) + 0.014 * std::pow(rn, -0.114);
  const double b_friction = 4.0 / (3.0 * pi) * rho * sf * std::pow(rf, 3) * w * phi_a * cf;
  result.components.push_back(make_component("friction", b_friction, 0.0, phi_a, w, hat));

  // Sections: given, or the prismatic stand-in.
  std::vector<HullSection> sections = hull.sections;
  if (sections.empty()) {
    HullSection mid;
    mid.strip_length_m = L * cb / hull.midship_coefficient;
    mid.beam_m = B;
    mid.draught_m = d;
    mid.area_m2 = hull.midship_coefficient * B * d;
    mid.sharp_cornered = hull.sharp_cornered;
    sections.push_back(mid);
    result.warnings.push_back(fmt::format(
        "no hull sections given: eddy damping from the midship section over L Cb / Cm = {:.4g} m (prismatic "
        "hull), which overestimates the eddy damping of fine ends",
        mid.strip_length_m));
  }

  // Eddy: per section, Ikeda (1978) or, for sharp corners, Ikeda's barge formula (1993).
  double eddy_b2 = 0.0;
  for (const auto& s : sections) {
    if (!(s.strip_length_m > 0.0) || !(s.beam_m > 0.0) || !(s.draught_m > 0.0) || !(s.area_m2 > 0.0)) continue;
    const bool sharp = s.sharp_cornered || hull.sharp_cornered;
    const double per_length =
        sharp ? barge_eddy_b2_per_length(s.beam_m, s.draught_m, og, rho) : ship_section_eddy_b2(s, og, rho);
    eddy_b2 += per_length * s.strip_length_m;
  }
  result.components.push_back(make_component("eddy", 0.0, eddy_b2, phi_a, w, hat));

  // Bilge keels: normal force and hull pressure (Ikeda et al. 1977; Himeno 1981 eqs. 46-60),
  // on the midship section, times the bilge keel length. The drag coefficient
  // C_D = 22.5 bBK / (pi r phi_a f) + 2.4 has a part inversely proportional to phi_a, which gives
  // a LINEAR damping term; the rest is quadratic. The same holds for C_p-.
  double bk_normal_b1 = 0.0, bk_normal_b2 = 0.0, bk_pressure_b1 = 0.0, bk_pressure_b2 = 0.0;
  const double lbk = hull.bilge_keels.length_m;
  const double bbk = hull.bilge_keels.height_m;
  if (lbk > 0.0 && bbk > 0.0) {
    const double sigma = std::min(hull.midship_coefficient, 0.999999);
    const double h0 = B / (2.0 * d);
    const double r_bilge = bilge_radius(B, d, sigma);
    const double f = 1.0 + 0.3 * std::exp(-160.0 * (1.0 - sigma));
    const double r = d * std::sqrt(std::pow(h0 - 0.293 * r_bilge / d, 2) + std::pow(1.0 - og / d - 0.293 * r_bilge / d, 2));
    // Normal force: B_N' = (8/(3 pi)) rho r^3 bBK w phi_a f^2 C_D.
    bk_normal_b1 = eq_factor * rho * std::pow(r, 3) * bbk * w * f * f * 22.5 * bbk / (pi * r * f);
    bk_normal_b2 = rho * std::pow(r, 3) * bbk * f * f * 2.4;
    // Hull pressure: B_H' = (4/(3 pi)) rho r^2 d^2 w phi_a f^2 (-A C_p- + B C_p+).
    const double s0 = 0.3 * pi * f * r * phi_a + 1.95 * bbk;
    const double m1 = r_bilge / d, m2 = og / d, m3 = 1.0 - m1 - m2, m4 = h0 - m1;
    const double den = (h0 - 0.215 * m1) * (1.0 - 0.215 * m1);
    const double m5 = (0.414 * h0 + 0.0651 * m1 * m1 - (0.382 * h0 + 0.0106) * m1) / den;
    const double m6 = (0.414 * h0 + 0.0651 * m1 * m1 - (0.382 + 0.0106 * h0) * m1) / den;
    double m7 = 0.0, m8 = 0.0;
    if (s0 > 0.25 * pi * r_bilge) {
      m7 = s0 / d - 0.25 * pi * m1;
      m8 = m7 + 0.414 * m1;
    } else {
      m7 = 0.0;
      m8 = m7 + std::sqrt(2.0) * (1.0 - std::cos(r_bilge > 0.0 ? s0 / r_bilge : 0.0)) * m1;
    }
    const double a_int = (m3 + m4) * m8 - m7 * m7;
    const double b_int = std::pow(m4, 3) / (3.0 * (h0 - 0.215 * m1)) +
                         std::pow(1.0 - m1, 2) * (2.0 * m3 - m2) / (6.0 * (1.0 - 0.215 * m1)) + m1 * (m3 * m5 + m4 * m6);
    const double common = 4.0 / (3.0 * pi) * rho * r * r * d * d * w * f * f;
    bk_pressure_b1 = common * a_int * 22.5 * bbk / (pi * r * f);
    bk_pressure_b2 = 0.5 * rho * r * r * d * d * f * f * 1.2 * (a_int + b_int);
    bk_normal_b1 *= lbk;
    bk_normal_b2 *= lbk;
    bk_pressure_b1 *= lbk;
    bk_pressure_b2 *= lbk;
  }
  result.components.push_back(make_component("bilge_keel_normal", bk_normal_b1, bk_normal_b2, phi_a, w, hat));
  result.components.push_back(
      make_component("bilge_keel_hull_pressure", bk_pressure_b1, bk_pressure_b2, phi_a, w, hat));
  result.components.push_back(make_component("wave", wave_b44, 0.0, phi_a, w, hat));
  result.total = sum_components(result.components);
  return result;
}

SimplifiedIkedaInput simplified_input(const IkedaHull& hull) {
  SimplifiedIkedaInput s;
  s.length_m = hull.length_m;
  s.beam_m = hull.beam_m;
  s.draught_m = hull.draught_m;
  s.block_coefficient = hull.block_coefficient;
  s.midship_coefficient = hull.midship_coefficient;
  s.og_m = hull.og_m;
  s.bilge_keels = hull.bilge_keels;
  return s;
}

RollDampingResult simplified_ikeda_roll_damping(const SimplifiedIkedaInput& hull, double phi_a, double w,
                                                const FluidOptions& fluid) {
  require_valid_arguments(hull, phi_a, w);
  const double rho = fluid.rho_kg_m3, g = fluid.g_m_s2;
  const double L = hull.length_m, B = hull.beam_m, d = hull.draught_m;
  const double cb = hull.block_coefficient, cm = hull.midship_coefficient;
  const double bd = B / d, ogd = hull.og_m / d;
  const double lbkl = hull.bilge_keels.length_m / L, bbkb = hull.bilge_keels.height_m / B;
  const double w_hat = w * std::sqrt(B / (2.0 * g));
  const double phi_deg = phi_a * 180.0 / pi;
  const double tw = 2.0 * pi / w;
  const double volume = L * B * d * cb;
  const double hat = b44_hat_factor(B, volume, fluid);
  // hat * nd = 1: B44 = b44_hat / hat.

  RollDampingResult result;
  result.method = "simplified-ikeda";
  result.roll_amplitude_rad = phi_a;
  result.omega_rad_s = w;
  check_range(result.warnings, "Cb", cb, 0.5, 0.85);
  check_range(result.warnings, "B/d", bd, 2.5, 4.5);
  check_range(result.warnings, "OG/d", ogd, -1.5, 0.2);
  check_range(result.warnings, "Cm", cm, 0.9, 0.99);
  if (lbkl > 0.0) {
    check_range(result.warnings, "bBK/B", bbkb, 0.01, 0.06);
    check_range(result.warnings, "lBK/L", lbkl, 0.05, 0.4);
  }
  check_range(result.warnings, "w_hat", w_hat, 0.0, 1.0);

  // Friction (Kawahara et al., from Kato/Ikeda with S_F = L (1.75 d + Cb B)), laminar C_F.
  const double rf = d * ((0.887 + 0.145 * cb) * (1.7 + cb * bd) - 2.0 * ogd) / pi;
  const double sf = L * (1.75 * d + cb * B);
  const double cf = 1.328 * std::pow(3.22 * rf * rf * phi_a * phi_a / (tw * fluid.kinematic_viscosity_m2_s), -0.5);
  const double bf = 4.0 / (3.0 * pi) * rho * sf * std::pow(rf, 3) * phi_a * w * cf;
  const double bf_hat = bf / (rho * L * B * B * B * d * cb) * std::sqrt(B / (2.0 * g));

  // Wave (regression in B/d, Cb, Cm, 1 - OG/d, w_hat).
  const double x1 = bd, x2 = cb, x3 = cm, x4 = 1.0 - ogd, x5 = w_hat;
  const double a111 = poly(x1, {-0.002222, 0.040871, -0.286866, 0.599424});
  const double a112 = poly(x1, {0.010185, -0.161176, 0.904989, -1.641389});
  const double a113 = poly(x1, {-0.015422, 0.220371, -1.084987, 1.834167});
  const double a121 = poly(x1, {-0.0628667, 0.4989259, 0.52735, -10.7918672, 16.616327});
  const double a122 = poly(x1, {0.1140667, -0.8108963, -2.2186833, 25.1269741, -37.7729778});
  const double a123 = poly(x1, {-0.0589333, 0.2639704, 3.1949667, -21.8126569, 31.4113508});
  const double a124 = poly(x1, {0.0107667, 0.0018704, -1.2494083, 6.9427931, -10.2018992});
  const double a131 = poly(x1, {0.192207, -2.787462, 12.507855, -14.764856});
  const double a132 = poly(x1, {-0.350563, 5.222348, -23.974852, 29.007851});
  const double a133 = poly(x1, {0.237096, -3.535062, 16.368376, -20.539908});
  const double a134 = poly(x1, {-0.067119, 0.966362, -4.407535, 5.894703});
  const double a11 = poly(x2, {a111, a112, a113});
  const double a12 = poly(x2, {a121, a122, a123, a124});
  const double a13 = poly(x2, {a131, a132, a133, a134});
  const double aa111 = poly(x1, {17.945, -166.294, 489.799, -493.142});
  const double aa112 = poly(x1, {-25.507, 236.275, -698.683, 701.494});
  const double aa113 = poly(x1, {9.077, -84.332, 249.983, -250.787});
  const double aa121 = poly(x1, {-16.872, 156.399, -460.689, 463.848});
  const double aa122 = poly(x1, {24.015, -222.507, 658.027, -660.665});
  const double aa123 = poly(x1, {-8.56, 79.549, -235.827, 236.579});
  const double aa11 = poly(x2, {aa111, aa112, aa113});
  const double aa12 = poly(x2, {aa121, aa122, aa123});
  const double aa1 = (aa11 * x3 + aa12) * (1.0 - x4) + 1.0;
  const double a1 = poly(x4, {a11, a12, a13}) * aa1;
  const double a2 = poly(x4, {-1.402, 7.189, -10.993, 9.45});
  const double a31 = poly(x2, {-7686.0287, 30131.5678, -49048.9664, 42480.7709, -20665.147, 5355.2035, -577.8827});
  const double a32 = poly(x2, {61639.9103, -241201.0598, 392579.5937, -340629.4699, 166348.6917, -43358.7938, 4714.7918});
  const double a33 =
      poly(x2, {-130677.4903, 507996.2604, -826728.7127, 722677.104, -358360.7392, 95501.4948, -10682.8619});
  const double a34 =
      poly(x2, {-110034.6584, 446051.22, -724186.4643, 599411.9264, -264294.7189, 58039.7328, -4774.6414});
  const double a35 =
      poly(x2, {709672.0656, -2803850.2395, 4553780.5017, -3888378.9905, 1839829.259, -457313.6939, 46600.823});
  const double a36 =
      poly(x2, {-822735.9289, 3238899.7308, -5256636.5472, 4500543.147, -2143487.3508, 538548.1194, -55751.1528});
  const double a37 =
      poly(x2, {299122.8727, -1175773.1606, 1907356.1357, -1634256.8172, 780020.9393, -196679.7143, 20467.0904});
  const double aa311 = poly(x2, {-17.102, 41.495, -33.234, 8.8007}) * x4 + poly(x2, {36.566, -89.203, 71.8, -18.108});
  const double aa31 = poly(x1, {-0.3767, 3.39, -10.356, 11.588}) * aa311;
  const double aa32 = poly(x1, {-0.0727, 0.7, -1.2818});
  const double xx4 = x4 - aa32;
  const double aa3 =
      aa31 * (poly(xx4, {-1.05584, 12.688, -63.70534, 172.84571, -274.05701, 257.68705, -141.40915, 44.13177, -7.1654,
                         0.0}) +
              poly(x1, {-0.0495, 0.4518, -0.61655}));
  const double a3 = poly(x4, {a31, a32, a33, a34, a35, a36, a37}) + aa3;
  const double bw_hat = a1 / x5 * std::exp(-a2 * std::pow(std::log(x5) - a3, 2) / 1.44);

  // Eddy: proportional to w_hat phi_a, hence exactly quadratic.
  const double fe1 = (-0.0182 * cb + 0.0155) * std::pow(bd - 1.8, 3);
  const double fe2 = poly(cb, {-79.414, 215.695, -215.883, 93.894, -14.848});
  const double ae = fe1 + fe2;
  const double be1 = (3.98 * cb - 5.1525) * (-0.2 * bd + 1.6) * ogd *
                     ((0.9717 * cb * cb - 1.55 * cb + 0.723) * ogd + 0.04567 * cb + 0.9408);
  const double be2 = (0.25 * ogd + 0.95) * ogd + poly(cb, {-219.2, 443.7, -283.3, 59.6});
  const double be3 = -15.0 * cb * bd + 46.5 * cb + 11.2 * bd - 28.6;
  const double cr = ae * std::exp(be1 + be2 * std::pow(cm, be3));
  const double be_hat = 4.0 * w_hat * phi_a / (3.0 * pi * cb * std::pow(bd, 3)) * cr;

  // Bilge keels.
  double bbk_hat = 0.0;
  if (lbkl > 0.0 && bbkb > 0.0) {
    const double fbk1 = (-0.3651 * cb + 0.3907) * std::pow(bd - 2.83, 2) - 2.21 * cb + 2.632;
    const double fbk2 = 0.00255 * phi_deg * phi_deg + 0.122 * phi_deg + 0.4794;
    const double fbk3 = (-0.8913 * bbkb * bbkb - 0.0733 * bbkb) * lbkl * lbkl +
                        (5.2857 * bbkb * bbkb - 0.01185 * bbkb + 0.00189) * lbkl;
    const double abk = fbk1 * fbk2 * fbk3;
    const double bbk1 = (5.0 * bbkb + 0.3 * bd - 0.2 * lbkl + 0.00125 * phi_deg * phi_deg - 0.0425 * phi_deg - 1.86) * ogd;
    const double bbk2 = -15.0 * bbkb + 1.2 * cb - 0.1 * bd - 0.0657 * ogd * ogd + 0.0586 * ogd + 1.6164;
    const double bbk3 = 2.5 * ogd + 15.75;
    bbk_hat = abk * std::exp(bbk1 + bbk2 * std::pow(cm, bbk3)) * w_hat;
    result.warnings.push_back(
        "simplified Ikeda: the bilge keel component is treated as quadratic at the amplitude asked (its "
        "regression is not exactly proportional to phi_a); re-evaluate it at the amplitude of use");
  }

  auto dimensional = [&](double value_hat) { return value_hat / hat; };
  auto add = [&](const char* name, double value_hat, bool quadratic) {
    const double b = dimensional(value_hat);
    DampingComponent c = quadratic ? make_component(name, 0.0, b / (eq_factor * w * phi_a), phi_a, w, hat)
                                   : make_component(name, b, 0.0, phi_a, w, hat);
    c.b44_hat = value_hat;  // exactly the regression value (no round trip)
    result.components.push_back(c);
  };
  add("friction", bf_hat, false);
  add("wave", bw_hat, false);
  add("eddy", be_hat, true);
  add("bilge_keel", bbk_hat, true);
  result.total = sum_components(result.components);
  return result;
}

}  // namespace workability::response::roll
