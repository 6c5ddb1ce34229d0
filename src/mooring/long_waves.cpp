#include "mooring/long_waves.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "waves/dispersion.hpp"

namespace workability::mooring {

namespace {
/// Both parts of Hasselmann's (1962) second-order interaction for the difference of two
/// components whose directions differ by `angle`, written with the second frequency negative
/// (w2 -> -w2, k2 -> -k2), his eq. (4.2) to (4.4) with the surface relations of his eq. (1.26):
/// the elevation is the potential's part (-1/g dphi2/dt) plus the quadratic part of the
/// free-surface condition.
BoundWaveCoefficients interaction(double w1, double w2_positive, double h, double g, double angle = 0.0) {
  const double k1 = waves::wave_number(w1, h, g), k2 = waves::wave_number(w2_positive, h, g);
  const double w2 = -w2_positive;
  const double cos_angle = std::cos(angle);
  const double dot = -k1 * k2 * cos_angle;  // k1 . (-k2)
  const double dw = w1 + w2;                // the difference frequency, > 0
  const double dk = std::sqrt(std::max(k1 * k1 + k2 * k2 - 2.0 * k1 * k2 * cos_angle, 0.0));  // |k1 - k2|
  const double sech2_1 = 1.0 / std::pow(std::cosh(std::min(k1 * h, 300.0)), 2);
  const double sech2_2 = 1.0 / std::pow(std::cosh(std::min(k2 * h, 300.0)), 2);
  const double dp = dw * ((w1 * w2) * (w1 * w2) / (g * g) - dot) - 0.5 * (w1 * k2 * k2 * sech2_2 + w2 * k1 * k1 * sech2_1);
  const double resonance = g * dk * std::tanh(dk * h) - dw * dw;  // > 0: the bound wave is slower than a free one
  BoundWaveCoefficients c;
  c.pressure_head = dp * g * dw / (w1 * w2) / resonance;
  const double quadratic = -g * dot / (2.0 * w1 * w2) + 0.5 * (w1 * w1 + w1 * w2 + w2 * w2) / g;
  c.elevation = c.pressure_head + quadratic;
  return c;
}

double sinc(double z) { return std::abs(z) < 1e-6 ? 1.0 - z * z / 6.0 : std::sin(z) / z; }
/// (sin z - z cos z) / z^2, ~ z / 3 for small z: the first moment of e^{-i q x} over the length.
double first_moment(double z) { return std::abs(z) < 1e-3 ? z / 3.0 - z * z * z / 30.0 : (std::sin(z) - z * std::cos(z)) / (z * z); }
}  // namespace

BoundWaveCoefficients bound_wave_coefficients(double w1, double w2, double h, double g, double angle_rad) {
  if (!(w1 > w2) || !(w2 > 0.0) || !(h > 0.0))
    throw std::invalid_argument("bound_wave_coefficients: need w1 > w2 > 0 and depth > 0");
  return interaction(w1, w2, h, g, angle_rad);
}

double narrow_band_set_down(double omega, double h, double g) {
  const double k = waves::wave_number(omega, h, g);
  const double c = omega / k, cg = waves::group_velocity(omega, h, g);
  return -g * (2.0 * cg / c - 0.5) / (g * h - cg * cg);
}

LongWaveBody long_wave_body(const hydro::HydroDB& db) {
  LongWaveBody b;
  b.rho = db.rho_kg_m3;
  b.g = db.g_m_s2;
  const double volume = db.displaced_volume_m3 > 0.0 ? db.displaced_volume_m3 : db.mass(0, 0) / db.rho_kg_m3;
  const double c33 = db.hydrostatic_stiffness(2, 2);
  if (!(volume > 0.0) || !(c33 > 0.0) || db.added_mass.empty())
    throw std::invalid_argument("long-wave force: the database needs a displaced volume, heave stiffness and added mass");
  b.displaced_mass_kg = db.rho_kg_m3 * volume;
  const hydro::Matrix6& a = db.added_mass_zero ? *db.added_mass_zero : db.added_mass.front();
  b.added_mass_surge_kg = a(0, 0);
  b.added_mass_sway_kg = a(1, 1);
  // m z_G from the rigid-body mass matrix about the reference point (M15 = m z_G): the weight's
  // part of C44 and C55 does not come from the pressure.
  const double weight_moment = db.g_m_s2 * db.mass(0, 4);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) b.head_stiffness(r, c) = db.hydrostatic_stiffness(2 + r, 2 + c);
  b.head_stiffness(1, 1) += weight_moment;
  b.head_stiffness(2, 2) += weight_moment;
  b.length_m = std::sqrt(12.0 * std::max(b.head_stiffness(2, 2), 0.0) / c33);
  // M35 = -m x_G (the heave-pitch coupling; WAMIT's .frc leaves M26 empty); afloat, x_B = x_G.
  b.centre_x_m = db.mass(0, 0) > 0.0 ? -db.mass(2, 4) / db.mass(0, 0) : 0.0;
  return b;
}

hydro::ComplexVector6 long_wave_force(const LongWaveBody& b, double kx, double ky) {
  // Pressure head P e^{i(w t - kx x - ky y)}, hydrostatic over the draught (k h small). The
  // fluid's horizontal acceleration is -g grad(P): i g (kx, ky) P. On a prismatic body of
  // length L each section feels its own phase: the forces carry sinc(kx L / 2), the pitch and
  // yaw moments the first moment over the length (docs/mooring.md, "The force of a long wave").
  using C = std::complex<double>;
  const C i(0.0, 1.0);
  const double z = 0.5 * kx * b.length_m;
  const double s = sinc(z);
  hydro::ComplexVector6 f;
  // The displaced volume is a prism about the centre of buoyancy x_c: its forces carry the phase
  // there, and the sway force an arm x_c in yaw.
  const C at_centre = std::polar(1.0, -kx * b.centre_x_m);
  f(0) = (b.displaced_mass_kg + b.added_mass_surge_kg) * i * b.g * kx * s * at_centre;
  f(1) = (b.displaced_mass_kg + b.added_mass_sway_kg) * i * b.g * ky * s * at_centre;
  // Heave, roll and pitch: the surface under the ship displaced as a body would be, heave P,
  // roll dP/dy, pitch -dP/dx, with the lengthwise phase on the heave and roll columns
  // (sinc) and on the pitch column (the first moment over the length: 3 first_moment(z) / z,
  // 1 as z -> 0).
  const double pitch_factor = std::abs(z) < 1e-9 ? 1.0 : 3.0 * first_moment(z) / z;
  const C surface[3] = {s, -i * ky * s, i * kx * pitch_factor};
  for (int r = 0; r < 3; ++r) {
    f(2 + r) = 0.0;
    for (int c = 0; c < 3; ++c) f(2 + r) += b.head_stiffness(r, c) * surface[c];
  }
  f(5) = (b.displaced_mass_kg + b.added_mass_sway_kg) * b.g * ky * (0.5 * b.length_m * first_moment(z) + i * b.centre_x_m * s) *
         at_centre;
  return f;
}

std::vector<SlowComponent> bound_long_waves(const LongWaveBody& body, const std::vector<double>& omega,
                                            const std::vector<double>& amplitude, const std::vector<double>& phase,
                                            const std::vector<double>& heading_rad, double depth_m, const BoundWaveOptions& o) {
  if (omega.size() != amplitude.size() || omega.size() != phase.size() ||
      (heading_rad.size() != 1 && heading_rad.size() != omega.size()))
    throw std::invalid_argument("bound_long_waves: omega, amplitude, phase and heading differ in size");
  auto heading = [&](std::size_t c) { return heading_rad.size() == 1 ? heading_rad[0] : heading_rad[c]; };
  struct Pair {
    std::size_t hi, lo;
    double head;
  };
  std::vector<Pair> pairs;
  double largest = 0.0;
  for (std::size_t i = 0; i < omega.size(); ++i)
    for (std::size_t l = 0; l < omega.size(); ++l) {
      const double dw = omega[i] - omega[l];
      if (!(dw > 0.0) || dw > o.omega_max_rad_s || amplitude[i] == 0.0 || amplitude[l] == 0.0) continue;
      const double head =
          interaction(omega[i], omega[l], depth_m, body.g, heading(i) - heading(l)).pressure_head * amplitude[i] * amplitude[l];
      largest = std::max(largest, std::abs(head));
      pairs.push_back({i, l, head});
    }
  std::vector<SlowComponent> out;
  for (const Pair& p : pairs) {
    if (std::abs(p.head) < o.relative_cutoff * largest) continue;
    // The bound wave's wave vector: k1 - k2, each along its own component's direction.
    const double k1 = waves::wave_number(omega[p.hi], depth_m, body.g), k2 = waves::wave_number(omega[p.lo], depth_m, body.g);
    const double kx = k1 * std::cos(heading(p.hi)) - k2 * std::cos(heading(p.lo));
    const double ky = k1 * std::sin(heading(p.hi)) - k2 * std::sin(heading(p.lo));
    SlowComponent c;
    c.omega_rad_s = omega[p.hi] - omega[p.lo];
    c.force = long_wave_force(body, kx, ky) * std::polar(p.head, phase[p.hi] - phase[p.lo]);
    out.push_back(c);
  }
  return out;
}

std::vector<BoundElevation> bound_elevation(const std::vector<double>& omega, const std::vector<double>& amplitude,
                                            const std::vector<double>& phase, double depth_m, double omega_max) {
  std::vector<BoundElevation> out;
  for (std::size_t i = 0; i < omega.size(); ++i)
    for (std::size_t l = 0; l < omega.size(); ++l) {
      const double dw = omega[i] - omega[l];
      if (!(dw > 0.0) || dw > omega_max) continue;
      const double d = interaction(omega[i], omega[l], depth_m, 9.81).elevation;
      out.push_back({dw, std::polar(d * amplitude[i] * amplitude[l], phase[i] - phase[l])});
    }
  return out;
}

std::vector<SlowComponent> free_long_waves(const LongWaveBody& body, const LongWaveSpectrum& s, double depth_m,
                                           unsigned seed) {
  const auto& f = s.frequency_hz;
  if (f.size() < 2 || f.size() != s.density_m2_per_hz.size() || s.components == 0)
    throw std::invalid_argument("free_long_waves: need two or more frequencies with a density each and a component count");
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> phase(0.0, 2.0 * std::numbers::pi), jitter(-0.4, 0.4);
  const double df = (f.back() - f.front()) / static_cast<double>(s.components);
  const double cx = std::cos(s.heading_rad), cy = std::sin(s.heading_rad);
  std::vector<SlowComponent> out;
  for (std::size_t c = 0; c < s.components; ++c) {
    const double fc = f.front() + df * (static_cast<double>(c) + 0.5 + jitter(rng));
    const auto it = std::upper_bound(f.begin(), f.end(), fc);
    const std::size_t j = std::clamp<std::size_t>(static_cast<std::size_t>(it - f.begin()), 1, f.size() - 1);
    const double t = (fc - f[j - 1]) / (f[j] - f[j - 1]);
    const double density = (1.0 - t) * s.density_m2_per_hz[j - 1] + t * s.density_m2_per_hz[j];
    const double amplitude = std::sqrt(2.0 * std::max(density, 0.0) * df);  // S(f) df = S(w) dw
    const double w = 2.0 * std::numbers::pi * fc;
    const double k = waves::wave_number(w, depth_m, body.g);
    SlowComponent sc;
    sc.omega_rad_s = w;
    sc.force = long_wave_force(body, k * cx, k * cy) * std::polar(amplitude, phase(rng));
    out.push_back(sc);
  }
  return out;
}

}  // namespace workability::mooring
