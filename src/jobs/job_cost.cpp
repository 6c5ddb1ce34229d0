#include "jobs/job_cost.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include <fmt/format.h>

namespace workability::jobs {

namespace {

constexpr double hours_per_day = 24.0;

// Equal values merged, so that a quantile reads a step function without ties.
CostDistribution sorted_and_merged(std::vector<std::pair<double, double>> points) {
  std::sort(points.begin(), points.end());
  CostDistribution d;
  for (const auto& [value, probability] : points) {
    if (!d.value.empty() && std::abs(value - d.value.back()) <= 1e-9 * std::max(1.0, std::abs(value)))
      d.probability.back() += probability;
    else {
      d.value.push_back(value);
      d.probability.push_back(probability);
    }
  }
  return d;
}

}  // namespace

std::vector<std::string> validate(const CostRates& r) {
  std::vector<std::string> errors;
  auto check = [&](const char* name, double v) {
    if (!std::isfinite(v) || v < 0.0) errors.push_back(fmt::format("{} = {} violates: a finite amount >= 0", name, v));
  };
  check("day_rate", r.day_rate);
  check("mobilisation", r.mobilisation);
  check("demobilisation", r.demobilisation);
  if (r.standby_rate) check("standby_rate", *r.standby_rate);
  check("cost_per_interruption", r.per_interruption);
  return errors;
}

double cost_of(const CostRates& r, double work_h, double waiting_h, double penalty_h, double interruptions) {
  return r.fixed() + r.day_rate / hours_per_day * (work_h + penalty_h) + r.standby() / hours_per_day * waiting_h +
         r.per_interruption * interruptions;
}

bool cost_follows_duration(const CostRates& r, const JobModel& job) {
  if (r.per_interruption != 0.0) return false;
  return r.standby() == r.day_rate || job.penalty == Penalty::none;
}

double quantile(const CostDistribution& d, double p) {
  if (!(p > 0.0 && p < 1.0)) throw std::invalid_argument("quantile: p outside (0, 1)");
  double cumulative = 0.0;
  for (std::size_t i = 0; i < d.value.size(); ++i) {
    cumulative += d.probability[i];
    if (cumulative >= p - 1e-12) return d.value[i];
  }
  throw std::runtime_error(fmt::format("the cost's {:g} quantile lies beyond the distribution (tail {:.3g})", p, d.tail_mass));
}

double mean_cost(const CostRates& r, const JobModel& job, const DurationDistribution& d) {
  return cost_of(r, job.work_h, d.mean_waiting_h, d.mean_penalty_h, d.mean_interruptions);
}

CostDistribution cost_from_durations(const CostRates& r, const JobModel& job, const DurationDistribution& d) {
  if (!cost_follows_duration(r, job)) throw std::logic_error("cost_from_durations: the cost is not a function of the duration");
  // With the standby rate equal to the day rate every elapsed hour costs the day rate; without
  // a penalty the waiting is duration - work, costed at the standby rate.
  const bool same_rate = r.standby() == r.day_rate;
  std::vector<std::pair<double, double>> points;
  for (std::size_t k = 0; k < d.pmf.size(); ++k) {
    if (d.pmf[k] == 0.0) continue;
    const double duration = duration_at(d, k + 1);
    const double c = same_rate ? r.fixed() + r.day_rate / hours_per_day * duration
                               : cost_of(r, job.work_h, std::max(0.0, duration - job.work_h), 0.0, 0.0);
    points.emplace_back(c, d.pmf[k]);
  }
  CostDistribution out = sorted_and_merged(std::move(points));
  out.tail_mass = d.tail_mass;
  out.mean = mean_cost(r, job, d);
  out.method = "from durations";
  return out;
}

CostDistribution cost_from_outcomes(const CostRates& r, const JobModel& job, const std::vector<StepOutcome>& outcomes,
                                    double time_step_h) {
  if (outcomes.empty()) throw std::logic_error("cost_from_outcomes: no outcomes (keep_outcomes was not set)");
  const double w = 1.0 / static_cast<double>(outcomes.size());
  std::vector<std::pair<double, double>> points;
  points.reserve(outcomes.size());
  double sum = 0.0;
  for (const StepOutcome& o : outcomes) {
    const double c = cost_of(r, job.work_h, o.waiting * time_step_h, o.penalty * time_step_h, o.interruptions);
    sum += c;
    points.emplace_back(c, w);
  }
  CostDistribution out = sorted_and_merged(std::move(points));
  out.mean = sum * w;
  out.method = "monte-carlo";
  out.realisations = outcomes.size();
  return out;
}

CostDistribution mixture(const std::vector<CostDistribution>& parts, const std::vector<double>& weight) {
  if (parts.empty() || parts.size() != weight.size()) throw std::invalid_argument("mixture: one weight per part");
  std::vector<std::pair<double, double>> points;
  CostDistribution out;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    for (std::size_t j = 0; j < parts[i].value.size(); ++j) points.emplace_back(parts[i].value[j], weight[i] * parts[i].probability[j]);
    out.tail_mass += weight[i] * parts[i].tail_mass;
    out.mean += weight[i] * parts[i].mean;
    out.realisations += parts[i].realisations;
  }
  CostDistribution merged = sorted_and_merged(std::move(points));
  merged.tail_mass = out.tail_mass;
  merged.mean = out.mean;
  merged.realisations = out.realisations;
  merged.method = parts.front().method;
  for (const auto& p : parts)
    if (p.method != merged.method) merged.method = "mixed";
  return merged;
}

}  // namespace workability::jobs
