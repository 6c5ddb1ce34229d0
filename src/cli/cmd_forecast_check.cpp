// workability forecast-check --series FILE [column options] --table TABLE [--vessel ... --criteria FILE]
//                            (--vessel-heading-deg D | --relative-heading-deg B) --t-pop-h H
//                            [--alphas 0.6,0.7,0.8,0.9,1] [--error-sigma-0 S0 --error-sigma-per-day S1]
//                            [--realisations N] [--seed S] [--threads N] --out OUT
// A hindcast replayed as if it were forecasts (docs/forecast.md, "Checking alpha"):
// OUT/forecast_check.csv.
#include <fmt/format.h>

#include "cli/command.hpp"
#include "cli/forecast_series_options.hpp"
#include "core/csv.hpp"
#include "core/error.hpp"
#include "core/output_folder.hpp"
#include "forecast/forecast_files.hpp"
#include "forecast/forecast_run.hpp"

namespace {

struct CheckOptions {
  workability::cli::ForecastSeriesOptions series;
  std::string table;
  workability::cli::TableInputOptions inputs;
  workability::cli::ForecastHeadingOptions heading;
  double t_pop_h = 0.0;
  std::string alphas = "0.6,0.7,0.8,0.9,1";
  double sigma_0 = 0.0, sigma_per_day = 0.0;
  std::size_t realisations = 20;
  std::uint64_t seed = 1;
  int threads = 0;
  std::string out;
};

void run_check(const CheckOptions& o, const workability::Progress& progress) {
  using namespace workability;
  forecast::ForecastCheckRequest r;
  r.table_folder = o.table;
  r.vessel = cli::table_vessel(o.inputs);
  if (!o.inputs.criteria.empty()) r.criteria_file = o.inputs.criteria;
  r.series_file = o.series.file;
  cli::resolve_forecast_series(o.series, r.format, r.read);
  r.heading = {o.heading.vessel_heading_deg, o.heading.relative_heading_deg};
  r.t_pop_h = o.t_pop_h;
  r.alphas = csv::parse_number_list(o.alphas, "--alphas");
  r.error = {o.sigma_0, o.sigma_per_day, o.realisations, o.seed};
  r.threads = o.threads;
  const forecast::ForecastCheckOutput result = forecast::run_forecast_check(r, progress);
  OutputFolder out(o.out);
  out.add("forecast_check.csv", forecast::format_check_csv(result.check, o.t_pop_h, r.error));
  for (const auto& n : result.notes) out.note(n);
  out.commit();
  progress.say(fmt::format("forecast-check: {} issue times judged; written to {}/forecast_check.csv", result.check.issue_times, o.out));
}

const bool registered = workability::cli::register_command(
    "forecast-check", "A hindcast replayed as forecasts: how often a go is followed by a limit exceedance, per alpha",
    [](CLI::App& sub, const workability::cli::GlobalOptions& globals) -> std::function<void()> {
      auto o = std::make_shared<CheckOptions>();
      workability::cli::add_forecast_series_options(sub, o->series, "--series", "Hindcast time series");
      sub.add_option("--table", o->table, "Response-table folder (from workability response-table)")->required();
      workability::cli::add_table_input_options(sub, o->inputs);
      workability::cli::add_forecast_heading_options(sub, o->heading);
      sub.add_option("--t-pop-h", o->t_pop_h, "The planned operation period T_POP [h]")->required()->check(workability::cli::number_at_least(0.0));
      sub.add_option("--alphas", o->alphas, "Alpha factors to compare (default 0.6,0.7,0.8,0.9,1)");
      sub.add_option("--error-sigma-0", o->sigma_0, "Forecast error: sd of ln(Hs_forecast/Hs) at lead time 0 (default 0: perfect)")
          ->check(workability::cli::number_at_least(0.0));
      sub.add_option("--error-sigma-per-day", o->sigma_per_day, "... its growth per day of lead time (default 0)")
          ->check(workability::cli::number_at_least(0.0));
      sub.add_option("--realisations", o->realisations, "Forecasts drawn per issue time with an error model (default 20, at most 1000)");
      sub.add_option("--seed", o->seed, "Random seed (default 1)");
      workability::cli::add_threads_option(sub, o->threads, "Threads");
      sub.add_option("--out", o->out, "Output folder")->required();
      return [o, &globals] {
        workability::cli::require_forecast_heading(o->heading);
        run_check(*o, globals.progress());
      };
    });

}  // namespace
