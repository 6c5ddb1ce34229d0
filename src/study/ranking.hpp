// The study's answer: its vessels ranked by the objective (rank_by) under each vessel's heading
// policy, per start month when start months are asked (docs/formats/study.md, "Ranking").
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "jobs/job_runs.hpp"
#include "study/run_study.hpp"

namespace workability::study {

/// The run a vessel's policy row reports for a start month (0: none): the first method's.
[[nodiscard]] std::optional<std::size_t> policy_run_index(const HeadingJob& job, unsigned start_month);

struct RankedVessel {
  std::size_t vessel = 0;        ///< index into StudyResult::vessels
  std::size_t run = 0;           ///< index into that vessel's policy job runs (and costs)
  unsigned start_month = 0;      ///< 0: no start month
  std::size_t rank = 0;          ///< 1: the best (smallest objective); equal values share a rank
  double value = 0.0;            ///< the objective [h] or [currency]
  std::optional<double> margin;  ///< the next vessel's value minus this one's; none for the last
};

/// The objective of one run (its cost when ranking by cost).
[[nodiscard]] double objective(RankBy by, const jobs::JobRun& run, const jobs::CostDistribution* cost);

/// Every vessel with a job, ranked by `by` within each start month (ascending months, then rank).
[[nodiscard]] std::vector<RankedVessel> rank_vessels(const StudyResult& result, RankBy by);
/// The same by the study's own objective (rank_by).
[[nodiscard]] inline std::vector<RankedVessel> rank_vessels(const StudyResult& result) {
  return rank_vessels(result, result.spec.rank_by);
}

/// Whether any vessel of the study has a cost.
[[nodiscard]] bool has_costs(const StudyResult& result);

}  // namespace workability::study
