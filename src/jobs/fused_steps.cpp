#include "jobs/fused_steps.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <map>
#include <stdexcept>

#include "core/interrupt.hpp"

namespace workability::jobs::detail {

namespace {

// docs/method.md section 7, "One pass per step". Notation: after_t(r, c) is the probability of
// being unfinished in row r of column c just after step t's work, before the sea state moves;
// mass_t+1(r, (on, j)) = sum_i after_t(r, (on, i)) P(i, j) is the state at the start of step t + 1;
// the work of step t + 1 moves row r of column (on, j) to row r + shift of its target column,
// except for a few rows (the exceptions: lost work's floor, completion). So
//   after_t+1(r, target) = sum over the columns c = (on, j) feeding the target and over i of
//                          P(i, j) after_t(r - shift_c, (on, i))
// for every row, plus the exceptions. Each term is one scaled, shifted column; a tile of rows of
// the result is summed in registers over its terms and written once.

constexpr int kTile = 32;  // rows summed in registers at a time (a multiple of 8; 32 measured fastest of 8 to 64)

// The two hot loops are compiled for three instruction sets (x86-64 with AVX-512, with AVX2 and
// FMA, and the baseline) and the loader picks the best the processor has (GCC's function
// multiversioning); the sanitizer build and other compilers keep the baseline alone.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__)
#define WORKABILITY_VECTOR_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define WORKABILITY_VECTOR_CLONES
#endif

struct Term {
  std::ptrdiff_t offset = 0;  // the source cell for row r is buffer[offset + r]
  double value = 0.0;
};

// Every slot's rows [0, rows) (rows a multiple of kTile) as the sum over the slot's terms
// terms[first[a], first[a + 1]) of value * base[offset + r]; rows from valid_rows on are stored as
// zeros. partial[a * kTile + k] receives slot a's column sum in kTile parts. Slot by slot, each
// term's column is read in order (a few streams the processor's prefetcher follows), a tile of
// rows at a time summed in registers.
WORKABILITY_VECTOR_CLONES
void sum_of_terms(const double* __restrict base, double* __restrict out, std::ptrdiff_t stride, int rows, int valid_rows,
                  const Term* __restrict terms, const std::size_t* __restrict first, std::size_t slots,
                  double* __restrict partial) {
  for (std::size_t a = 0; a < slots; ++a) {
    double* p = partial + a * kTile;
    std::fill(p, p + kTile, 0.0);
    const std::size_t begin = first[a], end = first[a + 1];
    for (int r0 = 0; r0 < rows; r0 += kTile) {
      // Two sets of accumulators, so that consecutive terms do not wait on each other's additions.
      double x[kTile] = {}, y[kTile] = {};
      std::size_t e = begin;
      for (; e + 1 < end; e += 2) {
        const double* u = base + terms[e].offset + r0;
        const double* v = base + terms[e + 1].offset + r0;
        const double cu = terms[e].value, cv = terms[e + 1].value;
        for (int k = 0; k < kTile; ++k) {
          x[k] += cu * u[k];
          y[k] += cv * v[k];
        }
      }
      if (e < end) {
        const double* u = base + terms[e].offset + r0;
        const double cu = terms[e].value;
        for (int k = 0; k < kTile; ++k) x[k] += cu * u[k];
      }
      double* o = out + static_cast<std::ptrdiff_t>(a) * stride + r0;
      const int valid = std::min(kTile, valid_rows - r0);
      if (valid == kTile) {
        for (int k = 0; k < kTile; ++k) {
          o[k] = x[k] + y[k];
          p[k] += o[k];
        }
      } else {
        for (int k = 0; k < kTile; ++k) {
          o[k] = k < valid ? x[k] + y[k] : 0.0;
          p[k] += o[k];
        }
      }
    }
  }
}

// The sum of x[0, rows) in eight partial sums, so that the additions do not form one chain.
double column_total(const double* x, int rows) {
  double p[8] = {};
  int r = 0;
  for (; r + 8 <= rows; r += 8)
    for (int k = 0; k < 8; ++k) p[k] += x[r + k];
  for (int k = 0; r < rows; ++r, ++k) p[k] += x[r];
  return ((p[0] + p[1]) + (p[2] + p[3])) + ((p[4] + p[5]) + (p[6] + p[7]));
}

int round_up(int n, int m) { return (n + m - 1) / m * m; }

// The sum of w[r] x[r] over [0, rows), in eight partial sums.
double weighted_total(const double* x, const double* w, int rows) {
  double p[8] = {};
  int r = 0;
  for (; r + 8 <= rows; r += 8)
    for (int k = 0; k < 8; ++k) p[k] += w[r + k] * x[r + k];
  for (int k = 0; r < rows; ++r, ++k) p[k] += w[r] * x[r];
  return ((p[0] + p[1]) + (p[2] + p[3])) + ((p[4] + p[5]) + (p[6] + p[7]));
}

// A run of consecutive rows that the step's work sends to one place other than by the column's
// shift: lost work's floor (rows below P to row 0), the last level (to completion).
struct ExceptionRun {
  int first = 0;                      // the first row
  int count = 0;
  int dst = -1;                       // the destination row in the target column; -1: the job completes
  std::vector<double> extra_penalty;  // per row, its step's penalty less the column's (empty: all zero)
};

// One column (on, j) of the state at the start of a step.
struct MassColumn {
  int target = -1;    // the slot of the after-work column its work feeds
  int shift = 0;      // row r goes to row r + shift, but for the exceptions
  bool shifted = true;  // false: no row goes by a shift (every row is an exception)
  int state = 0;      // j
  double waiting = 0.0, interruption = 0.0;
  double penalty = 0.0;  // penalty steps of the step, the same on every shifted row
  std::vector<ExceptionRun> exceptions;  // in order of row
};

struct Source {
  int slot = 0;
  double value = 0.0;  // P(i, j): mass column (on, j) = sum of value * after-work slot (on, i)
};

// What one transition matrix makes of the map.
struct MatrixPlan {
  std::vector<Term> terms;                   // slot a's terms are [first[a], first[a + 1])
  std::vector<std::size_t> first;
  std::vector<std::vector<Source>> sources;  // per mass column
};

// Shifts and exceptions of every column, or nothing if an exception falls on a row the shift also
// fills (a restart delay moves a column's rows by two shifts, r -> r - 1 while the delay is served
// and r -> r + L after it) or the shifted rows carry different penalties. The shift is the one of
// the most rows: lost work's floor and completion are then rows shifted out of the column.
std::optional<std::vector<MassColumn>> mass_columns(const std::vector<ColumnRule>& columns, int S, int R) {
  std::vector<MassColumn> out(columns.size());
  for (std::size_t c = 0; c < columns.size(); ++c) {
    const ColumnRule& rule = columns[c];
    MassColumn& m = out[c];
    m.state = static_cast<int>(c) % S;
    m.waiting = rule.waiting;
    m.interruption = rule.interruption;
    std::map<int, long> rows_by_shift;
    for (const Segment& g : rule.segments)
      if (g.dst >= 0 && !g.reduce) rows_by_shift[g.dst - g.src] += g.len;
    m.shifted = !rows_by_shift.empty();
    long most = 0;
    for (const auto& entry : rows_by_shift)
      if (entry.second > most) {
        most = entry.second;
        m.shift = entry.first;
      }
    bool penalty_known = false;
    struct Row {
      int row, dst;
      double penalty;
    };
    std::vector<Row> rows;
    for (const Segment& g : rule.segments)
      for (int k = 0; k < g.len; ++k) {
        const int r = g.src + k;
        const int dst = g.dst < 0 ? -1 : (g.reduce ? g.dst : g.dst + k);
        const double penalty = rule.penalty.empty() ? 0.0 : rule.penalty[static_cast<std::size_t>(r)];
        if (m.shifted && dst >= 0 && dst - r == m.shift) {
          if (!penalty_known) {
            m.penalty = penalty;
            penalty_known = true;
          } else if (penalty != m.penalty) {
            return std::nullopt;
          }
          continue;
        }
        const int shifted_row = r + m.shift;
        if (m.shifted && shifted_row >= 0 && shifted_row < R) return std::nullopt;
        rows.push_back(Row{r, dst, penalty});
      }
    for (const Row& e : rows) {
      ExceptionRun* last = m.exceptions.empty() ? nullptr : &m.exceptions.back();
      if (!last || last->dst != e.dst || last->first + last->count != e.row) {
        m.exceptions.push_back(ExceptionRun{e.row, 0, e.dst, {}});
        last = &m.exceptions.back();
      }
      last->extra_penalty.push_back(e.penalty - m.penalty);
      ++last->count;
    }
    for (ExceptionRun& e : m.exceptions)
      if (std::all_of(e.extra_penalty.begin(), e.extra_penalty.end(), [](double x) { return x == 0.0; })) e.extra_penalty.clear();
  }
  return out;
}

// Rows of a slot start `front` cells into its stretch of `stride` cells; the cells before and
// after the rows stay zero, so that a shifted read past either end reads zeros.
struct Buffer {
  std::vector<double> cells;
  double* base = nullptr;  // row 0 of slot 0, aligned to 64 bytes
  Buffer(std::size_t slots, std::ptrdiff_t stride, int front) : cells(slots * static_cast<std::size_t>(stride) + 8, 0.0) {
    auto address = reinterpret_cast<std::uintptr_t>(cells.data());
    const std::uintptr_t skip = (64 - address % 64) % 64 / sizeof(double);
    base = cells.data() + skip + front;
  }
};

}  // namespace

std::optional<TimeStepsRun> run_fused_steps(const RuleTable& rules, const std::vector<ColumnRule>& columns,
                                            const climate::SeaStateProcess& process, const Eigen::MatrixXd& mass,
                                            const TimeStepsRequest& request) {
  if (request.max_steps == 0) return std::nullopt;
  const int S = rules.states;
  const int R = rules.phases / 2;
  const int C = 2 * S;
  auto planned = mass_columns(columns, S, R);
  if (!planned) return std::nullopt;
  std::vector<MassColumn> mc = std::move(*planned);

  // 1. Slots: the after-work columns some column's work feeds; the others stay zero.
  std::vector<int> slot_of(static_cast<std::size_t>(C), -1), column_of_slot;
  int max_shift = 0, min_shift = 0;
  for (int c = 0; c < C; ++c) {
    const int target = columns[static_cast<std::size_t>(c)].target_on * S + c % S;
    if (slot_of[static_cast<std::size_t>(target)] < 0) {
      slot_of[static_cast<std::size_t>(target)] = static_cast<int>(column_of_slot.size());
      column_of_slot.push_back(target);
    }
    MassColumn& col = mc[static_cast<std::size_t>(c)];
    col.target = slot_of[static_cast<std::size_t>(target)];
    max_shift = std::max(max_shift, col.shift);
    min_shift = std::min(min_shift, col.shift);
  }
  const std::size_t slots = column_of_slot.size();
  const int tile_rows = round_up(R, kTile);
  const int front = round_up(max_shift, 8);
  const auto stride = static_cast<std::ptrdiff_t>(round_up(front + tile_rows - min_shift + kTile, 8));

  // 2. The terms of every transition matrix.
  std::vector<MatrixPlan> plans(process.matrices.size());
  for (std::size_t m = 0; m < plans.size(); ++m) {
    const Eigen::MatrixXd& P = process.matrices[m];
    MatrixPlan& plan = plans[m];
    std::vector<std::vector<Term>> terms(slots);
    plan.sources.resize(static_cast<std::size_t>(C));
    for (int c = 0; c < C; ++c) {
      const int half = c / S * S, j = c % S;
      auto& sources = plan.sources[static_cast<std::size_t>(c)];
      for (int i = 0; i < S; ++i) {
        const int slot = slot_of[static_cast<std::size_t>(half + i)];
        if (P(i, j) == 0.0 || slot < 0) continue;
        sources.push_back(Source{slot, P(i, j)});
      }
      const MassColumn& col = mc[static_cast<std::size_t>(c)];
      if (!col.shifted) continue;
      for (const Source& s : sources)
        terms[static_cast<std::size_t>(col.target)].push_back(Term{s.slot * stride - col.shift, s.value});
    }
    plan.first.push_back(0);
    for (const auto& slot_terms : terms) {
      plan.terms.insert(plan.terms.end(), slot_terms.begin(), slot_terms.end());
      plan.first.push_back(plan.terms.size());
    }
  }

  // 3. Step 0's work by the reference engine, from the given state.
  TimeStepsRun out;
  out.one_pass = true;
  if (request.interrupted_by_row) out.interrupted_by_row.assign(static_cast<std::size_t>(R), 0.0);
  RunningSum interruptions, waiting, penalty;
  const long levels = R / rules.steps_needed;
  const long reach = std::max(0L, request.first_progress);
  auto rows_at = [&](std::size_t t) {  // rows that can hold mass at the start of step t
    return static_cast<int>(std::min<long>(R, (reach + static_cast<long>(t) + 1) * levels));
  };
  Buffer now(slots, stride, front), next(slots, stride, front);
  std::vector<double> total(slots, 0.0);
  {
    Eigen::MatrixXd after = Eigen::MatrixXd::Zero(R, C);
    std::vector<bool> used(static_cast<std::size_t>(C), false);
    const StepTally first = work_by_columns(columns, S, mass, rows_at(0), after, used, request, out);
    out.finished.push_back(first.finished);
    interruptions.add(first.interruptions);
    waiting.add(first.waiting);
    penalty.add(first.penalty);
    for (int col = 0; col < C; ++col) {
      const int slot = slot_of[static_cast<std::size_t>(col)];
      if (slot < 0) {
        if (used[static_cast<std::size_t>(col)]) throw std::logic_error("one-pass steps: mass outside the slots");
        continue;
      }
      std::copy_n(after.col(col).data(), R, now.base + slot * stride);
      total[static_cast<std::size_t>(slot)] = column_total(now.base + slot * stride, R);
    }
  }

  // 4. The steps.
  std::vector<double> column_mass(static_cast<std::size_t>(C), 0.0), partial(slots * kTile, 0.0);
  for (std::size_t t = 1;; ++t) {
    const MatrixPlan& plan = plans[process.schedule[(process.offset + t - 1) % process.schedule.size()]];
    // The state at the start of step t, column by column, from the totals after step t - 1's work.
    double remaining = 0.0;
    for (int c = 0; c < C; ++c) {
      double sum = 0.0;
      for (const Source& s : plan.sources[static_cast<std::size_t>(c)]) sum += s.value * total[static_cast<std::size_t>(s.slot)];
      column_mass[static_cast<std::size_t>(c)] = sum;
      remaining += sum;
    }
    if (remaining < request.tail_tolerance || t == request.max_steps) {
      out.remaining = remaining;
      break;
    }
    if (t % 64 == 0) throw_if_interrupted();
    StepTally step;
    for (int c = 0; c < C; ++c) {
      const MassColumn& col = mc[static_cast<std::size_t>(c)];
      step.waiting += col.waiting * column_mass[static_cast<std::size_t>(c)];
      step.interruptions += col.interruption * column_mass[static_cast<std::size_t>(c)];
      step.penalty += col.penalty * column_mass[static_cast<std::size_t>(c)];
    }
    // Every shifted row at once; rows beyond those that can hold mass after this step are zeros.
    const int rows = rows_at(t);
    const int computed = std::min(tile_rows, round_up(rows_at(t + 1), kTile));
    // The interrupted mass row by row, where asked for (the level passages' floor bound): the
    // interrupting columns draw on few sources (the workable states next to the limit).
    if (request.interrupted_by_row)
      for (int c = 0; c < C; ++c) {
        if (mc[static_cast<std::size_t>(c)].interruption == 0.0 || column_mass[static_cast<std::size_t>(c)] == 0.0) continue;
        double* tally = out.interrupted_by_row.data();
        for (const Source& s : plan.sources[static_cast<std::size_t>(c)]) {
          const double* x = now.base + s.slot * stride;
          for (int r = 0; r < rows; ++r) tally[r] += s.value * x[r];
        }
      }
    sum_of_terms(now.base, next.base, stride, computed, R, plan.terms.data(), plan.first.data(), slots, partial.data());
    for (std::size_t a = 0; a < slots; ++a) {
      double sum = 0.0;
      for (int k = 0; k < kTile; ++k) sum += partial[a * kTile + static_cast<std::size_t>(k)];
      total[a] = sum;
    }
    // The exceptions, a run of rows at a time (a run's rows all go to one place).
    if (request.finished_by_state) out.finished_by_state.resize(out.finished_by_state.size() + static_cast<std::size_t>(S), 0.0);
    for (int c = 0; c < C; ++c) {
      const MassColumn& col = mc[static_cast<std::size_t>(c)];
      const auto& sources = plan.sources[static_cast<std::size_t>(c)];
      if (column_mass[static_cast<std::size_t>(c)] == 0.0) continue;
      for (const ExceptionRun& e : col.exceptions) {
        if (e.first >= rows) break;
        const int count = std::min(e.count, rows - e.first);
        double value = 0.0, extra = 0.0;
        for (const Source& s : sources) {
          const double* x = now.base + s.slot * stride + e.first;
          value += s.value * column_total(x, count);
          if (!e.extra_penalty.empty()) extra += s.value * weighted_total(x, e.extra_penalty.data(), count);
        }
        if (value == 0.0) continue;
        step.penalty += extra;
        if (e.dst >= 0) {
          next.base[col.target * stride + e.dst] += value;
          total[static_cast<std::size_t>(col.target)] += value;
        } else {
          step.finished += value;
          if (request.finished_by_state)
            out.finished_by_state[(out.finished.size()) * static_cast<std::size_t>(S) + static_cast<std::size_t>(col.state)] += value;
        }
      }
    }
    out.finished.push_back(step.finished);
    interruptions.add(step.interruptions);
    waiting.add(step.waiting);
    penalty.add(step.penalty);
    std::swap(now, next);
  }
  out.interruptions = interruptions.value();
  out.waiting_steps = waiting.value();
  out.penalty_steps = penalty.value();
  return out;
}

}  // namespace workability::jobs::detail
