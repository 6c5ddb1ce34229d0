#include "waves/spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "core/error.hpp"
#include "waves/detail/names.hpp"

namespace workability::waves {

const char* to_string(SpectrumShape shape) {
  switch (shape) {
    case SpectrumShape::jonswap: return "jonswap";
    case SpectrumShape::pierson_moskowitz: return "pierson-moskowitz";
  }
  return "?";
}

SpectrumShape parse_spectrum_shape(std::string_view text, const std::string& file, const std::string& where) {
  const std::string s = detail::lower(text);
  if (s == "jonswap") return SpectrumShape::jonswap;
  if (s == "pierson-moskowitz" || s == "pm" || s == "bretschneider" || s == "issc" ||
      s == "modified-pierson-moskowitz")
    return SpectrumShape::pierson_moskowitz;
  throw InputError(file, where,
                   fmt::format("unknown spectrum '{}': expected one of jonswap, pierson-moskowitz "
                               "(also accepted for the same shape: pm, bretschneider, issc, "
                               "modified-pierson-moskowitz)",
                               text));
}

const char* to_string(PeriodKind kind) {
  switch (kind) {
    case PeriodKind::tp: return "tp";
    case PeriodKind::tz: return "tz";
    case PeriodKind::t1: return "t1";
  }
  return "?";
}

PeriodKind parse_period_kind(std::string_view text, const std::string& file, const std::string& where) {
  const std::string s = detail::lower(text);
  if (s == "tp") return PeriodKind::tp;
  if (s == "tz") return PeriodKind::tz;
  if (s == "t1") return PeriodKind::t1;
  throw InputError(file, where, fmt::format("unknown period '{}': expected one of tp, tz, t1", text));
}

// DNV-RP-C205 (2010) section 3.5.5.4 (fitted for 1 <= gamma <= 7).
double tz_over_tp(double gamma) {
  return 0.6673 + 0.05037 * gamma - 0.006230 * gamma * gamma + 0.0003341 * gamma * gamma * gamma;
}

double t1_over_tp(double gamma) {
  return 0.7303 + 0.04936 * gamma - 0.006556 * gamma * gamma + 0.0003610 * gamma * gamma * gamma;
}

// DNV-RP-C205 (2010) eq. 3.5.5.2 normalising factor.
double jonswap_normalisation(double gamma) { return 1.0 - 0.287 * std::log(gamma); }

double jonswap_exact_normalisation(double gamma, double sigma_a, double sigma_b) {
  // gamma^r - 1 ~ r ln gamma is below 1e-13 beyond 8 widths from the peak (r = e^-32).
  const double lo = std::max(0.05, 1.0 - 8.0 * sigma_a);
  const double hi = 1.0 + 8.0 * sigma_b;
  constexpr int intervals = 4000;  // even, for Simpson
  const double h = (hi - lo) / intervals;
  const double log_gamma = std::log(gamma);
  double sum = 0.0;
  for (int i = 0; i <= intervals; ++i) {
    const double x = lo + h * i;
    const double sigma = x <= 1.0 ? sigma_a : sigma_b;
    const double z = (x - 1.0) / sigma;
    const double x4 = (x * x) * (x * x);
    const double f = std::exp(-1.25 / x4) / (x4 * x) * std::expm1(log_gamma * std::exp(-0.5 * z * z));
    sum += f * (i == 0 || i == intervals ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0));
  }
  return 1.0 / (1.0 + 5.0 * sum * h / 3.0);
}

std::vector<std::string> validate(const SpectrumParameters& p) {
  std::vector<std::string> m;
  if (!(p.hs_m > 0.0) || !std::isfinite(p.hs_m))
    m.push_back(fmt::format("hs_m = {} violates 0 < hs_m < inf (significant wave height in m)",
                            p.hs_m));
  if (!(p.period_s > 0.0) || !std::isfinite(p.period_s))
    m.push_back(fmt::format("period_s = {} ({}) violates 0 < period_s < inf (a wave period in s)",
                            p.period_s, to_string(p.period_kind)));
  if (p.shape == SpectrumShape::jonswap) {
    if (!(p.gamma >= 1.0 && p.gamma <= 7.0))
      m.push_back(fmt::format("gamma = {} violates 1 <= gamma <= 7 (the DNV-RP-C205 range "
                              "of the JONSWAP peak enhancement factor)",
                              p.gamma));
    if (!(p.sigma_a > 0.0 && p.sigma_a < 1.0))
      m.push_back(fmt::format("sigma_a = {} violates 0 < sigma_a < 1", p.sigma_a));
    if (!(p.sigma_b > 0.0 && p.sigma_b < 1.0))
      m.push_back(fmt::format("sigma_b = {} violates 0 < sigma_b < 1", p.sigma_b));
  }
  return m;
}

std::vector<std::string> warnings(const SpectrumParameters& p) {
  std::vector<std::string> m;
  if (!validate(p).empty()) return m;
  const double tp = make_spectrum(p).tp_s;
  if (tp < unit_slip_tp_s)
    m.push_back(fmt::format("period_s = {} ({}) gives a peak period of {:.3g} s, below {} s: "
                            "a classic unit slip (a frequency given where a period in seconds is expected?)",
                            p.period_s, to_string(p.period_kind), tp, unit_slip_tp_s));
  return m;
}

double Spectrum::omega_peak_rad_s() const { return 2.0 * std::numbers::pi / tp_s; }
double Spectrum::tz_s() const { return tp_s * tz_over_tp(gamma); }
double Spectrum::t1_s() const { return tp_s * t1_over_tp(gamma); }

Spectrum make_spectrum(const SpectrumParameters& p, const std::string& source) {
  const auto messages = validate(p);
  if (!messages.empty()) {
    std::string all;
    for (const auto& msg : messages) all += (all.empty() ? "" : "; ") + msg;
    throw InputError(source, "", all);
  }
  Spectrum s;
  s.shape = p.shape;
  s.hs_m = p.hs_m;
  const bool jonswap = p.shape == SpectrumShape::jonswap;
  s.gamma = jonswap ? p.gamma : 1.0;
  s.sigma_a = p.sigma_a;
  s.sigma_b = p.sigma_b;
  s.normalisation = !jonswap ? 1.0
                    : p.exact_normalisation ? jonswap_exact_normalisation(s.gamma, s.sigma_a, s.sigma_b)
                                            : jonswap_normalisation(s.gamma);
  switch (p.period_kind) {
    case PeriodKind::tp: s.tp_s = p.period_s; break;
    case PeriodKind::tz: s.tp_s = p.period_s / tz_over_tp(s.gamma); break;
    case PeriodKind::t1: s.tp_s = p.period_s / t1_over_tp(s.gamma); break;
  }
  return s;
}

Spectrum with_hs(Spectrum spectrum, double hs_m) {
  spectrum.hs_m = hs_m;
  return spectrum;
}

double density(const Spectrum& s, double w) {
  if (!(w > 0.0)) return 0.0;
  const double wp = s.omega_peak_rad_s();
  const double r = wp / w;
  const double r4 = (r * r) * (r * r);
  // 5/16 Hs^2 wp^4 w^-5 exp(-5/4 (wp/w)^4), written with r = wp/w to avoid overflow of w^-5.
  const double pm = 5.0 / 16.0 * s.hs_m * s.hs_m * r4 / w * std::exp(-1.25 * r4);
  if (s.gamma == 1.0) return s.normalisation * pm;
  const double sigma = w <= wp ? s.sigma_a : s.sigma_b;
  const double z = (w - wp) / (sigma * wp);
  return s.normalisation * pm * std::exp(std::log(s.gamma) * std::exp(-0.5 * z * z));
}

Eigen::VectorXd density(const Spectrum& spectrum, std::span<const double> omega_rad_s) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(omega_rad_s.size()));
  for (std::size_t i = 0; i < omega_rad_s.size(); ++i)
    out(static_cast<Eigen::Index>(i)) = density(spectrum, omega_rad_s[i]);
  return out;
}

std::vector<std::string> validate(const FrequencyGridOptions& o) {
  std::vector<std::string> m;
  if (!(o.omega_min_rad_s > 0.0) || !std::isfinite(o.omega_min_rad_s))
    m.push_back(fmt::format("omega_min_rad_s = {} violates omega_min_rad_s > 0",
                            o.omega_min_rad_s));
  if (!(o.omega_max_rad_s > o.omega_min_rad_s) || !std::isfinite(o.omega_max_rad_s))
    m.push_back(fmt::format("omega_max_rad_s = {} violates omega_max_rad_s > "
                            "omega_min_rad_s (= {})",
                            o.omega_max_rad_s, o.omega_min_rad_s));
  if (o.count < 3)
    m.push_back(fmt::format("count = {} violates count >= 3", o.count));
  return m;
}

std::vector<double> frequency_grid(const FrequencyGridOptions& o) {
  const auto messages = validate(o);
  if (!messages.empty()) throw InputError("FrequencyGridOptions", "", messages.front());
  std::vector<double> w(static_cast<std::size_t>(o.count));
  const double ratio = std::log(o.omega_max_rad_s / o.omega_min_rad_s) / static_cast<double>(o.count - 1);
  for (int i = 0; i < o.count; ++i) w[static_cast<std::size_t>(i)] = o.omega_min_rad_s * std::exp(ratio * i);
  w.front() = o.omega_min_rad_s;
  w.back() = o.omega_max_rad_s;
  return w;
}

}  // namespace workability::waves
