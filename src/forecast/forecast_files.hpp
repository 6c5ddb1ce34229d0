// A forecast's results as files (docs/forecast.md, "Files"):
//   forecast_operability.csv  one row per step: the sea state, alpha, each criterion's predicted
//                             value (the criteria file's unit) and utilisation of its
//                             alpha-reduced stop limit, the governing criterion, the decision
//                             (go, no-go, outside-table, missing-value) and why;
//   forecast_windows.csv      the workable windows (start, end, length) and, with an operation,
//                             the earliest start of each window step within each window;
//   forecast_timeline.svg     the utilisations against time with the windows shaded;
//   forecast_check.csv        a hindcast replayed as forecasts: per alpha, how often a go was
//                             followed by an exceedance within T_POP.
#pragma once

#include <string>
#include <vector>

#include "core/csv.hpp"
#include "forecast/forecast.hpp"
#include "forecast/forecast_check.hpp"

namespace workability::forecast {

/// Values rounded to engineering precision (core/csv.hpp) unless `precision` is full.
[[nodiscard]] std::string format_forecast_csv(const ForecastRun& run, csv::Precision precision = csv::Precision::engineering);
[[nodiscard]] std::string format_windows_csv(const std::vector<Window>& windows, const std::vector<StepFit>& fits);
/// forecast_check.csv: per alpha, the decisions, the go fraction and the rate of exceedance
/// after a go, for the check's T_POP and error model.
[[nodiscard]] std::string format_check_csv(const ForecastCheck& check, double t_pop_h, const ForecastErrorModel& error);
/// `title` names the vessel and the forecast.
[[nodiscard]] std::string timeline_svg(const ForecastRun& run, const std::vector<Window>& windows, const std::string& title);

}  // namespace workability::forecast
