#include "climate/series/series_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "climate/io/climate_reader.hpp"
#include "climate/rothkopf.hpp"
#include "core/csv.hpp"
#include "core/error.hpp"

namespace workability::climate::series {

// ---------------------------------------------------------------- resampling

const char* to_string(ResampleRule r) { return r == ResampleRule::block_mean ? "block-mean" : "block-start"; }

ResampleRule parse_resample_rule(const std::string& text, const std::string& file, const std::string& where) {
  if (text == "block-mean") return ResampleRule::block_mean;
  if (text == "block-start") return ResampleRule::block_start;
  throw InputError(file, where, "expected block-mean or block-start, got '" + text + "'");
}

namespace {

Column resample_column(const Column& in, std::size_t k, std::size_t blocks, ResampleRule rule, bool all_required,
                       bool circular) {
  Column out;
  if (in.empty()) return out;
  out.assign(blocks, std::nullopt);
  for (std::size_t b = 0; b < blocks; ++b) {
    if (rule == ResampleRule::block_start) {
      out[b] = in[b * k];
      continue;
    }
    double sum = 0.0, s = 0.0, c = 0.0;
    std::size_t n = 0;
    for (std::size_t t = b * k; t < (b + 1) * k; ++t) {
      if (!in[t]) continue;
      ++n;
      if (circular) {
        const double a = *in[t] * std::numbers::pi / 180.0;
        s += std::sin(a);
        c += std::cos(a);
      } else {
        sum += *in[t];
      }
    }
    if (n == 0 || (all_required && n < k)) continue;
    if (circular) {
      double deg = std::atan2(s, c) * 180.0 / std::numbers::pi;
      if (deg < 0.0) deg += 360.0;
      out[b] = deg;
    } else {
      out[b] = sum / static_cast<double>(n);
    }
  }
  return out;
}

}  // namespace

TimeSeries resample(const TimeSeries& series, std::int64_t step_s, ResampleRule rule, const std::string& field) {
  if (step_s <= 0 || step_s % series.step_s != 0)
    throw InputError(field, "", fmt::format("the time step {:g} h is not a whole multiple of the series' step {:g} h",
                                            static_cast<double>(step_s) / 3600.0, series.time_step_h()));
  const auto k = static_cast<std::size_t>(step_s / series.step_s);
  if (k == 1) return series;
  const std::size_t blocks = series.size() / k;
  if (blocks < 2) throw InputError(field, "", "the series is shorter than two steps of the new time step");
  TimeSeries out;
  out.source = series.source;
  out.start_s = series.start_s;
  out.step_s = step_s;
  out.absent_records = series.absent_records;  // of the original record (docs/formats/time_series.md)
  out.hs_m = resample_column(series.hs_m, k, blocks, rule, true, false);
  out.tz_s = resample_column(series.tz_s, k, blocks, rule, false, false);
  out.tp_s = resample_column(series.tp_s, k, blocks, rule, false, false);
  out.direction_deg = resample_column(series.direction_deg, k, blocks, rule, false, true);
  out.wind_speed_m_s = resample_column(series.wind_speed_m_s, k, blocks, rule, false, false);
  return out;
}

// ---------------------------------------------------------------- classes

void check_class_limits(const std::vector<double>& limits, const std::string& file, const std::string& where) {
  if (limits.size() < 2) throw InputError(file, where, "expected at least two class limits (two sea states), e.g. 0,1,2");
  if (limits.front() != 0.0)
    throw InputError(file, where, fmt::format("the first class limit must be 0 m (every wave height needs a class), got {}", limits.front()));
  for (std::size_t i = 1; i < limits.size(); ++i)
    if (!(limits[i] > limits[i - 1]))
      throw InputError(file, where, fmt::format("class limits must ascend: {:g} after {:g}", limits[i], limits[i - 1]));
  if (limits.size() > max_sea_states) throw InputError(file, where, fmt::format("more than {} classes", max_sea_states));
}

std::vector<double> parse_class_limits(const std::string& text, const std::string& file, const std::string& where) {
  const std::vector<double> limits = csv::parse_number_list(text, file, csv::Order::strictly_ascending, "wave heights in m");
  check_class_limits(limits, file, where);
  return limits;
}

int state_of(const std::vector<double>& lower_limits_m, double hs_m) {
  const auto it = std::upper_bound(lower_limits_m.begin(), lower_limits_m.end(), hs_m);
  return static_cast<int>(std::max<std::ptrdiff_t>(0, (it - lower_limits_m.begin()) - 1));
}

std::size_t StateSeries::valid_slots() const {
  std::size_t n = 0;
  for (const auto& s : segments) n += s.states.size();
  return n;
}

StateSeries classify(const TimeSeries& series, const std::vector<double>& lower_limits_m) {
  StateSeries out;
  out.start_s = series.start_s;
  out.step_s = series.step_s;
  out.state_count = lower_limits_m.size();
  bool open = false;
  for (std::size_t t = 0; t < series.size(); ++t) {
    if (!series.hs_m[t]) {
      open = false;
      continue;
    }
    if (!open) {
      out.segments.push_back(StateSegment{t, {}, {}});
      open = true;
    }
    out.segments.back().states.push_back(state_of(lower_limits_m, *series.hs_m[t]));
    out.segments.back().months.push_back(static_cast<std::uint8_t>(month_of(series.time_s(t))));
  }
  return out;
}

// ---------------------------------------------------------------- chains

std::array<Eigen::MatrixXd, 12> count_transitions_by_month(const StateSeries& states) {
  const auto n = static_cast<Eigen::Index>(states.state_count);
  std::array<Eigen::MatrixXd, 12> counts;
  for (auto& c : counts) c = Eigen::MatrixXd::Zero(n, n);
  for (const auto& seg : states.segments)
    for (std::size_t t = 0; t + 1 < seg.states.size(); ++t)
      counts[seg.months[t] - 1u](seg.states[t], seg.states[t + 1]) += 1.0;
  return counts;
}

Eigen::MatrixXd total_counts(const std::array<Eigen::MatrixXd, 12>& by_month) {
  Eigen::MatrixXd total = by_month[0];
  for (std::size_t m = 1; m < 12; ++m) total += by_month[m];
  return total;
}

namespace {

// A state without data steps one state towards the observed ones (see full_chain()).
void fill_unobserved_row(Eigen::MatrixXd& p, Eigen::Index i, Eigen::Index lowest_observed) {
  p.row(i).setZero();
  p(i, i > lowest_observed ? i - 1 : i + 1) = 1.0;
}

Eigen::Index lowest_observed_state(const Eigen::VectorXd& row_counts, const std::string& label) {
  for (Eigen::Index i = 0; i < row_counts.size(); ++i)
    if (row_counts(i) > 0.0) return i;
  throw InputError(label, "", "no transitions to count (no two consecutive slots with Hs)");
}

}  // namespace

ChainEstimate full_chain(const Eigen::MatrixXd& counts, double time_step_h, const std::string& label,
                         const MarkovChain* pooled, const ChainEstimateOptions& options) {
  const Eigen::Index n = counts.rows();
  const Eigen::VectorXd row_counts = counts.rowwise().sum();
  const Eigen::Index lowest = lowest_observed_state(row_counts, label);
  ChainEstimate e;
  e.frequency = row_counts / row_counts.sum();
  Eigen::MatrixXd p = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double c = row_counts(i);
    const double exits = c - counts(i, i);
    const std::string why = fmt::format("{:g} transitions ({:g} leaving the state; the rule asks {:g} and {:g})", c, exits,
                                        options.min_row_transitions, options.min_row_exits);
    if (c >= options.min_row_transitions && exits >= options.min_row_exits) {
      p.row(i) = counts.row(i) / c;
    } else if (pooled != nullptr) {
      p.row(i) = pooled->transition.row(i);
      e.notes.push_back(fmt::format("{}: row {} counted from {}; the all-months row is used", label, i + 1, why));
    } else if (c > 0.0) {
      p.row(i) = counts.row(i) / c;
      e.notes.push_back(fmt::format("{}: row {} counted from only {}; kept, but it is uncertain", label, i + 1, why));
    } else {
      fill_unobserved_row(p, i, lowest);
      e.notes.push_back(fmt::format("{}: state {} never observed; its row steps to state {} with probability 1",
                                    label, i + 1, i > lowest ? i : i + 2));
    }
  }
  e.chain = MarkovChain{time_step_h, p};
  return e;
}

ChainEstimate tridiagonal_chain(const Eigen::MatrixXd& counts, double time_step_h, const std::string& label) {
  const Eigen::Index n = counts.rows();
  const Eigen::VectorXd row_counts = counts.rowwise().sum();
  const double total = row_counts.sum();
  const Eigen::Index a = lowest_observed_state(row_counts, label);
  Eigen::Index b = n - 1;
  while (row_counts(b) == 0.0) --b;
  ChainEstimate e;
  e.frequency = row_counts / total;
  // N(k): workable periods begun per step for threshold k (states 0..k workable), counted as
  // the transitions from a state <= k to a state > k.
  Eigen::VectorXd flux = Eigen::VectorXd::Zero(n - 1);
  for (Eigen::Index k = 0; k + 1 < n; ++k)
    flux(k) = counts.topRightCorner(k + 1, n - k - 1).sum() / total;
  // States above a threshold that the data never cross upwards (in a month: only seen in a
  // storm that began the month before) cannot be entered by the chain; they are treated as
  // unobserved, with a note.
  for (Eigen::Index k = a; k < b; ++k)
    if (flux(k) == 0.0) {
      e.notes.push_back(fmt::format("{}: no upward crossing into states {}..{} (their {:g} steps continue periods that "
                                    "began earlier); those states are treated as unobserved", label, k + 2, b + 1,
                                    row_counts.segment(k + 1, b - k).sum()));
      b = k;
      break;
    }
  for (Eigen::Index i = a; i <= b; ++i) {
    if (row_counts(i) == 0.0)
      throw InputError(label, fmt::format("state {}", i + 1),
                       "never observed although states above and below it are: a tri-diagonal chain cannot pass it; "
                       "use coarser classes or --chain full");
    const double leave = (i > a ? flux(i - 1) : 0.0) + (i < b ? flux(i) : 0.0);
    if (leave > e.frequency(i) * (1.0 + 1e-12))
      throw InputError(label, fmt::format("state {}", i + 1),
                       fmt::format("inconsistent with a tri-diagonal chain: crossings N = {:.4g} per step exceed its "
                                   "frequency {:.4g} (classes are skipped in one step); use coarser classes or --chain full",
                                   leave, e.frequency(i)));
  }
  Eigen::MatrixXd p = Eigen::MatrixXd::Zero(n, n);
  if (a == b) {
    p(a, a) = 1.0;
  } else {
    const Eigen::Index m = b - a + 1;
    // The frequencies of the states kept, renormalised (the flux is per counted step either way).
    const Eigen::VectorXd f_sub = e.frequency.segment(a, m) / e.frequency.segment(a, m).sum();
    const Eigen::VectorXd n_sub = flux.segment(a, m - 1) / e.frequency.segment(a, m).sum();
    const MarkovChain sub = rothkopf_chain(f_sub, n_sub, time_step_h, label);
    p.block(a, a, m, m) = sub.transition;
  }
  for (Eigen::Index i = 0; i < n; ++i)
    if (i < a || i > b) {
      fill_unobserved_row(p, i, a);
      e.notes.push_back(fmt::format("{}: state {} cannot be reached by the tri-diagonal chain; its row steps to state {} "
                                    "with probability 1", label, i + 1, i > a ? i : i + 2));
    }
  e.chain = MarkovChain{time_step_h, p};
  return e;
}

// ---------------------------------------------------------------- runs and persistence

double PeriodStatistics::quantile_h(double p) const {
  if (count == 0) return 0.0;
  std::size_t cumulative = 0;
  for (std::size_t m = 0; m < histogram.size(); ++m) {
    cumulative += histogram[m];
    if (static_cast<double>(cumulative) >= p * static_cast<double>(count) - 1e-9) return static_cast<double>(m + 1) * time_step_h;
  }
  return static_cast<double>(histogram.size()) * time_step_h;
}

namespace {

void add_period(PeriodStatistics& s, std::size_t steps) {
  if (s.histogram.size() < steps) s.histogram.resize(steps, 0);
  ++s.histogram[steps - 1];
  ++s.count;
}

void finish(PeriodStatistics& s, double dt) {
  s.time_step_h = dt;
  if (s.count == 0) return;
  double sum = 0.0;
  for (std::size_t m = 0; m < s.histogram.size(); ++m) sum += static_cast<double>(s.histogram[m]) * static_cast<double>(m + 1);
  const double mean = sum / static_cast<double>(s.count);
  double var = 0.0;
  for (std::size_t m = 0; m < s.histogram.size(); ++m) {
    const double x = static_cast<double>(m + 1) - mean;
    var += static_cast<double>(s.histogram[m]) * x * x;
  }
  s.mean_h = mean * dt;
  s.std_h = s.count > 1 ? std::sqrt(var / static_cast<double>(s.count - 1)) * dt : 0.0;
}

// Calls emit(label, first, length, censored) for every run of equal labels in one segment.
// A run is censored when it touches either end of the segment.
template <typename Label, typename Emit>
void for_each_run(std::size_t size, Label label, Emit emit) {
  std::size_t first = 0;
  for (std::size_t t = 1; t <= size; ++t) {
    if (t < size && label(t) == label(first)) continue;
    emit(label(first), first, t - first, first == 0 || t == size);
    first = t;
  }
}

}  // namespace

std::vector<PersistenceStatistics> persistence(const TimeSeries& series, const std::vector<double>& thresholds_m, bool by_month) {
  const double dt = series.time_step_h();
  std::vector<unsigned> month(series.size());
  for (std::size_t t = 0; t < series.size(); ++t) month[t] = month_of(series.time_s(t));
  // Segments of consecutive slots with Hs.
  std::vector<std::pair<std::size_t, std::size_t>> segments;  // first, size
  for (std::size_t t = 0; t < series.size(); ++t) {
    if (!series.hs_m[t]) continue;
    if (!segments.empty() && segments.back().first + segments.back().second == t) ++segments.back().second;
    else segments.emplace_back(t, 1);
  }
  std::vector<PersistenceStatistics> out;
  for (const double threshold : thresholds_m) {
    std::array<PersistenceStatistics, 13> acc{};  // [0] all months, [m] month m
    for (std::size_t m = 0; m < 13; ++m) {
      acc[m].threshold_m = threshold;
      acc[m].month = static_cast<unsigned>(m);
    }
    std::array<std::size_t, 13> calm_slots{};
    for (const auto& segment : segments) {
      // Plain variables: clang before 16 (the fuzz build uses clang 14) cannot capture
      // structured bindings in a lambda.
      const std::size_t first = segment.first, size = segment.second;
      auto calm = [&](std::size_t i) { return *series.hs_m[first + i] < threshold; };
      for (std::size_t i = 0; i < size; ++i) {
        const unsigned m = month[first + i];
        ++acc[0].valid_slots;
        ++acc[m].valid_slots;
        if (calm(i)) {
          ++calm_slots[0];
          ++calm_slots[m];
        }
      }
      for_each_run(size, calm, [&](bool is_calm, std::size_t start, std::size_t length, bool censored) {
        for (const std::size_t m : {std::size_t{0}, std::size_t{month[first + start]}}) {
          PeriodStatistics& s = is_calm ? acc[m].calm : acc[m].storm;
          if (censored) ++s.censored;
          else add_period(s, length);
        }
      });
    }
    for (std::size_t m = 0; m < (by_month ? 13u : 1u); ++m) {
      PersistenceStatistics& p = acc[m];
      finish(p.calm, dt);
      finish(p.storm, dt);
      if (p.valid_slots > 0) {
        p.calm_fraction = static_cast<double>(calm_slots[m]) / static_cast<double>(p.valid_slots);
        p.calm_periods_per_year = static_cast<double>(p.calm.count) / (static_cast<double>(p.valid_slots) * dt) * hours_per_year;
      }
      out.push_back(p);
    }
  }
  return out;
}

PeriodStatistics sojourn_times(const StateSeries& states, int state) {
  PeriodStatistics s;
  for (const auto& seg : states.segments)
    for_each_run(seg.states.size(), [&](std::size_t i) { return seg.states[i]; },
                 [&](int label, std::size_t, std::size_t length, bool censored) {
                   if (label != state) return;
                   if (censored) ++s.censored;
                   else add_period(s, length);
                 });
  finish(s, states.time_step_h());
  return s;
}

// ---------------------------------------------------------------- scatter

const char* to_string(PeriodKind k) { return k == PeriodKind::tz ? "tz" : "tp"; }

ScatterCounts scatter_counts(const TimeSeries& series, PeriodKind period, const std::vector<double>& hs_edges_m,
                             const std::vector<double>& period_edges_s, const std::function<bool(std::size_t)>& include) {
  const Column& t_col = period == PeriodKind::tz ? series.tz_s : series.tp_s;
  if (t_col.empty())
    throw InputError(series.source, "", fmt::format("no {} column was read for the scatter diagram", period == PeriodKind::tz ? "Tz" : "Tp"));
  if (hs_edges_m.size() < 2 || period_edges_s.size() < 2)
    throw std::invalid_argument("scatter_counts: expected at least two edges per axis");
  ScatterCounts s;
  s.hs_edges_m = hs_edges_m;
  s.period_edges_s = period_edges_s;
  s.count = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(hs_edges_m.size() - 1), static_cast<Eigen::Index>(period_edges_s.size() - 1));
  auto bin = [](const std::vector<double>& edges, double v) -> std::ptrdiff_t {
    if (v < edges.front() || v >= edges.back()) return -1;
    return (std::upper_bound(edges.begin(), edges.end(), v) - edges.begin()) - 1;
  };
  for (std::size_t t = 0; t < series.size(); ++t) {
    if (!series.hs_m[t] || (include && !include(t))) continue;
    if (!t_col[t]) {
      ++s.without_period;
      continue;
    }
    const auto i = bin(hs_edges_m, *series.hs_m[t]);
    const auto j = bin(period_edges_s, *t_col[t]);
    if (i < 0 || j < 0) ++s.outside;
    else s.count(i, j) += 1.0;
  }
  return s;
}

std::vector<double> default_edges(const Column& values, double width) {
  double top = 0.0;
  for (const auto& v : values)
    if (v) top = std::max(top, *v);
  const auto bins = static_cast<std::size_t>(std::floor(top / width)) + 1;
  std::vector<double> edges(bins + 1);
  for (std::size_t i = 0; i <= bins; ++i) edges[i] = static_cast<double>(i) * width;
  return edges;
}

}  // namespace workability::climate::series
