#include "forecast/forecast_files.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "climate/series/time_series.hpp"
#include "core/csv.hpp"
#include "plot/charts.hpp"

namespace workability::forecast {

namespace {
using climate::series::format_utc;

// Text cells come from users' files (criterion names): a comma would split the cell.
std::string cell_text(std::string s) {
  std::replace(s.begin(), s.end(), ',', ';');
  return s;
}

std::optional<double> finite(double v) { return std::isfinite(v) ? std::optional<double>(v) : std::nullopt; }
}  // namespace

std::string format_forecast_csv(const ForecastRun& run, csv::Precision precision) {
  const bool long_waves = std::any_of(run.steps.begin(), run.steps.end(), [](const auto& s) { return std::isfinite(s.long_wave_hs_m); });
  std::vector<std::string> header{"time_utc", "lead_h", "hs_m", run.period_kind == waves::PeriodKind::tp ? "tp_s" : "tz_s",
                                  "relative_heading_deg"};
  if (long_waves) header.emplace_back("long_wave_hs_m");
  header.emplace_back("alpha");
  for (std::size_t c = 0; c < run.criteria.size(); ++c) {
    std::string unit = run.units[c];
    std::replace(unit.begin(), unit.end(), '/', '_');  // m/s2 -> m_s2: a column name, not a path
    header.push_back(cell_text(run.criteria[c] + "_" + unit));
    header.push_back(cell_text(run.criteria[c] + "_utilisation"));
  }
  for (const char* h : {"governing", "max_utilisation", "decision", "reason"}) header.emplace_back(h);
  csv::Writer w(header, precision);
  for (const auto& s : run.steps) {
    w.cell(format_utc(s.time_s)).cell(s.lead_h).cell(finite(s.hs_m)).cell(finite(s.period_s)).cell(finite(s.relative_heading_deg));
    if (long_waves) w.cell(finite(s.long_wave_hs_m));
    w.cell(s.alpha);
    for (std::size_t c = 0; c < run.criteria.size(); ++c) {
      w.cell(finite(s.value[c] / run.unit_to_si[c]));
      w.cell(finite(s.utilisation[c]));
    }
    const auto g = static_cast<std::size_t>(std::max(s.governing, 0));
    w.cell(s.governing >= 0 ? cell_text(run.criteria[g]) : std::string());
    w.cell(s.governing >= 0 ? finite(s.utilisation[g]) : std::nullopt);
    w.cell(to_string(s.status)).cell(cell_text(s.reason));
    w.end_row();
  }
  return w.text();
}

std::string format_windows_csv(const std::vector<Window>& windows, const std::vector<StepFit>& fits) {
  std::vector<std::string> header{"window", "start_utc", "end_utc", "length_h", "steps", "open_end"};
  for (const auto& f : fits) header.push_back(cell_text(f.step) + "_earliest_start_utc");
  csv::Writer w(header);
  for (std::size_t i = 0; i < windows.size(); ++i) {
    const Window& win = windows[i];
    w.cell(i + 1).cell(format_utc(win.start_s)).cell(format_utc(win.end_s)).cell(win.length_h()).cell(win.steps);
    w.cell(win.open_end ? "yes" : "no");
    for (const auto& f : fits) w.cell(f.earliest_start_s[i] ? format_utc(*f.earliest_start_s[i]) : std::string());
    w.end_row();
  }
  return w.text();
}

std::string format_check_csv(const ForecastCheck& check, double t_pop_h, const ForecastErrorModel& error) {
  csv::Writer w({"alpha", "t_pop_h", "sigma_0", "sigma_per_day", "decisions", "go", "go_fraction", "exceeded_after_go",
                 "exceedance_rate_after_go"});
  for (const auto& r : check.rows) {
    w.cell(r.alpha).cell(t_pop_h).cell(error.sigma_0).cell(error.sigma_per_day).cell(r.decisions).cell(r.go).cell(r.go_fraction());
    w.cell(r.exceeded_after_go).cell(finite(r.exceedance_rate()));
    w.end_row();
  }
  return w.text();
}

std::string timeline_svg(const ForecastRun& run, const std::vector<Window>& windows, const std::string& title) {
  plot::XYChart chart;
  chart.title = title;
  chart.x.label = fmt::format("hours from {} UTC [h]", run.steps.empty() ? std::string() : format_utc(run.steps.front().time_s));
  chart.y.label = "utilisation of the alpha-reduced limit [-]";
  chart.y.min = 0.0;
  chart.horizontal_lines = {1.0};
  const std::int64_t t0 = run.steps.empty() ? 0 : run.steps.front().time_s;
  const auto hours = [&](std::int64_t t) { return static_cast<double>(t - t0) / 3600.0; };
  for (std::size_t c = 0; c < run.criteria.size(); ++c) {
    plot::Series s;
    s.label = run.criteria[c];
    for (const auto& step : run.steps) {
      s.x.push_back(hours(step.time_s));
      s.y.push_back(step.utilisation[c]);
    }
    if (std::any_of(s.y.begin(), s.y.end(), [](double v) { return std::isfinite(v); })) chart.series.push_back(std::move(s));
  }
  for (const auto& w : windows) chart.bands.emplace_back(hours(w.start_s), hours(w.end_s));
  chart.band_label = "workable window";
  if (chart.series.empty()) {
    // Nothing judged (every step outside the table): an empty chart that says so.
    plot::Series s;
    s.label = "no step inside the table";
    s.x = {0.0, std::max(1.0, hours(run.steps.empty() ? 0 : run.steps.back().time_s))};
    s.y = {0.0, 0.0};
    chart.series.push_back(std::move(s));
  }
  return plot::svg(chart, plot::Size{900, 440});
}

}  // namespace workability::forecast
