// Operability forecasts (docs/forecast.md): a weather forecast, step by step, judged against a
// vessel's response table (workability/response_table.hpp) built in advance.
//
//   forecast_sea_states()   a forecast series (climate/series) as sea states at the vessel
//   forecast_operability()  per step: each criterion's predicted value, its utilisation of the
//                           alpha-reduced stop limit, the governing criterion, go or no-go, or
//                           why the step cannot be judged (outside the table, a missing value)
//   workable_windows()      the runs of go steps
//   window_step_fits()      where in each window an operation's weather-window steps fit
//
// Nothing is extrapolated: a sea state outside the table's grid is reported per step and is
// never a go. Units SI inside; times UTC seconds; directions in the files compass degrees
// (coming from, clockwise from north), relative headings in the convention of
// docs/conventions.md (180 deg head seas).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "climate/series/time_series.hpp"
#include "operations/operation.hpp"
#include "workability/response_table.hpp"

namespace workability::forecast {

/// The most steps a forecast may have: 10,000 (over a year of hourly steps; a weather
/// forecast is days), so that the per-step output stays readable (docs/formats/limits.md).
inline constexpr std::size_t max_forecast_steps = 10'000;

/// The alpha factor (DNV-ST-N001, 2.6.7: OP_LIM = alpha x OP_WF, the allowance for forecast
/// uncertainty), constant or as a function of lead time (docs/forecast.md, "Alpha").
struct AlphaRule {
  std::vector<double> lead_time_h;  ///< ascending, >= 0; empty: the constant alpha[0]
  std::vector<double> alpha;        ///< 0 < alpha <= 1
  std::string source;               ///< "--alpha 0.8" or the table's file, for notes
  /// alpha at a lead time, linear between the table's lead times; std::nullopt beyond them.
  [[nodiscard]] std::optional<double> at(double lead_h) const;
};
/// InputError("--alpha", ...) unless 0 < alpha <= 1.
[[nodiscard]] AlphaRule constant_alpha(double alpha);
/// A CSV file with columns lead_time_h, alpha (docs/formats/forecast.md): lead times strictly
/// ascending from >= 0, 0 < alpha <= 1, at most 1000 rows. InputError naming the file, line
/// and column otherwise.
[[nodiscard]] AlphaRule read_alpha_table(const std::string& path);

/// One forecast step at the vessel: values missing in the forecast are std::nullopt.
struct ForecastSeaState {
  std::int64_t time_s = 0;
  std::optional<double> hs_m, tp_s, tz_s;
  std::optional<double> wave_from_deg;   ///< mean wave direction, coming from, deg true
  std::optional<double> wind_speed_m_s, wind_from_deg;
  std::optional<double> long_wave_hs_m;  ///< the bound long wave's Hs at the site, when estimated
  /// Why the step cannot be judged although its values are there (e.g. it could not be moved
  /// to the site); empty: judge it.
  std::string missing_reason;
};

/// The sea states of a forecast series, from slot `first` for `count` slots (all: count = 0).
/// InputError naming the series when the slice is empty, lies outside the series, or holds
/// more than `max_steps` steps.
[[nodiscard]] std::vector<ForecastSeaState> forecast_sea_states(const climate::series::TimeSeries& series,
                                                                std::size_t first = 0, std::size_t count = 0,
                                                                std::size_t max_steps = max_forecast_steps);

/// How the vessel meets the waves: it keeps a heading over ground (the relative heading then
/// follows each step's wave direction) or a fixed heading relative to the waves.
struct VesselHeading {
  std::optional<double> heading_deg_true;   ///< the bow's compass heading
  std::optional<double> relative_deg;       ///< the waves' relative heading (docs/conventions.md)
};

struct ForecastSettings {
  VesselHeading heading;
  AlphaRule alpha = constant_alpha(1.0);
  /// The lead-time origin [UTC s] (the forecast's issue time); empty: the first step's time.
  std::optional<std::int64_t> issue_time_s;
};

enum class StepStatus { go, no_go, outside_table, missing_value };
[[nodiscard]] const char* to_string(StepStatus s);

struct StepForecast {
  std::int64_t time_s = 0;
  double lead_h = 0.0;
  double hs_m = 0.0, period_s = 0.0;     ///< the period the table is built on (Tz or Tp); NaN when missing
  double relative_heading_deg = 0.0;     ///< NaN when missing
  double long_wave_hs_m = 0.0;           ///< the site's bound long wave [m]; NaN when not estimated
  double alpha = 1.0;
  std::vector<double> value;        ///< per table criterion [SI]; NaN where not available
  std::vector<double> utilisation;  ///< value / (alpha x stop limit); NaN where not available
  int governing = -1;               ///< the criterion with the largest utilisation; -1: none (or calm)
  StepStatus status = StepStatus::missing_value;
  std::string reason;               ///< why a step is not judged, or which criterion stops it
};

struct ForecastRun {
  /// The table's criteria: names, the file's units, SI per file unit, stop limits [SI].
  std::vector<std::string> criteria, units;
  std::vector<double> unit_to_si, stop_limit;
  waves::PeriodKind period_kind = waves::PeriodKind::tz;
  std::vector<StepForecast> steps;
  std::int64_t step_s = 3600;
  std::vector<std::string> notes;
};

/// Judges every step against the table. A calm step (Hs = 0) is a go with every value 0 (every
/// response of the table vanishes with the waves). Relative headings are folded onto 0..180 deg
/// (port and starboard alike) when the table's headings lie within 0..180, and kept on 0..360
/// otherwise (a berthed ship's two sides differ). InputError when the heading is given neither
/// or both ways, when the issue time lies after the first step, when an alpha table does not
/// reach the forecast's lead times, and when the forecast has neither the table's period nor
/// one it can be converted from.
[[nodiscard]] ForecastRun forecast_operability(const operability::ResponseTable& table,
                                               const std::vector<ForecastSeaState>& sea_states, std::int64_t step_s,
                                               const ForecastSettings& settings);

/// A workable window: a run of consecutive go steps, from the first one's time to the last
/// one's time plus a step (a step stands for the interval it starts).
struct Window {
  std::size_t first_step = 0, steps = 0;
  std::int64_t start_s = 0, end_s = 0;
  bool open_end = false;  ///< it reaches the forecast's last step: it may go on beyond it
  [[nodiscard]] double length_h() const { return static_cast<double>(end_s - start_s) / 3600.0; }
};
[[nodiscard]] std::vector<Window> workable_windows(const std::vector<bool>& go, std::int64_t start_s, std::int64_t step_s);
[[nodiscard]] std::vector<Window> workable_windows(const ForecastRun& run);

/// An operation's weather-window step (operations/operation.hpp) against a forecast: within
/// each workable window, the earliest start from which its T_R = T_POP + T_C hours are all
/// within its own alpha x stop limits of the table's criteria (and below alpha x its own
/// limit_hs_m when the file gives one).
struct StepFit {
  std::string step;
  double reference_h = 0.0;  ///< T_R
  double alpha = 1.0;
  std::vector<std::optional<std::int64_t>> earliest_start_s;  ///< per window; empty: it does not fit
};
/// Fits of every window step of `op`, in their order. The notes say which steps' own Hs limits
/// were applied and that the interruptible and wait steps are not judged here.
[[nodiscard]] std::vector<StepFit> window_step_fits(const ForecastRun& run, const std::vector<Window>& windows,
                                                    const operations::Operation& op, std::vector<std::string>& notes);

}  // namespace workability::forecast
