#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "response/point_motion.hpp"
#include "test_support.hpp"
#include "waves/spectrum.hpp"
#include "workability/io/criteria_reader.hpp"
#include "workability/limiting_hs.hpp"
#include "workability/scatter_workability.hpp"

using namespace workability;
using namespace workability::operability;
using std::numbers::pi;

namespace {

// A RAO set with the given constant complex RAO for every frequency and heading.
response::RaoSet constant_raos(const hydro::ComplexVector6& x) {
  response::RaoSet r;
  for (int i = 0; i < 60; ++i) r.omega_rad_s.push_back(0.1 + 0.05 * i);
  r.heading_rad = {0.0, pi / 2, pi};
  r.rao.assign(r.omega_rad_s.size() * r.heading_rad.size(), x);
  r.source = "test";
  return r;
}

operability::CriteriaSet one_criterion(const std::string& body) {
  return operability::parse_criteria("operation = 'test'\n[[criterion]]\nname = 'c'\n" + body, "test.toml");
}

}  // namespace

TEST(PointMotion, HandComputedCase) {
  // heave 1, roll 0.1 rad, pitch 0.05 rad (all in phase), point r = (10, 4, 2) m:
  // s_z = 1 + 0.1 * 4 - 0.05 * 10 = 0.9; s_y = -0.1 * 2 = -0.2; s_x = 0.05 * 2 = 0.1.
  hydro::ComplexVector6 x = hydro::ComplexVector6::Zero();
  x(2) = 1.0;
  x(3) = 0.1;
  x(4) = 0.05;
  const Eigen::Vector3d r(10, 4, 2);
  const auto s = response::point_displacement(x, r);
  EXPECT_NEAR(s(0).real(), 0.1, 1e-15);
  EXPECT_NEAR(s(1).real(), -0.2, 1e-15);
  EXPECT_NEAR(s(2).real(), 0.9, 1e-15);
  const double w = 0.8, g = 9.81;
  EXPECT_NEAR(response::point_acceleration(x, r, w)(2).real(), -w * w * 0.9, 1e-14);
  EXPECT_NEAR(response::point_velocity(x, r, w)(2).imag(), w * 0.9, 1e-14);
  // Felt transverse acceleration: a_y + g roll = -w^2 (-0.2) + 9.81 * 0.1.
  EXPECT_NEAR(response::transverse_acceleration_with_gravity(x, r, w, g).real(), w * w * 0.2 + g * 0.1, 1e-14);
  // Relative motion at x = 0 in head seas for a ship that follows the wave exactly is zero.
  hydro::ComplexVector6 follow = hydro::ComplexVector6::Zero();
  follow(2) = 1.0;
  EXPECT_NEAR(std::abs(response::relative_vertical_motion(follow, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), w, pi, g)), 0.0, 1e-15);
  // ... and at x = L/2 the wave phase is exp(-i k x cos(beta)).
  const Eigen::Vector3d p(20, 0, 0);
  const double k = w * w / g;
  const auto rel = response::relative_vertical_motion(follow, p, p, w, pi, g);
  EXPECT_NEAR(std::abs(rel + 1.0 - std::exp(std::complex<double>(0, k * 20))), 0.0, 1e-14);
}

TEST(LimitingHs, UnitHeaveRaoGivesTheClosedForms) {
  hydro::ComplexVector6 x = hydro::ComplexVector6::Zero();
  x(2) = 1.0;  // the vessel follows the wave: heave amplitude = wave amplitude
  const auto raos = constant_raos(x);
  // Significant heave amplitude = Hs / 2 (m0 = Hs^2 / 16 on the RAO range): limit 1 m -> Hs 2 m.
  auto set = one_criterion("response = 'heave'\nstatistic = 'significant'\nstop = 1.0\nunit = 'm'\n");
  LimitOptions o;
  const auto t = limiting_hs(raos, set, {pi}, {8.0}, o);
  const double missed = t.energy_outside_raos[0];
  EXPECT_LT(missed, 0.01);
  EXPECT_NEAR(t.stop_hs_m[0], 2.0 / std::sqrt(1.0 - missed), 0.01);
  // MPM in N oscillations: (Hs / 4) sqrt(2 ln N).
  auto mpm = one_criterion("response = 'heave'\nstatistic = 'mpm-n'\noscillations = 1000\nstop = 3.0\nunit = 'm'\n");
  const auto t2 = limiting_hs(raos, mpm, {pi}, {8.0}, o);
  EXPECT_NEAR(t2.stop_hs_m[0], 3.0 * 4.0 / std::sqrt(2.0 * std::log(1000.0)) / std::sqrt(1.0 - missed), 0.01);
}

TEST(LimitingHs, LinearResponsesScaleExactly) {
  hydro::ComplexVector6 x = hydro::ComplexVector6::Zero();
  x(3) = 0.02;  // roll rad/m
  auto set = one_criterion("response = 'roll'\nstatistic = 'mpm-n'\nstop = 6.0\nresume = 3.0\nunit = 'deg'\n");
  const auto a = limiting_hs(constant_raos(x), set, {pi / 2}, {5.0, 9.0}, {});
  hydro::ComplexVector6 x2 = 2.0 * x;
  const auto b = limiting_hs(constant_raos(x2), set, {pi / 2}, {5.0, 9.0}, {});
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_NEAR(b.stop_hs_m[i], 0.5 * a.stop_hs_m[i], 1e-12 * a.stop_hs_m[i]);
    EXPECT_NEAR(a.resume_hs_m[i], 0.5 * a.stop_hs_m[i], 1e-12 * a.stop_hs_m[i]);  // half the limit
  }
}

TEST(LimitingHs, SeaStateDependentResponsesAreFoundBySearch) {
  // A response growing like 0.1 Hs + 0.05 Hs^2 has its limit 1.0 at Hs = 3.583 m (closed form).
  hydro::ComplexVector6 x = hydro::ComplexVector6::Zero();
  x(3) = 0.01;
  auto set = one_criterion("response = 'roll'\nstatistic = 'significant'\nstop = 1.0\nunit = 'rad'\n");
  const auto hook = sea_state_model([](const operability::Criterion&, double, const waves::Spectrum& s) -> std::optional<double> {
    return 0.1 * s.hs_m + 0.05 * s.hs_m * s.hs_m;
  });
  LimitOptions o;
  o.hs_tolerance_m = 1e-6;
  const auto t = limiting_hs(constant_raos(x), set, {pi / 2}, {8.0}, o, {hook});
  const double exact = (-0.1 + std::sqrt(0.01 + 4 * 0.05 * 1.0)) / (2 * 0.05);
  EXPECT_NEAR(t.stop_hs_m[0], exact, 2e-6);
  EXPECT_EQ(t.status[0], CellStatus::ok);
}

TEST(LimitingHs, MoonpoolCriterionWithoutModelIsNotEvaluatedNeverPassed) {
  hydro::ComplexVector6 x = hydro::ComplexVector6::Zero();
  x(2) = 1.0;
  auto set = operability::parse_criteria(
      "operation='t'\n[[criterion]]\nname='heave'\nresponse='heave'\nstatistic='significant'\nstop=1.0\nunit='m'\n"
      "[[criterion]]\nname='mp'\nresponse='moonpool-relative-motion'\npoint_m=[0,0,0]\nstatistic='mpm-n'\nstop=2.5\nunit='m'\n",
      "t.toml");
  const auto t = limiting_hs(constant_raos(x), set, {pi}, {8.0}, {});
  EXPECT_EQ(t.status[1], CellStatus::not_evaluated);
  EXPECT_NE(t.status_reason[1].find("no model"), std::string::npos);
  EXPECT_NEAR(t.set_stop_hs_m(0, 0), t.stop_hs_m[0], 0.0);  // the set's limit comes from heave alone
  EXPECT_EQ(t.governing(0, 0), 0u);
}

TEST(ScatterWorkability, CountsWholeClassesUnderTheLimit) {
  hydro::ComplexVector6 x = hydro::ComplexVector6::Zero();
  x(2) = 1.0;
  auto set = one_criterion("response = 'heave'\nstatistic = 'significant'\nstop = 1.25\nunit = 'm'\n");
  climate::ScatterDiagram s;
  s.hs_lower_m = {0, 1, 2, 3};
  s.hs_upper_m = {1, 2, 3, 4};
  s.tz_centre_s = {6.0, 8.0};
  s.probability = (Eigen::MatrixXd(4, 2) << 0.1, 0.2, 0.2, 0.2, 0.1, 0.1, 0.05, 0.05).finished();
  const auto t = limiting_hs(constant_raos(x), set, {pi}, s.tz_centre_s, {});
  // Limiting Hs ~ 2.5 m at both periods: classes 0-1 and 1-2 count, 2-3 straddles and does not.
  ASSERT_GT(t.stop_hs_m[0], 2.0);
  ASSERT_LT(t.stop_hs_m[0], 3.0);
  EXPECT_NEAR(scatter_workability(t, s, 0).at(0), 0.7, 1e-12);
  EXPECT_NEAR(scatter_workability(t, s, 1).at(0), 0.7, 1e-12);  // the set = its only criterion
  std::vector<climate::SeaStateClass> states(3);
  states[0].hs_upper_m = 1;
  states[1].hs_upper_m = 2.5;
  states[2].hs_upper_m = 4;
  const auto ts = limiting_hs(constant_raos(x), set, {pi}, {7.0, 7.0, 7.0}, {});
  const auto w = state_workability(ts, states);
  EXPECT_EQ(w.stop[0], (std::vector<bool>{true, ts.stop_hs_m[1] >= 2.5, false}));
}

TEST(CriteriaReader, ShippedSetsParse) {
  const auto marin = operability::read_criteria((test::source_dir() / "criteria/marin-dsv.toml").string());
  ASSERT_EQ(marin.criteria.size(), 7u);
  EXPECT_NEAR(marin.criteria[2].stop_limit, 6.0 * pi / 180.0, 1e-15);
  EXPECT_EQ(marin.criteria[5].response, operability::Response::transverse_acceleration_felt);
  EXPECT_EQ(marin.criteria[6].response, operability::Response::moonpool_relative_motion);
  for (const char* f : {"criteria/sea21-container.toml", "criteria/sea21-bulk-carrier.toml"}) {
    const auto s = operability::read_criteria((test::source_dir() / f).string());
    ASSERT_EQ(s.criteria.size(), 6u);
    EXPECT_EQ(s.criteria[0].statistic.statistic, waves::Statistic::characteristic);
  }
  const auto bulk = operability::read_criteria((test::source_dir() / "criteria/sea21-bulk-carrier.toml").string());
  EXPECT_NEAR(bulk.criteria[5].stop_limit, 1.5 * pi / 180.0, 1e-15);
  // The MARIN set with DP: the 1.5 m excursion in 3 hours and a utilisation of at most 1.
  const auto dp = operability::read_criteria((test::source_dir() / "criteria/marin-dsv-dp.toml").string());
  ASSERT_EQ(dp.criteria.size(), 9u);
  EXPECT_EQ(dp.criteria[7].response, operability::Response::dp_excursion);
  EXPECT_EQ(dp.criteria[7].statistic.statistic, waves::Statistic::mpm_duration);
  EXPECT_DOUBLE_EQ(dp.criteria[7].statistic.duration_s, 10800.0);
  EXPECT_DOUBLE_EQ(dp.criteria[7].stop_limit, 1.5);
  EXPECT_EQ(dp.criteria[8].response, operability::Response::dp_utilisation);
  EXPECT_EQ(dp.criteria[8].statistic.statistic, waves::Statistic::quasi_static);
  EXPECT_DOUBLE_EQ(dp.criteria[8].stop_limit, 1.0);
  EXPECT_FALSE(operability::is_linear_rao_response(operability::Response::dp_excursion));
  EXPECT_DOUBLE_EQ(one_criterion("response = 'dp-utilisation'\nstatistic = 'quasi-static'\nstop = 80\nunit = '%'\n")
                       .criteria[0].stop_limit, 0.8);
  // A berth's worst line: Sea21's container motions and the line utilisation over the record.
  const auto lines = operability::read_criteria((test::source_dir() / "criteria/sea21-container-lines.toml").string());
  ASSERT_EQ(lines.criteria.size(), 7u);
  EXPECT_EQ(lines.criteria[6].response, operability::Response::line_utilisation);
  EXPECT_EQ(lines.criteria[6].statistic.statistic, waves::Statistic::record_max);
  EXPECT_DOUBLE_EQ(lines.criteria[6].stop_limit, 0.5);
  EXPECT_FALSE(operability::is_linear_rao_response(operability::Response::line_utilisation));
  // The worst fender's force over its rated reaction, likewise over the record.
  const auto fenders = one_criterion("response = 'fender-utilisation'\nstatistic = 'record-max'\nstop = 90\nunit = '%'\n");
  EXPECT_EQ(fenders.criteria[0].response, operability::Response::fender_utilisation);
  EXPECT_DOUBLE_EQ(fenders.criteria[0].stop_limit, 0.9);
  EXPECT_FALSE(operability::is_linear_rao_response(operability::Response::fender_utilisation));
  EXPECT_THROW((void)one_criterion("response = 'fender-utilisation'\nstatistic = 'significant'\nstop = 90\nunit = '%'\n"),
               InputError);
}

TEST(CriteriaReader, BadCriteriaGetOneLineNamingTheField) {
  auto message = [](const std::string& body) {
    try {
      (void)one_criterion(body);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("response = 'rol'\nstatistic = 'mpm-n'\nstop = 6\nunit = 'deg'\n").substr(0, 55),
            "test.toml: criterion c, field response: unknown respons");
  EXPECT_EQ(message("response = 'roll'\nstatistic = 'mpm-n'\nstop = 6\nunit = 'm'\n"),
            "test.toml: criterion c, field unit: unit 'm' does not fit this response (accepted: deg, rad)");
  EXPECT_NE(message("response = 'roll'\nstatistic = 'mpm-n'\nstop = -6\nunit = 'deg'\n").find("field stop: limit must be > 0"), std::string::npos);
  EXPECT_NE(message("response = 'roll'\nstatistic = 'mpm-n'\nstop = 6\nresume = 7\nunit = 'deg'\n").find("field resume"), std::string::npos);
  EXPECT_NE(message("response = 'vertical-acceleration'\nstatistic = 'mpm-n'\nstop = 2\nunit = 'm/s2'\n").find("needs a point"), std::string::npos);
  EXPECT_NE(message("response = 'roll'\nstatistic = 'largest'\nstop = 6\nunit = 'deg'\n").find("field statistic"), std::string::npos);
  EXPECT_NE(message("response = 'roll'\nstatistic = 'mpm-n'\nstop = 6\nunit = 'rad'\n").find("given as radians"), std::string::npos);
  EXPECT_NE(message("response = 'roll'\nstatistic = 'mpm-n'\nstop = 6\nunit = 'deg'\ncolour = 1\n").find("unknown key"), std::string::npos);
  EXPECT_EQ(message("response = 'dp-utilisation'\nstatistic = 'mpm-n'\nstop = 1\nunit = 'fraction'\n"),
            "test.toml: criterion c, field statistic: dp-utilisation is checked under the mean loads: statistic = "
            "\"quasi-static\"");
  EXPECT_EQ(message("response = 'roll'\nstatistic = 'quasi-static'\nstop = 6\nunit = 'deg'\n"),
            "test.toml: criterion c, field statistic: quasi-static is for dp-utilisation only");
  EXPECT_NE(message("response = 'dp-excursion'\npoint = 'moonpool'\nstatistic = 'mpm-n'\nstop = 1.5\nunit = 'm'\n")
                .find("a DP response is the vessel's"),
            std::string::npos);
  EXPECT_NE(message("response = 'dp-utilisation'\nstatistic = 'quasi-static'\nstop = 1\nunit = 'm'\n").find("accepted: fraction, %"),
            std::string::npos);
  EXPECT_EQ(message("response = 'line-utilisation'\nstatistic = 'mpm-n'\nstop = 0.5\nunit = 'fraction'\n"),
            "test.toml: criterion c, field statistic: line-utilisation is the largest over the simulated record: statistic = "
            "\"record-max\"");
  EXPECT_EQ(message("response = 'surge'\nstatistic = 'record-max'\nstop = 1\nunit = 'm'\n"),
            "test.toml: criterion c, field statistic: record-max is for line-utilisation and fender-utilisation only");
  EXPECT_THROW((void)operability::read_criteria("/nonexistent.toml"), InputError);
}

TEST(LimitingHs, SeaStateDependentRaosAreFoundByRatioIteration) {
  // Roll RAO falling with Hs as 1 / (1 + 0.2 Hs) (more damping in higher seas): the significant
  // roll is Hs r0 c / (1 + 0.2 Hs) with c = v(Hs = 1, r0 = 1) * 1.2, so the limit L is met at
  // Hs = L / (r0 c - 0.2 L): a closed form for the search.
  hydro::ComplexVector6 x = hydro::ComplexVector6::Zero();
  x(3) = 0.05;
  const auto base = constant_raos(x);
  auto set = one_criterion("response = 'roll'\nstatistic = 'significant'\nstop = 0.08\nunit = 'rad'\n");
  SeaStateRaos provider = [&](double, const waves::Spectrum& s) {
    response::RaoSet r = base;
    for (auto& v : r.rao) v *= 1.0 / (1.0 + 0.2 * s.hs_m);
    return SeaStateRaoResult{r, {fmt::format("damping raised at Hs {} m", s.hs_m)}};
  };
  LimitOptions o;
  o.hs_tolerance_m = 1e-7;
  const auto linear = limiting_hs(base, set, {pi / 2}, {9.0}, o);
  const double per_hs = 0.08 / linear.stop_hs_m[0];  // significant roll per m of Hs, undamped
  const auto t = limiting_hs(base, set, {pi / 2}, {9.0}, o, {}, provider);
  const double exact = 0.08 / (per_hs - 0.2 * 0.08);
  EXPECT_NEAR(t.stop_hs_m[0], exact, 1e-5);
  EXPECT_GT(t.stop_hs_m[0], linear.stop_hs_m[0]);
  // The provider's messages come back with the table, counted by kind.
  ASSERT_EQ(t.diagnostics.by_kind.size(), 1u);
  EXPECT_GT(t.diagnostics.by_kind.begin()->second.first, 1);
  EXPECT_EQ(t.diagnostics.by_kind.begin()->second.second.rfind("damping raised at Hs ", 0), 0u);
}
