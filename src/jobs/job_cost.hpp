// The cost of a job (docs/method.md, "Job cost"): a fixed part, the vessel's day rate while it
// works (penalty time included: the spread is working), a standby rate while it waits on
// weather and a cost per interruption:
//   cost = mobilisation + demobilisation + day_rate / 24 h x (work + penalty)
//          + standby_rate / 24 h x waiting + cost_per_interruption x interruptions
// All amounts in the study's currency; rates per day of 24 h.
//
// The cost is a distribution over the job's realisations. When it is a function of the duration
// alone (no cost per interruption, and a standby rate equal to the day rate or no penalty, so
// that waiting = duration - work), it is the duration distribution mapped exactly; otherwise it
// comes from Monte Carlo realisations that keep waiting, penalty and interruptions together.
// The mean is always exact from the mean waiting, penalty and interruptions of the method used.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "jobs/job_duration.hpp"
#include "jobs/job_model.hpp"

namespace workability::jobs {

struct CostRates {
  double day_rate = 0.0;                ///< per 24 h working (and by default waiting)
  double mobilisation = 0.0;            ///< once
  double demobilisation = 0.0;          ///< once
  std::optional<double> standby_rate;   ///< per 24 h waiting on weather; empty: the day rate
  double per_interruption = 0.0;        ///< per interruption by weather

  [[nodiscard]] double standby() const { return standby_rate.value_or(day_rate); }
  [[nodiscard]] double fixed() const { return mobilisation + demobilisation; }
};

/// Messages naming the field and rule ("day_rate = -1 violates: >= 0"); empty when valid.
[[nodiscard]] std::vector<std::string> validate(const CostRates& rates);

/// The cost of one realisation with these hours of work, waiting and penalty.
[[nodiscard]] double cost_of(const CostRates& rates, double work_h, double waiting_h, double penalty_h,
                             double interruptions);

/// True when the cost is a function of the duration alone for this job (see the file comment).
[[nodiscard]] bool cost_follows_duration(const CostRates& rates, const JobModel& job);

/// A cost distribution: values ascending with their probabilities (summing to 1 - tail).
struct CostDistribution {
  std::vector<double> value, probability;
  double tail_mass = 0.0;   ///< probability of durations beyond the distribution's grid
  double mean = 0.0;        ///< exact expectation (see the file comment)
  std::string method;       ///< "from durations" (exact mapping) or "monte-carlo"
  std::size_t realisations = 0;
};

/// Smallest cost c with P(cost <= c) >= p, 0 < p < 1 (as quantile_h for durations).
[[nodiscard]] double quantile(const CostDistribution& d, double p);

/// The mean cost from a duration distribution's expected waiting, penalty and interruptions.
[[nodiscard]] double mean_cost(const CostRates& rates, const JobModel& job, const DurationDistribution& d);

/// The duration distribution mapped to costs; requires cost_follows_duration (logic_error otherwise).
[[nodiscard]] CostDistribution cost_from_durations(const CostRates& rates, const JobModel& job,
                                                   const DurationDistribution& d);

/// The empirical cost distribution of kept Monte Carlo outcomes (SimulationOptions::keep_outcomes).
[[nodiscard]] CostDistribution cost_from_outcomes(const CostRates& rates, const JobModel& job,
                                                  const std::vector<StepOutcome>& outcomes, double time_step_h);

/// The mixture sum_i weight_i d_i (weights summing to one): e.g. the heading drawn at the start
/// from the study's heading distribution and kept for the whole job.
[[nodiscard]] CostDistribution mixture(const std::vector<CostDistribution>& parts, const std::vector<double>& weight);

}  // namespace workability::jobs
