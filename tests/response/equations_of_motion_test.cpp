#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <numbers>
#include <sstream>

#include <fmt/format.h>

#include "core/error.hpp"
#include "hydro/io/wamit.hpp"
#include "response/equations_of_motion.hpp"
#include "response/io/wamit_rao.hpp"
#include "test_support.hpp"

using namespace workability;

namespace {

constexpr double deg = std::numbers::pi / 180.0;

struct Worst {
  double amplitude_error = 0.0;  // relative
  double phase_error_deg = 0.0;
  std::string amplitude_where, phase_where;
  std::size_t compared = 0;
};

/// Compares `ours` with `reference` where |reference| > threshold x (that DOF's peak), for
/// periods up to max_period_s.
Worst compare(const response::RaoSet& ours, const response::RaoSet& reference, double threshold, double max_period_s = 1e9,
              int only_dof = -1) {
  Worst w;
  EXPECT_EQ(ours.frequency_count(), reference.frequency_count());
  EXPECT_EQ(ours.heading_count(), reference.heading_count());
  for (int d = 0; d < 6; ++d) {
    if (only_dof >= 0 && d != only_dof) continue;
    double peak = 0.0;
    for (const auto& x : reference.rao) peak = std::max(peak, std::abs(x(d)));
    for (std::size_t iw = 0; iw < reference.frequency_count(); ++iw)
      for (std::size_t ib = 0; ib < reference.heading_count(); ++ib) {
        EXPECT_NEAR(ours.omega_rad_s[iw], reference.omega_rad_s[iw], 1e-9);
        EXPECT_NEAR(ours.heading_rad[ib], reference.heading_rad[ib], 1e-12);
        const auto ref = reference.at(iw, ib)(d);
        const auto our = ours.at(iw, ib)(d);
        if (std::abs(ref) <= threshold * peak || 2 * std::numbers::pi / reference.omega_rad_s[iw] > max_period_s) continue;
        ++w.compared;
        const double ea = std::abs(std::abs(our) / std::abs(ref) - 1.0);
        const double ep = std::abs(std::arg(our / ref)) / deg;
        const std::string where = fmt::format("{} T = {:.2f} s beta = {:.0f} deg (|ref| = {:.4g})",
                                              hydro::to_string(static_cast<hydro::Dof>(d)),
                                              2 * std::numbers::pi / reference.omega_rad_s[iw],
                                              reference.heading_rad[ib] / deg, std::abs(ref));
        if (ea > w.amplitude_error) {
          w.amplitude_error = ea;
          w.amplitude_where = where;
        }
        if (ep > w.phase_error_deg) {
          w.phase_error_deg = ep;
          w.phase_where = where;
        }
      }
  }
  return w;
}

struct Limits {
  double amplitude = 0.01;
  double phase_deg = 2.0;
};

void check_case(const std::string& name, Limits all, double max_period_s, Limits below) {
  const auto prefix = (test::shared_data() / "hydro" / ("wamit-" + name) / name).string();
  const hydro::HydroDB db = hydro::read_wamit(prefix);
  const response::RaoSet ours = response::solve_raos(db);
  const response::RaoSet reference = response::read_wamit_raos(prefix + ".4");
  EXPECT_EQ(reference.heading_count(), 19u);
  for (const double period : {1e9, max_period_s}) {
    const Worst w = compare(ours, reference, 0.05, period);
    const Limits l = period > 1e8 ? all : below;
    std::cout << fmt::format("[{}, T <= {:g} s] compared {} values; worst amplitude error {:.3f} % at {}; worst phase error "
                             "{:.3f} deg at {}\n",
                             name, period, w.compared, 100 * w.amplitude_error, w.amplitude_where, w.phase_error_deg,
                             w.phase_where);
    EXPECT_GT(w.compared, 1000u);
    EXPECT_LT(w.amplitude_error, l.amplitude) << w.amplitude_where;
    EXPECT_LT(w.phase_error_deg, l.phase_deg) << w.phase_where;
  }
}

/// Per DOF the worst errors of one case, as rows of docs/validation/wamit_raos.csv.
std::string validation_rows(const std::string& name) {
  const auto prefix = (test::shared_data() / "hydro" / ("wamit-" + name) / name).string();
  const response::RaoSet ours = response::solve_raos(hydro::read_wamit(prefix));
  const response::RaoSet reference = response::read_wamit_raos(prefix + ".4");
  std::string rows;
  for (int d = 0; d < 6; ++d) {
    const Worst w = compare(ours, reference, 0.05, 1e9, d);
    rows += fmt::format("{},{},{},{:.4f},\"{}\",{:.4f},\"{}\"\n", name, hydro::to_string(static_cast<hydro::Dof>(d)), w.compared,
                        100 * w.amplitude_error, w.amplitude_where, w.phase_error_deg, w.phase_where);
  }
  return rows;
}

}  // namespace

// The WAMIT check: amplitude within 1 % and phase within 2 deg wherever |RAO| > 5 % of
// that DOF's peak, all 19 directions. Met for every period up to 134 s; at the two longest
// periods (148 s, 164 s) the surge phase differs by up to 2.7 deg. That residual is in the
// reference data, not in the solver: tanker.4 was not solved with the tanker.3 excitation (see
// TankerWamitRaosImplyTheHaskindExcitationNotTheDotThree below and docs/validation/wamit_raos.md).
TEST(EquationsOfMotion, TankerReproducesWamitMotionRaos) {
  WORKABILITY_REQUIRE_SHARED("hydro/wamit-tanker/tanker.4");
  check_case("tanker", {0.01, 3.0}, 140.0, {0.01, 2.0});
}

namespace {

using cd = std::complex<double>;

/// The impedance the solver builds: -w^2 (M + A) + i w (B + B_ext) + C + C_ext.
hydro::ComplexMatrix6 impedance(const hydro::HydroDB& db, std::size_t iw) {
  const double w = db.omega_rad_s[iw];
  hydro::ComplexMatrix6 z = (-w * w * (db.mass + db.added_mass[iw]) + db.hydrostatic_stiffness + db.external_stiffness).cast<cd>();
  z += cd(0.0, w) * (db.radiation_damping[iw] + db.external_damping).cast<cd>();
  return z;
}

/// A panel of a low-order WAMIT .gdf: centroid and area vector (pointing into the body, as
/// WAMIT's normal), mirrored panels included.
struct Panel {
  Eigen::Vector3d centroid, area;
};

std::vector<Panel> read_low_order_gdf(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  std::getline(in, line);  // ULEN GRAV
  int isx = 0, isy = 0, n = 0;
  std::getline(in, line);
  std::istringstream(line) >> isx >> isy;
  std::getline(in, line);
  std::istringstream(line) >> n;
  std::vector<double> v;
  for (double x; in >> x;) v.push_back(x);
  EXPECT_GE(v.size(), 12u * static_cast<std::size_t>(n)) << path;
  std::vector<Panel> panels;
  for (std::size_t k = 0; k < static_cast<std::size_t>(n) && 12 * (k + 1) <= v.size(); ++k) {
    Eigen::Vector3d p[4];
    for (std::size_t j = 0; j < 4; ++j) p[j] = Eigen::Vector3d(v[12 * k + 3 * j], v[12 * k + 3 * j + 1], v[12 * k + 3 * j + 2]);
    panels.push_back({(p[0] + p[1] + p[2] + p[3]) / 4.0, 0.5 * (p[2] - p[0]).cross(p[3] - p[1])});
  }
  auto mirror = [&](int axis) {
    const std::size_t m = panels.size();
    for (std::size_t k = 0; k < m; ++k) {
      Panel q = panels[k];
      q.centroid(axis) = -q.centroid(axis);
      q.area(axis) = -q.area(axis);
      panels.push_back(q);
    }
  };
  if (isx) mirror(0);
  if (isy) mirror(1);
  double s3 = 0.0;
  for (const auto& q : panels) s3 += q.area.z();
  if (s3 < 0.0)
    for (auto& q : panels) q.area = -q.area;  // into the body: the integral of n3 is +A_wp
  return panels;
}

/// Froude-Krylov force per unit wave amplitude on the panels, deep water, e^{+iwt}.
hydro::ComplexVector6 froude_krylov(const std::vector<Panel>& panels, double rho, double g, double k, double beta) {
  hydro::ComplexVector6 f = hydro::ComplexVector6::Zero();
  for (const auto& q : panels) {
    const Eigen::Vector3d& c = q.centroid;
    const cd p = rho * g * std::exp(cd(k * c.z(), -k * (c.x() * std::cos(beta) + c.y() * std::sin(beta))));
    const Eigen::Vector3d moment = c.cross(q.area);
    for (int i = 0; i < 3; ++i) {
      f(i) += p * q.area(i);
      f(i + 3) += p * moment(i);
    }
  }
  return f;
}

/// The radiation part of the Haskind exciting force in the long-wave limit (incident-wave
/// exponential ~ 1 over the hull): -w^2 sum_j (A_ji - i B_ji / w) d_j with d = (-i cos b, -i sin b, 1).
cd haskind_radiation_term(const hydro::HydroDB& db, std::size_t iw, int i, double beta) {
  const double w = db.omega_rad_s[iw];
  const hydro::Matrix6& a = db.added_mass[iw];
  const hydro::Matrix6& b = db.radiation_damping[iw];
  auto c = [&](int j) { return cd(a(j, i), -b(j, i) / w); };
  return -w * w * (c(2) - cd(0.0, std::cos(beta)) * c(0) - cd(0.0, std::sin(beta)) * c(1));
}

}  // namespace

// Why the tanker's surge phase misses 2 deg at 148 s and 164 s. For WAMIT's own RAOs x (.4), the
// force our equations need, f_4 = Z x, differs from the .3 excitation in surge by a real,
// heading-independent ~ -0.118 rho g A (-1.19 kN per m of wave amplitude) at long periods; since
// the surge RAO x1 changes sign between head and following seas and this offset does not, it is
// no surge impedance term. It is the long-wave limit of the Haskind exciting force: the
// Froude-Krylov force on the panels of tanker.gdf plus the radiation term
// -w^2 [(A_3i - i B_3i / w) - i cos(beta) (A_1i - ...) - i sin(beta) (A_2i - ...)], which f_4 matches to
// within ~20 N in surge (and 0.005 % in pitch), while the diffraction force of .3 misses it by
// ~1.2 kN in surge (0.37 % in pitch). So tanker.4 was solved with a Haskind-type excitation,
// which the database does not hold (no .2): from .1 .3 .hst .frc no solver can do better.
TEST(EquationsOfMotion, TankerWamitRaosImplyTheHaskindExcitationNotTheDotThree) {
  WORKABILITY_REQUIRE_SHARED("hydro/wamit-tanker/tanker.gdf");
  const auto prefix = (test::shared_data() / "hydro" / "wamit-tanker" / "tanker").string();
  const hydro::HydroDB db = hydro::read_wamit(prefix);
  const response::RaoSet reference = response::read_wamit_raos(prefix + ".4");
  const std::vector<Panel> panels = read_low_order_gdf(prefix + ".gdf");
  ASSERT_EQ(panels.size(), 2u * 2375u);
  const double rho_g = db.rho_kg_m3 * db.g_m_s2;
  std::size_t beam = db.heading_count();
  for (std::size_t ib = 0; ib < db.heading_count(); ++ib)
    if (std::abs(db.heading_rad[ib] - 90.0 * deg) < 1e-9) beam = ib;
  ASSERT_LT(beam, db.heading_count());
  std::size_t checked = 0;
  for (std::size_t iw = 0; iw < db.frequency_count(); ++iw) {
    const double w = db.omega_rad_s[iw], period = 2 * std::numbers::pi / w;
    if (period < 99.0) continue;
    const hydro::ComplexMatrix6 z = impedance(db, iw);
    // Surge offset f_4 - F_3: real and the same for every heading.
    double lo = 1e300, hi = -1e300;
    for (std::size_t ib = 0; ib < db.heading_count(); ++ib) {
      const cd d = (z * reference.at(iw, ib))(0) - db.excitation_at(iw, ib)(0);
      EXPECT_LT(std::abs(d.imag()), 0.03 * std::abs(d.real())) << "T = " << period << " s, beta = " << db.heading_rad[ib] / deg;
      lo = std::min(lo, d.real());
      hi = std::max(hi, d.real());
    }
    const double mean = 0.5 * (lo + hi);
    EXPECT_LT(hi - lo, 0.03 * std::abs(mean)) << "T = " << period << " s";
    EXPECT_GT(mean / rho_g, -0.125) << "T = " << period << " s";
    EXPECT_LT(mean / rho_g, -0.110) << "T = " << period << " s";
    // Beam seas: the long-wave Haskind force against the force .4 implies and the .3 force.
    const double k = w * w / db.g_m_s2;
    const hydro::ComplexVector6 fk = froude_krylov(panels, db.rho_kg_m3, db.g_m_s2, k, db.heading_rad[beam]);
    const hydro::ComplexVector6 f4 = z * reference.at(iw, beam);
    const hydro::ComplexVector6& f3 = db.excitation_at(iw, beam);
    for (int i : {0, 4}) {
      const cd haskind = fk(i) + haskind_radiation_term(db, iw, i, db.heading_rad[beam]);
      std::cout << fmt::format("T = {:6.2f} s beta = 90 {}: .3 {:.6g}, implied by .4 {:.6g}, long-wave Haskind {:.6g}\n", period,
                               hydro::to_string(static_cast<hydro::Dof>(i)), f3(i).real(), f4(i).real(), haskind.real());
      EXPECT_LT(std::abs(f4(i) - haskind), 0.05 * std::abs(f3(i) - f4(i))) << "T = " << period << " s, mode " << i + 1;
    }
    // Independent of .4: the .3 excitation with only the real part of its surge force replaced by
    // that long-wave Haskind value reproduces WAMIT's surge phase to within 0.1 deg (2.7 deg with .3).
    double peak = 0.0;
    for (const auto& x : reference.rao) peak = std::max(peak, std::abs(x(0)));
    const Eigen::PartialPivLU<hydro::ComplexMatrix6> lu(z);
    double worst_3 = 0.0, worst_haskind = 0.0;
    for (std::size_t ib = 0; ib < db.heading_count(); ++ib) {
      const cd ref = reference.at(iw, ib)(0);
      if (std::abs(ref) <= 0.05 * peak) continue;
      const double beta = db.heading_rad[ib];
      hydro::ComplexVector6 f = db.excitation_at(iw, ib);
      worst_3 = std::max(worst_3, std::abs(std::arg(hydro::ComplexVector6(lu.solve(f))(0) / ref)) / deg);
      const cd haskind = froude_krylov(panels, db.rho_kg_m3, db.g_m_s2, k, beta)(0) + haskind_radiation_term(db, iw, 0, beta);
      f(0) = cd(haskind.real(), f(0).imag());
      worst_haskind = std::max(worst_haskind, std::abs(std::arg(hydro::ComplexVector6(lu.solve(f))(0) / ref)) / deg);
    }
    std::cout << fmt::format("T = {:6.2f} s: worst surge phase error {:.3f} deg with .3, {:.3f} deg with Re F1 from the long-wave "
                             "Haskind force\n", period, worst_3, worst_haskind);
    EXPECT_LT(worst_haskind, 0.1) << "T = " << period << " s";
    ++checked;
  }
  EXPECT_EQ(checked, 6u);  // T = 99.59 ... 163.88 s
}

// docs/validation/wamit_raos.csv (worst amplitude and phase errors per case and DOF) is what
// the code gives (WORKABILITY_UPDATE_VALIDATION=1 rewrites it).
TEST(EquationsOfMotion, WamitRaosValidationTableIsWhatTheCodeGives) {
  WORKABILITY_REQUIRE_SHARED("hydro/wamit-fpso/fpso.4");
  std::string text =
      "case,dof,values_compared,worst_amplitude_error_pct,worst_amplitude_where,worst_phase_error_deg,worst_phase_where\n";
  for (const char* name : {"tanker", "semisub", "fpso"}) text += validation_rows(name);
  test::check_or_update_validation_table("wamit_raos.csv", text);
}

// Not a Done-means item: reported. Worst cases are yaw (a nearly unexcited DOF of a symmetric
// platform) and roll/sway near resonance.
TEST(EquationsOfMotion, SemisubReproducesWamitMotionRaosWhereExcited) {
  WORKABILITY_REQUIRE_SHARED("hydro/wamit-semisub/semisub.4");
  check_case("semisub", {0.12, 6.0}, 1e9, {0.12, 6.0});
}

// The form-1 .frc (mass from the displaced volume, CG above the centre of buoyancy, radii of
// gyration about the body axes) reproduces fpso.4; yaw at short periods is the worst case.
TEST(EquationsOfMotion, FpsoWithFormOneMassReproducesWamitMotionRaos) {
  WORKABILITY_REQUIRE_SHARED("hydro/wamit-fpso/fpso.4");
  check_case("fpso", {0.06, 3.5}, 1e9, {0.06, 3.5});
}

namespace {
/// A one-DOF heave oscillator as a HydroDB: mass m + a, damping b, stiffness c, force f.
hydro::HydroDB oscillator(double m, double a, double b, double c, double f) {
  hydro::HydroDB db;
  db.provenance.source = "oscillator";
  db.omega_rad_s = {0.2, 0.5, 1.0, 2.0};
  db.heading_rad = {0.0, std::numbers::pi};
  db.mass = hydro::Matrix6::Identity() * m;
  db.hydrostatic_stiffness = hydro::Matrix6::Identity() * c;
  for (std::size_t k = 0; k < 4; ++k) {
    db.added_mass.push_back(hydro::Matrix6::Identity() * a);
    db.radiation_damping.push_back(hydro::Matrix6::Identity() * b);
    for (int h = 0; h < 2; ++h) db.excitation.push_back(hydro::ComplexVector6::Constant(std::complex<double>(f, 0.5 * f * h)));
  }
  return db;
}
}  // namespace

TEST(EquationsOfMotion, OneDofOscillatorMatchesTheClosedForm) {
  const double m = 2.0e6, a = 5.0e5, b = 3.0e5, c = 4.0e6, f = 1.0e5;
  const auto raos = response::solve_raos(oscillator(m, a, b, c, f));
  for (std::size_t k = 0; k < 4; ++k) {
    const double w = raos.omega_rad_s[k];
    const std::complex<double> expected = std::complex<double>(f, 0.5 * f) / std::complex<double>(c - w * w * (m + a), w * b);
    EXPECT_LE(std::abs(raos.at(k, 1)(2) - expected), 1e-12 * std::abs(expected));
  }
}

TEST(EquationsOfMotion, ImpedanceHookEqualsAdditionalDamping) {
  const auto db = oscillator(2.0e6, 5.0e5, 3.0e5, 4.0e6, 1.0e5);
  response::EquationsOfMotionOptions with_hook;
  with_hook.impedance = [](double w) { return (std::complex<double>(0.0, w) * hydro::ComplexMatrix6::Identity() * 7.0e5).eval(); };
  response::EquationsOfMotionOptions with_damping;
  with_damping.additional_damping = hydro::Matrix6::Identity() * 7.0e5;
  const auto x = response::solve_raos(db, with_hook), y = response::solve_raos(db, with_damping);
  for (std::size_t k = 0; k < x.rao.size(); ++k) EXPECT_LE((x.rao[k] - y.rao[k]).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(EquationsOfMotion, ExtraDofOfATunedAbsorberMatchesTheTwoMassClosedForm) {
  // Heave of the vessel (m1, c1) with a spring-mass absorber (m2, k2) on it: the classic
  // two-mass system [c1 + k2 - w^2 m1, -k2; -k2, k2 - w^2 m2] (x1, q) = (f, 0).
  const double m1 = 2.0e6, c1 = 4.0e6, m2 = 1.0e5, k2 = 1.5e5, f = 1.0e5;
  const auto db = oscillator(m1, 0.0, 0.0, c1, f);
  response::EquationsOfMotionOptions o;
  o.extra_dofs = response::ExtraDofs{{"absorber"}, [&](double w, const std::vector<double>& headings) {
                                       response::ExtraDofTerms t;
                                       t.vessel_from_extra = Eigen::MatrixXcd::Zero(6, 1);
                                       t.extra_from_vessel = Eigen::MatrixXcd::Zero(1, 6);
                                       t.vessel_from_extra(2, 0) = -k2;
                                       t.extra_from_vessel(0, 2) = -k2;
                                       t.extra_self = Eigen::MatrixXcd::Constant(1, 1, k2 - w * w * m2);
                                       t.excitation = Eigen::MatrixXcd::Zero(1, static_cast<Eigen::Index>(headings.size()));
                                       return t;
                                     }};
  o.additional_stiffness(2, 2) = k2;  // the absorber spring also acts on the vessel
  const auto result = response::solve_equations_of_motion(db, o);
  ASSERT_EQ(result.extra.size(), 8u);
  for (std::size_t k = 0; k < 4; ++k) {
    const double w = db.omega_rad_s[k];
    const double d11 = c1 + k2 - w * w * m1, d22 = k2 - w * w * m2, det = d11 * d22 - k2 * k2;
    const double x1 = f * d22 / det, q = f * k2 / det;
    EXPECT_NEAR(result.raos.at(k, 0)(2).real(), x1, 1e-12 * std::abs(x1));
    EXPECT_NEAR(result.extra[k * 2](0).real(), q, 1e-12 * std::abs(q));
  }
}

TEST(EquationsOfMotion, RejectsADatabaseWithoutMass) {
  auto db = oscillator(2.0e6, 0.0, 0.0, 4.0e6, 1.0);
  db.mass.setZero();
  try {
    (void)response::solve_raos(db);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "oscillator: field mass: the rigid-body mass matrix has a zero diagonal entry (no mass given: for WAMIT, the .frc)");
  }
}
