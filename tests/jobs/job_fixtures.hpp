// Job models for the jobs tests.
#pragma once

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
