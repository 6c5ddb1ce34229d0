// A climate folder built from a metocean time series (docs/formats/time_series.md): what
// `workability climate-from-series` writes, in two steps, so that tests and the validation
// tables use the same code as the command:
//   estimate_series_climate()  series -> SeriesClimateEstimate: the classified series, the
//                              chains, each class's period, persistence and scatter counts
//   series_climate_files()     the estimate -> the folder's files: climate.toml, states.csv,
//                              transition_matrix.csv, [monthly_transition_matrices.csv],
//                              scatter and persistence tables, state_series.csv (for replay),
//                              series.csv, gaps.csv
//   read_state_series()        state_series.csv back into a StateSeries (gaps kept as gaps)
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "climate/series/series_statistics.hpp"
#include "climate/series/time_series.hpp"

namespace workability::climate::series {

enum class ChainEstimator { full, rothkopf };
[[nodiscard]] const char* to_string(ChainEstimator e);
[[nodiscard]] ChainEstimator parse_chain_estimator(const std::string& text, const std::string& file,
                                                   const std::string& where);

/// A climate time step [h] as whole seconds, from 1 minute to 744 h (a month); InputError
/// naming `file` and `where` otherwise.
[[nodiscard]] std::int64_t time_step_seconds(double hours, const std::string& file, const std::string& where);

struct SeriesClimateOptions {
  std::string name;                        ///< climate name (climate.toml)
  std::int64_t time_step_s = 0;            ///< climate step [s]; 0: the series' own step
  ResampleRule resample = ResampleRule::block_mean;
  std::vector<double> class_limits_m;      ///< sea-state class lower limits, first 0 (required)
  ChainEstimator chain = ChainEstimator::full;
  bool monthly = false;                    ///< also one matrix per calendar month
  ChainEstimateOptions estimate;           ///< minimum-count rule of the monthly rows
  std::vector<double> thresholds_m;        ///< persistence thresholds; empty: the class limits > 0
  PeriodKind scatter_period = PeriodKind::tz;  ///< Hs x Tz or Hs x Tp
  std::vector<double> scatter_hs_edges_m;      ///< empty: 0, 0.5, 1, ... above the largest Hs
  std::vector<double> scatter_period_edges_s;  ///< empty: 0, 1, 2, ... above the longest period
  std::string provenance;                  ///< how the series was read (for climate.toml source)
  /// Written before the generated `source` text of climate.toml (attribution, site, period, the
  /// command line; docs/formats/time_series.md, "Output folder"); empty: none.
  std::string source_note;
  /// false: the derived tables only, without series.csv and state_series.csv (nor their
  /// [series] and [state_series] sections), so that a folder can be shipped without a copy of
  /// the record it was derived from (docs/formats/time_series.md, "--no-series").
  bool write_series = true;
};

/// Scatter counts of the series on the scatter's classes: all data, per calendar month, per year.
struct SeriesScatter {
  ScatterCounts all;
  std::vector<ScatterCounts> by_month;  ///< [m - 1]: month m
  int first_year = 0;
  std::vector<ScatterCounts> by_year;   ///< [y - first_year]: year y
};

/// What a series gives, before anything is written.
struct SeriesClimateEstimate {
  SeriesClimateOptions options;      ///< as given
  double input_time_step_h = 0.0;    ///< the step of the series as read
  TimeSeries series;                 ///< on the climate step (resampled when asked)
  GapReport gaps;                    ///< of `series`
  StateSeries states;                ///< `series` classified
  MarkovChain chain;                 ///< all months
  Eigen::VectorXd frequency;         ///< occupancy of the states among counted from-slots
  std::vector<MarkovChain> monthly;  ///< 12 when options.monthly
  /// Each class's representative period [s]: the class's mean Tz (Tp where the series has no
  /// Tz); a class never seen takes the mean steepness Hs / T^2 of the nearest class seen. Empty
  /// when the series has no period in any class.
  std::vector<double> class_period_s;
  std::vector<PersistenceStatistics> persistence;  ///< per threshold: all months, then months 1..12
  std::optional<SeriesScatter> scatter;            ///< none without the scatter's period column
  std::vector<std::string> notes;                  ///< for notes.txt
};

/// Estimates the climate from a series (already read; resampled here to the climate step).
/// Throws InputError for bad options or data that cannot give the chosen chain.
[[nodiscard]] SeriesClimateEstimate estimate_series_climate(const TimeSeries& series, const SeriesClimateOptions& options);

/// The folder's files (name in the folder, content), which the climate reader accepts
/// (climate/io/climate_reader.hpp).
[[nodiscard]] std::vector<std::pair<std::string, std::string>> series_climate_files(const SeriesClimateEstimate& estimate);

/// Reads state_series.csv (columns time_utc, state): one row per slot with Hs; slots not listed
/// are gaps. `state_count`: the climate's number of states; `time_step_h`: its step.
[[nodiscard]] StateSeries read_state_series(const std::string& path, std::size_t state_count, double time_step_h);

/// A matrix CSV "state,1..n" with 15 decimals, so rows sum to one within 1e-14 when read back.
[[nodiscard]] std::string transition_matrix_csv(const Eigen::MatrixXd& p, const std::string& comment);

}  // namespace workability::climate::series
