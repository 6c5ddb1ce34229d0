// The shipped default study (reports/default.toml) ranks its vessels by job durations at their
// own limits: rows differ wherever the job limits differ, and a higher limit never gives a
// longer job (docs/method.md, "Job limits").
#include <gtest/gtest.h>

#include <cmath>

#include <fmt/format.h>

#include "climate/io/series_climate.hpp"
#include "climate/io/series_reader.hpp"
#include "study/run_study.hpp"
#include "metocean_fixtures.hpp"
#include "test_support.hpp"

using namespace workability;

TEST(DefaultStudy, JobDurationsFollowEachVesselsOwnLimit) {
  const auto spec = study::read_study((test::source_dir() / "reports/default.toml").string());
  const auto result = study::run_study(spec, Progress{true});
  struct Row {
    std::string name;
    double stop = 0, resume = 0, mean = 0, p90 = 0;
  };
  std::vector<Row> rows;
  for (const auto& v : result.vessels)
    for (const auto& hj : v.jobs) {
      ASSERT_FALSE(hj.runs.empty());
      ASSERT_FALSE(hj.unlimited);
      const auto& run = hj.runs.front();
      rows.push_back({v.name + " " + std::to_string(hj.heading_rad), hj.limit.stop_hs_m, hj.limit.resume_hs_m, run.mean_h,
                      jobs::quantile_h(run.distribution, 0.9)});
    }
  ASSERT_EQ(rows.size(), 9u);
  std::size_t distinct_pairs = 0;
  for (const auto& a : rows)
    for (const auto& b : rows) {
      if (a.stop >= b.stop && a.resume >= b.resume) {
        EXPECT_LE(a.mean, b.mean * (1.0 + 1e-12)) << a.name << " has the higher limits but the longer job than " << b.name;
        EXPECT_LE(a.p90, b.p90) << a.name << " vs " << b.name;
      }
      if (std::abs(a.stop - b.stop) > 1e-6) {
        ++distinct_pairs;
        EXPECT_NE(a.mean, b.mean) << a.name << " and " << b.name << " have different limits but the same mean";
      }
    }
  // The three vessels' limits differ (moonpool and motions govern differently per heading).
  EXPECT_GT(distinct_pairs, 0u);
}

// A study on a series climate: every step's limit at its own Tz, start months, exact and replay.
TEST(SeriesStudy, JobsOnANora3SeriesClimateByStartMonthExactAndReplay) {
  WORKABILITY_REQUIRE_SHARED(test::nora3_file);
  using namespace workability::climate::series;
  const TimeSeries s = test::read_nora3();
  SeriesClimateOptions o;
  o.name = "nora3-2h";
  o.class_limits_m = {0.0, 1.0, 2.0, 3.0};
  o.monthly = true;
  o.time_step_s = 7200;
  const auto dir = test::temporary_folder("series_study");
  for (const auto& [file, text] : series_climate_files(estimate_series_climate(s, o)))
    test::write_file(dir / "climate" / file, text);
  const auto study_file = test::write_file(
      dir / "study.toml",
      fmt::format("name = 'series'\ncriteria = '{0}/criteria/marin-dsv.toml'\nheadings_deg = [180, 90]\n"
                  "[[vessel]]\nname = 'dsv-110'\nfolder = '{0}/vessels/dsv-110'\n"
                  "[job]\nclimate = 'climate'\nhours = 120\nmethod = 'exact+replay'\nstart_month = [1, 7]\n",
                  test::source_dir().string()));
  const auto spec = study::read_study(study_file.string());
  const auto result = study::run_study(spec, Progress{true});
  ASSERT_EQ(result.vessels.size(), 1u);
  const auto& v = result.vessels.front();
  ASSERT_EQ(v.jobs.size(), 2u);
  for (const auto& hj : v.jobs) {
    ASSERT_EQ(hj.runs.size(), 4u);  // 2 start months x (exact, replay)
    EXPECT_EQ(hj.runs[0].start_month, 1u);
    EXPECT_EQ(hj.runs[1].method, jobs::JobMethod::replay);
    EXPECT_EQ(hj.runs[3].start_month, 7u);
    // The summer job is shorter than the winter job, by both methods.
    EXPECT_LT(hj.runs[2].mean_h, hj.runs[0].mean_h);
    EXPECT_LT(hj.runs[3].mean_h, hj.runs[1].mean_h);
    EXPECT_GT(hj.weather.workable_fraction, 0.0);
    EXPECT_LT(hj.weather.workable_fraction, 1.0);
  }
  // The heading whose limit meets the climate's Tz(Hs) relation higher has more workable steps
  // and the shorter job (the moonpool governs in head seas at these short periods).
  const auto& a = v.jobs[0];
  const auto& b = v.jobs[1];
  ASSERT_NE(a.limit.stop_hs_m, b.limit.stop_hs_m);
  const bool a_higher = a.limit.stop_hs_m > b.limit.stop_hs_m;
  EXPECT_EQ(a.weather.workable_fraction > b.weather.workable_fraction, a_higher);
  EXPECT_EQ(a.runs[0].mean_h < b.runs[0].mean_h, a_higher);
}
