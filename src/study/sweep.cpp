#include "study/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <mutex>
#include <numbers>
#include <set>
#include <stdexcept>

#include <unistd.h>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/output_folder.hpp"
#include "core/parallel.hpp"
#include "core/toml_file.hpp"
#include "climate/io/climate_reader.hpp"
#include "climate/io/series_reader.hpp"
#include "operations/step_limits.hpp"
#include "study/job_durations.hpp"
#include "study/run_study.hpp"
#include "study/vessel_responses.hpp"
#include "workability/io/criteria_reader.hpp"

namespace workability::study {

namespace {

// A site's name is a cell of every table and may name a folder of per-site files: the rule of
// checked_file_name (core/output_folder.hpp), said for a site.
void check_site_name(const std::string& name, const std::string& file, const std::string& where) {
  try {
    (void)checked_file_name(name, file, where);
  } catch (const InputError&) {
    throw InputError(file, where, fmt::format("'{}': a site's name uses 1 to 64 letters, digits, '.', '_' or '-', not starting "
                                              "with '.'", name));
  }
}

// [series_climate]: the options of climate-from-series that shape a climate (docs/sweep.md).
climate::series::SeriesClimateOptions read_series_climate(const TomlTable& t) {
  using namespace climate::series;
  t.check_keys({"classes", "time_step_h", "resample", "chain", "monthly", "min_row_transitions", "min_row_exits"});
  SeriesClimateOptions o;
  o.class_limits_m = t.numbers("classes");
  check_class_limits(o.class_limits_m, t.file(), t.field("classes"));
  if (const auto dt = t.optional_number("time_step_h")) o.time_step_s = time_step_seconds(*dt, t.file(), t.field("time_step_h"));
  if (const auto r = t.optional_string("resample")) o.resample = parse_resample_rule(*r, t.file(), t.field("resample"));
  if (const auto c = t.optional_string("chain")) o.chain = parse_chain_estimator(*c, t.file(), t.field("chain"));
  o.monthly = t.optional_boolean("monthly").value_or(false);
  o.estimate.min_row_transitions = t.optional_number("min_row_transitions").value_or(o.estimate.min_row_transitions);
  o.estimate.min_row_exits = t.optional_number("min_row_exits").value_or(o.estimate.min_row_exits);
  if (!(o.estimate.min_row_transitions >= 0.0) || !(o.estimate.min_row_exits >= 0.0))
    throw InputError(t.file(), "series_climate", "min_row_transitions and min_row_exits must be >= 0");
  return o;
}

double quantile_or_nan(const jobs::DurationDistribution& d, double p) {
  try {
    return jobs::quantile_h(d, p);
  } catch (const std::domain_error&) {
    return std::numeric_limits<double>::quiet_NaN();  // in the unresolved tail: reported empty
  }
}

}  // namespace

SweepSpec read_sweep(const std::string& path) {
  const TomlTable t = TomlTable::read_file(path);
  t.check_keys({"name", "description", "study", "sites_folder", "site", "series_climate"});
  SweepSpec s;
  s.file = path;
  s.name = t.optional_string("name").value_or(std::filesystem::path(path).stem().string());
  s.study = read_study(t.resolve(t.string("study")));
  if (s.study.job_climate.empty() && !s.study.operation)
    throw InputError(path, t.field("study"),
                     "the study has neither [job] nor [operation]: a sweep runs the study's job or operation at every site");
  for (std::size_t v = 0; v < s.study.vessels.size(); ++v)
    if (!s.study.vessels[v].berth.empty())
      throw InputError(path, t.field("study"),
                       fmt::format("vessel '{}' lies at a berth: a berth's grid belongs to its site, not to a sweep of sites",
                                   s.study.vessels[v].name));
  std::set<std::string> names;
  const auto add = [&](std::string name, std::string climate, std::string series, std::string where) {
    if (s.sites.size() >= max_sweep_sites)
      throw InputError(path, where, fmt::format("more than {} sites; split the sweep", max_sweep_sites));
    check_site_name(name, path, where + ".name");
    if (!names.insert(name).second) throw InputError(path, where + ".name", "site '" + name + "' is named twice");
    s.sites.push_back({std::move(name), std::move(climate), std::move(series), std::move(where)});
  };
  if (auto folder = t.optional_string("sites_folder")) {
    // Every sub-folder holding a climate.toml, in name order (so the rows do not depend on the
    // file system's listing order).
    const std::string root = t.resolve(*folder);
    std::error_code ec;
    if (!std::filesystem::is_directory(root, ec)) throw InputError(path, t.field("sites_folder"), root + " is not a folder");
    std::vector<std::string> found;
    for (const auto& e : std::filesystem::directory_iterator(root, ec))
      if (e.is_directory(ec) && std::filesystem::exists(e.path() / "climate.toml", ec)) found.push_back(e.path().filename().string());
    if (ec) throw InputError(path, t.field("sites_folder"), "cannot list " + root + ": " + ec.message());
    std::sort(found.begin(), found.end());
    for (const auto& f : found) add(f, (std::filesystem::path(root) / f).string(), "", t.field("sites_folder") + " " + f);
  }
  const auto sites = t.tables("site");
  for (std::size_t i = 0; i < sites.size(); ++i) {
    const TomlTable& site = sites[i];
    site.check_keys({"name", "climate", "series"});
    const std::string where = fmt::format("site[{}]", i);
    const auto climate = site.optional_string("climate"), series = site.optional_string("series");
    if (climate.has_value() == series.has_value())
      throw InputError(path, where, "give a site either a climate (a climate folder) or a series (a series manifest), not both or neither");
    add(site.string("name"), climate ? site.resolve(*climate) : std::string(), series ? site.resolve(*series) : std::string(), where);
  }
  if (s.sites.empty()) throw InputError(path, "site", "no sites: give [[site]] entries or sites_folder");
  const bool any_series = std::any_of(s.sites.begin(), s.sites.end(), [](const SweepSite& x) { return !x.series.empty(); });
  if (const auto table = t.optional_table("series_climate")) {
    if (!any_series) throw InputError(path, "series_climate", "no site is a series: remove [series_climate]");
    s.series_climate = read_series_climate(*table);
  } else if (any_series) {
    throw InputError(path, "series_climate", "series sites need [series_climate] (at least its classes) to become climates");
  }
  return s;
}

ScratchFolder::~ScratchFolder() {
  if (path_.empty()) return;
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);  // nothing to report from a destructor; the folder is the system's temporary one
}

const std::string& ScratchFolder::create() {
  static std::atomic<std::uint64_t> counter{0};
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path root = fs::temp_directory_path(ec);
  if (ec) throw std::runtime_error("no temporary folder for a series site's climate: " + ec.message());
  for (int attempt = 0; attempt < 100; ++attempt) {
    const fs::path p = root / fmt::format("workability-sweep-{}-{}", ::getpid(), counter++);
    if (fs::create_directory(p, ec)) {
      path_ = p.string();
      return path_;
    }
  }
  throw std::runtime_error(fmt::format("cannot create a folder under {} for a series site's climate", root.string()));
}

JobClimate site_job_climate(const SweepSpec& spec, const SweepSite& site, ScratchFolder& scratch) {
  if (site.series.empty()) return read_job_climate(site.climate, spec.file, site.where + ".climate");
  using namespace climate::series;
  // As climate-from-series --input SITE.toml does it (docs/formats/time_series.md), with the
  // options of [series_climate]: the manifest names the file, its format and its columns.
  const SeriesManifest manifest = read_series_manifest(site.series);
  SeriesReadOptions read;
  read.columns = manifest.columns;
  read.step_s = manifest.step_s;
  // The job's limit lies on each step's Tz (docs/method.md, "Job limits on series climates"); a
  // Tp column is not taken for it, since Tz/Tp depends on the spectrum's shape.
  if (read.columns.tz.empty())
    throw InputError(site.series, "tz_column", "the series names no Tz column: the vessel's job limit is placed at each step's Tz");
  const TimeSeries series = manifest.format == SeriesFormat::ndbc ? read_ndbc(manifest.file, read) : read_csv_series(manifest.file, read);
  SeriesClimateOptions options = *spec.series_climate;
  options.name = site.name;
  options.scatter_period = PeriodKind::tz;  // the Tz column is there (checked above)
  options.provenance = fmt::format("read as {} with Hs '{}', Tz '{}', Tp '{}'", to_string(manifest.format), read.columns.hs,
                                   read.columns.tz, read.columns.tp.empty() ? "-" : read.columns.tp);
  options.source_note = fmt::format("site {} of sweep {}, from the series manifest {}", site.name, spec.file, site.series);
  const SeriesClimateEstimate estimate = estimate_series_climate(series, options);
  if (estimate.class_period_s.empty())
    throw InputError(site.series, "tz_column", "the series has no Tz values: the vessel's job limit is placed at each step's Tz");
  const std::string& folder = scratch.create();
  OutputFolder out(folder);  // written as climate-from-series writes its folder
  for (const auto& [name, text] : series_climate_files(estimate)) out.add(name, text);
  for (const auto& note : estimate.notes) out.note(note);
  out.commit();
  return read_job_climate(folder, spec.file, site.where + ".series");
}

SweepVessels sweep_vessels(const SweepSpec& spec, const Progress& progress) {
  const StudySpec& study = spec.study;
  SweepVessels v;
  const operability::CriteriaSet base = operability::read_criteria(study.criteria_file);
  const bool spread = study.limits.spreading.kind != waves::SpreadingKind::long_crested;
  for (const auto& vs : study.vessels) {
    progress.say(fmt::format("sweep: {}: responses ...", vs.name));
    v.responses.push_back(vessel_responses(vs, study.heading_rad, spread));
    v.sets.push_back(base);
    operability::resolve_points(v.sets.back(), v.responses.back().points);
    if (vs.heading_policy == operability::HeadingPolicy::best && !study.job_climate.empty())
      v.notes.push_back(fmt::format("{}: heading policy best: its rows with heading_policy best work each sea state at whichever "
                                    "of the study's headings meets the criteria (docs/method.md section 9); its fixed-heading rows "
                                    "are given too", vs.name));
    else if (vs.heading_policy == operability::HeadingPolicy::geographic)
      v.notes.push_back(fmt::format("{}: its heading policy (geographic) is not applied: a sweep has no vessel heading per site; "
                                    "every relative heading is reported", vs.name));
  }
  if (!study.job_climate.empty())
    v.notes.push_back(fmt::format("the study's own job climate ({}) is replaced by each site's", study.job_climate));
  if (study.operation)
    v.notes.push_back(fmt::format("the study's operation '{}' runs at every site on the site's climate, which replaces its own ({})",
                                  study.operation->operation.name, study.operation->climate));
  if (spec.series_climate) {
    const auto& o = *spec.series_climate;
    const auto n = std::count_if(spec.sites.begin(), spec.sites.end(), [](const SweepSite& x) { return !x.series.empty(); });
    v.notes.push_back(fmt::format(
        "{} sites are series, each made a climate as climate-from-series makes it ([series_climate]: Hs classes {} m, {}, {} chain{}); "
        "class periods are the series' mean Tz per class, and each job's chain at its limits is counted from the series",
        n, fmt::join(o.class_limits_m, ","), o.time_step_s > 0 ? fmt::format("{:g} h steps", static_cast<double>(o.time_step_s) / 3600.0) : "the series' own step",
        climate::series::to_string(o.chain), o.monthly ? ", monthly chains" : ""));
  }
  return v;
}

std::vector<SiteOutcome> sweep_sites(const SweepSpec& spec, const SweepVessels& vessels, const std::vector<std::size_t>& sites,
                                     int threads, std::size_t of, const Progress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const StudySpec& study = spec.study;
  std::vector<SiteOutcome> out(sites.size());
  std::atomic<std::size_t> done{0};
  std::mutex say;
  parallel_for(sites.size(), threads, [&](std::size_t k) {
    throw_if_interrupted();
    const std::size_t i = sites[k];
    SiteOutcome& o = out[k];
    try {
      ScratchFolder scratch;  // a series site's climate, until the site is done
      const JobClimate climate = site_job_climate(spec, spec.sites[i], scratch);
      const std::vector<double> periods = job_limit_periods(climate);
      // The operation's table limits depend on the site's states only: looked up once per site.
      std::optional<operations::Operation> operation;
      std::vector<std::string> notes;  // a sweep's notes are the sweep's; per-site notes are not kept
      if (study.operation) {
        operation = study.operation->operation;
        (void)operations::resolve_table_limits(*operation, climate.climate.states, study.operation->file);
      }
      for (std::size_t v = 0; v < study.vessels.size(); ++v) {
        const VesselResponses& r = vessels.responses[v];
        std::optional<operability::LimitTable> table;
        if (!study.job_climate.empty() || (operation && operations::needs_vessel_limits(*operation)))
          table = operability::limiting_hs(r.raos, vessels.sets[v], study.heading_rad, periods, study.limits, r.models, r.sea_state_raos);
        if (!study.job_climate.empty()) {
          const auto add_rows = [&](const std::vector<HeadingJob>& jobs, operability::HeadingPolicy policy) {
            for (const HeadingJob& h : jobs)
              for (const jobs::JobRun& run : h.runs)
                o.rows.push_back({i, v, policy,
                                  policy == operability::HeadingPolicy::best ? std::numeric_limits<double>::quiet_NaN()
                                                                             : h.heading_rad * 180.0 / std::numbers::pi,
                                  run.start_month, run.method, run.mean_h, quantile_or_nan(run.distribution, 0.1),
                                  quantile_or_nan(run.distribution, 0.5), quantile_or_nan(run.distribution, 0.9),
                                  run.unresolved_tail, h.unlimited ? std::numeric_limits<double>::quiet_NaN() : h.limit.stop_hs_m,
                                  h.unlimited ? std::string() : h.limit_criterion});
          };
          add_rows(job_durations(study.job, climate, *table, spec.file, std::nullopt, 1), operability::HeadingPolicy::fixed);
          // As the study runs its job for this policy (run_study.cpp): the upper envelope of the headings' limits.
          if (study.vessels[v].heading_policy == operability::HeadingPolicy::best)
            add_rows(job_durations(study.job, climate, operability::best_heading_limits(*table).table, spec.file, std::nullopt, 1),
                     operability::HeadingPolicy::best);
        }
        if (operation) {
          const OperationResult op =
              vessel_operation(*study.operation, *operation, climate, study.vessels[v].name, table, spec.file, Progress{true}, notes);
          for (const operations::OperationRun& run : op.runs) {
            const jobs::DurationDistribution completed = operations::conditional(run.distribution);
            const double mass = operations::completed_probability(run.distribution);
            const double nan = std::numeric_limits<double>::quiet_NaN();
            o.operation_rows.push_back({i, v, run.start_month, run.method, run.rule, mass > 0.0 ? run.mean_h : nan,
                                        mass > 0.0 ? quantile_or_nan(completed, 0.1) : nan,
                                        mass > 0.0 ? quantile_or_nan(completed, 0.5) : nan,
                                        mass > 0.0 ? quantile_or_nan(completed, 0.9) : nan, run.distribution.failed, run.unresolved,
                                        {}});
            for (const auto& step : op.operation.steps)
              if (step.kind != operations::StepKind::wait)
                o.operation_rows.back().step_limit_hs_m.push_back(std::isfinite(step.limit_hs_m) ? step.limit_hs_m : nan);
          }
        }
      }
    } catch (const InputError& e) {
      o.rows.clear();
      o.operation_rows.clear();
      o.failure = e.what();
    }
    const std::size_t count = ++done;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::lock_guard lock(say);
    progress.say(fmt::format("sweep: {} of {} sites ({}: {}), {:.1f} s, about {:.0f} s left", count, of, spec.sites[i].name,
                             o.failure.empty() ? "done" : "failed", elapsed,
                             elapsed / static_cast<double>(count) * static_cast<double>(sites.size() - count)));
  });
  return out;
}

SweepResult assemble_sweep(const SweepSpec& spec, const SweepVessels& vessels, std::vector<SiteOutcome> outcomes) {
  const StudySpec& study = spec.study;
  SweepResult out;
  for (const auto& s : spec.sites) out.site_names.push_back(s.name);
  for (const auto& v : study.vessels) out.vessel_names.push_back(v.name);
  out.notes = vessels.notes;
  const std::size_t n = outcomes.size();
  // Vessels whose rows agree everywhere: the same criterion governs their limits at every site
  // (e.g. a roll tank that does not touch the moonpool that limits the job). A site's rows are
  // by vessel, each vessel's block in the same order of heading, month and method.
  const std::size_t nv = study.vessels.size();
  for (std::size_t a = 0; a < nv; ++a)
    for (std::size_t b = a + 1; b < nv; ++b) {
      bool same = true, any = false;
      std::set<std::string> governing;
      for (std::size_t i = 0; i < n && same; ++i) {
        // Each vessel's fixed-heading rows, in the same order of heading, month and method.
        std::vector<const SweepRow*> ra, rb;
        for (const SweepRow& row : outcomes[i].rows)
          if (row.policy == operability::HeadingPolicy::fixed && (row.vessel == a || row.vessel == b))
            (row.vessel == a ? ra : rb).push_back(&row);
        same = ra.size() == rb.size();
        for (std::size_t j = 0; same && j < ra.size(); ++j) {
          same = ra[j]->mean_h == rb[j]->mean_h && ra[j]->p90_h == rb[j]->p90_h && ra[j]->limit_criterion == rb[j]->limit_criterion;
          governing.insert(ra[j]->limit_criterion);
          any = true;
        }
      }
      if (same && any)
        out.notes.push_back(fmt::format("{} and {} give the same durations at every site: the same criterion governs both job "
                                        "limits ({}); what differs between them does not act on it",
                                        study.vessels[a].name, study.vessels[b].name, fmt::join(governing, ", ")));
    }
  for (std::size_t i = 0; i < n; ++i) {
    for (auto& r : outcomes[i].rows) out.rows.push_back(std::move(r));
    for (auto& r : outcomes[i].operation_rows) out.operation_rows.push_back(r);
    if (!outcomes[i].failure.empty()) out.failures.push_back({i, outcomes[i].failure});
  }
  if (!out.failures.empty())
    out.notes.push_back(fmt::format("{} of {} sites failed: see sweep_errors.csv; the others are complete", out.failures.size(), n));
  return out;
}

SweepResult run_sweep(const SweepSpec& spec, int threads, const Progress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const SweepVessels vessels = sweep_vessels(spec, progress);
  std::vector<std::size_t> all(spec.sites.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  SweepResult out = assemble_sweep(spec, vessels, sweep_sites(spec, vessels, all, threads, all.size(), progress));
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace workability::study
