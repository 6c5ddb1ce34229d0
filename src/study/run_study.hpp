// Runs a study through the whole chain:
//   vessel responses -> limiting Hs per heading and scatter period -> workability % on the
//   scatter diagram -> the job limits per heading on the job climate (stop and resume) ->
//   job-duration distributions per heading (study/job_durations.hpp).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "climate/climate.hpp"
#include "core/progress.hpp"
#include "jobs/job_duration.hpp"
#include "study/job_durations.hpp"
#include "study/study_spec.hpp"
#include "workability/limiting_hs.hpp"

namespace workability::study {

struct VesselResult {
  std::string name;
  std::optional<operability::LimitTable> scatter_limits;  ///< periods: the scatter's Tz centres
  /// [criterion index, or criteria.size() for the set][heading] workability [-]
  std::vector<std::vector<double>> workability;
  std::vector<double> weighted_workability;  ///< over the heading distribution, per criterion + set
  /// periods: job_limit_periods of the job climate (the states' Tz and between; a series' Tz range)
  std::optional<operability::LimitTable> job_limits;
  std::vector<HeadingJob> jobs;
  std::vector<std::string> notes;
};

struct StudyResult {
  StudySpec spec;
  std::optional<climate::Climate> scatter_climate;
  std::optional<JobClimate> job_climate;
  std::vector<VesselResult> vessels;
  std::vector<std::string> notes;
};

[[nodiscard]] StudyResult run_study(const StudySpec& spec, const Progress& progress);

}  // namespace workability::study
