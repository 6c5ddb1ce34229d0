// The deep-water free-surface Green function of a pulsating three-dimensional source, time
// dependence e^{+i w t}, outgoing waves, free surface z = 0, K = w^2 / g (Wehausen & Laitone
// 1960, eq. 13.17; John 1950):
//   G(x; q) = 1/r + 1/r1 + W(R, z + zeta),
//   W = 2 K F(X, Z) - 2 pi i K e^Z J0(X),   X = K R >= 0, Z = K (z + zeta) < 0,
//   F(X, Z) = PV int_0^inf e^{tZ} J0(tX) / (t - 1) dt,
// with r the distance to the source, r1 to its image above the surface, R the horizontal
// distance. G satisfies dG/dz = K G on z = 0 and behaves like -2 pi i K e^Z H0^(2)(X), an
// outgoing wave, far away.
//
// F is evaluated through J0(x) = (2/pi) int_0^{pi/2} cos(x cos th) dth (the representation
// Delhommeau uses), which turns the wave-number integral into the exponential integral of a
// complex argument u = Z + i X cos th:
//   PV int_0^inf e^{ut} / (t - 1) dt = e^u (E1(u) + i pi)   (Im u >= 0),
//   F = (2/pi) int_0^{pi/2} [Re(e^u E1(u)) - pi e^Z sin(X cos th)] dth,
// and dF/dZ = F + 1 / sqrt(X^2 + Z^2) (the Laplace transform of J0),
//     dF/dX = (2/pi) int_0^{pi/2} Re[i cos th (e^u E1(u) + i pi e^u - 1/u)] dth.
// The logarithm of E1 at u -> 0 and the 1/u term are subtracted and integrated in closed form
// ((2/pi) int ln|u| dth = ln((|Z| + rho) / 2), (2/pi) int Re(i c / u) dth = X / (rho (rho + |Z|)),
// rho = sqrt(X^2 + Z^2)), so the Gauss quadrature in th sees smooth integrands; the
// oscillating sin, cos parts get more points as X grows.
//
// Speed: the smooth remainders P = F + ln((|Z| + rho) / 2) and Q = dF/dX + X / (rho (rho + |Z|))
// are tabulated once per process (uniform grids: step 0.02 on X <= 4, Z >= -4; step 0.1
// on X <= 40, Z >= -16; step 0.2 on X <= 40, Z >= -64, built on first use) and interpolated by bicubic Lagrange polynomials; outside the grids
// wave_green falls back to the quadrature. tests/hydro/panel_method_test.cpp bounds the
// interpolation error.
#pragma once

#include <complex>
#include <utility>

namespace workability::hydro::panel {

/// F(X, Z) and its partial derivatives (dimensionless), X >= 0, Z < 0.
struct WaveIntegral {
  double f = 0.0;
  double df_dx = 0.0;
  double df_dz = 0.0;
};
[[nodiscard]] WaveIntegral wave_integral(double x, double z);
/// The same from the tables (the quadrature outside them).
[[nodiscard]] WaveIntegral wave_integral_tabulated(double x, double z);

/// J0(x) and J1(x), x >= 0, from a table on [0, 130] (cubic, error below 1e-10; beyond, the
/// standard library's).
[[nodiscard]] std::pair<double, double> bessel_j0_j1(double x);

/// The wave part W of G and its derivatives with respect to the field point's horizontal
/// distance R from the source and its height z [1/m, 1/m^2].
struct WaveGreen {
  std::complex<double> value;
  std::complex<double> d_dr;
  std::complex<double> d_dz;
};
/// horizontal_distance R >= 0 [m], z_sum = z + zeta < 0 [m], wave_number K > 0 [1/m].
[[nodiscard]] WaveGreen wave_green(double horizontal_distance, double z_sum, double wave_number);

}  // namespace workability::hydro::panel
