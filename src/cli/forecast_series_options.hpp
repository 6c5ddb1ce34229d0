// The options shared by `forecast` and `forecast-check`: how to read a forecast or hindcast
// series (docs/formats/forecast.md), and the vessel and criteria a table is checked against.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "climate/io/series_reader.hpp"
#include "core/error.hpp"
#include "study/study_spec.hpp"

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

struct TableInputOptions {
  std::string vessel, raos, wamit, berth, criteria;
};

inline void add_table_input_options(CLI::App& sub, TableInputOptions& o) {
  auto* vessel = sub.add_option("--vessel", o.vessel, "The vessel folder the table must have been built for (checked)");
  auto* raos = sub.add_option("--raos", o.raos, "... or its RAO file");
  auto* wamit = sub.add_option("--wamit", o.wamit, "... or its WAMIT case");
  vessel->excludes(raos)->excludes(wamit);
  raos->excludes(wamit);
  sub.add_option("--berth", o.berth, "... and the berth file of a berthed ship's table (checked with the vessel)");
  sub.add_option("--criteria", o.criteria, "The criteria file the table must have been built from (checked)");
}

/// The vessel to check the table against; empty when none is named. InputError for --berth
/// without the vessel it belongs to.
inline std::optional<study::VesselSpec> table_vessel(const TableInputOptions& o) {
  if (o.vessel.empty() && o.raos.empty() && o.wamit.empty()) {
    if (!o.berth.empty()) throw InputError("--berth", "", "a berth is checked with its ship: give --vessel (or --wamit) too");
    return std::nullopt;
  }
  study::VesselSpec v;
  v.source = !o.vessel.empty() ? study::VesselSource::vessel_folder
             : !o.raos.empty() ? study::VesselSource::raos_csv
                               : study::VesselSource::wamit;
  v.path = !o.vessel.empty() ? o.vessel : (!o.raos.empty() ? o.raos : o.wamit);
  v.name = v.path;
  v.berth = o.berth;
  return v;
}

/// The heading a forecast is judged at: the vessel's (compass) or a fixed relative one.
struct ForecastHeadingOptions {
  std::optional<double> vessel_heading_deg, relative_heading_deg;
};

inline void add_forecast_heading_options(CLI::App& sub, ForecastHeadingOptions& o) {
  auto* heading = sub.add_option("--vessel-heading-deg", o.vessel_heading_deg, "The vessel's heading, deg true (compass)");
  auto* relative = sub.add_option("--relative-heading-deg", o.relative_heading_deg,
                                  "... or a fixed wave heading relative to the vessel (180 head seas)");
  heading->excludes(relative);
}

/// InputError unless one of the two was given.
inline void require_forecast_heading(const ForecastHeadingOptions& o) {
  if (!o.vessel_heading_deg && !o.relative_heading_deg)
    throw InputError("--vessel-heading-deg", "", "give the vessel's heading (deg true) or --relative-heading-deg");
}

}  // namespace workability::cli
