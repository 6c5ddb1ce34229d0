#include "jobs/fused_steps.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <new>
#include <stdexcept>
#include <thread>
#include <utility>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <cpuid.h>
#endif

#include "core/interrupt.hpp"
#include "core/parallel.hpp"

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
// multiversioning); the sanitizer builds (address and thread: the loader runs the choice before
// the sanitizer is set up) and other compilers keep the baseline alone.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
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

// The step's expectations ("books": mass left, waiting, interruptions, penalty) are each linear in
// the slots' totals, one weight per slot; the kernel adds weight times total as it makes each.
constexpr std::size_t kBooks = 4;
typedef double Books __attribute__((vector_size(8 * kBooks), aligned(8), may_alias));

// One tile of B blocks of a slot: the sum over its terms [begin, end) of value * base[offset +
// r0 + r], zeros from row `valid` of the tile on, stored at o; its blocks are added to
// column_sum in turn. (A template of the block count, so that every tile's loops have fixed
// bounds and no branch; inlined into each clone, which compiles it for its own instructions.)
template <int B>
[[gnu::always_inline]] inline void sum_tile(const double* __restrict base, const Term* __restrict terms, std::size_t begin,
                                            std::size_t end, int r0, int valid, double* __restrict o, Lanes& column_sum) {
  // Two sets of accumulators, so that consecutive terms do not wait on each other's additions.
  Lanes x[B] = {}, y[B] = {};
  std::size_t e = begin;
  for (; e + 1 < end; e += 2) {
    const double* u = base + terms[e].offset + r0;
    const double* v = base + terms[e + 1].offset + r0;
    const double cu = terms[e].value, cv = terms[e + 1].value;
    for (int k = 0; k < B; ++k) {
      x[k] += cu * *reinterpret_cast<const Lanes*>(u + kLanes * k);
      y[k] += cv * *reinterpret_cast<const Lanes*>(v + kLanes * k);
    }
  }
  if (e < end) {
    const double* u = base + terms[e].offset + r0;
    const double cu = terms[e].value;
    for (int k = 0; k < B; ++k) x[k] += cu * *reinterpret_cast<const Lanes*>(u + kLanes * k);
  }
  for (int k = 0; k < B; ++k) x[k] += y[k];
  if (valid < B * kLanes) {  // the last rows of the job: zeros past valid_rows
    double cells[B * kLanes];
    for (int k = 0; k < B; ++k) *reinterpret_cast<Lanes*>(cells + kLanes * k) = x[k];
    std::fill(cells + std::max(0, valid), cells + B * kLanes, 0.0);
    for (int k = 0; k < B; ++k) x[k] = *reinterpret_cast<const Lanes*>(cells + kLanes * k);
  }
  for (int k = 0; k < B; ++k) {
    *reinterpret_cast<Lanes*>(o + kLanes * k) = x[k];
    column_sum += x[k];
  }
}

// The slots slot_list[0, slots), each its first `blocks` blocks of 8 rows from row `lead` as the
// sum over the slot's terms terms[first[a], first[a + 1]) of value * base[offset + r], in tiles
// of kTile rows and a last tile of the blocks left; rows from valid_rows on, and with `zero_lead`
// rows [0, lead), are stored as zeros (the rows past the last block are left as they are: zero,
// as no step writes fewer rows than the one before). total[a] receives the sum of slot a's blocks
// (in kLanes parts, added in turn), and books[m] (m < kBooks) adds book_weights[kBooks a + m]
// times that sum. Slot by slot, each term's column is read in order (a few streams the
// processor's prefetcher follows), a tile of rows at a time summed in registers. (Lanes are read
// and written through casts, and go to no function that is not inlined, so that no clone's
// calling convention depends on the register width.)
WORKABILITY_VECTOR_CLONES
void sum_of_terms(const double* __restrict base, double* __restrict out, std::ptrdiff_t stride, int blocks, int valid_rows,
                  const Term* __restrict terms, const std::size_t* __restrict first, const int* __restrict lead,
                  const int* __restrict slot_list, std::size_t slots, bool zero_lead, double* __restrict total,
                  const double* __restrict book_weights, double* __restrict books) {
  constexpr int V = kTile / kLanes;
  Books book_sum = *reinterpret_cast<const Books*>(books);
  static_assert(V == 6, "the last tile's cases below are those of six blocks a tile");
  for (std::size_t i = 0; i < slots; ++i) {
    const auto a = static_cast<std::size_t>(slot_list[i]);
    Lanes column_sum = {};
    const std::size_t begin = first[a], end = first[a + 1];
    double* column = out + static_cast<std::ptrdiff_t>(a) * stride;
    const int start = lead[a], stop = start + kLanes * blocks;
    if (zero_lead) std::fill(column, column + start, 0.0);
    int r0 = start;
    for (; r0 + kTile <= stop; r0 += kTile) sum_tile<V>(base, terms, begin, end, r0, valid_rows - r0, column + r0, column_sum);
    switch ((stop - r0) / kLanes) {  // the last tile, of fewer blocks
      case 1: sum_tile<1>(base, terms, begin, end, r0, valid_rows - r0, column + r0, column_sum); break;
      case 2: sum_tile<2>(base, terms, begin, end, r0, valid_rows - r0, column + r0, column_sum); break;
      case 3: sum_tile<3>(base, terms, begin, end, r0, valid_rows - r0, column + r0, column_sum); break;
      case 4: sum_tile<4>(base, terms, begin, end, r0, valid_rows - r0, column + r0, column_sum); break;
      case 5: sum_tile<5>(base, terms, begin, end, r0, valid_rows - r0, column + r0, column_sum); break;
      default: break;
    }
    double sum = 0.0;
    for (int k = 0; k < kLanes; ++k) sum += column_sum[k];
    total[a] = sum;
    book_sum += sum * *reinterpret_cast<const Books*>(book_weights + kBooks * a);
  }
  *reinterpret_cast<Books*>(books) = book_sum;
}

// The same for the slots slot_list[0, count) and blocks [block_begin, block_end): the rows from
// 8 block_begin on are those of a job that starts there.
void sum_of_terms(const double* base, double* out, std::ptrdiff_t stride, int block_begin, int block_end, int valid_rows,
                  const Term* terms, const std::size_t* first, const int* lead, const int* slot_list, std::size_t count,
                  double* total, const double* book_weights, double* books) {
  if (count == 0) return;
  const std::ptrdiff_t rows_in = kLanes * block_begin;
  sum_of_terms(base + rows_in, out + rows_in, stride, block_end - block_begin, valid_rows - static_cast<int>(rows_in), terms, first,
               lead, slot_list, count, block_begin == 0, total, book_weights, books);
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

// The books of a step are linear in the slots' totals after the last step's work: the mass left
// is the sum over the columns c and their sources i of P(i, j_c) total_i, the waiting the same
// sum weighted by column c's waiting, and so on. So each is one weight per slot, the sum over the
// columns the slot feeds: kBooks weights per slot, in this order.
enum Book : std::size_t { remaining_book, waiting_book, interruptions_book, penalty_book };

// What one transition matrix makes of the map.
struct MatrixPlan {
  std::size_t index = 0;                     // among the process's matrices
  std::vector<Term> terms;                   // slot a's terms are [first[a], first[a + 1])
  std::vector<std::size_t> first;
  std::vector<std::vector<Source>> sources;  // per mass column
  std::vector<double> books;                 // book m's weight of slot a is books[kBooks a + m]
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
  Buffer(const Buffer&) = delete;  // `base` points into the buffer's own cells
  Buffer& operator=(const Buffer&) = delete;
  Buffer(Buffer&&) = default;
  Buffer& operator=(Buffer&&) = default;
};

// An allocator of whole cache lines: a vector one core writes shares no line with another's data.
template <class T>
struct LineAllocator {
  using value_type = T;
  LineAllocator() = default;
  template <class U>
  LineAllocator(const LineAllocator<U>&) {}
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new((n * sizeof(T) + 63) / 64 * 64, std::align_val_t{64})); }
  void deallocate(T* p, std::size_t) { ::operator delete(p, std::align_val_t{64}); }
  friend bool operator==(const LineAllocator&, const LineAllocator&) { return true; }
};
using LineVector = std::vector<double, LineAllocator<double>>;

// Each column's mass at the start of a step from the slots' totals after the last step's work
// (for the per-row tally of interruptions, in one part).
void masses_at_step_start(const std::vector<std::vector<Source>>& sources, const LineVector& total,
                          std::vector<double>& column_mass) {
  for (std::size_t c = 0; c < sources.size(); ++c) {
    double sum = 0.0;
    for (const Source& s : sources[c]) sum += s.value * total[static_cast<std::size_t>(s.slot)];
    column_mass[c] = sum;
  }
}

// The books over the slots' totals `total`, slot by slot as the kernel adds them.
std::array<double, kBooks> book_sums(const std::vector<double>& weights, const LineVector& total) {
  std::array<double, kBooks> out{};
  for (std::size_t a = 0; a < total.size(); ++a)
    for (std::size_t m = 0; m < kBooks; ++m) out[m] += total[a] * weights[kBooks * a + m];
  return out;
}

// docs/method.md section 7, "Two parts of the rows". Where a step is large, every slot's rows are
// summed in two parts, the lower rows [0, b_a) and the upper [b_a, n) with b_a = lead_a + 8 K; on
// two threads each part has buffers of its own. A part reads a few cells of the other's rows (the
// row below, for a step of work; lost work's rows above), which the other sends it every step
// through a few cache lines of their own, so that no line of the buffers is read by the other
// core. The parts, and so every sum, depend on the job alone: the result is the same on one
// thread as on two.
constexpr int kMinRowsToSplit = 128;          // a job of fewer rows stays in one part
constexpr double kMinCellsToSplit = 40000.0;  // so does a step of fewer terms x rows (some 1.5 us of work, a few hand-overs)
constexpr double kLowerShare = 0.55;  // the lower part's share of the rows (measured fastest of 0.5 to 0.64 on the ERA5 chain)

// Cells [offset, offset + count) from row 0 of slot 0 of a part's buffer.
struct HaloRows {
  std::ptrdiff_t offset = 0;
  int count = 0;
};

// Seven cells one part sends the other and the step they are of, in a cache line of their own:
// the writer stores the cells, then the step (release); the reader waits for the step (acquire),
// then reads the cells. A line written by one core and read by the other costs a round trip
// between them, the price of the exchange; the line carries both the news and the cells, so that
// it is paid once.
constexpr std::size_t kCellsPerLine = 7;
struct alignas(64) StampedLine {
  double cells[kCellsPerLine] = {};
  std::atomic<std::size_t> step{0};
};

// How many steps of lines and of sums a part keeps (see the driver in run_fused_steps): a part
// may write its lines of step t once the other has copied those of step t - kLineSets, and the
// books read a part's sums kBooksBehind steps after it made them.
constexpr std::size_t kLineSets = 4;
constexpr std::size_t kBooksBehind = 3;
constexpr std::size_t kSumSets = 8;  // at least kBooksBehind + 2

// One part's sums of one step.
struct alignas(64) PartSums {
  std::array<double, kBooks> books{};  // the next step's books of this part's rows after the step's work
  double finished = 0.0;               // completed by the exception runs this part holds
  double penalty = 0.0;                // the runs' extra penalty (one part's: from the step's tally on)
  LineVector finished_by_state;        // `finished` by sea state, where asked for
};

// A part's exception runs under one transition matrix, flat, in the order of its runs: what a
// step reads of them lies together (not behind the columns' own vectors), and the step's sums are
// made in the same order.
struct FlatRun {
  int first = 0;             // its first row: a step of fewer rows skips it
  std::ptrdiff_t cell = -1;  // its destination cell in the buffers, or -1: the job completes
  std::size_t target = 0;    // the destination's slot
  std::size_t state = 0;     // the column's sea state
  std::size_t sums = 0;      // its shape's sums of slot a are run_sum[sums + a] (and run_weighted)
  bool weighted = false;     // with an extra penalty
  std::size_t sources_begin = 0, sources_end = 0;  // its column's sources, in FlatRuns::sources
};
struct FlatRuns {
  std::vector<FlatRun> runs;
  std::vector<Source> sources;
};

// One shape's sums as a part makes them: over rows [first, first + count) of each slot it reads.
struct FlatShape {
  int first = 0, count = 0;
  const double* extra_penalty = nullptr;  // per row, or none
  std::vector<std::size_t> slots;
  std::size_t sums = 0;  // slot a's sums go to run_sum[sums + a] (and run_weighted)
};

// Where in its step a part sends its cells: as soon as the slots that hold them are summed, or,
// where one of those slots reads the other part's cells, after all slots, or, where an exception
// run writes one of the cells, after the runs.
enum class SendPoint { after_sent_slots, after_slots, after_runs };

struct alignas(64) Part {
  int block_begin = 0, block_end = 0;  // the blocks of 8 rows from each slot's lead that it sums
  Buffer* buffers[2] = {};             // the rows after step t's work are in buffers[t % 2]; on one thread the parts share them
  std::vector<std::pair<std::size_t, std::size_t>> runs;  // (column, exception run) whose rows it holds, by column
  std::vector<std::size_t> shapes;     // those runs' shapes
  std::vector<FlatShape> flat_shapes;  // the same, flat
  std::vector<FlatRuns> flat_runs;     // the runs, flat, under each transition matrix
  // The order it sums the slots in: order[0, sent_end) hold the cells it sends and read none of
  // the other part's, order[reading_begin, slots) read the other part's cells, the rest neither.
  // So on two threads it sums the first, sends, sums the middle while the other's cells come, and
  // only then waits for them.
  std::vector<int> order;
  std::size_t sent_end = 0, reading_begin = 0;
  SendPoint send_at = SendPoint::after_sent_slots;
  // On two threads: the cells it reads of the other part, in the order the other sends them (the
  // other part's `halo` is what this one sends).
  std::vector<HaloRows> halo;
  std::size_t lines = 0;                     // exchange lines a step, at least one (the other part waits on it)
  std::unique_ptr<StampedLine[]> exchange;  // step t's lines from t % kLineSets * lines
  LineVector run_sum, run_weighted;
  LineVector total;  // per slot: its rows in this part after the last step's work
  // The step's sums as they are made, then copied to sums[t % kSumSets] in one burst.
  PartSums making;
  PartSums sums[kSumSets];
};

// What every part reads and no part writes.
struct StepContext {
  const std::vector<MassColumn>& columns;
  const std::vector<RunShape>& shapes;
  const std::vector<int>& lead;
  std::size_t slots = 0;
  std::ptrdiff_t stride = 0;
  int n = 0;
  bool by_state = false;
};

// Spins until `signal` reaches `step`; false if `stop` is set first. (The other part's share of a
// step takes microseconds: a spin is cheaper than any wait the system offers. Spinning long, it
// yields the core, where more threads than cores run, and watches for an interruption.)
bool wait_for(const std::atomic<std::size_t>& signal, std::size_t step, const std::atomic<bool>& stop) {
  for (long spin = 0; signal.load(std::memory_order_acquire) < step; ++spin) {
    if (stop.load(std::memory_order_acquire)) return false;
    if (spin > 4096) {
      throw_if_interrupted();
      std::this_thread::yield();
    } else {
#if defined(__x86_64__)
      __builtin_ia32_pause();
#endif
    }
  }
  return true;
}

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
bool has_prefetchw() {
  unsigned a = 0, b = 0, c = 0, d = 0;
  return __get_cpuid(0x80000001u, &a, &b, &c, &d) != 0 && (c & (1u << 8)) != 0;
}
#endif

// Asks for the cache line of `p` to write, without waiting for it (PREFETCHW, where the processor
// has it). A store to a line the other core has read waits a round trip for it, and the stores
// after it wait in turn; claimed ahead, the line is there when the store comes.
void claim_line(const void* p) {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  static const bool available = has_prefetchw();
  if (available) __asm__ volatile("prefetchw (%0)" : : "r"(p));
#else
  (void)p;
#endif
}

// Sends `cells` (the other part's halo) of the rows after step t's work.
void send_halo(Part& part, const std::vector<HaloRows>& cells, std::size_t t) {
  const double* rows = part.buffers[t % 2]->base;
  StampedLine* line = &part.exchange[(t % kLineSets) * part.lines];
  std::size_t cell = 0;
  for (const HaloRows& h : cells)
    for (int r = 0; r < h.count; ++r, ++cell) line[cell / kCellsPerLine].cells[cell % kCellsPerLine] = rows[h.offset + r];
  for (std::size_t l = 0; l < part.lines; ++l) line[l].step.store(t, std::memory_order_release);
}

// Asks for `from`'s lines of step t to read, without waiting for them: they come while the
// part sums the slots that do not need them.
void fetch_lines(const Part& from, std::size_t t) {
  const StampedLine* line = &from.exchange[(t % kLineSets) * from.lines];
  for (std::size_t l = 0; l < from.lines; ++l) __builtin_prefetch(&line[l]);
}

// Waits for the cells `to` reads of `from` after step t's work; false if `stop` is set first.
bool await_halo(const Part& from, std::size_t t, const std::atomic<bool>& stop) {
  const StampedLine* line = &from.exchange[(t % kLineSets) * from.lines];
  for (std::size_t l = 0; l < from.lines; ++l)
    if (!wait_for(line[l].step, t, stop)) return false;
  return true;
}

// Copies them, once there, into `to`'s rows after step t's work.
void copy_halo(Part& to, const Part& from, std::size_t t) {
  const StampedLine* line = &from.exchange[(t % kLineSets) * from.lines];
  double* rows = to.buffers[t % 2]->base;
  std::size_t cell = 0;
  for (const HaloRows& h : to.halo)
    for (int r = 0; r < h.count; ++r, ++cell) rows[h.offset + r] = line[cell / kCellsPerLine].cells[cell % kCellsPerLine];
}

// Calls `line` on every cache line of a part's sums (the addresses first, then the calls: a
// line claimed to write is not there to read until it comes).
template <class Line>
void for_lines_of(const PartSums& sums, Line line) {
  const double* by_state = sums.finished_by_state.data();
  const std::size_t states = sums.finished_by_state.size();
  line(&sums);
  line(reinterpret_cast<const char*>(&sums) + sizeof(PartSums) - 1);
  for (std::size_t s = 0; s < states; s += kLanes) line(by_state + s);
  if (states > 0) line(by_state + states - 1);
}

// What a part on two threads works with besides its own: the other part, whose lines it reads,
// the flag that stops both, and the step of the other's sums the books read next (0: none),
// which it asks for early.
struct HandOver {
  const Part& other;
  const std::atomic<bool>& stop;
  std::size_t books_read = 0;
};

// The part's share of step t's work under `plan`: its blocks of every slot (up to `blocks` from
// each lead) from the rows after step t - 1's work into buffers[t % 2]. On two threads (`h`) it
// sums first the slots that hold the cells it sends and sends them, then the slots that read
// none of the other part's cells while those come, then waits for them and sums the slots that
// read them. Then the exception runs whose rows it holds, a run of rows at a time (a run's rows
// all go to one place): each shape's sums over the rows of every slot it reads, then each run's
// as P(i, j) times those. The sums include the next step's books (`next_plan`'s weights times
// the slots' totals). `penalty` is where its penalty sum starts. False where `h`'s stop was set
// while it waited.
bool work_of_part(const StepContext& k, const MatrixPlan& plan, const MatrixPlan& next_plan, Part& part, std::size_t t, int blocks,
                  int rows, double penalty, const HandOver* h) {
  const Buffer& now = *part.buffers[(t - 1) % 2];
  Buffer& next = *part.buffers[t % 2];
  PartSums& sums = h ? part.making : part.sums[t % kSumSets];
  const int end = std::min(blocks, part.block_end);
  std::array<double, kBooks> books{};
  auto sum_slots = [&](std::size_t from, std::size_t to) {
    sum_of_terms(now.base, next.base, k.stride, part.block_begin, end, k.n, plan.terms.data(), plan.first.data(), k.lead.data(),
                 part.order.data() + from, to - from, part.total.data(), next_plan.books.data(), books.data());
  };
  if (!h) {
    sum_slots(0, k.slots);
  } else {
    sum_slots(0, part.sent_end);
    if (part.send_at == SendPoint::after_sent_slots) send_halo(part, h->other.halo, t);
    if (t > 1) fetch_lines(h->other, t - 1);
    if (h->books_read > 0) for_lines_of(h->other.sums[h->books_read % kSumSets], [](const void* p) { __builtin_prefetch(p); });
    sum_slots(part.sent_end, part.reading_begin);
    if (t > 1) {  // step 1 reads the state after step 0's work, which both parts have whole
      if (!await_halo(h->other, t - 1, h->stop)) return false;
      copy_halo(part, h->other, t - 1);
    }
    // The lines it writes next step: the other part has copied what they held.
    for (std::size_t l = 0; l < part.lines; ++l) claim_line(&part.exchange[((t + 1) % kLineSets) * part.lines + l]);
    for_lines_of(part.sums[(t + 1) % kSumSets], claim_line);
    sum_slots(part.reading_begin, k.slots);
    if (part.send_at == SendPoint::after_slots) send_halo(part, h->other.halo, t);
  }
  for (const FlatShape& shape : part.flat_shapes) {
    if (shape.first >= rows) continue;
    const int count = std::min(shape.count, rows - shape.first);
    for (const std::size_t a : shape.slots) {
      const double* x = now.base + static_cast<std::ptrdiff_t>(a) * k.stride + shape.first;
      part.run_sum[shape.sums + a] = column_total(x, count);
      if (shape.extra_penalty) part.run_weighted[shape.sums + a] = weighted_total(x, shape.extra_penalty, count);
    }
  }
  double finished = 0.0;
  std::fill(sums.finished_by_state.begin(), sums.finished_by_state.end(), 0.0);
  const FlatRuns& runs = part.flat_runs[plan.index];
  for (const FlatRun& e : runs.runs) {
    if (e.first >= rows) continue;
    const double* sum = part.run_sum.data() + e.sums;
    const double* weighted = part.run_weighted.data() + e.sums;
    double value = 0.0, extra = 0.0;
    for (std::size_t i = e.sources_begin; i < e.sources_end; ++i) {
      const Source& s = runs.sources[i];
      value += s.value * sum[s.slot];
      if (e.weighted) extra += s.value * weighted[s.slot];
    }
    if (value == 0.0) continue;
    penalty += extra;
    if (e.cell >= 0) {
      next.base[e.cell] += value;
      part.total[e.target] += value;
      const double* w = next_plan.books.data() + kBooks * e.target;
      for (std::size_t m = 0; m < kBooks; ++m) books[m] += value * w[m];
    } else {
      finished += value;
      if (k.by_state) sums.finished_by_state[e.state] += value;
    }
  }
  sums.finished = finished;
  sums.penalty = penalty;
  sums.books = books;
  if (!h) return true;
  if (part.send_at == SendPoint::after_runs) send_halo(part, h->other.halo, t);
  PartSums& out = part.sums[t % kSumSets];
  std::copy(sums.finished_by_state.begin(), sums.finished_by_state.end(), out.finished_by_state.begin());
  out.books = sums.books;
  out.finished = finished;
  out.penalty = penalty;
  return true;
}

// A part's runs and shapes, flat (see FlatRun).
void flatten_runs(const StepContext& k, const std::vector<MatrixPlan>& plans, Part& part) {
  for (const std::size_t r : part.shapes) {
    const RunShape& shape = k.shapes[r];
    FlatShape flat{shape.first, shape.count, shape.extra_penalty.empty() ? nullptr : shape.extra_penalty.data(), {}, r * k.slots};
    for (std::size_t a = 0; a < k.slots; ++a)
      if (shape.read[a]) flat.slots.push_back(a);
    part.flat_shapes.push_back(std::move(flat));
  }
  for (const MatrixPlan& plan : plans) {
    FlatRuns flat;
    for (const auto& [c, j] : part.runs) {
      const MassColumn& col = k.columns[c];
      const ExceptionRun& e = col.exceptions[j];
      FlatRun run;
      run.first = e.first;
      run.cell = e.dst >= 0 ? col.target * k.stride + e.dst : -1;
      run.target = static_cast<std::size_t>(col.target);
      run.state = static_cast<std::size_t>(col.state);
      run.sums = e.shape * k.slots;
      run.weighted = !e.extra_penalty.empty();
      run.sources_begin = flat.sources.size();
      flat.sources.insert(flat.sources.end(), plan.sources[c].begin(), plan.sources[c].end());
      run.sources_end = flat.sources.size();
      flat.runs.push_back(run);
    }
    part.flat_runs.push_back(std::move(flat));
  }
}

Part part_of_blocks(const StepContext& k, int S, int block_begin, int block_end) {
  Part p;
  p.block_begin = block_begin;
  p.block_end = block_end;
  p.run_sum.assign(k.shapes.size() * k.slots, 0.0);
  p.run_weighted.assign(k.shapes.size() * k.slots, 0.0);
  p.total.assign(k.slots, 0.0);
  for (PartSums& s : p.sums)
    if (k.by_state) s.finished_by_state.assign(static_cast<std::size_t>(S), 0.0);
  p.making = p.sums[0];
  p.order.resize(k.slots);
  for (std::size_t a = 0; a < k.slots; ++a) p.order[a] = static_cast<int>(a);
  p.reading_begin = k.slots;
  return p;
}

// The parts of the rows: two where a step is large enough (or `always`) and every exception run
// lies, its rows and its destination, within one of them; else (or with `split` false) one part.
std::vector<Part> parts_of_rows(const StepContext& k, const std::vector<MatrixPlan>& plans, int S, bool split, bool always) {
  const int all_blocks = (k.n + kLanes - 1) / kLanes + 1;  // more than any step needs
  auto one_part = [&] {
    std::vector<Part> parts;
    parts.push_back(part_of_blocks(k, S, 0, all_blocks));
    for (std::size_t c = 0; c < k.columns.size(); ++c)
      for (std::size_t j = 0; j < k.columns[c].exceptions.size(); ++j) parts[0].runs.emplace_back(c, j);
    for (std::size_t r = 0; r < k.shapes.size(); ++r) parts[0].shapes.push_back(r);
    return parts;
  };
  double cells = 0.0;
  for (const MatrixPlan& plan : plans) cells = std::max(cells, static_cast<double>(plan.terms.size()) * k.n);
  if (!split || (!always && (k.n < kMinRowsToSplit || cells < kMinCellsToSplit))) return one_part();

  const int K = static_cast<int>(kLowerShare * k.n / kLanes);  // blocks in the lower part
  if (K < 1) return one_part();
  const int low = kLanes * K;  // every b_a lies in [low, low + 8)
  auto b = [&](int slot) { return k.lead[static_cast<std::size_t>(slot)] + low; };
  std::vector<int> part_of_shape(k.shapes.size());
  for (std::size_t r = 0; r < k.shapes.size(); ++r) {
    const RunShape& shape = k.shapes[r];
    if (shape.first + shape.count <= low)
      part_of_shape[r] = 0;
    else if (shape.first >= low + kLanes)
      part_of_shape[r] = 1;
    else
      return one_part();
  }
  std::vector<Part> parts;
  parts.push_back(part_of_blocks(k, S, 0, K));
  parts.push_back(part_of_blocks(k, S, K, all_blocks));
  for (std::size_t c = 0; c < k.columns.size(); ++c) {
    const MassColumn& col = k.columns[c];
    for (std::size_t j = 0; j < col.exceptions.size(); ++j) {
      const ExceptionRun& e = col.exceptions[j];
      const int q = part_of_shape[e.shape];
      if (e.dst >= 0 && (e.dst < b(col.target)) != (q == 0)) return one_part();
      parts[static_cast<std::size_t>(q)].runs.emplace_back(c, j);
    }
  }
  for (std::size_t r = 0; r < k.shapes.size(); ++r) parts[static_cast<std::size_t>(part_of_shape[r])].shapes.push_back(r);
  // The rows each part's terms read of the other's: the lower part's slot a reads rows up to
  // b_a - shift of its sources, the upper's from b_a - shift; reads[q][a]: some term of slot a
  // reads cells of part 1 - q there.
  std::vector<int> lower_reads_to(k.slots, 0), upper_reads_from(k.slots, k.n);
  std::vector<char> reads[2] = {std::vector<char>(k.slots, 0), std::vector<char>(k.slots, 0)};
  for (std::size_t c = 0; c < k.columns.size(); ++c) {
    const MassColumn& col = k.columns[c];
    if (!col.shifted) continue;
    const auto target = static_cast<std::size_t>(col.target);
    for (const MatrixPlan& plan : plans)
      for (const Source& s : plan.sources[c]) {
        const auto i = static_cast<std::size_t>(s.slot);
        const int lower_to = std::min(k.n, b(col.target) - col.shift), upper_from = std::max(0, b(col.target) - col.shift);
        lower_reads_to[i] = std::max(lower_reads_to[i], lower_to);
        upper_reads_from[i] = std::min(upper_reads_from[i], upper_from);
        if (lower_to > b(s.slot)) reads[0][target] = 1;
        if (upper_from < b(s.slot)) reads[1][target] = 1;
      }
  }
  for (std::size_t a = 0; a < k.slots; ++a) {
    const int split_row = b(static_cast<int>(a));
    const std::ptrdiff_t column = static_cast<std::ptrdiff_t>(a) * k.stride;
    if (lower_reads_to[a] > split_row) parts[0].halo.push_back(HaloRows{column + split_row, lower_reads_to[a] - split_row});
    if (upper_reads_from[a] < split_row) parts[1].halo.push_back(HaloRows{column + upper_reads_from[a], split_row - upper_reads_from[a]});
  }
  for (std::size_t q = 0; q < 2; ++q) {
    Part& part = parts[q];
    const std::vector<HaloRows>& sent_cells = parts[1 - q].halo;
    std::vector<char> sends(k.slots, 0);
    std::size_t sent = 0;
    for (const HaloRows& h : sent_cells) {
      sent += static_cast<std::size_t>(h.count);
      sends[static_cast<std::size_t>(h.offset / k.stride)] = 1;
    }
    part.lines = std::max<std::size_t>(1, (sent + kCellsPerLine - 1) / kCellsPerLine);
    part.exchange = std::make_unique<StampedLine[]>(kLineSets * part.lines);
    // The order of the slots: those it sends that read none of the other's cells, those that
    // neither send nor read, those that read.
    part.order.clear();
    for (int group = 0; group < 3; ++group) {
      for (std::size_t a = 0; a < k.slots; ++a) {
        const int of = reads[q][a] ? 2 : sends[a] ? 0 : 1;
        if (of == group) part.order.push_back(static_cast<int>(a));
      }
      if (group == 0) part.sent_end = part.order.size();
      if (group == 1) part.reading_begin = part.order.size();
    }
    for (std::size_t a = 0; a < k.slots; ++a)
      if (sends[a] && reads[q][a]) part.send_at = SendPoint::after_slots;
    for (const auto& [c, j] : part.runs) {  // a run that writes a cell it sends
      const MassColumn& col = k.columns[c];
      if (col.exceptions[j].dst < 0) continue;
      const std::ptrdiff_t cell = col.target * k.stride + col.exceptions[j].dst;
      for (const HaloRows& h : sent_cells)
        if (cell >= h.offset && cell < h.offset + h.count) part.send_at = SendPoint::after_runs;
    }
  }
  return parts;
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
    plan.index = m;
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
    plan.books.assign(kBooks * slots, 0.0);
    for (int c = 0; c < C; ++c) {
      const MassColumn& col = mc[static_cast<std::size_t>(c)];
      for (const Source& s : plan.sources[static_cast<std::size_t>(c)]) {
        double* w = plan.books.data() + kBooks * static_cast<std::size_t>(s.slot);
        w[remaining_book] += s.value;
        w[waiting_book] += s.value * col.waiting;
        w[interruptions_book] += s.value * col.interruption;
        w[penalty_book] += s.value * col.penalty;
      }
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

  // What the books write every step, in cache lines of their own (on the heap, aligned and
  // padded): on two threads the upper part reads what it needs, on this stack, every step.
  struct alignas(64) Ledger {
    TimeStepsRun out;
    RunningSum interruptions, waiting, penalty;
    std::array<double, kBooks> books{};      // the next step's, from the last step closed
    LineVector finished, finished_by_state;  // out's, while the steps run
  };
  const auto ledger = std::make_unique<Ledger>();
  TimeStepsRun& out = ledger->out;

  // 3. Step 0's work by the reference engine, from the given state.
  out.one_pass = true;
  if (request.interrupted_by_row) out.interrupted_by_row.assign(static_cast<std::size_t>(R), 0.0);
  RunningSum& interruptions = ledger->interruptions;
  RunningSum& waiting = ledger->waiting;
  RunningSum& penalty = ledger->penalty;
  const long reach = std::max(0L, request.first_progress);
  auto rows_at = [&](std::size_t t) {  // progress rows that can hold mass at the start of step t
    return static_cast<int>(std::min<long>(n, reach + static_cast<long>(t) + 1));
  };
  const StepContext k{mc, shapes, lead, slots, stride, n, request.finished_by_state};
  std::vector<Part> parts = parts_of_rows(k, plans, S, !request.interrupted_by_row, request.always_two_parts);
  for (Part& part : parts) flatten_runs(k, plans, part);
  const bool two_threads = parts.size() == 2 && thread_count(request.threads, 2) == 2;
  out.row_parts = static_cast<int>(parts.size());
  std::vector<Buffer> buffers;  // two per part on two threads; one pair on one
  buffers.reserve(4);
  for (std::size_t q = 0; q < parts.size(); ++q)
    for (std::size_t b = 0; b < 2; ++b) {
      if (q == 0 || two_threads) buffers.emplace_back(slots, stride, front);
      parts[q].buffers[b] = &buffers[(two_threads ? 2 * q : 0) + b];
    }
  LineVector total(slots, 0.0);  // the slots' totals after step 0's work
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
          double* x = parts[0].buffers[0]->base + slot * stride;
          for (int p = 0; p < n; ++p) x[p] = column(p * L + d);
          total[static_cast<std::size_t>(slot)] = column_total(x, n);
          if (two_threads) std::copy_n(x, n, parts[1].buffers[0]->base + slot * stride);
        }
  }

  // 4. The steps.
  LineVector& finished = ledger->finished;
  LineVector& finished_by_state = ledger->finished_by_state;
  finished.assign(out.finished.begin(), out.finished.end());
  finished_by_state.assign(out.finished_by_state.begin(), out.finished_by_state.end());
  std::vector<double> column_mass(static_cast<std::size_t>(C), 0.0);
  auto plan_of = [&](std::size_t t) -> const MatrixPlan& {
    return plans[process.schedule[(process.offset + t - 1) % process.schedule.size()]];
  };
  std::array<double, kBooks>& books = ledger->books;
  books = book_sums(plan_of(1).books, total);
  parts[0].total = total;
  // Blocks of 8 rows up to those that can hold mass after step t.
  auto blocks_of = [&](std::size_t t) { return (rows_at(t + 1) + kLanes - 1) / kLanes; };
  // Step t's tally, from the books of the sums after step t - 1's work; false where the run ends
  // there.
  auto open_step = [&](std::size_t t, StepTally& step) {
    const MatrixPlan& plan = plan_of(t);
    if (books[remaining_book] < request.tail_tolerance || t == request.max_steps) {
      out.remaining = books[remaining_book];
      return false;
    }
    if (t % 64 == 0) throw_if_interrupted();
    step = StepTally{};
    step.waiting = books[waiting_book];
    step.interruptions = books[interruptions_book];
    step.penalty = books[penalty_book];
    // The interrupted mass row by row, where asked for (the level passages' floor bound; one
    // part): the interrupting columns draw on few sources (the workable states next to the limit).
    if (request.interrupted_by_row) {
      masses_at_step_start(plan.sources, parts[0].total, column_mass);
      const int rows = rows_at(t);
      const double* now = parts[0].buffers[(t - 1) % 2]->base;
      for (int c = 0; c < C; ++c) {
        const MassColumn& col = mc[static_cast<std::size_t>(c)];
        if (col.interruption == 0.0 || column_mass[static_cast<std::size_t>(c)] == 0.0) continue;
        double* tally = out.interrupted_by_row.data() + col.delay;  // reference row p L + d
        for (const Source& s : plan.sources[static_cast<std::size_t>(c)]) {
          const double* x = now + s.slot * stride;
          for (int p = 0; p < rows; ++p) tally[p * L] += s.value * x[p];
        }
      }
    }
    return true;
  };
  // The parts' sums of step t into the next step's books and the run's tallies.
  auto close_step = [&](std::size_t t, StepTally step) {
    const PartSums& lower = parts[0].sums[t % kSumSets];
    step.finished = lower.finished;
    if (parts.size() == 1) {
      step.penalty = lower.penalty;
      books = lower.books;
    } else {
      const PartSums& upper = parts[1].sums[t % kSumSets];
      for (std::size_t m = 0; m < kBooks; ++m) books[m] = lower.books[m] + upper.books[m];
      step.finished += upper.finished;
      step.penalty = (step.penalty + lower.penalty) + upper.penalty;
    }
    if (request.finished_by_state) {
      const std::size_t at = finished.size() * static_cast<std::size_t>(S);
      finished_by_state.resize(at + static_cast<std::size_t>(S), 0.0);
      for (const Part& part : parts)
        for (std::size_t s = 0; s < static_cast<std::size_t>(S); ++s) finished_by_state[at + s] += part.sums[t % kSumSets].finished_by_state[s];
    }
    finished.push_back(step.finished);
    interruptions.add(step.interruptions);
    waiting.add(step.waiting);
    penalty.add(step.penalty);
  };

  if (!two_threads) {
    // One part, or two one after the other over shared buffers. (One part's penalty sum starts
    // from the tally's; two parts' are added to it.)
    for (std::size_t t = 1;; ++t) {
      StepTally step;
      if (!open_step(t, step)) break;
      work_of_part(k, plan_of(t), plan_of(t + 1), parts[0], t, blocks_of(t), rows_at(t), parts.size() == 1 ? step.penalty : 0.0, nullptr);
      if (parts.size() == 2) work_of_part(k, plan_of(t), plan_of(t + 1), parts[1], t, blocks_of(t), rows_at(t), 0.0, nullptr);
      close_step(t, step);
    }
  } else {
    // The two parts on two threads. Each sums step t from its rows after step t - 1 and the
    // other's cells of step t - 1, which it copies in the middle of its step; so a part is at most
    // about a step ahead of the other. A part's lines of step t say more than the cells: it has
    // copied the other's lines of step t - 1 and is done with step t - 1. So a part writes its
    // lines of step t in place of those of step t - kLineSets, which the other has copied, and the
    // upper part's sums of step t in place of those of step t - kSumSets. The lower part keeps the
    // books kBooksBehind steps behind: after summing step t it closes step t - 3, from both parts'
    // sums of it (asked for at the start of the step; the upper part had finished step t - 3
    // before it sent its cells of step t - 2), and opens step t - 2; a run that ends there drops
    // the steps summed ahead of it.
    struct alignas(64) StopFlag {  // a line of its own: the parts read it while they wait
      std::atomic<bool> set{false};
    } stop;
    parallel_for(2, 2, [&](std::size_t q) {
      Part& part = parts[q];
      HandOver h{parts[1 - q], stop.set};
      try {
        if (q == 1) {
          for (std::size_t t = 1;; ++t)
            if (!work_of_part(k, plan_of(t), plan_of(t + 1), part, t, blocks_of(t), rows_at(t), 0.0, &h)) return;
        }
        StepTally pending;
        for (std::size_t t = 1;; ++t) {
          h.books_read = t > kBooksBehind ? t - kBooksBehind : 0;
          if (!work_of_part(k, plan_of(t), plan_of(t + 1), part, t, blocks_of(t), rows_at(t), 0.0, &h)) return;
          if (t > kBooksBehind) close_step(t - kBooksBehind, pending);
          if (t + 1 > kBooksBehind && !open_step(t + 1 - kBooksBehind, pending)) break;
        }
        stop.set.store(true, std::memory_order_release);
      } catch (...) {
        stop.set.store(true, std::memory_order_release);
        throw;
      }
    });
  }
  out.finished.assign(finished.begin(), finished.end());
  out.finished_by_state.assign(finished_by_state.begin(), finished_by_state.end());
  out.interruptions = interruptions.value();
  out.waiting_steps = waiting.value();
  out.penalty_steps = penalty.value();
  return std::move(out);
}

}  // namespace workability::jobs::detail
