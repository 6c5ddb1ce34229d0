// The free-surface Green function of a pulsating source in water of finite depth h: free
// surface z = 0, flat sea floor z = -h, time dependence e^{+i w t}, outgoing waves,
// nu = w^2 / g, k0 the wave number (k0 tanh k0 h = nu). docs/panel_method.md, "Finite water
// depth", derives what follows.
//
//   G(x; q) = 1/r + 1/r1 + 1/r2 + W(R, z, zeta),
// r to the source q = (xi, eta, zeta), r1 to its image above the surface (z = -zeta), r2 to its
// image below the sea floor (z = -2h - zeta), R the horizontal distance. W, the "wave part",
// is what a panel integrates numerically; the three Rankine terms are integrated exactly.
//
// Two exact representations of the same function (Wehausen & Laitone 1960, eq. 13.18-13.19;
// John 1950):
//  - the integral form, G = 1/r + 1/r2 + PV int_0^inf H(k) sum_j e^{k v_j} J0(kR) dk + i(...),
//    H(k) = (k + nu) / ((k - nu) - (k + nu) e^{-2kh}), with the four image heights
//    v_1 = z + zeta, v_2 = -(z + zeta + 4h), v_3 = z - zeta - 2h, v_4 = zeta - z - 2h (all <= 0);
//    H -> 1 at large k (the Rankine images 1/rho_j, rho_j^2 = R^2 + v_j^2; j = 1 is 1/r1) and H
//    has one pole, at k0, with residue a = (k0 + nu) / (1 - e^{-2 k0 h} + 2 h (k0 + nu) e^{-2 k0 h});
//  - John's eigenfunction series,
//    G = -2 pi C0 cosh k0(z+h) cosh k0(zeta+h) [Y0(k0 R) + i J0(k0 R)]
//        + 4 sum_n C_n cos k_n(z+h) cos k_n(zeta+h) K0(k_n R),
//    C0 = (k0^2 - nu^2) / ((k0^2 - nu^2) h + nu), C_n = (k_n^2 + nu^2) / ((k_n^2 + nu^2) h - nu),
//    k_n tan k_n h = -nu (n >= 1), which converges like e^{-n pi R / h}.
// The series serves R >= h / 2. Below it, the integral form, with the same split of H for
// each image (the integrand of image 1 decays only like 1/k where v_1 -> 0 at the surface):
//    H - 1 = a / (k - k0) + sum_{m=1..3} c_m (1 - e^{-hk})^m / k^m + Q4(k), c_m = 2 nu^m - a k0^(m-1)
// (c_m matches H - 1 ~ 2 nu / (k - nu) term by term in 1/k). The pole term is (a / 2 k0) x the
// deep-water wave part at wave number k0 (free_surface_green.hpp); the algebraic tails
// integrate in closed form (m-th differences of m-th antiderivatives of 1 / rho in v); Q4 =
// O(1/k^4) is smooth and integrated by Gauss-Legendre quadrature to k h = 128.
// The radiation condition's imaginary part is -pi i a sum_j e^{k0 v_j} J0(k0 R) in both.
#pragma once

#include <complex>
#include <vector>

namespace workability::hydro::panel {

/// W and its derivatives: with respect to the horizontal distance R, the field point's height
/// z and the source's height zeta [1/m, 1/m^2].
struct FiniteDepthGreen {
  std::complex<double> value;
  std::complex<double> d_dr;
  std::complex<double> d_dz;
  std::complex<double> d_dzeta;
};

/// The constants of one frequency and depth, computed once; then W for any pair of points.
class FiniteDepthWaves {
 public:
  /// nu = w^2 / g > 0 [1/m], depth h > 0 [m]. std::invalid_argument otherwise.
  FiniteDepthWaves(double nu, double depth_m);

  [[nodiscard]] double depth_m() const { return h_; }
  [[nodiscard]] double nu() const { return nu_; }
  [[nodiscard]] double wave_number() const { return k0_; }
  /// The residue a of H at k0 [1/m].
  [[nodiscard]] double residue() const { return a_; }
  /// The n-th evanescent wave number k_n, n >= 1 [1/m].
  [[nodiscard]] double evanescent_wave_number(int n) const;

  /// W at horizontal distance R >= 0 between field point (height z) and source (zeta), both
  /// in [-h, 0]: the series for R >= h / 2, the integral form below.
  [[nodiscard]] FiniteDepthGreen wave_part(double horizontal_distance, double z, double zeta) const;
  /// John's series (R > 0).
  [[nodiscard]] FiniteDepthGreen series(double horizontal_distance, double z, double zeta) const;
  /// The integral form (accurate for R up to about h; the tests compare the two there).
  [[nodiscard]] FiniteDepthGreen integral(double horizontal_distance, double z, double zeta) const;

 private:
  double nu_, h_, k0_, a_, c0_;
  double c_[3];                      // the tails' coefficients c_1..c_3
  std::vector<double> kn_, cn_;      // evanescent wave numbers and coefficients
  // The remainder Q4: quadrature nodes, weights, Q4 at the nodes.
  std::vector<double> k1_, w1_, q1_;
};

}  // namespace workability::hydro::panel
