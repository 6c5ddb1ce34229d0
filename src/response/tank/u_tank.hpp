// U-tube anti-roll tank as an extra degree of freedom coupled to roll (Stigter 1966; coefficients
// as in Holden, Perez & Fossen 2011, "A Lagrangian approach to nonlinear modeling of anti-roll
// tanks", Ocean Engineering 38; docs/method.md section 2).
//
// Two wing tanks of width b_r (athwartships) and length t (fore-aft), centre distance W, joined by
// a duct of height h_d; fluid height h0 above the duct; the duct lies z_d below the roll axis.
// tau is the tank fluid angle (the angle of the line joining the two free surfaces, relative to
// the ship; statically tau = phi). With Q = rho_t b_r W^2 t / 2:
//     a_phi = Q (z_d + h0),  c_phi = Q g,  a_tau = Q (W b_r / (2 h_d) + h0),  c_tau = Q g,
//     b_tau = Q mu b_r (W / (2 h_d^2) + h0 / b_r)                        (linear duct loss)
//   tank:  a_tau tau'' + b_tau tau' + c_tau tau = a_phi phi'' + c_phi phi
//   roll:  ... = M_wave + a_phi tau'' + c_phi tau
// Frequency domain (e^{+iwt}): the roll diagonal gains -K_t(w),
//     K_t(w) = (c_phi - w^2 a_phi)^2 / (c_tau - w^2 a_tau + i w b_tau),  K_t(0) = Q g.
// Quadratic duct loss (our addition): a pressure loss dp = 1/2 rho_t K v_d |v_d| at the duct
// velocity v_d = W b_r tau' / (2 h_d) gives the term b_tau2 tau'|tau'| with
//     b_tau2 = rho_t K t b_r^3 W^3 / (16 h_d^2) = Q K b_r^2 W / (8 h_d^2)
// (virtual work of dp over the volume flux t b_r W tau' / 2). It is linearised by the caller
// (regular or stochastic, equivalent_linearisation.hpp).
#pragma once

#include <complex>
#include <string>
#include <vector>

namespace workability::response::tank {

/// Tank geometry and fluid. Values are validated by validate().
struct UTankGeometry {
  double wing_tank_width_m = 0.0;     ///< b_r
  double tank_length_m = 0.0;         ///< t, fore-aft
  double duct_height_m = 0.0;         ///< h_d
  double centre_distance_m = 0.0;     ///< W, between the wing-tank centres
  double fluid_height_m = 0.0;        ///< h0, above the duct top
  double wing_tank_height_m = 0.0;    ///< height of the wing tanks above the duct top (for overflow)
  double duct_depth_below_roll_axis_m = 0.0;  ///< z_d (> 0 when the duct is below the roll axis)
  double fluid_density_kg_m3 = 1025.0;
  double linear_loss_mu_1_s = 0.0;    ///< mu of Holden et al. [1/s], >= 0
  double quadratic_loss_coefficient = 0.0;  ///< K of dp = 1/2 rho K v_d |v_d|, >= 0
};

/// Messages naming field, value and rule; empty when the geometry is usable.
[[nodiscard]] std::vector<std::string> validate(const UTankGeometry& geometry);

/// Coefficients of the tank equation (per radian of tau and phi).
struct UTankCoefficients {
  double q_kg_m = 0.0;        ///< Q = rho_t b_r W^2 t / 2
  double a_phi = 0.0;         ///< [kg m^2]
  double c_phi = 0.0;         ///< [N m]
  double a_tau = 0.0;         ///< [kg m^2]
  double b_tau = 0.0;         ///< linear [N m s]
  double b_tau2 = 0.0;        ///< quadratic [N m s^2]
  double c_tau = 0.0;         ///< [N m]
};

[[nodiscard]] UTankCoefficients tank_coefficients(const UTankGeometry& geometry, double g_m_s2 = 9.80665);

/// Tank natural frequency w_tau = sqrt(c_tau / a_tau) = sqrt(g / (h0 + W b_r / (2 h_d))) [rad/s].
[[nodiscard]] double tank_natural_frequency(const UTankGeometry& geometry, double g_m_s2 = 9.80665);

/// K_t(w) [N m/rad] with the tank damping b_tau_eq (linear plus linearised quadratic loss).
[[nodiscard]] std::complex<double> tank_roll_impedance(const UTankCoefficients& c, double omega_rad_s,
                                                       double b_tau_eq);

/// tau / phi at w: (c_phi - w^2 a_phi) / (c_tau - w^2 a_tau + i w b_tau_eq).
[[nodiscard]] std::complex<double> tank_angle_per_roll(const UTankCoefficients& c, double omega_rad_s,
                                                       double b_tau_eq);

/// Static loss of metacentric height: K_t(0) / (rho g V) = Q / (rho V) [m], V the ship's
/// displaced volume and rho the sea water density.
[[nodiscard]] double static_gm_loss_m(const UTankGeometry& geometry, double displaced_volume_m3,
                                      double rho_sea_kg_m3);

/// Largest tank fluid angle before a wing tank runs dry (level down to the duct top) or
/// overflows (level up to the tank top): 2 min(h0, H - h0) / W [rad].
[[nodiscard]] double tank_angle_limit_rad(const UTankGeometry& geometry);

}  // namespace workability::response::tank
