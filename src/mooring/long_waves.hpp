// Long waves at a berth (docs/mooring.md, "Long waves"): the bound long wave under the groups of
// a wind sea in finite depth (second-order difference-frequency theory, Hasselmann 1962), free
// long waves from a spectrum given at the berth (harbour seiche from a harbour model), and the
// force of a long wave on the ship by the long-wave approximation of a slender body.
// Units SI; frequencies rad/s, wave numbers 1/m; heads in m (pressure / (rho g)).
#pragma once

#include <complex>
#include <vector>

#include "hydro/hydro_db.hpp"

namespace workability::mooring {

/// Coefficients of the difference-frequency wave of two components of amplitudes a1, a2 and
/// frequencies w1 > w2 in depth h, their directions `angle_rad` apart (0: collinear): the bound
/// wave's elevation is a1 a2 `elevation` cos((w1 - w2) t - (k1 - k2) . x + e1 - e2), with k1,
/// k2 the wave vectors, and its pressure at the still water level (the
/// second-order potential's part, -rho dphi2/dt) rho g a1 a2 `pressure_head` with the same
/// phase. Both [1/m], negative (a set-down under the group).
struct BoundWaveCoefficients {
  double elevation = 0.0;
  double pressure_head = 0.0;
};
[[nodiscard]] BoundWaveCoefficients bound_wave_coefficients(double omega1_rad_s, double omega2_rad_s, double depth_m,
                                                            double g = 9.81, double angle_rad = 0.0);

/// The narrow-band limit (Longuet-Higgins and Stewart 1962): the set-down under a slowly varying
/// group, elevation per a1 a2 [1/m], -g (2 c_g / c - 1/2) / (g h - c_g^2).
[[nodiscard]] double narrow_band_set_down(double omega_rad_s, double depth_m, double g = 9.81);

/// What the long-wave force needs of the ship, from its database (docs/mooring.md, "The force
/// of a long wave").
struct LongWaveBody {
  double displaced_mass_kg = 0.0;   ///< rho V
  double added_mass_surge_kg = 0.0; ///< A11 and A22 at the database's lowest frequency (or A(0))
  double added_mass_sway_kg = 0.0;
  /// The pressure's part of the hydrostatic stiffness in heave, roll and pitch: C with the
  /// weight's terms (m g z_G in roll and pitch) taken out [N/m, N, N m/rad].
  Eigen::Matrix3d head_stiffness = Eigen::Matrix3d::Zero();
  double length_m = 0.0;            ///< the equivalent prismatic length sqrt(12 C55' / C33)
  double centre_x_m = 0.0;          ///< the centre of buoyancy's x (= x_G at rest, from the mass matrix)
  double rho = 1025.0, g = 9.81;
};
/// InputError-free: std::invalid_argument when the database has no heave stiffness or displaced volume.
[[nodiscard]] LongWaveBody long_wave_body(const hydro::HydroDB& db);

/// The force and moment [N, N m] on the ship per metre of pressure head, complex amplitude at
/// the origin, of a long wave with horizontal wave vector (kx, ky) [1/m] in the body frame.
[[nodiscard]] hydro::ComplexVector6 long_wave_force(const LongWaveBody& body, double kx, double ky);

/// A long wave's force on the ship as a component of the time-domain forcing:
/// F(t) = Re{force e^{i omega t}}.
struct SlowComponent {
  double omega_rad_s = 0.0;
  hydro::ComplexVector6 force = hydro::ComplexVector6::Zero();  ///< at t = 0, amplitude and phase included [N, N m]
};

/// The bound long waves of a sea of components (omega, amplitude, phase at the origin,
/// propagation direction: one for all, long-crested, or one per component) in depth h: one
/// component per pair with a
/// difference frequency at most `omega_max`, leaving out pairs whose head is below
/// `relative_cutoff` of the largest pair's (small against it: the pairs far out in the tails).
struct BoundWaveOptions {
  double omega_max_rad_s = 2.0 * 3.141592653589793 / 20.0;  ///< periods from 20 s
  double relative_cutoff = 3e-2;  ///< Hs 1.5 m, Tp 12 s in 15 m: half the pairs, 0.09 % of the head's variance dropped
};
[[nodiscard]] std::vector<SlowComponent> bound_long_waves(const LongWaveBody& body, const std::vector<double>& omega,
                                                          const std::vector<double>& amplitude,
                                                          const std::vector<double>& phase,
                                                          const std::vector<double>& heading_rad, double depth_m,
                                                          const BoundWaveOptions& options = {});

/// The bound long wave's elevation at the origin, a1 a2 D per pair (the check against the
/// narrow-band set-down and for reports) [m].
struct BoundElevation {
  double omega_rad_s;
  std::complex<double> amplitude_m;
};
[[nodiscard]] std::vector<BoundElevation> bound_elevation(const std::vector<double>& omega, const std::vector<double>& amplitude,
                                                          const std::vector<double>& phase, double depth_m,
                                                          double omega_max_rad_s);

/// Free long waves at the berth: a spectrum S(f) [m^2/Hz] on ascending frequencies [Hz], from
/// a harbour model or model tests, propagating towards `heading_rad`, as `count` components of
/// equal bins (jittered, random phases from `seed`) with finite-depth dispersion.
struct LongWaveSpectrum {
  std::vector<double> frequency_hz;
  std::vector<double> density_m2_per_hz;
  double heading_rad = 0.0;
  std::size_t components = 100;
};
[[nodiscard]] std::vector<SlowComponent> free_long_waves(const LongWaveBody& body, const LongWaveSpectrum& spectrum,
                                                         double depth_m, unsigned seed);

}  // namespace workability::mooring
