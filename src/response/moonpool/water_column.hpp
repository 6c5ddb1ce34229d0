// The moonpool water column as a one-degree-of-freedom oscillator (after Aalbers 1984, "The
// water motions in a moonpool", Ocean Engineering 11(6); structure in docs/method.md section 2).
//
// Unknown h(t): water surface in the moonpool relative to the ship, positive up. Ship
// vertical motion at the moonpool z(t). The column reaches from the keel opening (depth T
// below the still waterline, moving with the ship) to the surface, so its length is T + h and
// its absolute surface elevation z + h. Newton for the column plus the outer water entrained
// at the opening (added mass a_h), both accelerating with the absolute acceleration z'' + h'':
//
//   m(h) (h'' + z'') + b1 h' + b2 h'|h'| + c (h + z) = F_wave(t)
//   m(h) = rho A (T + h) + a_h        (rho A T + a_h when variable_mass is off)
//   c    = rho g A                    (column weight against the keel's hydrostatic pressure
//                                      rho g (T - z): the net restoring force is -c (h + z))
//
// i.e. the docs/method.md form with coupling(z'', z', z) = m(h) z'' + c z. The damping acts on the
// flow through the keel opening, which is the relative velocity h'. F_wave is the undisturbed
// (Froude-Krylov) pressure of the incident wave over the keel opening unless the user gives a
// force: deep water, F = rho g A e^{-kT} P(k) e^{-i k (x cos(beta) + y sin(beta))} per unit
// wave amplitude, k = w^2 / g, with P the average of the plane wave over the opening
// (2 J1(kR)/(kR) for a circle; sinc products for a rectangle). e^{-kT} is the Smith effect.
// Diffraction by the hull is neglected (documented approximation, docs/formats/moonpool.md).
//
// Frequency domain (this header): the same equation, mass taken at h = 0, with the quadratic
// term replaced by its describing-function equivalent b_eq = b1 + (8 / (3 pi)) w |h_a| b2
// (equal energy dissipated per cycle, as for roll in docs/method.md).
#pragma once

#include <complex>

#include <Eigen/Dense>

#include "hydro/hydro_db.hpp"
#include "response/moonpool/moonpool.hpp"

namespace workability::response::moonpool {

/// Coefficients of the water-column equation, SI.
struct WaterColumn {
  double area_m2 = 0.0;          ///< A
  double draught_m = 0.0;        ///< T, column length at rest
  double added_mass_kg = 0.0;    ///< a_h
  double linear_damping = 0.0;   ///< b1 [N s/m]
  double quadratic_damping = 0.0;///< b2 [N s^2/m^2]
  double rho_kg_m3 = 1025.0;
  double g_m_s2 = 9.80665;
  /// true: m(h) = rho A (T + h) + a_h (docs/method.md); false: m = rho A T + a_h (linear inertia).
  bool variable_mass = true;

  [[nodiscard]] double mass_at_rest_kg() const { return rho_kg_m3 * area_m2 * draught_m + added_mass_kg; }
  [[nodiscard]] double mass_kg(double h) const {
    return variable_mass ? mass_at_rest_kg() + rho_kg_m3 * area_m2 * h : mass_at_rest_kg();
  }
  [[nodiscard]] double stiffness_n_m() const { return rho_kg_m3 * g_m_s2 * area_m2; }
  /// Undamped natural frequency at rest, sqrt(c / m(0)) [rad/s].
  [[nodiscard]] double natural_frequency_rad_s() const;
};

/// The column of a moonpool: b1 = 2 zeta sqrt(m c), b2 = rho A C / 2.
[[nodiscard]] WaterColumn make_water_column(const Moonpool& moonpool, double rho_kg_m3, double g_m_s2);

/// One regular wave acting on the column: all amplitudes complex, e^{+i w t}, phase relative
/// to the incident wave crest at the origin of the body frame, PER UNIT WAVE AMPLITUDE.
struct RegularWave {
  double omega_rad_s = 0.0;
  double amplitude_m = 1.0;                     ///< wave amplitude zeta_a [m], > 0
  std::complex<double> force_n_per_m{0.0, 0.0}; ///< F_wave / zeta_a [N/m]
  std::complex<double> ship_vertical_m_per_m{0.0, 0.0};  ///< z / zeta_a at the moonpool [m/m]
};

/// Undisturbed-pressure force on the keel opening per unit wave amplitude [N/m] (header text).
/// position_m: moonpool centre in the body frame; heading_rad: propagation direction beta.
[[nodiscard]] std::complex<double> keel_pressure_force(const Moonpool& moonpool, const WaterColumn& column,
                                                       const Eigen::Vector2d& position_m, double omega_rad_s,
                                                       double heading_rad);

/// Vertical motion at a point from six motion amplitudes: s = xi + theta x r (docs/method.md),
/// z = heave + roll * r_y - pitch * r_x, r = point - reference point.
[[nodiscard]] std::complex<double> vertical_motion_at(const hydro::ComplexVector6& motion,
                                                      const Eigen::Vector3d& point_m,
                                                      const Eigen::Vector3d& reference_point_m);

/// Linear frequency-domain solution with a given linear damping b [N s/m] (b replaces b1;
/// the quadratic term is not used): h / zeta_a = (F + (m w^2 - c) z) / (c - m w^2 + i w b).
[[nodiscard]] std::complex<double> linear_relative_motion(const WaterColumn& column, const RegularWave& wave,
                                                          double linear_damping);

struct EquivalentLinearResult {
  std::complex<double> relative_motion_m_per_m;  ///< h / zeta_a
  double equivalent_damping = 0.0;               ///< b_eq [N s/m] at the fixed point
  int iterations = 0;
  bool converged = false;
};
/// Fixed point of b_eq = b1 + (8/(3 pi)) w |h_a| b2 with h_a = zeta_a |h / zeta_a| (solved
/// as a scalar equation in |h_a| by bisection; converged when the relative change < 1e-12).
[[nodiscard]] EquivalentLinearResult equivalent_linear_relative_motion(const WaterColumn& column,
                                                                       const RegularWave& wave);

}  // namespace workability::response::moonpool
