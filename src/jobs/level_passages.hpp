// The exact job-duration distribution of a long job on a stationary process by level passages
// (docs/method.md section 7, "Long jobs by level passages"), internal to the jobs stage:
// exact_distribution() calls it unless told to use time steps.
//
// Progress rises by one step at a time, so a job of n steps of work passes every level
// 1, 2, ..., n in turn. Above the first K levels the passage from one level to the next is the
// same at every level (the floor of lost work is too far below to be felt, within a bound the
// engine computes), so the time to finish is the time to reach level K plus n - K passages that
// are independent given the sea state at each level. The first part and one passage are
// computed step by step (time_steps.hpp); their sum is a product of generating functions,
// evaluated on a discrete Fourier grid and transformed back.
#pragma once

#include <optional>
#include <string>

#include <Eigen/Dense>

#include "climate/markov_chain.hpp"
#include "jobs/job_duration.hpp"

namespace workability::jobs::detail {

struct LevelPassageOutcome {
  std::optional<DurationDistribution> distribution;  ///< empty where the method does not apply or does not pay
  std::string reason;                                ///< why it is empty
  long levels_by_time_steps = 0;                     ///< K, the levels reached step by step
  /// Bound on the probability that a passage above level K feels the floor of lost work, over
  /// all passages: the most probability the method can place at a wrong duration.
  double floor_bound = 0.0;
  /// Round-off bound per pmf entry [probability]; entries within it are set to zero.
  double round_off = 0.0;
  std::size_t transform_length = 0;  ///< N, the Fourier grid [steps of the time beyond the work]
};

/// The inputs as exact_distribution() checks them. With `automatic`, returns no distribution
/// when the time-step engine would be about as fast. `levels` > 0 fixes K instead of choosing
/// it by the floor bound (for tests of that bound; the bound is still reported).
[[nodiscard]] LevelPassageOutcome level_passage_distribution(const JobModel& job, const climate::SeaStateProcess& process,
                                                             const Eigen::VectorXd& start_probability,
                                                             const ExactOptions& options, long levels = 0);

}  // namespace workability::jobs::detail
