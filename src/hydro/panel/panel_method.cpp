#include "hydro/panel/panel_method.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <limits>
#include <optional>

#include <fmt/format.h>

#include "core/parallel.hpp"
#include "core/error.hpp"
#include "hydro/panel/finite_depth_green.hpp"
#include "hydro/panel/free_surface_green.hpp"
#include "hydro/panel/gauss_legendre.hpp"
#include "hydro/strip/strip_theory.hpp"

namespace workability::hydro {

namespace {

using namespace panel;
using Eigen::MatrixXcd;
using Eigen::MatrixXd;
using Eigen::Vector3d;
using cd = std::complex<double>;
constexpr double pi = std::numbers::pi;

// Mirror in the centre plane.
Vector3d mirror_y(const Vector3d& v) { return {v.x(), -v.y(), v.z()}; }

// Generalised normals n_1..n_6 about the origin.
Vector6 generalised_normal(const FlatPanel& p) {
  const Vector3d& n = p.normal;
  const Vector3d r = p.centroid;
  const Vector3d m = r.cross(n);
  Vector6 g;
  g << n.x(), n.y(), n.z(), m.x(), m.y(), m.z();
  return g;
}

// DOF of each symmetry class: symmetric about the centre plane (surge, heave, pitch) and
// antisymmetric (sway, roll, yaw).
constexpr std::array<std::array<int, 3>, 2> class_dofs{{{0, 2, 4}, {1, 3, 5}}};
// n_i at the mirror point is +n_i for the symmetric DOF, -n_i for the antisymmetric ones.
constexpr std::array<double, 6> mirror_sign{1.0, -1.0, 1.0, -1.0, 1.0, -1.0};

struct QuadraturePoint {
  Vector3d x;
  double w;
};
// Gauss order of the lid panels' wave part near a field point (see wave_influence).
constexpr int lid_gauss_order = 4;

// n x n Gauss points of the bilinear map of a flat quadrilateral (a triangle: a quadrilateral
// with two coincident vertices).
std::vector<QuadraturePoint> gauss_points(const FlatPanel& p, int order) {
  std::array<Vector3d, 4> v = p.vertex;
  if (p.vertex_count == 3) v[3] = v[2];
  const GaussRule rule = gauss_legendre(order);
  std::vector<QuadraturePoint> q;
  double total = 0.0;
  for (std::size_t a = 0; a < rule.node.size(); ++a)
    for (std::size_t b = 0; b < rule.node.size(); ++b) {
      const double u = rule.node[a], s = rule.node[b];
      const Vector3d xu = 0.25 * ((1 - s) * (v[1] - v[0]) + (1 + s) * (v[2] - v[3]));
      const Vector3d xs = 0.25 * ((1 - u) * (v[3] - v[0]) + (1 + u) * (v[2] - v[1]));
      const Vector3d x = 0.25 * ((1 - u) * (1 - s) * v[0] + (1 + u) * (1 - s) * v[1] + (1 + u) * (1 + s) * v[2] +
                                 (1 - u) * (1 + s) * v[3]);
      q.push_back({x, rule.weight[a] * rule.weight[b] * xu.cross(xs).norm()});
      total += q.back().w;
    }
  for (auto& x : q) x.w *= p.area_m2 / total;  // exact area
  return q;
}

// The frequency-independent Rankine influence of panel j on field point i, for both
// symmetry classes: potential S and normal derivative D (1/r and its image 1/r1 in z = 0;
// in water of finite depth h also 1/r2, the image below the sea floor, in z = -2h - zeta).
struct RankineMatrices {
  std::array<MatrixXd, 2> s, d;
};
FlatPanel floor_image(const FlatPanel& p, double depth) {
  FlatPanel q = mirrored(p, 2);
  for (auto& v : q.vertex) v.z() -= 2.0 * depth;
  q.centroid.z() -= 2.0 * depth;
  return q;
}
RankineMatrices rankine_matrices(const std::vector<FlatPanel>& panels, double depth) {
  const bool floor = std::isfinite(depth);
  const auto n = static_cast<Eigen::Index>(panels.size());
  RankineMatrices m;
  for (int c = 0; c < 2; ++c) {
    m.s[c].resize(n, n);
    m.d[c].resize(n, n);
  }
  std::vector<FlatPanel> images, floor_images;
  images.reserve(panels.size());
  for (const auto& p : panels) images.push_back(mirrored(p, 2));
  if (floor)
    for (const auto& p : panels) floor_images.push_back(floor_image(p, depth));
  for (Eigen::Index i = 0; i < n; ++i) {
    const Vector3d& x = panels[static_cast<std::size_t>(i)].centroid;
    const Vector3d xm = mirror_y(x);
    const Vector3d& ni = panels[static_cast<std::size_t>(i)].normal;
    for (Eigen::Index j = 0; j < n; ++j) {
      const auto& pj = panels[static_cast<std::size_t>(j)];
      const auto& ij = images[static_cast<std::size_t>(j)];
      const RankineIntegral a = rankine_integral(pj, x);
      const RankineIntegral am = rankine_integral(pj, xm);
      RankineIntegral b = rankine_integral(ij, x), bm = rankine_integral(ij, xm);
      if (floor) {
        const auto& fj = floor_images[static_cast<std::size_t>(j)];
        const RankineIntegral c = rankine_integral(fj, x), cm = rankine_integral(fj, xm);
        b.value += c.value;
        b.gradient += c.gradient;
        bm.value += cm.value;
        bm.gradient += cm.gradient;
      }
      const double v = a.value + b.value, vm = am.value + bm.value;
      // Self term: the limit from the fluid side of the panel's own normal derivative.
      const double dn = (i == j ? -2.0 * pi : ni.dot(a.gradient)) + ni.dot(b.gradient);
      const double dnm = ni.dot(mirror_y(am.gradient + bm.gradient));
      m.s[0](i, j) = v + vm;
      m.s[1](i, j) = v - vm;
      m.d[0](i, j) = dn + dnm;
      m.d[1](i, j) = dn - dnm;
    }
  }
  return m;
}

// Wave part of G integrated over panel j and its gradient at x: one point, or the panel's
// Gauss points near its image (2x2 for a hull panel; 4x4 for a lid panel, on z = 0 and its
// own image, whose log and 1/r1 singularities a hull panel at the waterline sees from half a
// panel away).
// `source_dz` is the derivative with respect to the source's height, which the reverse order
// (field point and source swapped) needs as its d/dz: equal to d/dz in deep water, where W
// depends on z + zeta only, but not in finite depth.
struct WaveInfluence {
  cd value;
  Eigen::Vector3cd gradient;
  cd source_dz = 0.0;
};
// The water: deep (no finite-depth constants) or finite depth at this frequency.
struct Water {
  double nu = 0.0;                               // w^2 / g [1/m]
  const FiniteDepthWaves* finite = nullptr;      // null: deep water
};
WaveInfluence wave_influence(const FlatPanel& pj, const std::vector<QuadraturePoint>& gauss, const Vector3d& x,
                             const Water& water) {
  WaveInfluence out{0.0, Eigen::Vector3cd::Zero()};
  auto add = [&](const Vector3d& q, double w) {
    const double dx = x.x() - q.x(), dy = x.y() - q.y();
    const double r = std::hypot(dx, dy);
    cd d_dr, d_dz, d_dzeta;
    if (water.finite) {
      const FiniteDepthGreen g = water.finite->wave_part(r, x.z(), q.z());
      out.value += w * g.value;
      d_dr = g.d_dr;
      d_dz = g.d_dz;
      d_dzeta = g.d_dzeta;
    } else {
      const WaveGreen g = wave_green(r, x.z() + q.z(), water.nu);
      out.value += w * g.value;
      d_dr = g.d_dr;
      d_dz = d_dzeta = g.d_dz;
    }
    if (r > 0.0) {
      out.gradient.x() += w * d_dr * (dx / r);
      out.gradient.y() += w * d_dr * (dy / r);
    }
    out.gradient.z() += w * d_dz;
    out.source_dz += w * d_dzeta;
  };
  const Vector3d image(pj.centroid.x(), pj.centroid.y(), -pj.centroid.z());
  if ((x - image).norm() < 2.5 * pj.diameter_m) {
    for (const auto& q : gauss) add(q.x, q.w);
  } else {
    add(pj.centroid, pj.area_m2);
  }
  return out;
}

struct FrequencyResult {
  Matrix6 a = Matrix6::Zero(), b = Matrix6::Zero();
  std::vector<ComplexVector6> f;
  /// Source strengths of each symmetry class on every panel (hull and lid): columns 0..2 the
  /// radiation potentials of the class's DOF (unit velocity), then one per heading the
  /// diffraction potential's part of that class. Kept for the far-field drift.
  std::array<MatrixXcd, 2> sigma;
};

// The unknowns of one formulation: the hull's `hull_count` panels, then the lid's (none for
// the plain formulation), with their frequency-independent parts.
struct Discretisation {
  std::vector<FlatPanel> panels;
  std::size_t hull_count = 0;
  std::vector<std::vector<QuadraturePoint>> gauss;
  RankineMatrices rankine;
  std::vector<Vector6> normals;  // of the hull panels
  double depth_m = std::numeric_limits<double>::infinity();  // infinity: deep water
};

Discretisation discretise(const std::vector<FlatPanel>& hull, const std::vector<FlatPanel>& lid, double depth) {
  Discretisation d;
  d.panels = hull;
  d.panels.insert(d.panels.end(), lid.begin(), lid.end());
  d.hull_count = hull.size();
  d.depth_m = depth;
  d.rankine = rankine_matrices(d.panels, depth);
  for (std::size_t j = 0; j < d.panels.size(); ++j) {
    d.gauss.push_back(gauss_points(d.panels[j], j < hull.size() ? 2 : lid_gauss_order));
    if (j < hull.size()) d.normals.push_back(generalised_normal(d.panels[j]));
  }
  return d;
}

FrequencyResult solve_frequency(const Discretisation& disc, double omega, const std::vector<double>& headings,
                                double rho, double g) {
  using namespace std::complex_literals;
  const std::vector<FlatPanel>& panels = disc.panels;
  const std::size_t hull_count = disc.hull_count;
  const auto& gauss = disc.gauss;
  const RankineMatrices& rankine = disc.rankine;
  const std::vector<Vector6>& normals = disc.normals;
  const double k = omega * omega / g;  // nu, the free-surface condition's constant
  const auto n = static_cast<Eigen::Index>(panels.size());
  const auto nh = static_cast<Eigen::Index>(hull_count);
  const double depth = disc.depth_m;
  std::optional<FiniteDepthWaves> finite;
  if (std::isfinite(depth)) finite.emplace(k, depth);
  const Water water{k, finite ? &*finite : nullptr};
  const double k0 = finite ? finite->wave_number() : k;  // the incident wave's wave number
  std::array<MatrixXcd, 2> s, d;
  for (int c = 0; c < 2; ++c) {
    s[c] = rankine.s[c].cast<cd>();
    d[c] = rankine.d[c].cast<cd>();
  }
  // Adds the wave influence of panel j (with w, the direct and mirrored terms) at field point i.
  auto add = [&](Eigen::Index i, Eigen::Index j, const WaveInfluence& w, const WaveInfluence& wm_raw) {
    WaveInfluence wm = wm_raw;
    wm.gradient.y() = -wm.gradient.y();
    const Eigen::Vector3cd ni = panels[static_cast<std::size_t>(i)].normal.cast<cd>();
    const cd dn = ni.dot(w.gradient), dnm = ni.dot(wm.gradient);
    s[0](i, j) += w.value + wm.value;
    s[1](i, j) += w.value - wm.value;
    d[0](i, j) += dn + dnm;
    d[1](i, j) += dn - dnm;
  };
  // W depends on the horizontal distance and the two heights, symmetrically (G(x; q) =
  // G(q; x)), so for two panels that are far from each other's images (one-point rule both
  // ways) one evaluation serves both orders: the value is the same, d/dz of the reverse order
  // is d/dzeta, the horizontal gradient changes sign (direct term) or only its x part does
  // (mirrored term, whose horizontal offset is (x_i - x_j, -(y_i + y_j))).
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto ii = static_cast<std::size_t>(i);
    const Vector3d& x = panels[ii].centroid;
    const Vector3d xm = mirror_y(x);
    for (Eigen::Index j = i; j < n; ++j) {
      const auto jj = static_cast<std::size_t>(j);
      const WaveInfluence w = wave_influence(panels[jj], gauss[jj], x, water);
      const WaveInfluence wm = wave_influence(panels[jj], gauss[jj], xm, water);
      add(i, j, w, wm);
      if (j == i) continue;
      const Vector3d& xj = panels[jj].centroid;
      const Vector3d image_i(x.x(), x.y(), -x.z()), image_im(x.x(), -x.y(), -x.z());
      const double reach = 2.5 * std::max(panels[ii].diameter_m, panels[jj].diameter_m);
      if ((xj - image_i).norm() >= reach && (xj - image_im).norm() >= reach) {
        // One-point rule: w carries panel j's area; the reverse order carries panel i's.
        const double area_ratio = panels[ii].area_m2 / panels[jj].area_m2;
        WaveInfluence wt{w.value * area_ratio, w.gradient * area_ratio};
        WaveInfluence wmt{wm.value * area_ratio, wm.gradient * area_ratio};
        wt.gradient.x() = -wt.gradient.x();
        wt.gradient.y() = -wt.gradient.y();
        wt.gradient.z() = w.source_dz * area_ratio;
        wmt.gradient.x() = -wmt.gradient.x();
        wmt.gradient.z() = wm.source_dz * area_ratio;
        add(j, i, wt, wmt);
      } else {
        add(j, i, wave_influence(panels[ii], gauss[ii], xj, water),
            wave_influence(panels[ii], gauss[ii], mirror_y(xj), water));
      }
    }
  }

  const std::size_t nb = headings.size();
  // Incident potential and its normal derivative at each hull centroid and its mirror point:
  // phi_0 = (i g / w) Z(z) e^{-i k0 (x cos b + y sin b)}, Z = cosh k0(z + h) / cosh k0 h, written
  // as (e^{k0 z} + e^{-k0 (z + 2h)}) / (1 + e^{-2 k0 h}) so that it cannot overflow (e^{k0 z} in
  // deep water).
  auto profile = [&](double z) -> std::pair<double, double> {  // Z and dZ/dz
    if (!finite) return {std::exp(k * z), k * std::exp(k * z)};
    const double up = std::exp(k0 * z), down = std::exp(-k0 * (z + 2.0 * depth)), norm = 1.0 + std::exp(-2.0 * k0 * depth);
    return {(up + down) / norm, k0 * (up - down) / norm};
  };
  MatrixXcd phi0(nh, static_cast<Eigen::Index>(nb)), phi0m(nh, static_cast<Eigen::Index>(nb));
  MatrixXcd dphi0(nh, static_cast<Eigen::Index>(nb)), dphi0m(nh, static_cast<Eigen::Index>(nb));
  for (Eigen::Index i = 0; i < nh; ++i) {
    const auto& p = panels[static_cast<std::size_t>(i)];
    for (std::size_t ib = 0; ib < nb; ++ib) {
      const double cb = std::cos(headings[ib]), sb = std::sin(headings[ib]);
      for (const bool m : {false, true}) {
        const Vector3d x = m ? mirror_y(p.centroid) : p.centroid;
        const Vector3d nn = m ? mirror_y(p.normal) : p.normal;
        const auto [zp, dzp] = profile(x.z());
        const cd plane = (1.0i * g / omega) * std::exp(cd(0.0, -k0 * (x.x() * cb + x.y() * sb)));
        const cd phi = plane * zp;
        const cd dphi = plane * (zp * (-1.0i * k0 * cb * nn.x() - 1.0i * k0 * sb * nn.y()) + dzp * nn.z());
        (m ? phi0m : phi0)(i, static_cast<Eigen::Index>(ib)) = phi;
        (m ? dphi0m : dphi0)(i, static_cast<Eigen::Index>(ib)) = dphi;
      }
    }
  }

  FrequencyResult out;
  std::array<MatrixXcd, 2> diffraction;  // phi_D's symmetric and antisymmetric parts on the port half
  for (int c = 0; c < 2; ++c) {
    MatrixXcd rhs = MatrixXcd::Zero(n, 3 + static_cast<Eigen::Index>(nb));  // lid rows: 0
    for (Eigen::Index i = 0; i < nh; ++i) {
      for (int m = 0; m < 3; ++m) rhs(i, m) = normals[static_cast<std::size_t>(i)](class_dofs[c][m]);
      for (std::size_t ib = 0; ib < nb; ++ib) {
        const auto col = static_cast<Eigen::Index>(ib);
        rhs(i, 3 + col) = -0.5 * (dphi0(i, col) + (c == 0 ? 1.0 : -1.0) * dphi0m(i, col));
      }
    }
    // Hull rows: the body condition. Lid rows: d phi / dz = 0 just below the lid, which on
    // z = 0 is 4 pi sigma_i + K phi_i (every source but the panel's own satisfies dG/dz = K G
    // there; its own sheet and image give the 4 pi jump), so the rows are K S + 4 pi I.
    MatrixXcd system = std::move(d[c]);
    for (Eigen::Index i = nh; i < n; ++i) {
      system.row(i) = k * s[c].row(i);
      system(i, i) += 4.0 * pi;
    }
    MatrixXcd sigma = system.partialPivLu().solve(rhs);
    const MatrixXcd psi = s[c].topRows(nh) * sigma;  // on the hull only: the lid carries no force
    // Radiation: I_ij = int psi_j n_i dS over both halves = 2 x the port half (same class).
    for (int a = 0; a < 3; ++a)
      for (int bb = 0; bb < 3; ++bb) {
        cd integral = 0.0;
        for (Eigen::Index i = 0; i < nh; ++i)
          integral += psi(i, bb) * normals[static_cast<std::size_t>(i)](class_dofs[c][a]) *
                      panels[static_cast<std::size_t>(i)].area_m2;
        integral *= 2.0;
        out.a(class_dofs[c][a], class_dofs[c][bb]) = -rho * integral.real();
        out.b(class_dofs[c][a], class_dofs[c][bb]) = rho * omega * integral.imag();
      }
    diffraction[c] = psi.rightCols(static_cast<Eigen::Index>(nb));
    out.sigma[c] = std::move(sigma);
  }
  out.f.assign(nb, ComplexVector6::Zero());
  for (std::size_t ib = 0; ib < nb; ++ib) {
    const auto col = static_cast<Eigen::Index>(ib);
    for (Eigen::Index i = 0; i < nh; ++i) {
      const auto ii = static_cast<std::size_t>(i);
      const cd total = phi0(i, col) + diffraction[0](i, col) + diffraction[1](i, col);
      const cd total_m = phi0m(i, col) + diffraction[0](i, col) - diffraction[1](i, col);
      for (int dof = 0; dof < 6; ++dof)
        out.f[ib](dof) += panels[ii].area_m2 * normals[ii](dof) * (total + mirror_sign[static_cast<std::size_t>(dof)] * total_m);
    }
    out.f[ib] *= 1.0i * omega * rho;
  }
  return out;
}

// Mean drift in surge and sway by the far-field momentum balance (Maruo 1960; docs/panel_method.md,
// "Mean wave drift"). Far from the body G ~ -2 pi i K e^{K(z + zeta)} H0^(2)(KR), so the body's
// disturbance is phi ~ -2 pi i K e^{Kz} sqrt(2 / (pi K R)) e^{-i(KR - pi/4)} H(theta) with the
// Kochin function H(theta) = sum_j sigma_j A_j e^{K z_j} e^{i K (x_j cos theta + y_j sin theta)}
// over both halves. Per unit incident amplitude squared its waves carry the energy flux
// dP/dtheta = 2 pi rho w K |H|^2; what the body takes from the incident wave, by the optical
// theorem (the interference with the incident wave, stationary at theta = beta), is
// P_ext = 2 pi rho g Re H(beta), which must equal the scattered power plus what the external
// damping absorbs, w^2 xi^H B_ext xi / 2: the check the tests make. A wave's momentum flux is
// its energy flux over the phase speed w / K; the extinguished part arrives along e_b, the
// scattered part leaves along e_theta, so F = (K / w) [P_ext e_b - int dP/dtheta e_theta dtheta].
/// The Kochin function H(theta) of sources `port` on the panels and `starboard` on their
/// mirror images, deep water, wave number k (see far_field_drift).
cd kochin_function(const Discretisation& disc, double k, const Eigen::VectorXcd& port, const Eigen::VectorXcd& starboard,
                   double theta) {
  const double ct = std::cos(theta), st = std::sin(theta);
  cd h = 0.0;
  for (std::size_t j = 0; j < disc.panels.size(); ++j) {
    const auto& p = disc.panels[j];
    const auto jj = static_cast<Eigen::Index>(j);
    const double w = p.area_m2 * std::exp(k * p.centroid.z());
    const double phase_x = k * p.centroid.x() * ct, phase_y = k * p.centroid.y() * st;
    h += w * (port(jj) * std::exp(cd(0.0, phase_x + phase_y)) + starboard(jj) * std::exp(cd(0.0, phase_x - phase_y)));
  }
  return h;
}

struct DriftAtHeading {
  Vector6 force;
  double scattered_w = 0.0, absorbed_w = 0.0, extinguished_w = 0.0;
};
std::vector<DriftAtHeading> far_field_drift(const Discretisation& disc, const FrequencyResult& r, double omega,
                                            const std::vector<double>& headings, double rho, double g,
                                            const Matrix6& mass, const Matrix6& stiffness,
                                            const Matrix6& external_damping) {
  using namespace std::complex_literals;
  const double k = omega * omega / g;
  double reach = 0.0;
  for (const auto& p : disc.panels) reach = std::max(reach, std::hypot(p.centroid.x(), p.centroid.y()));
  // |H|^2 has harmonics in theta up to about 2 K reach: the periodic trapezoidal rule with
  // several points per harmonic is then exact to rounding.
  const auto n_theta = static_cast<std::size_t>(std::max(360.0, 8.0 * std::ceil(2.0 * k * reach) + 64.0));
  const double dtheta = 2.0 * pi / static_cast<double>(n_theta);
  const Matrix6 system_real = -omega * omega * (mass + r.a) + stiffness;
  const Eigen::Matrix<cd, 6, 6> system = system_real.cast<cd>() + 1.0i * omega * (r.b + external_damping).cast<cd>();
  const Eigen::PartialPivLU<Eigen::Matrix<cd, 6, 6>> lu(system);
  std::vector<DriftAtHeading> out;
  for (std::size_t ib = 0; ib < headings.size(); ++ib) {
    const ComplexVector6 xi = lu.solve(r.f[ib]);
    const ComplexVector6 velocity = 1.0i * omega * xi;
    // Source strengths of the body's disturbance (diffraction plus radiation by the motions)
    // on the port panels and their mirror images.
    const auto col = 3 + static_cast<Eigen::Index>(ib);
    Eigen::VectorXcd port = r.sigma[0].col(col) + r.sigma[1].col(col);
    Eigen::VectorXcd starboard = r.sigma[0].col(col) - r.sigma[1].col(col);
    for (int c = 0; c < 2; ++c)
      for (int m = 0; m < 3; ++m) {
        const Eigen::VectorXcd part = velocity(class_dofs[c][m]) * r.sigma[c].col(m);
        port += part;
        starboard += (c == 0 ? 1.0 : -1.0) * part;
      }
    auto kochin = [&](double theta) { return kochin_function(disc, k, port, starboard, theta); };
    DriftAtHeading d;
    const double beta = headings[ib];
    double px = 0.0, py = 0.0;
    for (std::size_t t = 0; t < n_theta; ++t) {
      const double theta = dtheta * static_cast<double>(t);
      const double flux = 2.0 * pi * rho * omega * k * std::norm(kochin(theta)) * dtheta;
      d.scattered_w += flux;
      px += flux * std::cos(theta);
      py += flux * std::sin(theta);
    }
    d.extinguished_w = 2.0 * pi * rho * g * kochin(beta).real();
    d.absorbed_w = 0.5 * omega * omega * (xi.adjoint() * external_damping.cast<cd>() * xi)(0, 0).real();
    d.force = Vector6::Constant(std::numeric_limits<double>::quiet_NaN());
    d.force(0) = (k / omega) * (d.extinguished_w * std::cos(beta) - px);
    d.force(1) = (k / omega) * (d.extinguished_w * std::sin(beta) - py);
    out.push_back(d);
  }
  return out;
}

/// The radiation damping of each DOF from the far field, 4 pi rho w K int |H_j|^2 dtheta
/// (see far_field_drift), for the tests' check against the pressure integral.
Vector6 far_field_damping(const Discretisation& disc, const FrequencyResult& r, double omega, double rho, double g) {
  const double k = omega * omega / g;
  const std::size_t n_theta = 720;
  Vector6 out = Vector6::Zero();
  for (int c = 0; c < 2; ++c)
    for (int m = 0; m < 3; ++m) {
      // Unit velocity of one DOF: its sources, mirrored with the class's sign.
      const Eigen::VectorXcd port = r.sigma[c].col(m);
      const Eigen::VectorXcd starboard = (c == 0 ? 1.0 : -1.0) * port;
      double sum = 0.0;
      for (std::size_t t = 0; t < n_theta; ++t) {
        const double theta = 2.0 * pi * static_cast<double>(t) / static_cast<double>(n_theta);
        sum += std::norm(kochin_function(disc, k, port, starboard, theta));
      }
      out(class_dofs[c][m]) = 4.0 * pi * rho * omega * k * sum * 2.0 * pi / static_cast<double>(n_theta);
    }
  return out;
}

/// The database's coefficients from the per-frequency results (and drift, where computed), in
/// the order of the options' frequencies and headings.
HydroDB database_of(const PanelMethodOptions& options, const std::vector<FrequencyResult>& results,
                    const std::vector<std::vector<DriftAtHeading>>& drift) {
  const std::size_t nw = options.omega_rad_s.size(), nb = options.heading_rad.size();
  HydroDB db;
  db.omega_rad_s = options.omega_rad_s;
  db.heading_rad = options.heading_rad;
  db.excitation.resize(nw * nb);
  for (std::size_t iw = 0; iw < nw; ++iw) {
    db.added_mass.push_back(results[iw].a);
    db.radiation_damping.push_back(results[iw].b);
    for (std::size_t ib = 0; ib < nb; ++ib) db.excitation_at(iw, ib) = results[iw].f[ib];
    for (const auto& d : drift[iw]) db.mean_drift.push_back(d.force);
  }
  db.rho_kg_m3 = options.rho_kg_m3;
  db.g_m_s2 = options.g_m_s2;
  db.depth_m = options.water_depth_m;
  db.provenance.origin = DatabaseOrigin::panel_method;
  return db;
}

}  // namespace

std::vector<std::string> validate(const PanelMethodOptions& o) {
  std::vector<std::string> e;
  if (o.omega_rad_s.empty()) e.push_back("omega_rad_s: at least one frequency is required");
  for (std::size_t k = 0; k < o.omega_rad_s.size(); ++k) {
    if (!(o.omega_rad_s[k] > 0.0)) e.push_back(fmt::format("omega_rad_s[{}] = {}: must be > 0", k, o.omega_rad_s[k]));
    if (k > 0 && !(o.omega_rad_s[k] > o.omega_rad_s[k - 1]))
      e.push_back(fmt::format("omega_rad_s[{}] = {}: must be strictly ascending", k, o.omega_rad_s[k]));
  }
  if (o.heading_rad.empty()) e.push_back("heading_rad: at least one direction is required");
  if (!(o.rho_kg_m3 > 0.0)) e.push_back(fmt::format("rho_kg_m3 = {}: must be > 0", o.rho_kg_m3));
  if (!(o.g_m_s2 > 0.0)) e.push_back(fmt::format("g_m_s2 = {}: must be > 0", o.g_m_s2));
  if (!(o.panel_size_m > 0.0)) e.push_back(fmt::format("panel_size_m = {}: must be > 0", o.panel_size_m));
  if (o.threads < 0) e.push_back(fmt::format("threads = {}: must be >= 0", o.threads));
  if (o.waterline_refinement < 0 || o.waterline_refinement > 20)
    e.push_back(fmt::format("waterline_refinement = {}: must be in 0..20", o.waterline_refinement));
  if (o.lid_waterline_refinement < 0 || o.lid_waterline_refinement > 20)
    e.push_back(fmt::format("lid_waterline_refinement = {}: must be in 0..20", o.lid_waterline_refinement));
  if (!(o.water_depth_m > 0.0)) e.push_back(fmt::format("water_depth_m = {}: must be > 0 (infinity: deep water)", o.water_depth_m));
  if (std::isfinite(o.water_depth_m) && o.mean_drift)
    e.push_back("mean_drift: the far-field momentum balance is written for deep water; it is not available in finite depth");
  return e;
}

double panel_solver_bytes(std::size_t panels, int threads) {
  // Four real Rankine matrices shared by all frequencies, then per thread four complex
  // matrices and the complex system being factorised.
  const double n2 = static_cast<double>(panels) * static_cast<double>(panels);
  return n2 * (4.0 * 8.0 + static_cast<double>(std::max(threads, 1)) * 5.0 * 16.0);
}

namespace {
void require_solvable_mesh(double panels, const PanelMethodOptions& options, const std::string& where) {
  if (panels <= static_cast<double>(max_panels_per_half)) return;
  const int threads = thread_count(options.threads, options.omega_rad_s.size());
  throw InputError(where + "/vessel.toml", "field hydrodynamics.panel_size_m",
                   fmt::format("{:g} m gives about {:.0f} panels per half hull, more than the {} the dense solver takes "
                               "(it would need about {:.0f} GiB); use a coarser panel size",
                               options.panel_size_m, panels, max_panels_per_half,
                               panel_solver_bytes(static_cast<std::size_t>(std::min(panels, 1e9)), threads) / (1024.0 * 1024.0 * 1024.0)));
}

// The sea floor must lie below every panel; a body may stand on it (a bottom-mounted column:
// the floor closes it, so no panel lies on the floor itself).
void require_water_below(const std::vector<FlatPanel>& panels, double depth, const std::string& where) {
  if (!std::isfinite(depth)) return;
  const double tolerance = 1e-9 * depth;
  for (const auto& p : panels) {
    for (int a = 0; a < p.vertex_count; ++a)
      if (p.vertex[static_cast<std::size_t>(a)].z() < -depth - tolerance)
        throw InputError(where, "water depth",
                         fmt::format("{:g} m is less than the body's draught ({:g} m at a panel vertex)", depth,
                                     -p.vertex[static_cast<std::size_t>(a)].z()));
    if (p.centroid.z() < -depth + tolerance)
      throw InputError(where, "water depth",
                       fmt::format("a panel lies on the sea floor at {:g} m: leave it out (the floor closes a body "
                                   "that stands on it) or give a deeper floor",
                                   depth));
  }
}

std::string water_text(double depth) {
  return std::isfinite(depth) ? fmt::format("water {:g} m deep", depth) : std::string("deep water");
}
}  // namespace

double first_irregular_frequency(const panel::HullMesh& mesh, double draught_m, double g) {
  const double l = mesh.waterline_length_m, b = mesh.waterline_breadth_m;
  if (!(l > 0.0) || !(b > 0.0)) return std::numeric_limits<double>::infinity();
  const double k = pi * std::sqrt(1.0 / (l * l) + 1.0 / (b * b));
  return std::sqrt(g * k / std::tanh(k * draught_m));
}

HydroDB panel_method_database(const VesselModel& vessel, const PanelMethodOptions& options) {
  const std::string where = vessel.folder.empty() ? vessel.name : vessel.folder;
  throw_if_invalid(validate(options), where, "panel method options");
  // A first estimate from the main dimensions (half girth about T + B/2) refuses absurd sizes
  // before meshing; the mesh's own count decides.
  const double size = options.panel_size_m;
  require_solvable_mesh(0.25 * (vessel.lpp_m / size) * ((vessel.draught_m + 0.5 * vessel.breadth_m) / size), options,
                        where);
  const HullMesh mesh = port_half_mesh(vessel, options.panel_size_m, options.waterline_refinement);
  if (mesh.panels.empty()) throw InputError(where, "hull.sections", "no immersed section to panel");
  require_solvable_mesh(static_cast<double>(mesh.panels.size()), options, where);
  const double w_irr = first_irregular_frequency(mesh, vessel.draught_m, options.g_m_s2);
  using IF = IrregularFrequencies;
  const double limit = 0.95 * w_irr;
  if (options.irregular_frequencies == IF::refuse && options.omega_rad_s.back() >= limit)
    throw InputError(where, "panel method frequencies",
                     fmt::format("{:.3f} rad/s is at or above 0.95 x the first irregular frequency {:.3f} rad/s of the "
                                 "source formulation (no lid); use strip theory there or fewer frequencies",
                                 options.omega_rad_s.back(), w_irr));

  StripTheoryOptions constants;
  constants.omega_rad_s = {1.0};
  constants.heading_rad = {0.0};
  constants.rho_kg_m3 = options.rho_kg_m3;
  constants.g_m_s2 = options.g_m_s2;
  MassProperties mp = mass_properties(vessel, constants);

  // Which frequencies get the lid.
  const std::size_t nw = options.omega_rad_s.size();
  std::vector<bool> with_lid(nw, false);
  for (std::size_t iw = 0; iw < nw; ++iw)
    with_lid[iw] = options.irregular_frequencies == IF::lid_everywhere ||
                   (options.irregular_frequencies == IF::lid_above_limit && options.omega_rad_s[iw] >= limit);
  const bool any_lid = std::find(with_lid.begin(), with_lid.end(), true) != with_lid.end();

  // Two discretisations: the plain one (hull only) below the limit, and above it the hull
  // graded towards the waterline (lid_waterline_refinement) with the lid's panels.
  // (The plain one is not built when the lid serves every frequency and no A44 is needed.)
  const bool any_plain = std::find(with_lid.begin(), with_lid.end(), false) != with_lid.end();
  std::optional<Discretisation> plain;
  require_water_below(mesh.panels, options.water_depth_m, where + "/vessel.toml");
  if (any_plain || vessel.loading.kxx_in_water_m) plain = discretise(mesh.panels, {}, options.water_depth_m);
  // A roll radius of gyration "in water" includes A44 at the natural roll frequency; strip
  // theory's A44 gave the dry k_xx above, so take the panel method's own instead (one solve at
  // that frequency; the frequency depends on C44 and k_xx in water only).
  double a44_roll = 0.0;
  if (vessel.loading.kxx_in_water_m) {
    const double kw = *vessel.loading.kxx_in_water_m, m = mp.mass_kg, zg = mp.centre_of_gravity_m.z();
    a44_roll = solve_frequency(*plain, mp.roll_natural_frequency_rad_s, {}, options.rho_kg_m3, options.g_m_s2).a(3, 3);
    const double kxx2 = kw * kw - a44_roll / m - zg * zg;
    if (!(kxx2 > 0.0))
      throw InputError(where + "/vessel.toml", "field loading.kxx_in_water_m",
                       fmt::format("{} m is too small: the added roll inertia alone gives sqrt(A44/m) = {:.3f} m", kw,
                                   std::sqrt(std::max(a44_roll / m, 0.0))));
    mp.kxx_m = std::sqrt(kxx2);
    mp.mass(3, 3) = m * (kxx2 + zg * zg);
  }
  std::optional<Discretisation> lidded;
  std::size_t lid_count = 0, lid_hull_count = 0;
  if (any_lid) {
    const HullMesh graded = port_half_mesh(vessel, options.panel_size_m, options.lid_waterline_refinement);
    const std::vector<FlatPanel> lid = interior_waterplane_mesh(vessel, options.panel_size_m);
    lid_count = lid.size();
    require_solvable_mesh(static_cast<double>(graded.panels.size() + lid.size()), options, where);
    lid_hull_count = graded.panels.size();
    lidded = discretise(graded.panels, lid, options.water_depth_m);
  }

  std::vector<FrequencyResult> results(nw);
  std::vector<std::vector<DriftAtHeading>> drift(nw);
  parallel_for(nw, options.threads, [&](std::size_t iw) {
    const Discretisation& disc = with_lid[iw] ? *lidded : *plain;
    results[iw] = solve_frequency(disc, options.omega_rad_s[iw], options.heading_rad, options.rho_kg_m3, options.g_m_s2);
    if (options.mean_drift)
      drift[iw] = far_field_drift(disc, results[iw], options.omega_rad_s[iw], options.heading_rad, options.rho_kg_m3,
                                  options.g_m_s2, mp.mass, mp.hydrostatic_stiffness, Matrix6::Zero());
  });

  HydroDB db = database_of(options, results, drift);
  db.mass = mp.mass;
  db.hydrostatic_stiffness = mp.hydrostatic_stiffness;
  db.centre_of_gravity_m = mp.centre_of_gravity_m;
  db.displaced_volume_m3 = mp.mass_kg / options.rho_kg_m3;
  db.provenance.source = "panel method: " + where;
  db.provenance.notes = fmt::format(
      "3-D panel method (constant sources, {}, zero speed) on {} panels per half hull of about {:g} m; "
      "mesh volume {:.1f} m^3 (sections {:.1f} m^3); first irregular frequency about {:.3f} rad/s ({}); mass and "
      "hydrostatics from the sections{}{}",
      water_text(options.water_depth_m), mesh.panels.size(), options.panel_size_m, enclosed_volume(mesh), db.displaced_volume_m3, w_irr,
      any_lid ? fmt::format("from {:.3f} rad/s up a lid of {} panels per half, with the hull graded towards the "
                            "waterline ({} levels, {} panels per half)",
                            options.irregular_frequencies == IF::lid_everywhere ? options.omega_rad_s.front() : limit,
                            lid_count, options.lid_waterline_refinement, lid_hull_count)
              : std::string("no lid needed"),
      vessel.loading.kxx_in_water_m
          ? fmt::format("; dry k_xx {:.3f} m from k_xx in water {:g} m with the panel method's A44 = {:.4g} kg m^2 at {:.4f} rad/s",
                        mp.kxx_m, *vessel.loading.kxx_in_water_m, a44_roll, mp.roll_natural_frequency_rad_s)
          : std::string(),
      options.mean_drift ? "; mean drift in surge and sway by the far-field momentum balance, potential-flow motions "
                           "without viscous damping (no heave, roll, pitch or yaw drift)"
                         : "");
  return db;
}

HydroDB panel_method_database(const PanelBody& body, const PanelMethodOptions& options, FarFieldCheck* check) {
  throw_if_invalid(validate(options), body.name, "panel method options");
  if (body.port_half.empty()) throw InputError(body.name, "panels", "no panels");
  require_solvable_mesh(static_cast<double>(body.port_half.size()), options, body.name);
  // The first irregular frequency from the waterline's extent and the draught: no lid can be
  // built on a mesh without sections, so frequencies from 0.95 of it are refused.
  HullMesh extent;
  double x_min = 1e300, x_max = -1e300, draught = 0.0;
  for (const auto& p : body.port_half)
    for (int a = 0; a < p.vertex_count; ++a) {
      const Vector3d& v = p.vertex[static_cast<std::size_t>(a)];
      draught = std::max(draught, -v.z());
      if (std::abs(v.z()) > 1e-6) continue;
      x_min = std::min(x_min, v.x());
      x_max = std::max(x_max, v.x());
      extent.waterline_breadth_m = std::max(extent.waterline_breadth_m, 2.0 * std::abs(v.y()));
    }
  extent.waterline_length_m = x_max > x_min ? x_max - x_min : 0.0;
  const double w_irr = first_irregular_frequency(extent, draught, options.g_m_s2);
  if (options.omega_rad_s.back() >= 0.95 * w_irr && options.irregular_frequencies != IrregularFrequencies::ignore)
    throw InputError(body.name, "panel method frequencies",
                     fmt::format("{:.3f} rad/s is at or above 0.95 x the first irregular frequency {:.3f} rad/s of the "
                                 "mesh (a mesh without sections gets no lid)",
                                 options.omega_rad_s.back(), w_irr));
  require_water_below(body.port_half, options.water_depth_m, body.name);
  if (check && std::isfinite(options.water_depth_m))
    throw InputError(body.name, "far-field check", "written for deep water; not available in finite depth");
  const Discretisation disc = discretise(body.port_half, {}, options.water_depth_m);
  const std::size_t nw = options.omega_rad_s.size();
  std::vector<FrequencyResult> results(nw);
  std::vector<std::vector<DriftAtHeading>> drift(nw);
  std::vector<Vector6> damping(nw, Vector6::Zero());
  parallel_for(nw, options.threads, [&](std::size_t iw) {
    const double w = options.omega_rad_s[iw];
    results[iw] = solve_frequency(disc, w, options.heading_rad, options.rho_kg_m3, options.g_m_s2);
    if (options.mean_drift)
      drift[iw] = far_field_drift(disc, results[iw], w, options.heading_rad, options.rho_kg_m3, options.g_m_s2, body.mass,
                                  body.hydrostatic_stiffness, body.external_damping);
    if (check) damping[iw] = far_field_damping(disc, results[iw], w, options.rho_kg_m3, options.g_m_s2);
  });
  HydroDB db = database_of(options, results, drift);
  if (check) {
    for (const auto& at_frequency : drift)
      for (const auto& d : at_frequency) check->energy.push_back({d.scattered_w, d.absorbed_w, d.extinguished_w});
    check->damping = damping;
  }
  db.mass = body.mass;
  db.hydrostatic_stiffness = body.hydrostatic_stiffness;
  db.external_damping = body.external_damping;
  db.centre_of_gravity_m = body.centre_of_gravity_m;
  db.displaced_volume_m3 = enclosed_volume(HullMesh{body.port_half, 0.0, 0.0});
  db.provenance.source = "panel method: " + body.name;
  db.provenance.notes = fmt::format(
      "3-D panel method (constant sources, {}, zero speed) on the {} panels per half of {}; first irregular "
      "frequency about {:.3f} rad/s; mass, hydrostatics and external damping as given{}",
      water_text(options.water_depth_m), body.port_half.size(), body.name, w_irr,
      options.mean_drift ? "; mean drift in surge and sway by the far-field momentum balance" : "");
  return db;
}

}  // namespace workability::hydro
