// The forecast command's chain (docs/forecast.md): read the table and check that it was built
// for the vessel and criteria given, read the forecast and cut it, judge it step by step, find
// the windows and where an operation's window steps fit.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "climate/io/series_reader.hpp"
#include "core/progress.hpp"
#include "forecast/forecast.hpp"
#include "forecast/forecast_check.hpp"
#include "forecast/site_conditions.hpp"
#include "study/study_spec.hpp"
#include "workability/io/response_table_csv.hpp"

namespace workability::forecast {

/// Refuses (InputError, one line) a table whose manifest says it was built from another vessel
/// or criteria file than the ones given (their content digests differ). Either may be absent:
/// it is then not checked, and the notes say so.
void check_table_inputs(const operability::StoredTable& table, const std::optional<study::VesselSpec>& vessel,
                        const std::optional<std::string>& criteria_file, std::vector<std::string>& notes);

struct ForecastRequest {
  std::string table_folder;
  std::optional<study::VesselSpec> vessel;    ///< checked against the table's manifest when given
  std::optional<std::string> criteria_file;   ///< likewise
  std::string forecast_file;
  climate::series::SeriesFormat format = climate::series::SeriesFormat::csv;
  climate::series::SeriesReadOptions read;
  std::optional<std::int64_t> start_s;        ///< cut the series from this time (a record's)
  std::optional<double> hours;                ///< ... for this many hours
  ForecastSettings settings;
  std::string operation_file;                 ///< optional
  /// From the forecast point to the site (shape and gamma are taken from the table); empty:
  /// the forecast is taken as it is at the vessel.
  std::optional<SiteSettings> site;
  std::string harbour_file;                   ///< optional, with a site: a harbour amplification table
};

struct ForecastOutput {
  ForecastRun run;
  std::vector<Window> windows;
  std::vector<StepFit> fits;
  std::string title;
  std::vector<std::string> notes;
};

[[nodiscard]] ForecastOutput run_forecast(const ForecastRequest& request, const Progress& progress);

struct ForecastCheckRequest {
  std::string table_folder;
  std::optional<study::VesselSpec> vessel;
  std::optional<std::string> criteria_file;
  std::string series_file;
  climate::series::SeriesFormat format = climate::series::SeriesFormat::csv;
  climate::series::SeriesReadOptions read;
  VesselHeading heading;
  double t_pop_h = 0.0;
  std::vector<double> alphas;
  ForecastErrorModel error;
  int threads = 0;
};

struct ForecastCheckOutput {
  ForecastCheck check;
  std::vector<std::string> notes;
};

/// The hindcast replayed as forecasts (forecast_check.hpp) after the table's inputs are checked.
[[nodiscard]] ForecastCheckOutput run_forecast_check(const ForecastCheckRequest& request, const Progress& progress);

}  // namespace workability::forecast
