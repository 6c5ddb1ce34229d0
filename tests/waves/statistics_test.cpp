#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "core/error.hpp"
#include "waves/sea_state.hpp"
#include "waves/spectrum.hpp"
#include "waves/statistics.hpp"

using namespace workability;
using namespace workability::waves;

namespace {
constexpr double deg = std::numbers::pi / 180.0;

Spectrum jonswap(double hs, double tp, double gamma = 3.3) {
  SpectrumParameters p;
  p.hs_m = hs;
  p.period_s = tp;
  p.gamma = gamma;
  return make_spectrum(p);
}

// A non-uniform grid: steps 0.05..0.15 in a golden-ratio sequence (neighbouring steps differ
// by up to a factor 3).
std::vector<double> uneven_grid(std::size_t n) {
  std::vector<double> w{0.3};
  for (std::size_t i = 1; i < n; ++i) {
    const double u = std::fmod(0.6180339887 * static_cast<double>(i), 1.0);
    w.push_back(w.back() + 0.05 + 0.1 * u);
  }
  return w;
}

double integrate(const Eigen::VectorXd& q, const std::vector<double>& x, double (*f)(double)) {
  double s = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) s += q(static_cast<Eigen::Index>(i)) * f(x[i]);
  return s;
}

// Trapezoid integral of g over [0, v_max] on n intervals.
template <class F>
double trapezoid(F g, double v_max, int n) {
  double s = 0.5 * (g(0.0) + g(v_max));
  for (int i = 1; i < n; ++i) s += g(v_max * i / n);
  return s * v_max / n;
}
}  // namespace

TEST(Quadrature, TrapezoidIsExactForLinesAndSimpsonForQuadraticsOnUnevenGrids) {
  for (std::size_t n : {2u, 3u, 10u, 11u}) {
    const auto x = uneven_grid(n);
    const double a = x.front(), b = x.back();
    const auto line = [](double t) { return 2.0 - 3.0 * t; };
    const auto quad = [](double t) { return 1.0 + t - 4.0 * t * t; };
    const double exact_line = 2.0 * (b - a) - 1.5 * (b * b - a * a);
    const double exact_quad = (b - a) + 0.5 * (b * b - a * a) - 4.0 / 3.0 * (b * b * b - a * a * a);
    EXPECT_NEAR(integrate(quadrature_weights(x, Quadrature::trapezoid), x, line), exact_line, 1e-12) << n;
    if (n >= 3) {
      EXPECT_NEAR(integrate(quadrature_weights(x, Quadrature::simpson), x, quad), exact_quad, 1e-12) << n;
    }
  }
  // The trapezoid rule is not exact for a quadratic: the test above could fail.
  const auto x = uneven_grid(11);
  EXPECT_GT(std::abs(integrate(quadrature_weights(x), x, [](double t) { return t * t; }) -
                     (std::pow(x.back(), 3) - std::pow(x.front(), 3)) / 3.0),
            1e-4);
  EXPECT_THROW((void)quadrature_weights(std::vector<double>{1.0, 1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW((void)quadrature_weights(std::vector<double>{1.0}), std::invalid_argument);
  EXPECT_EQ(parse_quadrature("Simpson", "f", "w"), Quadrature::simpson);
  EXPECT_THROW((void)parse_quadrature("gauss", "f", "w"), InputError);
}

TEST(ResponseStatistics, UnitHeaveRaoGivesSignificantAmplitudeHsOverTwoAndTheMpm) {
  const auto omega = frequency_grid();
  std::vector<double> dirs;
  for (int j = 0; j < 24; ++j) dirs.push_back(15.0 * j * deg);
  const Eigen::MatrixXd unit = Eigen::MatrixXd::Ones(static_cast<Eigen::Index>(omega.size()), 24);
  const double n = 1000.0;
  for (double hs : {1.0, 3.5}) {
    for (double tp : {5.0, 10.0, 18.0}) {
      const auto spectrum = jonswap(hs, tp);
      for (const Spreading sp : {Spreading{}, Spreading{SpreadingKind::cos_n, 2.0}, Spreading{SpreadingKind::cos_2s, 5.0}}) {
        const SeaState sea{{SeaComponent{spectrum, 180.0 * deg, sp}}};
        const auto m = moments(omega, response_spectrum(unit, directional_spectrum(sea, omega, dirs)));
        // m0 is within 0.5 % of Hs^2/16, so amplitudes are within 0.25 %.
        EXPECT_NEAR(significant_amplitude(m) / (hs / 2.0), 1.0, 0.0025) << hs << " " << tp;
        EXPECT_NEAR(mpm_in_oscillations(m, n) / (hs / 4.0 * std::sqrt(2.0 * std::log(n))), 1.0, 0.0025);
        EXPECT_NEAR(characteristic_amplitude(m) / (hs / std::numbers::sqrt2), 1.0, 0.0025);
        // The heave Tz is the wave Tz (same spectrum).
        EXPECT_NEAR(m.tz_s(), moments(omega, density(spectrum, omega)).tz_s(), 1e-12 * m.tz_s());
      }
    }
  }
}

TEST(ResponseStatistics, EveryStatisticScalesExactlyWithHs) {
  const auto omega = frequency_grid();
  const std::vector<double> dirs{90.0 * deg, 135.0 * deg, 180.0 * deg, 225.0 * deg, 270.0 * deg};
  Eigen::MatrixXd h2(static_cast<Eigen::Index>(omega.size()), 5);
  for (Eigen::Index i = 0; i < h2.rows(); ++i)
    for (Eigen::Index j = 0; j < 5; ++j)
      h2(i, j) = (1.0 + 0.2 * static_cast<double>(j)) / (1.0 + std::pow(omega[static_cast<std::size_t>(i)] - 0.6, 2) * 20.0);
  const auto weights = direction_weights({SpreadingKind::cos_n, 2.0}, 180.0 * deg, dirs);
  const auto q = moment_weights(omega);
  const Eigen::VectorXd g = spread_rao_squared(h2, weights);
  const auto unit = jonswap(1.0, 9.0);
  const auto m1 = response_moments(q, g, density(unit, omega));
  for (double hs : {0.5, 2.0, 7.25}) {
    const auto m = response_moments(q, g, density(with_hs(unit, hs), omega));
    EXPECT_NEAR(m.tz_s(), m1.tz_s(), 1e-12 * m1.tz_s());
    for (auto st : {Statistic::mpm_n, Statistic::mpm_duration, Statistic::significant, Statistic::characteristic,
                    Statistic::rms}) {
      const StatisticSpec spec{st, 1500.0, 3.0 * 3600.0};
      EXPECT_NEAR(statistic_value(spec, m), hs * statistic_value(spec, m1), 1e-12 * hs * statistic_value(spec, m1))
          << to_string(st);
    }
    const auto scaled = m1.scaled(hs);
    EXPECT_NEAR(scaled.m2, m.m2, 1e-12 * m.m2);
  }
  // The cheap path (spread |H|^2 times the point spectrum) equals the general one.
  const SeaState sea{{SeaComponent{unit, 180.0 * deg, {SpreadingKind::cos_n, 2.0}}}};
  const auto general = moments(q, response_spectrum(h2, directional_spectrum(sea, omega, dirs)));
  EXPECT_NEAR(general.m0, m1.m0, 1e-14 * m1.m0);
  EXPECT_NEAR(general.m4, m1.m4, 1e-13 * m1.m4);
}

TEST(ResponseStatistics, MpmInADurationUsesTheResponseZeroCrossingPeriod) {
  SpectralMoments m{4.0, 0.0, 4.0 * std::pow(2.0 * std::numbers::pi / 8.0, 2), 0.0};  // sigma 2, Tz 8 s
  EXPECT_NEAR(m.tz_s(), 8.0, 1e-12);
  EXPECT_NEAR(mpm_in_duration(m, 3.0 * 3600.0), 2.0 * std::sqrt(2.0 * std::log(10800.0 / 8.0)), 1e-12);
  EXPECT_EQ(mpm_in_duration(SpectralMoments{}, 3600.0), 0.0);  // no response at all
  EXPECT_THROW((void)mpm_in_duration(m, 4.0), std::invalid_argument);
  EXPECT_THROW((void)mpm_in_oscillations(m, 1.0), std::invalid_argument);
  EXPECT_NEAR(exceedance_probability(m, 4.0), std::exp(-2.0), 1e-15);  // P(a > significant) = e^-2
}

TEST(SpectralMoments, PeriodsAndBandwidthFollowTheirDefinitions) {
  const SpectralMoments m{2.0, 1.0, 0.5, 0.5};
  EXPECT_NEAR(m.tz_s(), 2.0 * std::numbers::pi * 2.0, 1e-12);  // 2 pi sqrt(2 / 0.5)
  EXPECT_NEAR(m.t1_s(), 2.0 * std::numbers::pi * 2.0, 1e-12);  // 2 pi 2 / 1
  EXPECT_NEAR(m.bandwidth(), std::sqrt(0.75), 1e-15);          // sqrt(1 - 0.25 / 1)
  // A narrow band (a single frequency: m2^2 = m0 m4) has epsilon = 0.
  const std::vector<double> omega{0.9, 1.0, 1.1};
  Eigen::VectorXd spike(3);
  spike << 0.0, 1.0, 0.0;
  EXPECT_NEAR(moments(omega, spike).bandwidth(), 0.0, 1e-7);
  EXPECT_NEAR(moments(omega, spike).tz_s(), 2.0 * std::numbers::pi, 1e-12);
}

TEST(ResponseStatistics, ShapeMismatchesSayWhatWasExpected) {
  try {
    (void)response_spectrum(Eigen::MatrixXd::Ones(3, 2), Eigen::MatrixXd::Ones(3, 4));
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "response_spectrum: expected |H|^2 of 3 x 4 (frequencies x directions of the directional "
                 "spectrum), got 3 x 2");
  }
  EXPECT_THROW((void)spread_rao_squared(Eigen::MatrixXd::Ones(3, 2), std::vector<double>{1.0}), std::invalid_argument);
}

TEST(Rayleigh, TailsAreComputedDirectly) {
  const Rayleigh d{0.5};
  for (double u : {0.01, 0.3, 1.0, 2.0}) {
    EXPECT_NEAR(cdf(d, u) + cdf_complement(d, u), 1.0, 1e-15);
    EXPECT_NEAR(quantile(d, cdf(d, u)), u, 1e-12 * u);
    EXPECT_NEAR(quantile_complement(d, cdf_complement(d, u)), u, 1e-12 * u);
  }
  // Ten sigma: exp(-50) = 1.9e-22, where 1 - cdf is 0 in double precision.
  EXPECT_NEAR(cdf_complement(d, 5.0), std::exp(-50.0), 1e-14 * std::exp(-50.0));
  EXPECT_EQ(1.0 - cdf(d, 5.0), 0.0);
  // Tiny amplitudes keep their digits in the cdf too: F ~ u^2 / (2 sigma^2).
  EXPECT_NEAR(cdf(d, 1e-9), 2e-18, 1e-30);
  EXPECT_NEAR(trapezoid([&](double u) { return pdf(d, u); }, 6.0, 6000), 1.0, 1e-6);
}

TEST(OrderStatistic, DensityIntegratesToOneForLargeN) {
  for (double n : {1000.0, 5000.0, 2345.6}) {
    for (int k : {1, 3, 10}) {
      const OrderStatistic s{Rayleigh{1.3}, n, k};
      const double v_max = 1.3 * (std::sqrt(2.0 * std::log(n)) + 4.0);
      EXPECT_NEAR(trapezoid([&](double v) { return pdf(s, v); }, v_max, 20000), 1.0, 1e-7) << n << " " << k;
    }
  }
}

TEST(OrderStatistic, CdfAgreesWithTheIntegralOfTheDensityAndWithClosedFormsForTheLargest) {
  const OrderStatistic s{Rayleigh{1.0}, 3000.0, 4};
  for (double v : {3.0, 3.6, 4.2}) {
    EXPECT_NEAR(trapezoid([&](double x) { return pdf(s, x); }, v, 20000), cdf(s, v), 1e-7) << v;
    EXPECT_NEAR(cdf(s, v) + cdf_complement(s, v), 1.0, 1e-14);
  }
  // k = 1: P(max <= v) = F(v)^N, so quantile(p) = sigma sqrt(-2 ln(1 - p^(1/N))).
  const OrderStatistic largest{Rayleigh{2.0}, 1000.0, 1};
  for (double v : {6.0, 7.5, 9.0})
    EXPECT_NEAR(cdf(largest, v), std::pow(cdf(Rayleigh{2.0}, v), 1000.0), 1e-13);
  for (double p : {0.05, 0.5, 0.95})
    EXPECT_NEAR(quantile(largest, p), 2.0 * std::sqrt(-2.0 * std::log(-std::expm1(std::log(p) / 1000.0))), 1e-9);
}

TEST(OrderStatistic, ModeOfTheLargestApproachesTheRayleighMpm) {
  double previous = 1.0;
  for (double n : {100.0, 1000.0, 1e4, 1e6}) {
    const OrderStatistic s{Rayleigh{0.8}, n, 1};
    const double v = mode(s);
    const double mpm = 0.8 * std::sqrt(2.0 * std::log(n));
    const double relative = std::abs(v / mpm - 1.0);
    EXPECT_LT(relative, previous) << n;
    previous = relative;
    if (n >= 1000.0) {
      EXPECT_LT(relative, 0.01) << n;
    }
    // It is the maximum of the density.
    EXPECT_GT(pdf(s, v), pdf(s, v * 0.999));
    EXPECT_GT(pdf(s, v), pdf(s, v * 1.001));
  }
  // Measured: 1.3e-3 at n = 1e6 (the exact mode exceeds sigma sqrt(2 ln n) by about
  // sigma / (2 ln n)^1.5).
  EXPECT_LT(previous, 0.002);
}

TEST(OrderStatistic, ConfidenceBandBracketsTheMode) {
  const OrderStatistic s{Rayleigh{1.0}, 2000.0, 1};
  const auto band = confidence_band(s);
  EXPECT_LT(band.lower, band.mode);
  EXPECT_LT(band.mode, band.upper);
  EXPECT_NEAR(cdf(s, band.lower), 0.05, 1e-12);
  EXPECT_NEAR(cdf(s, band.upper), 0.95, 1e-12);
  // Lower-ranked maxima are smaller.
  EXPECT_LT(mode(OrderStatistic{Rayleigh{1.0}, 2000.0, 5}), band.mode);
  EXPECT_EQ(validate(OrderStatistic{Rayleigh{1.0}, 3.0, 5}).at(0), "n = 3 violates n >= k (= 5)");
  EXPECT_THROW((void)confidence_band(s, 0.9, 0.1), std::invalid_argument);
  EXPECT_THROW((void)pdf(OrderStatistic{Rayleigh{-1.0}, 10.0, 1}, 1.0), std::invalid_argument);
}

TEST(Statistic, NamesRoundTripAndSpecsAreValidated) {
  for (auto st : {Statistic::mpm_n, Statistic::mpm_duration, Statistic::significant, Statistic::characteristic,
                  Statistic::rms, Statistic::quasi_static, Statistic::record_max})
    EXPECT_EQ(parse_statistic(to_string(st), "f", "w"), st);
  try {
    (void)parse_statistic("mpm", "criteria/dsv.toml", "field criterion.heave.statistic");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "criteria/dsv.toml: field criterion.heave.statistic: unknown statistic 'mpm': expected one of "
                 "mpm-n, mpm-duration, significant, characteristic, rms, quasi-static, record-max");
  }
  EXPECT_TRUE(validate(StatisticSpec{}).empty());
  EXPECT_EQ(validate(StatisticSpec{Statistic::mpm_n, 0.5, 1.0}).at(0),
            "oscillations = 0.5 violates oscillations > 1 (mpm-n)");
  EXPECT_EQ(validate(StatisticSpec{Statistic::mpm_duration, 1000.0, -3.0}).at(0),
            "duration_s = -3 violates duration_s > 0 (mpm-duration)");
  EXPECT_TRUE(validate(StatisticSpec{Statistic::significant, 0.0, 0.0}).empty());
  const SpectralMoments m{9.0, 1.0, 1.0, 1.0};
  EXPECT_DOUBLE_EQ(statistic_value({Statistic::rms}, m), 3.0);
  EXPECT_DOUBLE_EQ(statistic_value({Statistic::significant}, m), 6.0);
  EXPECT_DOUBLE_EQ(statistic_value({Statistic::characteristic}, m), 6.0 * std::numbers::sqrt2);
  EXPECT_DOUBLE_EQ(statistic_value({Statistic::mpm_n, 1000.0}, m), 3.0 * std::sqrt(2.0 * std::log(1000.0)));
  // The largest over a simulated record is no statistic of a spectrum.
  EXPECT_THROW((void)statistic_value({Statistic::record_max}, m), std::invalid_argument);
}
