// The exact engine's step in one pass (docs/method.md section 7, "One pass per step"), internal
// to the jobs stage. The reference engine (time_steps.cpp) does a step's work column by column
// into a second matrix and then moves the sea state, one pass over the whole matrix for every
// non-zero of the transition matrix. Here the sea state's move and the next step's work are one
// linear map: each column of the state after a step's work is a sum of shifted columns of the
// state after the previous step's work, computed a tile of rows at a time in registers, with the
// few rows the work sends elsewhere (the floor of lost work, completion) added a run at a time.
// A large step is summed in two parts of the rows, on two threads where the request gives them
// (docs/method.md section 7, "Two parts of the rows").
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Dense>

#include "climate/markov_chain.hpp"
#include "jobs/column_rules.hpp"
#include "jobs/job_rules.hpp"
#include "jobs/time_steps.hpp"

namespace workability::jobs::detail {

/// Runs the steps as run_time_steps() does, or returns nothing where the rules do not have the
/// form this engine needs (a column whose rows go to two columns, or by two shifts that overlap),
/// and the caller runs the reference engine. The job rules of job_rules.cpp always have it; the
/// check guards the rule table against a change that would break it.
[[nodiscard]] std::optional<TimeStepsRun> run_fused_steps(const RuleTable& rules, const std::vector<ColumnRule>& columns,
                                                          const climate::SeaStateProcess& process, const Eigen::MatrixXd& mass,
                                                          const TimeStepsRequest& request);

}  // namespace workability::jobs::detail
