#include "climate/io/series_climate.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "climate/series/monthly_process.hpp"
#include "core/csv.hpp"
#include "core/error.hpp"

namespace workability::climate::series {

const char* to_string(ChainEstimator e) { return e == ChainEstimator::full ? "full" : "rothkopf"; }

ChainEstimator parse_chain_estimator(const std::string& text, const std::string& field) {
  if (text == "full") return ChainEstimator::full;
  if (text == "rothkopf") return ChainEstimator::rothkopf;
  throw InputError(field, "", "expected full or rothkopf, got '" + text + "'");
}

std::string transition_matrix_csv(const Eigen::MatrixXd& p, const std::string& comment) {
  std::string text = "# " + comment + "\nstate";
  for (Eigen::Index j = 0; j < p.cols(); ++j) text += fmt::format(",{}", j + 1);
  text += '\n';
  for (Eigen::Index i = 0; i < p.rows(); ++i) {
    text += std::to_string(i + 1);
    for (Eigen::Index j = 0; j < p.cols(); ++j) text += fmt::format(",{:.15f}", p(i, j));
    text += '\n';
  }
  return text;
}

namespace {

std::string monthly_csv(const std::vector<MarkovChain>& monthly, const std::string& comment) {
  const Eigen::Index n = monthly.front().transition.rows();
  std::string text = "# " + comment + "\nmonth,state";
  for (Eigen::Index j = 0; j < n; ++j) text += fmt::format(",{}", j + 1);
  text += '\n';
  for (std::size_t m = 0; m < 12; ++m)
    for (Eigen::Index i = 0; i < n; ++i) {
      text += fmt::format("{},{}", m + 1, i + 1);
      for (Eigen::Index j = 0; j < n; ++j) text += fmt::format(",{:.15f}", monthly[m].transition(i, j));
      text += '\n';
    }
  return text;
}

std::string month_label(unsigned m) { return m == 0 ? "all" : std::to_string(m); }

// A scatter table in the climate format (docs/formats/climate.md): Hs labels are class upper
// limits, period labels class centres.
std::string scatter_climate_csv(const ScatterCounts& s, const std::string& period_name) {
  std::string text = fmt::format("# Hs x {} occurrences (counts of climate steps); rows: Hs class upper limit [m], "
                                 "columns: {} class centre [s]\nhs_upper_m", period_name, period_name);
  for (std::size_t j = 0; j + 1 < s.period_edges_s.size(); ++j)
    text += "," + csv::format_number(0.5 * (s.period_edges_s[j] + s.period_edges_s[j + 1]));
  text += '\n';
  for (Eigen::Index i = 0; i < s.count.rows(); ++i) {
    text += csv::format_number(s.hs_edges_m[static_cast<std::size_t>(i) + 1]);
    for (Eigen::Index j = 0; j < s.count.cols(); ++j) text += fmt::format(",{:g}", s.count(i, j));
    text += '\n';
  }
  return text;
}

void scatter_long_rows(csv::Writer& w, const std::string& group, const ScatterCounts& s) {
  for (Eigen::Index i = 0; i < s.count.rows(); ++i)
    for (Eigen::Index j = 0; j < s.count.cols(); ++j) {
      if (s.count(i, j) == 0.0) continue;
      const auto ui = static_cast<std::size_t>(i), uj = static_cast<std::size_t>(j);
      w.cell(group).cell(s.hs_edges_m[ui]).cell(s.hs_edges_m[ui + 1]).cell(s.period_edges_s[uj]).cell(s.period_edges_s[uj + 1])
          .cell(static_cast<long long>(s.count(i, j)));
      w.end_row();
    }
}

void check_chain(const MarkovChain& c, const std::string& label) {
  try {
    (void)stationary_distribution(c.transition);
  } catch (const std::domain_error& e) {
    throw InputError(label, "", std::string("the estimated chain has no unique stationary distribution (") + e.what() +
                                    "); use coarser classes");
  }
}

}  // namespace

SeriesClimate build_series_climate(const TimeSeries& input, const SeriesClimateOptions& o) {
  if (o.class_limits_m.size() < 2) throw InputError("--classes", "", "expected at least two class limits");
  SeriesClimate out;
  const GapReport input_gaps = gap_report(input);
  out.notes.push_back(fmt::format("{}: as read: {}", input.source, input_gaps.summary(input.time_step_h(), input.start_s, input.step_s)));
  const std::int64_t step = o.time_step_s > 0 ? o.time_step_s : input.step_s;
  const TimeSeries series = step == input.step_s ? input : resample(input, step, o.resample);
  const double dt = series.time_step_h();
  const GapReport gaps = gap_report(series);
  if (step != input.step_s)
    out.notes.push_back(fmt::format("resampled from {:g} h to {:g} h by {} (docs/formats/time_series.md): {}", input.time_step_h(), dt,
                                    to_string(o.resample), gaps.summary(dt, series.start_s, series.step_s)));
  out.notes.push_back("gap policy: runs, transitions and replays are split at every gap; nothing is interpolated");

  out.states = classify(series, o.class_limits_m);
  const std::size_t n = out.states.state_count;
  const auto by_month = count_transitions_by_month(out.states);
  const Eigen::MatrixXd total = total_counts(by_month);
  const auto estimate = [&](const Eigen::MatrixXd& counts, const std::string& label, const MarkovChain* pooled) {
    return o.chain == ChainEstimator::full ? full_chain(counts, dt, label, pooled, o.estimate)
                                           : tridiagonal_chain(counts, dt, label);
  };
  const ChainEstimate annual = estimate(total, "all months", nullptr);
  check_chain(annual.chain, "all months");
  out.chain = annual.chain;
  for (const auto& note : annual.notes) out.notes.push_back(note);
  if (o.monthly) {
    (void)steps_per_year(dt, "--dt");
    for (unsigned m = 1; m <= 12; ++m) {
      const std::string label = fmt::format("month {}", m);
      if (by_month[m - 1].sum() == 0.0) throw InputError(label, "", "the series has no data in this month; --monthly needs every month");
      ChainEstimate e = estimate(by_month[m - 1], label, &annual.chain);
      check_chain(e.chain, label);
      for (const auto& note : e.notes) out.notes.push_back(note);
      out.monthly.push_back(e.chain);
    }
  }

  const std::string estimator_text =
      o.chain == ChainEstimator::full
          ? fmt::format("full transition matrix by counting transitions within gap-free runs (monthly rows with fewer "
                        "than {:g} transitions or {:g} exits take the all-months row)", o.estimate.min_row_transitions,
                        o.estimate.min_row_exits)
          : "Rothkopf's tri-diagonal chain from the counted frequencies and threshold crossings (docs/method.md section 6)";

  // states.csv, with each class's representative period: the conditional mean of the series'
  // Tz in the class (Tp where the series has no Tz). A class the series never enters takes the
  // mean steepness Hs / T^2 of the nearest class it does enter, at its own representative Hs.
  {
    const bool have_tz = !series.tz_s.empty();
    const Column& period = have_tz ? series.tz_s : series.tp_s;
    std::vector<double> sum(n, 0.0), count(n, 0.0);
    if (!period.empty())
      for (std::size_t t = 0; t < series.size(); ++t)
        if (series.hs_m[t] && period[t]) {
          const auto k = static_cast<std::size_t>(state_of(o.class_limits_m, *series.hs_m[t]));
          sum[k] += *period[t];
          count[k] += 1.0;
        }
    auto representative_hs = [&](std::size_t i) {
      return i + 1 < n ? 0.5 * (o.class_limits_m[i] + o.class_limits_m[i + 1])
                       : o.class_limits_m[i] + 0.5 * (o.class_limits_m[i] - o.class_limits_m[i - 1]);
    };
    std::vector<double> tz(n, 0.0);
    std::size_t filled = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (count[i] > 0.0) {
        tz[i] = sum[i] / count[i];
        continue;
      }
      std::size_t best = n;
      for (std::size_t j = 0; j < n; ++j)
        if (count[j] > 0.0 && (best == n || (j > i ? j - i : i - j) < (best > i ? best - i : i - best))) best = j;
      if (best == n) break;
      const double mean = sum[best] / count[best];
      tz[i] = mean * std::sqrt(representative_hs(i) / representative_hs(best));
      ++filled;
    }
    const bool with_tz = !period.empty() && std::any_of(count.begin(), count.end(), [](double c) { return c > 0.0; });
    if (with_tz && !have_tz)
      out.notes.push_back("states.csv: tz_s is the mean Tp of each class (the series has no Tz): a study that needs Tz reads "
                          "it as given");
    if (filled > 0)
      out.notes.push_back(fmt::format("states.csv: {} classes never seen in the series take tz_s at the mean steepness "
                                      "Hs / T^2 of the nearest class seen", filled));
    std::string text = "# Sea-state classes [m]; frequency: occupancy of the states in the data (climate steps with a successor); "
                       "tz_s: the class's mean period [s]\n";
    text += with_tz ? "state,hs_lower_m,hs_upper_m,frequency,tz_s\n" : "state,hs_lower_m,hs_upper_m,frequency\n";
    for (std::size_t i = 0; i < n; ++i) {
      text += fmt::format("{},{},{},{:.15f}", i + 1, csv::format_number(o.class_limits_m[i]),
                          i + 1 < n ? csv::format_number(o.class_limits_m[i + 1]) : std::string(),
                          annual.frequency(static_cast<Eigen::Index>(i)));
      if (with_tz) text += "," + csv::format_number(tz[i]);
      text += '\n';
    }
    out.files.emplace_back("states.csv", text);
  }
  out.files.emplace_back("transition_matrix.csv", transition_matrix_csv(annual.chain.transition, "all months: " + estimator_text));
  if (o.monthly) out.files.emplace_back("monthly_transition_matrices.csv", monthly_csv(out.monthly, estimator_text));

  // Persistence per threshold, per month and overall.
  std::vector<double> thresholds = o.thresholds_m;
  if (thresholds.empty()) thresholds.assign(o.class_limits_m.begin() + 1, o.class_limits_m.end());
  const auto stats = persistence(series, thresholds, true);
  {
    csv::Writer w({"month", "threshold_m", "valid_h", "calm_fraction", "calm_periods_per_year", "calm_periods", "calm_censored",
                   "mean_calm_h", "std_calm_h", "p90_calm_h", "storm_periods", "storm_censored", "mean_storm_h", "std_storm_h",
                   "p90_storm_h"});
    csv::Writer d({"month", "threshold_m", "period", "duration_h", "count"});
    for (const auto& s : stats) {
      w.cell(month_label(s.month)).cell(s.threshold_m).cell(static_cast<double>(s.valid_slots) * dt).cell(s.calm_fraction)
          .cell(s.calm_periods_per_year).cell(s.calm.count).cell(s.calm.censored).cell(s.calm.mean_h).cell(s.calm.std_h)
          .cell(s.calm.quantile_h(0.9)).cell(s.storm.count).cell(s.storm.censored).cell(s.storm.mean_h).cell(s.storm.std_h)
          .cell(s.storm.quantile_h(0.9));
      w.end_row();
      for (const auto* p : {&s.calm, &s.storm})
        for (std::size_t m = 0; m < p->histogram.size(); ++m) {
          if (p->histogram[m] == 0) continue;
          d.cell(month_label(s.month)).cell(s.threshold_m).cell(p == &s.calm ? "calm" : "storm")
              .cell(static_cast<double>(m + 1) * dt).cell(p->histogram[m]);
          d.end_row();
        }
    }
    out.files.emplace_back("persistence_by_threshold.csv", w.text());
    out.files.emplace_back("persistence_distribution.csv", d.text());
  }

  // Scatter diagrams: all data (climate format), per month and per year (long format).
  const bool tz = o.scatter_period == PeriodKind::tz;
  const Column& period_col = tz ? series.tz_s : series.tp_s;
  std::string scatter_file;
  if (!period_col.empty()) {
    const auto hs_edges = o.scatter_hs_edges_m.empty() ? default_edges(series.hs_m, 0.5) : o.scatter_hs_edges_m;
    const auto t_edges = o.scatter_period_edges_s.empty() ? default_edges(period_col, 1.0) : o.scatter_period_edges_s;
    const ScatterCounts all = scatter_counts(series, o.scatter_period, hs_edges, t_edges);
    if (all.outside > 0)
      out.notes.push_back(fmt::format("scatter: {} climate steps lie outside the class edges and are not counted", all.outside));
    if (all.without_period > 0)
      out.notes.push_back(fmt::format("scatter: {} climate steps have Hs but no period and are not counted", all.without_period));
    scatter_file = tz ? "scatter.csv" : "scatter_hs_tp.csv";
    out.files.emplace_back(scatter_file, scatter_climate_csv(all, tz ? "Tz" : "Tp"));
    const std::string p = tz ? "tz" : "tp";
    csv::Writer bm({"month", "hs_lower_m", "hs_upper_m", p + "_lower_s", p + "_upper_s", "count"});
    csv::Writer by({"year", "hs_lower_m", "hs_upper_m", p + "_lower_s", p + "_upper_s", "count"});
    for (unsigned m = 1; m <= 12; ++m)
      scatter_long_rows(bm, std::to_string(m), scatter_counts(series, o.scatter_period, hs_edges, t_edges,
                                                              [&](std::size_t t) { return month_of(series.time_s(t)) == m; }));
    const int first_year = year_of(series.time_s(0)), last_year = year_of(series.time_s(series.size() - 1));
    for (int y = first_year; y <= last_year; ++y)
      scatter_long_rows(by, std::to_string(y), scatter_counts(series, o.scatter_period, hs_edges, t_edges,
                                                              [&](std::size_t t) { return year_of(series.time_s(t)) == y; }));
    out.files.emplace_back("scatter_by_month.csv", bm.text());
    out.files.emplace_back("scatter_by_year.csv", by.text());
  } else {
    out.notes.push_back(fmt::format("no {} column was read: no scatter diagram", tz ? "Tz" : "Tp"));
  }

  // The classified series itself, for replay; gaps are the slots not listed.
  {
    std::string text = fmt::format("# State of every {:g} h climate step with Hs (1-based); missing steps are gaps\ntime_utc,state\n", dt);
    text.reserve(text.size() + out.states.valid_slots() * 20);
    for (const auto& seg : out.states.segments)
      for (std::size_t i = 0; i < seg.states.size(); ++i)
        text += fmt::format("{},{}\n", format_utc(series.time_s(seg.first_slot + i)), seg.states[i] + 1);
    out.files.emplace_back("state_series.csv", text);
  }
  // The series itself on the climate step, for jobs at a limit (counted with the limit among
  // the class edges, docs/method.md "Job limits on series climates"); steps without Hs are gaps.
  {
    auto value = [](const Column& c, std::size_t t) {
      return c.empty() || !c[t] ? std::string() : csv::format_number(*c[t]);
    };
    std::string text = fmt::format("# The series on the {:g} h climate step (units m, s, deg true coming from); steps "
                                   "without Hs are gaps\ntime_utc,hs_m,tz_s,tp_s,direction_deg\n", dt);
    text.reserve(text.size() + series.size() * 40);
    for (std::size_t t = 0; t < series.size(); ++t) {
      if (!series.hs_m[t]) continue;
      text += fmt::format("{},{},{},{},{}\n", format_utc(series.time_s(t)), value(series.hs_m, t), value(series.tz_s, t),
                          value(series.tp_s, t), value(series.direction_deg, t));
    }
    out.files.emplace_back("series.csv", text);
  }
  {
    csv::Writer w({"first_time_utc", "missing_steps", "duration_h"});
    for (const auto& g : gaps.gaps) {
      w.cell(format_utc(series.time_s(g.first_slot))).cell(g.slots).cell(static_cast<double>(g.slots) * dt);
      w.end_row();
    }
    out.files.emplace_back("gaps.csv", w.text());
  }

  // climate.toml
  {
    auto quoted = [](std::string s) {
      std::string r;
      for (char c : s) {
        if (c == '"' || c == '\\') r += '\\';
        r += c;
      }
      return '"' + r + '"';
    };
    std::string limits;
    for (double l : o.class_limits_m) limits += (limits.empty() ? "" : ",") + csv::format_number(l);
    std::string text = "# Written by workability climate-from-series (docs/formats/time_series.md). Units: hours, m.\n";
    text += "name = " + quoted(o.name) + "\n";
    text += "description = " + quoted(fmt::format("{} sea states (Hs class limits {} m), {:g} h steps, from {}", n, limits, dt, input.source)) + "\n";
    text += "source = " + quoted(fmt::format("{}; {}; resampled {:g} h -> {:g} h by {}; chain: {}", input.source, o.provenance,
                                             input.time_step_h(), dt, to_string(o.resample), estimator_text)) + "\n";
    text += fmt::format("time_step_h = {}\n\n[states]\nfile = \"states.csv\"\n\n[transition_matrix]\nfile = \"transition_matrix.csv\"\n",
                        csv::format_number(dt));
    if (o.monthly) text += "\n[monthly_transition_matrices]\nfile = \"monthly_transition_matrices.csv\"\n";
    if (tz && !scatter_file.empty()) text += "\n[scatter]\nfile = \"scatter.csv\"\nhs_labels = \"class-upper\"\n";
    text += "\n[state_series]\nfile = \"state_series.csv\"\n";
    text += "\n[series]\nfile = \"series.csv\"\n";
    out.files.emplace_back("climate.toml", text);
  }
  return out;
}

StateSeries read_state_series(const std::string& path, std::size_t state_count, double time_step_h) {
  const auto table = csv::read_file(path);
  const auto c_time = table.column("time_utc");
  const auto c_state = table.column("state");
  StateSeries s;
  s.state_count = state_count;
  s.step_s = std::llround(time_step_h * 3600.0);
  if (table.rows.empty()) throw InputError(path, "", "no rows");
  std::int64_t previous = 0;
  std::size_t previous_slot = 0;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const auto& row = table.rows[r];
    const auto t = parse_utc_time(table.text(row, c_time));
    if (!t) throw InputError(path, fmt::format("line {}, column time_utc", row.line), "expected a UTC time YYYY-MM-DD hh:mm");
    const long state = table.integer(row, c_state);
    if (state < 1 || static_cast<std::size_t>(state) > state_count)
      throw InputError(path, fmt::format("line {}, column state", row.line),
                       fmt::format("unknown state {}: the climate has states 1..{}", state, state_count));
    if (r == 0) {
      s.start_s = *t;
    } else if (*t <= previous || (*t - s.start_s) % s.step_s != 0) {
      throw InputError(path, fmt::format("line {}", row.line),
                       fmt::format("time {} is not a later step of the {:g} h grid", table.text(row, c_time), time_step_h));
    }
    const auto slot = static_cast<std::size_t>((*t - s.start_s) / s.step_s);
    if (r == 0 || slot != previous_slot + 1) s.segments.push_back(StateSegment{slot, {}, {}});
    s.segments.back().states.push_back(static_cast<int>(state - 1));
    s.segments.back().months.push_back(static_cast<std::uint8_t>(month_of(*t)));
    previous = *t;
    previous_slot = slot;
  }
  return s;
}

}  // namespace workability::climate::series
