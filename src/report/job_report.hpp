// Job-duration tables (docs/formats/jobs.md, "Outputs"), shared by the jobs and study commands.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/csv.hpp"
#include "core/output_folder.hpp"
#include "jobs/job_duration.hpp"
#include "jobs/job_runs.hpp"

namespace workability::report {

/// One summary row per method, and the CDF tables.
struct JobSummaryRow {
  std::string method;
  double mean_h = 0, std_h = 0, p10_h = 0, p50_h = 0, p90_h = 0;
  double mean_interruptions = 0, mean_waiting_h = 0, mean_penalty_h = 0;
  double standard_error_h = 0, unresolved_tail = 0;
  std::size_t realisations = 0;
};

[[nodiscard]] JobSummaryRow summarise(const std::string& method, const jobs::DurationDistribution& d);
/// A run's row: the distribution's quantiles with the run's own mean, spread and counts.
[[nodiscard]] JobSummaryRow summarise(const jobs::JobRun& run);

/// The runs of one job (jobs/job_runs.hpp) under `prefix`. Without start months and replay:
/// the plain layout of JobReport. Otherwise job_duration_summary.csv with a leading
/// start_month column, one row per run, job_duration_cdf.csv with the first run's CDF and
/// job_duration_cdf_by_start_month.csv with every run's (docs/formats/jobs.md).
void write_job_runs(const std::vector<jobs::JobRun>& runs, OutputFolder& out, const std::string& prefix,
                    csv::Precision precision = csv::Precision::full);
/// The notes.txt lines that say what the job tables of these runs mean (once per output).
void note_job_runs(const std::vector<jobs::JobRun>& runs, OutputFolder& out);

class JobReport {
 public:
  void add_exact(const jobs::DurationDistribution& d);
  void add_monte_carlo(const jobs::SimulationResult& r);
  /// job_duration_summary.csv and job_duration_cdf.csv (+ _monte_carlo when both ran).
  void write(OutputFolder& out) const { write_into(out, ""); }
  /// The same files under a sub-folder prefix ("dsv-80/jobs_heading_90/").
  void write_into(OutputFolder& out, const std::string& prefix) const;
  [[nodiscard]] const std::vector<JobSummaryRow>& rows() const { return rows_; }

 private:
  std::vector<JobSummaryRow> rows_;
  std::vector<std::pair<std::string, jobs::DurationDistribution>> cdfs_;
};

/// The CDF's points (duration [h], probability not exceeded), from the first possible duration
/// up to P = 1 - 1e-9.
[[nodiscard]] std::vector<std::pair<double, double>> cdf_points(const jobs::DurationDistribution& d);
/// CSV text of a CDF: duration_h, probability_not_exceeded, up to P = 1 - 1e-9.
[[nodiscard]] std::string cdf_csv(const jobs::DurationDistribution& d, csv::Precision precision = csv::Precision::full);

}  // namespace workability::report
