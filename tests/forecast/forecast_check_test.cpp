// The hindcast replayed as forecasts (docs/forecast.md, "Checking alpha"), against closed forms
// on the hand-made table of forecast_test.cpp's kind: roll 2 deg per metre of Hs in beam seas,
// stop 5 deg; heave 0.5 m per metre, stop 2 m.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "forecast/forecast_check.hpp"
#include "forecast/site_conditions.hpp"
#include "mooring/long_waves.hpp"
#include "waves/site_transformation.hpp"

namespace wk = workability;
namespace fc = workability::forecast;

namespace {
constexpr double deg = std::numbers::pi / 180.0;

wk::operability::ResponseTable beam_table() {
  wk::operability::ResponseTable t;
  t.heading_rad = {0.0, 90 * deg, 180 * deg};
  t.period_s = {6.0, 10.0};
  t.hs_m = {1.0, 2.0, 3.0, 4.0};
  t.criteria = {"heave", "roll"};
  t.units = {"m", "deg"};
  t.unit_to_si = {1.0, deg};
  t.stop_limit = {2.0, 5.0 * deg};
  t.value.assign(3 * 2 * 4 * 2, 0.0);
  const double roll_per_m[3] = {0.5, 2.0, 0.5};
  for (std::size_t ih = 0; ih < 3; ++ih)
    for (std::size_t ip = 0; ip < 2; ++ip)
      for (std::size_t is = 0; is < 4; ++is) {
        t.value[t.index(ih, ip, is, 0)] = 0.5 * t.hs_m[is];
        t.value[t.index(ih, ip, is, 1)] = roll_per_m[ih] * t.hs_m[is] * deg;
      }
  return t;
}

std::vector<fc::ForecastSeaState> series(const std::vector<double>& hs) {
  std::vector<fc::ForecastSeaState> out;
  for (std::size_t i = 0; i < hs.size(); ++i) {
    fc::ForecastSeaState s;
    s.time_s = static_cast<std::int64_t>(i) * 3600;
    s.hs_m = hs[i];
    s.tz_s = 8.0;
    s.wave_from_deg = 90.0;
    out.push_back(s);
  }
  return out;
}

fc::VesselHeading beam() {
  fc::VesselHeading h;
  h.relative_deg = 90.0;
  return h;
}

// Phi, the standard normal distribution function.
double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }
}  // namespace

TEST(ForecastCheck, APerfectForecastNeverLeadsToAnExceedanceAndGoesWhereTheWindowIsWithinAlpha) {
  // Roll utilisation in beam seas = 2 Hs / 5 = 0.4 Hs; T_POP 3 h = 3 steps.
  const std::vector<double> hs{1.0, 2.0, 3.0, 1.5, 1.0, 1.0, 2.6, 1.0};
  const auto check = fc::hindcast_check(beam_table(), series(hs), 3600, beam(), 3.0, {0.7, 1.0}, {});
  ASSERT_EQ(check.rows.size(), 2u);
  // By hand: the six windows' largest Hs are 3, 3, 3, 1.5, 2.6, 2.6, i.e. utilisations 1.2,
  // 1.2, 1.2, 0.6, 1.04, 1.04: one within 0.7, one within 1.0.
  EXPECT_EQ(check.issue_times, 6u);
  EXPECT_EQ(check.rows[0].decisions, 6u);
  EXPECT_EQ(check.rows[0].go, 1u);
  EXPECT_EQ(check.rows[1].go, 1u);
  EXPECT_EQ(check.rows[0].exceeded_after_go, 0u);
  EXPECT_EQ(check.rows[1].exceeded_after_go, 0u);
}

TEST(ForecastCheck, ALognormalErrorGivesTheClosedFormGoFractionAndEveryGoExceeds) {
  // A steady Hs of 3 m in beam seas: roll utilisation 1.2 > 1, so every go is followed by an
  // exceedance. With a constant sigma the forecast's utilisation is 1.2 exp(sigma z): a go at
  // alpha when z <= ln(alpha / 1.2) / sigma, probability Phi(ln(alpha / 1.2) / sigma).
  const std::vector<double> hs(2000, 3.0);
  fc::ForecastErrorModel error;
  error.sigma_0 = 0.2;
  error.realisations = 10;
  error.seed = 7;
  const std::vector<double> alphas{0.8, 0.9, 1.0};
  const auto check = fc::hindcast_check(beam_table(), series(hs), 3600, beam(), 6.0, alphas, error, 2);
  for (std::size_t a = 0; a < alphas.size(); ++a) {
    const auto& r = check.rows[a];
    const double p = normal_cdf(std::log(alphas[a] / 1.2) / 0.2);
    const double n = static_cast<double>(r.decisions);
    EXPECT_NEAR(r.go_fraction(), p, 4.0 * std::sqrt(p * (1 - p) / n)) << "alpha " << alphas[a];
    EXPECT_EQ(r.exceeded_after_go, r.go);
  }
  // The realisations do not depend on the thread count.
  const auto one = fc::hindcast_check(beam_table(), series(hs), 3600, beam(), 6.0, alphas, error, 1);
  for (std::size_t a = 0; a < alphas.size(); ++a) EXPECT_EQ(one.rows[a].go, check.rows[a].go);
}

TEST(ForecastCheck, ALowerAlphaGivesFewerExceedancesAfterAGo) {
  // Hs varying about the limit: the rate of exceedance after a go falls with alpha.
  std::vector<double> hs;
  for (int i = 0; i < 3000; ++i) hs.push_back(2.3 + 0.9 * std::sin(0.05 * i) * std::cos(0.013 * i));
  fc::ForecastErrorModel error;
  error.sigma_0 = 0.05;
  error.sigma_per_day = 0.2;
  error.realisations = 5;
  const auto check = fc::hindcast_check(beam_table(), series(hs), 3600, beam(), 12.0, {0.7, 0.85, 1.0}, error);
  EXPECT_GT(check.rows[2].exceeded_after_go, 0u);
  EXPECT_LT(check.rows[0].exceedance_rate(), check.rows[1].exceedance_rate());
  EXPECT_LT(check.rows[1].exceedance_rate(), check.rows[2].exceedance_rate());
  EXPECT_LT(check.rows[0].go, check.rows[2].go);
}

TEST(ForecastSite, TheBoundLongWaveOfANarrowBandTendsToTheSetDownClosedForm) {
  // A narrow band about 0.6 rad/s in 15 m: every pair's D is close to the Longuet-Higgins and
  // Stewart set-down, so the long wave's Hs tends to |D| Hs^2 / 4.
  const double w0 = 0.6, depth = 15.0;
  std::vector<double> omega, width;
  for (int i = 0; i < 41; ++i) {
    omega.push_back(w0 - 0.01 + 0.0005 * i);
    width.push_back(0.0005);
  }
  const std::vector<double> direction{0.0};
  Eigen::MatrixXd density = Eigen::MatrixXd::Constant(41, 1, 0.0);
  const double hs = 2.0, m0 = hs * hs / 16.0;
  density.setConstant(m0 / (41 * 0.0005));
  const auto s = wk::waves::spectrum_on_directions(omega, width, direction, density);
  const double expected = std::abs(wk::mooring::narrow_band_set_down(w0, depth)) * hs * hs / 4.0;
  const double got = fc::bound_long_wave_hs(s, depth, 1.0);
  // The discrete sum leaves out i = j: a share 1/41 of the pairs' double sum, 1.2 % of Hs.
  EXPECT_NEAR(got, expected, 0.02 * expected) << got << " against " << expected;
  // Hs^2: twice the waves, four times the long wave.
  const auto s2 = wk::waves::spectrum_on_directions(omega, width, direction, 4.0 * density);
  EXPECT_NEAR(fc::bound_long_wave_hs(s2, depth, 1.0), 4.0 * got, 1e-9 * got);
  // Shallower water, a larger set-down.
  EXPECT_GT(fc::bound_long_wave_hs(s, 10.0, 1.0), got);
}

TEST(ForecastSite, StepsAtTheSiteAreTheTransformationsSummaryAndKeepTheTablesPeriod) {
  fc::ForecastSeaState offshore;
  offshore.time_s = 0;
  offshore.hs_m = 2.0;
  offshore.tp_s = 9.0;
  offshore.wave_from_deg = 45.0;  // travelling towards 225 deg
  fc::SiteSettings site;
  site.contours.shoreward_rad = 225.0 * deg;
  site.contours.offshore_depth_m = 40.0;
  site.contours.site_depth_m = 12.0;
  std::vector<std::string> notes;
  const auto at = fc::at_site({offshore}, wk::waves::PeriodKind::tp, site, notes);
  ASSERT_EQ(at.size(), 1u);
  wk::waves::OffshoreSea sea;
  sea.spectrum.shape = wk::waves::SpectrumShape::pierson_moskowitz;
  sea.spectrum.hs_m = 2.0;
  sea.spectrum.period_s = 9.0;
  sea.spectrum.period_kind = wk::waves::PeriodKind::tp;
  sea.mean_direction_rad = 225.0 * deg;
  sea.spreading = site.spreading;
  wk::waves::SiteGrid grid;
  grid.frequencies = {0.1, 4.0, 160};
  const auto t = wk::waves::transform_sea_state(sea, site.contours, grid);
  EXPECT_NEAR(*at[0].hs_m, t.site_summary->hs_m, 1e-12);
  EXPECT_GT(*at[0].hs_m, 2.0 * 0.85);  // shoaling at 9 s from 40 to 12 m, little lost offshore
  EXPECT_NEAR(*at[0].wave_from_deg, 45.0, 1e-6);  // normal incidence stays normal
  EXPECT_TRUE(at[0].tp_s.has_value());
  EXPECT_FALSE(at[0].tz_s.has_value());
  EXPECT_GT(*at[0].long_wave_hs_m, 0.0);
  EXPECT_FALSE(notes.empty());
}
