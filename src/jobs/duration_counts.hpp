// Integer counts of finished jobs and the duration distribution made from them, shared by the
// Monte Carlo engine (job_duration.cpp) and replay (replay.cpp) (internal to the jobs stage).
#pragma once

#include <cstdint>
#include <vector>

#include "jobs/job_duration.hpp"

namespace workability::jobs::detail {

/// Sums over finished jobs, in whole steps. Integers, so that they do not depend on the order
/// in which jobs are added (docs/architecture.md, "Parallel work").
struct DurationCounts {
  std::vector<std::uint64_t> histogram;  ///< [k - 1]: jobs that took k steps (may end in empty bins)
  std::uint64_t jobs = 0;
  std::uint64_t waiting = 0;        ///< steps not worked
  std::uint64_t penalty = 0;        ///< steps of penalty
  std::uint64_t interruptions = 0;
};

/// Adds one finished job of `elapsed` >= 1 steps.
void add_job(DurationCounts& counts, std::uint64_t elapsed, std::uint64_t waiting, std::uint64_t penalty,
             std::uint64_t interruptions);
/// Adds the jobs counted in `more`.
void add_counts(DurationCounts& counts, const DurationCounts& more);

/// The empirical distribution of the counted jobs on the grid of job_duration.hpp: the pmf from
/// the histogram (empty bins at its end dropped), tail_mass 0, and the means per job of waiting,
/// penalty and interruptions. Without jobs only the grid (time_step_h, shortfall_h) is set.
[[nodiscard]] DurationDistribution empirical_distribution(const DurationCounts& counts, double time_step_h,
                                                          double shortfall_h);

}  // namespace workability::jobs::detail
