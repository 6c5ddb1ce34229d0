// Motions at a point of the vessel from its six rigid-body RAOs (docs/method.md section 2).
//
// Small angles: the displacement of a point at r (body frame, relative to the RAO reference
// point) is s = xi + theta x r, i.e.
//   s_x = xi_1 + theta_5 r_z - theta_6 r_y,  s_y = xi_2 + theta_6 r_x - theta_4 r_z,
//   s_z = xi_3 + theta_4 r_y - theta_5 r_x.
// With e^{+iwt}: velocity i w s, acceleration -w^2 s.
// Transverse acceleration "felt" on board: what a deck-fixed accelerometer reads along the
// ship's y axis, the specific force f = a - g_vec with g_vec = (0, 0, -g) in earth axes. The
// ship's y axis rolled by theta_4 is (0, cos theta_4, sin theta_4), so f_y = a_y + g theta_4
// to first order. Reports say which one they give.
// Relative vertical motion: the undisturbed deep-water wave elevation at the point,
// eta = exp(-i k (x cos beta + y sin beta)) per unit amplitude (k = w^2 / g, crest at the
// origin at t = 0), minus the point's vertical motion: r = eta - s_z (positive: water up).
#pragma once

#include <complex>

#include <Eigen/Dense>

#include "hydro/hydro_db.hpp"

namespace workability::response {

using ComplexVector3 = Eigen::Matrix<std::complex<double>, 3, 1>;

/// s = xi + theta x r per unit wave amplitude [m/m]; r relative to the reference point [m].
[[nodiscard]] ComplexVector3 point_displacement(const hydro::ComplexVector6& rao, const Eigen::Vector3d& r);
/// i w s [m/s per m].
[[nodiscard]] ComplexVector3 point_velocity(const hydro::ComplexVector6& rao, const Eigen::Vector3d& r, double omega_rad_s);
/// -w^2 s [m/s^2 per m].
[[nodiscard]] ComplexVector3 point_acceleration(const hydro::ComplexVector6& rao, const Eigen::Vector3d& r,
                                                double omega_rad_s);
/// a_y + g theta_4 [m/s^2 per m]: the transverse acceleration including the gravity component.
[[nodiscard]] std::complex<double> transverse_acceleration_with_gravity(const hydro::ComplexVector6& rao,
                                                                        const Eigen::Vector3d& r, double omega_rad_s,
                                                                        double g_m_s2);
/// eta - s_z at a point with body-frame horizontal position (x, y) = (p_x, p_y) [m/m], deep
/// water, wave direction beta [rad]; r is the same point relative to the reference point.
[[nodiscard]] std::complex<double> relative_vertical_motion(const hydro::ComplexVector6& rao, const Eigen::Vector3d& p,
                                                            const Eigen::Vector3d& r, double omega_rad_s,
                                                            double beta_rad, double g_m_s2);

}  // namespace workability::response
