#include "climate/io/climate_reader.hpp"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>

#include "climate/rothkopf.hpp"
#include "core/csv.hpp"
#include "core/error.hpp"
#include "core/toml_file.hpp"

namespace workability::climate {

const MarkovChain& Climate::require_chain() const {
  if (!chain)
    throw InputError(folder + "/climate.toml", "",
                     "this climate has no transition matrix and no persistence data, so it cannot simulate "
                     "weather; add [transition_matrix] or [persistence] (docs/formats/climate.md)");
  return *chain;
}

Eigen::MatrixXd read_transition_matrix(const std::string& path) {
  const auto table = csv::read_file(path);
  const std::size_t n = table.header.size() - 1;
  if (table.header.size() < 3) throw InputError(path, "header", "expected 'state,1,2,...,n' with n >= 2 columns");
  if (n > max_sea_states)
    throw InputError(path, "header", fmt::format("{} states, more than the {} a climate may have", n, max_sea_states));
  if (table.rows.size() != n)
    throw InputError(path, "", fmt::format("expected {} rows (one per state, as the header has {} to-states), got {}",
                                           n, n, table.rows.size()));
  for (std::size_t j = 0; j < n; ++j)
    if (table.header[j + 1] != std::to_string(j + 1))
      throw InputError(path, "header", fmt::format("column {} must be '{}' (to-states 1..n in order), got '{}'", j + 2,
                                                   j + 1, table.header[j + 1]));
  Eigen::MatrixXd p(n, n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& row = table.rows[i];
    if (table.integer(row, 0) != static_cast<long>(i + 1))
      throw InputError(path, fmt::format("line {}", row.line), fmt::format("expected from-state {} in order", i + 1));
    for (std::size_t j = 0; j < n; ++j) p(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = table.number(row, j + 1);
  }
  return p;
}

std::array<Eigen::MatrixXd, 12> read_monthly_transition_matrices(const std::string& path) {
  const auto table = csv::read_file(path);
  if (table.header.size() < 4 || table.header[0] != "month" || table.header[1] != "state")
    throw InputError(path, "header", "expected 'month,state,1,2,...,n' with n >= 2 to-state columns");
  const std::size_t n = table.header.size() - 2;
  for (std::size_t j = 0; j < n; ++j)
    if (table.header[j + 2] != std::to_string(j + 1))
      throw InputError(path, "header", fmt::format("column {} must be '{}' (to-states 1..n in order), got '{}'", j + 3,
                                                   j + 1, table.header[j + 2]));
  if (table.rows.size() != 12 * n)
    throw InputError(path, "", fmt::format("expected 12 months x {} states = {} rows, got {}", n, 12 * n, table.rows.size()));
  std::array<Eigen::MatrixXd, 12> p;
  for (std::size_t m = 0; m < 12; ++m) {
    p[m].resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
    for (std::size_t i = 0; i < n; ++i) {
      const auto& row = table.rows[m * n + i];
      if (table.integer(row, 0) != static_cast<long>(m + 1) || table.integer(row, 1) != static_cast<long>(i + 1))
        throw InputError(path, fmt::format("line {}", row.line),
                         fmt::format("expected month {} from-state {} (months 1..12, states 1..n, in order)", m + 1, i + 1));
      for (std::size_t j = 0; j < n; ++j)
        p[m](static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = table.number(row, j + 2);
    }
  }
  return p;
}

namespace {

std::vector<SeaStateClass> read_states(const std::string& path, std::optional<Eigen::VectorXd>& frequency) {
  const auto table = csv::read_file(path);
  const auto c_state = table.column("state");
  const auto c_lo = table.column("hs_lower_m");
  const auto c_hi = table.column("hs_upper_m");
  const auto c_tzlo = table.find_column("tz_lower_s");
  const auto c_tzhi = table.find_column("tz_upper_s");
  const auto c_tz = table.find_column("tz_s");
  const auto c_f = table.find_column("frequency");
  std::vector<SeaStateClass> states;
  Eigen::VectorXd f(static_cast<Eigen::Index>(table.rows.size()));
  for (const auto& row : table.rows) {
    const auto index = table.integer(row, c_state);
    if (index != static_cast<long>(states.size() + 1))
      throw InputError(path, fmt::format("line {}", row.line),
                       fmt::format("states must be numbered 1..n in order; expected {}, got {}", states.size() + 1, index));
    SeaStateClass s;
    s.label = table.text(row, c_state);
    s.hs_lower_m = table.number(row, c_lo);
    // The top class may leave its upper limit empty: unbounded.
    s.hs_upper_m = table.text(row, c_hi).empty() ? std::numeric_limits<double>::infinity() : table.number(row, c_hi);
    if (s.hs_lower_m < 0.0)
      throw InputError(path, fmt::format("line {}, column hs_lower_m", row.line), "negative wave height");
    if (!(s.hs_upper_m > s.hs_lower_m))
      throw InputError(path, fmt::format("line {}, column hs_upper_m", row.line), "upper limit must exceed the lower limit");
    if (!states.empty() && s.hs_lower_m < states.back().hs_lower_m)
      throw InputError(path, fmt::format("line {}, column hs_lower_m", row.line),
                       "states must be ordered by severity (ascending Hs)");
    if (c_tzlo && c_tzhi) {
      s.tz_lower_s = table.number(row, *c_tzlo);
      s.tz_upper_s = table.number(row, *c_tzhi);
    }
    if (c_tz) {
      s.tz_s = table.number(row, *c_tz);
      if (!(*s.tz_s > 0.0))
        throw InputError(path, fmt::format("line {}, column tz_s", row.line), fmt::format("period {} s must be > 0", *s.tz_s));
    }
    if (c_f) {
      const double v = table.number(row, *c_f);
      if (v < 0.0 || v > 1.0)
        throw InputError(path, fmt::format("line {}, column frequency", row.line),
                         fmt::format("frequency of occurrence {} is outside [0, 1]", v));
      f(static_cast<Eigen::Index>(states.size())) = v;
    }
    states.push_back(s);
  }
  if (states.size() < 2) throw InputError(path, "", "a climate needs at least two sea states");
  if (states.size() > max_sea_states)
    throw InputError(path, "", fmt::format("{} states, more than the {} a climate may have", states.size(), max_sea_states));
  if (c_f) frequency = f;
  return states;
}

// Persistence (per threshold k): workable_periods_per_year and/or mean_workable_period_h.
Eigen::VectorXd read_persistence(const std::string& path, const Eigen::VectorXd& frequency, double dt) {
  const auto table = csv::read_file(path);
  const auto n = frequency.size();
  const auto c_k = table.column("threshold_state");
  const auto c_n = table.find_column("workable_periods_per_year");
  const auto c_d = table.find_column("mean_workable_period_h");
  if (!c_n && !c_d)
    throw InputError(path, "header", "expected a column workable_periods_per_year and/or mean_workable_period_h");
  Eigen::VectorXd flux = Eigen::VectorXd::Constant(n - 1, -1.0);
  for (const auto& row : table.rows) {
    const auto k = table.integer(row, c_k);
    if (k < 1 || k >= n)
      throw InputError(path, fmt::format("line {}, column threshold_state", row.line),
                       fmt::format("unknown threshold state {}: expected 1..{} (states 1..k workable)", k, n - 1));
    const double workable = frequency.head(k).sum();
    std::optional<double> from_count, from_duration;
    if (c_n) {
      const double v = table.number(row, *c_n);
      if (!(v > 0.0)) throw InputError(path, fmt::format("line {}, column workable_periods_per_year", row.line), "must be > 0");
      from_count = v * dt / hours_per_year;
    }
    if (c_d) {
      const double v = table.number(row, *c_d);
      if (!(v > 0.0)) throw InputError(path, fmt::format("line {}, column mean_workable_period_h", row.line), "must be > 0");
      from_duration = workable * dt / v;  // N = sum f / D_work, per step
    }
    if (from_count && from_duration && std::abs(*from_count - *from_duration) > 0.01 * *from_count)
      throw InputError(path, fmt::format("line {}", row.line),
                       fmt::format("inconsistent persistence: {:.4g} periods per year and a mean duration of {:.4g} h "
                                   "imply a workable fraction of {:.4g}, but the frequencies give {:.4g}",
                                   table.number(row, *c_n), table.number(row, *c_d),
                                   table.number(row, *c_n) * table.number(row, *c_d) / hours_per_year, workable));
    if (flux(k - 1) >= 0.0)
      throw InputError(path, fmt::format("line {}", row.line), fmt::format("threshold state {} given twice", k));
    flux(k - 1) = from_count ? *from_count : *from_duration;
  }
  for (Eigen::Index k = 0; k + 1 < n; ++k)
    if (flux(k) < 0.0) throw InputError(path, "", fmt::format("missing persistence for threshold state {}", k + 1));
  return flux;
}

void class_edges_from_labels(const std::vector<double>& labels, bool centres, std::vector<double>& lower,
                             std::vector<double>& upper, std::vector<double>& centre) {
  const std::size_t m = labels.size();
  lower.resize(m);
  upper.resize(m);
  centre.resize(m);
  for (std::size_t i = 0; i < m; ++i) {
    if (centres) {
      const double below = i > 0 ? labels[i] - labels[i - 1] : labels[1] - labels[0];
      const double above = i + 1 < m ? labels[i + 1] - labels[i] : below;
      lower[i] = std::max(0.0, labels[i] - 0.5 * below);
      upper[i] = labels[i] + 0.5 * above;
      centre[i] = labels[i];
    } else {
      lower[i] = i > 0 ? labels[i - 1] : 0.0;
      upper[i] = labels[i];
      centre[i] = 0.5 * (lower[i] + upper[i]);
    }
  }
}

}  // namespace

namespace {

ScatterDiagram scatter_from_table(const csv::Table& table, const std::string& hs_labels, std::vector<std::string>& notes) {
  const std::string& path = table.path;
  if (hs_labels != "class-centre" && hs_labels != "class-upper")
    throw InputError(path, "hs_labels", "expected 'class-centre' or 'class-upper', got '" + hs_labels + "'");
  std::vector<double> tz;
  for (std::size_t j = 1; j < table.header.size(); ++j) {
    const auto v = csv::to_number(table.header[j]);
    if (!v || *v <= 0.0)
      throw InputError(path, "header", fmt::format("column {}: expected a Tz class value in s, got '{}'", j + 1, table.header[j]));
    if (!tz.empty() && *v <= tz.back()) throw InputError(path, "header", "Tz classes must be ascending");
    tz.push_back(*v);
  }
  if (tz.size() < 2) throw InputError(path, "header", "expected at least two Tz classes");
  std::vector<double> hs;
  Eigen::MatrixXd counts(static_cast<Eigen::Index>(table.rows.size()), static_cast<Eigen::Index>(tz.size()));
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    const auto& row = table.rows[i];
    const double h = table.number(row, 0);
    if (h <= 0.0) throw InputError(path, fmt::format("line {}, column {}", row.line, table.header[0]), "Hs class value must be > 0");
    if (!hs.empty() && h <= hs.back())
      throw InputError(path, fmt::format("line {}, column {}", row.line, table.header[0]), "Hs classes must be ascending");
    hs.push_back(h);
    for (std::size_t j = 0; j < tz.size(); ++j) {
      const double v = table.number(row, j + 1);
      if (v < 0.0)
        throw InputError(path, fmt::format("line {}, column {}", row.line, table.header[j + 1]), "negative occurrence");
      counts(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = v;
    }
  }
  if (hs.size() < 2) throw InputError(path, "", "expected at least two Hs classes");
  const double total = counts.sum();
  if (!(total > 0.0)) throw InputError(path, "", "the scatter diagram has no occurrences");
  ScatterDiagram s;
  if (std::abs(total - 1.0) > 0.002) {
    notes.push_back(fmt::format("{}: occurrences sum to {:.6g}; normalised to probabilities{}", path, total,
                                std::abs(total - 100.0) < 0.5 ? " (they look like percentages)" : ""));
  }
  s.probability = counts / total;
  class_edges_from_labels(hs, hs_labels == "class-centre", s.hs_lower_m, s.hs_upper_m, s.hs_centre_m);
  class_edges_from_labels(tz, true, s.tz_lower_s, s.tz_upper_s, s.tz_centre_s);
  return s;
}

}  // namespace

ScatterDiagram read_scatter(const std::string& path, const std::string& hs_labels, std::vector<std::string>& notes) {
  return scatter_from_table(csv::read_file(path), hs_labels, notes);
}

std::optional<std::string> stated_hs_labels(const std::string& first_header_cell) {
  if (first_header_cell == "hs_upper_m") return "class-upper";
  if (first_header_cell == "hs_centre_m" || first_header_cell == "hs_center_m") return "class-centre";
  return std::nullopt;
}

ScatterDiagram read_scatter_stated(const std::string& path, const std::optional<std::string>& hs_labels,
                                   const std::string& option, std::vector<std::string>& notes) {
  const auto table = csv::read_file(path);
  const std::string first = table.header.empty() ? std::string() : table.header.front();
  const auto stated = stated_hs_labels(first);
  if (stated && hs_labels && *hs_labels != *stated)
    throw InputError(option, "", fmt::format("{} states {} Hs labels (header '{}'), not {}", path, *stated, first, *hs_labels));
  if (!stated && !hs_labels)
    throw InputError(path, "header", fmt::format("first cell '{}' does not state whether the Hs labels are class centres or "
                                                 "upper limits (hs_centre_m or hs_upper_m); give {} class-centre or "
                                                 "class-upper", first, option));
  return scatter_from_table(table, stated ? *stated : *hs_labels, notes);
}

namespace {

// A chain the job engine can use has one stationary distribution: a reducible chain (say an
// identity matrix) has no climate to start a job from.
void require_stationary(const Eigen::MatrixXd& p, const std::string& path) {
  try {
    (void)stationary_distribution(p);
  } catch (const std::domain_error& e) {
    throw InputError(path, "", std::string(e.what()) + ": some states never lead to the others, so the chain has no "
                                   "one climate to start a job from");
  }
}

}  // namespace

Climate read_climate(const std::string& folder) {
  namespace fs = std::filesystem;
  const std::string manifest = (fs::path(folder) / "climate.toml").string();
  if (!fs::exists(manifest)) throw InputError(manifest, "", "no climate manifest (a climate is a folder with climate.toml)");
  const auto toml = TomlTable::read_file(manifest);
  toml.check_keys({"name", "description", "source", "time_step_h", "states", "transition_matrix", "persistence", "scatter",
                   "monthly_transition_matrices", "state_series", "series"});
  Climate c;
  c.folder = folder;
  c.name = toml.string("name");
  c.description = toml.optional_string("description").value_or("");
  c.source = toml.optional_string("source").value_or("");
  const auto dt = toml.optional_number("time_step_h");
  // A minute to a month: outside that a chain step is a unit mistake (docs/formats/climate.md).
  if (dt && !(*dt >= 1.0 / 60.0 && *dt <= 744.0))
    throw InputError(manifest, "field time_step_h", fmt::format("{:g} h is outside 1/60 .. 744 h (a minute to a month)", *dt));

  if (auto states = toml.optional_table("states")) {
    states->check_keys({"file"});
    const std::string path = states->resolve(states->string("file"));
    c.states = read_states(path, c.frequency);
    if (c.frequency) {
      const double sum = c.frequency->sum();
      if (std::abs(sum - 1.0) > 0.002)
        throw InputError(path, "column frequency", fmt::format("frequencies of occurrence sum to {:.6g}, expected 1 within 0.002", sum));
      if (sum != 1.0) {
        *c.frequency /= sum;
        if (std::abs(sum - 1.0) > 1e-12) c.notes.push_back(fmt::format("{}: frequencies summed to {:.6g}; rescaled to 1", path, sum));
      }
    }
  }
  const auto matrix = toml.optional_table("transition_matrix");
  const auto persistence = toml.optional_table("persistence");
  if (matrix && persistence)
    throw InputError(manifest, "", "give either [transition_matrix] or [persistence], not both");
  if ((matrix || persistence) && c.states.empty())
    throw InputError(manifest, "field states", "a chain needs the sea states: add [states] file = \"states.csv\"");
  if ((matrix || persistence) && !dt)
    throw InputError(manifest, "field time_step_h", "missing: the time step of the chain must be explicit (hours)");
  if (matrix) {
    matrix->check_keys({"file"});
    const std::string path = matrix->resolve(matrix->string("file"));
    const Eigen::MatrixXd p = read_transition_matrix(path);
    if (static_cast<std::size_t>(p.rows()) != c.states.size())
      throw InputError(path, "", fmt::format("the matrix has {} states, the states file {}", p.rows(), c.states.size()));
    c.chain = MarkovChain{*dt, checked_row_stochastic(p, path, c.notes)};
    require_stationary(c.chain->transition, path);
    c.chain_origin = "transition matrix " + path;
  }
  if (persistence) {
    persistence->check_keys({"file"});
    const std::string path = persistence->resolve(persistence->string("file"));
    if (!c.frequency)
      throw InputError(manifest, "field states", "persistence needs the frequencies of occurrence: add a 'frequency' column to the states file");
    const Eigen::VectorXd flux = read_persistence(path, *c.frequency, *dt);
    c.chain = rothkopf_chain(*c.frequency, flux, *dt, path);
    c.chain_origin = "Rothkopf's tri-diagonal chain from frequencies and persistence " + path;
  }
  if (auto monthly = toml.optional_table("monthly_transition_matrices")) {
    monthly->check_keys({"file"});
    const std::string path = monthly->resolve(monthly->string("file"));
    if (c.states.empty())
      throw InputError(manifest, "field states", "monthly matrices need the sea states: add [states] file = \"states.csv\"");
    if (!dt) throw InputError(manifest, "field time_step_h", "missing: the time step of the chains must be explicit (hours)");
    auto matrices = read_monthly_transition_matrices(path);
    MonthlyChains chains;
    chains.time_step_h = *dt;
    chains.origin = "monthly transition matrices " + path;
    (void)steps_per_year(*dt, path);
    for (std::size_t m = 0; m < 12; ++m) {
      if (static_cast<std::size_t>(matrices[m].rows()) != c.states.size())
        throw InputError(path, "", fmt::format("the matrices have {} states, the states file {}", matrices[m].rows(), c.states.size()));
      chains.transition[m] = checked_row_stochastic(matrices[m], fmt::format("{} (month {})", path, m + 1), c.notes);
      require_stationary(chains.transition[m], fmt::format("{} (month {})", path, m + 1));
    }
    c.monthly = std::move(chains);
  }
  if (auto history = toml.optional_table("state_series")) {
    history->check_keys({"file"});
    c.state_series_file = history->resolve(history->string("file"));
    if (!fs::exists(c.state_series_file)) throw InputError(c.state_series_file, "", "state series file not found");
  }
  if (auto series = toml.optional_table("series")) {
    series->check_keys({"file"});
    c.series_file = series->resolve(series->string("file"));
    if (!fs::exists(c.series_file)) throw InputError(c.series_file, "", "series file not found");
    if (!c.chain) throw InputError(manifest, "field series", "a series climate needs its chain as well ([transition_matrix])");
  }
  if (auto scatter = toml.optional_table("scatter")) {
    scatter->check_keys({"file", "hs_labels"});
    c.scatter = read_scatter(scatter->resolve(scatter->string("file")),
                             scatter->optional_string("hs_labels").value_or("class-centre"), c.notes);
  }
  if (!c.chain && !c.scatter)
    throw InputError(manifest, "", "a climate needs [transition_matrix], [persistence] or [scatter]");
  return c;
}

}  // namespace workability::climate
