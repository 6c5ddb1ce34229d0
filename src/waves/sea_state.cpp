#include "waves/sea_state.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "core/error.hpp"
#include "waves/detail/names.hpp"

namespace workability::waves {

const char* to_string(SpreadingKind kind) {
  switch (kind) {
    case SpreadingKind::long_crested: return "long-crested";
    case SpreadingKind::cos_2s: return "cos-2s";
    case SpreadingKind::cos_n: return "cos-n";
  }
  return "?";
}

SpreadingKind parse_spreading_kind(std::string_view text, const std::string& file, const std::string& where) {
  const std::string s = detail::lower(text);
  for (auto kind : {SpreadingKind::long_crested, SpreadingKind::cos_2s, SpreadingKind::cos_n})
    if (s == to_string(kind)) return kind;
  throw InputError(file, where,
                   fmt::format("unknown spreading '{}': expected one of long-crested, cos-2s, cos-n", text));
}

std::vector<std::string> validate(const Spreading& spreading) {
  std::vector<std::string> m;
  if (spreading.kind != SpreadingKind::long_crested &&
      (!(spreading.exponent > 0.0) || !std::isfinite(spreading.exponent)))
    m.push_back(fmt::format("exponent = {} violates 0 < exponent < inf ({} spreading)",
                            spreading.exponent, to_string(spreading.kind)));
  return m;
}

namespace {
constexpr double two_pi = 2.0 * std::numbers::pi;
// Angle from the mean to a direction, in [-pi, pi] [rad].
double angle_from(double mean, double direction) { return std::remainder(direction - mean, two_pi); }
}  // namespace

std::vector<double> direction_weights(const Spreading& spreading, double mean_direction_rad,
                                      std::span<const double> direction_rad) {
  if (direction_rad.empty()) throw InputError("directions", "", "no directions given: expected at least one");
  if (const auto messages = validate(spreading); !messages.empty())
    throw InputError("directions", "", messages.front());
  const std::size_t nb = direction_rad.size();
  std::vector<double> w(nb, 0.0);
  std::vector<double> delta(nb);
  for (std::size_t j = 0; j < nb; ++j) delta[j] = angle_from(mean_direction_rad, direction_rad[j]);

  if (spreading.kind == SpreadingKind::long_crested) {
    // A direction equal to the mean (to 1e-9 rad) takes all; otherwise interpolate linearly
    // between the nearest direction on each side.
    constexpr double same = 1e-9;
    std::size_t plus = nb, minus = nb;
    for (std::size_t j = 0; j < nb; ++j) {
      if (std::abs(delta[j]) <= same) {
        w[j] = 1.0;
        return w;
      }
      if (delta[j] > 0.0 && (plus == nb || delta[j] < delta[plus])) plus = j;
      if (delta[j] < 0.0 && (minus == nb || delta[j] > delta[minus])) minus = j;
    }
    if (plus == nb || minus == nb)
      throw InputError("directions", "",
                       fmt::format("long-crested mean direction {} deg is not among the {} directions given "
                                   "and cannot be interpolated between them",
                                   mean_direction_rad * 180.0 / std::numbers::pi, nb));
    const double span = delta[plus] - delta[minus];
    w[plus] = -delta[minus] / span;
    w[minus] = delta[plus] / span;
    return w;
  }

  // log D at each direction (large exponents would underflow otherwise).
  constexpr double minus_inf = -std::numeric_limits<double>::infinity();
  std::vector<double> log_d(nb, minus_inf);
  double max_log = minus_inf;
  for (std::size_t j = 0; j < nb; ++j) {
    if (spreading.kind == SpreadingKind::cos_2s) {
      const double c = std::cos(0.5 * delta[j]);  // >= 0 for |delta| <= pi
      if (c > 0.0) log_d[j] = 2.0 * spreading.exponent * std::log(c);
    } else {
      const double c = std::cos(delta[j]);
      if (std::abs(delta[j]) < 0.5 * std::numbers::pi && c > 0.0) log_d[j] = spreading.exponent * std::log(c);
    }
    max_log = std::max(max_log, log_d[j]);
  }
  if (max_log == minus_inf)
    throw InputError("directions", "",
                     fmt::format("no direction lies within the {} spreading about {} deg: the {} directions "
                                 "given must cover the spread (cos-n: within 90 deg of the mean)",
                                 to_string(spreading.kind), mean_direction_rad * 180.0 / std::numbers::pi, nb));
  double sum = 0.0;
  for (std::size_t j = 0; j < nb; ++j) {
    w[j] = log_d[j] == minus_inf ? 0.0 : std::exp(log_d[j] - max_log);
    sum += w[j];
  }
  for (double& x : w) x /= sum;
  return w;
}

std::vector<double> folded_direction_weights(const Spreading& spreading, double mean_direction_rad,
                                             std::span<const double> direction_rad) {
  constexpr double same = 1e-9;
  std::vector<double> full(direction_rad.begin(), direction_rad.end());
  std::vector<std::size_t> original(direction_rad.size());
  for (std::size_t j = 0; j < direction_rad.size(); ++j) {
    const double b = direction_rad[j];
    if (!(b >= -same && b <= std::numbers::pi + same))
      throw InputError("directions", "",
                       fmt::format("folded weights need directions in 0..180 deg, got {} deg", b * 180.0 / std::numbers::pi));
    original[j] = j;
    if (b > same && b < std::numbers::pi - same) {
      full.push_back(-b);
      original.push_back(j);
    }
  }
  const auto w_full = direction_weights(spreading, mean_direction_rad, full);
  std::vector<double> w(direction_rad.size(), 0.0);
  for (std::size_t i = 0; i < full.size(); ++i) w[original[i]] += w_full[i];
  return w;
}

SeaState long_crested_sea(const Spectrum& spectrum, double direction_rad) {
  SeaState sea;
  sea.components.push_back({spectrum, direction_rad, Spreading{SpreadingKind::long_crested, 0.0}});
  return sea;
}

Eigen::MatrixXd directional_spectrum(const Eigen::VectorXd& point_spectrum, std::span<const double> weights) {
  const Eigen::Map<const Eigen::VectorXd> w(weights.data(), static_cast<Eigen::Index>(weights.size()));
  return point_spectrum * w.transpose();
}

Eigen::MatrixXd directional_spectrum(const SeaState& sea, std::span<const double> omega_rad_s,
                                     std::span<const double> direction_rad) {
  Eigen::MatrixXd s = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(omega_rad_s.size()),
                                            static_cast<Eigen::Index>(direction_rad.size()));
  for (const auto& c : sea.components) {
    const auto w = direction_weights(c.spreading, c.mean_direction_rad, direction_rad);
    s += directional_spectrum(density(c.spectrum, omega_rad_s), w);
  }
  return s;
}

}  // namespace workability::waves
