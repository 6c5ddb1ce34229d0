#include "jobs/job_model.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/csv.hpp"
#include "core/error.hpp"

namespace workability::jobs {

const char* to_string(Penalty p) {
  switch (p) {
    case Penalty::none: return "none";
    case Penalty::lost_work: return "lost-work";
    case Penalty::restart_delay: return "restart-delay";
  }
  return "?";
}

namespace {
bool whole_steps(double hours, double dt) {
  const double steps = hours / dt;
  return std::abs(steps - std::round(steps)) < 1e-9 * std::max(1.0, steps);
}
}  // namespace

std::vector<std::string> validate(const JobModel& job, double time_step_h, std::size_t state_count) {
  std::vector<std::string> errors;
  if (!(time_step_h > 0.0)) errors.push_back(fmt::format("time step = {} h violates: > 0", time_step_h));
  if (!(job.work_h > 0.0) || !std::isfinite(job.work_h))
    errors.push_back(fmt::format("the work, {} h, must be > 0", job.work_h));
  if (job.penalty_h < 0.0 || !std::isfinite(job.penalty_h))
    errors.push_back(fmt::format("the penalty, {} h, must be >= 0", job.penalty_h));
  else if (time_step_h > 0.0 && !whole_steps(job.penalty_h, time_step_h))
    errors.push_back(fmt::format("the penalty, {} h, must be a whole number of {} h climate steps",
                                 job.penalty_h, time_step_h));
  if (time_step_h > 0.0 && std::isfinite(job.work_h) && job.work_h > 0.0) {
    const double steps = std::ceil(job.work_h / time_step_h - 1e-9);
    if (job.work_h < 1e-3 * time_step_h)
      errors.push_back(fmt::format("the work, {:g} h, is less than a thousandth of the {:g} h climate step", job.work_h,
                                   time_step_h));
    else if (steps > max_work_steps)
      errors.push_back(fmt::format("the work, {:g} h, is more than {:g} climate steps of {:g} h ({:g} h)", job.work_h,
                                   max_work_steps, time_step_h, max_work_steps * time_step_h));
    else if (std::isfinite(job.penalty_h) && job.penalty_h >= 0.0) {
      const double delay = std::round(job.penalty_h / time_step_h);
      const double cells = steps * (job.penalty == Penalty::restart_delay ? delay + 1.0 : 1.0) * 2.0 *
                           static_cast<double>(std::max<std::size_t>(state_count, 1));
      if (delay > max_penalty_steps)
        errors.push_back(fmt::format("the penalty, {:g} h, is more than {:g} climate steps of {:g} h", job.penalty_h,
                                     max_penalty_steps, time_step_h));
      else if (cells > max_job_cells)
        errors.push_back(fmt::format("the work, {:g} h, with a penalty of {:g} h needs more than the {:g} cells the exact engine "
                                     "takes (work steps x delay levels x 2 x states): {:g}", job.work_h, job.penalty_h,
                                     max_job_cells, cells));
    }
  }
  if (job.stop_workable.size() != state_count)
    errors.push_back(fmt::format("stop_workable has {} states, the climate {}", job.stop_workable.size(), state_count));
  if (job.resume_workable.size() != state_count)
    errors.push_back(fmt::format("resume_workable has {} states, the climate {}", job.resume_workable.size(), state_count));
  if (job.stop_workable.size() == job.resume_workable.size())
    for (std::size_t s = 0; s < job.stop_workable.size(); ++s)
      if (job.resume_workable[s] && !job.stop_workable[s])
        errors.push_back(fmt::format("resume_workable: state {} may resume but not continue; the resume "
                                     "limit must be within the stop limit", s + 1));
  bool any = false;
  for (bool b : job.resume_workable) any = any || b;
  if (!any && !job.resume_workable.empty()) errors.emplace_back("resume_workable: no state allows work to start");
  return errors;
}

PenaltyRule parse_penalty(const std::string& text, const std::string& file, const std::string& where) {
  if (text == "none" || text.empty()) return {};
  const auto colon = text.find(':');
  const std::string kind = text.substr(0, colon);
  PenaltyRule rule;
  if (kind == "lost-work") rule.kind = Penalty::lost_work;
  else if (kind == "restart-delay") rule.kind = Penalty::restart_delay;
  else throw InputError(file, where, "expected none, lost-work:P or restart-delay:P (P in hours), got '" + text + "'");
  rule.hours = colon == std::string::npos ? -1.0 : csv::to_number(text.substr(colon + 1)).value_or(-1.0);
  if (rule.hours < 0.0) throw InputError(file, where, "expected a penalty of P >= 0 hours after the colon, got '" + text + "'");
  return rule;
}

std::optional<JobOutcome> duration_on_path(const JobModel& job, std::span<const int> states, double time_step_h) {
  // Written for reading, not speed: the rules of job_model.hpp step by step. The exact and
  // Monte Carlo engines use a compiled table of the same rules, and tests hold them together.
  const double dt = time_step_h;
  const auto steps_needed = static_cast<long>(std::ceil(job.work_h / dt - 1e-9));
  const auto penalty_steps = static_cast<long>(std::llround(job.penalty_h / dt));
  long progress = 0;       // steps of net progress
  long delay_left = 0;     // restart-delay steps still to serve
  bool working = false;    // work is on (the crew has started or resumed)
  JobOutcome out;
  long waiting = 0, penalty = 0;
  for (std::size_t t = 0; t < states.size(); ++t) {
    const auto s = static_cast<std::size_t>(states[t]);
    if (working && !job.stop_workable.at(s)) {
      working = false;
      ++out.interruptions;
      if (job.penalty == Penalty::lost_work) {
        const long lost = std::min(progress, penalty_steps);
        progress -= lost;
        penalty += lost;  // redoing it later is worked time without net progress
      } else if (job.penalty == Penalty::restart_delay) {
        delay_left = penalty_steps;
      }
    } else if (!working && job.resume_workable.at(s)) {
      working = true;
    }
    if (!working) {
      ++waiting;
      continue;
    }
    if (delay_left > 0) {
      --delay_left;
      ++penalty;
      continue;
    }
    if (++progress == steps_needed) {
      const double elapsed = static_cast<double>(t + 1) * dt;
      out.duration_h = elapsed - (static_cast<double>(steps_needed) * dt - job.work_h);
      out.work_h = job.work_h;
      out.waiting_h = static_cast<double>(waiting) * dt;
      out.penalty_h = static_cast<double>(penalty) * dt;
      return out;
    }
  }
  return std::nullopt;
}

}  // namespace workability::jobs
