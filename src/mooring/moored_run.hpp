// One sea state at a berth in the time domain (docs/mooring.md, "A run at a berth"): the ship's
// database, the berth's lines and fenders, a long-crested sea; the time series and their
// statistics as tables.
#pragma once

#include <string>
#include <vector>

#include "hydro/hydro_db.hpp"
#include "mooring/cummins.hpp"
#include "mooring/io/berth_reader.hpp"
#include "mooring/qtf.hpp"
#include "waves/sea_state.hpp"
#include "waves/statistics.hpp"

namespace workability::mooring {

struct MooredSeaState {
  double hs_m = 1.0;
  double tp_s = 10.0;
  double heading_rad = 0.0;  ///< wave propagation direction; the database's nearest is used
  double duration_s = 3.0 * 3600.0;
  unsigned seed = 1;
  std::size_t components = 300;
  bool second_order = true;
  /// Short-crested about heading_rad (docs/mooring.md, "Short-crested seas"); default long-crested.
  waves::Spreading spreading;
};

struct QuantityStatistics {
  std::string name;  ///< surge, ..., a line's or a fender's name
  std::string unit;  ///< m, deg, kN
  double mean = 0.0, std = 0.0, min = 0.0, max = 0.0;
  double breaking_load = 0.0;  ///< lines [kN]; 0 otherwise
};

struct MooredRun {
  std::vector<std::string> columns;          ///< time_s, then one per quantity with its unit
  std::vector<std::vector<double>> rows;     ///< the time series at the output step (after the start-up)
  std::vector<QuantityStatistics> statistics;
  double heading_used_rad = 0.0;
  std::vector<std::string> notes;
};

/// Pierson-Moskowitz: Tp / Tz (docs/method.md), the relation every run at a berth takes its
/// peak period from.
inline constexpr double tp_over_tz = 1.4049;

/// The database's heading nearest to `heading_rad`; InputError (file "--heading-deg") when it
/// is more than 5 deg away.
[[nodiscard]] std::size_t nearest_heading(const hydro::HydroDB& db, double heading_rad);

/// The direction a run at `heading_rad` uses, checked before any run (InputError, file
/// "--heading-deg"): long-crested, the database's nearest heading within 5 deg; short-crested,
/// the heading itself, once every direction the run will draw (the same seed, the same draws)
/// lies within the database's headings.
[[nodiscard]] double checked_run_heading(const hydro::HydroDB& db, double heading_rad, const waves::Spreading& spreading,
                                         unsigned seed);

/// The headings a ship's database needs for runs at `headings_rad`: those, or for a short-crested
/// sea every 10 deg from 0 to 180 (mirrored beyond, docs/mooring.md, "Short-crested seas").
[[nodiscard]] std::vector<double> database_headings(const std::vector<double>& headings_rad,
                                                    const waves::Spreading& spreading);

/// A statistic of a record from its standard deviation: significant (2 std), characteristic
/// (2 sqrt(2) std) or rms (std); std::invalid_argument for the others.
[[nodiscard]] double record_statistic(waves::Statistic statistic, double std);

/// Simulates `startup` (5 min, the wave force ramped in over its first half) and then the
/// duration; reports from the end of the start-up. The database must reach 0.25 to 1.6 rad/s
/// around the spectrum, the components' band. InputError (file "--heading-deg") when the
/// database has no heading within 5 deg of the one asked.
/// With `qtf`, the slowly varying force comes from the full QTF (pairs with difference
/// frequencies to 2 pi / 20 s) instead of Newman's approximation; long-crested seas only
/// (InputError "--qtf" otherwise).
[[nodiscard]] MooredRun run_moored(const hydro::HydroDB& db, const Berth& berth, const MooredSeaState& sea,
                                   double output_step_s = 0.5, const Qtf* qtf = nullptr);

/// moored_time_series.csv and moored_statistics.csv (docs/formats/berth.md, "Outputs").
[[nodiscard]] std::string format_moored_time_series_csv(const MooredRun& run);
[[nodiscard]] std::string format_moored_statistics_csv(const MooredRun& run);

}  // namespace workability::mooring
