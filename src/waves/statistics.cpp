#include "waves/statistics.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <boost/math/special_functions/beta.hpp>
#include <fmt/format.h>

#include "core/error.hpp"
#include "waves/detail/names.hpp"

namespace workability::waves {

namespace {
constexpr double two_pi = 2.0 * std::numbers::pi;

Eigen::Index index(std::size_t i) { return static_cast<Eigen::Index>(i); }

void check_grid(std::span<const double> w, std::size_t minimum) {
  if (w.size() < minimum)
    throw std::invalid_argument(
        fmt::format("frequency grid: expected at least {} points, got {}", minimum, w.size()));
  for (std::size_t i = 1; i < w.size(); ++i)
    if (!(w[i] > w[i - 1]))
      throw std::invalid_argument(fmt::format(
          "frequency grid: expected strictly ascending omega, got omega[{}] = {} after omega[{}] = {}", i, w[i],
          i - 1, w[i - 1]));
}
}  // namespace

// ----- integration --------------------------------------------------------------------------------

const char* to_string(Quadrature rule) {
  switch (rule) {
    case Quadrature::trapezoid: return "trapezoid";
    case Quadrature::simpson: return "simpson";
  }
  return "?";
}

Quadrature parse_quadrature(std::string_view text, const std::string& file, const std::string& where) {
  const std::string s = detail::lower(text);
  if (s == "trapezoid") return Quadrature::trapezoid;
  if (s == "simpson") return Quadrature::simpson;
  throw InputError(file, where, fmt::format("unknown quadrature '{}': expected one of trapezoid, simpson", text));
}

Eigen::VectorXd quadrature_weights(std::span<const double> w, Quadrature rule) {
  check_grid(w, 2);
  const std::size_t n = w.size();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(index(n));
  if (rule == Quadrature::trapezoid || n == 2) {
    for (std::size_t i = 0; i + 1 < n; ++i) {
      const double h = w[i + 1] - w[i];
      q(index(i)) += 0.5 * h;
      q(index(i + 1)) += 0.5 * h;
    }
    return q;
  }
  // Composite Simpson on unequal pairs of intervals: integral over [x0, x2] of the quadratic
  // through (x0, x1, x2) = (h0 + h1) / 6 [(2 - h1/h0) f0 + (h0 + h1)^2 / (h0 h1) f1 + (2 - h0/h1) f2].
  std::size_t i = 0;
  for (; i + 2 < n; i += 2) {
    const double h0 = w[i + 1] - w[i];
    const double h1 = w[i + 2] - w[i + 1];
    const double c = (h0 + h1) / 6.0;
    q(index(i)) += c * (2.0 - h1 / h0);
    q(index(i + 1)) += c * (h0 + h1) * (h0 + h1) / (h0 * h1);
    q(index(i + 2)) += c * (2.0 - h0 / h1);
  }
  if (i + 1 < n) {
    // One interval left, [x_{n-2}, x_{n-1}]: integrate the quadratic through the last three points
    // over it only.
    const double hp = w[n - 2] - w[n - 3];
    const double h = w[n - 1] - w[n - 2];
    q(index(n - 1)) += (2.0 * h * h + 3.0 * h * hp) / (6.0 * (hp + h));
    q(index(n - 2)) += (h * h + 3.0 * h * hp) / (6.0 * hp);
    q(index(n - 3)) -= h * h * h / (6.0 * hp * (hp + h));
  }
  return q;
}

MomentWeights moment_weights(std::span<const double> omega_rad_s, Quadrature rule) {
  MomentWeights m;
  m.w0 = quadrature_weights(omega_rad_s, rule);
  const Eigen::Map<const Eigen::ArrayXd> w(omega_rad_s.data(), index(omega_rad_s.size()));
  m.w1 = (m.w0.array() * w).matrix();
  m.w2 = (m.w1.array() * w).matrix();
  m.w4 = (m.w2.array() * w * w).matrix();
  return m;
}

// ----- moments ---------------------------------------------------------------------------------------

double SpectralMoments::sigma() const { return std::sqrt(m0); }
double SpectralMoments::tz_s() const { return two_pi * std::sqrt(m0 / m2); }
double SpectralMoments::t1_s() const { return two_pi * m0 / m1; }
double SpectralMoments::bandwidth() const { return std::sqrt(std::max(0.0, 1.0 - m2 * m2 / (m0 * m4))); }
SpectralMoments SpectralMoments::scaled(double factor) const {
  const double f2 = factor * factor;
  return {m0 * f2, m1 * f2, m2 * f2, m4 * f2};
}

SpectralMoments moments(const MomentWeights& q, const Eigen::Ref<const Eigen::VectorXd>& s) {
  if (s.size() != q.w0.size())
    throw std::invalid_argument(
        fmt::format("moments: expected a spectrum of {} values (the frequency grid), got {}", q.w0.size(), s.size()));
  return {q.w0.dot(s), q.w1.dot(s), q.w2.dot(s), q.w4.dot(s)};
}

SpectralMoments moments(std::span<const double> omega_rad_s, const Eigen::Ref<const Eigen::VectorXd>& spectrum,
                        Quadrature rule) {
  return moments(moment_weights(omega_rad_s, rule), spectrum);
}

// ----- response spectra ------------------------------------------------------------------------------

Eigen::VectorXd response_spectrum(const Eigen::MatrixXd& rao_squared, const Eigen::MatrixXd& directional) {
  if (rao_squared.rows() != directional.rows() || rao_squared.cols() != directional.cols())
    throw std::invalid_argument(fmt::format(
        "response_spectrum: expected |H|^2 of {} x {} (frequencies x directions of the directional spectrum), "
        "got {} x {}",
        directional.rows(), directional.cols(), rao_squared.rows(), rao_squared.cols()));
  return rao_squared.cwiseProduct(directional).rowwise().sum();
}

Eigen::VectorXd spread_rao_squared(const Eigen::MatrixXd& rao_squared, std::span<const double> weights) {
  if (index(weights.size()) != rao_squared.cols())
    throw std::invalid_argument(fmt::format(
        "spread_rao_squared: expected {} direction weights (the columns of |H|^2), got {}", rao_squared.cols(),
        weights.size()));
  const Eigen::Map<const Eigen::VectorXd> w(weights.data(), index(weights.size()));
  return rao_squared * w;
}

SpectralMoments response_moments(const MomentWeights& q, const Eigen::VectorXd& g, const Eigen::VectorXd& s) {
  if (g.size() != q.w0.size() || s.size() != q.w0.size())
    throw std::invalid_argument(fmt::format("response_moments: expected vectors of {} values, got {} and {}",
                                            q.w0.size(), g.size(), s.size()));
  const Eigen::VectorXd r = g.cwiseProduct(s);
  return {q.w0.dot(r), q.w1.dot(r), q.w2.dot(r), q.w4.dot(r)};
}

// ----- Rayleigh ----------------------------------------------------------------------------------------

double significant_amplitude(const SpectralMoments& m) { return 2.0 * m.sigma(); }
double characteristic_amplitude(const SpectralMoments& m) { return 2.0 * std::numbers::sqrt2 * m.sigma(); }

double mpm_in_oscillations(const SpectralMoments& m, double oscillations) {
  if (!(oscillations > 1.0) || !std::isfinite(oscillations))
    throw std::invalid_argument(
        fmt::format("mpm_in_oscillations: expected more than 1 oscillation, got {}", oscillations));
  return m.sigma() * std::sqrt(2.0 * std::log(oscillations));
}

double mpm_in_duration(const SpectralMoments& m, double duration_s) {
  if (!(duration_s > 0.0) || !std::isfinite(duration_s))
    throw std::invalid_argument(fmt::format("mpm_in_duration: expected a duration > 0 s, got {}", duration_s));
  if (m.m0 == 0.0) return 0.0;  // no response at all: Tz is undefined but every maximum is 0
  const double n = duration_s / m.tz_s();
  if (!(n > 1.0))
    throw std::invalid_argument(fmt::format(
        "mpm_in_duration: the duration {} s holds N = {} <= 1 response oscillations (Tz = {} s)", duration_s, n,
        m.tz_s()));
  return mpm_in_oscillations(m, n);
}

double exceedance_probability(const SpectralMoments& m, double amplitude) {
  return cdf_complement(Rayleigh{m.sigma()}, amplitude);
}

double pdf(const Rayleigh& d, double u) {
  if (!(u > 0.0)) return 0.0;
  const double s2 = d.sigma * d.sigma;
  return u / s2 * std::exp(-0.5 * u * u / s2);
}
double cdf(const Rayleigh& d, double u) {
  if (!(u > 0.0)) return 0.0;
  return -std::expm1(-0.5 * u * u / (d.sigma * d.sigma));
}
double cdf_complement(const Rayleigh& d, double u) {
  if (!(u > 0.0)) return 1.0;
  return std::exp(-0.5 * u * u / (d.sigma * d.sigma));
}
double quantile(const Rayleigh& d, double p) { return d.sigma * std::sqrt(-2.0 * std::log1p(-p)); }
double quantile_complement(const Rayleigh& d, double q) { return d.sigma * std::sqrt(-2.0 * std::log(q)); }

// ----- order statistics --------------------------------------------------------------------------------

std::vector<std::string> validate(const OrderStatistic& s) {
  std::vector<std::string> m;
  if (!(s.parent.sigma > 0.0) || !std::isfinite(s.parent.sigma))
    m.push_back(fmt::format("parent.sigma = {} violates 0 < sigma < inf", s.parent.sigma));
  if (s.k < 1) m.push_back(fmt::format("k = {} violates k >= 1", s.k));
  if (!(s.n >= s.k) || !std::isfinite(s.n))
    m.push_back(fmt::format("n = {} violates n >= k (= {})", s.n, s.k));
  return m;
}

namespace {
void require_valid(const OrderStatistic& s) {
  if (const auto m = validate(s); !m.empty()) throw std::invalid_argument(m.front());
}
double a_of(const OrderStatistic& s) { return static_cast<double>(s.k); }
double b_of(const OrderStatistic& s) { return s.n - static_cast<double>(s.k) + 1.0; }
}  // namespace

double log_pdf(const OrderStatistic& s, double v) {
  require_valid(s);
  if (!(v > 0.0)) return -std::numeric_limits<double>::infinity();
  const double k = static_cast<double>(s.k);
  const double sigma = s.parent.sigma;
  const double x = 0.5 * (v / sigma) * (v / sigma);       // -ln(1 - F)
  const double log_f = std::log(v) - 2.0 * std::log(sigma) - x;  // Rayleigh density
  const double log_cdf = std::log(-std::expm1(-x));       // ln F, accurate for small x
  const double log_coefficient = std::lgamma(s.n + 1.0) - std::lgamma(k) - std::lgamma(s.n - k + 1.0);
  return log_coefficient + log_f + (s.n - k) * log_cdf - (k - 1.0) * x;
}

double pdf(const OrderStatistic& s, double v) { return std::exp(log_pdf(s, v)); }

// P(k-th largest <= v) = P(fewer than k of n exceed v) = I_F(n-k+1, k) = 1 - I_Q(k, n-k+1),
// Q = 1 - F = exp(-v^2 / (2 sigma^2)) taken directly, so that tails near F = 1 keep their digits.
double cdf(const OrderStatistic& s, double v) {
  require_valid(s);
  if (!(v > 0.0)) return 0.0;
  return boost::math::ibetac(a_of(s), b_of(s), cdf_complement(s.parent, v));
}

double cdf_complement(const OrderStatistic& s, double v) {
  require_valid(s);
  if (!(v > 0.0)) return 1.0;
  return boost::math::ibeta(a_of(s), b_of(s), cdf_complement(s.parent, v));
}

double quantile(const OrderStatistic& s, double p) {
  require_valid(s);
  if (!(p > 0.0 && p < 1.0))
    throw std::invalid_argument(fmt::format("quantile of an order statistic: expected 0 < p < 1, got {}", p));
  const double q = boost::math::ibetac_inv(a_of(s), b_of(s), p);  // Q with 1 - I_Q(k, n-k+1) = p
  return quantile_complement(s.parent, q);
}

double mode(const OrderStatistic& s) {
  require_valid(s);
  const double k = static_cast<double>(s.k);
  // d ln g_k / dv * sigma, with t = v / sigma: 1/t - k t + (n - k) t / (exp(t^2/2) - 1).
  const auto slope = [&](double t) { return 1.0 / t - k * t + (s.n - k) * t / std::expm1(0.5 * t * t); };
  double lo = 1e-8;
  double hi = std::sqrt(2.0 * std::log(s.n) + 2.0) + 1.0;
  while (slope(hi) > 0.0) hi *= 2.0;
  for (int it = 0; it < 200 && (hi - lo) > 1e-12 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (slope(mid) > 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi) * s.parent.sigma;
}

ConfidenceBand confidence_band(const OrderStatistic& s, double lower_p, double upper_p) {
  if (!(lower_p > 0.0 && lower_p < upper_p && upper_p < 1.0))
    throw std::invalid_argument(
        fmt::format("confidence_band: expected 0 < lower_p < upper_p < 1, got {} and {}", lower_p, upper_p));
  return {lower_p, upper_p, quantile(s, lower_p), mode(s), quantile(s, upper_p)};
}

// ----- statistic ---------------------------------------------------------------------------------------

const char* to_string(Statistic statistic) {
  switch (statistic) {
    case Statistic::mpm_n: return "mpm-n";
    case Statistic::mpm_duration: return "mpm-duration";
    case Statistic::significant: return "significant";
    case Statistic::characteristic: return "characteristic";
    case Statistic::rms: return "rms";
    case Statistic::quasi_static: return "quasi-static";
    case Statistic::record_max: return "record-max";
  }
  return "?";
}

Statistic parse_statistic(std::string_view text, const std::string& file, const std::string& where) {
  const std::string s = detail::lower(text);
  for (auto st : {Statistic::mpm_n, Statistic::mpm_duration, Statistic::significant, Statistic::characteristic,
                  Statistic::rms, Statistic::quasi_static, Statistic::record_max})
    if (s == to_string(st)) return st;
  throw InputError(file, where,
                   fmt::format("unknown statistic '{}': expected one of mpm-n, mpm-duration, significant, "
                               "characteristic, rms, quasi-static, record-max",
                               text));
}

std::vector<std::string> validate(const StatisticSpec& spec) {
  std::vector<std::string> m;
  if (spec.statistic == Statistic::mpm_n && (!(spec.oscillations > 1.0) || !std::isfinite(spec.oscillations)))
    m.push_back(fmt::format("oscillations = {} violates oscillations > 1 (mpm-n)", spec.oscillations));
  if (spec.statistic == Statistic::mpm_duration && (!(spec.duration_s > 0.0) || !std::isfinite(spec.duration_s)))
    m.push_back(fmt::format("duration_s = {} violates duration_s > 0 (mpm-duration)", spec.duration_s));
  return m;
}

double statistic_value(const StatisticSpec& spec, const SpectralMoments& m) {
  if (const auto messages = validate(spec); !messages.empty()) throw std::invalid_argument(messages.front());
  switch (spec.statistic) {
    case Statistic::mpm_n: return mpm_in_oscillations(m, spec.oscillations);
    case Statistic::mpm_duration: return mpm_in_duration(m, spec.duration_s);
    case Statistic::significant: return significant_amplitude(m);
    case Statistic::characteristic: return characteristic_amplitude(m);
    case Statistic::rms: return m.sigma();
    case Statistic::quasi_static:
    case Statistic::record_max: break;
  }
  throw std::invalid_argument(std::string(to_string(spec.statistic)) + " is not a statistic of a spectrum");
}

std::string describe(const StatisticSpec& s) {
  switch (s.statistic) {
    case Statistic::mpm_n: return fmt::format("mpm-n (most probable maximum in N = {:g} oscillations)", s.oscillations);
    case Statistic::mpm_duration:
      return fmt::format("mpm-duration (most probable maximum in T = {:g} s, N = T / Tz)", s.duration_s);
    case Statistic::significant: return "significant (2 sigma)";
    case Statistic::characteristic: return "characteristic (2 sqrt(2) sigma)";
    case Statistic::rms: return "rms (sigma)";
    case Statistic::quasi_static: return "quasi-static (under the mean loads of the sea state)";
    case Statistic::record_max: return "record-max (the largest value over a simulated record)";
  }
  return to_string(s.statistic);
}

}  // namespace workability::waves
