// Job models for the jobs tests.
#pragma once

#include "jobs/job_model.hpp"

namespace workability::test {

/// A job of `hours` of work with a penalty (workable states are set from the weather).
inline jobs::JobModel job_of(double hours, jobs::Penalty penalty = jobs::Penalty::none, double penalty_h = 0.0) {
  jobs::JobModel j;
  j.work_h = hours;
  j.penalty = penalty;
  j.penalty_h = penalty_h;
  return j;
}

}  // namespace workability::test
