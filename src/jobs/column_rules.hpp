// The job rules of job_rules.hpp as moves of whole runs of rows, column by column (internal to
// the jobs stage; docs/method.md section 7, "How the exact engine spends its time").
//
// The exact engines hold the probability of every unfinished phase in a matrix: rows
// r = p L + d (progress p, delay d, L delay levels), columns on * S + s (work on or off, sea
// state s). In one column a step's work moves runs of consecutive rows together (work:
// r -> r + L; waiting: r -> r; lost work: r -> max(r - P L, 0)), so a column's step is a few
// vector additions. The runs ("segments") are read off the rule table itself, so every engine
// applies the very rules the Monte Carlo engine samples.
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "jobs/job_rules.hpp"

namespace workability::jobs::detail {

struct Segment {
  int src = 0;          ///< first r in the source column
  int len = 0;          ///< number of consecutive r
  int dst = 0;          ///< first r in the destination column; -1: the job completes
  bool reduce = false;  ///< all len sources go to the single cell dst
};

struct ColumnRule {
  int target_on = 0;            ///< destination column is target_on * S + s
  std::vector<Segment> segments;///< in order of r, covering every row
  double waiting = 0.0;         ///< 1 if the step is waited (the same for the whole column)
  double interruption = 0.0;    ///< 1 if the step interrupts work
  std::vector<double> penalty;  ///< penalty steps per r (empty when none)
};

/// One rule per column on * S + s, 2 S in all.
[[nodiscard]] std::vector<ColumnRule> column_rules(const RuleTable& rules);

}  // namespace workability::jobs::detail
