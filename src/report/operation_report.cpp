#include "report/operation_report.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "jobs/job_duration.hpp"
#include "report/job_report.hpp"

namespace workability::report {

std::string step_column(const std::string& name) { return operations::column_name(name) + "_mean_h"; }

std::optional<double> completed_quantile_h(const operations::OperationRun& run, double p) {
  try {
    return jobs::quantile_h(operations::conditional(run.distribution), p);
  } catch (const std::domain_error&) {
    return std::nullopt;  // beyond the exact horizon: the unresolved share says why
  }
}

void write_duration_cells(csv::Writer& w, const operations::OperationRun& r) {
  // Nothing completed (every realisation failed, or beyond the horizon): no statistic, not 0.
  const bool any = operations::completed_probability(r.distribution) > 0.0;
  w.cell(any ? std::optional<double>(r.mean_h) : std::nullopt).cell(any ? std::optional<double>(r.std_h) : std::nullopt);
  for (double p : {0.1, 0.5, 0.9}) w.cell(completed_quantile_h(r, p));
  w.cell(r.distribution.mean_waiting_h).cell(r.distribution.mean_penalty_h).cell(r.distribution.mean_interruptions);
  w.cell(100.0 * r.distribution.failed);
}

void write_count_cells(csv::Writer& w, const operations::OperationRun& r) {
  if (r.method == operations::OperationMethod::exact) w.cell(std::string_view());
  else w.cell(static_cast<long long>(r.realisations));
  w.cell(r.method == operations::OperationMethod::monte_carlo ? std::nullopt : std::optional<double>(100.0 * r.unresolved));
}

void write_operation_runs(const std::vector<operations::OperationRun>& runs, const operations::OperationOnStates& op,
                          OutputFolder& out, const std::string& prefix, csv::Precision precision) {
  const bool months = std::any_of(runs.begin(), runs.end(), [](const auto& r) { return r.start_month != 0; });
  std::vector<std::string> header;
  if (months) header.push_back("start_month");
  for (const char* c : {"method", "window_rule", "mean_h", "std_h", "p10_h", "p50_h", "p90_h", "mean_waiting_h", "mean_penalty_h",
                        "mean_interruptions", "failed_pct"})
    header.emplace_back(c);
  for (const auto& s : op.steps) header.push_back(step_column(s.name));
  for (const char* c : {"standard_error_h", "realisations", "unresolved_pct"}) header.emplace_back(c);
  csv::Writer w(header, precision);
  csv::Writer cdf({"start_month", "method", "duration_h", "probability_not_exceeded"}, precision);
  for (const auto& r : runs) {
    if (months) w.cell(static_cast<long long>(r.start_month));
    w.cell(operations::to_string(r.method)).cell(operations::to_string(r.rule));
    write_duration_cells(w, r);
    for (double x : r.distribution.mean_step_h) w.cell(x);
    w.cell(r.method == operations::OperationMethod::monte_carlo ? std::optional<double>(r.standard_error_h) : std::nullopt);
    write_count_cells(w, r);
    w.end_row();
    for (const auto& [duration, probability] : cdf_points(operations::conditional(r.distribution))) {
      cdf.cell(static_cast<long long>(r.start_month)).cell(operations::to_string(r.method)).cell(duration).cell(probability);
      cdf.end_row();
    }
  }
  out.add(prefix + "operation_summary.csv", w.text());
  out.add(prefix + "operation_cdf.csv", cdf.text());
  for (const auto& r : runs) {
    if (r.method == operations::OperationMethod::replay && r.censored > 0)
      out.note(fmt::format("replay{}: {} of {} starts did not end within their segment of the history and are left out "
                           "(they are the last starts before a gap or the end of the record, and bias the replay's mean low)",
                           r.start_month ? fmt::format(" (start month {})", r.start_month) : std::string(), r.censored,
                           r.censored + r.realisations));
    if (r.method == operations::OperationMethod::exact && r.unresolved > 1e-6)
      out.note(fmt::format("exact{}: probability {:.3g} of operations not finished within the horizon (a quantile beyond it is "
                           "left empty)", r.start_month ? fmt::format(" (start month {})", r.start_month) : std::string(),
                           r.unresolved));
  }
}

}  // namespace workability::report
