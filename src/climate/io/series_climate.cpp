#include "climate/io/series_climate.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "climate/series/monthly_process.hpp"
#include "core/csv.hpp"
#include "core/error.hpp"
#include "core/toml_file.hpp"

namespace workability::climate::series {

const char* to_string(ChainEstimator e) { return e == ChainEstimator::full ? "full" : "rothkopf"; }

ChainEstimator parse_chain_estimator(const std::string& text, const std::string& file, const std::string& where) {
  if (text == "full") return ChainEstimator::full;
  if (text == "rothkopf") return ChainEstimator::rothkopf;
  throw InputError(file, where, "expected full or rothkopf, got '" + text + "'");
}

namespace {

void check_chain(const MarkovChain& c, const std::string& label) {
  try {
    (void)stationary_distribution(c.transition);
  } catch (const std::domain_error& e) {
    throw InputError(label, "", std::string("the estimated chain has no unique stationary distribution (") + e.what() +
                                    "); use coarser classes");
  }
}

// Each class's representative period: the conditional mean of the series' Tz in the class (Tp
// where the series has no Tz). A class the series never enters takes the mean steepness
// Hs / T^2 of the nearest class it does enter, at its own representative Hs. Empty when no
// class has a period.
std::vector<double> class_periods(const TimeSeries& series, const std::vector<double>& limits, std::vector<std::string>& notes) {
  const std::size_t n = limits.size();
  const bool have_tz = !series.tz_s.empty();
  const Column& period = have_tz ? series.tz_s : series.tp_s;
  std::vector<double> sum(n, 0.0), count(n, 0.0);
  if (!period.empty())
    for (std::size_t t = 0; t < series.size(); ++t)
      if (series.hs_m[t] && period[t]) {
        const auto k = static_cast<std::size_t>(state_of(limits, *series.hs_m[t]));
        sum[k] += *period[t];
        count[k] += 1.0;
      }
  if (std::none_of(count.begin(), count.end(), [](double c) { return c > 0.0; })) return {};
  auto representative_hs = [&](std::size_t i) {
    return i + 1 < n ? 0.5 * (limits[i] + limits[i + 1]) : limits[i] + 0.5 * (limits[i] - limits[i - 1]);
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
    tz[i] = sum[best] / count[best] * std::sqrt(representative_hs(i) / representative_hs(best));
    ++filled;
  }
  if (!have_tz)
    notes.push_back("states.csv: tz_s is the mean Tp of each class (the series has no Tz): a study that needs Tz reads "
                    "it as given");
  if (filled > 0)
    notes.push_back(fmt::format("states.csv: {} classes never seen in the series take tz_s at the mean steepness "
                                "Hs / T^2 of the nearest class seen", filled));
  return tz;
}

SeriesScatter series_scatter(const TimeSeries& series, const SeriesClimateOptions& o, const Column& period) {
  SeriesScatter s;
  const auto hs_edges = o.scatter_hs_edges_m.empty() ? default_edges(series.hs_m, 0.5) : o.scatter_hs_edges_m;
  const auto t_edges = o.scatter_period_edges_s.empty() ? default_edges(period, 1.0) : o.scatter_period_edges_s;
  s.all = scatter_counts(series, o.scatter_period, hs_edges, t_edges);
  for (unsigned m = 1; m <= 12; ++m)
    s.by_month.push_back(scatter_counts(series, o.scatter_period, hs_edges, t_edges,
                                        [&](std::size_t t) { return month_of(series.time_s(t)) == m; }));
  s.first_year = year_of(series.time_s(0));
  const int last_year = year_of(series.time_s(series.size() - 1));
  for (int y = s.first_year; y <= last_year; ++y)
    s.by_year.push_back(scatter_counts(series, o.scatter_period, hs_edges, t_edges,
                                       [&](std::size_t t) { return year_of(series.time_s(t)) == y; }));
  return s;
}

}  // namespace

std::int64_t time_step_seconds(double hours, const std::string& file, const std::string& where) {
  const double seconds = hours * 3600.0;
  if (!(hours >= 1.0 / 60.0 && hours <= 744.0) || std::abs(seconds - std::round(seconds)) > 1e-6)
    throw InputError(file, where, fmt::format("{:g} h: expected a whole number of seconds from 1/60 to 744 h", hours));
  return std::llround(seconds);
}

SeriesClimateEstimate estimate_series_climate(const TimeSeries& input, const SeriesClimateOptions& o) {
  if (o.class_limits_m.size() < 2) throw InputError("--classes", "", "expected at least two class limits");
  SeriesClimateEstimate e;
  e.options = o;
  e.input_time_step_h = input.time_step_h();
  const GapReport input_gaps = gap_report(input);
  e.notes.push_back(fmt::format("{}: as read: {}", input.source, input_gaps.summary(input.time_step_h(), input.start_s, input.step_s)));
  const std::int64_t step = o.time_step_s > 0 ? o.time_step_s : input.step_s;
  e.series = step == input.step_s ? input : resample(input, step, o.resample);
  const TimeSeries& series = e.series;
  const double dt = series.time_step_h();
  e.gaps = gap_report(series);
  if (step != input.step_s)
    e.notes.push_back(fmt::format("resampled from {:g} h to {:g} h by {} (docs/formats/time_series.md): {}", input.time_step_h(), dt,
                                  to_string(o.resample), e.gaps.summary(dt, series.start_s, series.step_s)));
  e.notes.push_back("gap policy: runs, transitions and replays are split at every gap; nothing is interpolated");

  e.states = classify(series, o.class_limits_m);
  const auto by_month = count_transitions_by_month(e.states);
  const auto estimate = [&](const Eigen::MatrixXd& counts, const std::string& label, const MarkovChain* pooled) {
    return o.chain == ChainEstimator::full ? full_chain(counts, dt, label, pooled, o.estimate)
                                           : tridiagonal_chain(counts, dt, label);
  };
  const ChainEstimate annual = estimate(total_counts(by_month), "all months", nullptr);
  check_chain(annual.chain, "all months");
  e.chain = annual.chain;
  e.frequency = annual.frequency;
  for (const auto& note : annual.notes) e.notes.push_back(note);
  if (o.monthly) {
    (void)steps_per_year(dt, "--dt");
    for (unsigned m = 1; m <= 12; ++m) {
      const std::string label = fmt::format("month {}", m);
      if (by_month[m - 1].sum() == 0.0) throw InputError(label, "", "the series has no data in this month; --monthly needs every month");
      const ChainEstimate month = estimate(by_month[m - 1], label, &annual.chain);
      check_chain(month.chain, label);
      for (const auto& note : month.notes) e.notes.push_back(note);
      e.monthly.push_back(month.chain);
    }
  }
  e.class_period_s = class_periods(series, o.class_limits_m, e.notes);

  // Persistence per threshold, per month and overall.
  std::vector<double> thresholds = o.thresholds_m;
  if (thresholds.empty()) thresholds.assign(o.class_limits_m.begin() + 1, o.class_limits_m.end());
  e.persistence = persistence(series, thresholds, true);

  const bool tz = o.scatter_period == PeriodKind::tz;
  const Column& period = tz ? series.tz_s : series.tp_s;
  if (!period.empty()) {
    e.scatter = series_scatter(series, o, period);
    if (e.scatter->all.outside > 0)
      e.notes.push_back(fmt::format("scatter: {} climate steps lie outside the class edges and are not counted", e.scatter->all.outside));
    if (e.scatter->all.without_period > 0)
      e.notes.push_back(fmt::format("scatter: {} climate steps have Hs but no period and are not counted", e.scatter->all.without_period));
  } else {
    e.notes.push_back(fmt::format("no {} column was read: no scatter diagram", tz ? "Tz" : "Tp"));
  }
  return e;
}

namespace {

// Probabilities (transition rows, occupancy) are written with 15 decimals, so that they sum to
// one within 1e-14 when read back: the climate reader notes every row or occupancy it rescales
// by more than 1e-12, which csv::Writer's 10 significant digits would make it do for all.
std::string probability(double p) { return fmt::format("{:.15f}", p); }

std::string with_comment(const std::string& comment, const csv::Writer& w) { return "# " + comment + "\n" + w.text(); }

std::vector<std::string> state_columns(std::vector<std::string> first, Eigen::Index states) {
  for (Eigen::Index j = 0; j < states; ++j) first.push_back(std::to_string(j + 1));
  return first;
}

std::string monthly_csv(const std::vector<MarkovChain>& monthly, const std::string& comment) {
  const Eigen::Index n = monthly.front().transition.rows();
  csv::Writer w(state_columns({"month", "state"}, n));
  for (std::size_t m = 0; m < 12; ++m)
    for (Eigen::Index i = 0; i < n; ++i) {
      w.cell(m + 1).cell(static_cast<long long>(i + 1));
      for (Eigen::Index j = 0; j < n; ++j) w.cell(probability(monthly[m].transition(i, j)));
      w.end_row();
    }
  return with_comment(comment, w);
}

std::string month_label(unsigned m) { return m == 0 ? "all" : std::to_string(m); }

std::string estimator_text(const SeriesClimateOptions& o) {
  return o.chain == ChainEstimator::full
             ? fmt::format("full transition matrix by counting transitions within gap-free runs (monthly rows with fewer "
                           "than {:g} transitions or {:g} exits take the all-months row)", o.estimate.min_row_transitions,
                           o.estimate.min_row_exits)
             : "Rothkopf's tri-diagonal chain from the counted frequencies and threshold crossings (docs/method.md section 6)";
}

std::string states_csv(const SeriesClimateEstimate& e) {
  const std::vector<double>& limits = e.options.class_limits_m;
  const std::size_t n = limits.size();
  const bool with_tz = !e.class_period_s.empty();
  std::vector<std::string> columns{"state", "hs_lower_m", "hs_upper_m", "frequency"};
  if (with_tz) columns.emplace_back("tz_s");
  csv::Writer w(columns);
  for (std::size_t i = 0; i < n; ++i) {
    w.cell(i + 1).cell(limits[i]);
    if (i + 1 < n) w.cell(limits[i + 1]);
    else w.cell("");
    w.cell(probability(e.frequency(static_cast<Eigen::Index>(i))));
    if (with_tz) w.cell(e.class_period_s[i]);
    w.end_row();
  }
  return with_comment("Sea-state classes [m]; frequency: occupancy of the states in the data (climate steps with a successor); "
                      "tz_s: the class's mean period [s]", w);
}

std::string persistence_by_threshold_csv(const std::vector<PersistenceStatistics>& stats, double dt) {
  csv::Writer w({"month", "threshold_m", "valid_h", "calm_fraction", "calm_periods_per_year", "calm_periods", "calm_censored",
                 "mean_calm_h", "std_calm_h", "p90_calm_h", "storm_periods", "storm_censored", "mean_storm_h", "std_storm_h",
                 "p90_storm_h"});
  for (const auto& s : stats) {
    w.cell(month_label(s.month)).cell(s.threshold_m).cell(static_cast<double>(s.valid_slots) * dt).cell(s.calm_fraction)
        .cell(s.calm_periods_per_year).cell(s.calm.count).cell(s.calm.censored).cell(s.calm.mean_h).cell(s.calm.std_h)
        .cell(s.calm.quantile_h(0.9)).cell(s.storm.count).cell(s.storm.censored).cell(s.storm.mean_h).cell(s.storm.std_h)
        .cell(s.storm.quantile_h(0.9));
    w.end_row();
  }
  return w.text();
}

std::string persistence_distribution_csv(const std::vector<PersistenceStatistics>& stats, double dt) {
  csv::Writer w({"month", "threshold_m", "period", "duration_h", "count"});
  for (const auto& s : stats)
    for (const auto* p : {&s.calm, &s.storm})
      for (std::size_t m = 0; m < p->histogram.size(); ++m) {
        if (p->histogram[m] == 0) continue;
        w.cell(month_label(s.month)).cell(s.threshold_m).cell(p == &s.calm ? "calm" : "storm")
            .cell(static_cast<double>(m + 1) * dt).cell(p->histogram[m]);
        w.end_row();
      }
  return w.text();
}

// A scatter table in the climate format (docs/formats/climate.md): Hs labels are class upper
// limits, period labels class centres.
std::string scatter_climate_csv(const ScatterCounts& s, const std::string& period_name) {
  std::vector<std::string> columns{"hs_upper_m"};
  for (std::size_t j = 0; j + 1 < s.period_edges_s.size(); ++j)
    columns.push_back(csv::format_number(0.5 * (s.period_edges_s[j] + s.period_edges_s[j + 1])));
  csv::Writer w(columns);
  for (Eigen::Index i = 0; i < s.count.rows(); ++i) {
    w.cell(s.hs_edges_m[static_cast<std::size_t>(i) + 1]);
    for (Eigen::Index j = 0; j < s.count.cols(); ++j) w.cell(static_cast<long long>(s.count(i, j)));
    w.end_row();
  }
  return with_comment(fmt::format("Hs x {} occurrences (counts of climate steps); rows: Hs class upper limit [m], "
                                  "columns: {} class centre [s]", period_name, period_name), w);
}

// The scatter in long form, one row per non-empty cell of each group (month or year).
std::string scatter_long_csv(const std::string& group_column, const std::string& period, int first_group,
                             const std::vector<ScatterCounts>& groups) {
  csv::Writer w({group_column, "hs_lower_m", "hs_upper_m", period + "_lower_s", period + "_upper_s", "count"});
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const ScatterCounts& s = groups[g];
    for (Eigen::Index i = 0; i < s.count.rows(); ++i)
      for (Eigen::Index j = 0; j < s.count.cols(); ++j) {
        if (s.count(i, j) == 0.0) continue;
        const auto ui = static_cast<std::size_t>(i), uj = static_cast<std::size_t>(j);
        w.cell(std::to_string(first_group + static_cast<int>(g))).cell(s.hs_edges_m[ui]).cell(s.hs_edges_m[ui + 1])
            .cell(s.period_edges_s[uj]).cell(s.period_edges_s[uj + 1]).cell(static_cast<long long>(s.count(i, j)));
        w.end_row();
      }
  }
  return w.text();
}

// The classified series itself, for replay; gaps are the slots not listed.
std::string state_series_csv(const SeriesClimateEstimate& e) {
  csv::Writer w({"time_utc", "state"});
  for (const auto& seg : e.states.segments)
    for (std::size_t i = 0; i < seg.states.size(); ++i) {
      w.cell(format_utc(e.series.time_s(seg.first_slot + i))).cell(seg.states[i] + 1);
      w.end_row();
    }
  return with_comment(fmt::format("State of every {:g} h climate step with Hs (1-based); missing steps are gaps",
                                  e.series.time_step_h()), w);
}

// The series itself on the climate step, for jobs at a limit (counted with the limit among the
// class edges, docs/method.md "Job limits on series climates"); steps without Hs are gaps.
std::string series_csv(const TimeSeries& series) {
  auto value = [](const Column& c, std::size_t t) { return c.empty() || !c[t] ? std::string() : csv::format_number(*c[t]); };
  csv::Writer w({"time_utc", "hs_m", "tz_s", "tp_s", "direction_deg"});
  for (std::size_t t = 0; t < series.size(); ++t) {
    if (!series.hs_m[t]) continue;
    w.cell(format_utc(series.time_s(t))).cell(value(series.hs_m, t)).cell(value(series.tz_s, t)).cell(value(series.tp_s, t))
        .cell(value(series.direction_deg, t));
    w.end_row();
  }
  return with_comment(fmt::format("The series on the {:g} h climate step (units m, s, deg true coming from); steps "
                                  "without Hs are gaps", series.time_step_h()), w);
}

std::string gaps_csv(const TimeSeries& series, const GapReport& gaps) {
  csv::Writer w({"first_time_utc", "missing_steps", "duration_h"});
  for (const auto& g : gaps.gaps) {
    w.cell(format_utc(series.time_s(g.first_slot))).cell(g.slots).cell(static_cast<double>(g.slots) * series.time_step_h());
    w.end_row();
  }
  return w.text();
}

std::string climate_toml(const SeriesClimateEstimate& e) {
  const SeriesClimateOptions& o = e.options;
  const TimeSeries& series = e.series;
  const double dt = series.time_step_h();
  std::string limits;
  for (double l : o.class_limits_m) {
    if (!limits.empty()) limits += ',';
    limits += csv::format_number(l);
  }
  std::string text = "# Written by workability climate-from-series (docs/formats/time_series.md). Units: hours, m.\n";
  text += "name = " + toml_string(o.name) + "\n";
  text += "description = " + toml_string(fmt::format("{} sea states (Hs class limits {} m), {:g} h steps, from {}",
                                                     e.states.state_count, limits, dt, series.source)) + "\n";
  const std::string note = o.source_note.empty() ? std::string() : o.source_note + "; derived from ";
  text += "source = " + toml_string(fmt::format("{}{}; {}; resampled {:g} h -> {:g} h by {}; chain: {}",
                                                note, series.source, o.provenance,
                                                e.input_time_step_h, dt, to_string(o.resample), estimator_text(o))) + "\n";
  text += fmt::format("time_step_h = {}\n\n[states]\nfile = \"states.csv\"\n\n[transition_matrix]\nfile = \"transition_matrix.csv\"\n",
                      csv::format_number(dt));
  if (o.monthly) text += "\n[monthly_transition_matrices]\nfile = \"monthly_transition_matrices.csv\"\n";
  if (e.scatter && o.scatter_period == PeriodKind::tz) text += "\n[scatter]\nfile = \"scatter.csv\"\nhs_labels = \"class-upper\"\n";
  if (o.write_series) {
    text += "\n[state_series]\nfile = \"state_series.csv\"\n";
    text += "\n[series]\nfile = \"series.csv\"\n";
  }
  return text;
}

}  // namespace

std::string transition_matrix_csv(const Eigen::MatrixXd& p, const std::string& comment) {
  csv::Writer w(state_columns({"state"}, p.cols()));
  for (Eigen::Index i = 0; i < p.rows(); ++i) {
    w.cell(static_cast<long long>(i + 1));
    for (Eigen::Index j = 0; j < p.cols(); ++j) w.cell(probability(p(i, j)));
    w.end_row();
  }
  return with_comment(comment, w);
}

std::vector<std::pair<std::string, std::string>> series_climate_files(const SeriesClimateEstimate& e) {
  const SeriesClimateOptions& o = e.options;
  const double dt = e.series.time_step_h();
  std::vector<std::pair<std::string, std::string>> files;
  files.emplace_back("states.csv", states_csv(e));
  files.emplace_back("transition_matrix.csv", transition_matrix_csv(e.chain.transition, "all months: " + estimator_text(o)));
  if (o.monthly) files.emplace_back("monthly_transition_matrices.csv", monthly_csv(e.monthly, estimator_text(o)));
  files.emplace_back("persistence_by_threshold.csv", persistence_by_threshold_csv(e.persistence, dt));
  files.emplace_back("persistence_distribution.csv", persistence_distribution_csv(e.persistence, dt));
  if (e.scatter) {
    // Only Hs x Tz is the climate's scatter diagram (climate.toml names it); Hs x Tp is written beside it.
    const bool tz = o.scatter_period == PeriodKind::tz;
    files.emplace_back(tz ? "scatter.csv" : "scatter_hs_tp.csv", scatter_climate_csv(e.scatter->all, tz ? "Tz" : "Tp"));
    const std::string p = tz ? "tz" : "tp";
    files.emplace_back("scatter_by_month.csv", scatter_long_csv("month", p, 1, e.scatter->by_month));
    files.emplace_back("scatter_by_year.csv", scatter_long_csv("year", p, e.scatter->first_year, e.scatter->by_year));
  }
  if (o.write_series) {
    files.emplace_back("state_series.csv", state_series_csv(e));
    files.emplace_back("series.csv", series_csv(e.series));
  }
  files.emplace_back("gaps.csv", gaps_csv(e.series, e.gaps));
  files.emplace_back("climate.toml", climate_toml(e));
  return files;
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
