// Climate statistics from a metocean time series (docs/formats/time_series.md).
//
// Gap policy, applied to every statistic: a slot without Hs ends what runs through it. The
// series is cut into segments of consecutive slots with Hs; transitions are counted only
// between two slots of one segment, and a calm, storm or sojourn period that touches the
// start or end of a segment (a gap, or either end of the record) is censored: it is counted
// as censored and left out of the number, mean, standard deviation and distribution of
// periods. Nothing is interpolated.
//
//   resample()                  1 h -> k h (block mean, or value at the block start)
//   classify()                  Hs -> sea-state classes, split into segments at gaps
//   count_transitions_by_month()  transition counts, month of the from-slot
//   full_chain()                counted transition matrix with the minimum-count rule
//   tridiagonal_chain()         Rothkopf's chain from the counted frequencies and persistence
//   persistence()               calm and storm periods per Hs threshold, per month and overall
//   sojourn_times()             runs in one sea state (for the geometric-law check)
//   scatter_counts()            Hs x Tz or Hs x Tp counts with given class edges
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "climate/markov_chain.hpp"
#include "climate/series/time_series.hpp"

namespace workability::climate::series {

// ---------------------------------------------------------------- resampling
enum class ResampleRule {
  block_mean,   ///< mean of the block's values (direction: circular mean); missing if any Hs is
  block_start,  ///< the values of the block's first slot
};
[[nodiscard]] const char* to_string(ResampleRule r);
[[nodiscard]] ResampleRule parse_resample_rule(const std::string& text, const std::string& file, const std::string& where);

/// The series on step_s = k * series.step_s (k >= 1 whole; InputError naming `field` otherwise).
/// Block j covers input slots [j k, (j + 1) k) counted from the series start; a trailing
/// incomplete block is dropped. block_mean: a block with any slot missing Hs has no Hs (a gap
/// is never filled); other variables average their available values. absent_records counts
/// blocks with no record at all.
[[nodiscard]] TimeSeries resample(const TimeSeries& series, std::int64_t step_s, ResampleRule rule,
                                  const std::string& field = "--dt");

// ---------------------------------------------------------------- sea-state classes
/// Parses "0,1,2,3": class lower limits [m], ascending, the first 0; state i (0-based) is
/// limits[i] <= Hs < limits[i + 1], the last class unbounded. InputError naming `field`.
[[nodiscard]] std::vector<double> parse_class_limits(const std::string& text, const std::string& file,
                                                     const std::string& where);
/// Checks class lower limits [m] however they were read: at least two, the first 0, strictly
/// ascending, at most max_sea_states; InputError naming `file` and `where`.
void check_class_limits(const std::vector<double>& lower_limits_m, const std::string& file, const std::string& where);
/// The state (0-based) of a wave height.
[[nodiscard]] int state_of(const std::vector<double>& lower_limits_m, double hs_m);

struct StateSegment {
  std::size_t first_slot = 0;        ///< slot of states[0] in the series
  std::vector<int> states;           ///< 0-based sea states, consecutive slots
  std::vector<std::uint8_t> months;  ///< calendar month 1..12 of each slot
};

struct StateSeries {
  std::int64_t start_s = 0;  ///< UTC time of slot 0 [s]
  std::int64_t step_s = 0;   ///< [s]
  std::size_t state_count = 0;
  std::vector<StateSegment> segments;  ///< in time order, separated by gaps
  [[nodiscard]] double time_step_h() const { return static_cast<double>(step_s) / 3600.0; }
  [[nodiscard]] std::size_t valid_slots() const;
};

[[nodiscard]] StateSeries classify(const TimeSeries& series, const std::vector<double>& lower_limits_m);

// ---------------------------------------------------------------- Markov chains
/// counts[m - 1](i, j): transitions from state i at slot t to state j at slot t + 1, both in
/// one segment, with slot t in calendar month m.
[[nodiscard]] std::array<Eigen::MatrixXd, 12> count_transitions_by_month(const StateSeries& states);
/// Sum over the months.
[[nodiscard]] Eigen::MatrixXd total_counts(const std::array<Eigen::MatrixXd, 12>& by_month);

struct ChainEstimateOptions {
  /// A row of a monthly matrix counted from fewer than this many transitions is replaced by
  /// the same row of the all-months chain (and a note says so).
  double min_row_transitions = 30.0;
  /// ... or in which the state was left fewer than this many times (off-diagonal counts): the
  /// persistence P(i | i) of a row is only as good as the number of sojourns it saw.
  double min_row_exits = 5.0;
};

struct ChainEstimate {
  MarkovChain chain;
  Eigen::VectorXd frequency;        ///< occupancy of the states among counted from-slots
  std::vector<std::string> notes;   ///< every row that was pooled or filled, with its count
};

/// The full transition matrix by counting: P(i, j) = C(i, j) / sum_j C(i, j).
/// Rows with fewer than options.min_row_transitions transitions or options.min_row_exits
/// exits (sparse rows): taken from `pooled` when
/// given (the all-months chain); without `pooled` a row with at least one transition keeps its
/// counts (noted as sparse). A state with no transitions at all is never entered by the data;
/// its row steps one state towards the observed states with probability 1, so it is
/// transient and the chain keeps a unique stationary distribution. `label` names the chain
/// in notes ("month 3").
[[nodiscard]] ChainEstimate full_chain(const Eigen::MatrixXd& counts, double time_step_h, const std::string& label,
                                       const MarkovChain* pooled = nullptr, const ChainEstimateOptions& options = {});

/// Rothkopf's tri-diagonal chain (docs/method.md section 6) from the data's frequencies
/// f(i) = sum_j C(i, j) / sum C and persistence N(k) = sum_{i <= k < j} C(i, j) / sum C
/// (workable periods begun per step, threshold k). States never observed, and states above a
/// threshold the data never cross upwards (in a month: seen only in a storm that began the
/// month before), step towards the observed range as in full_chain, with a note. Throws InputError naming `label` and the state when the
/// data are inconsistent with a tri-diagonal chain (a class skipped so often that
/// N(k-1) + N(k) > f(k)); coarser classes or --chain full then help.
[[nodiscard]] ChainEstimate tridiagonal_chain(const Eigen::MatrixXd& counts, double time_step_h, const std::string& label);

// ---------------------------------------------------------------- persistence
struct PeriodStatistics {
  std::size_t count = 0;      ///< complete periods
  std::size_t censored = 0;   ///< periods cut by a gap or an end of the record
  double mean_h = 0.0;
  double std_h = 0.0;         ///< with N / (N - 1); 0 for fewer than two periods
  double time_step_h = 0.0;
  std::vector<std::size_t> histogram;  ///< histogram[m - 1]: complete periods of m steps
  /// Smallest duration d with P(D <= d) >= p over the complete periods (0 < p < 1).
  [[nodiscard]] double quantile_h(double p) const;
};

struct PersistenceStatistics {
  double threshold_m = 0.0;     ///< calm: Hs < threshold_m; storm: Hs >= threshold_m
  unsigned month = 0;           ///< 1..12: periods beginning in that month; 0: all months
  std::size_t valid_slots = 0;  ///< slots with Hs in the month (all: every month)
  double calm_fraction = 0.0;   ///< calm slots / valid slots
  double calm_periods_per_year = 0.0;  ///< complete calm periods per 8766 h of valid record
  PeriodStatistics calm, storm;
};

/// For each threshold: the overall statistics (month 0) and, if by_month, months 1..12.
[[nodiscard]] std::vector<PersistenceStatistics> persistence(const TimeSeries& series, const std::vector<double>& thresholds_m,
                                                             bool by_month);

/// Runs in one sea state (0-based `state`), censored at segment ends as above.
[[nodiscard]] PeriodStatistics sojourn_times(const StateSeries& states, int state);

// ---------------------------------------------------------------- scatter diagrams
enum class PeriodKind { tz, tp };
[[nodiscard]] const char* to_string(PeriodKind k);

struct ScatterCounts {
  std::vector<double> hs_edges_m;      ///< row i: hs_edges_m[i] <= Hs < hs_edges_m[i + 1]
  std::vector<double> period_edges_s;  ///< column j likewise
  Eigen::MatrixXd count;               ///< (edges - 1) x (edges - 1)
  std::size_t outside = 0;             ///< slots with Hs and period outside the edges (not counted)
  std::size_t without_period = 0;      ///< slots with Hs but no period
};

/// Counts of the slots for which `include(slot)` holds (all when empty).
[[nodiscard]] ScatterCounts scatter_counts(const TimeSeries& series, PeriodKind period, const std::vector<double>& hs_edges_m,
                                           const std::vector<double>& period_edges_s,
                                           const std::function<bool(std::size_t)>& include = {});

/// Edges 0, width, 2 width, ... up to the first edge above every value of the column.
[[nodiscard]] std::vector<double> default_edges(const Column& values, double width);

}  // namespace workability::climate::series
