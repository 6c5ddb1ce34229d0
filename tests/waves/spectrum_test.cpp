#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/error.hpp"
#include "waves/spectrum.hpp"
#include "waves/statistics.hpp"

using namespace workability;
using namespace workability::waves;

namespace {
// The tolerance asked on m0 = Hs^2/16 (default grid, trapezoid rule).
constexpr double m0_tolerance = 0.005;

Spectrum jonswap(double hs, double tp, double gamma) {
  SpectrumParameters p;
  p.hs_m = hs;
  p.period_s = tp;
  p.gamma = gamma;
  return make_spectrum(p);
}

// A grid fine and wide enough that truncation and quadrature errors are far below the effects
// tested with it (0.02..100 rad/s, relative step 0.05 %).
std::vector<double> reference_grid() { return frequency_grid({0.02, 100.0, 17000}); }
}  // namespace

TEST(SpectrumParameters, DefaultsAreValid) { EXPECT_TRUE(validate(SpectrumParameters{}).empty()); }

TEST(Spectrum, JonswapAndPiersonMoskowitzHaveM0OfHsSquaredOver16OnTheDefaultGrid) {
  const auto omega = frequency_grid();
  const double hs = 2.5;
  for (double gamma : {1.0, 1.5, 2.0, 3.3, 4.0, 5.0}) {
    for (double tp : {3.0, 4.0, 6.0, 8.0, 10.0, 12.0, 16.0, 20.0}) {
      const auto s = jonswap(hs, tp, gamma);
      for (auto rule : {Quadrature::trapezoid, Quadrature::simpson}) {
        const double m0 = moments(omega, density(s, omega), rule).m0;
        EXPECT_NEAR(m0 / (hs * hs / 16.0), 1.0, m0_tolerance)
            << "gamma " << gamma << " Tp " << tp << " " << to_string(rule);
      }
    }
  }
  SpectrumParameters pm;
  pm.shape = SpectrumShape::pierson_moskowitz;
  pm.hs_m = hs;
  for (double tp : {3.0, 8.0, 20.0}) {
    pm.period_s = tp;
    const double m0 = moments(omega, density(make_spectrum(pm), omega)).m0;
    EXPECT_NEAR(m0 / (hs * hs / 16.0), 1.0, m0_tolerance) << "PM Tp " << tp;
  }
}

TEST(Spectrum, PiersonMoskowitzMomentsMatchClosedForms) {
  // S = A w^-5 exp(-B w^-4), A = 5/16 Hs^2 wp^4, B = 5/4 wp^4:
  // m_n = A/4 B^((n-4)/4) Gamma((4-n)/4), so m0 = Hs^2/16, m1 = A/4 B^(-3/4) Gamma(3/4),
  // m2 = A/4 sqrt(pi/B), Tz/Tp = (5 pi / 4)^(-1/4).
  SpectrumParameters p;
  p.shape = SpectrumShape::pierson_moskowitz;
  p.hs_m = 3.0;
  p.period_s = 9.0;
  const auto s = make_spectrum(p);
  const auto omega = reference_grid();
  const auto m = moments(omega, density(s, omega), Quadrature::simpson);
  const double wp = s.omega_peak_rad_s();
  const double a = 5.0 / 16.0 * 9.0 * std::pow(wp, 4);
  const double b = 1.25 * std::pow(wp, 4);
  EXPECT_NEAR(m.m0 / (9.0 / 16.0), 1.0, 1e-6);
  EXPECT_NEAR(m.m1 / (a / 4.0 * std::pow(b, -0.75) * std::tgamma(0.75)), 1.0, 1e-5);
  // m2's w^-3 tail beyond 100 rad/s holds A / (2 * 100^2), 3e-5 of m2 here.
  EXPECT_NEAR(m.m2 / (a / 4.0 * std::sqrt(std::numbers::pi / b)), 1.0, 1e-4);
  EXPECT_NEAR(m.tz_s() / s.tp_s, std::pow(1.25 * std::numbers::pi, -0.25), 1e-4);
}

TEST(Spectrum, TzOverTpFollowsDnvRpC205) {
  // DNV-RP-C205 (2010) 3.5.5.4, as quoted in the issue: 0.7118, 0.7777, 0.8052.
  EXPECT_NEAR(tz_over_tp(1.0), 0.7118, 5e-5);
  EXPECT_NEAR(tz_over_tp(3.3), 0.7777, 5e-5);
  EXPECT_NEAR(tz_over_tp(5.0), 0.8052, 5e-5);
  EXPECT_NEAR(jonswap_normalisation(3.3), 1.0 - 0.287 * std::log(3.3), 1e-15);
}

TEST(Spectrum, NumericalTzOfTheSpectrumAgreesWithTheDnvRelation) {
  // 2 pi sqrt(m0/m2) of S itself against the polynomial: the fit is good to 0.2 % (largest at
  // gamma = 1, where the exact PM ratio is 0.71038 and the polynomial gives 0.71177).
  const auto fine = reference_grid();
  const auto coarse = frequency_grid();
  for (double gamma : {1.0, 2.0, 3.3, 5.0}) {
    for (double tp : {5.0, 10.0, 15.0}) {
      const auto s = jonswap(1.0, tp, gamma);
      const double tz_fine = moments(fine, density(s, fine), Quadrature::simpson).tz_s();
      EXPECT_NEAR(tz_fine / s.tz_s(), 1.0, 0.0025) << "gamma " << gamma << " Tp " << tp;
      // T1 = 2 pi m0 / m1 against its DNV polynomial (0.22 % at gamma = 1: exact PM
      // (5/4)^(-1/4) / Gamma(3/4) = 0.77177, polynomial 0.77346).
      const double t1_fine = moments(fine, density(s, fine), Quadrature::simpson).t1_s();
      EXPECT_NEAR(t1_fine / s.t1_s(), 1.0, 0.0025) << "gamma " << gamma << " Tp " << tp;
      // On the default grid the missing w^-3 tail of m2 above 15 rad/s lengthens Tz a little more.
      const double tz_coarse = moments(coarse, density(s, coarse)).tz_s();
      EXPECT_NEAR(tz_coarse / s.tz_s(), 1.0, 0.005) << "default grid, gamma " << gamma << " Tp " << tp;
    }
  }
}

TEST(Spectrum, PeriodKindsConvertWithTheDnvRelations) {
  SpectrumParameters p;
  p.gamma = 3.3;
  p.period_s = 7.0;
  p.period_kind = PeriodKind::tz;
  const auto by_tz = make_spectrum(p);
  EXPECT_NEAR(by_tz.tp_s, 7.0 / 0.7776828517, 1e-9);
  EXPECT_NEAR(by_tz.tz_s(), 7.0, 1e-12);
  p.period_kind = PeriodKind::t1;
  EXPECT_NEAR(make_spectrum(p).t1_s(), 7.0, 1e-12);
  p.shape = SpectrumShape::pierson_moskowitz;
  p.period_kind = PeriodKind::tz;
  const auto pm = make_spectrum(p);
  EXPECT_EQ(pm.gamma, 1.0);
  EXPECT_EQ(pm.normalisation, 1.0);
  EXPECT_NEAR(pm.tp_s, 7.0 / 0.7117741, 1e-9);
}

TEST(Spectrum, PiersonMoskowitzIsJonswapWithGammaOne) {
  SpectrumParameters p;
  p.gamma = 1.0;
  p.hs_m = 2.0;
  const auto j = make_spectrum(p);
  p.shape = SpectrumShape::pierson_moskowitz;
  p.gamma = 3.3;  // ignored for PM
  const auto pm = make_spectrum(p);
  for (double w : {0.3, 0.5, 0.628, 0.8, 1.5, 3.0}) EXPECT_DOUBLE_EQ(density(j, w), density(pm, w));
}

TEST(Spectrum, DensityScalesWithHsSquaredAndVanishesAtZeroFrequency) {
  const auto s1 = jonswap(1.0, 10.0, 3.3);
  const auto s3 = with_hs(s1, 3.0);
  for (double w : {0.2, 0.5, 0.63, 0.7, 1.2, 4.0}) EXPECT_NEAR(density(s3, w), 9.0 * density(s1, w), 1e-15);
  EXPECT_EQ(density(s1, 0.0), 0.0);
  EXPECT_EQ(density(s1, -1.0), 0.0);
  // The peak is at wp and JONSWAP raises it by gamma over the normalised PM.
  SpectrumParameters pm;
  pm.shape = SpectrumShape::pierson_moskowitz;
  const double wp = s1.omega_peak_rad_s();
  EXPECT_NEAR(density(s1, wp) / density(make_spectrum(pm), wp), 3.3 * (1.0 - 0.287 * std::log(3.3)), 1e-12);
  EXPECT_GT(density(s1, wp), density(s1, wp * 0.99));
  EXPECT_GT(density(s1, wp), density(s1, wp * 1.01));
}

TEST(SpectrumParameters, BadValuesAreNamedWithTheRule) {
  SpectrumParameters p;
  p.hs_m = 0.0;
  p.period_s = -3.0;
  p.gamma = 0.8;
  const auto m = validate(p);
  ASSERT_EQ(m.size(), 3u);
  EXPECT_EQ(m[0], "hs_m = 0 violates 0 < hs_m < inf (significant wave height in m)");
  EXPECT_EQ(m[1], "period_s = -3 (tp) violates 0 < period_s < inf (a wave period in s)");
  EXPECT_EQ(m[2],
            "gamma = 0.8 violates 1 <= gamma <= 7 (the DNV-RP-C205 range of the JONSWAP peak "
            "enhancement factor)");
  p = SpectrumParameters{};
  p.hs_m = -1.0;
  try {
    (void)make_spectrum(p, "criteria/dsv.toml");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "criteria/dsv.toml: hs_m = -1 violates 0 < hs_m < inf (significant wave height "
                 "in m)");
  }
  // A peak period below 2 s is valid but draws the unit-slip warning, also when given as Tz.
  p = SpectrumParameters{};
  EXPECT_TRUE(warnings(p).empty());
  p.period_s = 0.6;  // rad/s given as a period?
  EXPECT_TRUE(validate(p).empty());
  ASSERT_EQ(warnings(p).size(), 1u);
  EXPECT_EQ(warnings(p)[0],
            "period_s = 0.6 (tp) gives a peak period of 0.6 s, below 2 s: a classic unit slip "
            "(a frequency given where a period in seconds is expected?)");
  p.period_s = 1.5;
  p.period_kind = PeriodKind::tz;  // Tp = 1.5 / 0.7777 = 1.93 s
  EXPECT_EQ(warnings(p).size(), 1u);
  p.period_s = 2.5;
  EXPECT_TRUE(warnings(p).empty());
  p = SpectrumParameters{};
  p.period_s = std::nan("");
  EXPECT_THROW((void)make_spectrum(p), InputError);
  // gamma is not checked for PM, where it is ignored.
  p = SpectrumParameters{};
  p.shape = SpectrumShape::pierson_moskowitz;
  p.gamma = 0.0;
  EXPECT_TRUE(validate(p).empty());
}

TEST(SpectrumShape, NamesRoundTripAndAliasesParse) {
  for (auto s : {SpectrumShape::jonswap, SpectrumShape::pierson_moskowitz})
    EXPECT_EQ(parse_spectrum_shape(to_string(s), "f", "w"), s);
  for (const char* alias : {"PM", "Bretschneider", "ISSC", "modified-pierson-moskowitz"})
    EXPECT_EQ(parse_spectrum_shape(alias, "f", "w"), SpectrumShape::pierson_moskowitz);
  try {
    (void)parse_spectrum_shape("jonswop", "study.toml", "field sea.spectrum");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "study.toml: field sea.spectrum: unknown spectrum 'jonswop': expected one of jonswap, "
                 "pierson-moskowitz (also accepted for the same shape: pm, bretschneider, issc, "
                 "modified-pierson-moskowitz)");
  }
  for (auto k : {PeriodKind::tp, PeriodKind::tz, PeriodKind::t1}) EXPECT_EQ(parse_period_kind(to_string(k), "f", "w"), k);
  EXPECT_THROW((void)parse_period_kind("tm02", "f", "w"), InputError);
}

TEST(FrequencyGrid, IsGeometricBetweenItsEnds) {
  const auto w = frequency_grid();
  ASSERT_EQ(w.size(), 256u);
  EXPECT_EQ(w.front(), 0.1);
  EXPECT_EQ(w.back(), 15.0);
  const double ratio = w[1] / w[0];
  for (std::size_t i = 1; i < w.size(); ++i) EXPECT_NEAR(w[i] / w[i - 1], ratio, 1e-12);
  EXPECT_NEAR(ratio, std::pow(150.0, 1.0 / 255.0), 1e-14);
  EXPECT_TRUE(validate(FrequencyGridOptions{}).empty());
  EXPECT_THROW((void)frequency_grid({1.0, 0.5, 10}), InputError);
  EXPECT_THROW((void)frequency_grid({0.0, 5.0, 10}), InputError);
  EXPECT_EQ(validate(FrequencyGridOptions{0.1, 15.0, 2}).at(0), "count = 2 violates count >= 3");
}

TEST(Spectrum, ExactNormalisationGivesM0OfHsSquaredOver16ForAnyGamma) {
  const auto omega = reference_grid();
  for (double gamma : {1.0, 1.5, 2.0, 3.3, 4.0, 5.0, 7.0}) {
    SpectrumParameters p;
    p.hs_m = 2.0;
    p.gamma = gamma;
    p.exact_normalisation = true;
    const auto s = make_spectrum(p);
    EXPECT_NEAR(moments(omega, density(s, omega), Quadrature::simpson).m0 / 0.25, 1.0, 1e-6) << gamma;
    // The DNV fit agrees with it to 0.33 % up to gamma = 5 (a second check of both).
    if (gamma <= 5.0) {
      EXPECT_NEAR(jonswap_normalisation(gamma) / s.normalisation, 1.0, 0.0033) << gamma;
    }
  }
  EXPECT_NEAR(jonswap_exact_normalisation(1.0), 1.0, 1e-15);
  // At gamma = 7 the DNV normalisation is 1.75 % low.
  EXPECT_NEAR(jonswap_normalisation(7.0) / jonswap_exact_normalisation(7.0), 1.0 - 0.0175, 0.001);
}
