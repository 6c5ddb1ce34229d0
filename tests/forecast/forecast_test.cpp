// Operability forecasts (docs/forecast.md) on a hand-made table whose values are known in
// closed form: heave 0.5 m per metre of Hs everywhere (stop 2 m: reached at Hs = 4 m), roll
// 0.5 / 2.0 / 0.5 deg per metre at 0 / 90 / 180 deg (stop 5 deg: Hs = 2.5 m in beam seas).
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "core/content_digest.hpp"
#include "forecast/forecast.hpp"
#include "forecast/forecast_files.hpp"
#include "forecast/forecast_run.hpp"
#include "study/response_table_run.hpp"
#include "hand_table.hpp"
#include "test_support.hpp"
#include "waves/spectrum.hpp"
#include "workability/io/response_table_csv.hpp"

namespace wk = workability;
namespace fc = workability::forecast;
using wk::operability::ResponseTable;

namespace {
constexpr double deg = std::numbers::pi / 180.0;

using workability::test::hand_table;

std::vector<fc::ForecastSeaState> head_sea_forecast(const std::vector<double>& hs, double tz = 7.0) {
  std::vector<fc::ForecastSeaState> out;
  for (std::size_t i = 0; i < hs.size(); ++i) {
    fc::ForecastSeaState s;
    s.time_s = 946684800 + static_cast<std::int64_t>(i) * 3600;  // 2000-01-01 00:00 UTC
    s.hs_m = hs[i];
    s.tz_s = tz;
    s.wave_from_deg = 0.0;  // from the north, onto a vessel heading north: head seas
    out.push_back(s);
  }
  return out;
}

fc::ForecastSettings heading_north(double alpha) {
  fc::ForecastSettings s;
  s.heading.heading_deg_true = 0.0;
  s.alpha = fc::constant_alpha(alpha);
  return s;
}

std::vector<fc::StepStatus> statuses(const fc::ForecastRun& run) {
  std::vector<fc::StepStatus> out;
  for (const auto& s : run.steps) out.push_back(s.status);
  return out;
}
}  // namespace

TEST(ForecastWindows, RunsOfGoStepsOfAHandMadeSeries) {
  //                         0      1     2     3      4     5     6     7
  const std::vector<bool> go{false, true, true, false, true, true, true, false};
  const auto w = fc::workable_windows(go, 1000, 3600);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0].first_step, 1u);
  EXPECT_EQ(w[0].steps, 2u);
  EXPECT_EQ(w[0].start_s, 1000 + 3600);
  EXPECT_EQ(w[0].end_s, 1000 + 3 * 3600);  // a step stands for the hour it starts
  EXPECT_DOUBLE_EQ(w[1].length_h(), 3.0);
  EXPECT_TRUE(fc::workable_windows({false, false}, 0, 3600).empty());
  const auto all = fc::workable_windows({true, true, true}, 0, 1800);
  ASSERT_EQ(all.size(), 1u);
  EXPECT_DOUBLE_EQ(all[0].length_h(), 1.5);
}

TEST(ForecastOperability, GoNoGoAndWindowsFollowTheClosedFormLimits) {
  const ResponseTable t = hand_table();
  // Head seas: heave governs (Hs / 4 against roll's Hs / 10); Hs 4.5 m lies above the table.
  const auto sea = head_sea_forecast({1.0, 2.0, 3.5, 3.0, 4.5, 1.0});
  const fc::ForecastRun full = fc::forecast_operability(t, sea, 3600, heading_north(1.0));
  using S = fc::StepStatus;
  EXPECT_EQ(statuses(full), (std::vector<S>{S::go, S::go, S::go, S::go, S::outside_table, S::go}));
  EXPECT_NEAR(full.steps[2].value[0], 1.75, 1e-12);
  EXPECT_NEAR(full.steps[2].utilisation[0], 1.75 / 2.0, 1e-12);
  EXPECT_NEAR(full.steps[2].utilisation[1], 3.5 * 0.5 / 5.0, 1e-12);
  EXPECT_EQ(full.steps[2].governing, 0);
  EXPECT_NE(full.steps[4].reason.find("Hs 4.50 m above the table's largest 4 m"), std::string::npos) << full.steps[4].reason;
  EXPECT_TRUE(std::isnan(full.steps[4].utilisation[0]));  // nothing extrapolated
  EXPECT_EQ(fc::workable_windows(full).size(), 2u);

  // alpha 0.8: heave's stop limit becomes 1.6 m, Hs 3.2 m.
  const fc::ForecastRun reduced = fc::forecast_operability(t, sea, 3600, heading_north(0.8));
  EXPECT_EQ(statuses(reduced), (std::vector<S>{S::go, S::go, S::no_go, S::go, S::outside_table, S::go}));
  EXPECT_NEAR(reduced.steps[2].utilisation[0], 1.75 / 1.6, 1e-12);
  const auto w = fc::workable_windows(reduced);
  ASSERT_EQ(w.size(), 3u);
  EXPECT_EQ(w[1].first_step, 3u);
  EXPECT_EQ(w[1].steps, 1u);
}

TEST(ForecastOperability, BeamSeasFromTheVesselsHeadingMakeRollGovern) {
  const ResponseTable t = hand_table();
  auto sea = head_sea_forecast({2.0, 3.0});
  for (auto& s : sea) s.wave_from_deg = 270.0;  // from the west onto a vessel heading north: beam seas from port
  const fc::ForecastRun run = fc::forecast_operability(t, sea, 3600, heading_north(1.0));
  EXPECT_NEAR(run.steps[0].relative_heading_deg, 90.0, 1e-9);
  EXPECT_EQ(run.steps[0].governing, 1);
  EXPECT_NEAR(run.steps[0].utilisation[1], 2.0 * 2.0 / 5.0, 1e-12);
  EXPECT_EQ(run.steps[0].status, fc::StepStatus::go);
  EXPECT_EQ(run.steps[1].status, fc::StepStatus::no_go);  // roll 6 deg > 5 deg
  EXPECT_NE(run.steps[1].reason.find("roll"), std::string::npos);

  // Halfway between 90 and 180 deg (waves from 45 deg off the bow, relative 135 deg) the roll
  // per metre is the mean of 2.0 and 0.5.
  fc::ForecastSettings fixed;
  fixed.heading.relative_deg = 135.0;
  const fc::ForecastRun mid = fc::forecast_operability(t, head_sea_forecast({2.0}), 3600, fixed);
  EXPECT_NEAR(mid.steps[0].value[1], 1.25 * 2.0 * deg, 1e-12);
}

TEST(ForecastOperability, MissingValuesAndPeriodsOutsideTheTableAreReportedPerStep) {
  const ResponseTable t = hand_table();
  auto sea = head_sea_forecast({1.0, 1.0, 1.0, 1.0});
  sea[1].hs_m.reset();
  sea[2].tz_s = 12.0;  // above the table's 10 s
  sea[3].wave_from_deg.reset();
  const fc::ForecastRun run = fc::forecast_operability(t, sea, 3600, heading_north(1.0));
  using S = fc::StepStatus;
  EXPECT_EQ(statuses(run), (std::vector<S>{S::go, S::missing_value, S::outside_table, S::missing_value}));
  EXPECT_EQ(run.steps[1].reason, "no Hs");
  EXPECT_NE(run.steps[2].reason.find("Tz 12.00 s outside the table's 6..10 s"), std::string::npos) << run.steps[2].reason;
  EXPECT_EQ(run.steps[3].reason, "no wave direction");
  // The notes count them: nothing is dropped silently.
  bool counted = false;
  for (const auto& n : run.notes) counted = counted || n.find("1 of 4 steps lie outside") != std::string::npos;
  EXPECT_TRUE(counted);
}

TEST(ForecastOperability, APeakPeriodIsConvertedThroughTheTablesSpectrum) {
  const ResponseTable t = hand_table();  // Pierson-Moskowitz, on Tz
  auto sea = head_sea_forecast({1.0});
  sea[0].tz_s.reset();
  sea[0].tp_s = 10.0;
  const fc::ForecastRun run = fc::forecast_operability(t, sea, 3600, heading_north(1.0));
  EXPECT_NEAR(run.steps[0].period_s, 10.0 * wk::waves::tz_over_tp(1.0), 1e-12);
  EXPECT_NEAR(run.steps[0].period_s, 7.118, 2e-3);  // DNV-RP-C205: Tz = 0.7118 Tp for gamma = 1
}

TEST(ForecastOperability, AlphaByLeadTimeIsInterpolatedAndMustCoverTheForecast) {
  const auto dir = wk::test::temporary_folder("forecast_alpha");
  const auto file = wk::test::write_file(dir / "alpha.csv", "lead_time_h,alpha\n0,1.0\n2,0.8\n4,0.6\n");
  const fc::AlphaRule rule = fc::read_alpha_table(file.string());
  EXPECT_NEAR(*rule.at(1.0), 0.9, 1e-12);
  EXPECT_NEAR(*rule.at(3.0), 0.7, 1e-12);
  EXPECT_FALSE(rule.at(4.5).has_value());
  fc::ForecastSettings s = heading_north(1.0);
  s.alpha = rule;
  const fc::ForecastRun run = fc::forecast_operability(hand_table(), head_sea_forecast({3.0, 3.0, 3.0, 3.0, 3.0}), 3600, s);
  // Heave 1.5 m against 2 m x alpha: go while alpha >= 0.75, i.e. up to 2.5 h of lead time.
  using S = fc::StepStatus;
  EXPECT_EQ(statuses(run), (std::vector<S>{S::go, S::go, S::go, S::no_go, S::no_go}));
  EXPECT_NEAR(run.steps[3].alpha, 0.7, 1e-12);
  // Six steps reach 5 h of lead time, beyond the table: refused at once.
  const std::string message = wk::test::input_error_message(
      [&] { (void)fc::forecast_operability(hand_table(), head_sea_forecast({1, 1, 1, 1, 1, 1}), 3600, s); });
  EXPECT_NE(message.find("reach 5 h"), std::string::npos) << message;
  wk::test::write_file(dir / "bad.csv", "lead_time_h,alpha\n0,1.0\n2,1.2\n");
  EXPECT_NE(wk::test::input_error_message([&] { (void)fc::read_alpha_table((dir / "bad.csv").string()); }).find("line 3, column alpha"),
            std::string::npos);
}

TEST(ForecastOperability, WindowStepsFitWhereTheirWholeReferencePeriodIsWithinTheirOwnAlpha) {
  const ResponseTable t = hand_table();
  //                                   0    1    2    3    4    5    6
  const auto sea = head_sea_forecast({1.0, 3.0, 1.0, 1.0, 1.0, 3.9, 1.0});
  const fc::ForecastRun run = fc::forecast_operability(t, sea, 3600, heading_north(1.0));
  const auto windows = fc::workable_windows(run);
  ASSERT_EQ(windows.size(), 1u);  // every step is a go at alpha 1
  wk::operations::Operation op;
  op.name = "test";
  wk::operations::OperationStep lift;
  lift.name = "lift";
  lift.kind = wk::operations::StepKind::window;
  lift.hours = 2.0;
  lift.contingency_h = 1.0;
  lift.alpha = 0.7;  // heave stop 1.4 m: Hs <= 2.8 m
  op.steps.push_back(lift);
  std::vector<std::string> notes;
  auto fits = fc::window_step_fits(run, windows, op, notes);
  ASSERT_EQ(fits.size(), 1u);
  ASSERT_TRUE(fits[0].earliest_start_s[0].has_value());
  EXPECT_EQ(*fits[0].earliest_start_s[0], sea[2].time_s);  // steps 2, 3, 4: the first three in a row
  // Its own Hs limit as well: 0.7 x 1.2 m = 0.84 m, below every step.
  op.steps[0].limit_hs_m = 1.2;
  fits = fc::window_step_fits(run, windows, op, notes);
  EXPECT_FALSE(fits[0].earliest_start_s[0].has_value());
  const std::string csv = fc::format_windows_csv(windows, fits);
  // The window reaches the forecast's end: open, and the notes say the lift may fit later.
  EXPECT_EQ(csv, "window,start_utc,end_utc,length_h,steps,open_end,lift_earliest_start_utc\n1,2000-01-01 00:00,2000-01-01 07:00,7,7,yes,\n");
  EXPECT_NE(notes.back().find("it may fit when the window goes on"), std::string::npos) << notes.back();
}

TEST(ForecastTable, ReadBackEqualsTheTableWritten) {
  const ResponseTable t = hand_table();
  const auto dir = wk::test::temporary_folder("forecast_table_roundtrip");
  wk::operability::TableProvenance p;
  p.vessel = "hand";
  p.criteria_file = "hand.toml";
  p.vessel_digest = "1";
  p.criteria_digest = "2";
  wk::test::write_file(dir / "response_table.csv", wk::operability::format_response_table_csv(t));
  wk::test::write_file(dir / "manifest.toml", wk::operability::format_table_manifest(t, p));
  const auto stored = wk::operability::read_response_table(dir.string());
  ASSERT_EQ(stored.table.value.size(), t.value.size());
  for (std::size_t i = 0; i < t.value.size(); ++i) EXPECT_NEAR(stored.table.value[i], t.value[i], 1e-6 * t.value[i]);
  EXPECT_EQ(stored.table.criteria, t.criteria);
  EXPECT_EQ(stored.table.units, t.units);
  EXPECT_NEAR(stored.table.heading_rad[1], t.heading_rad[1], 1e-12);
  EXPECT_EQ(stored.provenance.criteria_digest, "2");
  EXPECT_NEAR(*stored.table.at(1, 135 * deg, 7.0, 2.0), 1.25 * 2.0 * deg, 1e-6);
}

TEST(ForecastTable, AnIncompleteDuplicatedOrOffGridTableIsRefused) {
  const ResponseTable t = hand_table();
  wk::operability::TableProvenance p;
  const std::string csv = wk::operability::format_response_table_csv(t);
  const std::string manifest = wk::operability::format_table_manifest(t, p);
  const auto refuse = [&](const std::string& name, const std::string& table_csv, const std::string& table_manifest) {
    const auto dir = wk::test::temporary_folder("forecast_table_" + name);
    wk::test::write_file(dir / "response_table.csv", table_csv);
    wk::test::write_file(dir / "manifest.toml", table_manifest);
    return wk::test::input_error_message([&] { (void)wk::operability::read_response_table(dir.string()); });
  };
  const std::size_t last_line = csv.rfind('\n', csv.size() - 2);
  EXPECT_NE(refuse("incomplete", csv.substr(0, last_line + 1), manifest).find("values in 35 of the 36 sea states"), std::string::npos);
  const std::string first_row = csv.substr(csv.find('\n') + 1, csv.find('\n', csv.find('\n') + 1) - csv.find('\n'));
  EXPECT_NE(refuse("duplicate", csv + first_row, manifest).find("a second row"), std::string::npos);
  std::string off = csv;
  off.replace(off.find("\n0,6,"), 5, "\n0,7,");
  EXPECT_NE(refuse("off_grid", off, manifest).find("not a value of the manifest's grid"), std::string::npos);
  std::string big = manifest;
  std::string many = "headings_deg = [";
  for (int i = 0; i < 37; ++i) many += std::to_string(i) + (i < 36 ? ", " : "]");
  big.replace(big.find("headings_deg = [0, 90, 180]"), std::string("headings_deg = [0, 90, 180]").size(), many);
  EXPECT_NE(refuse("too_many", csv, big).find("37 values; a table has 1 to 36"), std::string::npos);
}

TEST(ForecastTable, ATableBuiltFromOtherCriteriaIsRefused) {
  const auto dir = wk::test::temporary_folder("forecast_digest");
  const auto criteria = wk::test::write_file(dir / "criteria.toml", "# one set\n");
  wk::operability::StoredTable stored;
  stored.folder = "table";
  stored.provenance.criteria_file = "criteria.toml";
  stored.provenance.criteria_digest = wk::content_digest(criteria.string());
  std::vector<std::string> notes;
  fc::check_table_inputs(stored, std::nullopt, criteria.string(), notes);  // the same file: accepted
  EXPECT_EQ(notes.size(), 1u);  // the vessel was not checked, and the notes say so
  wk::test::write_file(criteria, "# another set\n");
  const std::string message = wk::test::input_error_message([&] { fc::check_table_inputs(stored, std::nullopt, criteria.string(), notes); });
  EXPECT_NE(message.find("build the table again"), std::string::npos) << message;
}

TEST(ForecastTable, AWrittenTableOfDsv80ReadsBackAsItsDirectEvaluation) {
  // tests/forecast/data/small_table was written by
  //   workability response-table --vessel vessels/dsv-80 --criteria criteria/marin-dsv-motions.toml
  //     --headings 90,180 --tz 6,8 --hs 1,2 --check-points 0
  // Read back, its values (in the criteria file's units in the CSV, SI here) are the ones the
  // table's evaluator gives now, to the CSV's 6 significant digits (regenerate it with the command
  // above when the vessel or the criteria change).
  const auto stored = wk::operability::read_response_table((wk::test::source_dir() / "tests/forecast/data/small_table").string());
  wk::study::ResponseTableRequest r;
  r.vessel.path = (wk::test::source_dir() / "vessels/dsv-80").string();
  r.vessel.name = "dsv-80";
  r.criteria_file = (wk::test::source_dir() / "criteria/marin-dsv-motions.toml").string();
  r.heading_rad = {90 * deg, 180 * deg};
  r.period_s = {6.0, 8.0};
  r.hs_m = {1.0, 2.0};
  r.check_points = 0;
  const auto direct = wk::study::build_response_table(r, wk::Progress{true});
  ASSERT_EQ(stored.table.criteria, direct.table.criteria);
  ASSERT_EQ(stored.table.value.size(), direct.table.value.size());
  for (std::size_t i = 0; i < direct.table.value.size(); ++i)
    EXPECT_NEAR(stored.table.value[i], direct.table.value[i], 6e-6 * direct.table.value[i]) << i;
  EXPECT_EQ(stored.table.units[1], "deg");
  EXPECT_NEAR(stored.table.unit_to_si[1], deg, 1e-12);  // pitch in degrees in the file, radians inside
}

TEST(ForecastOperability, ACalmStepIsAGoAndAnIssueTimeAfterTheFirstStepIsRefused) {
  const ResponseTable t = hand_table();
  auto sea = head_sea_forecast({0.0, 1.0});
  sea[0].tz_s.reset();  // a calm hour needs no period
  const fc::ForecastRun run = fc::forecast_operability(t, sea, 3600, heading_north(1.0));
  EXPECT_EQ(run.steps[0].status, fc::StepStatus::go);
  EXPECT_EQ(run.steps[0].value[0], 0.0);
  EXPECT_EQ(run.steps[0].governing, -1);
  fc::ForecastSettings late = heading_north(1.0);
  late.issue_time_s = sea[1].time_s;
  EXPECT_NE(wk::test::input_error_message([&] { (void)fc::forecast_operability(t, sea, 3600, late); }).find("is after the forecast's first step"),
            std::string::npos);
  fc::ForecastSettings early = heading_north(1.0);
  early.issue_time_s = sea[0].time_s - 6 * 3600;
  EXPECT_DOUBLE_EQ(fc::forecast_operability(t, sea, 3600, early).steps[1].lead_h, 7.0);
}

TEST(ForecastOperability, ATableOverTheWholeCircleKeepsPortAndStarboardApart) {
  // A berthed ship's table: waves from the sea side (90 deg) move it, from the quay side
  // (270 deg) far less.
  ResponseTable t;
  t.heading_rad = {0.0, 90 * deg, 180 * deg, 270 * deg, 360 * deg};
  t.period_s = {6.0, 10.0};
  t.hs_m = {1.0, 2.0};
  t.criteria = {"sway"};
  t.units = {"m"};
  t.unit_to_si = {1.0};
  t.stop_limit = {1.0};
  t.value.assign(5 * 2 * 2, 0.0);
  const double per_m[5] = {0.1, 0.6, 0.1, 0.2, 0.1};
  for (std::size_t ih = 0; ih < 5; ++ih)
    for (std::size_t ip = 0; ip < 2; ++ip)
      for (std::size_t is = 0; is < 2; ++is) t.value[t.index(ih, ip, is, 0)] = per_m[ih] * t.hs_m[is];
  auto sea = head_sea_forecast({1.0, 1.0});
  sea[0].wave_from_deg = 90.0;   // onto a vessel heading north: from starboard, beta 90
  sea[1].wave_from_deg = 270.0;  // from port, beta 270
  const fc::ForecastRun run = fc::forecast_operability(t, sea, 3600, heading_north(1.0));
  EXPECT_NEAR(run.steps[0].relative_heading_deg, 90.0, 1e-9);
  EXPECT_NEAR(run.steps[1].relative_heading_deg, 270.0, 1e-9);
  EXPECT_NEAR(run.steps[0].value[0], 0.6, 1e-12);
  EXPECT_NEAR(run.steps[1].value[0], 0.2, 1e-12);
  // A table on 0..180 folds them together (and says so).
  const fc::ForecastRun folded = fc::forecast_operability(hand_table(), sea, 3600, heading_north(1.0));
  EXPECT_NEAR(folded.steps[1].relative_heading_deg, 90.0, 1e-9);
  EXPECT_NE(folded.notes.front().find("folded"), std::string::npos);
}

TEST(ForecastOperability, ATzForecastOnATpTableIsConvertedTheOtherWay) {
  ResponseTable t = hand_table();
  t.period_kind = wk::waves::PeriodKind::tp;
  t.period_s = {8.0, 10.0, 14.0};
  const fc::ForecastRun run = fc::forecast_operability(t, head_sea_forecast({1.0}, 7.118), 3600, heading_north(1.0));
  EXPECT_NEAR(run.steps[0].period_s, 7.118 / wk::waves::tz_over_tp(1.0), 1e-12);
  EXPECT_NEAR(run.steps[0].period_s, 10.0, 2e-3);
}

TEST(ForecastRun, StartAndHoursCutTheSeriesAndAreRefusedBeyondIt) {
  const auto dir = wk::test::temporary_folder("forecast_run_cut");
  wk::test::write_file(dir / "f.csv",
                       "time,hs_m,tp_s,wave_from_deg\n2000-01-01 00:00,1.0,9,0\n2000-01-01 01:00,1.5,9,0\n"
                       "2000-01-01 02:00,1.2,9,0\n2000-01-01 03:00,1.1,9,0\n");
  fc::ForecastRequest r;
  r.table_folder = (wk::test::source_dir() / "tests/forecast/data/small_table").string();
  r.forecast_file = (dir / "f.csv").string();
  r.read.columns.hs = "hs_m";
  r.read.columns.tp = "tp_s";
  r.read.columns.direction = "wave_from_deg";
  r.settings.heading.heading_deg_true = 0.0;
  r.start_s = *wk::climate::series::parse_utc_time("2000-01-01 01:00");
  r.hours = 2.0;
  const auto out = fc::run_forecast(r, wk::Progress{true});
  ASSERT_EQ(out.run.steps.size(), 2u);
  EXPECT_EQ(out.run.steps[0].time_s, *r.start_s);
  EXPECT_DOUBLE_EQ(out.run.steps[0].hs_m, 1.5);
  r.hours = 1e23;  // far beyond the series, never wrapped round to "all"
  EXPECT_NE(wk::test::input_error_message([&] { (void)fc::run_forecast(r, wk::Progress{true}); }).find("runs past the forecast's last step"),
            std::string::npos);
  r.hours = 1.5;
  EXPECT_NE(wk::test::input_error_message([&] { (void)fc::run_forecast(r, wk::Progress{true}); }).find("not a whole number"),
            std::string::npos);
  r.hours.reset();
  r.start_s = *wk::climate::series::parse_utc_time("2000-01-01 01:30");
  EXPECT_NE(wk::test::input_error_message([&] { (void)fc::run_forecast(r, wk::Progress{true}); }).find("is not a time step of the forecast"),
            std::string::npos);
}

TEST(ForecastTable, AManifestWithDuplicateNamesAnUnknownKeyOrNoValuesIsRefused) {
  const ResponseTable t = hand_table();
  wk::operability::TableProvenance p;
  const std::string csv = wk::operability::format_response_table_csv(t);
  const std::string manifest = wk::operability::format_table_manifest(t, p);
  const auto refuse = [&](const std::string& name, const std::string& table_csv, const std::string& table_manifest) {
    const auto dir = wk::test::temporary_folder("forecast_manifest_" + name);
    wk::test::write_file(dir / "response_table.csv", table_csv);
    wk::test::write_file(dir / "manifest.toml", table_manifest);
    return wk::test::input_error_message([&] { (void)wk::operability::read_response_table(dir.string()); });
  };
  std::string twice = manifest;
  twice.replace(twice.find("[\"heave\", \"roll\"]"), 17, "[\"heave\", \"heave\"]");
  EXPECT_NE(refuse("twice", csv, twice).find("named twice"), std::string::npos);
  EXPECT_NE(refuse("unknown", csv, "colour = \"red\"\n" + manifest).find("colour"), std::string::npos);
  EXPECT_NE(refuse("empty", csv.substr(0, csv.find('\n') + 1), manifest).find("the table holds no values"), std::string::npos);
  std::string jonswap = manifest;
  jonswap.replace(jonswap.find("\"pierson-moskowitz\""), 19, "\"jonswap\"");
  EXPECT_NE(refuse("jonswap_without_gamma", csv, jonswap).find("gamma"), std::string::npos);
}
