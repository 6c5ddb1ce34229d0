// An operation's duration on a sea-state process or a history, by three methods that tests
// hold together (docs/method.md, "Operations made of steps"):
//   exact_distribution()  the absorbing chain over (sea state, step, progress within the step,
//                         penalty state), propagated step by step; window steps by either
//                         rule (the perfect forecast through what it has learnt of the weather
//                         ahead, perfect_forecast.cpp)
//   simulate()            Monte Carlo on the same process, with either window rule: the path
//                         is drawn ahead, so the perfect forecast looks into it
//   replay()              the operation from every start slot of a history, the history
//                         itself the perfect forecast
// The Monte Carlo and replay engines walk each path with operation_on_path(), written
// independently of the exact engine's phase table; interruptible steps use the jobs stage's
// rule table in both (jobs/job_rules.hpp), so one step equals a job exactly.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "climate/markov_chain.hpp"
#include "climate/series/series_statistics.hpp"
#include "jobs/job_duration.hpp"
#include "jobs/job_model.hpp"
#include "jobs/job_rules.hpp"
#include "operations/operation.hpp"
#include "operations/operation_weather.hpp"

namespace workability::operations {

/// One step on the weather's states, in whole time steps.
struct StepOnStates {
  std::string name;
  StepKind kind = StepKind::interruptible;
  long steps = 0;            ///< n: T_POP, work or delay in time steps
  long reference_steps = 0;  ///< window: n_R = T_R / dt
  std::vector<std::uint8_t> go;     ///< per state: within the design (stop) limit: work continues
  std::vector<std::uint8_t> start;  ///< per state: interruptible: within the resume limit; window: within OP_LIM
  jobs::JobModel job;               ///< interruptible: the step as a job on the states
  jobs::detail::RuleTable rules;    ///< interruptible: its compiled rules
};

struct OperationOnStates {
  Operation operation;
  double time_step_h = 0.0;
  std::size_t states = 0;
  std::vector<StepOnStates> steps;
  [[nodiscard]] long planned_steps() const;
};

/// The operation on `weather`'s states. InputError naming `source` (the operation file) when a
/// step is not a whole number of the weather's time steps or a job bound is exceeded.
[[nodiscard]] OperationOnStates on_states(const Operation& op, const OperationWeather& weather, const std::string& source);

/// Every distinct limit of the operation's steps [m] (design, resume, operational).
[[nodiscard]] std::vector<double> operation_limits(const Operation& op);

/// P(the n steps from now are all in `within` | state s now), per state, for the chain `p`
/// (the window probability of the current-state rule; docs/method.md, "The window decision").
[[nodiscard]] Eigen::VectorXd window_probability(const Eigen::MatrixXd& p, const std::vector<std::uint8_t>& within, long n);

/// One realisation (whole time steps). elapsed = planned + waiting + penalty when completed.
struct OperationOutcome {
  std::uint32_t elapsed = 0, waiting = 0, penalty = 0, interruptions = 0;
  bool failed = false;               ///< a window step was cut off (cut_off = fail)
  std::vector<std::uint32_t> in_step;  ///< steps spent in each operation step
};

/// Which window starts the current-state rule allows: [window step k][matrix m][state s].
using StartTable = std::vector<std::vector<std::vector<std::uint8_t>>>;
/// The table for `process` (one entry per matrix); throws InputError naming `source` when a
/// window step can never start (no state reaches the threshold in any matrix).
[[nodiscard]] StartTable current_state_starts(const OperationOnStates& op, const climate::SeaStateProcess& process,
                                              const std::string& source);

/// The operation on `states[0..]` (one per time step): false when the path ends first.
/// `rule` decides window starts; with current_state `starts` and `process` (for the matrix at
/// each step) must be given.
[[nodiscard]] bool operation_on_path(const OperationOnStates& op, std::span<const int> states, WindowRule rule,
                                     const StartTable* starts, const climate::SeaStateProcess* process,
                                     OperationOutcome& out);

/// A duration distribution with the expectations the summary reports.
struct OperationDistribution {
  /// Completion times on the grid k dt (shortfall 0); pmf sums to P(completed) within the
  /// horizon. Statistics are of the completed operations (conditional()).
  jobs::DurationDistribution completed;
  double failed = 0.0;          ///< P(a window step was cut off), cut_off = fail
  double mean_waiting_h = 0.0, mean_penalty_h = 0.0, mean_interruptions = 0.0;  ///< over all realisations
  std::vector<double> mean_step_h;  ///< mean time spent in each step [h], over all realisations
};

/// P(completed within the horizon): the sum of the completed pmf. Zero means no statistic of
/// the completed operations exists (reported empty, not 0).
[[nodiscard]] double completed_probability(const OperationDistribution& d);

/// The distribution of completed operations, normalised to one (tail scaled alike).
[[nodiscard]] jobs::DurationDistribution conditional(const OperationDistribution& d);

/// `starts` is needed for the current-state rule (may be empty otherwise).
[[nodiscard]] OperationDistribution exact_distribution(const OperationOnStates& op, const climate::SeaStateProcess& process,
                                                       const Eigen::VectorXd& start_probability, WindowRule rule,
                                                       const StartTable& starts, const jobs::ExactOptions& options = {});

struct OperationSimulation {
  OperationDistribution distribution;  ///< empirical
  std::size_t realisations = 0;
  double mean_h = 0.0, std_h = 0.0, standard_error_h = 0.0;  ///< of the completed operations
};

/// Monte Carlo with `rule`; `starts` is needed for current_state (may be empty otherwise).
[[nodiscard]] OperationSimulation simulate(const OperationOnStates& op, const climate::SeaStateProcess& process,
                                           const Eigen::VectorXd& start_probability, WindowRule rule, const StartTable& starts,
                                           const jobs::SimulationOptions& options = {});

struct OperationReplay {
  unsigned month = 0;               ///< 0: all starts; 1..12: starts in that month
  std::size_t starts = 0;           ///< starts whose operation ended (completed or failed)
  std::size_t censored = 0;         ///< starts whose operation did not end within the segment
  OperationDistribution distribution;
  double mean_h = 0.0, std_h = 0.0;
};

/// From every slot of every segment, with the perfect-forecast rule. [0]: all; [m]: month m.
[[nodiscard]] std::array<OperationReplay, 13> replay(const OperationOnStates& op, const climate::series::StateSeries& history,
                                                     int threads = 0);

}  // namespace workability::operations
