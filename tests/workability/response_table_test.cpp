// Look-up tables of criterion values (src/workability/response_table.hpp, docs/response_table.md):
// at grid points they are the direct values; between them, against direct evaluation at
// off-grid sea states (the worst error stated); a response that is not linear in Hs shows the
// error the per-metre interpolation makes, in closed form; nothing is extrapolated.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "hydro/io/vessel_reader.hpp"
#include "hydro/vessel_database.hpp"
#include "response/equations_of_motion.hpp"
#include "test_support.hpp"
#include "workability/io/criteria_reader.hpp"
#include "workability/limiting_hs.hpp"
#include "workability/response_table.hpp"

namespace {

using namespace workability;
using namespace workability::operability;
constexpr double deg = std::numbers::pi / 180.0;

// A criterion on `response` with a significant-value limit of 10 m, from the DSV motions file's
// heave (its unit is m).
Criterion significant_criterion(const std::string& name, Response response) {
  Criterion c = read_criteria((test::source_dir() / "criteria/marin-dsv-motions.toml").string()).criteria.at(0);
  c.name = name;
  c.response = response;
  c.statistic.statistic = waves::Statistic::significant;
  c.stop_limit = c.resume_limit = 10.0;
  return c;
}

const response::RaoSet& dsv80_raos() {
  static const response::RaoSet r = [] {
    const hydro::VesselModel v = hydro::read_vessel((test::source_dir() / "vessels/dsv-80").string());
    hydro::DatabaseRequest q;
    for (int k = 0; k < 60; ++k) q.omega_rad_s.push_back(0.2 + 0.03 * k);
    for (int d = 0; d <= 180; d += 15) q.heading_rad.push_back(d * deg);
    return response::solve_raos(hydro::vessel_database(v, q));
  }();
  return r;
}

// The DSV motion criteria's rigid-body motions (heave, pitch, roll: the point criteria need the
// vessel's points).
CriteriaSet motions() {
  CriteriaSet set = read_criteria((test::source_dir() / "criteria/marin-dsv-motions.toml").string());
  set.criteria.resize(3);
  return set;
}

TEST(ResponseTable, GridValuesAreDirectAndOffGridValuesInterpolateWithAStatedError) {
  const CriteriaSet set = motions();
  const std::vector<double> headings{90 * deg, 120 * deg, 150 * deg, 180 * deg};
  const std::vector<double> periods{5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0};
  const CriterionStatistics s(dsv80_raos(), set, headings, periods);
  const ResponseTable t = response_table(s, {1.0, 2.0, 4.0}, 6, 2);
  ASSERT_EQ(t.value.size(), 4u * 7u * 3u * set.criteria.size());
  // At the grid's points: the direct values; and the limit search's limit is where the value
  // meets the stop limit (same route).
  const LimitTable limits = limiting_hs(dsv80_raos(), set, headings, periods);
  for (std::size_t ic = 0; ic < set.criteria.size(); ++ic)
    for (std::size_t ih = 0; ih < headings.size(); ++ih)
      for (std::size_t ip = 0; ip < periods.size(); ++ip) {
        std::vector<std::string> said;
        const double direct = *s.value(ic, ih, ip, 2.0, said);
        EXPECT_NEAR(*t.at(ic, headings[ih], periods[ip], 2.0), direct, 1e-12 * direct);
        const double hs_limit = limits.stop_hs_m[limits.index(ih, ip, ic)];
        if (limits.status[limits.index(ih, ip, ic)] == CellStatus::ok) {
          EXPECT_NEAR(*t.at(ic, headings[ih], periods[ip], std::min(hs_limit, 4.0)) * (hs_limit > 4.0 ? hs_limit / 4.0 : 1.0),
                      set.criteria[ic].stop_limit, 1e-9 * set.criteria[ic].stop_limit);
        }
      }
  // Off the grid: direct evaluation at sea states between the grid's headings and periods, at
  // any Hs (linear responses: exact in Hs, so the error is relative and the same at every Hs).
  // The grid's error falls as its steps do: 30 deg x 1 s against 15 deg x 0.5 s; the points
  // lie on the RAO set's own 15 deg headings, so the direct value is not interpolated in heading.
  auto worst_error = [&](const ResponseTable& table) {
    double worst = 0.0;
    for (const double b : {105.0, 135.0, 165.0})  // on the RAO set's 15 deg grid: the direct value is not itself interpolated
      for (const double tz : {5.25, 7.3, 10.75})
        for (const double hs : {0.7, 3.1}) {
          const CriterionStatistics d(dsv80_raos(), set, {b * deg}, {tz});
          for (std::size_t ic = 0; ic < set.criteria.size(); ++ic) {
            std::vector<std::string> said;
            const double direct = *d.value(ic, 0, 0, hs, said);
            worst = std::max(worst, std::abs(*table.at(ic, b * deg, tz, hs) / direct - 1.0));
          }
        }
    return worst;
  };
  std::vector<double> fine_headings, fine_periods;
  for (int b = 90; b <= 180; b += 15) fine_headings.push_back(b * deg);
  for (double tz = 5.0; tz <= 11.0 + 1e-9; tz += 0.5) fine_periods.push_back(tz);
  const double coarse = worst_error(t);
  const double fine = worst_error(response_table(CriterionStatistics(dsv80_raos(), set, fine_headings, fine_periods), {1.0, 2.0, 4.0}, 0, 2));
  std::printf("dsv-80 heave, pitch, roll (potential roll damping only) off the grid, worst relative error: %.1f %% on "
              "30 deg x 1 s, %.1f %% on 15 deg x 0.5 s\n", 100.0 * coarse, 100.0 * fine);
  // Measured: 16.5 % (roll between 120 and 150 deg, potential damping only: a sharp response)
  // and 0.8 %, the latter the period step's alone (the points are on the 15 deg grid).
  EXPECT_LT(coarse, 0.20);
  EXPECT_LT(fine, 0.02);
  // The table's own check reports the same kind of figure.
  ASSERT_FALSE(t.checks.empty());
  bool noted = false;
  for (const auto& n : t.notes) noted = noted || n.find("interpolation check") != std::string::npos;
  EXPECT_TRUE(noted);
  // Nothing is extrapolated.
  EXPECT_FALSE(t.at(0, 60 * deg, 7.0, 1.0).has_value());
  EXPECT_FALSE(t.at(0, 120 * deg, 12.0, 1.0).has_value());
  EXPECT_FALSE(t.at(0, 120 * deg, 7.0, 4.5).has_value());
  EXPECT_TRUE(t.at(0, 120 * deg, 7.0, 0.3).has_value());  // held per metre below the smallest Hs
}

TEST(ResponseTable, AResponseNotLinearInHsShowsThePerMetreInterpolationError) {
  // A sea-state model whose statistic is Hs^3 (per metre: Hs^2): between Hs 1 and 2 m the table
  // interpolates the per-metre value linearly, 1 -> 4, so at 1.5 m it gives 1.5 x 2.5 = 3.75
  // against 3.375. The table's check, midway, must find exactly that.
  CriteriaSet set;
  set.file = "test";
  set.criteria.push_back(significant_criterion("cube", Response::moonpool_relative_motion));
  const auto model = sea_state_model([](const Criterion& k, double, const waves::Spectrum& sp) -> std::optional<double> {
    if (k.name != "cube") return std::nullopt;
    return sp.hs_m * sp.hs_m * sp.hs_m;
  });
  const CriterionStatistics s(dsv80_raos(), set, {180 * deg}, {8.0}, {}, {model});
  const ResponseTable t = response_table(s, {1.0, 2.0}, 1, 1);
  EXPECT_NEAR(*t.at(0, 180 * deg, 8.0, 1.5), 3.75, 1e-12);
  ASSERT_EQ(t.checks.size(), 1u);
  EXPECT_NEAR(t.checks[0].direct, 3.375, 1e-12);
  EXPECT_NEAR(t.checks[0].interpolated, 3.75, 1e-12);
  // A criterion no route answers stays NaN and is said so.
  set.criteria.push_back(significant_criterion("dp", Response::dp_excursion));
  const ResponseTable u = response_table(CriterionStatistics(dsv80_raos(), set, {180 * deg}, {8.0}, {}, {model}), {1.0}, 0, 1);
  EXPECT_TRUE(std::isnan(u.value[u.index(0, 0, 0, 1)]));
  EXPECT_FALSE(u.at(1, 180 * deg, 8.0, 1.0).has_value());
}

TEST(ResponseTable, RefusesGridsItCannotHold) {
  const CriteriaSet set = motions();
  const CriterionStatistics s(dsv80_raos(), set, {180 * deg}, {8.0});
  EXPECT_THROW((void)response_table(s, {2.0, 1.0}), InputError);
  EXPECT_THROW((void)response_table(s, {0.0, 1.0}), InputError);
  EXPECT_THROW((void)response_table(s, {}), InputError);
  std::vector<double> many;
  for (int k = 1; k <= 61; ++k) many.push_back(0.1 * k);
  EXPECT_THROW((void)response_table(s, many), InputError);
}

}  // namespace
