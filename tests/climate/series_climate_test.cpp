#include <gtest/gtest.h>

#include <cmath>

#include "climate/io/climate_reader.hpp"
#include "climate/io/series_climate.hpp"
#include "climate/sea_state_paths.hpp"
#include "core/error.hpp"
#include "test_support.hpp"

using namespace workability;
using namespace workability::climate;
using namespace workability::climate::series;

namespace {

// Two years of hourly Hs from a 3-state chain (class centres 0.5, 1.5, 2.5 m), Tz 5 s, with a
// 5-hour gap.
TimeSeries synthetic() {
  Eigen::MatrixXd p(3, 3);
  p << 0.9, 0.1, 0.0, 0.2, 0.7, 0.1, 0.0, 0.4, 0.6;
  const auto states = simulate_states(stationary_process(MarkovChain{1.0, p}), 0, 2 * 8760, 4, 0);
  TimeSeries s;
  s.source = "synthetic";
  s.start_s = *parse_utc_time("2001-01-01 00:00");
  s.step_s = 3600;
  for (std::size_t t = 0; t < states.size(); ++t) {
    const bool gap = t >= 1000 && t < 1005;
    s.hs_m.push_back(gap ? std::nullopt : std::optional<double>(0.5 + states[t]));
    s.tz_s.push_back(5.0);
  }
  return s;
}

std::filesystem::path write_folder(const SeriesClimateEstimate& e, const std::string& name) {
  const auto dir = test::temporary_folder(name);
  for (const auto& [file, text] : series_climate_files(e)) test::write_file(dir / file, text);
  return dir;
}

}  // namespace

TEST(SeriesClimate, TheFolderWrittenIsReadBackWithItsChainsScatterAndStateSeries) {
  SeriesClimateOptions o;
  o.name = "synthetic";
  o.class_limits_m = {0.0, 1.0, 2.0};
  o.monthly = true;
  const TimeSeries series = synthetic();
  const SeriesClimateEstimate built = estimate_series_climate(series, o);
  const auto dir = write_folder(built, "series_climate_round_trip");
  const Climate c = read_climate(dir.string());
  // Rows written with 15 decimals need no rescaling; the one note is the scatter's counts
  // being normalised to probabilities.
  ASSERT_EQ(c.notes.size(), 1u);
  EXPECT_NE(c.notes[0].find("occurrences sum to 17515; normalised"), std::string::npos) << c.notes[0];
  ASSERT_TRUE(c.chain);
  EXPECT_LT((c.chain->transition - built.chain.transition).cwiseAbs().maxCoeff(), 1e-14);
  ASSERT_TRUE(c.monthly);
  EXPECT_EQ(c.monthly->time_step_h, 1.0);
  for (std::size_t m = 0; m < 12; ++m)
    EXPECT_LT((c.monthly->transition[m] - built.monthly[m].transition).cwiseAbs().maxCoeff(), 1e-14) << m;
  ASSERT_TRUE(c.scatter);
  EXPECT_NEAR(c.scatter->probability.sum(), 1.0, 1e-12);
  ASSERT_EQ(c.states.size(), 3u);
  EXPECT_TRUE(std::isinf(c.states[2].hs_upper_m));
  const StateSeries back = read_state_series(c.state_series_file, 3, 1.0);
  ASSERT_EQ(back.segments.size(), 2u);  // split at the gap
  EXPECT_EQ(back.segments[1].first_slot, 1005u);
  for (std::size_t g = 0; g < 2; ++g) {
    EXPECT_EQ(back.segments[g].states, built.states.segments[g].states);
    EXPECT_EQ(back.segments[g].months, built.states.segments[g].months);
  }
  // The counted chain recovers the generating matrix (the series is 17,515 transitions long).
  EXPECT_NEAR(c.chain->transition(0, 0), 0.9, 0.02);
}

TEST(SeriesClimate, ResamplingAndTheRothkopfChainGiveAConsistentFolder) {
  SeriesClimateOptions o;
  o.name = "synthetic-3h";
  o.class_limits_m = {0.0, 1.0, 2.0};
  o.time_step_s = 3 * 3600;
  o.chain = ChainEstimator::rothkopf;
  const SeriesClimateEstimate built = estimate_series_climate(synthetic(), o);
  const Climate c = read_climate(write_folder(built, "series_climate_3h").string());
  EXPECT_EQ(c.chain->time_step_h, 3.0);
  EXPECT_FALSE(c.monthly);
  // Rothkopf's chain: tri-diagonal, and its stationary distribution is the data's occupancy.
  EXPECT_EQ(c.chain->transition(0, 2), 0.0);
  EXPECT_EQ(c.chain->transition(2, 0), 0.0);
  ASSERT_TRUE(c.frequency);
  EXPECT_LT((stationary_distribution(c.chain->transition) - *c.frequency).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(SeriesClimate, MonthlyMatricesOutOfOrderAreAnErrorNamingTheLine) {
  const auto dir = test::temporary_folder("monthly_bad");
  std::string text = "month,state,1,2\n";
  for (int m = 1; m <= 12; ++m)
    for (int i = 1; i <= 2; ++i) text += std::to_string(m == 3 && i == 1 ? 4 : m) + "," + std::to_string(i) + ",0.5,0.5\n";
  const auto path = test::write_file(dir / "m.csv", text);
  try {
    (void)read_monthly_transition_matrices(path.string());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path.string() + ": line 6: expected month 3 from-state 1 (months 1..12, states 1..n, in order)");
  }
}

// The Hs label convention of a scatter CSV comes from its header, else from the option, never
// assumed (docs/formats/limits.md, "The scatter diagram's Hs labels").
TEST(ScatterLabels, StatedByTheHeaderOrByTheOptionNeverAssumed) {
  const auto dir = test::temporary_folder("scatter_labels");
  const auto upper = test::write_file(dir / "upper.csv", "hs_upper_m,5.5,6.5\n1,1,1\n2,1,1\n").string();
  const auto plain = test::write_file(dir / "plain.csv", "hs_m\\tz_s,5.5,6.5\n0.5,1,1\n1.5,1,1\n").string();
  std::vector<std::string> notes;
  const ScatterDiagram u = read_scatter_stated(upper, std::nullopt, "--hs-labels", notes);
  EXPECT_DOUBLE_EQ(u.hs_lower_m[1], 1.0);
  EXPECT_DOUBLE_EQ(u.hs_upper_m[1], 2.0);
  const ScatterDiagram c = read_scatter_stated(plain, std::string("class-centre"), "--hs-labels", notes);
  EXPECT_DOUBLE_EQ(c.hs_lower_m[1], 1.0);
  EXPECT_DOUBLE_EQ(c.hs_upper_m[1], 2.0);
  EXPECT_NE(test::input_error_message([&] { (void)read_scatter_stated(plain, std::nullopt, "--hs-labels", notes); })
                .find("plain.csv: header: first cell 'hs_m\\tz_s' does not state"), std::string::npos);
  EXPECT_NE(test::input_error_message([&] { (void)read_scatter_stated(upper, std::string("class-centre"), "--hs-labels", notes); })
                .find("--hs-labels: "), std::string::npos);
  EXPECT_EQ(stated_hs_labels("hs_centre_m"), std::optional<std::string>("class-centre"));
  EXPECT_FALSE(stated_hs_labels("hs_m"));
}
