// Job-duration distributions on a Markov sea-state process, by two methods that a test holds
// together: exact (dynamic programming over sea state x progress x penalty state, absorbing
// at completion) and Monte Carlo (QuantLib's split: a path generator, the path pricer
// duration_on_path's logic, and a statistics accumulator).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "climate/markov_chain.hpp"
#include "jobs/job_model.hpp"

namespace workability::jobs {

/// A duration distribution on the grid of completion times. Completion can only happen at
/// t_k = k * dt - shortfall_h (k = 1, 2, ...), where shortfall_h = (whole steps of work) * dt
/// - work_h is the unused part of the last step.
struct DurationDistribution {
  double time_step_h = 0.0;   ///< dt [h]
  double shortfall_h = 0.0;   ///< [h], in [0, dt)
  std::vector<double> pmf;    ///< pmf[k - 1] = P(D == k * dt - shortfall_h)
  double tail_mass = 0.0;     ///< P(D beyond the last grid point): reported, never dropped
  // Exact expectations accumulated alongside (not derived from the pmf, so not truncated):
  double mean_interruptions = 0.0;
  double mean_waiting_h = 0.0;
  double mean_penalty_h = 0.0;
};

[[nodiscard]] double duration_at(const DurationDistribution& d, std::size_t k);  ///< k-th grid time [h], 1-based
[[nodiscard]] double mean_h(const DurationDistribution& d);
[[nodiscard]] double std_h(const DurationDistribution& d);
/// Smallest grid time t with P(D <= t) >= p, 0 < p < 1 (docs/formats/jobs.md, "Outputs").
[[nodiscard]] double quantile_h(const DurationDistribution& d, double p);

/// The mixture sum_i weight_i d_i (weights >= 0 summing to one) of distributions on one grid
/// (the same time step and shortfall): the job's duration when one of several cases (e.g. a
/// heading) is drawn at the start and kept. The expectations mix with the same weights.
[[nodiscard]] DurationDistribution mixture(const std::vector<DurationDistribution>& parts, const std::vector<double>& weight);

/// How the exact distribution is computed (docs/method.md section 7).
enum class ExactAlgorithm {
  automatic,       ///< level passages where they apply and pay, time steps otherwise
  time_steps,      ///< every phase carried step by step to the horizon (the reference)
  level_passages,  ///< the first levels by time steps, the rest as powers of one level's passage; throws where it does not apply
};

struct ExactOptions {
  /// Stops when the probability of an unfinished job falls below this (that mass is reported
  /// as tail_mass).
  double tail_tolerance = 1e-10;
  /// Cap on the horizon [steps]; reaching it is not an error, the remaining mass is the tail.
  std::size_t max_steps = 1'000'000;
  ExactAlgorithm algorithm = ExactAlgorithm::automatic;
  /// Threads for the level-passage engine's passages and for the two parts of the rows of a
  /// large time-step run (0: all cores); 1 where the caller already runs distributions in
  /// parallel. Results do not depend on it.
  int threads = 1;
};

/// Exact distribution for a job started with the sea state drawn from `start_probability`.
[[nodiscard]] DurationDistribution exact_distribution(const JobModel& job, const climate::SeaStateProcess& process,
                                                      const Eigen::VectorXd& start_probability,
                                                      const ExactOptions& options = {});

struct SimulationOptions {
  std::uint64_t seed = 1;              ///< realisation k draws from stream (seed, k)
  std::size_t realisations = 100'000;  ///< > 0
  int threads = 0;                     ///< 0: all cores; results do not depend on it
  std::size_t max_steps = 10'000'000;  ///< per realisation; reaching it is an error
  /// Keep every realisation's outcome (SimulationResult::outcomes), for quantities that are not
  /// a function of the duration alone, such as a cost with a standby rate (jobs/job_cost.hpp).
  bool keep_outcomes = false;
};

/// One simulated realisation in whole steps of the climate (elapsed = work + waiting + penalty).
struct StepOutcome {
  std::uint32_t elapsed = 0, waiting = 0, penalty = 0, interruptions = 0;
};

struct SimulationResult {
  DurationDistribution distribution;   ///< empirical pmf on the same grid (tail_mass 0)
  std::size_t realisations = 0;
  double mean_h = 0.0;
  double std_h = 0.0;                  ///< with N / (N - 1)
  double standard_error_h = 0.0;       ///< std_h / sqrt(N)
  int threads_used = 0;
  /// With SimulationOptions::keep_outcomes: realisation k's outcome at index k (so the same
  /// for any number of threads); empty otherwise.
  std::vector<StepOutcome> outcomes;
};

[[nodiscard]] SimulationResult simulate(const JobModel& job, const climate::SeaStateProcess& process,
                                        const Eigen::VectorXd& start_probability,
                                        const SimulationOptions& options = {});

}  // namespace workability::jobs
