#include "forecast/forecast.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "core/csv.hpp"
#include "core/error.hpp"
#include "waves/spectrum.hpp"

namespace workability::forecast {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double rad_to_deg = 180.0 / std::numbers::pi;

bool alpha_valid(double a) { return a > 0.0 && a <= 1.0; }

// The waves' relative heading [rad] (docs/conventions.md: the propagation direction from the
// bow, 180 deg head seas), beta = psi - theta_from - 180 deg (docs/method.md, the geographic
// heading policy), on 0..360 deg, folded onto 0..180 when `fold`; NaN without a direction.
double relative_heading_rad(const VesselHeading& h, const ForecastSeaState& s, bool fold) {
  double beta = 0.0;
  if (h.relative_deg) beta = *h.relative_deg;
  else if (s.wave_from_deg) beta = *h.heading_deg_true - *s.wave_from_deg - 180.0;
  else return nan;
  beta = std::fmod(beta, 360.0);
  if (beta < 0.0) beta += 360.0;
  if (fold && beta > 180.0) beta = 360.0 - beta;
  return beta / rad_to_deg;
}

// Why a sea state is outside the table's grid ("" when inside).
std::string outside_reason(const operability::ResponseTable& t, double beta, double period, double hs) {
  const char* pname = t.period_kind == waves::PeriodKind::tp ? "Tp" : "Tz";
  const double tol = 1e-9;
  if (beta < t.heading_rad.front() - tol || beta > t.heading_rad.back() + tol)
    return fmt::format("relative heading {:.1f} deg outside the table's {:g}..{:g} deg", beta * rad_to_deg,
                       t.heading_rad.front() * rad_to_deg, t.heading_rad.back() * rad_to_deg);
  if (period < t.period_s.front() - tol || period > t.period_s.back() + tol)
    return fmt::format("{} {:.2f} s outside the table's {:g}..{:g} s", pname, period, t.period_s.front(), t.period_s.back());
  if (hs > t.hs_m.back() + tol) return fmt::format("Hs {:.2f} m above the table's largest {:g} m", hs, t.hs_m.back());
  return "";
}
}  // namespace

std::optional<double> AlphaRule::at(double lead_h) const {
  if (lead_time_h.empty()) return alpha.front();
  if (lead_h < lead_time_h.front() - 1e-9 || lead_h > lead_time_h.back() + 1e-9) return std::nullopt;
  const auto hi = std::upper_bound(lead_time_h.begin(), lead_time_h.end(), lead_h);
  if (hi == lead_time_h.end()) return alpha.back();
  if (hi == lead_time_h.begin()) return alpha.front();
  const auto i = static_cast<std::size_t>(hi - lead_time_h.begin());
  const double w = (lead_h - lead_time_h[i - 1]) / (lead_time_h[i] - lead_time_h[i - 1]);
  return alpha[i - 1] + w * (alpha[i] - alpha[i - 1]);
}

AlphaRule constant_alpha(double alpha) {
  if (!alpha_valid(alpha)) throw InputError("--alpha", "", fmt::format("{:g} violates 0 < alpha <= 1", alpha));
  return AlphaRule{{}, {alpha}, fmt::format("--alpha {:g}", alpha)};
}

AlphaRule read_alpha_table(const std::string& path) {
  const csv::Table t = csv::read_file(path);
  const std::size_t c_lead = t.column("lead_time_h"), c_alpha = t.column("alpha");
  if (t.rows.empty()) throw InputError(path, "", "no rows: expected lead_time_h, alpha");
  if (t.rows.size() > 1000) throw InputError(path, "", fmt::format("{} rows; an alpha table has at most 1000", t.rows.size()));
  AlphaRule r;
  r.source = path;
  for (const auto& row : t.rows) {
    const double lead = t.number(row, c_lead), a = t.number(row, c_alpha);
    if (lead < 0.0 || (!r.lead_time_h.empty() && !(lead > r.lead_time_h.back())))
      throw InputError(path, fmt::format("line {}, column lead_time_h", row.line), "lead times must be >= 0 and strictly ascending");
    if (!alpha_valid(a)) throw InputError(path, fmt::format("line {}, column alpha", row.line), fmt::format("{:g} violates 0 < alpha <= 1", a));
    r.lead_time_h.push_back(lead);
    r.alpha.push_back(a);
  }
  return r;
}

const char* to_string(StepStatus s) {
  switch (s) {
    case StepStatus::go: return "go";
    case StepStatus::no_go: return "no-go";
    case StepStatus::outside_table: return "outside-table";
    case StepStatus::missing_value: return "missing-value";
  }
  return "?";
}

std::vector<ForecastSeaState> forecast_sea_states(const climate::series::TimeSeries& series, std::size_t first, std::size_t count,
                                                  std::size_t max_steps) {
  const std::size_t n = series.size();
  if (first >= n) throw InputError(series.source, "time", "the forecast's start lies after the series' last record");
  const std::size_t last = count == 0 ? n : std::min(n, first + count);
  if (last - first > max_steps)
    throw InputError(series.source, "time", fmt::format("{} steps; a forecast has at most {} (cut it with --start and --hours)",
                                                        last - first, max_steps));
  const auto get = [](const climate::series::Column& c, std::size_t i) { return c.empty() ? std::nullopt : c[i]; };
  std::vector<ForecastSeaState> out;
  out.reserve(last - first);
  for (std::size_t i = first; i < last; ++i)
    out.push_back({series.time_s(i), get(series.hs_m, i), get(series.tp_s, i), get(series.tz_s, i), get(series.direction_deg, i),
                   get(series.wind_speed_m_s, i), get(series.wind_direction_deg, i), std::nullopt, std::string()});
  return out;
}

ForecastRun forecast_operability(const operability::ResponseTable& table, const std::vector<ForecastSeaState>& sea_states,
                                 std::int64_t step_s, const ForecastSettings& settings) {
  if (settings.heading.heading_deg_true.has_value() == settings.heading.relative_deg.has_value())
    throw InputError("--vessel-heading-deg", "", "give the vessel's heading (deg true) or the waves' relative heading, one of them");
  if (sea_states.empty()) throw InputError("forecast", "", "no steps");
  if (step_s <= 0) throw InputError("forecast", "time step", "must be > 0");
  const std::size_t nc = table.criteria.size();
  ForecastRun run;
  run.criteria = table.criteria;
  run.units = table.units;
  run.unit_to_si = table.unit_to_si;
  run.stop_limit = table.stop_limit;
  run.period_kind = table.period_kind;
  run.step_s = step_s;
  const std::int64_t issue = settings.issue_time_s.value_or(sea_states.front().time_s);
  if (issue > sea_states.front().time_s)
    throw InputError("--issue-time", "", fmt::format("{} is after the forecast's first step {}: a forecast is issued before the "
                                                     "times it forecasts", climate::series::format_utc(issue),
                                                     climate::series::format_utc(sea_states.front().time_s)));
  for (const auto& s : sea_states) {
    const double lead = static_cast<double>(s.time_s - issue) / 3600.0;
    if (!settings.alpha.at(lead))
      throw InputError(settings.alpha.source, "lead_time_h",
                       fmt::format("the forecast's lead times reach {:g} h; the alpha table covers {:g}..{:g} h", lead,
                                   settings.alpha.lead_time_h.front(), settings.alpha.lead_time_h.back()));
  }
  const bool fold = table.heading_rad.back() <= std::numbers::pi + 1e-9;
  if (fold) run.notes.push_back("relative headings folded onto 0..180 deg, port and starboard alike, as the table's headings are");

  // The table's period from the forecast's: directly, or through the table's spectrum
  // (Tz/Tp of DNV-RP-C205, waves/spectrum.hpp) when the forecast gives only the other.
  const bool want_tp = table.period_kind == waves::PeriodKind::tp;
  const bool has_own = std::any_of(sea_states.begin(), sea_states.end(), [&](const auto& s) { return want_tp ? s.tp_s.has_value() : s.tz_s.has_value(); });
  const bool has_other = std::any_of(sea_states.begin(), sea_states.end(), [&](const auto& s) { return want_tp ? s.tz_s.has_value() : s.tp_s.has_value(); });
  const double gamma = table.shape == waves::SpectrumShape::jonswap ? table.gamma : 1.0;
  const double tz_per_tp = waves::tz_over_tp(gamma);
  if (!has_own && !has_other) throw InputError("forecast", "period", "the forecast has neither Tp nor Tz");
  if (!has_own)
    run.notes.push_back(fmt::format("the forecast gives {} only; the table's {} is taken as {} = {:.4f} x {} ({} spectrum)",
                                    want_tp ? "Tz" : "Tp", want_tp ? "Tp" : "Tz", want_tp ? "Tp" : "Tz",
                                    want_tp ? 1.0 / tz_per_tp : tz_per_tp, want_tp ? "Tz" : "Tp", waves::to_string(table.shape)));
  run.notes.push_back(fmt::format("alpha: {}", settings.alpha.source));

  std::size_t outside = 0, missing = 0, calm = 0;
  for (const auto& s : sea_states) {
    StepForecast f;
    f.time_s = s.time_s;
    f.lead_h = static_cast<double>(s.time_s - issue) / 3600.0;
    f.alpha = *settings.alpha.at(f.lead_h);
    f.value.assign(nc, nan);
    f.utilisation.assign(nc, nan);
    std::optional<double> period = want_tp ? s.tp_s : s.tz_s;
    if (!has_own && !period) {
      const auto other = want_tp ? s.tz_s : s.tp_s;
      if (other) period = want_tp ? *other / tz_per_tp : *other * tz_per_tp;
    }
    const double beta = relative_heading_rad(settings.heading, s, fold);
    f.hs_m = s.hs_m.value_or(nan);
    f.period_s = period.value_or(nan);
    f.relative_heading_deg = beta * rad_to_deg;
    f.long_wave_hs_m = s.long_wave_hs_m.value_or(nan);
    if (!s.missing_reason.empty()) {
      f.status = StepStatus::missing_value;
      f.reason = s.missing_reason;
      ++missing;
      run.steps.push_back(std::move(f));
      continue;
    }
    if (s.hs_m && *s.hs_m == 0.0) {
      // Calm: every response of the table is proportional to the waves (or, for a berthed
      // ship, their runs' statistics): zero, whatever the period and direction.
      f.status = StepStatus::go;
      f.reason = "calm (Hs 0)";
      for (std::size_t c = 0; c < nc; ++c) f.value[c] = f.utilisation[c] = 0.0;
      ++calm;
      run.steps.push_back(std::move(f));
      continue;
    }
    if (!s.hs_m || !period || std::isnan(beta)) {
      f.status = StepStatus::missing_value;
      f.reason = !s.hs_m ? "no Hs" : !period ? (want_tp ? "no Tp" : "no Tz") : "no wave direction";
      ++missing;
      run.steps.push_back(std::move(f));
      continue;
    }
    if (std::string why = outside_reason(table, beta, *period, *s.hs_m); !why.empty()) {
      f.status = StepStatus::outside_table;
      f.reason = std::move(why);
      ++outside;
      run.steps.push_back(std::move(f));
      continue;
    }
    double worst = -1.0;
    for (std::size_t c = 0; c < nc; ++c) {
      const auto v = table.at(c, beta, *period, *s.hs_m);
      if (!v) continue;
      f.value[c] = *v;
      f.utilisation[c] = *v / (f.alpha * table.stop_limit[c]);
      if (f.utilisation[c] > worst) {
        worst = f.utilisation[c];
        f.governing = static_cast<int>(c);
      }
    }
    if (f.governing < 0) {
      f.status = StepStatus::outside_table;
      f.reason = "no criterion is evaluated in the table";
      ++outside;
    } else {
      f.status = worst <= 1.0 ? StepStatus::go : StepStatus::no_go;
      f.reason = f.status == StepStatus::go ? "" : table.criteria[static_cast<std::size_t>(f.governing)] + " above its limit";
    }
    run.steps.push_back(std::move(f));
  }
  if (outside > 0)
    run.notes.push_back(fmt::format("{} of {} steps lie outside the table's grid: not judged, counted as no-go (nothing is "
                                    "extrapolated; see the reason column)", outside, run.steps.size()));
  if (calm > 0) run.notes.push_back(fmt::format("{} of {} steps are calm (Hs 0): a go with every value 0", calm, run.steps.size()));
  if (missing > 0)
    run.notes.push_back(fmt::format("{} of {} steps miss a value the table needs: not judged, counted as no-go", missing,
                                    run.steps.size()));
  return run;
}

std::vector<Window> workable_windows(const std::vector<bool>& go, std::int64_t start_s, std::int64_t step_s) {
  std::vector<Window> out;
  for (std::size_t i = 0; i < go.size();) {
    if (!go[i]) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < go.size() && go[j]) ++j;
    const auto at = [&](std::size_t k) { return start_s + static_cast<std::int64_t>(k) * step_s; };
    out.push_back({i, j - i, at(i), at(j), j == go.size()});
    i = j;
  }
  return out;
}

std::vector<Window> workable_windows(const ForecastRun& run) {
  std::vector<bool> go;
  go.reserve(run.steps.size());
  for (const auto& s : run.steps) go.push_back(s.status == StepStatus::go);
  return workable_windows(go, run.steps.empty() ? 0 : run.steps.front().time_s, run.step_s);
}

std::vector<StepFit> window_step_fits(const ForecastRun& run, const std::vector<Window>& windows, const operations::Operation& op,
                                      std::vector<std::string>& notes) {
  std::vector<StepFit> fits;
  const double step_h = static_cast<double>(run.step_s) / 3600.0;
  for (const auto& step : op.steps) {
    if (step.kind != operations::StepKind::window) continue;
    StepFit fit{step.name, step.reference_h(), step.alpha, {}};
    const bool own_hs = step.limit_from == operations::LimitFrom::given && std::isfinite(step.limit_hs_m);
    notes.push_back(fmt::format("window step '{}': T_R = {:g} h at alpha {:g} of the table's stop limits{}", step.name,
                                step.reference_h(), step.alpha,
                                own_hs ? fmt::format(", and Hs below {:g} x {:g} m (its own limit)", step.alpha, step.limit_hs_m)
                                       : std::string()));
    // A step of the forecast holds for the step's interval: T_R needs ceil(T_R / dt) of them.
    const auto needed = static_cast<std::size_t>(std::ceil(step.reference_h() / step_h - 1e-9));
    const auto within = [&](const StepForecast& s) {
      if (s.status != StepStatus::go && s.status != StepStatus::no_go) return false;
      for (std::size_t c = 0; c < run.criteria.size(); ++c)
        if (!std::isnan(s.value[c]) && s.value[c] > step.alpha * run.stop_limit[c]) return false;
      return !own_hs || s.hs_m < step.alpha * step.limit_hs_m;
    };
    for (const auto& w : windows) {
      std::optional<std::int64_t> earliest;
      std::size_t run_length = 0;
      for (std::size_t k = w.first_step; k < w.first_step + w.steps && !earliest; ++k) {
        run_length = within(run.steps[k]) ? run_length + 1 : 0;
        if (run_length >= std::max<std::size_t>(needed, 1)) earliest = run.steps[k + 1 - run_length].time_s;
      }
      fit.earliest_start_s.push_back(earliest);
      if (!earliest && w.open_end)
        notes.push_back(fmt::format("window step '{}' does not fit in the window from {} before the forecast ends: it may "
                                    "fit when the window goes on", step.name, climate::series::format_utc(w.start_s)));
    }
    fits.push_back(std::move(fit));
  }
  std::size_t others = 0;
  for (const auto& step : op.steps) others += step.kind != operations::StepKind::window;
  if (others > 0)
    notes.push_back(fmt::format("{} interruptible or wait step(s) of '{}' are not judged against the forecast: a window "
                                "step needs its whole T_R at once, the others do not", others, op.name));
  return fits;
}

}  // namespace workability::forecast
