#include "jobs/time_steps.hpp"

#include <algorithm>
#include <cstddef>
#include <stdexcept>

#include "core/interrupt.hpp"

namespace workability::jobs::detail {

namespace {

// The exact propagation works on columns: the probability mass of all phases with work on
// (or off) and sea state s is one contiguous vector over r, the rest of the phase (progress
// and delay). In one column the rules of job_rules.hpp move whole runs of r together (work:
// r -> r + 1; waiting: r -> r; lost work: r -> max(r - P, 0)), so each column's step is a few
// vector additions instead of one table look-up per cell. The runs ("segments") are derived
// from the rule table itself, so this engine and the Monte Carlo one apply the same rules.
struct Segment {
  int src = 0;         // first r in the source column
  int len = 0;         // number of consecutive r
  int dst = 0;         // first r in the destination column; -1: the job completes
  bool reduce = false; // all len sources go to the single cell dst
};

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

struct ColumnRule {
  int target_on = 0;               // destination column is target_on * S + s
  std::vector<Segment> segments;
  double waiting = 0.0;            // 1 if the step is waited (same for the whole column)
  double interruption = 0.0;       // 1 if the step interrupts work
  std::vector<double> penalty;     // penalty steps per r (empty when none)
};

std::vector<ColumnRule> column_rules(const detail::RuleTable& rules) {
  const int S = rules.states;
  const int R = rules.phases / 2;
  // Phase q = (p * 2 + on) * L + d with L delay levels; r = p * L + d.
  const int L = rules.phases / static_cast<int>(rules.steps_needed) / 2;
  auto phase = [&](int on, int r) { return ((r / L) * 2 + on) * L + r % L; };
  auto split = [&](int q, int& on, int& r) {
    on = (q / L) % 2;
    r = (q / (2 * L)) * L + q % L;
  };
  std::vector<ColumnRule> out(static_cast<std::size_t>(2 * S));
  for (int on = 0; on < 2; ++on)
    for (int s = 0; s < S; ++s) {
      ColumnRule& c = out[static_cast<std::size_t>(on * S + s)];
      bool any_penalty = false, target_known = false;
      std::vector<double> penalty(static_cast<std::size_t>(R), 0.0);
      for (int r = 0; r < R; ++r) {
        const detail::Action& a = rules.at(phase(on, r), s);
        int dst = -1, dst_on = 0;
        if (a.next_phase >= 0) split(a.next_phase, dst_on, dst);
        if (r == 0) {
          c.waiting = a.waiting;
          c.interruption = a.interruption;
        }
        // The destination column is the one of the first row that does not complete (in a job
        // of one step, row 0 completes).
        if (a.next_phase >= 0 && !target_known) {
          c.target_on = dst_on;
          target_known = true;
        } else if (a.next_phase >= 0 && dst_on != c.target_on) {
          throw std::logic_error("job rules: one column maps to two columns");
        }
        penalty[static_cast<std::size_t>(r)] = a.penalty_steps;
        any_penalty = any_penalty || a.penalty_steps > 0;
        Segment* last = c.segments.empty() ? nullptr : &c.segments.back();
        if (last && last->src + last->len == r) {
          if (dst == -1 && last->dst == -1) { ++last->len; continue; }
          if (dst >= 0 && last->dst >= 0 && !last->reduce && dst == last->dst + last->len) { ++last->len; continue; }
          if (dst >= 0 && last->dst == dst && (last->reduce || last->len == 1)) { last->reduce = true; ++last->len; continue; }
        }
        c.segments.push_back(Segment{r, 1, dst, false});
      }
      if (any_penalty) c.penalty = std::move(penalty);
    }
  return out;
}

}  // namespace

TimeStepsRun run_time_steps(const RuleTable& rules, const climate::SeaStateProcess& process, Eigen::MatrixXd mass,
                            const TimeStepsRequest& request) {
  const int S = rules.states;
  const int R = rules.phases / 2;
  if (mass.rows() != R || mass.cols() != 2 * S) throw std::invalid_argument("run_time_steps: mass is not rows x (2 x states)");
  const auto columns = column_rules(rules);
  const auto levels = static_cast<std::size_t>(R / rules.steps_needed);  // delay levels per progress step
  const auto reach = static_cast<std::size_t>(std::max(0L, request.first_progress));
  TimeStepsRun out;
  if (request.interrupted_by_row) out.interrupted_by_row.assign(static_cast<std::size_t>(R), 0.0);
  Eigen::MatrixXd after(R, 2 * S);
  std::vector<bool> after_used(static_cast<std::size_t>(2 * S), false);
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
    double finished = 0.0;
    if (request.finished_by_state) out.finished_by_state.resize(out.finished_by_state.size() + static_cast<std::size_t>(S), 0.0);
    for (int col = 0; col < 2 * S; ++col) {
      const ColumnRule& c = columns[static_cast<std::size_t>(col)];
      const double* m = mass.col(col).data();
      const double total = mass.col(col).head(rows).sum();
      if (total == 0.0) continue;
      out.waiting_steps += c.waiting * total;
      out.interruptions += c.interruption * total;
      if (request.interrupted_by_row && c.interruption > 0.0)
        Eigen::Map<Eigen::VectorXd>(out.interrupted_by_row.data(), rows) += mass.col(col).head(rows);
      if (!c.penalty.empty()) out.penalty_steps += Eigen::Map<const Eigen::VectorXd>(c.penalty.data(), rows).dot(mass.col(col).head(rows));
      after_used[static_cast<std::size_t>(c.target_on * S + col % S)] = true;
      double* a = after.col(c.target_on * S + col % S).data();
      for (const Segment& g : c.segments) {
        if (g.src >= rows) break;  // segments are in order of r
        const int len = std::min(g.len, rows - g.src);
        if (g.dst < 0) {
          double sum = 0.0;
          for (int i = 0; i < len; ++i) sum += m[g.src + i];
          finished += sum;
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
    out.finished.push_back(finished);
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
  return out;
}

}  // namespace workability::jobs::detail
