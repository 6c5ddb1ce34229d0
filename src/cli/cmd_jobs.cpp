// workability jobs --climate DIR (--workable-states K | --limiting-hs H | --limits FILE
//     --heading-deg D) --job-hours H [...] --out OUT
// The distribution of a job's duration on a climate (docs/formats/jobs.md): on its chain, at
// the vessel's own limit between class edges, or per step of its series.
//   OUT/job_duration_summary.csv  one row per method (and start month)
//   OUT/job_duration_cdf.csv      duration_h, probability_not_exceeded (first row)
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "cli/command.hpp"
#include "climate/io/climate_reader.hpp"
#include "core/csv.hpp"
#include "core/error.hpp"
#include "core/output_folder.hpp"
#include "jobs/job_runs.hpp"
#include "jobs/job_weather.hpp"
#include "report/job_report.hpp"
#include "workability/job_limits.hpp"

namespace {

struct JobsOptions {
  std::string climate;
  std::size_t workable_states = 0;
  std::size_t resume_states = 0;  // 0: same as workable_states
  std::optional<double> limiting_hs, resume_limiting_hs;
  std::string limits;
  std::optional<double> heading_deg;
  std::string precision = "engineering";
  double job_hours = 0.0;
  std::string penalty = "none";
  std::string method = "exact";
  std::size_t realisations = 100'000;
  std::uint64_t seed = 1;
  int threads = 0;
  std::optional<std::size_t> start_state;  // none: the stationary climate
  std::string start_month;      // "": none; 1..12, jan..dec, a list or all
  std::string out;
};

workability::jobs::JobWeather weather_for(const JobsOptions& o, const workability::climate::Climate& c, bool replay,
                                          bool seasonal) {
  using namespace workability;
  const int ways = (o.workable_states > 0 ? 1 : 0) + (o.limiting_hs ? 1 : 0) + (o.limits.empty() ? 0 : 1);
  if (ways != 1)
    throw InputError("--workable-states", "", "give exactly one of --workable-states K, --limiting-hs H or --limits FILE");
  if (o.resume_states != 0 && o.workable_states == 0)
    throw InputError("--resume-states", "", "goes with --workable-states (with --limiting-hs use --resume-limiting-hs)");
  if (o.resume_limiting_hs && !o.limiting_hs) throw InputError("--resume-limiting-hs", "", "goes with --limiting-hs");
  if (o.heading_deg && o.limits.empty()) throw InputError("--heading-deg", "", "goes with --limits FILE");
  if (o.start_state && o.workable_states == 0)
    throw InputError("--start-state", "", "goes with --workable-states: at a limit the job's states are not the climate's");
  if (o.workable_states > 0) {
    const std::size_t n = c.require_chain().state_count();
    if (o.workable_states > n)
      throw InputError("--workable-states", "", fmt::format("unknown state {}: expected 1..{}", o.workable_states, n));
    const std::size_t resume = o.resume_states == 0 ? o.workable_states : o.resume_states;
    if (resume > o.workable_states)
      throw InputError("--resume-states", "", fmt::format("resume limit {} must not exceed the stop limit {} (work must "
                                                          "be within the stricter limit to resume)", resume, o.workable_states));
    return jobs::weather_on_states(c, o.workable_states, resume, replay);
  }
  if (o.limiting_hs) {
    const double h = *o.limiting_hs, h2 = o.resume_limiting_hs.value_or(h);
    if (!(h > 0.0) || !std::isfinite(h)) throw InputError("--limiting-hs", "", fmt::format("must be > 0 m, got {}", h));
    if (!(h2 > 0.0) || h2 > h)
      throw InputError("--resume-limiting-hs", "", fmt::format("must be > 0 m and not above the stop limit {} m, got {}", h, h2));
    if (replay && c.series_file.empty())
      throw InputError(c.folder + "/climate.toml", "field series",
                       "replay at a limiting Hs needs the climate's Hs series ([series], written by climate-from-series)");
    return jobs::weather_at_limits(c, h, h2, seasonal);
  }
  if (!o.heading_deg) throw InputError("--heading-deg", "", "--limits needs the heading of the table to use (--heading-deg D)");
  if (c.series_file.empty())
    throw InputError(c.folder + "/climate.toml", "field series",
                     "--limits (a limit per step at its Tz) needs a series climate ([series], written by climate-from-series); "
                     "on a chain climate use --limiting-hs");
  const operability::LimitTable table = operability::read_limit_table(o.limits);
  const std::size_t ih = operability::heading_index(table, *o.heading_deg, o.limits);
  const auto series = jobs::climate_series(c);
  bool any_tz = false;
  for (const auto& v : series.tz_s) any_tz = any_tz || v.has_value();
  if (!any_tz)
    throw InputError(c.series_file, "column tz_s", "the series has no Tz values: a Tz-dependent limit needs them");
  const auto limits = operability::step_limits(table, ih, series, o.limits);
  jobs::SeriesWeatherOptions so;
  so.monthly = seasonal;
  so.source = c.series_file;
  auto w = jobs::weather_from_series(series, limits.stop_hs_m, limits.resume_hs_m, so);
  w.description = fmt::format("{} with the limits of {} at heading {:g} deg, at each step's Tz; {}", c.name, o.limits,
                              *o.heading_deg, w.description);
  return w;
}

void run_jobs(const JobsOptions& o, const workability::Progress& progress) {
  const workability::csv::Precision precision = workability::csv::parse_precision(o.precision, "--precision");
  using namespace workability;
  const climate::Climate c = climate::read_climate(o.climate);
  jobs::JobRequest request;
  request.methods = jobs::parse_job_methods(o.method, "--method", "");
  request.start_months = jobs::parse_start_months(o.start_month, "--start-month", "");
  if (o.start_state && *o.start_state == 0)
    throw InputError("--start-state", "", "states are numbered from 1; leave the option out for the stationary start");
  request.start_state = o.start_state.value_or(0);
  request.simulation.realisations = o.realisations;
  request.simulation.seed = o.seed;
  request.simulation.threads = o.threads;
  request.threads = o.threads;
  bool replay = false;
  for (const auto m : request.methods) replay = replay || m == jobs::JobMethod::replay;
  if (!(o.job_hours > 0.0) || !std::isfinite(o.job_hours))
    throw InputError("--job-hours", "", fmt::format("must be > 0 hours, got {}", o.job_hours));
  const jobs::JobWeather weather = weather_for(o, c, replay, !request.start_months.empty());
  jobs::JobModel job;
  job.work_h = o.job_hours;
  const auto penalty = jobs::parse_penalty(o.penalty, "--penalty", "");
  job.penalty = penalty.kind;
  job.penalty_h = penalty.hours;
  job = jobs::job_on_weather(job, weather, job.penalty_h > 0 ? "--penalty" : "--job-hours");
  const auto runs = jobs::run_job(job, weather, request, progress, c.folder + "/climate.toml");

  OutputFolder out(o.out);
  for (const auto& note : c.notes) out.note(note);
  out.note("weather: " + weather.description);
  for (const auto& note : weather.notes) out.note(note);
  out.note(fmt::format("workable fraction at the stop limit: {:.4f}", weather.workable_fraction));
  out.note(request.start_state ? fmt::format("start: state {}", request.start_state)
                               : std::string("start: the stationary distribution of the chain (of the start month's matrix)"));
  report::write_job_runs(runs, out, "", precision);
  if (precision == csv::Precision::engineering)
    out.note("numbers rounded to engineering precision (durations 0.1 h, interruptions 0.01, probabilities 6 significant "
             "digits; docs/formats/study.md, \"Precision\"); --precision full keeps every digit");
  report::note_job_runs(runs, out);
  out.commit();
  progress.say(fmt::format("jobs: report written to {}/job_duration_summary.csv", o.out));
}

const bool registered = workability::cli::register_command(
    "jobs", "Job-duration distribution (exact, Monte Carlo, replay) on a climate, at chain states or a limiting Hs",
    [](CLI::App& sub, const workability::cli::GlobalOptions& globals) -> std::function<void()> {
      auto o = std::make_shared<JobsOptions>();
      sub.add_option("--climate", o->climate, "Climate folder (climates/<site>)")->required();
      sub.add_option("--workable-states", o->workable_states, "Stop limit K: work continues in states 1..K");
      sub.add_option("--resume-states", o->resume_states, "Resume limit K2 <= K: work restarts only in states 1..K2 (default K)");
      sub.add_option("--limiting-hs", o->limiting_hs, "Stop limit [m]: work continues while Hs < H (between class edges too)");
      sub.add_option("--resume-limiting-hs", o->resume_limiting_hs, "Resume limit [m] <= H: work restarts only while Hs < H2 (default H)");
      sub.add_option("--limits", o->limits, "A limiting_hs.csv (from limits or a study): the limit at each step's Tz (series climates)");
      sub.add_option("--heading-deg", o->heading_deg, "The heading of the --limits table to use [deg]");
      sub.add_option("--job-hours", o->job_hours, "Net working time of the job [h]")->required();
      sub.add_option("--penalty", o->penalty, "none, lost-work:P or restart-delay:P (P hours per interruption)");
      sub.add_option("--method", o->method, "exact, monte-carlo, both, replay (the climate's historical series) or exact+replay")->check(CLI::IsMember({"exact", "monte-carlo", "both", "replay", "exact+replay"}));
      sub.add_option("--realisations", o->realisations, "Monte Carlo realisations (1 .. 100000000)")->check(CLI::Range(std::size_t{1}, std::size_t{100'000'000}));
      sub.add_option("--seed", o->seed, "Monte Carlo seed: realisation k uses stream (seed, k)");
      workability::cli::add_threads_option(sub, o->threads, "Threads (results do not depend on it)");
      sub.add_option("--start-state", o->start_state, "Start in this state (1-based) instead of the stationary climate (with --workable-states)");
      sub.add_option("--start-month", o->start_month, "Start on the 1st of this month (1..12, jan..dec), a list, or 'all' (one row per month); needs monthly chains");
      sub.add_option("--out", o->out, "Output folder")->required();
      sub.add_option("--precision", o->precision, "engineering (default: numbers rounded per column) or full (every digit)");
      return [o, &globals] { run_jobs(*o, globals.progress()); };
    });

}  // namespace
