// Heading policies (workability/heading_policy.hpp; docs/method.md, "Heading policy"): the best
// heading's limits are the envelope, so its workability is at least every heading's; the
// geographic policy's relative heading and limits against cases worked by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "workability/heading_policy.hpp"
#include "workability/scatter_workability.hpp"

using namespace workability;

namespace {

constexpr double deg = std::numbers::pi / 180.0;

// Two criteria ("roll", "heave") at the given headings [deg] and periods; limit(ih, ip, ic).
template <class F>
operability::LimitTable table_of(const std::vector<double>& headings_deg, const std::vector<double>& periods, F limit) {
  operability::LimitTable t;
  t.criteria = {"roll", "heave"};
  t.status_reason = {"", ""};
  for (double h : headings_deg) t.heading_rad.push_back(h * deg);
  t.period_s = periods;
  for (std::size_t ih = 0; ih < headings_deg.size(); ++ih)
    for (std::size_t ip = 0; ip < periods.size(); ++ip)
      for (std::size_t ic = 0; ic < 2; ++ic) {
        t.stop_hs_m.push_back(limit(ih, ip, ic));
        t.resume_hs_m.push_back(0.8 * limit(ih, ip, ic));
        t.status.push_back(operability::CellStatus::ok);
      }
  t.energy_outside_raos.assign(periods.size(), 0.0);
  return t;
}

}  // namespace

TEST(HeadingPolicy, BestIsTheEnvelopeAndItsWorkabilityIsAtLeastEveryHeadings) {
  // Head seas limit by heave at short periods, beam seas by roll at long ones: neither heading
  // is best everywhere.
  const std::vector<double> periods{4, 6, 8, 10};
  const auto t = table_of({180, 90}, periods, [](std::size_t ih, std::size_t ip, std::size_t ic) {
    const double p = 4.0 + 2.0 * static_cast<double>(ip);
    if (ih == 0) return ic == 0 ? 5.0 : 0.3 * p;     // head: heave 1.2 .. 3 m
    return ic == 0 ? 4.5 - 0.3 * p : 6.0;            // beam: roll 3.3 .. 1.5 m
  });
  const auto best = operability::best_heading_limits(t);
  ASSERT_EQ(best.table.heading_rad.size(), 1u);
  for (std::size_t ip = 0; ip < periods.size(); ++ip) {
    EXPECT_DOUBLE_EQ(best.table.set_stop_hs_m(0, ip), std::max(t.set_stop_hs_m(0, ip), t.set_stop_hs_m(1, ip)));
    EXPECT_DOUBLE_EQ(best.table.set_resume_hs_m(0, ip), std::max(t.set_resume_hs_m(0, ip), t.set_resume_hs_m(1, ip)));
  }
  EXPECT_EQ(best.stop_heading, (std::vector<std::size_t>{1, 1, 0, 0}));  // beam 3.3, 2.7; head 2.4, 3.0
  EXPECT_EQ(best.table.criteria[best.table.governing(0, 0)], "roll");
  EXPECT_EQ(best.table.criteria[best.table.governing(0, 3)], "heave");

  // A scatter of 1 m classes 0..5 m at the four periods, uniform.
  climate::ScatterDiagram s;
  for (int i = 0; i < 5; ++i) {
    s.hs_lower_m.push_back(i);
    s.hs_upper_m.push_back(i + 1.0);
    s.hs_centre_m.push_back(i + 0.5);
  }
  for (double p : periods) {
    s.tz_lower_s.push_back(p - 1);
    s.tz_upper_s.push_back(p + 1);
    s.tz_centre_s.push_back(p);
  }
  s.probability = Eigen::MatrixXd::Constant(5, 4, 1.0 / 20.0);
  const auto fixed = operability::scatter_workability(t, s, 2);
  const double w = operability::scatter_workability(best.table, s, 2).front();
  for (double f : fixed) EXPECT_GE(w, f);
  // By hand: workable classes (upper edge <= limit) at 4, 6, 8, 10 s: 3, 2, 2, 3 of 5.
  EXPECT_NEAR(w, (3 + 2 + 2 + 3) / 20.0, 1e-12);
  EXPECT_GT(w, *std::max_element(fixed.begin(), fixed.end()));
  // Shares of the workable probability: beam governs 4 and 6 s (3 + 2 cells), head 8 and 10 s (2 + 3).
  const auto share = operability::best_heading_shares(best, 2, s);
  EXPECT_NEAR(share[0], 0.5, 1e-12);
  EXPECT_NEAR(share[1], 0.5, 1e-12);
}

TEST(HeadingPolicy, RelativeWaveHeadingFollowsTheConventionsOfTheProject) {
  // Vessel heading north: waves from north are head seas, from east (starboard) beam seas from
  // starboard (90 deg), from south following seas; from west beam seas, folded to 90 deg.
  EXPECT_NEAR(operability::relative_wave_heading_rad(0, 0) / deg, 180.0, 1e-9);
  EXPECT_NEAR(operability::relative_wave_heading_rad(90, 0) / deg, 90.0, 1e-9);
  EXPECT_NEAR(operability::relative_wave_heading_rad(180, 0) / deg, 0.0, 1e-9);
  EXPECT_NEAR(operability::relative_wave_heading_rad(270, 0) / deg, 90.0, 1e-9);
  // Vessel heading 045: waves from 090 come 45 deg off the starboard bow: bow-quartering.
  EXPECT_NEAR(operability::relative_wave_heading_rad(90, 45) / deg, 135.0, 1e-9);
  EXPECT_NEAR(operability::relative_wave_heading_rad(350, 10) / deg, 160.0, 1e-9);
}

TEST(HeadingPolicy, GeographicLimitsFollowTheWaveDirectionStepByStep) {
  // Limits 1 m in beam seas, 3 m in head seas at every Tz, none between 0 and 90 deg given:
  // headings 0 (2 m), 90 (1 m), 180 (3 m).
  const auto t = table_of({0, 90, 180}, {4, 10}, [](std::size_t ih, std::size_t, std::size_t ic) {
    const double v[3] = {2.0, 1.0, 3.0};
    return ic == 0 ? v[ih] : 10.0;
  });
  climate::series::TimeSeries s;
  const std::vector<std::optional<double>> from{0.0, 90.0, 45.0, 270.0, std::nullopt, 135.0};
  for (std::size_t k = 0; k < from.size(); ++k) {
    s.hs_m.push_back(1.0);
    s.tz_s.push_back(6.0);
  }
  s.direction_deg = from;
  const auto g = operability::geographic_step_limits(t, s, 0.0, "table");
  // Relative headings by hand: 180, 90, 135, 90, (none), 45 deg; limits linear between headings.
  const std::vector<double> expected_heading{180, 90, 135, 90, NAN, 45};
  const std::vector<double> expected_stop{3.0, 1.0, 2.0, 1.0, NAN, 1.5};
  for (std::size_t k = 0; k < from.size(); ++k) {
    if (std::isnan(expected_stop[k])) {
      EXPECT_TRUE(std::isnan(g.limits.stop_hs_m[k])) << k;
      EXPECT_TRUE(std::isnan(g.relative_heading_rad[k])) << k;
      continue;
    }
    EXPECT_NEAR(g.relative_heading_rad[k] / deg, expected_heading[k], 1e-9) << k;
    EXPECT_NEAR(g.limits.stop_hs_m[k], expected_stop[k], 1e-12) << k;
    EXPECT_NEAR(g.limits.resume_hs_m[k], 0.8 * expected_stop[k], 1e-12) << k;
  }
  // The same vessel heading east: waves from north now come from port, beam seas.
  const auto east = operability::geographic_step_limits(t, s, 90.0, "table");
  EXPECT_NEAR(east.limits.stop_hs_m[0], 1.0, 1e-12);
  EXPECT_NEAR(east.limits.stop_hs_m[1], 3.0, 1e-12);
}

TEST(HeadingPolicy, GeographicRefusesRelativeHeadingsOutsideTheTable) {
  const auto t = table_of({90, 180}, {4, 10}, [](std::size_t, std::size_t, std::size_t) { return 2.0; });
  climate::series::TimeSeries s;
  s.hs_m = {1.0};
  s.tz_s = {6.0};
  s.direction_deg = {std::optional<double>(180.0)};  // following seas: 0 deg, not evaluated
  EXPECT_THROW((void)operability::geographic_step_limits(t, s, 0.0, "table"), InputError);
}

TEST(HeadingPolicy, ParsesItsNamesAndRefusesOthers) {
  EXPECT_EQ(operability::parse_heading_policy("best", "f", "w"), operability::HeadingPolicy::best);
  EXPECT_EQ(operability::parse_heading_policy("geographic", "f", "w"), operability::HeadingPolicy::geographic);
  EXPECT_THROW((void)operability::parse_heading_policy("weathervane", "f", "w"), InputError);
}
