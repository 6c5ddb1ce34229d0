#include "hydro/panel/free_surface_green.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <numbers>
#include <vector>

#include "core/parallel.hpp"
#include "hydro/panel/gauss_legendre.hpp"
#include "hydro/strip/green_function_2d.hpp"  // exp_e1: e^u E1(u) for Re u <= 0, Im u >= 0

namespace workability::hydro::panel {

namespace {
constexpr double pi = std::numbers::pi;

// Nodes and weights on [0, pi/2] with their cosines, made once.
struct ThetaRule {
  std::vector<double> cos_theta, weight;
};
ThetaRule theta_rule(int n) {
  const GaussRule g = gauss_legendre(n);
  ThetaRule r;
  for (std::size_t k = 0; k < g.node.size(); ++k) {
    const double th = 0.25 * pi * (g.node[k] + 1.0);
    r.cos_theta.push_back(std::cos(th));
    r.weight.push_back(0.25 * pi * g.weight[k]);
  }
  return r;
}
// The E1 part is smooth in th: 24 points. The trigonometric parts oscillate about X / (2 pi)
// times over the interval: 24 points up to X = 8, then more (cheap: no E1).
const ThetaRule& smooth_rule() {
  static const ThetaRule r = theta_rule(24);
  return r;
}
const ThetaRule& oscillating_rule(double x) {
  static const ThetaRule r24 = theta_rule(24), r48 = theta_rule(48), r96 = theta_rule(96), r192 = theta_rule(192);
  if (x <= 8.0) return r24;
  if (x <= 30.0) return r48;
  if (x <= 80.0) return r96;
  return r192;
}
}  // namespace

namespace {
// P = F + ln((|Z| + rho) / 2) and Q = dF/dX + X / (rho (rho + |Z|)) by the quadrature.
std::pair<double, double> smooth_parts(double x, double z) {
  if (x == 0.0 && z == 0.0) return {-0.57721566490153286061, 0.0};  // -gamma: e^u E1(u) + ln u -> -gamma
  double sum_f = 0.0, sum_fx = 0.0;
  const ThetaRule& s = smooth_rule();
  for (std::size_t k = 0; k < s.weight.size(); ++k) {
    const double c = s.cos_theta[k];
    const std::complex<double> u(z, x * c);
    const std::complex<double> h = strip::exp_e1(u);
    sum_f += s.weight[k] * (h.real() + std::log(std::abs(u)));
    sum_fx += s.weight[k] * (-c * h.imag());
  }
  const double ez = std::exp(z);
  const ThetaRule& o = oscillating_rule(x);
  double sum_sin = 0.0, sum_ccos = 0.0;
  for (std::size_t k = 0; k < o.weight.size(); ++k) {
    const double c = o.cos_theta[k];
    sum_sin += o.weight[k] * std::sin(x * c);
    sum_ccos += o.weight[k] * c * std::cos(x * c);
  }
  return {(2.0 / pi) * (sum_f - pi * ez * sum_sin), (2.0 / pi) * (sum_fx - pi * ez * sum_ccos)};
}

WaveIntegral from_smooth_parts(double x, double z, double p, double q) {
  const double az = -z;
  const double rho = std::hypot(x, z);
  WaveIntegral w;
  w.f = p - std::log(0.5 * (az + rho));
  w.df_dx = q - x / (rho * (rho + az));
  w.df_dz = w.f + 1.0 / rho;
  return w;
}

// A uniform grid of P and Q on [0, x_max] x [z_min, 0], bicubic Lagrange interpolation.
class SmoothTable {
 public:
  SmoothTable(double step, double x_max, double z_min)
      : h_(step), nx_(static_cast<int>(std::lround(x_max / step)) + 1), nz_(static_cast<int>(std::lround(-z_min / step)) + 1),
        p_(static_cast<std::size_t>(nx_ * nz_)), q_(p_.size()) {
    parallel_for(static_cast<std::size_t>(nx_), 0, [this](std::size_t ui) {
      const int i = static_cast<int>(ui);
      for (int j = 0; j < nz_; ++j) {
        const auto [p, q] = smooth_parts(i * h_, -j * h_);
        p_[index(i, j)] = p;
        q_[index(i, j)] = q;
      }
    });
  }
  [[nodiscard]] bool covers(double x, double z) const { return x <= (nx_ - 1) * h_ && -z <= (nz_ - 1) * h_; }
  [[nodiscard]] std::pair<double, double> at(double x, double z) const {
    int i0 = 0, j0 = 0;
    std::array<double, 4> wx{}, wz{};
    weights(x / h_, nx_, i0, wx);
    weights(-z / h_, nz_, j0, wz);
    double p = 0.0, q = 0.0;
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) {
        const double w = wx[static_cast<std::size_t>(a)] * wz[static_cast<std::size_t>(b)];
        p += w * p_[index(i0 + a, j0 + b)];
        q += w * q_[index(i0 + a, j0 + b)];
      }
    return {p, q};
  }

 private:
  [[nodiscard]] std::size_t index(int i, int j) const { return static_cast<std::size_t>(i * nz_ + j); }
  // Cubic Lagrange weights on the four nodes around s (one-sided at the edges).
  static void weights(double s, int n, int& first, std::array<double, 4>& w) {
    first = std::clamp(static_cast<int>(std::floor(s)) - 1, 0, n - 4);
    const double t = s - first;
    w[0] = -(t - 1.0) * (t - 2.0) * (t - 3.0) / 6.0;
    w[1] = t * (t - 2.0) * (t - 3.0) / 2.0;
    w[2] = -t * (t - 1.0) * (t - 3.0) / 2.0;
    w[3] = t * (t - 1.0) * (t - 2.0) / 6.0;
  }
  double h_;
  int nx_, nz_;
  std::vector<double> p_, q_;
};

const SmoothTable& fine_table() {
  static const SmoothTable t(0.02, 4.0, -4.0);
  return t;
}
const SmoothTable& coarse_table() {
  static const SmoothTable t(0.1, 40.0, -16.0);
  return t;
}
// Deep points, Z down to -64 (the finite-depth Green function's images below the sea floor
// reach -4 k0 h); F is smooth there. Built on first use only.
const SmoothTable& deep_table() {
  static const SmoothTable t(0.2, 40.0, -64.0);
  return t;
}
// J0 and J1 on [0, 130] at step 0.01, cubic Lagrange (error below 1e-10): std::cyl_bessel_j
// costs about 0.25 us a call, more than the rest of the Green function.
class BesselTable {
 public:
  BesselTable() : j0_(n_), j1_(n_) {
    for (int i = 0; i < n_; ++i) {
      j0_[static_cast<std::size_t>(i)] = std::cyl_bessel_j(0.0, i * h_);
      j1_[static_cast<std::size_t>(i)] = std::cyl_bessel_j(1.0, i * h_);
    }
  }
  [[nodiscard]] std::pair<double, double> at(double x) const {
    if (x > (n_ - 1) * h_) return {std::cyl_bessel_j(0.0, x), std::cyl_bessel_j(1.0, x)};
    const double s = x / h_;
    const int first = std::clamp(static_cast<int>(std::floor(s)) - 1, 0, n_ - 4);
    const double t = s - first;
    const double w[4] = {-(t - 1.0) * (t - 2.0) * (t - 3.0) / 6.0, t * (t - 2.0) * (t - 3.0) / 2.0,
                         -t * (t - 1.0) * (t - 3.0) / 2.0, t * (t - 1.0) * (t - 2.0) / 6.0};
    double a = 0.0, b = 0.0;
    for (int k = 0; k < 4; ++k) {
      a += w[k] * j0_[static_cast<std::size_t>(first + k)];
      b += w[k] * j1_[static_cast<std::size_t>(first + k)];
    }
    return {a, b};
  }

 private:
  static constexpr double h_ = 0.01;
  static constexpr int n_ = 13001;
  std::vector<double> j0_, j1_;
};
const BesselTable& bessel_table() {
  static const BesselTable t;
  return t;
}
}  // namespace

WaveIntegral wave_integral_tabulated(double x, double z) {
  if (fine_table().covers(x, z)) {
    const auto [p, q] = fine_table().at(x, z);
    return from_smooth_parts(x, z, p, q);
  }
  if (coarse_table().covers(x, z)) {
    const auto [p, q] = coarse_table().at(x, z);
    return from_smooth_parts(x, z, p, q);
  }
  if (x <= 40.0 && z >= -64.0) {
    const auto [p, q] = deep_table().at(x, z);
    return from_smooth_parts(x, z, p, q);
  }
  return wave_integral(x, z);
}

std::pair<double, double> bessel_j0_j1(double x) { return bessel_table().at(x); }

WaveIntegral wave_integral(double x, double z) {
  const auto [p, q] = smooth_parts(x, z);
  return from_smooth_parts(x, z, p, q);
}

WaveGreen wave_green(double horizontal_distance, double z_sum, double wave_number) {
  using namespace std::complex_literals;
  const double k = wave_number;
  const double x = k * horizontal_distance, z = k * z_sum;
  const WaveIntegral f = wave_integral_tabulated(x, z);
  const double ez = std::exp(z);
  const auto [j0, j1] = bessel_table().at(x);
  WaveGreen g;
  g.value = 2.0 * k * f.f - 2.0i * pi * k * ez * j0;
  g.d_dr = 2.0 * k * k * f.df_dx + 2.0i * pi * k * k * ez * j1;
  g.d_dz = 2.0 * k * k * f.df_dz - 2.0i * pi * k * k * ez * j0;
  return g;
}

}  // namespace workability::hydro::panel
