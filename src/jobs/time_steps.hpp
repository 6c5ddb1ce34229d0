// The exact engine's step-by-step propagation (docs/method.md section 7, "How the exact engine
// spends its time"), internal to the jobs stage: the probability of every unfinished phase of
// job_rules.hpp in every sea state, carried from step to step. exact_distribution() runs it from
// the job's start; the level-passage engine (level_passages.hpp) runs it for the first levels
// of progress and for one passage from a level to the next.
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Dense>

#include "climate/markov_chain.hpp"
#include "jobs/column_rules.hpp"
#include "jobs/job_rules.hpp"

namespace workability::jobs::detail {

struct TimeStepsRequest {
  double tail_tolerance = 1e-10;   ///< stop when the unfinished mass falls below this
  std::size_t max_steps = 1'000'000;
  /// Highest progress [steps] that holds mass at the start: rows above (first_progress + t + 1)
  /// delay levels are exact zeros at step t and are skipped.
  long first_progress = 0;
  bool finished_by_state = false;   ///< also split each step's completed mass by sea state
  bool interrupted_by_row = false;  ///< also sum the interrupted mass per phase row over all steps
  /// Run the reference engine, column by column, even where the one-pass engine (fused_steps.hpp)
  /// applies; the tests compare the two.
  bool by_columns = false;
  /// Threads for the one-pass engine's two parts of the rows where a step is large (0: all
  /// cores; more than 2 are not used). Results do not depend on it.
  int threads = 1;
  /// The one-pass engine's rows in two parts wherever the rules allow, however small the step
  /// (the tests run small chains so).
  bool always_two_parts = false;
};

struct TimeStepsRun {
  std::vector<double> finished;           ///< [t]: mass completing in step t + 1
  std::vector<double> finished_by_state;  ///< [t * S + s]: the same, by the sea state of the completing step
  std::vector<double> interrupted_by_row; ///< [r]: mass whose work was interrupted in row r, all steps
  double interruptions = 0.0;             ///< expected number over the run
  double waiting_steps = 0.0;             ///< expected number over the run
  double penalty_steps = 0.0;             ///< expected number over the run
  double remaining = 0.0;                 ///< unfinished mass at the end
  bool one_pass = false;                  ///< true if the one-pass engine ran (fused_steps.hpp)
  int row_parts = 0;                      ///< the one-pass engine's parts of the rows: 1 or 2
};

/// Propagates `mass` (rows r = p L + d, progress p and delay d with L delay levels; columns
/// on * S + s; the probability of being unfinished in that phase at the start of a step) until
/// less than the tail tolerance is unfinished or max_steps is reached.
/// The one-pass engine (fused_steps.hpp) where the rules have its form, else the reference engine,
/// column by column; both give the same distribution to round-off.
[[nodiscard]] TimeStepsRun run_time_steps(const RuleTable& rules, const climate::SeaStateProcess& process,
                                          Eigen::MatrixXd mass, const TimeStepsRequest& request);

/// A step's completed mass and expected waiting, interruptions and penalty [steps].
struct StepTally {
  double finished = 0.0, waiting = 0.0, interruptions = 0.0, penalty = 0.0;
};

/// The reference engine's work for one step: moves `mass` (rows [0, rows) hold all of it) into
/// `after` (already zero), marks the columns that receive mass, adds the per-row and per-state
/// tallies asked for to `out`, and returns the step's tally.
[[nodiscard]] StepTally work_by_columns(const std::vector<ColumnRule>& columns, int S, const Eigen::MatrixXd& mass, int rows, Eigen::MatrixXd& after,
                                        std::vector<bool>& after_used, const TimeStepsRequest& request, TimeStepsRun& out);

/// A sum of many terms far smaller than the total, such as a tally over 20,000 steps, whose
/// plain running sum would lose the small terms' low digits (Neumaier's compensated summation).
class RunningSum {
 public:
  void add(double x);
  [[nodiscard]] double value() const { return sum_ + carry_; }

 private:
  double sum_ = 0.0, carry_ = 0.0;
};

}  // namespace workability::jobs::detail
