// Amplitude-dependent moonpool response functions and their sea-state statistics.
//
//   compute_moonpool_response(moonpool, lpp, ship RAOs, grid, options) -> MoonpoolResponse
//       for every wave amplitude level, frequency and heading: one time-domain simulation
//       (time_domain.hpp) of the water column driven by the keel pressure and coupled to the
//       ship's vertical motion at the moonpool, z = heave + roll y - pitch (x - x_ref), taken
//       from the 6-DOF RAOs (linear in omega between the RAO frequencies). Cells run on
//       `threads` workers, each with its own CVODE workspace; results do not depend on it.
//   rao_squared_for_sea_state(response, hs) -> |H(omega, beta)|^2, nw x nb
//   relative_motion_statistics(response, heading, spectrum) -> sigma, Tz of h
//
// Sea states (stated choice: INTERPOLATION between amplitude levels, no iteration): the
// response function that belongs to a sea state is the one at the sea state's significant
// wave amplitude zeta_s = Hs / 2; |H| is interpolated linearly in amplitude between the two
// computed levels that bracket zeta_s and held at the end level outside them (the result
// says so). MARIN computed 1 m and 3 m, i.e. Hs = 2 m and 6 m.
// The relative-motion spectrum S_h = |H|^2 S is integrated on the response's frequencies
// (trapezoid, waves::moments): the spectrum outside the computed range is not counted.
#pragma once

#include <complex>
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "response/moonpool/moonpool.hpp"
#include "response/moonpool/time_domain.hpp"
#include "response/rao_set.hpp"
#include "waves/spectrum.hpp"
#include "waves/statistics.hpp"

namespace workability::response::moonpool {

/// The most wave periods one moonpool response takes: each is a time-domain simulation per
/// heading and amplitude (docs/formats/limits.md).
inline constexpr std::size_t max_moonpool_periods = 1000;

struct MoonpoolResponseOptions {
  /// Wave amplitude levels [m], ascending, > 0 (MARIN: 1 m and 3 m).
  std::vector<double> amplitudes_m{1.0, 3.0};
  /// Frequencies [rad/s], ascending, inside the ship RAOs' range; empty: the RAOs' own.
  std::vector<double> omega_rad_s;
  /// Headings [rad]; each must be one of the RAO set's (within 1e-6 rad); empty: all of them.
  std::vector<double> heading_rad;
  TimeDomainOptions time_domain;
  double rho_kg_m3 = 1025.0;
  double g_m_s2 = 9.80665;
  /// Column length T + h in the inertia (docs/method.md form); false: T only.
  bool variable_mass = true;
  /// Worker threads; 0: std::thread::hardware_concurrency().
  int threads = 0;
};

/// One computed cell.
struct MoonpoolCell {
  std::complex<double> relative_motion_m_per_m{0.0, 0.0};  ///< first harmonic of h / zeta_a
  std::complex<double> ship_vertical_m_per_m{0.0, 0.0};    ///< z / zeta_a at the moonpool
  double max_abs_h_m = 0.0;  ///< max |h| over the last simulated periods [m]
  Termination termination = Termination::solver_failure;
  /// true when the time domain did not give a periodic answer (column emptied, not periodic)
  /// and the describing-function value is reported instead (the CSV says so).
  bool describing_function_fallback = false;
  int periods_simulated = 0;
};

struct MoonpoolResponse {
  std::vector<double> amplitude_m;  ///< size na
  std::vector<double> omega_rad_s;  ///< size nw
  std::vector<double> heading_rad;  ///< size nb
  std::vector<MoonpoolCell> cells;  ///< [(ia * nw + iw) * nb + ib]
  double piston_natural_period_s = 0.0;
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();  ///< moonpool centre, body frame
  int threads_used = 0;

  [[nodiscard]] const MoonpoolCell& at(std::size_t ia, std::size_t iw, std::size_t ib) const {
    return cells[(ia * omega_rad_s.size() + iw) * heading_rad.size() + ib];
  }
};

/// Throws std::invalid_argument (message naming the option) for an invalid moonpool, option,
/// a frequency outside the RAOs' range or a heading the RAOs do not have.
[[nodiscard]] MoonpoolResponse compute_moonpool_response(const Moonpool& moonpool, double lpp_m, const RaoSet& ship,
                                                         const MoonpoolResponseOptions& options = {});

/// |H(omega_i, beta_j)|^2 [(m/m)^2] for a sea state of significant height hs_m (header:
/// interpolation at zeta_s = Hs / 2), nw x nb. `clamped` (optional) is set when zeta_s lies
/// outside the computed amplitude levels.
[[nodiscard]] Eigen::MatrixXd rao_squared_for_sea_state(const MoonpoolResponse& response, double hs_m,
                                                        bool* clamped = nullptr);

struct RelativeMotionStatistics {
  waves::SpectralMoments moments;  ///< of h [m^2 (rad/s)^n]
  double sigma_m = 0.0;            ///< RMS of the relative motion
  double tz_s = 0.0;               ///< zero-upcrossing period of h
  double amplitude_level_m = 0.0;  ///< zeta_s = Hs / 2 the response was interpolated at
  bool amplitude_clamped = false;  ///< zeta_s outside the computed levels
};

/// Long-crested sea from heading index ib of the response: the function the workability
/// stage calls per sea state. MPM in N oscillations: waves::mpm_in_oscillations(result.moments, N).
[[nodiscard]] RelativeMotionStatistics relative_motion_statistics(const MoonpoolResponse& response, std::size_t ib,
                                                                  const waves::Spectrum& spectrum);

/// The same by heading [rad] (one of response.heading_rad within 1e-6 rad, modulo 2 pi; else
/// std::invalid_argument): what workability's moonpool model (workability/sea_state_models.hpp) answers,
///   [&](criterion, beta, spectrum) { return mpm_in_oscillations(
///       relative_motion_statistics_at(response, beta, spectrum).moments, 1000); }
[[nodiscard]] RelativeMotionStatistics relative_motion_statistics_at(const MoonpoolResponse& response,
                                                                     double heading_rad,
                                                                     const waves::Spectrum& spectrum);

}  // namespace workability::response::moonpool
