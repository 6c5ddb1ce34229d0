// A job run on its weather by every method asked, for every start month asked: the one
// implementation behind `workability jobs` and the study (docs/formats/jobs.md, "Start month
// and replay").
//   exact        dynamic programming on the chain (or the start month's seasonal chains)
//   monte-carlo  simulation on the same process
//   replay       the job on the historical states from every start (jobs/replay.hpp)
// Start months: the job starts at 00:00 on the 1st of the month, on the monthly chains, with
// the sea state drawn from the stationary distribution of that month's matrix; replay takes
// the starts within that calendar month.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/progress.hpp"
#include "jobs/job_duration.hpp"
#include "jobs/job_model.hpp"
#include "jobs/job_weather.hpp"

namespace workability::jobs {

enum class JobMethod { exact, monte_carlo, replay };
[[nodiscard]] const char* to_string(JobMethod m);

/// Which methods: "exact", "monte-carlo", "both" (exact and Monte Carlo), "replay",
/// "exact+replay". InputError(file, where) otherwise.
[[nodiscard]] std::vector<JobMethod> parse_job_methods(const std::string& text, const std::string& file,
                                                       const std::string& where);

/// "" -> {} (no start month), "all" -> 1..12, "3" or "mar" -> {3}; a comma-separated list of
/// those too. InputError(file, where) otherwise.
[[nodiscard]] std::vector<unsigned> parse_start_months(const std::string& text, const std::string& file,
                                                       const std::string& where);

struct JobRequest {
  std::vector<JobMethod> methods{JobMethod::exact};
  std::vector<unsigned> start_months;  ///< 1..12; empty: the stationary chain and all replay starts
  std::size_t start_state = 0;         ///< 1-based; 0: the start month's (or the chain's) stationary distribution
  SimulationOptions simulation;
  int threads = 0;                     ///< for the exact runs over start months (0: all cores)
};

struct JobRun {
  unsigned start_month = 0;  ///< 0: no start month
  JobMethod method = JobMethod::exact;
  DurationDistribution distribution;
  double mean_h = 0.0, std_h = 0.0, standard_error_h = 0.0;
  std::size_t realisations = 0;      ///< Monte Carlo realisations, or replay starts that finished
  double unresolved_tail = 0.0;      ///< exact: mass beyond the horizon; replay: fraction of censored starts
};

/// `job` with the weather's workable states, checked against the weather's step: an
/// InputError naming `field` (the option or study field of the job) on the first problem.
[[nodiscard]] JobModel job_on_weather(JobModel job, const JobWeather& weather, const std::string& field);

/// Monte Carlo realisations of `job` (its workable states set, e.g. by job_on_weather) on the
/// weather's chain, or for month 1..12 on its monthly chains from the 1st of that month, the
/// start state drawn as in run_job.
[[nodiscard]] SimulationResult simulate_on_weather(const JobModel& job, const JobWeather& weather, unsigned month,
                                                   const SimulationOptions& options);

/// `job`'s work and penalty with the weather's workable states. Runs ordered by start month,
/// then by method as asked. Throws InputError when the request needs what the weather lacks
/// (monthly chains for start months, a history for replay).
[[nodiscard]] std::vector<JobRun> run_job(const JobModel& job, const JobWeather& weather, const JobRequest& request,
                                          const Progress& progress, const std::string& source);

}  // namespace workability::jobs
