#include "report/sweep_report.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <vector>

#include "operations/operation.hpp"

namespace workability::report {

namespace {
std::optional<double> finite(double v) { return std::isfinite(v) ? std::optional<double>(v) : std::nullopt; }

std::string month_text(unsigned m) { return m == 0 ? std::string("all") : std::to_string(m); }

// Cells from users' files: a comma would split the cell.
std::string cell_text(std::string s) {
  std::replace(s.begin(), s.end(), ',', ';');
  std::replace(s.begin(), s.end(), '\n', ' ');
  return s;
}
}  // namespace

std::string format_sweep_results(const study::SweepResult& r, csv::Precision precision) {
  csv::Writer w({"site", "vessel", "heading_policy", "heading_deg", "start_month", "method", "mean_h", "p10_h", "p50_h", "p90_h",
                 "unresolved_tail", "job_limit_hs_m", "limit_criterion"},
                precision);
  for (const auto& row : r.rows) {
    w.cell(r.site_names[row.site]).cell(cell_text(r.vessel_names[row.vessel])).cell(operability::to_string(row.policy));
    w.cell(finite(row.heading_deg)).cell(month_text(row.start_month));
    w.cell(jobs::to_string(row.method)).cell(row.mean_h).cell(finite(row.p10_h)).cell(finite(row.p50_h)).cell(finite(row.p90_h));
    w.cell(row.unresolved_tail).cell(finite(row.job_limit_hs_m)).cell(cell_text(row.limit_criterion));
    w.end_row();
  }
  return w.text();
}

std::string format_sweep_sites(const study::SweepResult& r, csv::Precision precision) {
  csv::Writer w({"site", "vessel", "method", "heading_policy", "best_heading_deg", "mean_h", "p50_h", "p90_h", "worst_month",
                 "worst_month_p90_h"},
                precision);
  // A vessel with the best-heading policy is summed up by its policy rows (what it does); any
  // other by its fixed heading with the shortest mean.
  constexpr double policy_key = std::numeric_limits<double>::infinity();
  // Rows come grouped by site and vessel; within them by heading, month, method.
  struct Sum {
    double mean = 0, p50 = 0, p90 = 0, worst_p90 = -1;
    unsigned worst_month = 0;
    std::size_t months = 0;
  };
  std::size_t i = 0;
  while (i < r.rows.size()) {
    const std::size_t site = r.rows[i].site, vessel = r.rows[i].vessel;
    std::map<std::pair<jobs::JobMethod, double>, Sum> by;  // (method, heading)
    for (; i < r.rows.size() && r.rows[i].site == site && r.rows[i].vessel == vessel; ++i) {
      const auto& row = r.rows[i];
      Sum& s = by[{row.method, row.policy == operability::HeadingPolicy::best ? policy_key : row.heading_deg}];
      s.mean += row.mean_h;
      s.p50 += row.p50_h;
      s.p90 += row.p90_h;
      ++s.months;
      if (!(row.p90_h <= s.worst_p90)) {  // NaN (in the tail) counts as the worst
        s.worst_p90 = std::isnan(row.p90_h) ? std::numeric_limits<double>::infinity() : row.p90_h;
        s.worst_month = row.start_month;
      }
    }
    for (jobs::JobMethod m : {jobs::JobMethod::exact, jobs::JobMethod::monte_carlo, jobs::JobMethod::replay}) {
      const Sum* best = nullptr;
      double best_heading = 0.0;
      const auto policy = by.find({m, policy_key});
      if (policy != by.end()) {
        best = &policy->second;
        best_heading = policy_key;
      } else {
        for (const auto& [key, s] : by)
          if (key.first == m && (!best || s.mean < best->mean)) {
            best = &s;
            best_heading = key.second;
          }
      }
      if (!best) continue;
      const double n = static_cast<double>(best->months);
      const bool by_policy = best_heading == policy_key;
      w.cell(r.site_names[site]).cell(cell_text(r.vessel_names[vessel])).cell(jobs::to_string(m));
      w.cell(by_policy ? "best" : "fixed").cell(by_policy ? std::nullopt : std::optional<double>(best_heading));
      w.cell(best->mean / n).cell(finite(best->p50 / n)).cell(finite(best->p90 / n)).cell(month_text(best->worst_month));
      w.cell(finite(best->worst_p90));
      w.end_row();
    }
  }
  return w.text();
}

std::string format_sweep_errors(const study::SweepResult& r) {
  csv::Writer w({"site", "reason"});
  for (const auto& f : r.failures) {
    w.cell(r.site_names[f.site]).cell(cell_text(f.reason));
    w.end_row();
  }
  return w.text();
}

std::string format_sweep_operation_results(const study::SweepSpec& spec, const study::SweepResult& r, csv::Precision precision) {
  std::vector<std::string> header{"site", "vessel", "start_month", "method", "window_rule", "mean_h", "p10_h", "p50_h", "p90_h",
                                  "failed_pct", "unresolved_pct"};
  for (const auto& s : spec.study.operation->operation.steps)
    if (s.kind != operations::StepKind::wait) header.push_back(operations::column_name(s.name) + "_limit_hs_m");
  csv::Writer w(header, precision);
  for (const auto& row : r.operation_rows) {
    w.cell(r.site_names[row.site]).cell(cell_text(r.vessel_names[row.vessel])).cell(month_text(row.start_month));
    w.cell(operations::to_string(row.method)).cell(operations::to_string(row.rule));
    w.cell(finite(row.mean_h)).cell(finite(row.p10_h)).cell(finite(row.p50_h)).cell(finite(row.p90_h));
    w.cell(100.0 * row.failed);
    w.cell(row.method == operations::OperationMethod::monte_carlo ? std::nullopt : std::optional<double>(100.0 * row.unresolved));
    for (const double limit : row.step_limit_hs_m) w.cell(finite(limit));
    w.end_row();
  }
  return w.text();
}

void add_sweep_tables(const study::SweepSpec& spec, const study::SweepResult& r, OutputFolder& out, csv::Precision precision) {
  if (!spec.study.job_climate.empty()) {
    out.add("sweep_results.csv", format_sweep_results(r, precision));
    out.add("sweep_sites.csv", format_sweep_sites(r, precision));
  }
  if (spec.study.operation) out.add("sweep_operation_results.csv", format_sweep_operation_results(spec, r, precision));
  out.add("sweep_errors.csv", format_sweep_errors(r));
  for (const auto& n : r.notes) out.note(n);
}

}  // namespace workability::report
