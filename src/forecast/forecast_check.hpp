// A hindcast replayed as if it were a sequence of forecasts (docs/forecast.md, "Checking alpha"):
// at every step a forecast of the next T_POP hours is issued, a go decision is taken on it
// against the alpha-reduced limits, and the hindcast itself says whether the limits (not
// reduced) were exceeded within those T_POP hours. The rate of exceedance after a go is what
// an alpha factor is meant to control (DNV-ST-N001, 2.6.7).
//
// With a perfect forecast (the hindcast itself) and alpha <= 1 no go is ever followed by an
// exceedance: the rate comes from the forecast's error. The error model here is a lognormal
// error of Hs that grows with lead time and persists through one forecast:
//   Hs_forecast(t + l) = Hs(t + l) exp(sigma(l) z),  sigma(l) = sigma_0 + sigma_per_day l / 24 h,
// one z ~ N(0, 1) per issued forecast (a forecast that is low stays low), independent between
// forecasts; periods and directions are taken as forecast without error.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "forecast/forecast.hpp"

namespace workability::forecast {

struct ForecastErrorModel {
  double sigma_0 = 0.0;        ///< standard deviation of ln(Hs_forecast / Hs) at lead time 0 [-]
  double sigma_per_day = 0.0;  ///< its growth per 24 h of lead time [-]
  std::size_t realisations = 1;  ///< forecasts drawn per issue time (1 for a perfect forecast)
  std::uint64_t seed = 1;
  [[nodiscard]] bool perfect() const { return sigma_0 == 0.0 && sigma_per_day == 0.0; }
  [[nodiscard]] double sigma(double lead_h) const { return sigma_0 + sigma_per_day * lead_h / 24.0; }
};

/// Bounds (docs/formats/limits.md): at most a million hindcast steps (114 years of hours; the
/// per-step results take about 100 bytes plus 16 a criterion, 0.2 GB at the bound with 7
/// criteria), 1000 realisations, 100 alphas, T_POP at most 1000 h, and at most 10^10 table
/// look-ups in all (issue times x T_POP steps x realisations: about half an hour on 2 cores).
inline constexpr std::size_t max_check_steps = 1'000'000, max_check_realisations = 1000, max_check_alphas = 100;
inline constexpr double max_check_t_pop_h = 1000.0, max_check_lookups = 1e10;

struct AlphaCheck {
  double alpha = 1.0;
  std::size_t decisions = 0;     ///< forecasts judged (issue times x realisations)
  std::size_t go = 0;            ///< of which go
  std::size_t exceeded_after_go = 0;
  [[nodiscard]] double go_fraction() const { return decisions ? static_cast<double>(go) / static_cast<double>(decisions) : 0.0; }
  /// P(the limits are exceeded within T_POP | go) [-]; NaN without a go.
  [[nodiscard]] double exceedance_rate() const;
};

struct ForecastCheck {
  std::vector<AlphaCheck> rows;  ///< per alpha, in the order given
  std::size_t issue_times = 0;   ///< judged
  std::size_t excluded = 0;      ///< issue times whose T_POP holds a step the table cannot judge
  std::vector<std::string> notes;
};

/// The check on `hindcast` (consecutive steps of `step_s`) for an operation of `t_pop_h`
/// hours. With a perfect forecast one realisation is drawn whatever error.realisations says
/// (they would all be the same), and the notes say so. InputError for alphas outside
/// 0 < alpha <= 1, sizes beyond the bounds, a negative sigma, a time step not > 0, a T_POP
/// shorter than a step or longer than the hindcast.
[[nodiscard]] ForecastCheck hindcast_check(const operability::ResponseTable& table, const std::vector<ForecastSeaState>& hindcast,
                                           std::int64_t step_s, const VesselHeading& heading, double t_pop_h,
                                           const std::vector<double>& alphas, const ForecastErrorModel& error, int threads = 0);

}  // namespace workability::forecast
