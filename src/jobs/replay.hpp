// Replay: the job model run on the historical sea-state series itself, from every start slot,
// giving the empirical job-duration distribution to set beside the Markov results
// (docs/formats/jobs.md, "Start month and replay").
//
// The rules are those of duration_on_path() (job_model.hpp), compiled into the rule table the
// exact and Monte Carlo engines share; a test holds replay to duration_on_path start by start.
// Gap policy (series_statistics.hpp): a job runs only within one segment of the series. A
// start whose job is not finished when its segment ends (a gap, or the end of the record) is
// censored: counted, and left out of the distribution. Censoring falls on the last starts
// before a gap or the end, and on the longest jobs, so it biases the replay mean low by an
// amount the result states (censored count beside the starts used).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "climate/series/series_statistics.hpp"
#include "jobs/job_duration.hpp"
#include "jobs/job_model.hpp"

namespace workability::jobs {

struct ReplayOptions {
  int threads = 0;  ///< 0: all cores; the result does not depend on it
};

struct ReplayStatistics {
  unsigned month = 0;          ///< 1..12: jobs started in that calendar month; 0: all starts
  std::size_t starts = 0;      ///< starts whose job finished
  std::size_t censored = 0;    ///< starts whose job did not finish within its segment
  DurationDistribution distribution;  ///< empirical pmf on the grid of job_duration.hpp
  double mean_h = 0.0;
  double std_h = 0.0;          ///< with N / (N - 1)
};

struct ReplayResult {
  std::array<ReplayStatistics, 13> by_month;  ///< [0]: all starts; [m]: starts in month m
};

/// Replays the job from every slot of every segment.
[[nodiscard]] ReplayResult replay(const JobModel& job, const climate::series::StateSeries& states,
                                  const ReplayOptions& options = {});

/// Elapsed steps of the job started at each slot of one segment; 0 when it does not finish
/// within the segment. (The building block of replay(), exposed for tests.)
[[nodiscard]] std::vector<std::uint32_t> replay_segment(const JobModel& job, const climate::series::StateSegment& segment,
                                                        double time_step_h);

}  // namespace workability::jobs
