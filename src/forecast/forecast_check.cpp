#include "forecast/forecast_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <boost/random/normal_distribution.hpp>
#include <fmt/format.h>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "core/random_streams.hpp"

namespace workability::forecast {

double AlphaCheck::exceedance_rate() const {
  return go ? static_cast<double>(exceeded_after_go) / static_cast<double>(go) : std::numeric_limits<double>::quiet_NaN();
}

ForecastCheck hindcast_check(const operability::ResponseTable& table, const std::vector<ForecastSeaState>& hindcast, std::int64_t step_s,
                             const VesselHeading& heading, double t_pop_h, const std::vector<double>& alphas,
                             const ForecastErrorModel& error, int threads) {
  if (alphas.empty() || alphas.size() > max_check_alphas)
    throw InputError("--alphas", "", fmt::format("{} alphas; give 1 to {}", alphas.size(), max_check_alphas));
  for (double a : alphas)
    if (!(a > 0.0 && a <= 1.0)) throw InputError("--alphas", "", fmt::format("{:g} violates 0 < alpha <= 1", a));
  if (!(error.sigma_0 >= 0.0) || !(error.sigma_per_day >= 0.0))
    throw InputError("--error-sigma", "", "the forecast error's standard deviations must be >= 0");
  if (error.realisations < 1 || error.realisations > max_check_realisations)
    throw InputError("--realisations", "", fmt::format("{}; give 1 to {}", error.realisations, max_check_realisations));
  if (step_s <= 0) throw InputError("forecast-check", "time step", "must be > 0");
  if (hindcast.size() > max_check_steps)
    throw InputError("forecast-check", "steps", fmt::format("{} steps; a hindcast check takes at most {}", hindcast.size(), max_check_steps));
  const double step_h = static_cast<double>(step_s) / 3600.0;
  if (!(t_pop_h >= step_h) || t_pop_h > max_check_t_pop_h)
    throw InputError("--t-pop-h", "", fmt::format("{:g} h; give from one step ({:g} h) to {:g} h", t_pop_h, step_h, max_check_t_pop_h));
  const auto window = static_cast<std::size_t>(std::ceil(t_pop_h / step_h - 1e-9));
  if (window > hindcast.size())
    throw InputError("--t-pop-h", "", fmt::format("{:g} h is longer than the hindcast's {} steps", t_pop_h, hindcast.size()));
  const std::size_t realisations = error.perfect() ? 1 : error.realisations;
  const double lookups = static_cast<double>(hindcast.size() - window + 1) * static_cast<double>(window) * static_cast<double>(realisations);
  if (lookups > max_check_lookups)
    throw InputError("--realisations", "", fmt::format("{} issue times x {} steps of T_POP x {} realisations is {:.3g} look-ups, "
                                                       "more than the {:.0e} a check may take", hindcast.size() - window + 1,
                                                       window, realisations, lookups, max_check_lookups));

  // The truth: each step judged at alpha 1 (the limits themselves).
  ForecastSettings truth_settings;
  truth_settings.heading = heading;
  const ForecastRun truth = forecast_operability(table, hindcast, step_s, truth_settings);
  const std::size_t n = truth.steps.size(), nc = table.criteria.size();
  std::vector<double> u_true(n, std::numeric_limits<double>::quiet_NaN());
  for (std::size_t t = 0; t < n; ++t) {
    const StepForecast& s = truth.steps[t];
    if (s.status == StepStatus::go || s.status == StepStatus::no_go)
      u_true[t] = s.governing < 0 ? 0.0 : s.utilisation[static_cast<std::size_t>(s.governing)];  // calm: 0
  }
  const double hs_top = table.hs_m.back();
  const auto forecast_utilisation = [&](std::size_t t, double hs) {
    if (hs > hs_top) return std::numeric_limits<double>::infinity();  // beyond the table: never a go
    const StepForecast& s = truth.steps[t];
    const double beta = s.relative_heading_deg * 3.141592653589793 / 180.0;
    double worst = 0.0;
    for (std::size_t c = 0; c < nc; ++c)
      if (const auto v = table.at(c, beta, s.period_s, hs)) worst = std::max(worst, *v / table.stop_limit[c]);
    return worst;
  };

  const std::size_t issues = n - window + 1;
  const std::size_t chunks = std::min<std::size_t>(issues, 256);
  std::vector<std::vector<AlphaCheck>> partial(chunks, std::vector<AlphaCheck>(alphas.size()));
  std::vector<std::size_t> excluded(chunks, 0);
  parallel_for(chunks, threads, [&](std::size_t chunk) {
    std::vector<AlphaCheck>& rows = partial[chunk];
    for (std::size_t i = chunk * issues / chunks; i < (chunk + 1) * issues / chunks; ++i) {
      double true_max = 0.0;
      bool judged = true;
      for (std::size_t k = i; k < i + window; ++k) {
        judged = judged && !std::isnan(u_true[k]);
        if (judged) true_max = std::max(true_max, u_true[k]);
      }
      if (!judged) {
        ++excluded[chunk];
        continue;
      }
      const bool exceeded = true_max > 1.0;
      // One stream per issue time: the result does not depend on the thread count.
      auto engine = make_engine(error.seed, i);
      boost::random::normal_distribution<double> normal;
      for (std::size_t r = 0; r < realisations; ++r) {
        double forecast_max = true_max;
        if (!error.perfect()) {
          const double z = normal(engine);
          forecast_max = 0.0;
          for (std::size_t k = i; k < i + window; ++k) {
            const double lead_h = static_cast<double>(k - i) * step_h;
            const double hs = *hindcast[k].hs_m * std::exp(error.sigma(lead_h) * z);
            forecast_max = std::max(forecast_max, forecast_utilisation(k, hs));
          }
        }
        for (std::size_t a = 0; a < alphas.size(); ++a) {
          ++rows[a].decisions;
          if (forecast_max <= alphas[a]) {
            ++rows[a].go;
            rows[a].exceeded_after_go += exceeded;
          }
        }
      }
    }
  });
  ForecastCheck out;
  out.rows.resize(alphas.size());
  for (std::size_t a = 0; a < alphas.size(); ++a) {
    out.rows[a].alpha = alphas[a];
    for (const auto& p : partial) {
      out.rows[a].decisions += p[a].decisions;
      out.rows[a].go += p[a].go;
      out.rows[a].exceeded_after_go += p[a].exceeded_after_go;
    }
  }
  for (std::size_t e : excluded) out.excluded += e;
  out.issue_times = issues - out.excluded;
  out.notes.push_back(fmt::format("{} forecasts of T_POP = {:g} h ({} steps) issued at every step of the hindcast; {} left out because "
                                  "their T_POP holds a step the table cannot judge (outside its grid or missing a value)",
                                  issues, t_pop_h, window, out.excluded));
  out.notes.push_back(error.perfect()
                          ? std::string("perfect forecast: the hindcast is its own forecast, so with alpha <= 1 no go can be "
                                        "followed by an exceedance; one realisation per issue time (they would all be the same)")
                          : fmt::format("forecast error: Hs x exp(sigma z), sigma = {:g} + {:g} per day of lead time, one z per "
                                        "forecast, {} realisations per issue time, seed {}; periods and directions without error",
                                        error.sigma_0, error.sigma_per_day, realisations, error.seed));
  // What the hindcast's own steps were (folded headings, calm steps, steps outside the table);
  // its alpha is 1 by construction, and its steps outside the table leave issue times out here.
  for (const auto& n2 : truth.notes)
    if (!n2.starts_with("alpha:")) out.notes.push_back("hindcast steps: " + n2.substr(0, n2.find(": not judged, counted as no-go")));
  return out;
}

}  // namespace workability::forecast
