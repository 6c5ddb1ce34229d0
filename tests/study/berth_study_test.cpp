// A berthed vessel in a study (docs/mooring.md, "A moored vessel in a study"): the container
// ship on nylon lines and on steel wires with nylon tails, on a small grid; the stiffer lines hold
// the ship better, so the limits and the job move with the berth; and what the time-domain grid
// cannot answer is refused.
#include <gtest/gtest.h>

#include <cmath>

#include <fmt/format.h>

#include "core/error.hpp"
#include "study/berthed_vessel.hpp"
#include "study/run_study.hpp"
#include "test_support.hpp"

using namespace workability;

namespace {
std::string berth_study(const std::string& extra_study, const std::string& extra_vessel) {
  return fmt::format(
      "name = 'berth'\ncriteria = '{0}/criteria/sea21-container.toml'\nheadings_deg = [150]\n{1}"
      "[moored]\ntz_s = [4.0, 6.0]\nhs_m = [0.5, 1.0]\nduration_h = 0.1\ncheck_points = 1\n"
      "[[vessel]]\nname = 'nylon'\nfolder = '{0}/vessels/container-294'\nberth = '{0}/berths/container-nylon.toml'\n{2}"
      "[[vessel]]\nname = 'steel'\nfolder = '{0}/vessels/container-294'\nberth = '{0}/berths/container-nylon-steel.toml'\n"
      "[job]\nclimate = '{0}/climates/northsea-nora3-2000'\nhours = 12\npenalty = 'none'\nmethod = 'exact'\n",
      test::source_dir().string(), extra_study, extra_vessel);
}
}  // namespace

TEST(BerthStudy, StifferLinesRaiseTheLimitsAndShortenTheJob) {
  const auto dir = test::temporary_folder("berth_study");
  const auto f = test::write_file(dir / "berth.toml", berth_study("[spectrum]\nshape = 'pierson-moskowitz'\n", ""));
  const auto r = study::run_study(study::read_study(f.string()), Progress{true});
  ASSERT_EQ(r.vessels.size(), 2u);
  const auto& nylon = *r.vessels[0].job_limits;
  const auto& steel = *r.vessels[1].job_limits;
  ASSERT_EQ(nylon.period_s, steel.period_s);
  // At 5 s and beyond the nylon lines let the ship surge more: a lower limit, somewhere lower.
  double lower = 0.0;
  for (std::size_t ip = 0; ip < nylon.period_s.size(); ++ip)
    if (nylon.period_s[ip] >= 5.0) lower = std::max(lower, steel.set_stop_hs_m(0, ip) - nylon.set_stop_hs_m(0, ip));
  EXPECT_GT(lower, 0.05);
  ASSERT_FALSE(r.vessels[0].jobs.empty());
  ASSERT_FALSE(r.vessels[0].jobs.front().runs.empty());
  EXPECT_GT(r.vessels[0].jobs.front().runs.front().mean_h, r.vessels[1].jobs.front().runs.front().mean_h);
  bool grid_note = false, check_note = false;
  for (const auto& n : r.vessels[0].notes) {
    grid_note = grid_note || n.find("moored grid at container-nylon: 4 runs") != std::string::npos;
    check_note = check_note || n.find("% of a criterion's limit") != std::string::npos;
  }
  EXPECT_TRUE(grid_note);
  EXPECT_TRUE(check_note);
}

TEST(BerthStudy, WhatTheGridCannotAnswerIsRefused) {
  const auto dir = test::temporary_folder("berth_study_bad");
  // JONSWAP: the grid is of Pierson-Moskowitz seas.
  const auto j = test::write_file(dir / "j.toml", berth_study("[spectrum]\nshape = 'jonswap'\n", ""));
  EXPECT_THROW((void)study::read_study(j.string()), InputError);
  // A geographic heading policy: a berthed ship does not turn.
  const auto g = test::write_file(dir / "g.toml", berth_study("", "heading_policy = 'geographic'\nvessel_heading_deg = 10\n"));
  EXPECT_THROW((void)study::read_study(g.string()), InputError);
  // A water depth: a berthed vessel lies in its berth's.
  const auto d = test::write_file(dir / "d.toml", berth_study("", "water_depth_m = 20\n"));
  EXPECT_THROW((void)study::read_study(d.string()), InputError);
  // The default grid spans the study's periods in steps of at most 1 s.
  EXPECT_EQ(study::default_moored_periods({3.0, 7.5, 5.0}), (std::vector<double>{3.0, 3.9, 4.8, 5.7, 6.6, 7.5}));
}

TEST(BerthStudy, AShortCrestedGridRunsAndSaysSo) {
  // cos-2s about 150 deg: the grid's runs are short-crested (the ship's database on 0..180 deg),
  // and the notes say so.
  const auto dir = test::temporary_folder("berth_study_spread");
  const auto spread = test::write_file(
      dir / "s.toml", berth_study("[spectrum]\nshape = 'pierson-moskowitz'\nspreading = 'cos-2s'\nspreading_exponent = 2\n", ""));
  const auto r = study::run_study(study::read_study(spread.string()), Progress{true});
  bool said = false;
  for (const auto& n : r.vessels[0].notes) said = said || n.find("short-crested, cos-2s with exponent 2") != std::string::npos;
  EXPECT_TRUE(said);
  ASSERT_TRUE(r.vessels[0].job_limits.has_value());
  EXPECT_FALSE(r.vessels[0].jobs.empty());
}
