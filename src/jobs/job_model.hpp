// Job-duration models for weather-restricted work (docs/method.md section 7; docs/formats/jobs.md).
//
// A job needs work_h hours of work. Time runs in steps of the climate's dt; in each step the
// sea state is known for the whole step. Conventions (docs/formats/jobs.md, "Step convention"):
//  - A step is worked when work is on and the sea state is within the stop limit; work that
//    is off restarts only in a state within the resume limit (hysteresis, MARIN section 2).
//    The job's first step counts as a restart: it needs the resume limit.
//  - A worked step gives dt hours of progress (or penalty time, below); the job ends at the
//    moment the work is complete, so the last step may be partial: duration = elapsed full
//    steps + the fraction of the last step needed.
//  - An interruption is a step in which work was on and the sea state exceeds the stop limit.
//    Waiting before the first start is not an interruption.
//  - lost-work:P  each interruption rolls progress back by P hours, never below zero; redoing
//    it is penalty time.  restart-delay:P  after each interruption the first P hours of
//    worked steps give no progress (penalty time); a new interruption restarts the delay.
//  - elapsed = work + waiting + penalty, for every realisation.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace workability::jobs {

enum class Penalty { none, lost_work, restart_delay };
[[nodiscard]] const char* to_string(Penalty p);

struct JobModel {
  double work_h = 240.0;            ///< net working time [h], > 0
  Penalty penalty = Penalty::none;
  double penalty_h = 0.0;           ///< [h], >= 0, a whole number of climate steps
  /// Per sea state (0-based): work may continue in it (stop limit).
  std::vector<bool> stop_workable;
  /// Per sea state: work may restart in it (resume limit; must be a subset of stop_workable).
  std::vector<bool> resume_workable;
};

/// Bounds of a job model (docs/formats/jobs.md, "Limits"): the exact engine holds
/// (work steps x 2 x delay levels x states) doubles per step, so these keep it within memory.
inline constexpr double max_work_steps = 100'000;     ///< work_h / dt
inline constexpr double max_penalty_steps = 10'000;   ///< penalty_h / dt
inline constexpr double max_job_cells = 50'000'000;   ///< work steps x (penalty steps + 1) x 2 x states

/// Checks a model against a climate step and state count; returns messages naming the field,
/// value and rule ("penalty_h = 5 violates: a whole number of 2 h steps"); empty if valid.
[[nodiscard]] std::vector<std::string> validate(const JobModel& job, double time_step_h, std::size_t state_count);

/// A penalty per interruption as a file or option states it.
struct PenaltyRule {
  Penalty kind = Penalty::none;
  double hours = 0.0;  ///< P [h], >= 0
};
/// Parses "none", "lost-work:P", "restart-delay:P" (P in hours); InputError(file, where) otherwise.
[[nodiscard]] PenaltyRule parse_penalty(const std::string& text, const std::string& file, const std::string& where);

/// What one realisation of a job gave.
struct JobOutcome {
  double duration_h = 0.0;   ///< elapsed time from start to completion
  double work_h = 0.0;       ///< productive work (= JobModel::work_h)
  double waiting_h = 0.0;    ///< steps not worked (weather), including before the first start
  double penalty_h = 0.0;    ///< worked time that gave no net progress (redone or delayed)
  int interruptions = 0;     ///< interruptions by weather
};

/// The job on one given sea-state sequence (0-based states, one per step): the path pricer.
/// std::nullopt when the sequence ends before the job is done.
[[nodiscard]] std::optional<JobOutcome> duration_on_path(const JobModel& job, std::span<const int> states,
                                                         double time_step_h);

}  // namespace workability::jobs
