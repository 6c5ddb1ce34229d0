#include "report/html_report.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "core/degrees.hpp"
#include "plot/charts.hpp"
#include "report/job_report.hpp"
#include "report/operation_report.hpp"
#include "report/study_report.hpp"
#include "waves/statistics.hpp"

namespace workability::report {

namespace {

using plot::xml_escape;

const char* const month_names[12] = {"Jan", "Feb", "Mar", "Apr", "May", "Jun", "Jul", "Aug", "Sep", "Oct", "Nov", "Dec"};

// Amounts as a tender reads them: whole units with thousands separated by a thin space.
std::string amount(double x) {
  const auto v = static_cast<long long>(std::llround(x));
  std::string digits = std::to_string(v < 0 ? -v : v), out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += "\u2009";
    out += digits[i];
  }
  return (v < 0 ? "-" : "") + out;
}

std::string hours(double h) { return fmt::format("{:.1f}", h); }
std::string percent(double fraction) { return fmt::format("{:.1f}", 100.0 * fraction); }

std::string objective_words(study::RankBy by) {
  switch (by) {
    case study::RankBy::mean_duration: return "mean duration";
    case study::RankBy::p90_duration: return "P90 duration";
    case study::RankBy::mean_cost: return "mean cost";
    case study::RankBy::p90_cost: return "P90 cost";
  }
  return "?";
}

std::string month_label(unsigned m) { return m == 0 ? std::string("any") : std::string(month_names[m - 1]); }

std::string vessel_label(const study::VesselResult& v, std::size_t heading_count) {
  return v.name + " (" + policy_label(v.policy, heading_count) + ")";
}

// The policy job's run for the first start month (or the stationary chain).
const jobs::JobRun* first_policy_run(const study::VesselResult& v) {
  return v.policy.job && !v.policy.job->runs.empty() ? &v.policy.job->runs.front() : nullptr;
}

std::optional<Plot> cdf_plot(const study::StudyResult& r) {
  plot::XYChart c;
  unsigned month = 0;
  for (const auto& v : r.vessels) {
    const jobs::JobRun* run = first_policy_run(v);
    if (!run) continue;
    month = run->start_month;
    plot::Series s;
    s.label = vessel_label(v, r.spec.heading_rad.size());
    s.style = plot::LineStyle::step;
    // Up to P = 0.999: the far tail would stretch the axis over durations nobody plans for.
    for (const auto& [t, p] : cdf_points(run->distribution)) {
      s.x.push_back(t);
      s.y.push_back(p);
      if (p >= 0.999) break;
    }
    c.series.push_back(std::move(s));
  }
  if (c.series.empty()) return std::nullopt;
  c.title = fmt::format("Job duration, {:g} h of work{}", r.spec.job.model.work_h,
                        month ? ", start in " + month_label(month) : std::string());
  c.x = {"Job duration [h]", 0.0, std::nullopt};
  c.y = {"Probability not exceeded [-]", 0.0, 1.0};
  c.horizontal_lines = {0.5, 0.9};
  return Plot{"job_duration_cdf.svg", c.title,
              "Where each curve crosses 0.5 and 0.9 are the P50 and P90 durations; the curve furthest left is the "
              "shortest job.", plot::svg(c)};
}

std::optional<Plot> limiting_hs_plot(const study::StudyResult& r, const study::VesselResult& v) {
  if (!v.scatter_limits || !r.scatter_climate) return std::nullopt;
  const auto& t = *v.scatter_limits;
  const auto& sc = *r.scatter_climate->scatter;
  plot::XYChart c;
  c.title = v.name + ": limiting Hs over the scatter diagram";
  double top = 0.0;
  for (Eigen::Index i = 0; i < sc.probability.rows(); ++i)
    for (Eigen::Index j = 0; j < sc.probability.cols(); ++j)
      if (sc.probability(i, j) > 0.0) {
        c.bubbles.push_back({sc.tz_centre_s[static_cast<std::size_t>(j)], sc.hs_centre_m[static_cast<std::size_t>(i)], sc.probability(i, j)});
        top = std::max(top, sc.hs_upper_m[static_cast<std::size_t>(i)]);
      }
  c.bubble_label = "occurrence on " + r.scatter_climate->name + " (area)";
  for (std::size_t ih = 0; ih < t.heading_rad.size(); ++ih) {
    plot::Series s;
    s.label = fmt::format("heading {:g} deg", to_degrees(t.heading_rad[ih]));
    for (std::size_t ip = 0; ip < t.period_s.size(); ++ip) {
      const double h = t.set_stop_hs_m(ih, ip);
      s.x.push_back(t.period_s[ip]);
      s.y.push_back(std::isfinite(h) && h <= top ? h : std::nan(""));
    }
    c.series.push_back(std::move(s));
  }
  c.x = {"Zero-crossing period Tz [s]", std::nullopt, std::nullopt};
  c.y = {"Significant wave height Hs [m]", 0.0, top};
  return Plot{v.name + "_limiting_hs.svg", c.title,
              "Sea states (circles) under a heading's curve are workable at that heading; limits above the diagram's "
              "highest class are not drawn.", plot::svg(c)};
}

std::optional<Plot> polar_plot(const study::StudyResult& r) {
  if (r.spec.heading_rad.size() < 2) return std::nullopt;
  plot::PolarChart c;
  c.title = "Workability by relative wave heading";
  c.radial_label = "Workability [%]";
  for (const auto& v : r.vessels) {
    if (v.workability.empty()) continue;
    plot::PolarSeries s;
    s.label = v.name;
    for (std::size_t ih = 0; ih < r.spec.heading_rad.size(); ++ih) {
      s.angle_deg.push_back(to_degrees(r.spec.heading_rad[ih]));
      s.value.push_back(100.0 * v.workability.back()[ih]);
    }
    c.series.push_back(std::move(s));
  }
  if (c.series.empty()) return std::nullopt;
  return Plot{"workability_by_heading.svg", c.title,
              "Share of the scatter diagram's sea states in which every criterion is met, with the vessel kept at each "
              "heading (180 deg: head seas, 90 deg: beam seas).", plot::svg(c)};
}

std::optional<Plot> start_month_plot(const study::StudyResult& r) {
  if (r.spec.job.start_months.size() < 2) return std::nullopt;
  plot::XYChart c;
  c.title = fmt::format("P50 and P90 job duration by start month, {:g} h of work", r.spec.job.model.work_h);
  for (std::size_t iv = 0; iv < r.vessels.size(); ++iv) {
    const auto& v = r.vessels[iv];
    if (!v.policy.job) continue;
    plot::Series p50{v.name + " P50", {}, {}, plot::LineStyle::dashed, iv};
    plot::Series p90{v.name + " P90", {}, {}, plot::LineStyle::line, iv};
    for (const unsigned m : r.spec.job.start_months) {
      const auto i = study::policy_run_index(*v.policy.job, m);
      if (!i) continue;
      const auto& d = v.policy.job->runs[*i].distribution;
      p50.x.push_back(m);
      p50.y.push_back(jobs::quantile_h(d, 0.5));
      p90.x.push_back(m);
      p90.y.push_back(jobs::quantile_h(d, 0.9));
    }
    c.series.push_back(std::move(p90));
    c.series.push_back(std::move(p50));
  }
  if (c.series.empty()) return std::nullopt;
  c.x = {"Start month [1 = Jan]", 1.0, 12.0};
  c.y = {"Job duration [h]", 0.0, std::nullopt};
  return Plot{"duration_by_start_month.svg", c.title,
              "The job started at 00:00 on the 1st of each month; the gap between P50 and P90 is the weather risk.",
              plot::svg(c)};
}

std::optional<Plot> governing_plot(const study::VesselResult& v) {
  if (!v.scatter_limits) return std::nullopt;
  const auto& t = *v.scatter_limits;
  plot::CategoryStrip c;
  c.title = v.name + ": governing criterion";
  c.x = {"Zero-crossing period Tz [s]", std::nullopt, std::nullopt};
  c.x_values = t.period_s;
  for (std::size_t ih = 0; ih < t.heading_rad.size(); ++ih) {
    c.rows.push_back(fmt::format("{:g} deg", to_degrees(t.heading_rad[ih])));
    std::vector<std::string> row;
    for (std::size_t ip = 0; ip < t.period_s.size(); ++ip) {
      const std::size_t g = t.governing(ih, ip);
      const bool limits = g < t.criteria.size() && t.status[t.index(ih, ip, g)] == operability::CellStatus::ok;
      row.push_back(limits ? t.criteria[g] : std::string());
    }
    c.category.push_back(std::move(row));
  }
  return Plot{v.name + "_governing_criterion.svg", c.title,
              "Which criterion sets the limiting Hs at each heading and period (none: no criterion limits Hs below the "
              "search's ceiling).", plot::svg(c)};
}

// --- the page ---

// Which heading governed how often, for reading: "180°: 17.9 %, 135°: 80.5 %" (headings with a
// share only, as heading_share_text for the CSV).
std::string share_words(const study::PolicyResult& p) {
  std::string s;
  for (std::size_t i = 0; i < p.share.size(); ++i)
    if (p.share[i] > 0.0) s += fmt::format("{}{:g}\u00b0: {:.1f} %", s.empty() ? "" : ", ", p.share_heading_deg[i], 100.0 * p.share[i]);
  return s;
}

std::string cell(const std::string& text) { return "<td>" + xml_escape(text) + "</td>"; }
std::string num(const std::string& text) { return "<td class=\"n\">" + xml_escape(text) + "</td>"; }

// The answer in words: which vessel ranks first, in how many start months and by how much; and
// when ranking by cost, whether the ranking by P90 duration agrees.
std::string verdict(const study::StudyResult& r, const std::vector<study::RankedVessel>& ranking) {
  if (ranking.empty()) return {};
  const bool cost = study::ranks_by_cost(r.spec.rank_by);
  auto value = [&](double x, bool as_cost) { return as_cost ? amount(x) + " " + r.spec.currency : hours(x) + " h"; };
  struct Wins {
    std::vector<unsigned> months;
    double margin_lo = INFINITY, margin_hi = -INFINITY, value_lo = INFINITY, value_hi = -INFINITY;
    std::string second;
  };
  std::vector<Wins> wins(r.vessels.size());
  std::size_t groups = 0;
  for (std::size_t k = 0; k < ranking.size(); ++k) {
    const auto& x = ranking[k];
    if (x.rank != 1 || (k > 0 && ranking[k - 1].start_month == x.start_month)) continue;
    ++groups;
    // A shared first place is a tie, said below, not a win.
    if (k + 1 < ranking.size() && ranking[k + 1].start_month == x.start_month && ranking[k + 1].rank == 1) continue;
    Wins& w = wins[x.vessel];
    w.months.push_back(x.start_month);
    w.value_lo = std::min(w.value_lo, x.value);
    w.value_hi = std::max(w.value_hi, x.value);
    if (x.margin && k + 1 < ranking.size()) {
      const double pct = x.value > 0.0 ? 100.0 * *x.margin / x.value : 0.0;
      w.margin_lo = std::min(w.margin_lo, pct);
      w.margin_hi = std::max(w.margin_hi, pct);
      w.second = r.vessels[ranking[k + 1].vessel].name;
    }
  }
  const std::string objective = objective_words(r.spec.rank_by);
  std::string s;
  for (std::size_t v = 0; v < wins.size(); ++v) {
    const Wins& w = wins[v];
    if (w.months.empty()) continue;
    std::string when;
    if (r.spec.job.start_months.empty()) when = "";
    else if (w.months.size() == groups) when = groups > 1 ? " in every start month" : " for a start in " + month_label(w.months.front());
    else {
      for (unsigned m : w.months) when += (when.empty() ? " for starts in " : ", ") + month_label(m);
    }
    std::string line = fmt::format("<strong>{}</strong> has the lowest {}{}: {}", xml_escape(r.vessels[v].name),
                                   xml_escape(objective), xml_escape(when),
                                   xml_escape(w.value_lo == w.value_hi ? value(w.value_lo, cost)
                                                                       : value(w.value_lo, cost) + " to " + value(w.value_hi, cost)));
    if (std::isfinite(w.margin_lo))
      line += xml_escape(w.margin_lo == w.margin_hi ? fmt::format(", {:.1f} % below {}", w.margin_lo, w.second)
                                                    : fmt::format(", {:.1f} % to {:.1f} % below the next vessel", w.margin_lo, w.margin_hi));
    s += "<p class=\"answer\">" + line + ".</p>\n";
  }
  // Vessels that tie for first place: equal values are rarely a coincidence (notes.txt says why
  // when their job limits agree). One sentence per set of tied vessels, with its start months.
  std::vector<std::pair<std::string, std::vector<unsigned>>> ties;
  for (std::size_t k = 0; k + 1 < ranking.size(); ++k) {
    const auto& x = ranking[k];
    if (x.rank != 1 || (k > 0 && ranking[k - 1].start_month == x.start_month)) continue;
    std::string names = r.vessels[x.vessel].name;
    std::size_t tied = 1;
    for (std::size_t j = k + 1; j < ranking.size() && ranking[j].start_month == x.start_month && ranking[j].rank == 1; ++j, ++tied)
      names += " and " + r.vessels[ranking[j].vessel].name;
    if (tied < 2) continue;
    auto it = std::find_if(ties.begin(), ties.end(), [&](const auto& t) { return t.first == names; });
    if (it == ties.end()) {
      ties.emplace_back(names, std::vector<unsigned>{});
      it = ties.end() - 1;
    }
    it->second.push_back(x.start_month);
  }
  for (const auto& [names, months] : ties) {
    std::string when;
    for (unsigned m : months)
      if (m) when += (when.empty() ? (months.size() > 1 ? " for starts in " : " for a start in ") : ", ") + month_label(m);
    s += "<p>" + xml_escape(fmt::format("{} tie on {}{} (the notes say why when their job limits agree).", names, objective, when)) +
         "</p>\n";
  }
  if (cost) {
    // The same start months by P90 duration: a faster vessel may still cost more.
    const auto by_duration = study::rank_vessels(r, study::RankBy::p90_duration);
    std::size_t agree = 0, total = 0;
    std::string fastest;
    for (std::size_t k = 0; k < by_duration.size(); ++k) {
      const auto& quickest = by_duration[k];
      if (k > 0 && by_duration[k - 1].start_month == quickest.start_month) continue;  // the month's first is its quickest
      std::size_t cheapest = 0;
      for (const auto& x : ranking)
        if (x.start_month == quickest.start_month && x.rank == 1) cheapest = x.vessel;
      ++total;
      if (quickest.vessel == cheapest) ++agree;
      else fastest = r.vessels[quickest.vessel].name;
    }
    if (total > 0 && agree < total)
      s += "<p>" + xml_escape(total > 1 ? fmt::format("By P90 duration the order differs: {} is the quicker in {} of {} "
                                                      "start months, but not the cheaper.", fastest, total - agree, total)
                                        : fmt::format("By P90 duration the order differs: {} is the quicker, but not the "
                                                      "cheaper.", fastest)) + "</p>\n";
  }
  return s;
}

std::string ranking_table(const study::StudyResult& r, const std::vector<study::RankedVessel>& ranking) {
  const bool any_cost = study::has_costs(r);
  const bool by_month = !r.spec.job.start_months.empty();
  std::string s = "<table>\n<tr>";
  if (by_month) s += "<th>Start month</th>";
  s += "<th>Rank</th><th>Vessel</th><th>Heading policy</th><th>Mean [h]</th><th>P50 [h]</th><th>P90 [h]</th>";
  if (any_cost)
    s += fmt::format("<th>Mean cost [{0}]</th><th>P50 cost [{0}]</th><th>P90 cost [{0}]</th>", xml_escape(r.spec.currency));
  s += "</tr>\n";
  for (const auto& rv : ranking) {
    const auto& v = r.vessels[rv.vessel];
    const auto& job = *v.policy.job;
    const std::size_t i = rv.run;
    const auto& run = job.runs[i];
    s += "<tr>";
    if (by_month) s += cell(month_label(rv.start_month));
    s += num(std::to_string(rv.rank)) + cell(v.name) + cell(policy_label(v.policy, r.spec.heading_rad.size())) +
         num(hours(run.mean_h)) + num(hours(jobs::quantile_h(run.distribution, 0.5))) +
         num(hours(jobs::quantile_h(run.distribution, 0.9)));
    if (any_cost) {
      if (job.costs.empty()) s += "<td></td><td></td><td></td>";
      else s += num(amount(job.costs[i].mean)) + num(amount(jobs::quantile(job.costs[i], 0.5))) +
                num(amount(jobs::quantile(job.costs[i], 0.9)));
    }
    s += "</tr>\n";
  }
  return s + "</table>\n";
}

std::string workability_table(const study::StudyResult& r) {
  std::string s = "<table>\n<tr><th>Vessel</th>";
  for (double h : r.spec.heading_rad) s += fmt::format("<th>{:g} deg [%]</th>", to_degrees(h));
  s += "<th>Heading policy</th><th>Policy [%]</th><th>Heading share</th></tr>\n";
  for (const auto& v : r.vessels) {
    if (v.workability.empty()) continue;
    s += "<tr>" + cell(v.name);
    for (std::size_t ih = 0; ih < r.spec.heading_rad.size(); ++ih) s += num(percent(v.workability.back()[ih]));
    s += cell(policy_label(v.policy, r.spec.heading_rad.size())) +
         (v.policy.workability ? num(percent(*v.policy.workability)) : std::string("<td></td>")) +
         cell(share_words(v.policy)) + "</tr>\n";
  }
  return s + "</table>\n";
}

// The study's operation: its steps, each vessel's limits for them, and P50 / P90 by start month.
std::string operation_section(const study::StudyResult& r) {
  const auto& os = *r.spec.operation;
  const auto& op = os.operation;
  const operations::OperationRun* first = nullptr;
  double failed = 0.0;
  for (const auto& v : r.vessels)
    if (v.operation && !v.operation->runs.empty()) {
      if (!first) first = &v.operation->runs.front();
      for (const auto& x : v.operation->runs) failed = std::max(failed, x.distribution.failed);
    }
  std::string s = "<p>" + xml_escape(fmt::format("{} ({}), planned {:g} h in calm weather, on {}. Durations below: {}, window "
                                                  "starts by the {} rule.{}", op.name, os.file.substr(os.file.find_last_of('/') + 1),
                                                  op.planned_h(), r.operation_climate->climate.name,
                                                  first ? operations::to_string(first->method) : "-",
                                                  first ? operations::to_string(first->rule) : "-",
                                                  failed > 0.0 ? fmt::format(" Up to {:.1f} % of operations fail (a window step cut off); the "
                                                                             "durations are of those that complete.", 100.0 * failed)
                                                               : std::string())) + "</p>\n";
  s += "<table>\n<tr><th>Step</th><th>Kind</th><th>Hours [h]</th>";
  for (const auto& v : r.vessels)
    if (v.operation) s += "<th>" + xml_escape(v.name) + " limit Hs [m]</th>";
  s += "</tr>\n";
  for (std::size_t k = 0; k < op.steps.size(); ++k) {
    const auto& st = op.steps[k];
    std::string kind = operations::to_string(st.kind);
    if (st.kind == operations::StepKind::window) kind += fmt::format(" (T_C {:g} h, alpha {:g})", st.contingency_h, st.alpha);
    s += "<tr>" + cell(st.name) + cell(kind) + num(fmt::format("{:g}", st.hours));
    for (const auto& v : r.vessels) {
      if (!v.operation) continue;
      const auto& vs = v.operation->operation.steps[k];
      if (vs.kind == operations::StepKind::wait) s += cell("-");
      else if (!std::isfinite(vs.limit_hs_m)) s += cell("unlimited");
      else if (vs.kind == operations::StepKind::window)
        s += num(fmt::format("{:.2f} (OP_LIM {:.2f})", vs.limit_hs_m, vs.operational_limit_hs_m()));
      else s += num(fmt::format("{:.2f}", vs.limit_hs_m));
    }
    s += "</tr>\n";
  }
  s += "</table>\n<table>\n<tr><th>Start</th>";
  for (const auto& v : r.vessels)
    if (v.operation) s += "<th>" + xml_escape(v.name) + " P50 [h]</th><th>" + xml_escape(v.name) + " P90 [h]</th>";
  s += "</tr>\n";
  std::vector<unsigned> months = os.start_months;
  if (months.empty()) months.push_back(0);
  for (unsigned m : months) {
    s += "<tr>" + cell(month_label(m));
    for (const auto& v : r.vessels) {
      if (!v.operation) continue;
      const operations::OperationRun* run = nullptr;
      for (const auto& x : v.operation->runs)
        if (x.start_month == m && run == nullptr && first && x.method == first->method) run = &x;
      std::string p50, p90;
      if (run) {
        const auto q50 = completed_quantile_h(*run, 0.5), q90 = completed_quantile_h(*run, 0.9);
        if (q50) p50 = hours(*q50);  // beyond the horizon: left empty, as in the CSV
        if (q90) p90 = hours(*q90);
      }
      s += num(p50) + num(p90);
    }
    s += "</tr>\n";
  }
  return s + "</table>\n";
}

std::string assumptions(const study::StudyResult& r) {
  const auto& spec = r.spec;
  std::vector<std::string> items;
  std::string criteria = "Criteria: " + (r.criteria.operation.empty() ? r.criteria.file : r.criteria.operation);
  if (!r.criteria.description.empty()) criteria += " (" + r.criteria.description + ")";
  bool one_statistic = true;
  for (const auto& c : r.criteria.criteria)
    one_statistic = one_statistic && waves::describe(c.statistic) == waves::describe(r.criteria.criteria.front().statistic);
  std::string list;
  for (const auto& c : r.criteria.criteria) {
    const double stop = c.stop_limit / c.unit_to_si, resume = c.resume_limit / c.unit_to_si;
    list += fmt::format("{}{} {:g} {}{}{}", list.empty() ? "" : "; ", c.name, stop, c.unit,
                        resume != stop ? fmt::format(" (resume {:g})", resume) : std::string(),
                        one_statistic ? std::string() : " by " + waves::describe(c.statistic));
  }
  if (one_statistic && !r.criteria.criteria.empty()) list += "; each by " + waves::describe(r.criteria.criteria.front().statistic);
  items.push_back(criteria + ": " + list + ".");
  std::string spectrum = fmt::format("Sea states: {} spectrum", waves::to_string(spec.limits.shape));
  if (spec.limits.shape == waves::SpectrumShape::jonswap) spectrum += fmt::format(" with gamma = {:g}", spec.limits.gamma);
  spectrum += fmt::format(", {}", waves::to_string(spec.limits.spreading.kind));
  if (spec.limits.spreading.kind != waves::SpreadingKind::long_crested)
    spectrum += fmt::format(" (exponent {:g})", spec.limits.spreading.exponent);
  items.push_back(spectrum + fmt::format("; limiting Hs searched up to {:g} m; RAOs interpolated linearly between their "
                                         "headings, never extrapolated.", spec.limits.hs_max_m));
  // The part of the sea the responses do not see (the RAOs' frequency range).
  double worst = 0.0, worst_period = 0.0, above_one_below = 0.0;
  for (const auto& v : r.vessels)
    for (const auto* t : {v.scatter_limits ? &*v.scatter_limits : nullptr, v.job_limits ? &*v.job_limits : nullptr}) {
      if (!t) continue;
      for (std::size_t ip = 0; ip < t->period_s.size(); ++ip) {
        if (t->energy_outside_raos[ip] > worst) { worst = t->energy_outside_raos[ip]; worst_period = t->period_s[ip]; }
        if (t->energy_outside_raos[ip] > 0.01) above_one_below = std::max(above_one_below, t->period_s[ip]);
      }
    }
  if (worst > 0.01)
    items.push_back(fmt::format("Wave energy outside the RAO frequencies is not counted in the responses: more than 1 % of "
                                "it at periods up to {:.1f} s, {:.0f} % at {:g} s (notes below, per vessel).",
                                above_one_below, 100.0 * worst, worst_period));
  else
    items.push_back("The RAO frequencies hold at least 99 % of the wave energy at every period evaluated.");
  std::string headings;
  for (std::size_t ih = 0; ih < spec.heading_rad.size(); ++ih)
    headings += fmt::format("{}{:g} deg (weight {:.2f})", ih ? ", " : "", to_degrees(spec.heading_rad[ih]), spec.heading_weight[ih]);
  items.push_back("Relative wave headings (180 deg head seas): " + headings + ".");
  // How the heading is held during the job, per vessel (docs/method.md, "Heading policy").
  for (const auto& v : r.vessels) {
    std::string how;
    switch (v.policy.policy) {
      case operability::HeadingPolicy::fixed:
        how = spec.heading_rad.size() == 1
                  ? "kept at the one heading for the whole job"
                  : "kept at one heading for the whole job; the policy row draws that heading at the start from the weights";
        break;
      case operability::HeadingPolicy::best:
        how = "turns to whichever of the headings allows work (the envelope of their limits); turning takes no time";
        break;
      case operability::HeadingPolicy::geographic:
        how = fmt::format("holds {:g} deg true over ground; each step's relative heading follows its wave direction",
                          v.policy.vessel_heading_deg_true.value_or(0.0));
        break;
    }
    items.push_back(fmt::format("Heading policy of {}: {}: {}.", v.name, policy_label(v.policy, spec.heading_rad.size()), how));
  }
  if (r.scatter_climate)
    items.push_back(fmt::format("Workability on the scatter diagram of {} ({}); a cell is workable only when its whole Hs "
                                "class lies under the limiting Hs at its Tz.", r.scatter_climate->name, r.scatter_climate->description));
  if (r.job_climate) {
    const auto& c = r.job_climate->climate;
    items.push_back(fmt::format("Job durations on {} ({}); time step {:g} h.", c.name, c.description, c.chain->time_step_h));
    if (r.scatter_climate && r.scatter_climate->folder != c.folder)
      items.push_back("<strong>Warning:</strong> workability and job durations come from two different climates, possibly two "
                      "different sites, so the two need not agree.");
    if (c.monthly && !spec.job.start_months.empty()) {
      // Monthly rows that are the all-months row: too few transitions in that month to count.
      std::size_t pooled = 0, rows = 0;
      for (const auto& mt : c.monthly->transition)
        for (Eigen::Index i = 0; i < mt.rows(); ++i, ++rows)
          if ((mt.row(i) - c.chain->transition.row(i)).cwiseAbs().maxCoeff() < 1e-12) ++pooled;
      items.push_back(fmt::format("Monthly chains: {} of {} monthly rows are the all-months row (a month with too few "
                                  "transitions from that state; the climate folder's notes.txt lists them).", pooled, rows));
    }
    const auto& m = spec.job.model;
    std::string penalty = m.penalty == jobs::Penalty::none ? std::string("no penalty for an interruption")
                          : fmt::format("{} of {:g} h per interruption", jobs::to_string(m.penalty), m.penalty_h);
    std::string methods;
    for (const auto& x : spec.job.methods) methods += std::string(methods.empty() ? "" : " and ") + jobs::to_string(x);
    items.push_back(fmt::format("Job: {:g} h of work, {}; method {}; started with the sea state drawn from {}; a step "
                                "is worked when its sea state is within the stop limit, work restarts only within the "
                                "resume limit, and the job ends within its last step (docs/formats/jobs.md).",
                                m.work_h, penalty, methods,
                                spec.job.start_months.empty() ? "the chain's stationary distribution"
                                                              : "the start month's stationary distribution, at 00:00 on the 1st"));
  }
  bool any_cost = false;
  for (const auto& v : r.vessels) {
    if (!v.cost) continue;
    any_cost = true;
    items.push_back(fmt::format("Cost of {} [{}]: day rate {}, standby rate {}, mobilisation {}, demobilisation {}, per "
                                "interruption {}.", v.name, spec.currency, amount(v.cost->day_rate), amount(v.cost->standby()),
                                amount(v.cost->mobilisation), amount(v.cost->demobilisation), amount(v.cost->per_interruption)));
  }
  if (any_cost)
    items.push_back("Cost = mobilisation + demobilisation + day rate x (work + penalty) + standby rate x waiting + cost per "
                    "interruption x interruptions; rates per 24 h.");
  std::string s = "<ul>\n";
  for (const auto& i : items) {
    // Items are escaped, except the one warning's own markup.
    const bool markup = i.rfind("<strong>", 0) == 0;
    s += "<li>" + (markup ? i : xml_escape(i)) + "</li>\n";
  }
  return s + "</ul>\n";
}

constexpr const char* style = R"(
body { font-family: sans-serif; max-width: 1100px; margin: 2em auto; color: #222; line-height: 1.4; }
h1 { font-size: 1.6em; } h2 { font-size: 1.25em; border-bottom: 1px solid #ccc; margin-top: 1.8em; }
table { border-collapse: collapse; margin: 0.8em 0; } th, td { border: 1px solid #ccc; padding: 0.25em 0.6em; }
th { background: #f2f2f2; text-align: left; } td.n { text-align: right; font-variant-numeric: tabular-nums; }
p.answer { font-size: 1.15em; } figure { margin: 1.2em 0; } figcaption { color: #555; font-size: 0.9em; }
li { margin: 0.2em 0; } .notes li { font-size: 0.9em; color: #444; }
)";

}  // namespace

std::vector<Plot> study_plots(const study::StudyResult& r) {
  std::vector<Plot> plots;
  auto add = [&](std::optional<Plot> p) { if (p) plots.push_back(std::move(*p)); };
  add(cdf_plot(r));
  add(start_month_plot(r));
  add(polar_plot(r));
  for (const auto& v : r.vessels) add(limiting_hs_plot(r, v));
  for (const auto& v : r.vessels) add(governing_plot(v));
  return plots;
}

std::string study_html(const study::StudyResult& r, const std::vector<study::RankedVessel>& ranking,
                       const std::vector<Plot>& plots, const std::vector<std::string>& notes) {
  std::string s = "<!DOCTYPE html>\n<html xmlns=\"http://www.w3.org/1999/xhtml\" lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n";
  s += "<title>" + xml_escape("Workability study: " + r.spec.name) + "</title>\n<style>" + style + "</style>\n</head>\n<body>\n";
  s += "<h1>" + xml_escape("Workability study: " + r.spec.name) + "</h1>\n";
  if (!r.spec.description.empty()) s += "<p>" + xml_escape(r.spec.description) + "</p>\n";
  if (!ranking.empty()) {
    s += "<h2>The answer</h2>\n" + verdict(r, ranking) + ranking_table(r, ranking);
    s += "<p>" + xml_escape(fmt::format("Ranked by {} under each vessel's heading policy (rank_by = \"{}\").",
                                        objective_words(r.spec.rank_by), study::to_string(r.spec.rank_by))) + "</p>\n";
  }
  bool any_workability = false;
  for (const auto& v : r.vessels) any_workability = any_workability || !v.workability.empty();
  if (any_workability) s += "<h2>Workability on the scatter diagram</h2>\n" + workability_table(r);
  if (r.spec.operation) s += "<h2>The operation</h2>\n" + operation_section(r);
  if (!plots.empty()) {
    s += "<h2>Charts</h2>\n";
    for (const auto& p : plots)
      s += "<figure>\n" + p.svg + "\n<figcaption>" + xml_escape(p.caption + " (plots/" + p.file + ")") + "</figcaption>\n</figure>\n";
  }
  s += "<h2>Assumptions</h2>\n" + assumptions(r);
  if (!notes.empty()) {
    s += "<h2>Notes</h2>\n<ul class=\"notes\">\n";
    for (const auto& n : notes) s += "<li>" + xml_escape(n) + "</li>\n";
    s += "</ul>\n";
  }
  s += "<p class=\"notes\">" + xml_escape("Workability " WORKABILITY_VERSION "; every table of this page is also a CSV file "
                                          "beside it (study_ranking.csv, study_summary.csv, study_operation_summary.csv).") + "</p>\n";
  return s + "</body>\n</html>\n";
}

}  // namespace workability::report
