// Refraction and shoaling of a directional spectrum over straight parallel contours, and harbour
// amplification at the site (docs/site_waves.md): each result against its closed form (energy
// flux, Green's law, Snell's law, Longuet-Higgins' spectral form), path independence, the
// components that never arrive, the harbour table and its reader, and the bounds.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "test_support.hpp"
#include "waves/dispersion.hpp"
#include "waves/sea_state.hpp"
#include "waves/site_transformation.hpp"

using namespace workability;
using namespace workability::waves;

namespace {
constexpr double pi = std::numbers::pi;
constexpr double deg = pi / 180.0;
constexpr double g = 9.81;

// Signed difference of two directions, in [-pi, pi].
double angle_between(double a, double b) { return std::remainder(a - b, 2.0 * pi); }

// A near monochromatic spectrum: 41 bins over omega0 (1 +- 2 %), Gaussian of relative width
// 0.5 %, all at one direction, m0 = 1 m^2 to rounding.
DirectionalSpectrum narrow_band(double omega0, double direction_rad) {
  const int n = 41;
  std::vector<double> omega, width;
  Eigen::MatrixXd s(n, 1);
  const double step = 0.04 * omega0 / (n - 1), sigma = 0.005 * omega0;
  for (int i = 0; i < n; ++i) {
    const double w = omega0 * 0.98 + step * i;
    omega.push_back(w);
    width.push_back(step);
    s(i, 0) = std::exp(-0.5 * std::pow((w - omega0) / sigma, 2)) / (std::sqrt(2.0 * pi) * sigma);
  }
  const double directions[] = {direction_rad};
  return spectrum_on_directions(omega, width, directions, s);
}

// One frequency, the given directions, the given variance [m^2] in each.
DirectionalSpectrum components(double omega, const std::vector<double>& directions, const std::vector<double>& variance_m2) {
  Eigen::MatrixXd s(1, static_cast<Eigen::Index>(directions.size()));
  for (std::size_t j = 0; j < directions.size(); ++j) s(0, static_cast<Eigen::Index>(j)) = variance_m2[j] / 0.01;
  return spectrum_on_directions({omega}, {0.01}, directions, s);
}

OffshoreSea jonswap_sea(double hs, double tp, double mean_direction_rad, Spreading spreading) {
  OffshoreSea sea;
  sea.spectrum.hs_m = hs;
  sea.spectrum.period_s = tp;
  sea.mean_direction_rad = mean_direction_rad;
  sea.spreading = spreading;
  return sea;
}

Contours contours(double shoreward_rad, double h0, double h1) {
  Contours c;
  c.shoreward_rad = shoreward_rad;
  c.offshore_depth_m = h0;
  c.site_depth_m = h1;
  return c;
}

// The largest |a - b| over two spectra's densities, relative to the largest density of a; and
// the largest angle between their directions where a has energy.
double density_difference(const DirectionalSpectrum& a, const DirectionalSpectrum& b) {
  return (a.density - b.density).cwiseAbs().maxCoeff() / a.density.maxCoeff();
}
double direction_difference(const DirectionalSpectrum& a, const DirectionalSpectrum& b) {
  double worst = 0.0;
  for (Eigen::Index i = 0; i < a.density.rows(); ++i)
    for (Eigen::Index j = 0; j < a.density.cols(); ++j)
      if (a.density(i, j) > 0.0)
        worst = std::max(worst, std::abs(angle_between(a.direction_rad(i, j), b.direction_rad(i, j))));
  return worst;
}
}  // namespace

// ----- shoaling at normal incidence --------------------------------------------------------------

TEST(SiteTransformation, NormalIncidenceNarrowBandFollowsEnergyFlux) {
  // Energy-flux conservation along a ray at normal incidence: H1 / H0 = sqrt(c_g0 / c_g1) at the
  // carrier frequency. The 0.5 % band width changes the ratio by its curvature only (~1e-6).
  const double omega0 = 0.8;
  for (const double shoreward : {0.0, 250.0 * deg})
    for (const auto& [h0, h1] : {std::pair{200.0, 8.0}, std::pair{50.0, 3.0}, std::pair{1e9, 15.0}}) {
      const auto r = transform_to_site(narrow_band(omega0, shoreward), contours(shoreward, h0, h1));
      ASSERT_TRUE(r.site_summary);
      const double closed = std::sqrt(group_velocity(omega0, h0, g) / group_velocity(omega0, h1, g));
      const double ratio = r.site_summary->hs_m / r.offshore.hs_m;
      EXPECT_NEAR(ratio / closed, 1.0, 1e-3) << h0 << " -> " << h1 << " m";
      std::printf("[measured] normal incidence %g -> %g m, normal %g deg: Hs ratio %.6f, sqrt(cg0/cg1) %.6f, "
                  "rel. error %.2e\n",
                  h0, h1, shoreward / deg, ratio, closed, ratio / closed - 1.0);
      EXPECT_NEAR(angle_between(r.site_summary->mean_direction_rad, shoreward), 0.0, 1e-12);
      EXPECT_EQ(r.dropped_fraction(), 0.0);
    }
}

TEST(SiteTransformation, ShallowNormalIncidenceFollowsGreensLaw) {
  // Green's law Ks = (h0 / h1)^(1/4) is the kh -> 0 limit of sqrt(c_g0 / c_g1). With
  // c_g = sqrt(g h) (1 - (kh)^2 / 2 + O(kh)^4) and (kh)^2 proportional to h in shallow water,
  // the exact ratio is below Green's by ((k0 h0)^2 - (k1 h1)^2) / 4 = (k0 h0)^2 (1 - h1/h0) / 4;
  // the test allows (k0 h0)^2 / 4, the largest that term can be.
  const double h0 = 10.0, h1 = 2.5;
  const double k0h0 = 0.05, omega = k0h0 * std::sqrt(g * h0) / h0;  // first order; kh differs by 0.04 %
  const auto r = transform_to_site(components(omega, {0.0}, {1.0}), contours(0.0, h0, h1));
  ASSERT_TRUE(r.site_summary);
  const double ratio = r.site_summary->hs_m / r.offshore.hs_m;
  const double green = std::pow(h0 / h1, 0.25);
  const double kh = wave_number(omega, h0, g) * h0;
  const double tolerance = kh * kh / 4.0;
  EXPECT_NEAR(ratio / green, 1.0, tolerance);
  // And the leading-order error term itself, to its own next order (kh)^4.
  const double predicted = -(kh * kh) * (1.0 - h1 / h0) / 4.0;
  EXPECT_NEAR(ratio / green - 1.0, predicted, 5.0 * std::pow(kh, 4));
  std::printf("[measured] Green's law 10 -> 2.5 m at k0h0 = %.4f: ratio %.6f, Green %.6f, rel. error %.2e "
              "(predicted %.2e, allowed %.2e)\n",
              kh, ratio, green, ratio / green - 1.0, predicted, tolerance);
}

// ----- refraction ----------------------------------------------------------------------------------

TEST(SiteTransformation, ObliqueComponentFollowsSnellsLaw) {
  const double omega = 0.6, h0 = 100.0, h1 = 10.0;
  const double k0 = wave_number(omega, h0, g), k1 = wave_number(omega, h1, g);
  const double cg0 = group_velocity(omega, h0, g), cg1 = group_velocity(omega, h1, g);
  // Two frames: alpha0 = +40 deg to a normal at 300 deg (wrapping past north), and -55 deg to a
  // normal at 20 deg (the direction 325 deg).
  for (const auto& [shoreward, alpha0] : {std::pair{300.0 * deg, 40.0 * deg}, std::pair{20.0 * deg, -55.0 * deg}}) {
    const double direction = std::fmod(shoreward + alpha0 + 2.0 * pi, 2.0 * pi);
    const auto r = transform_to_site(components(omega, {direction}, {1.0}), contours(shoreward, h0, h1));
    const double alpha1_closed = std::asin(k0 / k1 * std::sin(alpha0));
    const double alpha1 = angle_between(r.site.direction_rad(0, 0), shoreward);
    const double factor_closed = (cg0 * std::cos(alpha0)) / (cg1 * std::cos(alpha1_closed));
    EXPECT_NEAR(alpha1, alpha1_closed, 1e-12);
    EXPECT_NEAR(r.energy_factor(0, 0) / factor_closed, 1.0, 1e-12);
    EXPECT_NEAR(r.site_summary->hs_m / r.offshore.hs_m, std::sqrt(factor_closed), 1e-12);
    EXPECT_EQ(r.fate[0], ComponentFate::reaches);
    // Refraction turns the wave towards the normal, on the side it came from.
    EXPECT_LT(std::abs(alpha1), std::abs(alpha0));
    EXPECT_GT(alpha1 * alpha0, 0.0);
    std::printf("[measured] Snell alpha0 %.1f deg -> alpha1 %.6f deg (closed %.6f), factor %.6f (closed %.6f)\n",
                alpha0 / deg, alpha1 / deg, alpha1_closed / deg, r.energy_factor(0, 0), factor_closed);
  }
}

TEST(SiteTransformation, SpectralFormMatchesLonguetHiggins) {
  // Longuet-Higgins (1957): per unit direction, E1(omega, theta1) / E0(omega, theta0) =
  // (k1 c_g0) / (k0 c_g1). The site's density per radian is a component's variance over the
  // width of its refracted direction bin (central differences of the refracted directions).
  const double omega = 0.5, h0 = 80.0, h1 = 6.0;
  std::vector<double> directions, share;
  for (int a = -60; a <= 60; ++a) {
    directions.push_back(a * deg);
    share.push_back(1e-3 * (1.0 + 0.5 * std::sin(a * deg)));  // smooth, not symmetric
  }
  const auto r = transform_to_site(components(omega, directions, share), contours(0.0, h0, h1));
  const double closed = (wave_number(omega, h1, g) * group_velocity(omega, h0, g)) /
                        (wave_number(omega, h0, g) * group_velocity(omega, h1, g));
  double worst = 0.0;
  for (Eigen::Index j = 1; j + 1 < static_cast<Eigen::Index>(directions.size()); ++j) {
    const double bin1 = 0.5 * angle_between(r.site.direction_rad(0, j + 1), r.site.direction_rad(0, j - 1));
    const double per_rad_1 = r.site.density(0, j) * 0.01 / bin1;
    const double per_rad_0 = share[static_cast<std::size_t>(j)] / deg;
    worst = std::max(worst, std::abs(per_rad_1 / per_rad_0 / closed - 1.0));
  }
  EXPECT_LT(worst, 1e-3);  // central differences of a 1 deg grid: O(1e-4)
  std::printf("[measured] Longuet-Higgins density ratio (k1 cg0)/(k0 cg1) = %.6f, worst rel. error %.2e over +-59 deg\n",
              closed, worst);
}

TEST(SiteTransformation, DeepToDeepLeavesTheSpectrumUnchanged) {
  // kh >= 13.8 at both depths for omega >= 0.3 rad/s: tanh kh = 1 to 1e-11, so neither k nor c_g
  // changes, and neither does any component.
  SiteGrid grid;
  grid.frequencies.omega_min_rad_s = 0.3;
  grid.frequencies.count = 200;
  for (const double shoreward : {0.0, 135.0 * deg}) {
    const auto sea = jonswap_sea(2.5, 10.0, shoreward, Spreading{SpreadingKind::cos_n, 2.0});
    const auto r = transform_sea_state(sea, contours(shoreward, 4000.0, 1500.0), grid);
    const auto offshore = offshore_spectrum(sea, grid);
    EXPECT_LT(density_difference(offshore, r.site), 1e-9);
    EXPECT_LT(direction_difference(offshore, r.site), 1e-9);
    EXPECT_EQ(r.dropped_fraction(), 0.0);  // cos^2 is 0 at and beyond 90 deg from the mean
    ASSERT_TRUE(r.site_summary);
    EXPECT_NEAR(r.site_summary->hs_m / r.offshore.hs_m, 1.0, 1e-9);
    EXPECT_NEAR(r.site_summary->tz_s / r.offshore.tz_s, 1.0, 1e-9);
    EXPECT_NEAR(r.site_summary->tp_s / r.offshore.tp_s, 1.0, 1e-9);
    EXPECT_NEAR(angle_between(r.site_summary->mean_direction_rad, shoreward), 0.0, 1e-9);
    // The summary itself: Hs and Tp of the JONSWAP given, Tz by the DNV relation.
    EXPECT_NEAR(r.offshore.hs_m / 2.5, 1.0, 5e-3);
    EXPECT_NEAR(r.offshore.tp_s / 10.0, 1.0, 5e-3);
    EXPECT_NEAR(r.offshore.tz_s / (10.0 * tz_over_tp(3.3)), 1.0, 5e-3);
    std::printf("[measured] deep to deep, normal %g deg: density change %.2e, direction change %.2e rad; offshore Hs %.5f m "
                "(2.5), Tp %.5f s (10), Tz %.5f s (DNV %.5f)\n",
                shoreward / deg, density_difference(offshore, r.site), direction_difference(offshore, r.site), r.offshore.hs_m,
                r.offshore.tp_s, r.offshore.tz_s, 10.0 * tz_over_tp(3.3));
  }
}

TEST(SiteTransformation, OnlyTheEndDepthsMatter) {
  const auto sea = jonswap_sea(3.0, 9.0, 75.0 * deg, Spreading{SpreadingKind::cos_2s, 10.0});
  SiteGrid grid;
  grid.frequencies.count = 120;
  grid.direction_count = 90;
  const auto offshore = offshore_spectrum(sea, grid);
  const double shoreward = 35.0 * deg;
  const double straight[] = {30.0, 12.0};
  const double winding[] = {30.0, 22.0, 27.0, 15.0, 18.0, 9.0, 4.0, 12.0};  // never deeper than offshore
  const auto a = transform_along_profile(offshore, shoreward, straight);
  const auto b = transform_along_profile(offshore, shoreward, winding);
  const auto c = transform_to_site(offshore, contours(shoreward, 30.0, 12.0));
  EXPECT_LT(density_difference(a.site, b.site), 1e-12);
  EXPECT_LT(direction_difference(a.site, b.site), 1e-12);
  EXPECT_EQ(density_difference(a.site, c.site), 0.0);
  EXPECT_NEAR(a.site_summary->hs_m, b.site_summary->hs_m, 1e-12);
  EXPECT_EQ(a.fate, b.fate);
  EXPECT_EQ(a.turned_back_fraction, 0.0);
  EXPECT_EQ(b.turned_back_fraction, 0.0);
  EXPECT_GT(a.travelling_offshore_fraction, 0.0);  // cos-2s reaches past 40 deg from the mean
  EXPECT_EQ(a.travelling_offshore_fraction, b.travelling_offshore_fraction);
  // And it did change: the site is shallower and the sea turned towards the normal.
  EXPECT_GT(std::abs(a.site_summary->hs_m - a.offshore.hs_m), 0.01);
  EXPECT_LT(std::abs(angle_between(a.site_summary->mean_direction_rad, shoreward)),
            std::abs(angle_between(a.offshore.mean_direction_rad, shoreward)));
  std::printf("[measured] path independence: density difference %.2e, direction difference %.2e rad; "
              "Hs %.4f -> %.4f m, mean direction %.2f -> %.2f deg\n",
              density_difference(a.site, b.site), direction_difference(a.site, b.site), a.offshore.hs_m,
              a.site_summary->hs_m, a.offshore.mean_direction_rad / deg, a.site_summary->mean_direction_rad / deg);
}

TEST(SiteTransformation, APathDeeperThanOffshoreTurnsObliqueComponentsBack) {
  // Over a trench the along-contour wavenumber k0 sin alpha0 can exceed k(h): those components
  // turn back before the site and are reported, which the end depths alone would not show.
  const double omega = 0.7;
  std::vector<double> directions, share;
  for (int a = -85; a <= 85; a += 5) {
    directions.push_back(a * deg);
    share.push_back(0.01);
  }
  const auto offshore = components(omega, directions, share);
  const double trench[] = {20.0, 60.0, 10.0};
  const double direct[] = {20.0, 10.0};
  const auto t = transform_along_profile(offshore, 0.0, trench);
  const auto d = transform_along_profile(offshore, 0.0, direct);
  const double k20 = wave_number(omega, 20.0, g), k60 = wave_number(omega, 60.0, g);
  double expected = 0.0;
  for (std::size_t j = 0; j < directions.size(); ++j) {
    const bool turns = k20 * std::abs(std::sin(directions[j])) >= k60;
    EXPECT_EQ(t.fate[j], turns ? ComponentFate::turned_back : ComponentFate::reaches) << directions[j] / deg;
    EXPECT_EQ(d.fate[j], ComponentFate::reaches);
    const auto c = static_cast<Eigen::Index>(j);
    if (turns) {
      expected += share[j];
    } else {
      EXPECT_NEAR(t.site.density(0, c), d.site.density(0, c), 1e-12 * d.site.density(0, c));
    }
  }
  EXPECT_GT(expected, 0.0);
  EXPECT_NEAR(t.turned_back_fraction, expected / variance(offshore), 1e-12);
  EXPECT_EQ(d.turned_back_fraction, 0.0);
  std::printf("[measured] trench 20 -> 60 -> 10 m: %.4f of the energy turned back (closed form %.4f)\n",
              t.turned_back_fraction, expected / variance(offshore));
}

TEST(SiteTransformation, OffshoreTravellingComponentsAreDroppedAndReported) {
  // 30 deg and 120 deg from a normal at 200 deg: the second travels offshore.
  const double shoreward = 200.0 * deg;
  const auto r = transform_to_site(components(0.6, {230.0 * deg, 320.0 * deg}, {1.0, 3.0}), contours(shoreward, 50.0, 10.0));
  EXPECT_EQ(r.fate[0], ComponentFate::reaches);
  EXPECT_EQ(r.fate[1], ComponentFate::travels_offshore);
  EXPECT_DOUBLE_EQ(r.travelling_offshore_fraction, 0.75);
  EXPECT_DOUBLE_EQ(r.dropped_fraction(), 0.75);
  EXPECT_EQ(r.site.density(0, 1), 0.0);
  EXPECT_EQ(r.energy_factor(0, 1), 0.0);
  EXPECT_GT(r.site.density(0, 0), 0.0);

  // A whole-circle cos-2s sea: the dropped fraction is the spreading's weight beyond 90 deg
  // (the directions exactly along the contours count as dropped).
  const auto sea = jonswap_sea(2.0, 8.0, shoreward + 50.0 * deg, Spreading{SpreadingKind::cos_2s, 2.0});
  SiteGrid grid;
  const auto spread = transform_sea_state(sea, contours(shoreward, 40.0, 15.0), grid);
  std::vector<double> directions;
  for (int j = 0; j < grid.direction_count; ++j) directions.push_back(2.0 * pi * j / grid.direction_count);
  const auto weights = direction_weights(sea.spreading, std::fmod(sea.mean_direction_rad, 2.0 * pi), directions);
  double beyond = 0.0;
  for (std::size_t j = 0; j < directions.size(); ++j)
    if (std::abs(angle_between(directions[j], shoreward)) >= 0.5 * pi - 1e-9) beyond += weights[j];
  EXPECT_NEAR(spread.travelling_offshore_fraction, beyond, 1e-12);
  EXPECT_GT(beyond, 0.05);
  std::printf("[measured] cos-2s (s = 2) 50 deg off the normal: %.4f of the energy travels offshore (weights %.4f)\n",
              spread.travelling_offshore_fraction, beyond);

  // Everything offshore-going: no site sea state, and all of it reported.
  const auto none = transform_to_site(components(0.6, {20.0 * deg}, {1.0}), contours(shoreward, 50.0, 10.0));
  EXPECT_FALSE(none.site_summary);
  EXPECT_DOUBLE_EQ(none.dropped_fraction(), 1.0);
}

TEST(SiteTransformation, BadInputNamesTheFieldAndBoundsAreRefusedAtOnce) {
  const auto ok = components(0.6, {0.0}, {1.0});
  EXPECT_NE(test::input_error_message([&] { (void)transform_to_site(ok, contours(0.0, 0.0, 10.0)); })
                .find("offshore_depth_m"),
            std::string::npos);
  EXPECT_NE(test::input_error_message([&] {
              (void)transform_to_site(ok, contours(0.0, 50.0, std::numeric_limits<double>::quiet_NaN()));
            }).find("site_depth_m"),
            std::string::npos);
  auto negative = ok;
  negative.density(0, 0) = -1.0;
  EXPECT_NE(test::input_error_message([&] { (void)transform_to_site(negative, contours(0.0, 50.0, 10.0)); })
                .find("density(0, 0) = -1"),
            std::string::npos);
  auto empty = ok;
  empty.density(0, 0) = 0.0;
  EXPECT_NE(test::input_error_message([&] { (void)transform_to_site(empty, contours(0.0, 50.0, 10.0)); })
                .find("no energy"),
            std::string::npos);

  // Sizes beyond the bounds, refused before any work.
  std::vector<double> omega, width;
  for (std::size_t i = 0; i <= max_site_frequencies; ++i) {
    omega.push_back(0.1 + 0.01 * static_cast<double>(i));
    width.push_back(0.01);
  }
  const double one[] = {0.0};
  const auto too_many = spectrum_on_directions(omega, width, one, Eigen::MatrixXd::Ones(static_cast<Eigen::Index>(omega.size()), 1));
  EXPECT_NE(test::input_error_message([&] { (void)transform_to_site(too_many, contours(0.0, 50.0, 10.0)); })
                .find("257 frequencies, violates 1 <= count <= 256"),
            std::string::npos);
  const std::vector<double> many_directions(max_site_directions + 1, 0.0);
  const auto too_wide = spectrum_on_directions({0.5}, {0.01}, many_directions,
                                               Eigen::MatrixXd::Ones(1, static_cast<Eigen::Index>(many_directions.size())));
  EXPECT_NE(test::input_error_message([&] { (void)transform_to_site(too_wide, contours(0.0, 50.0, 10.0)); })
                .find("361 direction columns"),
            std::string::npos);
  const std::vector<double> long_profile(max_profile_depths + 1, 10.0);
  EXPECT_NE(test::input_error_message([&] { (void)transform_along_profile(ok, 0.0, long_profile); }).find("depths_m"),
            std::string::npos);
  SiteGrid grid;
  grid.frequencies.count = 1'000'000;
  EXPECT_NE(test::input_error_message([&] {
              (void)offshore_spectrum(jonswap_sea(2.0, 8.0, 0.0, Spreading{}), grid);
            }).find("frequencies.count = 1000000 violates 3 <= count <= 256"),
            std::string::npos);
  grid = SiteGrid{};
  grid.direction_count = 361;
  EXPECT_NE(test::input_error_message([&] { (void)offshore_spectrum(jonswap_sea(2.0, 8.0, 0.0, Spreading{}), grid); })
                .find("direction_count = 361"),
            std::string::npos);
}

// ----- harbour amplification -------------------------------------------------------------------

namespace {
HarbourTable table_2x2(double a_6_0, double a_10_0, double a_6_90, double a_10_90) {
  HarbourTable t;
  t.source = "test table";
  t.period_s = {6.0, 10.0};
  t.direction_rad = {0.0, 90.0 * deg};
  t.amplification.resize(2, 2);
  t.amplification << a_6_0, a_6_90, a_10_0, a_10_90;
  return t;
}
}  // namespace

TEST(SiteTransformationHarbour, UniformFactorScalesHs) {
  HarbourTable t;
  t.period_s = {0.1, 100.0};
  t.direction_rad = {0.0, 2.0 * pi};
  t.amplification = Eigen::MatrixXd::Constant(2, 2, 1.7);
  const auto sea = jonswap_sea(2.0, 8.0, 240.0 * deg, Spreading{SpreadingKind::cos_2s, 6.0});
  const auto site = transform_sea_state(sea, contours(250.0 * deg, 60.0, 12.0));
  const auto h = amplify(site.site, t);
  ASSERT_TRUE(h.summary);
  EXPECT_NEAR(h.summary->hs_m / site.site_summary->hs_m, 1.7, 1e-12);
  EXPECT_NEAR(h.summary->tz_s, site.site_summary->tz_s, 1e-12);
  EXPECT_EQ(h.outside_fraction, 0.0);
}

TEST(SiteTransformationHarbour, FactorIsBilinearAndNotExtrapolated) {
  const auto t = table_2x2(1.0, 2.0, 3.0, 5.0);
  EXPECT_NEAR(*amplification_at(t, 8.0, 45.0 * deg), (1.0 + 2.0 + 3.0 + 5.0) / 4.0, 1e-12);
  // u = 0.25 along the period, v = 0.75 along the direction.
  const double expected = 0.75 * 0.25 * 1.0 + 0.25 * 0.25 * 2.0 + 0.75 * 0.75 * 3.0 + 0.25 * 0.75 * 5.0;
  EXPECT_NEAR(*amplification_at(t, 7.0, 67.5 * deg), expected, 1e-12);
  EXPECT_NEAR(*amplification_at(t, 10.0, 0.0), 2.0, 1e-12);
  EXPECT_NEAR(*amplification_at(t, 6.0, -270.0 * deg), 3.0, 1e-12);  // the same direction as 90 deg
  EXPECT_NEAR(*amplification_at(t, 6.0, 2.0 * pi - 1e-12), 1.0, 1e-9);  // rounding below 0 stays at 0
  EXPECT_FALSE(amplification_at(t, 5.9, 45.0 * deg));
  EXPECT_FALSE(amplification_at(t, 10.1, 45.0 * deg));
  EXPECT_FALSE(amplification_at(t, 8.0, 120.0 * deg));
  EXPECT_FALSE(amplification_at(t, 8.0, 350.0 * deg));
}

TEST(SiteTransformationHarbour, EnergyOutsideTheTableIsReportedOrRefused) {
  const auto t = table_2x2(2.0, 2.0, 2.0, 2.0);
  // 8 s at 30 deg (inside) with 1 m^2, 20 s at 30 deg (outside) with 0.25 m^2.
  Eigen::MatrixXd s(2, 1);
  s << 0.25 / 0.01, 1.0 / 0.01;
  const double dir[] = {30.0 * deg};
  const auto site = spectrum_on_directions({2.0 * pi / 20.0, 2.0 * pi / 8.0}, {0.01, 0.01}, dir, s);
  HarbourOptions lenient;
  lenient.max_outside_fraction = 0.5;
  const auto h = amplify(site, t, lenient);
  EXPECT_DOUBLE_EQ(h.outside_fraction, 0.2);
  EXPECT_EQ(h.spectrum.density(0, 0), 0.0);
  EXPECT_NEAR(h.summary->hs_m, 4.0 * std::sqrt(4.0 * 1.0), 1e-12);
  const std::string refused = test::input_error_message([&] { (void)amplify(site, t); });
  EXPECT_NE(refused.find("test table"), std::string::npos) << refused;
  EXPECT_NE(refused.find("20 % of the site's wave energy lies outside the table"), std::string::npos) << refused;
}

TEST(SiteTransformationHarbour, ReaderReadsAFullGrid) {
  const std::string text =
      "# harbour agitation model, berth 3\n"
      "direction_deg,amplification,period_s\n"
      "0,1.0,6\n"
      "90,3.0,6\n"
      "0,2.0,10\n"
      "90,5.0,10\n"
      "45,0.5,6\n"
      "45,0.7,10\n";
  const auto t = parse_harbour_table(text, "berth3.csv");
  EXPECT_EQ(t.source, "berth3.csv");
  ASSERT_EQ(t.period_s, (std::vector<double>{6.0, 10.0}));
  ASSERT_EQ(t.direction_rad.size(), 3u);
  EXPECT_NEAR(t.direction_rad[1], 45.0 * deg, 1e-15);
  EXPECT_EQ(t.amplification(0, 1), 0.5);
  EXPECT_EQ(t.amplification(1, 2), 5.0);
  EXPECT_NEAR(*amplification_at(t, 8.0, 67.5 * deg), (0.5 + 0.7 + 3.0 + 5.0) / 4.0, 1e-12);
  const auto folder = test::temporary_folder("site_transformation_harbour");
  const auto path = test::write_file(folder / "berth3.csv", text);
  const auto from_file = read_harbour_table(path.string());
  EXPECT_EQ(from_file.amplification, t.amplification);
}

TEST(SiteTransformationHarbour, ReaderRefusesIncompleteGridsAndBadCells) {
  const std::string header = "period_s,direction_deg,amplification\n";
  const auto message = [&](const std::string& rows) {
    return test::input_error_message([&] { (void)parse_harbour_table(header + rows, "harbour.csv"); });
  };
  const std::string missing = message("6,0,1\n6,90,1\n10,0,1\n");
  EXPECT_NE(missing.find("harbour.csv"), std::string::npos) << missing;
  EXPECT_NE(missing.find("incomplete grid: 2 periods x 2 directions need 4 rows, got 3; no row for period_s = 10, "
                         "direction_deg = 90"),
            std::string::npos)
      << missing;
  const std::string twice = message("6,0,1\n6,90,1\n10,0,1\n6,0,2\n10,90,1\n");
  EXPECT_NE(twice.find("harbour.csv: line 5: the cell period_s = 6, direction_deg = 0 is given twice (first on line 2)"),
            std::string::npos)
      << twice;
  const std::string negative = message("6,0,1\n6,90,-0.5\n10,0,1\n10,90,1\n");
  EXPECT_NE(negative.find("harbour.csv: line 3, column amplification: amplification = -0.5 violates factor >= 0"),
            std::string::npos)
      << negative;
  const std::string text = message("6,0,1\nsix,90,1\n10,0,1\n10,90,1\n");
  EXPECT_NE(text.find("harbour.csv: line 3, column period_s: expected a finite number, got 'six'"), std::string::npos) << text;
  const std::string zero_period = message("0,0,1\n0,90,1\n10,0,1\n10,90,1\n");
  EXPECT_NE(zero_period.find("line 2, column period_s"), std::string::npos) << zero_period;
  const std::string one_direction = message("6,0,1\n10,0,1\n");
  EXPECT_NE(one_direction.find("1 distinct directions, violates 2 <= count <= 360"), std::string::npos) << one_direction;
  const std::string wide = message("6,-10,1\n6,355,1\n10,-10,1\n10,355,1\n");
  EXPECT_NE(wide.find("span more than 360 deg"), std::string::npos) << wide;
  const std::string no_column = test::input_error_message(
      [&] { (void)parse_harbour_table("period_s,direction_deg,factor\n6,0,1\n", "harbour.csv"); });
  EXPECT_NE(no_column.find("missing column 'amplification'"), std::string::npos) << no_column;

  // 201 periods x 2 directions: the grid is complete but beyond the bound.
  std::string rows;
  for (int i = 1; i <= 201; ++i) rows += std::to_string(i) + ",0,1\n" + std::to_string(i) + ",90,1\n";
  const std::string many = message(rows);
  EXPECT_NE(many.find("201 distinct periods, violates 2 <= count <= 200"), std::string::npos) << many;
  // More rows than any table may have: refused before the grid is built.
  std::string huge;
  huge.reserve(1'000'000);
  for (std::size_t i = 0; i <= max_harbour_periods * max_harbour_directions; ++i) huge += "1,0,1\n";
  const std::string too_many = message(huge);
  EXPECT_NE(too_many.find("72001 rows, more than the 72000 cells"), std::string::npos) << too_many;
}
