// The shipped North Sea climate derived from the NORA3 hindcast (docs/formats/climate.md,
// "Shipped climates"): it is regenerated here from the team's series with the options of
// scripts/derive_northsea_nora3.sh and compared table by table, cell by cell, so that the
// shipped derived data cannot drift from the code; and the shipped folder alone is checked for
// what a study needs of it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

#include "climate/io/climate_reader.hpp"
#include "climate/io/series_climate.hpp"
#include "climate/io/series_reader.hpp"
#include "climate/markov_chain.hpp"
#include "core/csv.hpp"
#include "test_support.hpp"

using namespace workability;
using namespace workability::climate;
using namespace workability::climate::series;

namespace {

const char* const nora3_file = "metocean/NORA3_wind_wave_lon1.32_lat53.324_20000101_20001231.csv";

std::filesystem::path shipped_folder() { return test::source_dir() / "climates" / "northsea-nora3-2000"; }

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The derivation's options exactly as scripts/derive_northsea_nora3.sh gives them (the test
// checks that the script holds each of these "option value" pairs).
const std::vector<std::pair<std::string, std::string>> script_options{
    {"--hs-column", "hs"},       {"--tz-column", "tm2"},     {"--tp-column", "tp"},
    {"--dt", "2h"},              {"--resample", "block-mean"},
    {"--classes", "0,0.5,1,1.5,2,2.5,3,3.5,4"},
    {"--chain", "full"},         {"--scatter-period", "tz"},
    {"--scatter-hs-classes", "0,0.5,1,1.5,2,2.5,3,3.5,4,5"},
    {"--scatter-period-classes", "1,2,3,4,5,6,7,8,9,10"},
    {"--name", "northsea-nora3-2000"}};

std::string option(const std::string& name) {
  for (const auto& [k, v] : script_options)
    if (k == name) return v;
  ADD_FAILURE() << "no option " << name;
  return {};
}

// Two CSV tables cell by cell: the same header and comments, the same rows, numbers within a
// relative 1e-9 (the writer gives 10 significant digits, probabilities 15 decimals: only a last
// digit may move with another libm), other cells exactly.
void expect_same_table(const std::string& name, const std::string& shipped, const std::string& regenerated) {
  const auto a = csv::parse(shipped, "shipped " + name);
  const auto b = csv::parse(regenerated, "regenerated " + name);
  EXPECT_EQ(a.comments, b.comments) << name;
  ASSERT_EQ(a.header, b.header) << name;
  ASSERT_EQ(a.rows.size(), b.rows.size()) << name;
  for (std::size_t r = 0; r < a.rows.size(); ++r)
    for (std::size_t c = 0; c < a.header.size(); ++c) {
      const std::string& x = a.rows[r].cells[c];
      const std::string& y = b.rows[r].cells[c];
      const auto vx = csv::to_number(x), vy = csv::to_number(y);
      if (vx && vy)
        EXPECT_NEAR(*vx, *vy, 1e-9 * std::max(1.0, std::abs(*vy)) + 1e-12) << name << " line " << a.rows[r].line << " column " << a.header[c];
      else
        EXPECT_EQ(x, y) << name << " line " << a.rows[r].line << " column " << a.header[c];
    }
}

}  // namespace

TEST(ShippedClimate, NorthSeaNora3RegeneratesCellByCellFromTheSharedSeries) {
  WORKABILITY_REQUIRE_SHARED(nora3_file);
  const std::string script = test::read_file(test::source_dir() / "scripts" / "derive_northsea_nora3.sh");
  for (const auto& [k, v] : script_options) EXPECT_NE(script.find(k + " " + v), std::string::npos) << "script lacks " << k << " " << v;
  for (const char* flag : {"--monthly", "--no-series", nora3_file}) EXPECT_NE(script.find(flag), std::string::npos) << flag;

  SeriesReadOptions read;
  read.columns.hs = option("--hs-column");
  read.columns.tz = option("--tz-column");
  read.columns.tp = option("--tp-column");
  TimeSeries series = read_csv_series((test::shared_data() / nora3_file).string(), read);
  // The script runs from the repository root and names the file relative to it; climate.toml
  // records the path as given.
  series.source = std::string("../shared/data/") + nora3_file;
  SeriesClimateOptions o;
  o.name = option("--name");
  o.time_step_s = 7200;
  o.resample = parse_resample_rule(option("--resample"), "test", "");
  o.class_limits_m = parse_class_limits(option("--classes"), "test", "");
  o.chain = parse_chain_estimator(option("--chain"), "test", "");
  o.monthly = true;
  o.scatter_period = PeriodKind::tz;
  o.scatter_hs_edges_m = csv::parse_number_list(option("--scatter-hs-classes"), "test");
  o.scatter_period_edges_s = csv::parse_number_list(option("--scatter-period-classes"), "test");
  o.write_series = false;
  o.provenance = "read as csv with Hs 'hs', Tz 'tm2', Tp 'tp'";  // as cmd_climate_from_series words it
  const SeriesClimateEstimate estimate = estimate_series_climate(series, o);
  const auto files = series_climate_files(estimate);

  // The same files, no more and no fewer: besides them only what OutputFolder adds.
  std::set<std::string> shipped_names, regenerated_names;
  for (const auto& entry : std::filesystem::directory_iterator(shipped_folder())) {
    const std::string n = entry.path().filename().string();
    if (n != "notes.txt" && n != ".workability-output") shipped_names.insert(n);
  }
  for (const auto& f : files) regenerated_names.insert(f.first);
  EXPECT_EQ(shipped_names, regenerated_names);
  EXPECT_EQ(shipped_names.count("series.csv") + shipped_names.count("state_series.csv"), 0U);

  for (const auto& [name, text] : files) {
    if (!std::filesystem::exists(shipped_folder() / name)) continue;
    const std::string shipped = test::read_file(shipped_folder() / name);
    if (name != "climate.toml") {
      expect_same_table(name, shipped, text);
      continue;
    }
    // climate.toml line by line; `source` carries the script's --source-note before "derived
    // from" and the generated provenance after it.
    const auto a = lines_of(shipped), b = lines_of(text);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (b[i].rfind("source = \"", 0) == 0) {
        const std::string generated = b[i].substr(std::string("source = \"").size());
        ASSERT_GE(a[i].size(), generated.size());
        EXPECT_EQ(a[i].substr(a[i].size() - generated.size()), generated);
        EXPECT_NE(a[i].find("; derived from " + generated), std::string::npos);
        for (const char* must : {"MET Norway", "NORA3", "southern North Sea", "2000-01-01", "2000-12-31",
                                 "workability climate-from-series", "units"})
          EXPECT_NE(a[i].find(must), std::string::npos) << must;
      } else {
        EXPECT_EQ(a[i], b[i]);
      }
    }
  }
  // notes.txt: the derivation's notes (pooled monthly rows among them), in order.
  EXPECT_EQ(lines_of(test::read_file(shipped_folder() / "notes.txt")), estimate.notes);
}

TEST(ShippedClimate, NorthSeaNora3IsStudyReadyWithoutTheSeries) {
  const Climate c = read_climate(shipped_folder().string());
  EXPECT_EQ(c.name, "northsea-nora3-2000");
  EXPECT_TRUE(c.state_series_file.empty());
  ASSERT_TRUE(c.chain);
  EXPECT_DOUBLE_EQ(c.chain->time_step_h, 2.0);
  ASSERT_TRUE(c.monthly);
  ASSERT_TRUE(c.scatter);
  const ScatterDiagram& s = *c.scatter;

  // The scatter counts every 2 h step of the year 2000 (8784 h, no gaps, every Tz within the
  // 1..10 s classes); read as probabilities they sum to one within the 0.002 that
  // docs/formats/climate.md allows the states' frequencies.
  const auto raw = csv::read_file((shipped_folder() / "scatter.csv").string());
  double count = 0.0;
  for (const auto& row : raw.rows)
    for (std::size_t j = 1; j < raw.header.size(); ++j) count += raw.number(row, j);
  EXPECT_EQ(count, 4392.0);
  EXPECT_NEAR(s.probability.sum(), 1.0, 0.002);
  ASSERT_EQ(s.hs_upper_m.size(), 9U);
  EXPECT_DOUBLE_EQ(s.hs_upper_m.front(), 0.5);
  EXPECT_DOUBLE_EQ(s.hs_upper_m.back(), 5.0);
  EXPECT_DOUBLE_EQ(s.tz_centre_s.front(), 1.5);
  EXPECT_DOUBLE_EQ(s.tz_lower_s.front(), 1.0);
  EXPECT_DOUBLE_EQ(s.tz_upper_s.back(), 10.0);

  // Every state has a representative Tz, and Tz grows with Hs (a wind-sea site).
  ASSERT_EQ(c.states.size(), 9U);
  for (std::size_t i = 0; i < c.states.size(); ++i) {
    ASSERT_TRUE(c.states[i].tz_s) << "state " << i + 1;
    EXPECT_GT(*c.states[i].tz_s, 0.0);
    if (i > 0) {
      EXPECT_GT(*c.states[i].tz_s, *c.states[i - 1].tz_s) << "state " << i + 1;
    }
  }

  // The chain's stationary distribution against the scatter's Hs marginal, class by class (the
  // states' classes are the scatter's rows, the top state 4+ m being the row 4..5 m). Both are
  // counted from the same 4392 steps of one gap-free run: the scatter counts every step, the
  // chain's rows the N = 4391 from-steps of a transition. For counts from one run the from-step
  // occupancy f satisfies f P = f + (e_last - e_first) / N, so pi - f = (e_last - e_first) Z / N
  // with Z = (I - P + 1 pi)^-1 the chain's fundamental matrix, at most 2 max|Z| / N in each
  // class; the marginal differs from f by at most 1 / N. That bound, (2 max|Z| + 1) / N, is the
  // tolerance: it follows from the chain itself (Z grows with the weather's memory), and it must
  // stay small (under 0.01) for the comparison to mean anything; an estimator error (a transposed
  // matrix, rows counted from another year) moves classes by several per cent.
  const Eigen::MatrixXd& p = c.chain->transition;
  const Eigen::VectorXd pi = stationary_distribution(p);
  const auto n = p.rows();
  const Eigen::MatrixXd z =
      (Eigen::MatrixXd::Identity(n, n) - p + Eigen::VectorXd::Ones(n) * pi.transpose()).inverse();
  const double transitions = count - 1.0;
  const double tolerance = (2.0 * z.cwiseAbs().maxCoeff() + 1.0) / transitions;
  EXPECT_LT(tolerance, 0.01);
  for (std::size_t i = 0; i < c.states.size(); ++i) {
    EXPECT_DOUBLE_EQ(c.states[i].hs_lower_m, s.hs_lower_m[i]);
    const double marginal = s.probability.row(static_cast<Eigen::Index>(i)).sum();
    EXPECT_NEAR(pi(static_cast<Eigen::Index>(i)), marginal, tolerance) << "state " << i + 1;
  }
  std::cout << "stationary vs scatter marginal: tolerance " << tolerance << ", largest difference "
            << (pi - s.probability.rowwise().sum()).cwiseAbs().maxCoeff() << "\n";
  EXPECT_GT(pi(1), 0.3);  // 0.5..1 m is the most common class (37 % of the steps)
}
