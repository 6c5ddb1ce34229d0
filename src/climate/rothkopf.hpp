// Rothkopf's tri-diagonal transition matrix from frequencies of occurrence and persistence,
// and the inverse: a chain's frequencies, numbers and mean durations of workable and downtime
// periods per threshold (docs/method.md section 6; Dallinga & Aalbers 1986, Appendix I).
//
// Thresholds: "limit i" (1-based, i = 2..n) means states 1..i-1 are workable. Here they are
// indexed by the last workable state k = i - 1 = 1..n-1, as the command line's
// --workable-states K and the column threshold_state do.
#pragma once

#include <cstddef>
#include <string>
#include <optional>
#include <vector>

#include <Eigen/Dense>

#include "climate/markov_chain.hpp"

namespace workability::climate {

inline constexpr double hours_per_year = 8766.0;  ///< 365.25 days

/// Rothkopf's chain. frequency: f(i), sums to one (size n). workable_periods_per_step[k-1]:
/// N for threshold k (states 1..k workable), the mean number of workable periods beginning
/// per time step (size n - 1). Off-diagonal entries P(k+1 | k) = N / f(k) and
/// P(k | k+1) = N / f(k+1) (1-based); the diagonal completes each row. Throws InputError
/// naming `source` and the state when a probability falls outside [0, 1] (persistence that
/// is inconsistent with the frequencies).
[[nodiscard]] MarkovChain rothkopf_chain(const Eigen::VectorXd& frequency,
                                         const Eigen::VectorXd& workable_periods_per_step, double time_step_h,
                                         const std::string& source);

/// What a chain says about one threshold k (states 1..k workable), exactly.
struct ThresholdCharacteristics {
  std::size_t threshold_state = 0;        ///< k, 1-based
  double workable_fraction = 0.0;         ///< sum of pi over states 1..k
  double workable_periods_per_step = 0.0; ///< N: flux from workable to non-workable per step
  double workable_periods_per_year = 0.0; ///< N * 8766 h / dt
  // The period statistics exist only when the chain crosses the threshold (N > 0); a threshold
  // that is never (or always) workable has no periods that end, so they are empty then, never 0.
  std::optional<double> mean_workable_period_h;  ///< D_work = workable_fraction / N * dt
  std::optional<double> std_workable_period_h;   ///< of the sojourn in states 1..k (phase-type law)
  std::optional<double> mean_downtime_period_h;  ///< D_down = (1 - workable_fraction) / N * dt
  std::optional<double> std_downtime_period_h;
};

/// Characteristics for thresholds k = 1..n-1 of a stationary chain (k = n has no downtime).
[[nodiscard]] std::vector<ThresholdCharacteristics> threshold_characteristics(const MarkovChain& chain);

/// Distribution of the workable-period duration for threshold k: pmf[m - 1] = P(L = m steps),
/// for m = 1.. until the remaining probability is below `tail` (the rest is returned in
/// tail_mass). L is the sojourn in states 1..k entered from the stationary flux.
struct PeriodDistribution {
  double time_step_h = 0.0;
  std::vector<double> pmf;
  double tail_mass = 0.0;
};
[[nodiscard]] PeriodDistribution workable_period_distribution(const MarkovChain& chain, std::size_t threshold_state,
                                                              double tail = 1e-6);

}  // namespace workability::climate
