// Limits at a berth (docs/mooring.md, "Limits at a berth"): on a linear system (first order,
// taut linear lines) the peak-to-peak surge grows in proportion to Hs with the same phases, so the
// limiting Hs is the limit over the surge of a 1 m sea: the bisection must find it; and the
// table is one the job engine reads back.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "hydro/io/wamit.hpp"
#include "mooring/berth_limits.hpp"
#include "mooring/moored_run.hpp"
#include "mooring_test_support.hpp"
#include "test_support.hpp"

namespace mooring = workability::mooring;
namespace hydro = workability::hydro;

TEST(BerthLimits, LinearSurgeLimitIsTheLimitOverTheUnitSeasSurge) {
  WORKABILITY_REQUIRE_SHARED("hydro/wamit-tanker/tanker.1");
  const auto db = hydro::read_wamit((workability::test::shared_data() / "hydro/wamit-tanker/tanker").string());
  const mooring::Berth berth = mooring::test::four_line_berth(5e6);
  mooring::BerthCriteria c;
  c.max_surge_peak_to_peak_m = 0.3;
  mooring::BerthLimitRequest r;
  r.tz_s = {6.0, 8.0};
  r.headings_rad = {std::numbers::pi};
  r.duration_s = 1800.0;
  r.second_order = false;
  r.hs_max_m = 6.0;
  r.tolerance_m = 0.005;
  const mooring::BerthLimits limits = mooring::berth_limiting_hs(db, berth, c, r);
  ASSERT_EQ(limits.cells.size(), 2u);
  ASSERT_EQ(limits.headings_deg.size(), 1u);
  EXPECT_DOUBLE_EQ(limits.headings_deg[0], 180.0);
  for (const auto& cell : limits.cells) {
    mooring::MooredSeaState sea;
    sea.hs_m = 1.0;
    sea.tp_s = 1.4049 * cell.tz_s;
    sea.heading_rad = r.headings_rad[0];
    sea.duration_s = r.duration_s;
    sea.second_order = false;
    const auto run = mooring::run_moored(db, berth, sea, 0.5);
    const double unit_p2p = run.statistics[0].max - run.statistics[0].min;
    const double expected = 0.3 / unit_p2p;
    std::printf("berth limit at Tz %.0f s: %.4f m by bisection, %.4f m = 0.3 m / %.4f m (surge peak to peak in Hs 1 m)\n",
                cell.tz_s, cell.all_hs_m, expected, unit_p2p);
    EXPECT_NEAR(cell.all_hs_m, expected, 0.005 + 0.01 * expected);
    EXPECT_EQ(cell.governing, "surge_peak_to_peak");
  }
  // The table has limiting_hs.csv's columns and an "all" row per period (what the job engine
  // reads: the command-line test cli.berth_limits_then_jobs runs it through `jobs --limits`).
  const std::string csv = mooring::format_berth_limiting_hs_csv(limits);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "heading_deg,tz_s,criterion,limiting_hs_m,resume_limiting_hs_m,status,governing_criterion");
  EXPECT_NE(csv.find("180.0,6.00,all,"), std::string::npos);
  EXPECT_NE(csv.find("180.0,8.00,all,"), std::string::npos);
}

TEST(BerthLimits, Sea21MotionCriteriaOverHeadingsWithTheInterpolationCheck) {
  // The same linear system: the characteristic surge (2 sqrt(2) std) and the characteristic roll
  // grow in proportion to Hs, so each limit is the criterion over the value in a 1 m sea, at
  // every heading; the midpoint's limit is a run of its own.
  WORKABILITY_REQUIRE_SHARED("hydro/wamit-tanker/tanker.1");
  const auto db = hydro::read_wamit((workability::test::shared_data() / "hydro/wamit-tanker/tanker").string());
  const mooring::Berth berth = mooring::test::four_line_berth(5e6);
  mooring::BerthCriteria c;
  c.motions.push_back({"surge", 0, workability::waves::Statistic::characteristic, 0.3});
  c.motions.push_back({"roll", 3, workability::waves::Statistic::characteristic, 2.0 * std::numbers::pi / 180.0});
  mooring::BerthLimitRequest r;
  r.tz_s = {6.0, 8.0};
  r.headings_rad = {std::numbers::pi, 0.75 * std::numbers::pi};
  r.duration_s = 1200.0;
  r.second_order = false;
  r.hs_max_m = 8.0;
  r.tolerance_m = 0.005;
  r.check_interpolation = true;
  const mooring::BerthLimits limits = mooring::berth_limiting_hs(db, berth, c, r);
  ASSERT_EQ(limits.cells.size(), 4u);
  ASSERT_EQ(limits.checks.size(), 2u);
  EXPECT_EQ(limits.criterion_names, (std::vector<std::string>{"surge", "roll"}));
  auto unit_values = [&](double heading, double tz) {
    mooring::MooredSeaState sea;
    sea.hs_m = 1.0;
    sea.tp_s = 1.4049 * tz;
    sea.heading_rad = heading;
    sea.duration_s = r.duration_s;
    sea.second_order = false;
    const auto run = mooring::run_moored(db, berth, sea, 0.5);
    return std::pair{2.0 * std::sqrt(2.0) * run.statistics[0].std, 2.0 * std::sqrt(2.0) * run.statistics[3].std};
  };
  for (const auto& cell : limits.cells) {
    const auto [surge, roll_deg] = unit_values(cell.heading_deg * std::numbers::pi / 180.0, cell.tz_s);
    const double expected[2] = {std::min(8.0, 0.3 / surge), std::min(8.0, 2.0 / roll_deg)};
    std::printf("heading %.0f deg, Tz %.0f s: surge %.4f m (%.4f expected), roll %.4f m (%.4f expected); governing %s\n",
                cell.heading_deg, cell.tz_s, cell.limiting_hs_m[0], expected[0], cell.limiting_hs_m[1], expected[1],
                cell.governing.c_str());
    for (int i = 0; i < 2; ++i) EXPECT_NEAR(cell.limiting_hs_m[i], expected[i], 0.006 + 0.01 * expected[i]) << i;
  }
  for (std::size_t h = 0; h < limits.checks.size(); ++h) {
    const auto& ch = limits.checks[h];
    EXPECT_DOUBLE_EQ(ch.tz_s, 7.0);
    // The interpolation the job engine makes: the mean of the same heading's Tz 6 and 8 s limits.
    EXPECT_DOUBLE_EQ(ch.interpolated_hs_m, 0.5 * (limits.cells[2 * h].all_hs_m + limits.cells[2 * h + 1].all_hs_m));
    EXPECT_DOUBLE_EQ(ch.heading_deg, limits.cells[2 * h].heading_deg);
    const auto [surge, roll_deg] = unit_values(ch.heading_deg * std::numbers::pi / 180.0, 7.0);
    EXPECT_NEAR(ch.direct_hs_m, std::min({8.0, 0.3 / surge, 2.0 / roll_deg}), 0.006 + 0.01 * ch.direct_hs_m);
    std::printf("midpoint Tz 7 s at %.0f deg: direct %.3f m, interpolated %.3f m\n", ch.heading_deg, ch.direct_hs_m,
                ch.interpolated_hs_m);
  }
  const std::string check_csv = mooring::format_interpolation_check_csv(limits);
  EXPECT_EQ(check_csv.substr(0, check_csv.find('\n')),
            "heading_deg,tz_s,direct_limiting_hs_m,interpolated_limiting_hs_m,difference_m");
}
