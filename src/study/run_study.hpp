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
#include "operations/operation_engine.hpp"
#include "operations/operation_runs.hpp"
#include "study/job_durations.hpp"
#include "study/study_spec.hpp"
#include "workability/criteria.hpp"
#include "workability/heading_policy.hpp"
#include "workability/limiting_hs.hpp"

namespace workability::study {

/// The vessel's job under its heading policy (workability/heading_policy.hpp): the one row per
/// vessel that the ranking and the report compare.
struct PolicyResult {
  operability::HeadingPolicy policy = operability::HeadingPolicy::fixed;
  std::optional<double> vessel_heading_deg_true;  ///< geographic only
  std::optional<double> workability;              ///< on the scatter diagram [-]; none for geographic
  /// Which relative heading governed how often [-]: fixed, the heading weights; best, the share
  /// of the scatter's workable probability each heading gives; geographic, the share of the
  /// series' steps in each 45 deg sector around share_heading_deg.
  std::vector<double> share_heading_deg, share;
  std::optional<HeadingJob> job;
};

/// The study's [operation] for one vessel (docs/formats/operation.md, "In a study").
struct OperationResult {
  operations::Operation operation;     ///< with this vessel's limits in every step
  operations::OperationOnStates on;    ///< on the operation's weather
  std::vector<operations::OperationRun> runs;  ///< by start month, then method
};

/// The study's operation for one vessel: `base` (the operation with its table limits looked up)
/// with its limit_from = "vessel" steps at this vessel's limits (`vessel_limits`, on the
/// operation climate's periods; needed when operations::needs_vessel_limits), the weather at all
/// of them on `climate`, and the runs asked; what the reader should know goes to `notes`.
[[nodiscard]] OperationResult vessel_operation(const OperationSpec& os, const operations::Operation& base, const JobClimate& climate,
                                               const std::string& vessel, const std::optional<operability::LimitTable>& vessel_limits,
                                               const std::string& study_file, const Progress& progress, std::vector<std::string>& notes);

struct VesselResult {
  std::string name;
  std::optional<operability::LimitTable> scatter_limits;  ///< periods: the scatter's Tz centres
  /// [criterion index, or criteria.size() for the set][heading] workability [-]
  std::vector<std::vector<double>> workability;
  std::vector<double> weighted_workability;  ///< over the heading distribution, per criterion + set
  /// periods: job_limit_periods of the job climate (the states' Tz and between; a series' Tz range)
  std::optional<operability::LimitTable> job_limits;
  std::vector<HeadingJob> jobs;
  PolicyResult policy;
  std::optional<jobs::CostRates> cost;
  std::optional<OperationResult> operation;
  std::vector<std::string> notes;
};

struct StudyResult {
  StudySpec spec;
  operability::CriteriaSet criteria;  ///< as read (points unresolved)
  std::optional<climate::Climate> scatter_climate;
  std::optional<JobClimate> job_climate;
  std::optional<JobClimate> operation_climate;
  std::vector<VesselResult> vessels;
  std::vector<std::string> notes;
};

[[nodiscard]] StudyResult run_study(const StudySpec& spec, const Progress& progress);

}  // namespace workability::study
