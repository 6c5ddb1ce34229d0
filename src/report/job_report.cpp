#include "report/job_report.hpp"

#include <fmt/format.h>

#include "core/csv.hpp"
#include "core/error.hpp"

namespace workability::report {

JobSummaryRow summarise(const std::string& method, const jobs::DurationDistribution& d) {
  JobSummaryRow r;
  r.method = method;
  r.mean_h = jobs::mean_h(d);
  r.std_h = jobs::std_h(d);
  r.p10_h = jobs::quantile_h(d, 0.1);
  r.p50_h = jobs::quantile_h(d, 0.5);
  r.p90_h = jobs::quantile_h(d, 0.9);
  r.mean_interruptions = d.mean_interruptions;
  r.mean_waiting_h = d.mean_waiting_h;
  r.mean_penalty_h = d.mean_penalty_h;
  r.unresolved_tail = d.tail_mass;
  return r;
}

JobSummaryRow summarise(const jobs::JobRun& run) {
  JobSummaryRow r = summarise(jobs::to_string(run.method), run.distribution);
  r.mean_h = run.mean_h;
  r.std_h = run.std_h;
  r.standard_error_h = run.standard_error_h;
  r.realisations = run.realisations;
  r.unresolved_tail = run.unresolved_tail;
  return r;
}

void write_job_runs(const std::vector<jobs::JobRun>& runs, OutputFolder& out, const std::string& prefix,
                    csv::Precision precision) {
  if (runs.empty()) return;
  bool plain = true;
  for (const auto& r : runs) plain = plain && r.start_month == 0 && r.method != jobs::JobMethod::replay;
  const std::vector<std::string> columns{"method", "mean_h", "std_h", "p10_h", "p50_h", "p90_h", "mean_interruptions",
                                         "mean_waiting_h", "mean_penalty_h", "standard_error_h", "realisations",
                                         "unresolved_tail_probability"};
  std::vector<std::string> header = columns;
  if (!plain) header.insert(header.begin(), "start_month");
  csv::Writer w(header, precision);
  csv::Writer cdf({"start_month", "method", "duration_h", "probability_not_exceeded"}, precision);
  auto month = [](unsigned m) { return m == 0 ? std::string("all") : std::to_string(m); };
  for (const auto& run : runs) {
    const JobSummaryRow r = summarise(run);
    if (!plain) w.cell(month(run.start_month));
    w.cell(r.method).cell(r.mean_h).cell(r.std_h).cell(r.p10_h).cell(r.p50_h).cell(r.p90_h).cell(r.mean_interruptions)
        .cell(r.mean_waiting_h).cell(r.mean_penalty_h).cell(r.standard_error_h).cell(r.realisations).cell(r.unresolved_tail);
    w.end_row();
    for (const auto& [duration, probability] : cdf_points(run.distribution)) {
      cdf.cell(month(run.start_month)).cell(r.method).cell(duration).cell(probability);
      cdf.end_row();
    }
  }
  out.add(prefix + "job_duration_summary.csv", w.text());
  out.add(prefix + "job_duration_cdf.csv", cdf_csv(runs.front().distribution, precision));
  if (plain) {
    for (std::size_t i = 1; i < runs.size(); ++i)
      out.add(prefix + "job_duration_cdf_" + (runs[i].method == jobs::JobMethod::monte_carlo ? "monte_carlo" : "exact") + ".csv",
              cdf_csv(runs[i].distribution, precision));
  } else {
    out.add(prefix + "job_duration_cdf_by_start_month.csv", cdf.text());
  }
}

void note_job_runs(const std::vector<jobs::JobRun>& runs, OutputFolder& out) {
  bool replay = false, seasonal = false;
  for (const auto& r : runs) {
    replay = replay || r.method == jobs::JobMethod::replay;
    seasonal = seasonal || r.start_month != 0;
  }
  out.note("job_duration_summary.csv: mean_waiting_h is the mean time waiting for workable weather (including before "
           "the first start); mean_penalty_h the mean worked time lost to penalties; elapsed = work + waiting + penalty");
  if (replay)
    out.note("replay: realisations = starts whose job finished within the record; unresolved_tail_probability = the "
             "fraction of starts whose job did not finish before a gap or the end of the record (left out, so the "
             "replay mean is biased low by them); standard_error_h is 0: consecutive starts are not independent");
  if (seasonal)
    out.note("start_month m: the job starts at 00:00 on the 1st of month m; the chain switches matrices at month "
             "boundaries of a 365-day year; the start state is drawn from the stationary distribution of month m's matrix");
  if (replay || seasonal)
    out.note("job_duration_cdf.csv holds the first row's CDF; job_duration_cdf_by_start_month.csv every row's");
}

void JobReport::add_exact(const jobs::DurationDistribution& d) {
  rows_.push_back(summarise("exact", d));
  cdfs_.emplace_back("exact", d);
}

void JobReport::add_monte_carlo(const jobs::SimulationResult& r) {
  auto row = summarise("monte-carlo", r.distribution);
  row.mean_h = r.mean_h;  // from the integer sums, identical to the pmf's
  row.std_h = r.std_h;    // sample standard deviation, N / (N - 1)
  row.standard_error_h = r.standard_error_h;
  row.realisations = r.realisations;
  rows_.push_back(row);
  cdfs_.emplace_back("monte-carlo", r.distribution);
}

std::vector<std::pair<double, double>> cdf_points(const jobs::DurationDistribution& d) {
  std::vector<std::pair<double, double>> points;
  double cumulative = 0.0;
  for (std::size_t k = 0; k < d.pmf.size(); ++k) {
    cumulative += d.pmf[k];
    if (d.pmf[k] == 0.0 && cumulative == 0.0) continue;  // durations that cannot occur
    points.emplace_back(jobs::duration_at(d, k + 1), std::min(cumulative, 1.0));
    if (cumulative >= 1.0 - 1e-9) break;
  }
  return points;
}

std::string cdf_csv(const jobs::DurationDistribution& d, csv::Precision precision) {
  csv::Writer w({"duration_h", "probability_not_exceeded"}, precision);
  for (const auto& [duration, probability] : cdf_points(d)) {
    w.cell(duration).cell(probability);
    w.end_row();
  }
  return w.text();
}

void JobReport::write_into(OutputFolder& out, const std::string& prefix) const {
  csv::Writer w({"method", "mean_h", "std_h", "p10_h", "p50_h", "p90_h", "mean_interruptions", "mean_waiting_h",
                 "mean_penalty_h", "standard_error_h", "realisations", "unresolved_tail_probability"});
  for (const auto& r : rows_) {
    w.cell(r.method).cell(r.mean_h).cell(r.std_h).cell(r.p10_h).cell(r.p50_h).cell(r.p90_h).cell(r.mean_interruptions)
        .cell(r.mean_waiting_h).cell(r.mean_penalty_h).cell(r.standard_error_h).cell(r.realisations).cell(r.unresolved_tail);
    w.end_row();
  }
  out.add(prefix + "job_duration_summary.csv", w.text());
  for (std::size_t i = 0; i < cdfs_.size(); ++i)
    out.add(prefix + (i == 0 ? std::string("job_duration_cdf.csv") : "job_duration_cdf_" + std::string(cdfs_[i].first == "monte-carlo" ? "monte_carlo" : cdfs_[i].first) + ".csv"),
            cdf_csv(cdfs_[i].second));
  if (!prefix.empty()) return;  // the study says it once
  out.note("job_duration_summary.csv: mean_waiting_h is the mean time waiting for workable weather (including before "
           "the first start); mean_penalty_h the mean worked time lost to penalties; elapsed = work + waiting + penalty");
}

}  // namespace workability::report
