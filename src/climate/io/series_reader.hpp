// Readers of metocean time series (docs/formats/time_series.md):
//   read_ndbc()        NOAA NDBC standard meteorological files (whitespace separated, a header
//                      line of column names, optionally a '#' units line; per-column missing
//                      value sentinels 99 / 999 / 9999, see ndbc_sentinel()).
//   read_csv_series()  comma-separated files with named columns; '#' comment lines first.
// Both give a TimeSeries on a regular grid from the first to the last record: records must
// lie on that grid (an InputError names the line otherwise); slots without a record are
// counted as absent and left missing.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "climate/series/time_series.hpp"

namespace workability::climate::series {

enum class SeriesFormat { ndbc, csv };
[[nodiscard]] const char* to_string(SeriesFormat f);
/// "ndbc" or "csv"; throws InputError naming `field` otherwise.
[[nodiscard]] SeriesFormat parse_series_format(const std::string& text, const std::string& file, const std::string& where);

/// Column names in the file. Empty: not read (hs must be given). For NDBC files the time is
/// built from the YY/YYYY MM DD hh [mm] columns and `time` is ignored.
struct SeriesColumns {
  std::string time = "time";
  std::string hs;
  std::string tz;
  std::string tp;
  std::string direction;
  std::string wind_speed;
  std::string wind_direction;  ///< coming from, deg true
};

/// NDBC's names: WVHT (Hs), APD (average period, taken as Tz), DPD (dominant period, Tp),
/// MWD (wave direction), WSPD (wind speed); the wind direction (WDIR) only when named.
[[nodiscard]] SeriesColumns ndbc_columns();

/// The most time steps a series may span (first to last record): 10 million, about 1100 years
/// of hourly data or 190 years of 10-minute data; each variable read costs 16 bytes a step
/// (docs/formats/limits.md).
inline constexpr std::size_t max_series_slots = 10'000'000;

struct SeriesReadOptions {
  SeriesColumns columns;
  /// The time step [s]. Default: the most common spacing between consecutive records.
  std::optional<std::int64_t> step_s;
};

/// The missing-value sentinel of an NDBC column (WVHT, WSPD, DPD, APD, GST, VIS, TIDE 99;
/// WDIR, MWD, ATMP, WTMP, DEWP 999; PRES 9999); std::nullopt for a column not in that list,
/// whose values are then missing when equal to any of 99, 999, 9999.
[[nodiscard]] std::optional<double> ndbc_sentinel(const std::string& column);

/// A series manifest (docs/formats/time_series.md, "Series manifest"): a TOML file naming the
/// data file (relative to the manifest), its format and its columns, so that a site's record
/// can be described once. Unknown keys are an error listing the accepted ones.
struct SeriesManifest {
  std::string file;          ///< resolved path of the data file
  SeriesFormat format = SeriesFormat::csv;
  SeriesColumns columns;     ///< NDBC defaults for format "ndbc", overridden by the manifest
  std::optional<std::int64_t> step_s;  ///< time_step_h, when given
};
[[nodiscard]] SeriesManifest read_series_manifest(const std::string& path);

[[nodiscard]] TimeSeries read_ndbc(const std::string& path, const SeriesReadOptions& options);
[[nodiscard]] TimeSeries read_csv_series(const std::string& path, const SeriesReadOptions& options);

}  // namespace workability::climate::series
