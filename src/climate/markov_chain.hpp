// Sea-state processes: discrete sea states 1..n (stored 0-based), ordered by severity, on an
// explicit time step, moving by a Markov chain (docs/method.md section 6).
//
// A SeaStateProcess is a set of transition matrices and a schedule saying which matrix moves
// the state from step t to step t + 1. A stationary climate has one matrix; a seasonal climate
// has one per calendar month and a schedule over the year. The job engine only ever
// asks "which matrix at step t", so both kinds run through the same code.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace workability::climate {

/// One transition matrix: P(i, j) = P(state j at t + dt | state i at t); rows sum to one.
struct MarkovChain {
  double time_step_h = 0.0;          ///< dt [h], > 0, always explicit
  Eigen::MatrixXd transition;        ///< n x n, row-stochastic
  [[nodiscard]] std::size_t state_count() const { return static_cast<std::size_t>(transition.rows()); }
};

struct SeaStateProcess {
  double time_step_h = 0.0;                 ///< dt [h]
  std::vector<Eigen::MatrixXd> matrices;    ///< distinct row-stochastic matrices, all n x n
  /// matrices[schedule[(offset + t) % schedule.size()]] moves the state from step t to t + 1,
  /// where offset is the start step within the schedule. One entry {0} for a stationary chain.
  std::vector<std::uint16_t> schedule{0};
  std::size_t offset = 0;                   ///< start position in the schedule [steps]

  [[nodiscard]] std::size_t state_count() const {
    return matrices.empty() ? 0 : static_cast<std::size_t>(matrices.front().rows());
  }
  [[nodiscard]] const Eigen::MatrixXd& transition_after_step(std::size_t t) const {
    return matrices[schedule[(offset + t) % schedule.size()]];
  }
};

/// A stationary process from one chain.
[[nodiscard]] SeaStateProcess stationary_process(const MarkovChain& chain);

/// Checks that a matrix is square and row-stochastic within `tolerance` (default 0.002, the
/// tolerance docs/formats/climate.md states) with entries in [0, 1]; throws InputError naming `source` and the row.
/// Returns the matrix with each row rescaled to sum to exactly one, and appends to `notes` a
/// line for every row that needed rescaling (nothing is changed silently).
[[nodiscard]] Eigen::MatrixXd checked_row_stochastic(const Eigen::MatrixXd& p, const std::string& source,
                                                     std::vector<std::string>& notes,
                                                     double tolerance = 0.002);

/// The stationary distribution pi (pi P = pi, sum pi = 1), by a direct solve of the balance
/// equations with one replaced by the normalisation. Throws std::domain_error when the chain
/// has no unique stationary distribution.
[[nodiscard]] Eigen::VectorXd stationary_distribution(const Eigen::MatrixXd& p);

}  // namespace workability::climate
