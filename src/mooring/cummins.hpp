// The Cummins equation in six degrees of freedom (docs/mooring.md, "The Cummins equation"):
//   (M + A(inf)) x'' + int_0^t K(t - s) x'(s) ds + B_ext x' + C x = F(t) + F_lines(x) + F_fenders(x, x'),
// integrated with SUNDIALS ARKODE (explicit Runge-Kutta of order 4 at the kernel's fixed step:
// the moored ship is not stiff at wave periods, and a fixed step keeps every stage on the
// grid the memory integral and the forcing are tabulated on).
#pragma once

#include <functional>
#include <vector>

#include "hydro/hydro_db.hpp"
#include "mooring/lines.hpp"
#include "mooring/long_waves.hpp"
#include "mooring/retardation.hpp"
#include "waves/sea_state.hpp"
#include "waves/spectrum.hpp"

namespace workability::mooring {

/// Bounds (docs/formats/limits.md): at most 1e7 time steps per simulation.
inline constexpr double max_cummins_steps = 1e7;

struct CumminsModel {
  hydro::Matrix6 inertia = hydro::Matrix6::Zero();  ///< M + A(inf)
  hydro::Matrix6 stiffness = hydro::Matrix6::Zero();  ///< C + C_ext
  hydro::Matrix6 damping = hydro::Matrix6::Zero();    ///< B_ext (linear)
  Retardation retardation;
  std::vector<MooringLine> lines;  ///< nonlinear forces added in the time domain
  std::vector<Fender> fenders;
};

/// The model of a database: M + A(inf), C + C_ext, B_ext and the retardation functions.
[[nodiscard]] CumminsModel cummins_model(const hydro::HydroDB& db, const RetardationOptions& options = {});

/// First-order wave excitation as a sum of components of a long-crested sea: amplitudes from a
/// spectrum on equal frequency steps with random phases, each component's force the database's
/// excitation at its frequency and the heading (linear in frequency between the database's).
/// Where the database has mean drift, each component also carries its drift coefficient in
/// surge, sway and yaw, for the second-order force (docs/mooring.md, "Slow drift").
struct WaveComponents {
  std::vector<double> omega_rad_s;
  std::vector<double> amplitude_m;
  std::vector<double> phase_rad;
  std::vector<hydro::ComplexVector6> force_per_amplitude;  ///< [N/m, N m/m]
  /// Mean drift per amplitude squared [N/m^2, N m/m^2] at each component, surge, sway and yaw
  /// (the other DOF 0); empty without drift.
  std::vector<hydro::Vector6> drift_per_amplitude_squared;
  /// Each component's propagation direction [rad] in a short-crested sea; empty: long-crested.
  std::vector<double> heading_rad;
  /// Long waves (mooring/long_waves.hpp): bound long waves of these components, free long waves
  /// at the berth; each its force at t = 0. Tabulated every second, always added (the caller
  /// decides which to include).
  std::vector<SlowComponent> long_waves;
};
[[nodiscard]] WaveComponents wave_components(const hydro::HydroDB& db, std::size_t heading_index,
                                             const waves::Spectrum& spectrum, double omega_min, double omega_max,
                                             std::size_t count, unsigned seed);

/// The database's excitation [N/m, N m/m] at any frequency and direction, as a short-crested
/// sea's components take it: linear between the database's frequencies (0 outside them) and
/// headings; the direction shifted by whole turns into the database's range, mirrored through
/// y = 0 beyond a database that stops at 180 deg (sway, roll and yaw change sign), or taken
/// across the seam of a database around the whole circle. InputError (file "--heading-deg")
/// for a direction more than 5 deg beyond the database's headings.
[[nodiscard]] hydro::ComplexVector6 excitation_at_direction(const hydro::HydroDB& db, double omega_rad_s,
                                                            double heading_rad);

/// The same for a short-crested sea (docs/mooring.md, "Short-crested seas"): each component
/// also draws its direction from the spreading about `mean_heading_rad`, and its force is the
/// database's excitation at that direction, linear between the database's headings. A database
/// computed for 0..180 deg only is mirrored for the other side (a hull symmetric port and
/// starboard: sway, roll and yaw change sign). InputError (file "--heading-deg") when a drawn
/// direction lies beyond the database's headings by more than 5 deg. Long-crested spreading
/// gives wave_components at the nearest heading.
[[nodiscard]] WaveComponents wave_components_spread(const hydro::HydroDB& db, double mean_heading_rad,
                                                    const waves::Spreading& spreading, const waves::Spectrum& spectrum,
                                                    double omega_min, double omega_max, std::size_t count, unsigned seed);

struct CumminsOptions {
  double duration_s = 3.0 * 3600.0;
  double output_step_s = 0.0;  ///< 0: the kernel's step
  hydro::Vector6 initial_displacement = hydro::Vector6::Zero();  ///< decay tests
  /// Seconds over which the wave force is ramped up from zero (no start-up transient).
  double ramp_s = 0.0;
  /// The second-order force from the components' drift coefficients (mean and slowly varying,
  /// Newman's approximation), where the components carry them.
  bool second_order = true;
};

struct CumminsResult {
  std::vector<double> time_s;
  std::vector<hydro::Vector6> displacement;  ///< [m, rad]
  std::vector<hydro::Vector6> velocity;      ///< [m/s, rad/s]
  std::vector<std::vector<double>> line_tension_n;  ///< per output time, per line
  std::vector<std::vector<double>> fender_force_n;  ///< per output time, per fender
  long steps = 0;
};

/// Integrates from rest (or the initial displacement) under the wave components (empty for a
/// decay test). std::invalid_argument for a duration or output step outside its bounds.
[[nodiscard]] CumminsResult simulate_cummins(const CumminsModel& model, const WaveComponents& waves,
                                             const CumminsOptions& options);

}  // namespace workability::mooring
