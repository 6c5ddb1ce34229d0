#include "jobs/duration_counts.hpp"

namespace workability::jobs::detail {

void add_job(DurationCounts& counts, std::uint64_t elapsed, std::uint64_t waiting, std::uint64_t penalty,
             std::uint64_t interruptions) {
  // Grown by half again, so that a run of ever longer jobs does not resize at every job.
  if (counts.histogram.size() < elapsed) counts.histogram.resize(elapsed + elapsed / 2, 0);
  ++counts.histogram[elapsed - 1];
  ++counts.jobs;
  counts.waiting += waiting;
  counts.penalty += penalty;
  counts.interruptions += interruptions;
}

void add_counts(DurationCounts& counts, const DurationCounts& more) {
  if (more.histogram.size() > counts.histogram.size()) counts.histogram.resize(more.histogram.size(), 0);
  for (std::size_t i = 0; i < more.histogram.size(); ++i) counts.histogram[i] += more.histogram[i];
  counts.jobs += more.jobs;
  counts.waiting += more.waiting;
  counts.penalty += more.penalty;
  counts.interruptions += more.interruptions;
}

DurationDistribution empirical_distribution(const DurationCounts& counts, double time_step_h, double shortfall_h) {
  DurationDistribution d;
  d.time_step_h = time_step_h;
  d.shortfall_h = shortfall_h;
  if (counts.jobs == 0) return d;
  std::size_t bins = counts.histogram.size();
  while (bins > 0 && counts.histogram[bins - 1] == 0) --bins;
  const auto n = static_cast<double>(counts.jobs);
  d.pmf.resize(bins);
  for (std::size_t i = 0; i < bins; ++i) d.pmf[i] = static_cast<double>(counts.histogram[i]) / n;
  d.mean_interruptions = static_cast<double>(counts.interruptions) / n;
  d.mean_waiting_h = static_cast<double>(counts.waiting) / n * time_step_h;
  d.mean_penalty_h = static_cast<double>(counts.penalty) / n * time_step_h;
  return d;
}

}  // namespace workability::jobs::detail
