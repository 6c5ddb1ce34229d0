// The hindcast replayed as forecasts (docs/forecast.md, "Checking alpha"), against closed forms
// on the hand-made table of forecast_test.cpp's kind: roll 2 deg per metre of Hs in beam seas,
// stop 5 deg; heave 0.5 m per metre, stop 2 m.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "forecast/forecast_check.hpp"
#include "forecast/site_conditions.hpp"
#include "mooring/long_waves.hpp"
#include "hand_table.hpp"
#include "waves/dispersion.hpp"
#include "waves/statistics.hpp"
#include "waves/site_transformation.hpp"

namespace wk = workability;
namespace fc = workability::forecast;

namespace {
constexpr double deg = std::numbers::pi / 180.0;

using workability::test::hand_table;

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
  const std::vector<double> hs{1.0, 2.0, 3.0, 1.5, 1.0, 1.0, 2.4, 1.0, 0.0, 0.0};
  const auto check = fc::hindcast_check(hand_table(), series(hs), 3600, beam(), 3.0, {0.5, 0.7, 1.0}, {});
  ASSERT_EQ(check.rows.size(), 3u);
  // By hand: the eight windows' largest Hs are 3, 3, 3, 1.5, 2.4, 2.4, 2.4, 1.0 (the last with
  // two calm steps), i.e. utilisations 1.2, 1.2, 1.2, 0.6, 0.96, 0.96, 0.96, 0.4: one within
  // 0.5, two within 0.7, five within 1.0.
  EXPECT_EQ(check.issue_times, 8u);
  EXPECT_EQ(check.rows[0].decisions, 8u);
  EXPECT_EQ(check.rows[0].go, 1u);
  EXPECT_EQ(check.rows[1].go, 2u);
  EXPECT_EQ(check.rows[2].go, 5u);
  for (const auto& r : check.rows) EXPECT_EQ(r.exceeded_after_go, 0u);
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
  const auto check = fc::hindcast_check(hand_table(), series(hs), 3600, beam(), 6.0, alphas, error, 2);
  for (std::size_t a = 0; a < alphas.size(); ++a) {
    const auto& r = check.rows[a];
    const double p = normal_cdf(std::log(alphas[a] / 1.2) / 0.2);
    const double n = static_cast<double>(r.decisions);
    EXPECT_NEAR(r.go_fraction(), p, 4.0 * std::sqrt(p * (1 - p) / n)) << "alpha " << alphas[a];
    EXPECT_EQ(r.exceeded_after_go, r.go);
  }
  // The realisations do not depend on the thread count.
  const auto one = fc::hindcast_check(hand_table(), series(hs), 3600, beam(), 6.0, alphas, error, 1);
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
  const auto check = fc::hindcast_check(hand_table(), series(hs), 3600, beam(), 12.0, {0.7, 0.85, 1.0}, error);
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

TEST(ForecastSite, ALongCrestedSeaAtNormalIncidenceShoalsByEnergyFluxFrequencyByFrequency) {
  // Independent of the transformation's code: at normal incidence each frequency's variance
  // scales by c_g0 / c_g1 (energy-flux conservation), so the site's m0 is the sum over the
  // Pierson-Moskowitz spectrum of S(w) dw c_g(w, h0) / c_g(w, h1), on the same frequencies.
  fc::ForecastSeaState offshore;
  offshore.time_s = 0;
  offshore.hs_m = 2.0;
  offshore.tp_s = 9.0;
  offshore.wave_from_deg = 45.0;  // travelling towards 225 deg, the shoreward normal
  fc::SiteSettings site;
  site.contours.shoreward_rad = 225.0 * deg;
  site.contours.offshore_depth_m = 40.0;
  site.contours.site_depth_m = 12.0;
  site.spreading = {wk::waves::SpreadingKind::long_crested, 1.0};
  std::vector<std::string> notes;
  const auto at = fc::at_site({offshore}, wk::waves::PeriodKind::tp, site, "test", notes);
  ASSERT_EQ(at.size(), 1u);

  wk::waves::SpectrumParameters p;
  p.shape = wk::waves::SpectrumShape::pierson_moskowitz;
  p.hs_m = 2.0;
  p.period_s = 9.0;
  const auto spectrum = wk::waves::make_spectrum(p);
  // The site grid's frequencies and trapezoid weights (site_conditions.cpp: 160 from 0.1 to 4 rad/s).
  const std::vector<double> omega = wk::waves::frequency_grid({0.1, 4.0, 160});
  const Eigen::VectorXd weight = wk::waves::quadrature_weights(omega);
  double m0_offshore = 0.0, m0_site = 0.0;
  for (std::size_t i = 0; i < omega.size(); ++i) {
    const double w = omega[i];
    const double e = wk::waves::density(spectrum, w) * weight(static_cast<Eigen::Index>(i));
    m0_offshore += e;
    m0_site += e * wk::waves::group_velocity(w, 40.0) / wk::waves::group_velocity(w, 12.0);
  }
  EXPECT_NEAR(*at[0].hs_m, 4.0 * std::sqrt(m0_site), 1e-6);
  EXPECT_NEAR(4.0 * std::sqrt(m0_offshore), 2.0, 2e-3);  // the grid holds the spectrum
  // In intermediate depth the shoaling coefficient dips below 1 before it rises: 9 s waves
  // lose 3 % of their height from 40 to 12 m.
  EXPECT_LT(*at[0].hs_m, 2.0);
  EXPECT_NEAR(*at[0].wave_from_deg, 45.0, 1e-9);  // normal incidence stays normal
  EXPECT_TRUE(at[0].tp_s.has_value());
  EXPECT_FALSE(at[0].tz_s.has_value());  // the table's period only
  EXPECT_GT(*at[0].long_wave_hs_m, 0.0);
}

TEST(ForecastSite, AStepThatCannotBeMovedToTheSiteIsNotJudgedWithItsOffshoreValues) {
  fc::ForecastSeaState s;
  s.time_s = 0;
  s.hs_m = 1.5;
  s.tp_s = 8.0;  // no direction
  fc::ForecastSeaState calm = s;
  calm.hs_m = 0.0;
  fc::SiteSettings site;
  std::vector<std::string> notes;
  const auto at = fc::at_site({s, calm}, wk::waves::PeriodKind::tp, site, "test", notes);
  EXPECT_EQ(at[0].missing_reason, "cannot be moved to the site without a wave direction");
  EXPECT_TRUE(at[1].missing_reason.empty());
  EXPECT_EQ(*at[1].hs_m, 0.0);
  fc::ForecastSettings settings;
  settings.heading.relative_deg = 90.0;  // would judge the offshore values if the reason were ignored
  const auto run = fc::forecast_operability(hand_table(), at, 3600, settings);
  EXPECT_EQ(run.steps[0].status, fc::StepStatus::missing_value);
  EXPECT_EQ(run.steps[0].reason, "cannot be moved to the site without a wave direction");
  EXPECT_EQ(run.steps[1].status, fc::StepStatus::go);  // calm
  EXPECT_EQ(run.steps[1].utilisation[1], 0.0);
}
