// Equivalent linearisation of a nonlinear roll damping moment
//   M_d = B1 phidot + B2 phidot |phidot| + B3 phidot^3
// by a linear B_eq phidot (docs/method.md section 2):
//  - regular motion phi = phi_a sin(w t): equal energy dissipated per cycle,
//      B_eq = B1 + 8/(3 pi) w phi_a B2 + 3/4 w^2 phi_a^2 B3;
//  - Gaussian roll velocity of standard deviation sigma (stochastic linearisation, minimum mean
//    square error, Roberts & Spanos 1990): B_eq = B1 + sqrt(8/pi) sigma B2 + 3 sigma^2 B3.
#pragma once

namespace workability::response::roll {

/// The nonlinear damping law.
struct NonlinearDamping {
  double b1 = 0.0;  ///< [N m s/rad]
  double b2 = 0.0;  ///< [N m s^2/rad^2]
  double b3 = 0.0;  ///< [N m s^3/rad^3]
  /// The moment at roll velocity v [rad/s].
  [[nodiscard]] double moment(double v) const;
};

/// Regular motion of amplitude phi_a [rad] at w [rad/s].
[[nodiscard]] double equivalent_damping_regular(const NonlinearDamping& d, double phi_a_rad, double omega_rad_s);

/// Gaussian roll velocity with standard deviation sigma_v [rad/s].
[[nodiscard]] double equivalent_damping_stochastic(const NonlinearDamping& d, double sigma_velocity_rad_s);

}  // namespace workability::response::roll
