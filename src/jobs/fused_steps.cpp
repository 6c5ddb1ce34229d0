#include "jobs/fused_steps.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <stdexcept>

#include "core/interrupt.hpp"

namespace workability::jobs::detail {

namespace {

// docs/method.md section 7, "One pass per step". Here a column is (on, d, s): work on or off,
// restart delay d still to serve, sea state s; its rows are the progress p. after_t(p, c) is the
// probability of being unfinished there just after step t's work, before the sea state moves;
// mass_t+1(p, (on, d, j)) = sum_i after_t(p, (on, d, i)) P(i, j) is the state at the start of
// step t + 1; the work of step t + 1 moves row p of column (on, d, j) to row p + shift of one
// target column, except for a few rows (the exceptions: lost work's floor, completion). So
//   after_t+1(p, target) = sum over the columns c = (on, d, j) feeding the target and over i of
//                          P(i, j) after_t(p - shift_c, (on, d, i))
// for every row, plus the exceptions. Each term is one scaled, shifted column; a tile of rows of
// the result is summed in registers over its terms and written once.

constexpr int kTile = 48;  // rows summed in registers at a time (a multiple of 8; 48 measured fastest of 16 to 120)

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

// Eight doubles as one value (GCC's and Clang's vector extension): one AVX-512 register where the
// clone has them, two AVX2 or four SSE2 registers otherwise. `Lanes` may sit at any 8-byte
// boundary; it may alias the doubles of the buffers, as the compilers' own intrinsic types do.
constexpr int kLanes = 8;
typedef double Lanes __attribute__((vector_size(64), aligned(8), may_alias));

// Every slot's first `blocks` blocks of 8 rows from row `lead` as the sum over the slot's terms
// terms[first[a], first[a + 1]) of value * base[offset + r], in tiles of kTile rows and a last tile
// of the blocks left; rows [0, lead) and rows from valid_rows on are stored as zeros (the rows past
// the last block are left as they are: zero, as no step writes fewer rows than the one before).
// partial[a * kLanes + k] receives slot a's column sum in kLanes parts. Slot by slot, each term's
// column is read in order (a few streams the processor's prefetcher follows), a tile of rows at a
// time summed in registers. (Lanes are read and written through casts, not passed to or returned
// from functions, so that no clone's calling convention depends on the register width.)
WORKABILITY_VECTOR_CLONES
void sum_of_terms(const double* __restrict base, double* __restrict out, std::ptrdiff_t stride, int blocks, int valid_rows,
                  const Term* __restrict terms, const std::size_t* __restrict first, const int* __restrict lead, std::size_t slots,
                  double* __restrict partial) {
  constexpr int V = kTile / kLanes;
  for (std::size_t a = 0; a < slots; ++a) {
    Lanes& column_sum = *reinterpret_cast<Lanes*>(partial + a * kLanes);
    column_sum = Lanes{};
    const std::size_t begin = first[a], end = first[a + 1];
    double* column = out + static_cast<std::ptrdiff_t>(a) * stride;
    const int start = lead[a], stop = start + kLanes * blocks;
    std::fill(column, column + start, 0.0);
    for (int r0 = start; r0 < stop; r0 += kTile) {
      const int tile_blocks = std::min(V, (stop - r0 + kLanes - 1) / kLanes);  // V but in the last tile
      // Two sets of accumulators, so that consecutive terms do not wait on each other's additions.
      Lanes x[V] = {}, y[V] = {};
      std::size_t e = begin;
      for (; e + 1 < end; e += 2) {
        const double* u = base + terms[e].offset + r0;
        const double* v = base + terms[e + 1].offset + r0;
        const double cu = terms[e].value, cv = terms[e + 1].value;
        for (int k = 0; k < V; ++k)
          if (k < tile_blocks) {
            x[k] += cu * *reinterpret_cast<const Lanes*>(u + kLanes * k);
            y[k] += cv * *reinterpret_cast<const Lanes*>(v + kLanes * k);
          }
      }
      if (e < end) {
        const double* u = base + terms[e].offset + r0;
        const double cu = terms[e].value;
        for (int k = 0; k < V; ++k)
          if (k < tile_blocks) x[k] += cu * *reinterpret_cast<const Lanes*>(u + kLanes * k);
      }
      for (int k = 0; k < V; ++k) x[k] += y[k];
      const int valid = std::max(0, std::min(tile_blocks * kLanes, valid_rows - r0));
      if (valid < tile_blocks * kLanes) {  // the last rows of the job: zeros past valid_rows
        double cells[kTile];
        for (int k = 0; k < V; ++k) *reinterpret_cast<Lanes*>(cells + kLanes * k) = x[k];
        std::fill(cells + valid, cells + kTile, 0.0);
        for (int k = 0; k < V; ++k) x[k] = *reinterpret_cast<const Lanes*>(cells + kLanes * k);
      }
      double* o = column + r0;
      for (int k = 0; k < V; ++k)
        if (k < tile_blocks) {
          *reinterpret_cast<Lanes*>(o + kLanes * k) = x[k];
          column_sum += x[k];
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
// shift: lost work's floor (progress below P to 0), the last level (to completion).
struct ExceptionRun {
  int first = 0;                      // the first row
  int count = 0;
  int dst = -1;                       // the destination row in the target column; -1: the job completes
  std::vector<double> extra_penalty;  // per row, its step's penalty less the column's (empty: all zero)
  std::size_t shape = 0;              // its (first, count, extra_penalty) among the runs' shapes
};

// What the exception runs of all columns read of a source column: the sum of rows
// [first, first + count) and, with penalty weights, their weighted sum. Runs of one shape in
// different columns (lost work's floor in every interrupting column, say) share one sum per
// slot and step.
struct RunShape {
  int first = 0, count = 0;
  std::vector<double> extra_penalty;
  std::vector<char> read;  // per slot: some run of this shape reads it
};

// One column (on, d, j) of the state at the start of a step.
struct MassColumn {
  int target = -1;      // the after-work column its work feeds (an index of the same kind; later a slot)
  int shift = 0;        // row p goes to row p + shift, but for the exceptions
  bool shifted = true;  // false: no row goes by a shift (every row is an exception)
  int state = 0;        // j
  int on = 0, delay = 0;
  double waiting = 0.0, interruption = 0.0;
  double penalty = 0.0;  // penalty steps of the step, the same on every shifted row
  std::vector<ExceptionRun> exceptions;  // in order of row
};

struct Source {
  int slot = 0;
  double value = 0.0;  // P(i, j): mass column (on, d, j) = sum of value * after-work slot (on, d, i)
};

// What one transition matrix makes of the map.
struct MatrixPlan {
  std::vector<Term> terms;                   // slot a's terms are [first[a], first[a + 1])
  std::vector<std::size_t> first;
  std::vector<std::vector<Source>> sources;  // per mass column
};

// Columns (on, d, s) are numbered (on L + d) S + s with L delay levels.
int column_index(int on, int d, int s, int L, int S) { return (on * L + d) * S + s; }

// Every column's target, shift and exceptions, read off the rule table, or nothing if a column
// feeds two columns, its rows' flags or shifted rows' penalties differ, or an exception falls on
// a row the shift also fills. The shift is the one of the most rows: lost work's floor and
// completion are then rows shifted out of the column.
std::optional<std::vector<MassColumn>> mass_columns(const RuleTable& rules) {
  const int S = rules.states;
  const int n = static_cast<int>(rules.steps_needed);
  const int L = rules.phases / 2 / n;
  std::vector<MassColumn> out(static_cast<std::size_t>(2 * L * S));
  struct Row {
    int p, dst;
    double penalty;
  };
  for (int on = 0; on < 2; ++on)
    for (int d = 0; d < L; ++d)
      for (int s = 0; s < S; ++s) {
        MassColumn& m = out[static_cast<std::size_t>(column_index(on, d, s, L, S))];
        m.state = s;
        m.on = on;
        m.delay = d;
        std::vector<Row> rows;
        std::map<int, long> rows_by_shift;
        for (int p = 0; p < n; ++p) {
          const Action& a = rules.at((p * 2 + on) * L + d, s);
          if (p == 0) {
            m.waiting = a.waiting;
            m.interruption = a.interruption;
          } else if (a.waiting != m.waiting || a.interruption != m.interruption) {
            return std::nullopt;
          }
          int dst = -1;
          if (a.next_phase >= 0) {
            const int q = a.next_phase;
            const int target = column_index((q / L) % 2, q % L, s, L, S);
            if (m.target >= 0 && target != m.target) return std::nullopt;
            m.target = target;
            dst = q / (2 * L);
            ++rows_by_shift[dst - p];
          }
          rows.push_back(Row{p, dst, static_cast<double>(a.penalty_steps)});
        }
        if (m.target < 0) m.target = column_index(on, d, s, L, S);  // every row completes
        m.shifted = !rows_by_shift.empty();
        long most = 0;
        for (const auto& entry : rows_by_shift)
          if (entry.second > most) {
            most = entry.second;
            m.shift = entry.first;
          }
        bool penalty_known = false;
        std::vector<Row> exceptions;
        for (const Row& r : rows) {
          if (m.shifted && r.dst >= 0 && r.dst - r.p == m.shift) {
            if (!penalty_known) {
              m.penalty = r.penalty;
              penalty_known = true;
            } else if (r.penalty != m.penalty) {
              return std::nullopt;
            }
            continue;
          }
          const int shifted_row = r.p + m.shift;
          if (m.shifted && shifted_row >= 0 && shifted_row < n) return std::nullopt;
          exceptions.push_back(r);
        }
        for (const Row& e : exceptions) {
          ExceptionRun* last = m.exceptions.empty() ? nullptr : &m.exceptions.back();
          if (!last || last->dst != e.dst || last->first + last->count != e.p) {
            m.exceptions.push_back(ExceptionRun{e.p, 0, e.dst, {}});
            last = &m.exceptions.back();
          }
          last->extra_penalty.push_back(e.penalty - m.penalty);
          ++last->count;
        }
        for (ExceptionRun& e : m.exceptions)
          if (std::all_of(e.extra_penalty.begin(), e.extra_penalty.end(), [](double x) { return x == 0.0; }))
            e.extra_penalty.clear();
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

// Each column's mass at the start of a step from the slots' totals after the last step's work,
// and their sum. (This and the next are functions of their own so that their sums stay in
// registers: inlined into the long step loop, GCC 12 kept them in memory.)
[[gnu::noinline]] double masses_at_step_start(const std::vector<std::vector<Source>>& sources, const std::vector<double>& total,
                                              std::vector<double>& column_mass) {
  double remaining = 0.0;
  for (std::size_t c = 0; c < sources.size(); ++c) {
    double sum = 0.0;
    for (const Source& s : sources[c]) sum += s.value * total[static_cast<std::size_t>(s.slot)];
    column_mass[c] = sum;
    remaining += sum;
  }
  return remaining;
}

// The step's waiting, interruptions and penalty on its shifted rows, from the columns' masses.
[[gnu::noinline]] StepTally tally_of_step(const std::vector<MassColumn>& columns, const std::vector<double>& column_mass) {
  double waiting = 0.0, interruptions = 0.0, penalty = 0.0;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    waiting += columns[c].waiting * column_mass[c];
    interruptions += columns[c].interruption * column_mass[c];
    penalty += columns[c].penalty * column_mass[c];
  }
  StepTally out;
  out.waiting = waiting;
  out.interruptions = interruptions;
  out.penalty = penalty;
  return out;
}

}  // namespace

std::optional<TimeStepsRun> run_fused_steps(const RuleTable& rules, const std::vector<ColumnRule>& columns,
                                            const climate::SeaStateProcess& process, const Eigen::MatrixXd& mass,
                                            const TimeStepsRequest& request) {
  if (request.max_steps == 0) return std::nullopt;
  const int S = rules.states;
  const int R = rules.phases / 2;                     // rows of the reference layout, r = p L + d
  const int n = static_cast<int>(rules.steps_needed);  // rows here: progress p
  const int L = R / n;
  const int C = 2 * L * S;
  auto planned = mass_columns(rules);
  if (!planned) return std::nullopt;
  std::vector<MassColumn> mc = std::move(*planned);

  // 1. Slots: the after-work columns some column's work feeds; the others stay zero.
  std::vector<int> slot_of(static_cast<std::size_t>(C), -1);
  std::size_t slots = 0;
  int max_shift = 0, min_shift = 0;
  for (MassColumn& col : mc) {
    const auto target = static_cast<std::size_t>(col.target);
    if (slot_of[target] < 0) slot_of[target] = static_cast<int>(slots++);
    col.target = slot_of[target];
    if (!col.shifted) continue;
    max_shift = std::max(max_shift, col.shift);
    min_shift = std::min(min_shift, col.shift);
  }
  // A slot's tiles start `lead` rows up (0 to 7), the shift of most of the columns feeding it
  // modulo 8: its terms' reads then fall on 64-byte boundaries, and only its stores do not. (A
  // read across two cache lines costs two; a slot has several terms to one store.) Rows below
  // the lead are stored as zeros, which holds only if no feeding column's shift is below the
  // lead (those rows then read rows below 0): so the lead is at most the smallest such shift,
  // in practice 1 for a slot fed by work alone and 0 otherwise.
  std::vector<int> lead(slots, 0);
  {
    std::vector<std::array<int, kLanes>> residues(slots, std::array<int, kLanes>{});
    std::vector<int> lowest_shift(slots, kLanes);
    for (const MassColumn& col : mc) {
      if (!col.shifted) continue;
      const auto a = static_cast<std::size_t>(col.target);
      ++residues[a][static_cast<std::size_t>(((col.shift % kLanes) + kLanes) % kLanes)];
      lowest_shift[a] = std::min(lowest_shift[a], col.shift);
    }
    for (std::size_t a = 0; a < slots; ++a) {
      const int highest = std::clamp(lowest_shift[a], 0, kLanes - 1);
      lead[a] = static_cast<int>(std::max_element(residues[a].begin(), residues[a].begin() + highest + 1) - residues[a].begin());
    }
  }
  const int tile_rows = round_up(n, kTile);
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
      const MassColumn& col = mc[static_cast<std::size_t>(c)];
      auto& sources = plan.sources[static_cast<std::size_t>(c)];
      for (int i = 0; i < S; ++i) {
        const int slot = slot_of[static_cast<std::size_t>(column_index(col.on, col.delay, i, L, S))];
        if (P(i, col.state) == 0.0 || slot < 0) continue;
        sources.push_back(Source{slot, P(i, col.state)});
      }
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

  // The runs' shapes, and the slots each shape reads under any of the transition matrices.
  std::vector<RunShape> shapes;
  for (std::size_t c = 0; c < mc.size(); ++c)
    for (ExceptionRun& e : mc[c].exceptions) {
      std::size_t r = 0;
      while (r < shapes.size() && !(shapes[r].first == e.first && shapes[r].count == e.count && shapes[r].extra_penalty == e.extra_penalty)) ++r;
      if (r == shapes.size()) shapes.push_back(RunShape{e.first, e.count, e.extra_penalty, std::vector<char>(slots, 0)});
      e.shape = r;
      for (const MatrixPlan& plan : plans)
        for (const Source& s : plan.sources[c]) shapes[r].read[static_cast<std::size_t>(s.slot)] = 1;
    }
  std::vector<double> run_sum(shapes.size() * slots, 0.0), run_weighted(shapes.size() * slots, 0.0);

  // 3. Step 0's work by the reference engine, from the given state.
  TimeStepsRun out;
  out.one_pass = true;
  if (request.interrupted_by_row) out.interrupted_by_row.assign(static_cast<std::size_t>(R), 0.0);
  RunningSum interruptions, waiting, penalty;
  const long reach = std::max(0L, request.first_progress);
  auto rows_at = [&](std::size_t t) {  // progress rows that can hold mass at the start of step t
    return static_cast<int>(std::min<long>(n, reach + static_cast<long>(t) + 1));
  };
  Buffer now(slots, stride, front), next(slots, stride, front);
  std::vector<double> total(slots, 0.0);
  {
    Eigen::MatrixXd after = Eigen::MatrixXd::Zero(R, 2 * S);
    std::vector<bool> used(static_cast<std::size_t>(2 * S), false);
    const StepTally first = work_by_columns(columns, S, mass, rows_at(0) * L, after, used, request, out);
    out.finished.push_back(first.finished);
    interruptions.add(first.interruptions);
    waiting.add(first.waiting);
    penalty.add(first.penalty);
    for (int on = 0; on < 2; ++on)
      for (int d = 0; d < L; ++d)
        for (int s = 0; s < S; ++s) {
          const int slot = slot_of[static_cast<std::size_t>(column_index(on, d, s, L, S))];
          const auto column = after.col(on * S + s);
          if (slot < 0) {
            for (int p = 0; p < n; ++p)
              if (column(p * L + d) != 0.0) throw std::logic_error("one-pass steps: mass outside the slots");
            continue;
          }
          double* x = now.base + slot * stride;
          for (int p = 0; p < n; ++p) x[p] = column(p * L + d);
          total[static_cast<std::size_t>(slot)] = column_total(x, n);
        }
  }

  // 4. The steps.
  std::vector<double> column_mass(static_cast<std::size_t>(C), 0.0), partial(slots * kLanes, 0.0);
  for (std::size_t t = 1;; ++t) {
    const MatrixPlan& plan = plans[process.schedule[(process.offset + t - 1) % process.schedule.size()]];
    // The state at the start of step t, column by column, from the totals after step t - 1's work.
    const double remaining = masses_at_step_start(plan.sources, total, column_mass);
    if (remaining < request.tail_tolerance || t == request.max_steps) {
      out.remaining = remaining;
      break;
    }
    if (t % 64 == 0) throw_if_interrupted();
    StepTally step = tally_of_step(mc, column_mass);
    const int rows = rows_at(t);
    // The interrupted mass row by row, where asked for (the level passages' floor bound): the
    // interrupting columns draw on few sources (the workable states next to the limit).
    if (request.interrupted_by_row)
      for (int c = 0; c < C; ++c) {
        const MassColumn& col = mc[static_cast<std::size_t>(c)];
        if (col.interruption == 0.0 || column_mass[static_cast<std::size_t>(c)] == 0.0) continue;
        double* tally = out.interrupted_by_row.data() + col.delay;  // reference row p L + d
        for (const Source& s : plan.sources[static_cast<std::size_t>(c)]) {
          const double* x = now.base + s.slot * stride;
          for (int p = 0; p < rows; ++p) tally[p * L] += s.value * x[p];
        }
      }
    // Every shifted row at once, in blocks of 8 rows up to those that can hold mass after this step.
    const int blocks = (rows_at(t + 1) + kLanes - 1) / kLanes;
    sum_of_terms(now.base, next.base, stride, blocks, n, plan.terms.data(), plan.first.data(), lead.data(), slots, partial.data());
    for (std::size_t a = 0; a < slots; ++a) {
      double sum = 0.0;
      for (std::size_t k = 0; k < kLanes; ++k) sum += partial[a * kLanes + k];
      total[a] = sum;
    }
    // The exceptions, a run of rows at a time (a run's rows all go to one place): each shape's
    // sums over the rows of every slot it reads, then each run's as P(i, j) times those.
    for (std::size_t r = 0; r < shapes.size(); ++r) {
      const RunShape& shape = shapes[r];
      if (shape.first >= rows) continue;
      const int count = std::min(shape.count, rows - shape.first);
      for (std::size_t a = 0; a < slots; ++a) {
        if (!shape.read[a]) continue;
        const double* x = now.base + static_cast<std::ptrdiff_t>(a) * stride + shape.first;
        run_sum[r * slots + a] = column_total(x, count);
        if (!shape.extra_penalty.empty()) run_weighted[r * slots + a] = weighted_total(x, shape.extra_penalty.data(), count);
      }
    }
    if (request.finished_by_state) out.finished_by_state.resize(out.finished_by_state.size() + static_cast<std::size_t>(S), 0.0);
    for (int c = 0; c < C; ++c) {
      const MassColumn& col = mc[static_cast<std::size_t>(c)];
      const auto& sources = plan.sources[static_cast<std::size_t>(c)];
      if (column_mass[static_cast<std::size_t>(c)] == 0.0) continue;
      for (const ExceptionRun& e : col.exceptions) {
        if (e.first >= rows) break;
        const double* sum = run_sum.data() + e.shape * slots;
        const double* weighted = run_weighted.data() + e.shape * slots;
        double value = 0.0, extra = 0.0;
        for (const Source& s : sources) {
          value += s.value * sum[s.slot];
          if (!e.extra_penalty.empty()) extra += s.value * weighted[s.slot];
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
