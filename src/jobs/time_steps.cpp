#include "jobs/time_steps.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>

#include "core/interrupt.hpp"
#include "jobs/column_rules.hpp"
#include "jobs/fused_steps.hpp"

namespace workability::jobs::detail {

namespace {

// Row-wise non-zeros of a transition matrix.
struct SparseMatrix {
  std::vector<std::size_t> begin;  // per row i: entries [begin[i], begin[i + 1])
  std::vector<int> target;
  std::vector<double> value;
  explicit SparseMatrix(const Eigen::MatrixXd& m) {
    begin.push_back(0);
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
      for (Eigen::Index j = 0; j < m.cols(); ++j)
        if (m(i, j) != 0.0) {
          target.push_back(static_cast<int>(j));
          value.push_back(m(i, j));
        }
      begin.push_back(target.size());
    }
  }
};

}  // namespace

StepTally work_by_columns(const std::vector<ColumnRule>& columns, int S, const Eigen::MatrixXd& mass, int rows, Eigen::MatrixXd& after,
                          std::vector<bool>& after_used, const TimeStepsRequest& request, TimeStepsRun& out) {
  StepTally step;
  if (request.finished_by_state) out.finished_by_state.resize(out.finished_by_state.size() + static_cast<std::size_t>(S), 0.0);
  for (int col = 0; col < 2 * S; ++col) {
    const ColumnRule& c = columns[static_cast<std::size_t>(col)];
    const double* m = mass.col(col).data();
    const double total = mass.col(col).head(rows).sum();
    if (total == 0.0) continue;
    step.waiting += c.waiting * total;
    step.interruptions += c.interruption * total;
    if (request.interrupted_by_row && c.interruption > 0.0)
      Eigen::Map<Eigen::VectorXd>(out.interrupted_by_row.data(), rows) += mass.col(col).head(rows);
    if (!c.penalty.empty()) step.penalty += Eigen::Map<const Eigen::VectorXd>(c.penalty.data(), rows).dot(mass.col(col).head(rows));
    after_used[static_cast<std::size_t>(c.target_on * S + col % S)] = true;
    double* a = after.col(c.target_on * S + col % S).data();
    for (const Segment& g : c.segments) {
      if (g.src >= rows) break;  // segments are in order of r
      const int len = std::min(g.len, rows - g.src);
      if (g.dst < 0) {
        double sum = 0.0;
        for (int i = 0; i < len; ++i) sum += m[g.src + i];
        step.finished += sum;
        if (request.finished_by_state) out.finished_by_state[out.finished.size() * static_cast<std::size_t>(S) + static_cast<std::size_t>(col % S)] += sum;
      } else if (g.reduce) {
        double sum = 0.0;
        for (int i = 0; i < len; ++i) sum += m[g.src + i];
        a[g.dst] += sum;
      } else {
        for (int i = 0; i < len; ++i) a[g.dst + i] += m[g.src + i];
      }
    }
  }
  return step;
}

void RunningSum::add(double x) {
  const double t = sum_ + x;
  carry_ += std::abs(sum_) >= std::abs(x) ? (sum_ - t) + x : (x - t) + sum_;
  sum_ = t;
}

namespace {

// The reference engine: the step's work column by column, then the weather's move as one
// product per half (dense chains) or one vector addition per non-zero entry (sparse ones).
TimeStepsRun run_by_columns(const RuleTable& rules, const std::vector<ColumnRule>& columns, const climate::SeaStateProcess& process,
                            Eigen::MatrixXd mass, const TimeStepsRequest& request) {
  const int S = rules.states;
  const int R = rules.phases / 2;
  const auto levels = static_cast<std::size_t>(R / rules.steps_needed);  // delay levels per progress step
  const auto reach = static_cast<std::size_t>(std::max(0L, request.first_progress));
  TimeStepsRun out;
  if (request.interrupted_by_row) out.interrupted_by_row.assign(static_cast<std::size_t>(R), 0.0);
  Eigen::MatrixXd after(R, 2 * S);
  std::vector<bool> after_used(static_cast<std::size_t>(2 * S), false);
  RunningSum interruptions, waiting, penalty;
  std::vector<SparseMatrix> sparse;
  std::vector<bool> dense;
  for (const auto& m : process.matrices) {
    sparse.emplace_back(m);
    dense.push_back(2 * sparse.back().value.size() > static_cast<std::size_t>(m.size()));  // over half the entries non-zero
  }
  for (std::size_t t = 0; t < request.max_steps; ++t) {
    if (t % 64 == 0) throw_if_interrupted();
    // Progress grows by at most one step per step, so at step t only r = p L + d with
    // p <= first_progress + t can hold mass (L delay levels): the rows beyond are exact zeros and
    // are skipped (a long job's first steps cost little).
    const int rows = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(R), (reach + t + 1) * levels));
    const int next_rows = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(R), (reach + t + 2) * levels));
    // 1. The step's work, given the sea state of this step.
    const bool all_rows = next_rows == R;  // whole-matrix operations are faster than blocks
    if (all_rows) after.setZero();
    else after.topRows(next_rows).setZero();
    std::fill(after_used.begin(), after_used.end(), false);
    const StepTally step = work_by_columns(columns, S, mass, rows, after, after_used, request, out);
    out.finished.push_back(step.finished);
    interruptions.add(step.interruptions);
    waiting.add(step.waiting);
    penalty.add(step.penalty);
    // 2. The sea state moves on: mass(r, on, j) = sum_i after(r, on, i) P(i, j), over the
    //    non-zero entries of P only and skipping empty columns (with work on, only the
    //    workable states' columns hold mass after step 1).
    const std::size_t m = process.schedule[(process.offset + t) % process.schedule.size()];
    if (dense[m]) {
      // A dense chain (counted from a series): one matrix product per half reads and writes each
      // column once, instead of one pass per non-zero entry.
      if (all_rows) {
        mass.leftCols(S).noalias() = after.leftCols(S) * process.matrices[m];
        mass.rightCols(S).noalias() = after.rightCols(S) * process.matrices[m];
      } else {
        mass.topRows(next_rows).leftCols(S).noalias() = after.topRows(next_rows).leftCols(S) * process.matrices[m];
        mass.topRows(next_rows).rightCols(S).noalias() = after.topRows(next_rows).rightCols(S) * process.matrices[m];
      }
    } else {
      const SparseMatrix& p = sparse[m];
      if (all_rows) mass.setZero();
      else mass.topRows(next_rows).setZero();
      for (int col = 0; col < 2 * S; ++col) {
        if (!after_used[static_cast<std::size_t>(col)]) continue;
        const int half = col / S * S, i = col % S;
        for (std::size_t e = p.begin[static_cast<std::size_t>(i)]; e < p.begin[static_cast<std::size_t>(i) + 1]; ++e)
          mass.col(half + p.target[e]).head(next_rows) += p.value[e] * after.col(col).head(next_rows);
      }
    }
    const double remaining = all_rows ? mass.sum() : mass.topRows(next_rows).sum();
    if (remaining < request.tail_tolerance || t + 1 == request.max_steps) {
      out.remaining = remaining;
      break;
    }
  }
  out.interruptions = interruptions.value();
  out.waiting_steps = waiting.value();
  out.penalty_steps = penalty.value();
  return out;
}

}  // namespace

TimeStepsRun run_time_steps(const RuleTable& rules, const climate::SeaStateProcess& process, Eigen::MatrixXd mass,
                            const TimeStepsRequest& request) {
  const int S = rules.states;
  const int R = rules.phases / 2;
  if (mass.rows() != R || mass.cols() != 2 * S) throw std::invalid_argument("run_time_steps: mass is not rows x (2 x states)");
  const auto columns = column_rules(rules);
  if (!request.by_columns)
    if (auto fused = run_fused_steps(rules, columns, process, mass, request)) return std::move(*fused);
  return run_by_columns(rules, columns, process, std::move(mass), request);
}

}  // namespace workability::jobs::detail
