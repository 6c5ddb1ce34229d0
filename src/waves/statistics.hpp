// Short-term statistics of a linear response in a stationary sea state (docs/method.md section 3).
//
// Takes sampled spectra (values on a frequency grid) and |H(omega, beta)|^2 matrices; gives
// spectral moments, response spectra, Rayleigh amplitude statistics and Ochi-Bolton order
// statistics. Nothing here knows RAO types: a response is a matrix of |H|^2 values.
//
//   m_n = integral omega^n S_R(omega) d omega        S_R = sum_j |H(omega, beta_j)|^2 S(omega, beta_j)
//   sigma = sqrt(m0), Tz = 2 pi sqrt(m0 / m2), T1 = 2 pi m0 / m1
//   significant single amplitude 2 sigma; characteristic 2 sqrt(2) sigma (Sea21, berthed ships)
//   Rayleigh amplitudes P(a > u) = exp(-u^2 / (2 m0)) (computed directly, never as 1 - cdf)
//   most probable maximum (MPM) single amplitude in N oscillations sigma sqrt(2 ln N),
//   in a duration T: N = T / Tz of the response (MARIN 1986 eq. 14 in single amplitudes)
//   Ochi & Bolton: density of the k-th largest of N amplitudes
//     g_k(v) = N! / ((k-1)! (N-k)!) f(v) F(v)^{N-k} (1 - F(v))^{k-1}
//   evaluated in logs (N ~ 1000-5000); its cdf is the regularised incomplete beta function
//   I_F(N-k+1, k) (Boost.Math), which gives quantiles (confidence margins) without sampling.
//
// Linear scaling: at fixed spectral shape every amplitude statistic here is proportional to Hs,
// and Tz does not depend on Hs. Evaluate once at Hs = 1 m and multiply by Hs (moments by Hs^2).
//
// Cheap path for many sea states (see bench/waves_bench.cpp):
//   const auto q = moment_weights(omega);                      // once per frequency grid
//   const auto g = spread_rao_squared(rao2, weights);          // once per response and heading
//   for each period: s1 = density(unit_hs_spectrum, omega)      // once per period
//                    m = response_moments(q, g, s1); value = statistic_value(spec, m) * hs
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Dense>

namespace workability::waves {

// ----- integration on a frequency grid -------------------------------------------------------

/// Integration rule over a possibly non-uniform grid.
///  trapezoid: exact for linear integrands; positive weights (robust on coarse RAO grids).
///  simpson:   composite Simpson on pairs of unequal intervals (3-point interpolating quadratic,
///             exact for quadratics); an odd interval count ends with the matching 3-point
///             formula for the last interval. Weights can be negative where neighbouring
///             intervals differ by more than a factor 2.
enum class Quadrature { trapezoid, simpson };
/// "trapezoid", "simpson".
[[nodiscard]] const char* to_string(Quadrature rule);
[[nodiscard]] Quadrature parse_quadrature(std::string_view text, const std::string& file, const std::string& where);

/// Weights q with integral f d omega ~ sum_i q_i f(omega_i) [rad/s]; size = omega_rad_s.size().
/// omega_rad_s strictly ascending, size >= 2 (>= 3 for simpson; with 2 it falls back to trapezoid).
/// Throws std::invalid_argument on an unsorted or too short grid.
[[nodiscard]] Eigen::VectorXd quadrature_weights(std::span<const double> omega_rad_s,
                                                 Quadrature rule = Quadrature::trapezoid);

/// Quadrature weights times omega^n, so that m_n = w_n . S (one dot product per moment).
struct MomentWeights {
  Eigen::VectorXd w0;  ///< q_i            [rad/s]
  Eigen::VectorXd w1;  ///< q_i omega_i    [rad^2/s^2]
  Eigen::VectorXd w2;  ///< q_i omega_i^2  [rad^3/s^3]
  Eigen::VectorXd w4;  ///< q_i omega_i^4  [rad^5/s^5]
};
[[nodiscard]] MomentWeights moment_weights(std::span<const double> omega_rad_s,
                                           Quadrature rule = Quadrature::trapezoid);

// ----- spectral moments ------------------------------------------------------------------------

/// Moments of a (response) spectrum in [unit^2 (rad/s)^n]; unit = the response's unit (m, rad,
/// m/s^2 ...). Note m4 of an omega^-5 tail grows with the grid's upper limit (log divergence):
/// it depends on the truncation and is reported for bandwidth estimates only.
struct SpectralMoments {
  double m0 = 0.0;  ///< [unit^2]
  double m1 = 0.0;  ///< [unit^2 rad/s]
  double m2 = 0.0;  ///< [unit^2 rad^2/s^2]
  double m4 = 0.0;  ///< [unit^2 rad^4/s^4]

  [[nodiscard]] double sigma() const;  ///< sqrt(m0) = RMS [unit]
  [[nodiscard]] double tz_s() const;   ///< 2 pi sqrt(m0 / m2) [s]; needs m2 > 0
  [[nodiscard]] double t1_s() const;   ///< 2 pi m0 / m1 [s]; needs m1 > 0
  /// Spectral bandwidth epsilon = sqrt(1 - m2^2 / (m0 m4)) [-] (Cartwright & Longuet-Higgins 1956).
  [[nodiscard]] double bandwidth() const;
  /// The same moments for a sea with Hs scaled by `factor` (moments scale by factor^2).
  [[nodiscard]] SpectralMoments scaled(double factor) const;
};

[[nodiscard]] SpectralMoments moments(const MomentWeights& weights, const Eigen::Ref<const Eigen::VectorXd>& spectrum);
/// Moments of spectrum (values at omega_rad_s, same size) by the given rule.
[[nodiscard]] SpectralMoments moments(std::span<const double> omega_rad_s,
                                      const Eigen::Ref<const Eigen::VectorXd>& spectrum,
                                      Quadrature rule = Quadrature::trapezoid);

// ----- response spectra --------------------------------------------------------------------------

/// S_R(omega_i) = sum_j rao_squared(i, j) * directional(i, j) [unit^2 s/rad], size nw.
/// rao_squared: |H(omega_i, beta_j)|^2 [(unit/m)^2], nw x nb; directional: S(omega_i, beta_j)
/// [m^2 s/rad per direction] (waves/sea_state.hpp), nw x nb. Throws std::invalid_argument
/// ("expected nw x nb, got ...") when the shapes differ.
[[nodiscard]] Eigen::VectorXd response_spectrum(const Eigen::MatrixXd& rao_squared, const Eigen::MatrixXd& directional);

/// G(omega_i) = sum_j rao_squared(i, j) weights_j [(unit/m)^2], size nw: |H|^2 averaged over
/// the directional spreading. For a single-component sea, S_R = G * S (elementwise).
/// weights size = rao_squared.cols().
[[nodiscard]] Eigen::VectorXd spread_rao_squared(const Eigen::MatrixXd& rao_squared, std::span<const double> weights);

/// Moments of S_R = spread_rao2 .* point_spectrum, without forming S_R (all vectors size nw).
[[nodiscard]] SpectralMoments response_moments(const MomentWeights& weights, const Eigen::VectorXd& spread_rao2,
                                               const Eigen::VectorXd& point_spectrum);

// ----- Rayleigh amplitude statistics -----------------------------------------------------------

/// Significant single amplitude 2 sigma [unit] (crest-to-trough 4 sigma).
[[nodiscard]] double significant_amplitude(const SpectralMoments& m);
/// "Characteristic" single amplitude 2 sqrt(2) sigma [unit] (CAMERI Sea21 berthed-ship criteria).
[[nodiscard]] double characteristic_amplitude(const SpectralMoments& m);
/// Most probable maximum single amplitude in n oscillations, sigma sqrt(2 ln n) [unit]; n > 1.
[[nodiscard]] double mpm_in_oscillations(const SpectralMoments& m, double oscillations);
/// Most probable maximum single amplitude in a duration [s]: n = duration_s / Tz (response Tz).
[[nodiscard]] double mpm_in_duration(const SpectralMoments& m, double duration_s);
/// P(amplitude > u) = exp(-u^2 / (2 m0)) [-], computed directly (accurate for tiny tails).
[[nodiscard]] double exceedance_probability(const SpectralMoments& m, double amplitude);

/// The Rayleigh distribution of amplitudes, scale sigma = sqrt(m0) [unit], > 0.
struct Rayleigh {
  double sigma = 1.0;  ///< [unit], > 0
};
[[nodiscard]] double pdf(const Rayleigh& d, double u);             ///< [1/unit]
[[nodiscard]] double cdf(const Rayleigh& d, double u);             ///< P(a <= u) = -expm1(-u^2/(2 sigma^2))
[[nodiscard]] double cdf_complement(const Rayleigh& d, double u);  ///< P(a > u) = exp(-u^2/(2 sigma^2))
[[nodiscard]] double quantile(const Rayleigh& d, double p);        ///< u with P(a <= u) = p, 0 <= p < 1
[[nodiscard]] double quantile_complement(const Rayleigh& d, double q);  ///< u with P(a > u) = q, 0 < q <= 1

// ----- Ochi-Bolton order statistics ------------------------------------------------------------

/// The k-th largest of n independent Rayleigh amplitudes (Ochi 1973; Ochi & Bolton).
struct OrderStatistic {
  Rayleigh parent;       ///< distribution of one amplitude
  double n = 1000.0;     ///< number of amplitudes (oscillations) [-], >= k; real n allowed (duration / Tz)
  int k = 1;             ///< rank: 1 = the largest [-], >= 1
};
/// Messages naming field, value and rule; empty when valid.
[[nodiscard]] std::vector<std::string> validate(const OrderStatistic& s);

[[nodiscard]] double log_pdf(const OrderStatistic& s, double v);  ///< ln g_k(v); -inf for v <= 0
[[nodiscard]] double pdf(const OrderStatistic& s, double v);      ///< g_k(v) [1/unit]
[[nodiscard]] double cdf(const OrderStatistic& s, double v);      ///< P(k-th largest <= v)
[[nodiscard]] double cdf_complement(const OrderStatistic& s, double v);  ///< P(k-th largest > v)
[[nodiscard]] double quantile(const OrderStatistic& s, double p);  ///< v with cdf = p, 0 < p < 1
/// The mode of g_k [unit] (g_k is log-concave, so the root of d ln g_k / dv is unique; found by
/// bisection to a relative 1e-12). For k = 1 it approaches sigma sqrt(2 ln n) as n grows.
[[nodiscard]] double mode(const OrderStatistic& s);

/// Confidence margins on the k-th largest, as drawn on Rayleigh plots.
struct ConfidenceBand {
  double lower_p = 0.05;  ///< probability of the lower margin [-]
  double upper_p = 0.95;  ///< probability of the upper margin [-]
  double lower = 0.0;     ///< quantile(lower_p) [unit]
  double mode = 0.0;      ///< most probable value [unit]
  double upper = 0.0;     ///< quantile(upper_p) [unit]
};
/// Throws std::invalid_argument unless 0 < lower_p < upper_p < 1 and s is valid.
[[nodiscard]] ConfidenceBand confidence_band(const OrderStatistic& s, double lower_p = 0.05, double upper_p = 0.95);

// ----- the statistic a criterion names -----------------------------------------------------------

enum class Statistic {
  mpm_n,           ///< most probable maximum single amplitude in N oscillations
  mpm_duration,    ///< most probable maximum single amplitude in a duration (N = T / Tz)
  significant,     ///< 2 sigma
  characteristic,  ///< 2 sqrt(2) sigma
  rms,             ///< sigma
  /// Not a statistic of a response spectrum: the value of a quasi-static check in the sea state
  /// (the thrusters' utilisation under the mean loads). Only responses computed that way take it.
  quasi_static,
  /// Not a statistic of a response spectrum either: the largest value over a simulated record
  /// (time-domain responses, such as a berthed ship's line tensions).
  record_max,
};
/// "mpm-n", "mpm-duration", "significant", "characteristic", "rms", "quasi-static", "record-max".
[[nodiscard]] const char* to_string(Statistic statistic);
/// Accepts the names of to_string (case-insensitive); throws InputError(file, where, ...) listing them.
[[nodiscard]] Statistic parse_statistic(std::string_view text, const std::string& file, const std::string& where);

/// A statistic with its parameter.
struct StatisticSpec {
  Statistic statistic = Statistic::mpm_n;
  double oscillations = 1000.0;  ///< N for mpm_n [-], > 1
  double duration_s = 10800.0;   ///< T for mpm_duration [s], > 0 (3 h)
};
/// Messages naming field, value and rule; empty when valid (only the parameter in use is checked).
[[nodiscard]] std::vector<std::string> validate(const StatisticSpec& spec);
/// The statistic in words for notes and reports, e.g. "mpm-n (most probable maximum in N = 1000
/// oscillations)".
[[nodiscard]] std::string describe(const StatisticSpec& spec);

/// The statistic's value [unit] for a response with moments m. mpm_duration needs m.m2 > 0.
/// Throws std::invalid_argument when spec is invalid or (mpm_duration) N = T / Tz <= 1, and
/// for quasi_static and record_max, which no spectrum gives.
[[nodiscard]] double statistic_value(const StatisticSpec& spec, const SpectralMoments& m);

}  // namespace workability::waves
