// workability forecast --forecast FILE [--format csv|ndbc] [column options] [--start TIME] [--hours H]
//                      --table TABLE [--vessel DIR|--raos FILE|--wamit PREFIX] [--criteria FILE]
//                      (--vessel-heading-deg D | --relative-heading-deg B) [--alpha A | --alpha-table FILE]
//                      [--issue-time TIME] [--operation FILE] --out OUT
// A weather forecast judged step by step against a response table (docs/forecast.md):
// OUT/forecast_operability.csv, OUT/forecast_windows.csv, OUT/forecast_timeline.svg.
#include <numbers>

#include <fmt/format.h>

#include "cli/command.hpp"
#include "cli/forecast_series_options.hpp"
#include "core/csv.hpp"
#include "core/error.hpp"
#include "core/output_folder.hpp"
#include "forecast/forecast_files.hpp"
#include "forecast/forecast_run.hpp"

namespace {

struct ForecastOptions {
  workability::cli::ForecastSeriesOptions series;
  std::string start, issue_time;
  std::optional<double> hours;
  std::string table;
  workability::cli::TableInputOptions inputs;
  workability::cli::ForecastHeadingOptions heading;
  std::optional<double> alpha;
  std::string alpha_table, operation, out;
  std::string precision = "engineering";
  std::optional<double> site_depth, offshore_depth, shoreward_deg;
  double spreading_s = 10.0;
  std::string harbour_table;
};

std::int64_t utc_option(const std::string& text, const char* option) {
  const auto t = workability::climate::series::parse_utc_time(text);
  if (!t) throw workability::InputError(option, "", "expected a UTC time YYYY-MM-DD hh:mm, got '" + text + "'");
  return *t;
}

void run_forecast_command(const ForecastOptions& o, const workability::Progress& progress) {
  using namespace workability;
  using namespace workability::climate::series;
  forecast::ForecastRequest r;
  r.table_folder = o.table;
  r.forecast_file = o.series.file;
  cli::resolve_forecast_series(o.series, r.format, r.read);
  if (!o.start.empty()) r.start_s = utc_option(o.start, "--start");
  if (!o.issue_time.empty()) r.settings.issue_time_s = utc_option(o.issue_time, "--issue-time");
  r.hours = o.hours;
  r.vessel = cli::table_vessel(o.inputs);
  if (!o.inputs.criteria.empty()) r.criteria_file = o.inputs.criteria;
  r.settings.heading.heading_deg_true = o.heading.vessel_heading_deg;
  r.settings.heading.relative_deg = o.heading.relative_heading_deg;
  r.settings.alpha = !o.alpha_table.empty() ? forecast::read_alpha_table(o.alpha_table) : forecast::constant_alpha(o.alpha.value_or(1.0));
  r.operation_file = o.operation;
  if (o.site_depth || o.offshore_depth || o.shoreward_deg) {
    if (!o.site_depth || !o.offshore_depth || !o.shoreward_deg)
      throw InputError("--site-depth", "", "a site needs --site-depth, --offshore-depth and --shoreward-deg together");
    forecast::SiteSettings site;
    site.contours.site_depth_m = *o.site_depth;
    site.contours.offshore_depth_m = *o.offshore_depth;
    site.contours.shoreward_rad = *o.shoreward_deg * std::numbers::pi / 180.0;
    site.spreading = {waves::SpreadingKind::cos_2s, o.spreading_s};
    r.site = site;
  }
  r.harbour_file = o.harbour_table;

  const forecast::ForecastOutput result = forecast::run_forecast(r, progress);
  OutputFolder out(o.out);
  out.add("forecast_operability.csv", forecast::format_forecast_csv(result.run, csv::parse_precision(o.precision, "--precision")));
  out.add("forecast_windows.csv", forecast::format_windows_csv(result.windows, result.fits));
  out.add("forecast_timeline.svg", forecast::timeline_svg(result.run, result.windows, result.title));
  for (const auto& n : result.notes) out.note(n);
  out.commit();
  std::size_t go = 0;
  for (const auto& s : result.run.steps) go += s.status == forecast::StepStatus::go;
  progress.say(fmt::format("forecast: {} of {} steps workable in {} window(s); written to {}", go, result.run.steps.size(),
                           result.windows.size(), o.out));
}

const bool registered = workability::cli::register_command(
    "forecast", "A weather forecast judged step by step against a response table: go/no-go, windows, timeline",
    [](CLI::App& sub, const workability::cli::GlobalOptions& globals) -> std::function<void()> {
      auto o = std::make_shared<ForecastOptions>();
      workability::cli::add_forecast_series_options(sub, o->series, "--forecast", "Forecast time series");
      sub.add_option("--start", o->start, "Cut the series from this UTC time, YYYY-MM-DD hh:mm (default: its first record)");
      sub.add_option("--hours", o->hours, "... for this many hours (default: to its end)")->check(workability::cli::number_at_least(0.0));
      sub.add_option("--issue-time", o->issue_time, "The forecast's issue time, the origin of lead times (default: the first step)");
      sub.add_option("--table", o->table, "Response-table folder (from workability response-table)")->required();
      workability::cli::add_table_input_options(sub, o->inputs);
      workability::cli::add_forecast_heading_options(sub, o->heading);
      auto* alpha = sub.add_option("--alpha", o->alpha, "Alpha factor on every stop limit, 0 < alpha <= 1 (default 1)");
      auto* alpha_table = sub.add_option("--alpha-table", o->alpha_table, "CSV lead_time_h,alpha: alpha by lead time");
      alpha->excludes(alpha_table);
      sub.add_option("--operation", o->operation, "Operation file (docs/formats/operation.md): where its window steps fit");
      sub.add_option("--site-depth", o->site_depth, "Water depth at the site [m]: refract and shoal the forecast to it")
          ->check(workability::cli::number_at_least(0.0));
      sub.add_option("--offshore-depth", o->offshore_depth, "Water depth at the forecast point [m]")->check(workability::cli::number_at_least(0.0));
      sub.add_option("--shoreward-deg", o->shoreward_deg, "Direction of decreasing depth, deg true (the contours' normal, towards the shore)");
      sub.add_option("--spreading-s", o->spreading_s, "cos-2s spreading exponent of the forecast's waves (default 10)")
          ->check(CLI::Range(0.5, 100.0));
      sub.add_option("--harbour-table", o->harbour_table, "CSV period_s,direction_deg,amplification applied at the site (docs/site_waves.md)");
      sub.add_option("--precision", o->precision, "engineering (default: rounded for reading) or full");
      sub.add_option("--out", o->out, "Output folder")->required();
      return [o, &globals] {
        workability::cli::require_forecast_heading(o->heading);
        run_forecast_command(*o, globals.progress());
      };
    });

}  // namespace
