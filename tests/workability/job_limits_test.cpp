// Job limits (docs/method.md, "Job limits"): where the limiting-Hs curve meets a chain
// climate's Tz(Hs) relation, the limit at every step's Tz of a series, and limiting_hs.csv
// read back as a table.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "climate/io/series_reader.hpp"
#include "core/error.hpp"
#include "jobs/job_weather.hpp"
#include "metocean_fixtures.hpp"
#include "test_support.hpp"
#include "workability/job_limits.hpp"

using namespace workability;
using namespace workability::jobs;
using namespace workability::climate::series;
using workability::test::read_nora3;

namespace {

// States 0-1, 1-2, 2-3, 3+ m with Tz 4, 5, 6, 7 s: the relation Tz = 3.5 + Hs between 0.5 and 3.5 m.
std::vector<climate::SeaStateClass> four_states() {
  std::vector<climate::SeaStateClass> s;
  for (int k = 0; k < 4; ++k) {
    climate::SeaStateClass c;
    c.label = std::to_string(k + 1);
    c.hs_lower_m = k;
    c.hs_upper_m = k < 3 ? k + 1.0 : std::numeric_limits<double>::infinity();
    c.tz_s = 4.0 + k;
    s.push_back(c);
  }
  return s;
}

// A one-heading set table Hlim(T) = a + b T (stop) and r times that (resume) at `periods`.
operability::LimitTable linear_table(double a, double b, double r, const std::vector<double>& periods) {
  operability::LimitTable t;
  t.criteria = {"all"};
  t.status_reason = {""};
  t.heading_rad = {std::numbers::pi};
  t.period_s = periods;
  for (double p : periods) {
    t.stop_hs_m.push_back(a + b * p);
    t.resume_hs_m.push_back(r * (a + b * p));
    t.status.push_back(operability::CellStatus::ok);
  }
  t.energy_outside_raos.assign(periods.size(), 0.0);
  return t;
}

}  // namespace

TEST(JobLimits, CrossingOfALinearLimitCurveWithTheClimatesTzRelation) {
  const auto states = four_states();
  const auto periods = operability::job_limit_periods(states);
  ASSERT_EQ(periods.size(), 13u);  // 4 Tz and 3 between each pair
  EXPECT_DOUBLE_EQ(periods[1], 4.25);
  // Hlim = 0.5 T: on Tz = 3.5 + H, H = 0.5 (3.5 + H) gives H = 3.5 m (at the top state's Hs):
  // the closed form, with Tz 7 s there.
  auto j = operability::job_limit_on_states(linear_table(0.0, 0.5, 0.8, periods), 0, states, "states.csv");
  EXPECT_NEAR(j.stop_hs_m, 3.5, 1e-12);
  EXPECT_NEAR(j.stop_tz_s, 7.0, 1e-12);
  // Resume 0.8 x 0.5 T: H = 0.4 (3.5 + H), H = 1.4 / 0.6.
  EXPECT_NEAR(j.resume_hs_m, 1.4 / 0.6, 1e-12);
  EXPECT_NEAR(j.resume_tz_s, 3.5 + 1.4 / 0.6, 1e-12);
  // Hlim = 3 - 0.2 T: H = 3 - 0.2 (3.5 + H) gives H = 2.3 / 1.2.
  j = operability::job_limit_on_states(linear_table(3.0, -0.2, 1.0, periods), 0, states, "states.csv");
  EXPECT_NEAR(j.stop_hs_m, 2.3 / 1.2, 1e-12);
  // Below the first state's Hs the relation holds Tz 4 s: Hlim = 0.3 m there is the limit.
  j = operability::job_limit_on_states(linear_table(0.3, 0.0, 1.0, periods), 0, states, "states.csv");
  EXPECT_NEAR(j.stop_hs_m, 0.3, 1e-12);
  EXPECT_NEAR(j.stop_tz_s, 4.0, 1e-12);
  // Above the top state's Hs Tz stays 7 s: Hlim = 9 m is the limit.
  j = operability::job_limit_on_states(linear_table(9.0, 0.0, 1.0, periods), 0, states, "states.csv");
  EXPECT_NEAR(j.stop_hs_m, 9.0, 1e-12);
  // A state without Tz is refused naming the file and state.
  auto bad = states;
  bad[2].tz_s.reset();
  const auto message = test::input_error_message(
      [&] { (void)operability::job_limit_on_states(linear_table(0.0, 0.5, 1.0, periods), 0, bad, "states.csv"); });
  EXPECT_EQ(message, "states.csv: state 3, column tz_s: a job limit needs a representative Tz per sea state");
}

TEST(JobLimits, LimitTableReadBackNeedsACompleteGridAndTheHeadingAsked) {
  const auto dir = test::temporary_folder("limit_table_reader");
  const std::string header = "heading_deg,tz_s,criterion,limiting_hs_m,resume_limiting_hs_m,status,governing_criterion\n";
  const auto good = test::write_file(dir / "good.csv", header + "180,4,roll,2,1.8,ok,\n180,4,all,2,1.8,ok,roll\n"
                                                                 "180,6,all,2.5,2.2,ok,roll\n90,4,all,1,0.9,ok,roll\n"
                                                                 "90,6,all,,,not evaluated: no criterion evaluated,\n").string();
  const auto t = operability::read_limit_table(good);
  ASSERT_EQ(t.heading_rad.size(), 2u);
  ASSERT_EQ(t.period_s, (std::vector<double>{4.0, 6.0}));
  const std::size_t ih = operability::heading_index(t, 180.0, good);
  EXPECT_DOUBLE_EQ(t.set_stop_hs_m(ih, 1), 2.5);
  EXPECT_DOUBLE_EQ(t.set_resume_hs_m(ih, 0), 1.8);
  EXPECT_TRUE(std::isinf(t.set_stop_hs_m(operability::heading_index(t, 90.0, good), 1)));
  EXPECT_EQ(test::input_error_message([&] { (void)operability::heading_index(t, 135.0, good); }),
            good + ": column heading_deg: no heading 135 deg in the table (it has 90, 180)");
  const auto holey = test::write_file(dir / "holey.csv", header + "180,4,all,2,1.8,ok,roll\n180,6,all,2.5,2.2,ok,roll\n"
                                                                  "90,4,all,1,0.9,ok,roll\n").string();
  EXPECT_EQ(test::input_error_message([&] { (void)operability::read_limit_table(holey); }),
            holey + ": incomplete grid: 2 headings x 2 periods need 4 rows for criterion 'all', the file has 3");
}

TEST(JobLimits, TzDependentLimitsPerStepFromALimitTable) {
  WORKABILITY_REQUIRE_SHARED(test::nora3_file);
  const TimeSeries s = read_nora3();
  // Hlim(Tz) = 0.3 Tz [m] (stop) and 0.25 Tz (resume) on 1..12 s, heading 180 deg.
  const auto dir = test::temporary_folder("tz_limit_table");
  std::string text = "heading_deg,tz_s,criterion,limiting_hs_m,resume_limiting_hs_m,status,governing_criterion\n";
  for (int k = 2; k <= 24; ++k) {
    const double t = 0.5 * k;
    text += fmt::format("180,{},heave,{},{},ok,\n180,{},all,{},{},ok,heave\n", t, 0.3 * t, 0.25 * t, t, 0.3 * t, 0.25 * t);
  }
  const auto path = test::write_file(dir / "limiting_hs.csv", text).string();
  const auto table = operability::read_limit_table(path);
  const auto limits = operability::step_limits(table, operability::heading_index(table, 180.0, path), s, path);
  SeriesWeatherOptions o;
  o.source = "nora3";
  const auto w = weather_from_series(s, limits.stop_hs_m, limits.resume_hs_m, o);
  std::size_t valid = 0, workable = 0, resumable = 0, chain_resume = 0;
  for (std::size_t t = 0; t < s.size(); ++t) {
    if (!s.hs_m[t] || !s.tz_s[t]) continue;
    ++valid;
    EXPECT_NEAR(limits.stop_hs_m[t], 0.3 * *s.tz_s[t], 1e-12);
    workable += *s.hs_m[t] < 0.3 * *s.tz_s[t];
    resumable += *s.hs_m[t] < 0.25 * *s.tz_s[t];
  }
  for (const auto& seg : w.history->segments)
    for (const int state : seg.states) chain_resume += w.resume_workable[static_cast<std::size_t>(state)];
  EXPECT_DOUBLE_EQ(w.workable_fraction, static_cast<double>(workable) / static_cast<double>(valid));
  EXPECT_EQ(chain_resume, resumable);
  // A table that does not cover the series' periods is refused, naming the table and the time.
  std::string narrow = "heading_deg,tz_s,criterion,limiting_hs_m,resume_limiting_hs_m,status,governing_criterion\n"
                       "180,5,all,1.5,1.5,ok,heave\n180,6,all,1.6,1.6,ok,heave\n";
  const auto narrow_path = test::write_file(dir / "narrow.csv", narrow).string();
  const auto message = test::input_error_message(
      [&] { (void)operability::step_limits(operability::read_limit_table(narrow_path), 0, s, narrow_path); });
  EXPECT_NE(message.find("narrow.csv: column tz_s: the series has Tz"), std::string::npos) << message;
  EXPECT_NE(message.find("outside the table's periods 5..6 s"), std::string::npos) << message;
}

