#include "hydro/panel/finite_depth_green.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <boost/math/special_functions/bessel.hpp>

#include "hydro/panel/free_surface_green.hpp"
#include "hydro/panel/gauss_legendre.hpp"
#include "waves/dispersion.hpp"

namespace workability::hydro::panel {

namespace {
constexpr double pi = std::numbers::pi;
using cd = std::complex<double>;
// Boost's Bessel functions in double precision (its default promotes to long double: 3x dearer).
using double_precision = boost::math::policies::policy<boost::math::policies::promote_double<false>>;
using namespace std::complex_literals;

// H(k) - 1 = (2 nu + (k + nu) e^{-2kh}) / ((k - nu) - (k + nu) e^{-2kh}).
double h_minus_one(double k, double nu, double h) {
  const double e = std::exp(-2.0 * k * h);
  return (2.0 * nu + (k + nu) * e) / ((k - nu) - (k + nu) * e);
}

// T_m(k) = ((1 - e^{-hk}) / k)^m, h^m at k = 0.
double tail(int m, double k, double h) {
  const double t = k * h < 1e-12 ? h : -std::expm1(-k * h) / k;
  return std::pow(t, m);
}

// Phi_m(s; R), s <= 0: an m-th antiderivative in s of 1 / rho, rho = sqrt(R^2 + s^2), with
// the polynomials of degree < m in s (ln R and its multiples) dropped, since the m-th
// differences below remove them; Phi_0 = 1 / rho. With l = ln(|s| + rho):
//   Phi_1 = -l,  Phi_2 = |s| l - rho,  Phi_3 = -(s^2/2 - R^2/4) l - (3/4) s rho,
// and d/dR: -R / (rho (|s| + rho)), -R / (|s| + rho), (R/2) l - (s^2/2 - R^2/4) R / (rho (|s| + rho)) - (3/4) s R / rho.
struct PhiAt {
  std::array<double, 4> value, d_dr;  // m = 0..3
};
PhiAt phi_at(double s, double r) {
  const double as = -s, rho = std::hypot(r, s), sum = as + rho, l = std::log(sum);
  const double p = 0.5 * s * s - 0.25 * r * r;
  PhiAt f;
  f.value = {1.0 / rho, -l, as * l - rho, -p * l - 0.75 * s * rho};
  f.d_dr = {-r / (rho * rho * rho), -r / (rho * sum), -r / sum, 0.5 * r * l - p * r / (rho * sum) - 0.75 * s * r / rho};
  return f;
}

// sum_m c_m L_m(R, v), L_m = int_0^inf T_m(k) e^{kv} J0(kR) dk = sum_i (-1)^i C(m, i) Phi_m(v - i h),
// and its derivatives (d/dv Phi_m = Phi_{m-1}).
struct TailIntegral {
  double value = 0.0, d_dv = 0.0, d_dr = 0.0;
};
TailIntegral tail_integrals(const double (&c)[3], double r, double v, double h) {
  static constexpr std::array<std::array<double, 4>, 4> binomial{{{1, 0, 0, 0}, {1, -1, 0, 0}, {1, -2, 1, 0}, {1, -3, 3, -1}}};
  std::array<PhiAt, 4> f;
  for (int i = 0; i < 4; ++i) f[static_cast<std::size_t>(i)] = phi_at(v - i * h, r);
  TailIntegral t;
  for (std::size_t m = 1; m <= 3; ++m)
    for (std::size_t i = 0; i <= m; ++i) {
      const double w = c[m - 1] * binomial[m][i];
      t.value += w * f[i].value[m];
      t.d_dr += w * f[i].d_dr[m];
      t.d_dv += w * f[i].value[m - 1];
    }
  return t;
}

// The image heights v_j and their derivatives with respect to z and zeta.
struct Images {
  std::array<double, 4> v;
};
constexpr std::array<double, 4> dv_dz{1.0, -1.0, 1.0, -1.0};
constexpr std::array<double, 4> dv_dzeta{1.0, -1.0, -1.0, 1.0};
Images images(double z, double zeta, double h) {
  return {{z + zeta, -(z + zeta + 4.0 * h), z - zeta - 2.0 * h, zeta - z - 2.0 * h}};
}

// The exact Rankine parts the wave part leaves out: -(1/r + 1/r1 + 1/r2) and derivatives.
FiniteDepthGreen minus_rankine(double r_h, double z, double zeta, double h) {
  FiniteDepthGreen g{0.0, 0.0, 0.0, 0.0};
  const std::array<double, 3> dz{z - zeta, z + zeta, z + zeta + 2.0 * h};
  const std::array<double, 3> sign_zeta{-1.0, 1.0, 1.0};  // d(dz)/dzeta
  for (std::size_t i = 0; i < 3; ++i) {
    const double d = std::hypot(r_h, dz[i]);
    const double d3 = d * d * d;
    g.value -= 1.0 / d;
    g.d_dr += r_h / d3;
    g.d_dz += dz[i] / d3;
    g.d_dzeta += sign_zeta[i] * dz[i] / d3;
  }
  return g;
}
}  // namespace

FiniteDepthWaves::FiniteDepthWaves(double nu, double depth_m) : nu_(nu), h_(depth_m) {
  if (!(nu > 0.0) || !(depth_m > 0.0) || !std::isfinite(depth_m))
    throw std::invalid_argument("FiniteDepthWaves: need nu > 0 and a finite depth > 0");
  const double h = h_;
  k0_ = waves::wave_number(std::sqrt(nu), h, 1.0);
  const double e = std::exp(-2.0 * k0_ * h);
  a_ = (k0_ + nu) / (1.0 - e + 2.0 * h * (k0_ + nu) * e);
  c0_ = 2.0 * a_ * e;  // = (k0^2 - nu^2) / ((k0^2 - nu^2) h + nu), in a form that cannot overflow
  for (int m = 1; m <= 3; ++m) c_[m - 1] = 2.0 * std::pow(nu, m) - a_ * std::pow(k0_, m - 1);

  // Evanescent modes: x tan x = -nu h on ((n - 1/2) pi, n pi), by bisection on
  // f(x) = x sin x + nu h cos x, which changes sign there.
  const double mu = nu * h;
  for (int n = 1; n <= 64; ++n) {
    double lo = (n - 0.5) * pi, hi = n * pi;
    auto f = [mu](double x) { return x * std::sin(x) + mu * std::cos(x); };
    const double flo = f(lo);
    for (int it = 0; it < 100; ++it) {
      const double mid = 0.5 * (lo + hi);
      if ((f(mid) > 0.0) == (flo > 0.0)) lo = mid; else hi = mid;
    }
    const double k = 0.5 * (lo + hi) / h;
    kn_.push_back(k);
    cn_.push_back((k * k + nu * nu) / ((k * k + nu * nu) * h - nu));
  }

  // Q4's quadrature in s = kh: panels doubling in width, more points where J0(kR) turns.
  static constexpr std::array<double, 10> edges{0.0, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0, 64.0, 128.0};
  const GaussRule g16 = gauss_legendre(16), g24 = gauss_legendre(24);
  for (std::size_t p = 0; p + 1 < edges.size(); ++p) {
    const GaussRule& g = p + 3 >= edges.size() ? g24 : g16;
    const double s0 = edges[p], s1 = edges[p + 1];
    for (std::size_t i = 0; i < g.node.size(); ++i) {
      double k = (s0 + 0.5 * (s1 - s0) * (g.node[i] + 1.0)) / h;
      // Q4 is regular at k0, but computed as a difference of two large terms there.
      if (std::abs(k - k0_) < 1e-7 * k0_) k = k0_ * (1.0 + (k >= k0_ ? 1e-7 : -1e-7));
      double q = h_minus_one(k, nu, h) - a_ / (k - k0_);
      for (int m = 1; m <= 3; ++m) q -= c_[m - 1] * tail(m, k, h);
      k1_.push_back(k);
      w1_.push_back(0.5 * (s1 - s0) * g.weight[i] / h);
      q1_.push_back(q);
    }
  }
}

double FiniteDepthWaves::evanescent_wave_number(int n) const {
  if (n < 1 || n > static_cast<int>(kn_.size())) throw std::out_of_range("evanescent_wave_number: n out of range");
  return kn_[static_cast<std::size_t>(n - 1)];
}

FiniteDepthGreen FiniteDepthWaves::wave_part(double r, double z, double zeta) const {
  return r >= 0.5 * h_ ? series(r, z, zeta) : integral(r, z, zeta);
}

FiniteDepthGreen FiniteDepthWaves::series(double r, double z, double zeta) const {
  const double h = h_, k0 = k0_;
  FiniteDepthGreen g = minus_rankine(r, z, zeta, h);
  // Propagating mode: C0 cosh k0(z+h) cosh k0(zeta+h) = (a/2) e^{k0(z+zeta)} (1 + e^{-2k0(z+h)}) (1 + e^{-2k0(zeta+h)}).
  const double ez = std::exp(-2.0 * k0 * (z + h)), ezeta = std::exp(-2.0 * k0 * (zeta + h));
  const double base = 0.5 * a_ * std::exp(k0 * (z + zeta));
  const double cc = base * (1.0 + ez) * (1.0 + ezeta);
  const double sc = base * (1.0 - ez) * (1.0 + ezeta);  // C0 sinh k0(z+h) cosh k0(zeta+h)
  const double cs = base * (1.0 + ez) * (1.0 - ezeta);
  const double x = k0 * r;
  const double y0 = boost::math::cyl_neumann(0, x, double_precision()), y1 = boost::math::cyl_neumann(1, x, double_precision());
  const auto [j0, j1] = bessel_j0_j1(x);
  const cd h0(y0, j0), dh0(-y1, -j1);  // Y0 + i J0 and its derivative in x
  g.value += -2.0 * pi * cc * h0;
  g.d_dr += -2.0 * pi * cc * k0 * dh0;
  g.d_dz += -2.0 * pi * sc * k0 * h0;
  g.d_dzeta += -2.0 * pi * cs * k0 * h0;
  // Evanescent modes, until K0(k_n R) < e^{-40}.
  for (std::size_t n = 0; n < kn_.size(); ++n) {
    const double k = kn_[n], xn = k * r;
    if (xn > 40.0) break;
    const double k0n = boost::math::cyl_bessel_k(0, xn, double_precision()),
                 k1n = boost::math::cyl_bessel_k(1, xn, double_precision());
    const double cz = std::cos(k * (z + h)), czeta = std::cos(k * (zeta + h));
    const double sz = std::sin(k * (z + h)), szeta = std::sin(k * (zeta + h));
    const double c = 4.0 * cn_[n];
    g.value += c * cz * czeta * k0n;
    g.d_dr += -c * cz * czeta * k * k1n;
    g.d_dz += -c * k * sz * czeta * k0n;
    g.d_dzeta += -c * k * cz * szeta * k0n;
  }
  return g;
}

FiniteDepthGreen FiniteDepthWaves::integral(double r, double z, double zeta) const {
  const double h = h_;
  const Images im = images(z, zeta, h);
  FiniteDepthGreen g{0.0, 0.0, 0.0, 0.0};
  // Bessel functions at the quadrature nodes, shared by the four images.
  std::array<double, 4> sum_v{}, sum_dv{}, sum_dr{};
  const double v_max = *std::max_element(im.v.begin(), im.v.end());
  for (std::size_t i = 0; i < k1_.size(); ++i) {
    const double k = k1_[i];
    if (k * v_max < -40.0) break;  // every image's e^{kv} below e^{-40}
    const auto [j0, j1] = bessel_j0_j1(k * r);
    const double wq = w1_[i] * q1_[i];
    for (std::size_t j = 0; j < 4; ++j) {
      if (k * im.v[j] < -40.0) continue;
      const double e = std::exp(k * im.v[j]);
      sum_v[j] += wq * e * j0;
      sum_dv[j] += wq * k * e * j0;
      sum_dr[j] -= wq * k * e * j1;
    }
  }
  const double scale = a_ / (2.0 * k0_);
  for (std::size_t j = 0; j < 4; ++j) {
    const double v = im.v[j];
    cd value = sum_v[j], d_dv = sum_dv[j], d_dr = sum_dr[j];
    // H's large-k limit 1: the Rankine image 1 / rho_j (image 1's, 1/r1, is in the exact part).
    if (j > 0) {
      const double rho = std::hypot(r, v), rho3 = rho * rho * rho;
      value += 1.0 / rho;
      d_dr += -r / rho3;
      d_dv += -v / rho3;
    }
    // The pole: (a / 2 k0) x the deep-water wave part at k0, with its radiation term.
    const WaveGreen w = wave_green(r, v, k0_);
    value += scale * w.value;
    d_dr += scale * w.d_dr;
    d_dv += scale * w.d_dz;
    // The algebraic tails.
    const TailIntegral t = tail_integrals(c_, r, v, h);
    value += t.value;
    d_dr += t.d_dr;
    d_dv += t.d_dv;
    g.value += value;
    g.d_dr += d_dr;
    g.d_dz += dv_dz[j] * d_dv;
    g.d_dzeta += dv_dzeta[j] * d_dv;
  }
  return g;
}

}  // namespace workability::hydro::panel
