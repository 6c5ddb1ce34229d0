#include "study/ranking.hpp"

#include <algorithm>
#include <stdexcept>

namespace workability::study {

std::optional<std::size_t> policy_run_index(const HeadingJob& job, unsigned start_month) {
  for (std::size_t i = 0; i < job.runs.size(); ++i)
    if (job.runs[i].start_month == start_month) return i;
  return std::nullopt;
}

double objective(RankBy by, const jobs::JobRun& run, const jobs::CostDistribution* cost) {
  if (ranks_by_cost(by) && !cost) throw std::logic_error("objective: ranking by cost without a cost");
  switch (by) {
    case RankBy::mean_duration: return run.mean_h;
    case RankBy::p90_duration: return jobs::quantile_h(run.distribution, 0.9);
    case RankBy::mean_cost: return cost->mean;
    case RankBy::p90_cost: return jobs::quantile(*cost, 0.9);
  }
  return 0.0;
}

bool has_costs(const StudyResult& r) {
  return std::any_of(r.vessels.begin(), r.vessels.end(), [](const VesselResult& v) { return v.cost.has_value(); });
}

std::vector<RankedVessel> rank_vessels(const StudyResult& r, RankBy by) {
  std::vector<unsigned> months = r.spec.job.start_months;
  if (months.empty()) months = {0};
  std::vector<RankedVessel> out;
  for (const unsigned m : months) {
    std::vector<RankedVessel> part;
    for (std::size_t v = 0; v < r.vessels.size(); ++v) {
      const auto& job = r.vessels[v].policy.job;
      if (!job) continue;
      const auto i = policy_run_index(*job, m);
      if (!i) continue;
      const jobs::CostDistribution* cost = job->costs.empty() ? nullptr : &job->costs[*i];
      part.push_back(RankedVessel{v, *i, m, 0, objective(by, job->runs[*i], cost), std::nullopt});
    }
    // Stable: vessels with equal objectives keep the study's order, and share a rank.
    std::stable_sort(part.begin(), part.end(), [](const RankedVessel& a, const RankedVessel& b) { return a.value < b.value; });
    for (std::size_t k = 0; k < part.size(); ++k) {
      part[k].rank = k > 0 && part[k].value == part[k - 1].value ? part[k - 1].rank : k + 1;
      if (k + 1 < part.size()) part[k].margin = part[k + 1].value - part[k].value;
    }
    out.insert(out.end(), part.begin(), part.end());
  }
  return out;
}

}  // namespace workability::study
