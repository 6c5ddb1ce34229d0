// Linear dispersion of gravity waves in water of finite depth (docs/mooring.md, "Long
// waves"): w^2 = g k tanh(k h), and the group velocity c_g = (c / 2) (1 + 2 k h / sinh(2 k h)).
// Units: rad/s, 1/m, m, m/s.
#pragma once

namespace workability::waves {

/// A depth at or beyond `deep_water_depth_m` (or kh > 20) is deep water: k = w^2 / g.
inline constexpr double deep_water_depth_m = 1e6;

/// The wave number k [1/m] of a wave of angular frequency `omega_rad_s` > 0 in water
/// `depth_m` deep (> 0; infinity allowed), by Newton's method from Eckart's estimate, to 1e-12
/// relative. std::invalid_argument for omega <= 0 or depth <= 0.
[[nodiscard]] double wave_number(double omega_rad_s, double depth_m, double g = 9.81);

/// Group velocity [m/s] at that frequency and depth.
[[nodiscard]] double group_velocity(double omega_rad_s, double depth_m, double g = 9.81);

}  // namespace workability::waves
