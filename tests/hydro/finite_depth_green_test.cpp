// The finite-depth free-surface Green function (src/hydro/panel/finite_depth_green.hpp)
// against itself by two independent routes and against the conditions that define it:
//  - John's eigenfunction series and the integral form agree where both are valid;
//  - the whole G = 1/r + 1/r1 + 1/r2 + W satisfies dG/dz = nu G on z = 0 and dG/dz = 0 on
//    the sea floor, and is symmetric in source and field point;
//  - the derivatives match central differences;
//  - deep water is its limit.
#include <cmath>
#include <complex>
#include <numbers>

#include <gtest/gtest.h>

#include "hydro/panel/finite_depth_green.hpp"
#include "hydro/panel/free_surface_green.hpp"

namespace {

using workability::hydro::panel::FiniteDepthGreen;
using workability::hydro::panel::FiniteDepthWaves;
using cd = std::complex<double>;

// The Rankine part 1/r + 1/r1 + 1/r2 and its z derivative, written out independently.
double rankine(double r, double z, double zeta, double h) {
  return 1.0 / std::hypot(r, z - zeta) + 1.0 / std::hypot(r, z + zeta) + 1.0 / std::hypot(r, z + zeta + 2.0 * h);
}
double rankine_dz(double r, double z, double zeta, double h) {
  auto d = [r](double dz) { return -dz / std::pow(std::hypot(r, dz), 3); };
  return d(z - zeta) + d(z + zeta) + d(z + zeta + 2.0 * h);
}

struct Case {
  double nu_h;  // nu h: shallow (0.3) to deep (3)
};
const Case cases[] = {{0.05}, {0.3}, {1.0}, {3.0}};
constexpr double h = 15.0;

TEST(FiniteDepthGreen, DispersionRootsSatisfyTheirEquations) {
  for (const Case& c : cases) {
    const FiniteDepthWaves w(c.nu_h / h, h);
    const double k0 = w.wave_number();
    EXPECT_NEAR(k0 * std::tanh(k0 * h), w.nu(), 1e-12 * w.nu());
    for (int n = 1; n <= 10; ++n) {
      const double k = w.evanescent_wave_number(n);
      EXPECT_GT(k * h, (n - 0.5) * std::numbers::pi);
      EXPECT_LT(k * h, n * std::numbers::pi);
      EXPECT_NEAR(k * std::tan(k * h), -w.nu(), 1e-9 * w.nu()) << n;
    }
  }
}

TEST(FiniteDepthGreen, SeriesAndIntegralFormAgree) {
  double worst = 0.0;
  for (const Case& c : cases) {
    const FiniteDepthWaves w(c.nu_h / h, h);
    for (const double r_h : {0.5, 0.7, 1.0}) {
      for (const auto& [z, zeta] : {std::pair{-0.1, -0.2}, {-2.0, -7.0}, {-14.0, -14.5}, {-1.0, -14.0}, {0.0, -3.0}}) {
        const double r = r_h * h;
        const FiniteDepthGreen s = w.series(r, z, zeta), i = w.integral(r, z, zeta);
        // Relative to the size of G itself, ~ 1/r.
        const double scale = 1.0 / r, dscale = 1.0 / (r * r);
        const double e = std::max({std::abs(s.value - i.value) / scale, std::abs(s.d_dr - i.d_dr) / dscale,
                                   std::abs(s.d_dz - i.d_dz) / dscale, std::abs(s.d_dzeta - i.d_dzeta) / dscale});
        worst = std::max(worst, e);
        EXPECT_LT(e, 1e-5) << "nu h " << c.nu_h << " R/h " << r_h << " z " << z << " zeta " << zeta << ": " << s.value
                           << " against " << i.value;
      }
    }
  }
  std::printf("series against integral form, worst relative difference %.2e\n", worst);
}

TEST(FiniteDepthGreen, SatisfiesTheFreeSurfaceAndSeaFloorConditions) {
  for (const Case& c : cases) {
    const FiniteDepthWaves w(c.nu_h / h, h);
    for (const double r : {0.8, 3.0, 7.4, 7.6, 20.0, 60.0}) {
      for (const double zeta : {-0.5, -6.0, -14.0}) {
        const FiniteDepthGreen top = w.wave_part(r, 0.0, zeta);
        const cd g = rankine(r, 0.0, zeta, h) + top.value;
        const cd dg = rankine_dz(r, 0.0, zeta, h) + top.d_dz;
        // The deep-water part comes from tables (free_surface_green.hpp): 1e-5 is their level.
        EXPECT_LT(std::abs(dg - w.nu() * g), 3e-5 * std::abs(dg) + 1e-9)
            << "surface: nu h " << c.nu_h << " R " << r << " zeta " << zeta;
        const FiniteDepthGreen bottom = w.wave_part(r, -h, zeta);
        const cd db = rankine_dz(r, -h, zeta, h) + bottom.d_dz;
        EXPECT_LT(std::abs(db), 3e-5 / (r * r) + 1e-9) << "floor: nu h " << c.nu_h << " R " << r << " zeta " << zeta;
      }
    }
  }
}

TEST(FiniteDepthGreen, IsSymmetricInSourceAndFieldPoint) {
  const FiniteDepthWaves w(1.0 / h, h);
  for (const double r : {1.0, 7.0, 30.0}) {
    const FiniteDepthGreen a = w.wave_part(r, -2.0, -9.0), b = w.wave_part(r, -9.0, -2.0);
    EXPECT_LT(std::abs(a.value - b.value), 1e-10 * std::abs(a.value));
    EXPECT_LT(std::abs(a.d_dz - b.d_dzeta), 1e-9 * std::abs(a.d_dz));
    EXPECT_LT(std::abs(a.d_dr - b.d_dr), 1e-9 * std::abs(a.d_dr) + 1e-14);
  }
}

TEST(FiniteDepthGreen, DerivativesMatchCentralDifferences) {
  for (const Case& c : cases) {
    const FiniteDepthWaves w(c.nu_h / h, h);
    for (const double r : {2.0, 12.0}) {
      const double z = -3.0, zeta = -5.0, d = 1e-4;
      const FiniteDepthGreen g = w.wave_part(r, z, zeta);
      const cd dr = (w.wave_part(r + d, z, zeta).value - w.wave_part(r - d, z, zeta).value) / (2 * d);
      const cd dz = (w.wave_part(r, z + d, zeta).value - w.wave_part(r, z - d, zeta).value) / (2 * d);
      const cd dzeta = (w.wave_part(r, z, zeta + d).value - w.wave_part(r, z, zeta - d).value) / (2 * d);
      // Tabulated parts: differences of the interpolant agree with its derivative to ~1e-5.
      const double scale = 1.0 / (r * r);
      EXPECT_LT(std::abs(g.d_dr - dr), 3e-5 * scale) << c.nu_h << " " << r;
      EXPECT_LT(std::abs(g.d_dz - dz), 3e-5 * scale) << c.nu_h << " " << r;
      EXPECT_LT(std::abs(g.d_dzeta - dzeta), 3e-5 * scale) << c.nu_h << " " << r;
    }
  }
}

TEST(FiniteDepthGreen, DeepWaterIsItsLimit) {
  // 1/r2 + W tends to the deep-water wave part as the floor recedes; with nu = 0.2 /m and the
  // points 10 m apart near the surface, the floor's effect falls off with the depth.
  const double nu = 0.2;
  double previous = 1e9;
  for (const double depth : {50.0, 100.0, 200.0, 400.0}) {
    const FiniteDepthWaves w(nu, depth);
    for (const double r : {3.0, 10.0}) {
      const double z = -2.0, zeta = -4.0;
      const FiniteDepthGreen fd = w.wave_part(r, z, zeta);
      const workability::hydro::panel::WaveGreen deep = workability::hydro::panel::wave_green(r, z + zeta, nu);
      const cd total = fd.value + 1.0 / std::hypot(r, z + zeta + 2.0 * depth);
      const double e = std::abs(total - deep.value) / std::abs(deep.value);
      if (r == 10.0) {
        EXPECT_LT(e, previous) << depth;
        previous = e;
      }
      if (depth == 400.0) {
        EXPECT_LT(e, 1e-4) << r;
      }
      std::printf("depth %5.0f m, R %4.1f m: |G_fd - G_deep| / |G_deep| = %.2e\n", depth, r, e);
    }
  }
}

}  // namespace
