// A sweep (docs/sweep.md): one study's vessels, criteria, headings and job run over many sites
// (a pipeline route, a wind-farm area), one climate per site. The vessels' responses are
// computed once; per site, each vessel's limiting-Hs table on the site's periods and the job's
// duration per heading, start month and method, exactly as a study computes its job rows
// (study/job_durations.hpp). Sites run in parallel; a site whose files are bad is reported with
// its one-line reason and the rest of the sweep completes.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "climate/io/series_climate.hpp"

#include "core/progress.hpp"
#include "jobs/job_runs.hpp"
#include "operations/operation_runs.hpp"
#include "study/job_durations.hpp"
#include "study/study_spec.hpp"
#include "study/vessel_responses.hpp"
#include "workability/criteria.hpp"
#include "workability/heading_policy.hpp"

namespace workability::study {

/// The most sites a sweep may hold (docs/formats/limits.md): each site's rows stay in memory
/// until the end (about 100 bytes a row; 100,000 sites x 2 vessels x 8 headings x 12 months is
/// 0.2 GB).
inline constexpr std::size_t max_sweep_sites = 100'000;

struct SweepSite {
  std::string name;     ///< 1..64 characters of A-Z a-z 0-9 . _ - (it becomes a CSV cell)
  std::string climate;  ///< climate folder with a chain (docs/formats/climate.md), resolved; "" for a series site
  std::string series;   ///< series manifest (docs/formats/time_series.md, "Series manifest"), resolved; "" for a climate site
  std::string where;    ///< the sweep file's field it came from, for messages
};

struct SweepSpec {
  std::string name;
  std::string file;                ///< the sweep file
  StudySpec study;                 ///< vessels, criteria, headings, spectrum and [job]
  std::vector<SweepSite> sites;
  /// How series sites become climates ([series_climate], docs/sweep.md): the options of
  /// climate-from-series; given exactly when some site is a series.
  std::optional<climate::series::SeriesClimateOptions> series_climate;
};

/// A folder for one site's climate made from its series, removed with everything in it when
/// this goes out of scope (so a series site leaves nothing behind, whichever way it ends).
class ScratchFolder {
 public:
  ScratchFolder() = default;
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  ~ScratchFolder();
  /// Creates the folder under the system's temporary folder; its path.
  const std::string& create();
 private:
  std::string path_;
};

/// The job climate of one site: a climate site's folder read, or a series site's series
/// estimated as `workability climate-from-series` does it with the sweep's [series_climate]
/// (it must have a Tz column: the job's limit lies on each step's Tz) and written to `scratch`, which must
/// outlive the climate (its chain at the job's limits is counted from the series written there).
/// InputError naming the site's file and field.
[[nodiscard]] JobClimate site_job_climate(const SweepSpec& spec, const SweepSite& site, ScratchFolder& scratch);

/// Reads a sweep file (docs/sweep.md, "The sweep file"). InputError naming the file and field:
/// unknown keys, a study with neither [job] nor [operation], berthed vessels (their grids are per berth, not per
/// site), a site without a name or with neither or both of climate and series, names that are
/// not plain or not unique, series sites without [series_climate] (or the table without them),
/// bad class limits or time step, more than max_sweep_sites sites, none at all.
[[nodiscard]] SweepSpec read_sweep(const std::string& path);

/// One job run of one vessel at one heading and site.
struct SweepRow {
  std::size_t site = 0, vessel = 0;
  /// fixed: the job at heading_deg throughout; best: the vessel's heading policy `best`, each
  /// sea state worked at whichever of the study's headings meets the criteria (heading_deg NaN).
  operability::HeadingPolicy policy = operability::HeadingPolicy::fixed;
  double heading_deg = 0.0;
  unsigned start_month = 0;  ///< 0: the chain of all months
  jobs::JobMethod method = jobs::JobMethod::exact;
  double mean_h = 0.0, p10_h = 0.0, p50_h = 0.0, p90_h = 0.0;  ///< NaN where the tail holds the quantile
  double unresolved_tail = 0.0;
  double job_limit_hs_m = 0.0;   ///< the stop limit on the site's Tz(Hs) relation [m]; NaN when unlimited
  std::string limit_criterion;   ///< the criterion governing there ("" when unlimited)
};

/// One run of the study's [operation] for one vessel at one site (docs/sweep.md, "Operations").
struct SweepOperationRow {
  std::size_t site = 0, vessel = 0;
  unsigned start_month = 0;  ///< 0: the chain of all months
  operations::OperationMethod method = operations::OperationMethod::exact;
  operations::WindowRule rule = operations::WindowRule::current_state;
  /// Of the completed operations [h]; NaN where none completed or the quantile lies in the tail.
  double mean_h = 0.0, p10_h = 0.0, p50_h = 0.0, p90_h = 0.0;
  double failed = 0.0;      ///< P(a window step was cut off and the operation failed) [-]
  double unresolved = 0.0;  ///< exact: mass beyond the horizon; replay: share censored [-]
  /// Per weather-limited step (not `wait`), in order: the Hs limit it took at this site [m];
  /// NaN where no criterion limits it.
  std::vector<double> step_limit_hs_m;
};

struct SiteFailure {
  std::size_t site = 0;
  std::string reason;  ///< the InputError's one line
};

struct SweepResult {
  std::vector<std::string> site_names, vessel_names;
  std::vector<SweepRow> rows;            ///< by site, then vessel, heading (best-policy rows last), start month, method
  std::vector<SweepOperationRow> operation_rows;  ///< with [operation]: by site, then vessel, start month, method
  std::vector<SiteFailure> failures;     ///< by site
  std::vector<std::string> notes;
  double wall_s = 0.0;
};

/// The vessels once: their responses and criteria (what every site shares).
struct SweepVessels {
  std::vector<VesselResponses> responses;
  std::vector<operability::CriteriaSet> sets;
  std::vector<std::string> notes;
};
[[nodiscard]] SweepVessels sweep_vessels(const SweepSpec& spec, const Progress& progress);

/// What one site gave: its rows (by vessel, heading, start month, method) or why it failed.
struct SiteOutcome {
  std::vector<SweepRow> rows;
  std::vector<SweepOperationRow> operation_rows;
  std::string failure;  ///< the InputError's one line; empty when the site ran
};

/// The sites `sites` (indices into spec.sites) on `threads` threads, each site on one thread;
/// outcome k is sites[k]'s. Progress counts them against `of` sites in all.
[[nodiscard]] std::vector<SiteOutcome> sweep_sites(const SweepSpec& spec, const SweepVessels& vessels,
                                                   const std::vector<std::size_t>& sites, int threads, std::size_t of,
                                                   const Progress& progress);

/// The result from every site's outcome (outcomes[i] is site i's), with the notes on what the
/// sweep assumed and on vessels whose rows agree everywhere.
[[nodiscard]] SweepResult assemble_sweep(const SweepSpec& spec, const SweepVessels& vessels, std::vector<SiteOutcome> outcomes);

/// Runs the sweep on `threads` threads over the sites (0: all cores; the rows do not depend
/// on it): sweep_vessels, sweep_sites over every site, assemble_sweep. InputError for what concerns the whole sweep (a vessel or the criteria); a site's own
/// problems go to the failures. The notes name vessels whose rows are the same at every site
/// (the same criterion governs their job limits), so that equal rows are explained.
[[nodiscard]] SweepResult run_sweep(const SweepSpec& spec, int threads, const Progress& progress);

}  // namespace workability::study
