// The options that say how to read a forecast or hindcast series (docs/formats/forecast.md),
// shared by `forecast` and `forecast-check`.
#pragma once

#include <filesystem>
#include <string>

#include <CLI/CLI.hpp>

#include "climate/io/series_reader.hpp"
#include "core/error.hpp"

namespace workability::cli {

struct ForecastSeriesOptions {
  std::string file, format, time_column, hs_column, tz_column, tp_column, direction_column, wind_column, wind_direction_column;
};

inline void add_forecast_series_options(CLI::App& sub, ForecastSeriesOptions& o, const std::string& option, const std::string& what) {
  sub.add_option(option, o.file, what + ": CSV (docs/formats/forecast.md) or NDBC text")->required();
  sub.add_option("--format", o.format, "csv or ndbc (default: ndbc for .dat/.txt, csv otherwise)");
  sub.add_option("--time-column", o.time_column, "CSV: the UTC time column (default time)");
  sub.add_option("--hs-column", o.hs_column, "The Hs column [m] (default hs_m; NDBC WVHT)");
  sub.add_option("--tp-column", o.tp_column, "The Tp column [s] (default tp_s; NDBC DPD; 'none' to skip)");
  sub.add_option("--tz-column", o.tz_column, "The Tz column [s] (default none; NDBC APD)");
  sub.add_option("--direction-column", o.direction_column, "Mean wave direction, coming from, deg true (default wave_from_deg; NDBC MWD)");
  sub.add_option("--wind-column", o.wind_column, "Wind speed [m/s] (default none; NDBC WSPD)");
  sub.add_option("--wind-direction-column", o.wind_direction_column, "Wind direction, coming from, deg true (default none; NDBC WDIR)");
}

/// The format and columns: the forecast CSV's own names by default (time, hs_m, tp_s,
/// wave_from_deg), NDBC's for NDBC files; each option overrides one ("none" drops it).
inline void resolve_forecast_series(const ForecastSeriesOptions& o, climate::series::SeriesFormat& format,
                                    climate::series::SeriesReadOptions& read) {
  using namespace climate::series;
  const std::string ext = std::filesystem::path(o.file).extension().string();
  format = !o.format.empty() ? parse_series_format(o.format, "--format", "")
                             : (ext == ".dat" || ext == ".txt" ? SeriesFormat::ndbc : SeriesFormat::csv);
  SeriesColumns& c = read.columns;
  if (format == SeriesFormat::ndbc) {
    c = ndbc_columns();
    c.wind_direction = "WDIR";
  } else {
    c = SeriesColumns{};
    c.time = "time";
    c.hs = "hs_m";
    c.tp = "tp_s";
    c.direction = "wave_from_deg";
  }
  const auto set = [](std::string& field, const std::string& given) {
    if (!given.empty()) field = given == "none" ? std::string() : given;
  };
  set(c.time, o.time_column);
  set(c.hs, o.hs_column);
  set(c.tz, o.tz_column);
  set(c.tp, o.tp_column);
  set(c.direction, o.direction_column);
  set(c.wind_speed, o.wind_column);
  set(c.wind_direction, o.wind_direction_column);
  if (c.hs.empty()) throw InputError("--hs-column", "", "name the Hs column of the series");
}

}  // namespace workability::cli
