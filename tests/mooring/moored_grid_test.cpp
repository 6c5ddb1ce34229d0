// A berthed ship's responses on a grid of sea states (docs/mooring.md, "A moored vessel in a
// study"): on a linear system (the tanker on four taut lines, first order) each statistic is
// proportional to Hs with the same phases, so the interpolation per metre of Hs is exact and the
// study's limit search, fed by the grid, must find the limit over the unit sea's statistic.
#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "hydro/io/wamit.hpp"
#include "mooring/berth_limits.hpp"
#include "mooring/io/berth_criteria.hpp"
#include "mooring/io/berth_reader.hpp"
#include "mooring/moored_response_grid.hpp"
#include "mooring/moored_run.hpp"
#include "response/equations_of_motion.hpp"
#include "mooring_test_support.hpp"
#include "test_support.hpp"
#include "waves/spectrum.hpp"

namespace mooring = workability::mooring;
namespace hydro = workability::hydro;
namespace op = workability::operability;
constexpr double pi = std::numbers::pi;

// A Pierson-Moskowitz sea given by its zero-crossing period, as the grid's model reads it.
workability::waves::Spectrum pierson_moskowitz_tz(double hs_m, double tz_s) {
  workability::waves::SpectrumParameters p;
  p.shape = workability::waves::SpectrumShape::pierson_moskowitz;
  p.hs_m = hs_m;
  p.period_s = tz_s;
  p.period_kind = workability::waves::PeriodKind::tz;
  return workability::waves::make_spectrum(p);
}


TEST(MooredGrid, LinearSystemInterpolatesExactlyInHsAndFeedsTheLimitSearch) {
  WORKABILITY_REQUIRE_SHARED("hydro/wamit-tanker/tanker.1");
  const auto db = hydro::read_wamit((workability::test::shared_data() / "hydro/wamit-tanker/tanker").string());
  const mooring::Berth berth = mooring::test::four_line_berth(5e6);
  mooring::MooredGridRequest r;
  r.headings_rad = {pi};
  r.tz_s = {6.0, 8.0};
  r.hs_m = {1.0, 2.0};
  r.duration_s = 1200.0;
  r.second_order = false;
  r.check_points = 1;
  const auto grid = std::make_shared<const mooring::MooredResponseGrid>(
      mooring::moored_response_grid(db, berth, r, workability::Progress{true}));
  ASSERT_EQ(grid->values.size(), 4u);
  // Linear: the values at 2 m are twice those at 1 m.
  for (std::size_t it = 0; it < 2; ++it)
    for (int d : {0, 2, 4}) EXPECT_NEAR(grid->values[it * 2 + 1].std[d] / grid->values[it * 2].std[d], 2.0, 2e-3) << d;
  // Per metre of Hs, interpolation reproduces any Hs exactly, below and above the grid too.
  for (double hs : {0.3, 1.37, 2.8}) {
    bool extrapolated = false;
    const auto v = grid->at(pi, 6.0, hs, &extrapolated);
    ASSERT_TRUE(v.has_value());
    EXPECT_NEAR(v->std[0], hs * grid->values[0].std[0], 2e-3 * hs * grid->values[0].std[0]);
    EXPECT_EQ(extrapolated, hs > 2.0);
  }
  EXPECT_FALSE(grid->at(pi / 2, 6.0, 1.0).has_value());  // not a grid heading
  // The check point lies midway in Tz and Hs; in Hs it is exact, so its error is Tz's.
  ASSERT_FALSE(grid->checks.empty());
  EXPECT_DOUBLE_EQ(grid->checks.front().tz_s, 7.0);
  EXPECT_DOUBLE_EQ(grid->checks.front().hs_m, 1.5);

  // The study's limit search on the grid's model: characteristic surge 0.3 m.
  op::CriteriaSet set;
  set.file = "test";
  op::Criterion c;
  c.name = "surge";
  c.response = op::Response::motion;
  c.dof = hydro::Dof::surge;
  c.statistic.statistic = workability::waves::Statistic::characteristic;
  c.stop_limit = c.resume_limit = 0.3;
  c.unit = "m";
  set.criteria.push_back(c);
  EXPECT_NO_THROW(mooring::require_moored_criteria(set));
  const auto raos = workability::response::solve_raos(db);
  op::LimitOptions options;
  const op::LimitTable table = op::limiting_hs(raos, set, {pi}, {6.0, 8.0}, options, {mooring::moored_model(grid)});
  for (std::size_t ip = 0; ip < 2; ++ip) {
    mooring::MooredSeaState sea;
    sea.hs_m = 1.0;
    sea.tp_s = 1.4049 * table.period_s[ip];
    sea.heading_rad = pi;
    sea.duration_s = r.duration_s;
    sea.second_order = false;
    const auto run = mooring::run_moored(db, berth, sea, 0.5);
    const double expected = 0.3 / (2.0 * std::sqrt(2.0) * run.statistics[0].std);
    const double got = table.stop_hs_m[table.index(0, ip, 0)];
    std::printf("grid limit at Tz %.0f s: %.4f m, direct %.4f m\n", table.period_s[ip], got, expected);
    EXPECT_NEAR(got, expected, 0.01 * expected);
  }
  // The worst line's utilisation through the same model: the value the grid holds.
  op::Criterion line;
  line.name = "lines";
  line.response = op::Response::line_utilisation;
  line.statistic.statistic = workability::waves::Statistic::record_max;
  line.stop_limit = line.resume_limit = 0.5;
  line.unit = "fraction";
  std::vector<std::string> said;
  const auto unit_sea = pierson_moskowitz_tz(2.0, 6.0);
  const auto u = mooring::moored_model(grid)->statistic(line, pi, unit_sea, said);
  ASSERT_TRUE(u.has_value());
  EXPECT_NEAR(*u, grid->values[1].line_utilisation, 1e-4 * grid->values[1].line_utilisation);
  EXPECT_TRUE(said.empty());
  // An MPM criterion is not the grid's to answer.
  set.criteria[0].statistic.statistic = workability::waves::Statistic::mpm_n;
  EXPECT_THROW(mooring::require_moored_criteria(set), workability::InputError);
}

TEST(MooredGrid, FenderUtilisationIsTheWorstFendersForceOverItsRatedReaction) {
  // The tanker at its quay (berths/tanker-quay.toml: 10 lines, 4 fenders), first order, quartering
  // seas: the grid's fender utilisation at a grid point is the run's worst fender force over
  // that fender's rated reaction (the last force of its curve), the model answers it through a
  // fender-utilisation criterion, and berth-limits' fender_utilisation limit is where the
  // simulated utilisation crosses it.
  WORKABILITY_REQUIRE_SHARED("hydro/wamit-tanker/tanker.1");
  const auto db = hydro::read_wamit((workability::test::shared_data() / "hydro/wamit-tanker/tanker").string());
  const mooring::Berth berth = mooring::read_berth((workability::test::source_dir() / "berths/tanker-quay.toml").string());
  ASSERT_EQ(berth.fenders.size(), 4u);
  mooring::MooredGridRequest r;
  r.headings_rad = {3 * pi / 4};
  r.tz_s = {8.0};
  r.hs_m = {1.0, 2.0};
  r.duration_s = 1200.0;
  r.second_order = false;
  r.check_points = 0;
  const auto grid = std::make_shared<const mooring::MooredResponseGrid>(
      mooring::moored_response_grid(db, berth, r, workability::Progress{true}));
  mooring::MooredSeaState sea;
  sea.hs_m = 2.0;
  sea.tp_s = 1.4049 * 8.0;
  sea.heading_rad = 3 * pi / 4;
  sea.duration_s = r.duration_s;
  sea.second_order = false;
  const auto run = mooring::run_moored(db, berth, sea, 0.5);
  double worst = 0.0;
  for (std::size_t f = 0; f < berth.fenders.size(); ++f)
    worst = std::max(worst, run.statistics[6 + berth.lines.size() + f].max * 1e3 / berth.fenders[f].force_n.back());
  std::printf("tanker at its quay, Hs 2 m, Tz 8 s from 135 deg: worst fender at %.1f %% of its rated reaction (at rest %.1f %%)\n",
              100.0 * worst, 100.0 * grid->rest_fender_utilisation);
  ASSERT_GT(worst, 0.0);
  EXPECT_NEAR(grid->values[1].fender_utilisation, worst, 1e-9 * worst);
  EXPECT_GE(grid->values[1].fender_utilisation, grid->values[0].fender_utilisation);
  // Between rest (Hs 0) and the first grid point: linear.
  const auto half = grid->at(3 * pi / 4, 8.0, 0.5);
  ASSERT_TRUE(half.has_value());
  EXPECT_NEAR(half->fender_utilisation, 0.5 * (grid->rest_fender_utilisation + grid->values[0].fender_utilisation), 1e-12);

  op::Criterion fenders;
  fenders.name = "fenders";
  fenders.response = op::Response::fender_utilisation;
  fenders.statistic.statistic = workability::waves::Statistic::record_max;
  fenders.stop_limit = fenders.resume_limit = 0.8;
  fenders.unit = "fraction";
  op::CriteriaSet set;
  set.file = "test";
  set.criteria.push_back(fenders);
  EXPECT_NO_THROW(mooring::require_moored_criteria(set));
  EXPECT_EQ(mooring::berth_criteria(set).max_fender_utilisation, 0.8);
  std::vector<std::string> said;
  const auto sea_2m = pierson_moskowitz_tz(2.0, 8.0);
  const auto u = mooring::moored_model(grid)->statistic(fenders, 3 * pi / 4, sea_2m, said);
  ASSERT_TRUE(u.has_value());
  EXPECT_NEAR(*u, worst, 1e-4 * worst);

  // berth-limits: the limit for a utilisation of 1.2 x the 2 m run's lies above 2 m, for
  // 0.8 x below (the same seed and record, so the same realisation scaled).
  for (const double factor : {0.8, 1.2}) {
    mooring::BerthCriteria c;
    c.max_fender_utilisation = factor * worst;
    mooring::BerthLimitRequest q;
    q.tz_s = {8.0};
    q.headings_rad = {3 * pi / 4};
    q.duration_s = r.duration_s;
    q.second_order = false;
    q.hs_max_m = 6.0;
    const mooring::BerthLimits limits = mooring::berth_limiting_hs(db, berth, c, q);
    ASSERT_EQ(limits.criterion_names.size(), 1u);
    EXPECT_EQ(limits.criterion_names[0], "fender_utilisation");
    const double hs = limits.cells[0].limiting_hs_m[0];
    std::printf("fender utilisation limit %.3f: Hs %.2f m\n", factor * worst, hs);
    if (factor < 1.0) {
      EXPECT_LT(hs, 2.0);
    } else {
      EXPECT_GT(hs, 2.0);
    }
  }
}
