// workability climate-from-series --input FILE [--format ndbc|csv] [column options] --classes ...
//     [--dt 2h] [--resample block-mean|block-start] [--chain full|rothkopf] [--monthly] [--no-series] --out DIR
// A climate folder from a metocean time series (docs/formats/time_series.md): the
// folder is accepted by `workability climate` and `workability jobs` (also --start-month and
// --method replay when written with --monthly).
#include <filesystem>
#include <optional>

#include <fmt/format.h>

#include "cli/command.hpp"
#include "climate/io/climate_reader.hpp"
#include "climate/io/series_climate.hpp"
#include "climate/io/series_reader.hpp"
#include "core/csv.hpp"
#include "core/error.hpp"
#include "core/output_folder.hpp"

namespace {

struct FromSeriesOptions {
  std::string input;
  std::string format;  // "": by extension (.dat, .txt: ndbc; otherwise csv)
  std::string time_column, hs_column, tz_column, tp_column, direction_column, wind_column;
  std::string dt;      // "": the series' own step
  std::string resample = "block-mean";
  std::string classes;
  std::string chain = "full";
  bool monthly = false;
  bool no_series = false;
  std::string source_note;
  double min_row_transitions = 30.0;
  double min_row_exits = 5.0;
  std::string thresholds;
  std::string scatter_period;  // "": tz when a Tz column is read, else tp
  std::string scatter_hs_classes, scatter_period_classes;
  std::string name;
  std::string out;
};

// "2h", "2 h", "2", "120min" -> seconds.
std::int64_t parse_time_step(const std::string& text) {
  std::string number = text;
  double scale = 3600.0;
  if (number.size() > 3 && number.substr(number.size() - 3) == "min") {
    scale = 60.0;
    number.resize(number.size() - 3);
  } else if (!number.empty() && number.back() == 'h') {
    number.pop_back();
  }
  const auto v = workability::csv::to_number(number);
  if (!v) throw workability::InputError("--dt", "", "expected a time step such as 2h, 3h or 30min, got '" + text + "'");
  return workability::climate::series::time_step_seconds(*v * scale / 3600.0, "--dt", "");
}

void run(const FromSeriesOptions& o, const workability::Progress& progress) {
  using namespace workability;
  using namespace workability::climate::series;
  namespace fs = std::filesystem;
  if (!fs::exists(o.input)) throw InputError(o.input, "", "input file not found");
  const std::string extension = fs::path(o.input).extension().string();
  // A .toml input is a series manifest naming the data file, its format and columns; the
  // command line's options override it.
  std::optional<SeriesManifest> manifest;
  if (extension == ".toml") manifest = read_series_manifest(o.input);
  const std::string input = manifest ? manifest->file : o.input;
  if (!fs::exists(input)) throw InputError(input, "", "input file not found");
  const std::string data_extension = fs::path(input).extension().string();
  const SeriesFormat format =
      !o.format.empty() ? parse_series_format(o.format, "--format", "")
      : manifest        ? manifest->format
                        : (data_extension == ".dat" || data_extension == ".txt" ? SeriesFormat::ndbc : SeriesFormat::csv);
  SeriesReadOptions read;
  if (manifest && format == manifest->format) {
    read.columns = manifest->columns;
    read.step_s = manifest->step_s;
  } else if (format == SeriesFormat::ndbc) {
    read.columns = ndbc_columns();
  }
  auto set = [](std::string& field, const std::string& given) {
    if (!given.empty()) field = given == "none" ? std::string() : given;
  };
  set(read.columns.time, o.time_column);
  set(read.columns.hs, o.hs_column);
  set(read.columns.tz, o.tz_column);
  set(read.columns.tp, o.tp_column);
  set(read.columns.direction, o.direction_column);
  set(read.columns.wind_speed, o.wind_column);
  if (read.columns.hs.empty()) throw InputError("--hs-column", "", "name the Hs column of the file (e.g. --hs-column hs)");

  SeriesClimateOptions options;
  options.class_limits_m = parse_class_limits(o.classes, "--classes", "");
  options.time_step_s = o.dt.empty() ? 0 : parse_time_step(o.dt);
  options.resample = parse_resample_rule(o.resample, "--resample", "");
  options.chain = parse_chain_estimator(o.chain, "--chain", "");
  options.monthly = o.monthly;
  options.write_series = !o.no_series;
  options.source_note = o.source_note;
  options.estimate.min_row_transitions = o.min_row_transitions;
  options.estimate.min_row_exits = o.min_row_exits;
  using csv::Order;
  if (!o.thresholds.empty())
    options.thresholds_m = csv::parse_number_list(o.thresholds, "--thresholds", Order::strictly_ascending, "wave heights in m");
  for (double h : options.thresholds_m)
    if (!(h > 0.0)) throw InputError("--thresholds", "", fmt::format("expected wave heights > 0 m, got {:g}", h));
  if (o.scatter_period.empty()) options.scatter_period = read.columns.tz.empty() ? PeriodKind::tp : PeriodKind::tz;
  else if (o.scatter_period == "tz" || o.scatter_period == "tp")
    options.scatter_period = o.scatter_period == "tz" ? PeriodKind::tz : PeriodKind::tp;
  else throw InputError("--scatter-period", "", "expected tz or tp, got '" + o.scatter_period + "'");
  if (!o.scatter_hs_classes.empty())
    options.scatter_hs_edges_m =
        csv::parse_number_list(o.scatter_hs_classes, "--scatter-hs-classes", Order::strictly_ascending, "wave heights in m");
  if (!o.scatter_period_classes.empty())
    options.scatter_period_edges_s =
        csv::parse_number_list(o.scatter_period_classes, "--scatter-period-classes", Order::strictly_ascending, "periods in s");
  if (options.scatter_hs_edges_m.size() == 1)
    throw InputError("--scatter-hs-classes", "", "expected at least two class edges");
  if (options.scatter_period_edges_s.size() == 1)
    throw InputError("--scatter-period-classes", "", "expected at least two class edges");
  options.name = o.name.empty() ? fs::path(input).stem().string() : o.name;
  options.provenance = fmt::format("read as {} with Hs '{}', Tz '{}', Tp '{}'", to_string(format), read.columns.hs,
                                   read.columns.tz.empty() ? "-" : read.columns.tz, read.columns.tp.empty() ? "-" : read.columns.tp);

  progress.say(fmt::format("climate-from-series: reading {} ({}) ...", input, to_string(format)));
  const TimeSeries series = format == SeriesFormat::ndbc ? read_ndbc(input, read) : read_csv_series(input, read);
  const SeriesClimateEstimate estimate = estimate_series_climate(series, options);

  OutputFolder out(o.out);
  for (const auto& [name, text] : series_climate_files(estimate)) out.add(name, text);
  for (const auto& note : estimate.notes) out.note(note);
  out.commit();
  // The folder must be one that every other command accepts: read it back.
  (void)climate::read_climate(o.out);
  progress.say(fmt::format("climate-from-series: {} states, {:g} h steps{}; climate written to {}", estimate.states.state_count,
                           estimate.chain.time_step_h, o.monthly ? ", monthly chains" : "", o.out));
}

const bool registered = workability::cli::register_command(
    "climate-from-series", "A climate folder (classes, chains, scatter, persistence) from a metocean time series",
    [](CLI::App& sub, const workability::cli::GlobalOptions& globals) -> std::function<void()> {
      auto o = std::make_shared<FromSeriesOptions>();
      sub.add_option("--input", o->input, "Time series file (NDBC standard meteorological, or CSV), or a series manifest (.toml)")->required();
      sub.add_option("--format", o->format, "ndbc or csv (default: ndbc for .dat/.txt, csv otherwise)");
      sub.add_option("--time-column", o->time_column, "CSV: the UTC time column (default time)");
      sub.add_option("--hs-column", o->hs_column, "The Hs column [m] (NDBC default WVHT)");
      sub.add_option("--tz-column", o->tz_column, "The Tz (mean period) column [s] (NDBC default APD; 'none' to skip)");
      sub.add_option("--tp-column", o->tp_column, "The Tp column [s] (NDBC default DPD; 'none' to skip)");
      sub.add_option("--direction-column", o->direction_column, "Mean wave direction [deg] (NDBC default MWD)");
      sub.add_option("--wind-column", o->wind_column, "Wind speed [m/s] (NDBC default WSPD)");
      sub.add_option("--dt", o->dt, "Climate time step, a whole multiple of the series' step (e.g. 2h; default: the series' step)");
      sub.add_option("--resample", o->resample, "block-mean (default) or block-start");
      sub.add_option("--classes", o->classes, "Hs class lower limits [m], first 0, e.g. 0,1,2,3,4,5,6")->required();
      sub.add_option("--chain", o->chain, "full (counted transition matrix, default) or rothkopf (tri-diagonal)");
      sub.add_flag("--monthly", o->monthly, "Also one chain per calendar month (for jobs --start-month)");
      sub.add_option("--min-row-transitions", o->min_row_transitions, "Monthly rows counted from fewer transitions take the all-months row (default 30)")->check(workability::cli::number_at_least(0.0));
      sub.add_option("--min-row-exits", o->min_row_exits, "... or from fewer exits from the state (default 5)")->check(workability::cli::number_at_least(0.0));
      sub.add_option("--thresholds", o->thresholds, "Hs thresholds [m] for persistence tables (default: the class limits)");
      sub.add_option("--scatter-period", o->scatter_period, "tz or tp: the scatter diagram's period");
      sub.add_option("--scatter-hs-classes", o->scatter_hs_classes, "Scatter Hs class edges [m] (default 0, 0.5, 1, ...)");
      sub.add_option("--scatter-period-classes", o->scatter_period_classes, "Scatter period class edges [s] (default 0, 1, 2, ...)");
      sub.add_flag("--no-series", o->no_series, "Write the derived tables only: no series.csv or state_series.csv (a folder to ship; "
                   "replay and per-step limits then need the full folder)");
      sub.add_option("--source-note", o->source_note, "Text put first in climate.toml's source (attribution, site, period, command)");
      sub.add_option("--name", o->name, "Climate name (default: the input file's name)");
      sub.add_option("--out", o->out, "Output climate folder")->required();
      return [o, &globals] { run(*o, globals.progress()); };
    });

}  // namespace
