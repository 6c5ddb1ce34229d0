#include "report/study_report.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/csv.hpp"
#include "core/degrees.hpp"
#include "report/job_report.hpp"

namespace workability::report {

std::string limiting_hs_csv(const operability::LimitTable& t) {
  csv::Writer w({"heading_deg", "tz_s", "criterion", "limiting_hs_m", "resume_limiting_hs_m", "status", "governing_criterion"});
  for (std::size_t ih = 0; ih < t.heading_rad.size(); ++ih)
    for (std::size_t ip = 0; ip < t.period_s.size(); ++ip) {
      for (std::size_t ic = 0; ic < t.criteria.size(); ++ic) {
        const auto k = t.index(ih, ip, ic);
        w.cell(to_degrees(t.heading_rad[ih])).cell(t.period_s[ip]).cell(t.criteria[ic]);
        if (t.status[k] == operability::CellStatus::not_evaluated)
          w.cell("").cell("").cell(std::string("not evaluated: ") + t.status_reason[ic]).cell("");
        else
          w.cell(t.stop_hs_m[k]).cell(t.resume_hs_m[k]).cell(operability::to_string(t.status[k])).cell("");
        w.end_row();
      }
      const std::size_t g = t.governing(ih, ip);
      w.cell(to_degrees(t.heading_rad[ih])).cell(t.period_s[ip]).cell("all");
      if (g == t.criteria.size()) {
        w.cell("").cell("").cell("not evaluated: no criterion evaluated").cell("");
      } else {
        w.cell(t.set_stop_hs_m(ih, ip)).cell(t.set_resume_hs_m(ih, ip))
            .cell(operability::to_string(t.status[t.index(ih, ip, g)])).cell(t.criteria[g]);
      }
      w.end_row();
    }
  return w.text();
}

std::string workability_csv(const operability::LimitTable& t, const std::vector<std::vector<double>>& workability) {
  csv::Writer w({"heading_deg", "criterion", "workability_pct", "status"});
  for (std::size_t ih = 0; ih < t.heading_rad.size(); ++ih)
    for (std::size_t ic = 0; ic <= t.criteria.size(); ++ic) {
      const bool set = ic == t.criteria.size();
      w.cell(to_degrees(t.heading_rad[ih])).cell(set ? std::string("all") : t.criteria[ic]);
      if (!set && !t.status_reason[ic].empty()) {
        w.cell("").cell("not evaluated: " + t.status_reason[ic]);
      } else {
        w.cell(100.0 * workability[ic][ih]);
        std::string status = "ok";
        if (set)
          for (std::size_t j = 0; j < t.criteria.size(); ++j)
            if (!t.status_reason[j].empty()) status = "ok without " + t.criteria[j] + " (not evaluated)";
        w.cell(status);
      }
      w.end_row();
    }
  return w.text();
}

void write_study(const study::StudyResult& r, OutputFolder& out) {
  for (const auto& n : r.notes) out.note(n);
  const bool by_month = !r.spec.job.start_months.empty();
  std::vector<std::string> columns{"vessel", "heading_deg"};
  if (by_month) columns.emplace_back("start_month");
  for (const char* c : {"workability_pct", "mean_h", "p50_h", "p90_h", "std_h", "p10_h", "mean_interruptions",
                        "mean_downtime_h", "job_limit_hs_m", "job_resume_limit_hs_m", "job_limit_tz_s", "job_workable_pct",
                        "method"})
    columns.emplace_back(c);
  csv::Writer summary(columns);
  const bool series = r.job_climate && r.job_climate->series;
  for (const auto& v : r.vessels) {
    for (const auto& n : v.notes) out.note(n);
    const std::string dir = v.name + "/";
    if (v.scatter_limits) {
      out.add(dir + "limiting_hs.csv", limiting_hs_csv(*v.scatter_limits));
      out.add(dir + "workability.csv", workability_csv(*v.scatter_limits, v.workability));
      csv::Writer w({"criterion", "workability_pct"});
      for (std::size_t ic = 0; ic < v.weighted_workability.size(); ++ic) {
        const bool set = ic == v.scatter_limits->criteria.size();
        if (!set && !v.scatter_limits->status_reason[ic].empty()) continue;
        w.cell(set ? std::string("all") : v.scatter_limits->criteria[ic]).cell(100.0 * v.weighted_workability[ic]);
        w.end_row();
      }
      out.add(dir + "workability_over_headings.csv", w.text());
    }
    if (v.job_limits) {
      out.add(dir + "job_limits.csv", limiting_hs_csv(*v.job_limits));
      csv::Writer states({"heading_deg", "state", "label", series ? "utilisation_lower" : "hs_lower_m",
                          series ? "utilisation_upper" : "hs_upper_m", "stop_workable", "resume_workable"});
      for (const auto& hj : v.jobs)
        for (std::size_t s = 0; s < hj.weather.states.size(); ++s) {
          const auto& cls = hj.weather.states[s];
          states.cell(to_degrees(hj.heading_rad)).cell(s + 1).cell(cls.label).cell(cls.hs_lower_m);
          if (std::isfinite(cls.hs_upper_m)) states.cell(cls.hs_upper_m); else states.cell("");
          states.cell(hj.weather.stop_workable[s] ? "yes" : "no").cell(hj.weather.resume_workable[s] ? "yes" : "no");
          states.end_row();
        }
      out.add(dir + "job_states.csv", states.text());
    }
    for (std::size_t ih = 0; ih < r.spec.heading_rad.size(); ++ih) {
      const double h = to_degrees(r.spec.heading_rad[ih]);
      const study::HeadingJob* hj = ih < v.jobs.size() ? &v.jobs[ih] : nullptr;
      const std::string pct = v.scatter_limits ? csv::format_number(100.0 * v.workability.back()[ih]) : std::string();
      if (!hj) {
        summary.cell(v.name).cell(h);
        if (by_month) summary.cell("");
        summary.cell(pct);
        for (int i = 0; i < 12; ++i) summary.cell("");
        summary.end_row();
        continue;
      }
      // One summary row per start month: the first method's run.
      std::vector<const jobs::JobRun*> firsts;
      for (const auto& run : hj->runs)
        if (firsts.empty() || firsts.back()->start_month != run.start_month) firsts.push_back(&run);
      for (const jobs::JobRun* run : firsts) {
        const JobSummaryRow row = summarise(*run);
        summary.cell(v.name).cell(h);
        if (by_month) summary.cell(static_cast<long long>(run->start_month));
        summary.cell(pct).cell(row.mean_h).cell(row.p50_h).cell(row.p90_h).cell(row.std_h).cell(row.p10_h)
            .cell(row.mean_interruptions).cell(row.mean_downtime_h);
        if (hj->unlimited) summary.cell("").cell("").cell("");
        else summary.cell(hj->limit.stop_hs_m).cell(hj->limit.resume_hs_m).cell(hj->limit.stop_tz_s);
        summary.cell(100.0 * hj->weather.workable_fraction).cell(row.method);
        summary.end_row();
      }
      write_job_runs(hj->runs, out, fmt::format("{}jobs_heading_{}/", dir, h));
    }
  }
  out.add("study_summary.csv", summary.text());
  if (r.job_climate) {
    std::vector<jobs::JobRun> all;
    for (const auto& v : r.vessels)
      for (const auto& hj : v.jobs) all.insert(all.end(), hj.runs.begin(), hj.runs.end());
    note_job_runs(all, out);
    out.note(series ? "study_summary.csv: job durations with every step of " + r.job_climate->climate.name +
                          "'s series workable when its Hs lies under the vessel's limiting Hs at the step's own Tz; "
                          "job_limit_hs_m is that limit on the climate's Tz(Hs) relation (for reference)"
                    : "study_summary.csv: job durations on the chain of " + r.job_climate->climate.name +
                          " refined at each vessel's own limit: job_limit_hs_m (stop) and job_resume_limit_hs_m, where the "
                          "limiting-Hs curve meets the climate's Tz(Hs) relation (at job_limit_tz_s); docs/method.md, "
                          "\"Job limits\"");
    out.note("study_summary.csv: job_workable_pct is the job climate's time fraction within the stop limit");
  }
  out.note("study_summary.csv: workability_pct on the scatter diagram of " +
           (r.scatter_climate ? r.scatter_climate->name : std::string("(none)")) +
           "; a scatter cell counts as workable only when its whole Hs class lies under the limiting Hs at its period");
}

}  // namespace workability::report
