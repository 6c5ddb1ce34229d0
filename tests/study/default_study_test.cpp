// The shipped default study (reports/default.toml) ranks its vessels by job durations at their
// own limits: rows differ wherever the job limits differ, and a higher limit never gives a
// longer job (docs/method.md, "Job limits").
#include <gtest/gtest.h>

#include <cmath>

#include "study/run_study.hpp"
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
