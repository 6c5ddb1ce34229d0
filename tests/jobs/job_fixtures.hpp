// Job models for the jobs tests.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "climate/climate.hpp"
#include "climate/markov_chain.hpp"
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

/// A job of `work_h` hours on `states` sea states: work stops above state stop_k - 1 and resumes
/// at or below resume_k - 1; `penalty` as on the command line ("none", "lost-work:12", ...).
inline jobs::JobModel job_with_limits(std::size_t states, std::size_t stop_k, std::size_t resume_k, double work_h,
                                      const std::string& penalty) {
  jobs::JobModel job;
  job.work_h = work_h;
  for (std::size_t s = 0; s < states; ++s) {
    job.stop_workable.push_back(s < stop_k);
    job.resume_workable.push_back(s < resume_k);
  }
  const jobs::PenaltyRule rule = jobs::parse_penalty(penalty, "--penalty", "");
  job.penalty = rule.kind;
  job.penalty_h = rule.hours;
  return job;
}

/// The largest difference over the entries both hold (two engines each stop when less than the
/// tail tolerance is left, so one may stop a step or a few before the other).
inline double worst_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0.0;
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) worst = std::max(worst, std::abs(a[k] - b[k]));
  return worst;
}

/// Uniform numbers in [0, 1) by SplitMix64, so that random test cases are the same on every platform.
class SplitMix {
 public:
  explicit SplitMix(std::uint64_t seed) : state_(seed) {}
  double operator()() {
    state_ += 0x9E3779B97F4A7C15ULL;
    std::uint64_t z = state_;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  }

 private:
  std::uint64_t state_;
};

/// The stationary probability of the states of `classes` below `limit`, and the upward crossing
/// flux of `limit` per step, of the chain `p` on those classes: F and N at the limit, counted.
inline std::pair<double, double> fraction_and_crossings(const Eigen::MatrixXd& p,
                                                        const std::vector<climate::SeaStateClass>& classes, double limit) {
  const Eigen::VectorXd pi = climate::stationary_distribution(p);
  double f = 0.0, n = 0.0;
  for (Eigen::Index i = 0; i < p.rows(); ++i) {
    if (classes[static_cast<std::size_t>(i)].hs_upper_m > limit + 1e-9) continue;
    f += pi(i);
    for (Eigen::Index j = 0; j < p.rows(); ++j)
      if (classes[static_cast<std::size_t>(j)].hs_lower_m >= limit - 1e-9) n += pi(i) * p(i, j);
  }
  return {f, n};
}

}  // namespace workability::test
