// The sweep's tables (report/sweep_report.hpp) on a hand-made result: the long table's policy
// and heading cells, and the per-site summary, which speaks for a vessel's best-heading policy
// when it has one and otherwise picks the fixed heading with the shortest mean.
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "report/sweep_report.hpp"

namespace wk = workability;
using wk::operability::HeadingPolicy;

namespace {

wk::study::SweepRow row(std::size_t vessel, HeadingPolicy policy, double heading_deg, double mean_h, double p90_h) {
  wk::study::SweepRow r;
  r.site = 0;
  r.vessel = vessel;
  r.policy = policy;
  r.heading_deg = heading_deg;
  r.mean_h = mean_h;
  r.p10_h = 0.5 * mean_h;
  r.p50_h = mean_h;
  r.p90_h = p90_h;
  r.job_limit_hs_m = 1.5;
  r.limit_criterion = "roll";
  return r;
}

}  // namespace

TEST(SweepReport, TheSummarySpeaksForTheBestHeadingPolicyAndOtherwiseForTheShortestFixedHeading) {
  const double none = std::numeric_limits<double>::quiet_NaN();
  wk::study::SweepResult r;
  r.site_names = {"kp-1"};
  r.vessel_names = {"fixed-vessel", "turning-vessel"};
  r.rows = {row(0, HeadingPolicy::fixed, 180.0, 300.0, 500.0), row(0, HeadingPolicy::fixed, 150.0, 280.0, 470.0),
            row(1, HeadingPolicy::fixed, 180.0, 260.0, 420.0), row(1, HeadingPolicy::fixed, 150.0, 250.0, 410.0),
            row(1, HeadingPolicy::best, none, 240.0, 400.0)};
  const std::string results = wk::report::format_sweep_results(r, wk::csv::Precision::full);
  EXPECT_NE(results.find("site,vessel,heading_policy,heading_deg,start_month,method,"), std::string::npos) << results;
  EXPECT_NE(results.find("\nkp-1,turning-vessel,best,,all,exact,240"), std::string::npos) << results;
  EXPECT_NE(results.find("\nkp-1,fixed-vessel,fixed,150,all,exact,280"), std::string::npos) << results;
  const std::string sites = wk::report::format_sweep_sites(r, wk::csv::Precision::full);
  EXPECT_NE(sites.find("\nkp-1,fixed-vessel,exact,fixed,150,280,280,470,all,470"), std::string::npos) << sites;
  EXPECT_NE(sites.find("\nkp-1,turning-vessel,exact,best,,240,240,400,all,400"), std::string::npos) << sites;
}
