// The water-column equation (water_column.hpp) solved in the TIME domain in one regular wave
// with SUNDIALS CVODE (Adams-Moulton, fixed-point iteration: the problem is not stiff), until
// the motion is periodic; the first harmonic of h gives the amplitude-dependent relative-
// motion response (MARIN: 1 m and 3 m wave amplitude).
//
//   simulate_regular_wave(column, wave, options[, workspace]) -> RegularWaveResult
//
// Start: the equivalent-linear frequency-domain solution (describing function), improved by
// a few shooting (Newton) iterations on the one-period map y(T) = y(0), so that little
// transient is left to decay; the periodicity test then decides, on the plain simulation.
// Periodicity test (stated): after every whole wave period k >= min_periods the first harmonic
// H_k over period k is compared with H_{k-1}, and the state with the state one period before:
//     |H_k - H_{k-1}| <= periodic_tolerance * |H_k|   and
//     |h(t_k) - h(t_{k-1})| + |h'(t_k) - h'(t_{k-1})| / w <= periodic_tolerance * |H_k|.
// Then the first harmonic is taken over the last `average_periods` whole periods:
//     H = (2 / (N)) sum_j h(t_j) e^{-i w t_j},  N = samples_per_period * average_periods,
// equally spaced samples (exact for the periodic part's first harmonic up to aliasing of the
// harmonic samples_per_period - 1). Relative-motion RAO = |H| / zeta_a; phase = arg(H / zeta_a).
//
// Energy per cycle (over the last period, integrated as extra ODE states, to the ODE's accuracy):
//   work input     W_in   = integral (F_wave - m(h) z'' - c z) h' dt
//   damping work   W_damp = integral (b1 h'^2 + b2 |h'|^3) dt
//   mass change    W_mass = integral (1/2) (dm/dh) h'^3 dt  (zero when variable_mass is off)
// With d/dt(m h'^2 / 2 + c h^2 / 2) = h' (generalised force) + (1/2) m'(h) h'^3 the periodic
// balance is W_in + W_mass = W_damp.
#pragma once

#include <complex>
#include <memory>
#include <string>
#include <vector>

#include "response/moonpool/water_column.hpp"

namespace workability::response::moonpool {

struct TimeDomainOptions {
  /// CVODE relative tolerance (scalar), > 0.
  double relative_tolerance = 1e-7;
  /// CVODE absolute tolerance on h and h' as a fraction of the wave amplitude, > 0.
  double absolute_tolerance_per_m = 1e-10;
  /// Samples per wave period for the Fourier sums and the periodicity test, >= 8.
  int samples_per_period = 32;
  /// Whole periods over which the final first harmonic is averaged, >= 1.
  int average_periods = 2;
  /// Periods always simulated before the periodicity test may pass, >= 1.
  int min_periods = 3;
  /// Cap on simulated periods; reaching it gives Termination::not_periodic, >= min_periods.
  int max_periods = 400;
  /// Relative tolerance of the periodicity test (header), > 0.
  double periodic_tolerance = 1e-5;
  /// Newton (shooting) iterations on the one-period map before the simulation proper, >= 0;
  /// 0 switches shooting off (the transient then decays by the column's own damping only).
  int shooting_iterations = 3;
  /// Start from rest (h = h' = 0) instead of the describing-function solution (with
  /// shooting_iterations = 0 the periodic state is then reached by time marching alone).
  bool start_from_rest = false;
  /// Keep the sampled h(t) of the last average_periods periods in the result.
  bool keep_samples = false;
};
/// Messages "field = value violates rule"; empty when valid.
[[nodiscard]] std::vector<std::string> validate(const TimeDomainOptions& options);

enum class Termination { periodic, not_periodic, column_emptied, solver_failure };
[[nodiscard]] const char* to_string(Termination termination);

struct RegularWaveResult {
  Termination termination = Termination::solver_failure;
  std::string message;  ///< one line with the measured value and the threshold
  std::complex<double> first_harmonic_m{0.0, 0.0};  ///< H [m] (not per unit amplitude)
  double relative_motion_rao = 0.0;                 ///< |H| / zeta_a [m/m]
  double phase_rad = 0.0;                           ///< arg(H / zeta_a), e^{+i w t}
  double max_abs_h_m = 0.0;  ///< max |h| over the last averaged periods (includes harmonics)
  int periods_simulated = 0;
  double periodicity_error = 0.0;  ///< last value of the larger test quantity / |H_k|
  /// Energy per cycle over the last period [J] (header).
  double work_input_j = 0.0;
  double work_damping_j = 0.0;
  double work_mass_change_j = 0.0;
  std::vector<double> time_s, h_m;  ///< samples (only when keep_samples)
  long steps = 0;                   ///< CVODE internal steps
};

/// Reusable CVODE memory (SUNContext, vector, integrator) for many simulations on one thread
/// (pinocchio style: one workspace per thread).
class TimeDomainWorkspace {
 public:
  TimeDomainWorkspace();
  ~TimeDomainWorkspace();
  TimeDomainWorkspace(const TimeDomainWorkspace&) = delete;
  TimeDomainWorkspace& operator=(const TimeDomainWorkspace&) = delete;
  struct Impl;
  [[nodiscard]] Impl& impl() { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

/// Regular-wave simulation until periodic. Throws std::invalid_argument when the options are
/// invalid (validate() first) or wave.omega_rad_s / amplitude_m <= 0.
[[nodiscard]] RegularWaveResult simulate_regular_wave(const WaterColumn& column, const RegularWave& wave,
                                                      const TimeDomainOptions& options,
                                                      TimeDomainWorkspace& workspace);
[[nodiscard]] RegularWaveResult simulate_regular_wave(const WaterColumn& column, const RegularWave& wave,
                                                      const TimeDomainOptions& options = {});

struct FreeDecayResult {
  std::vector<double> upward_zero_crossings_s;  ///< times where h crosses 0 going up
  double mean_period_s = 0.0;                   ///< mean spacing of the crossings
};
/// Free oscillation from h(0) = h0, h'(0) = 0, no wave and no ship motion, for `duration_s`;
/// the crossing times are located by CVODE's root finding. Used to check the natural period
/// independently of the closed form.
[[nodiscard]] FreeDecayResult simulate_free_decay(const WaterColumn& column, double h0_m, double duration_s,
                                                  const TimeDomainOptions& options = {});

}  // namespace workability::response::moonpool
