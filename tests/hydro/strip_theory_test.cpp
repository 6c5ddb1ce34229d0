// Strip theory (hydro/strip/strip_theory.hpp) and the vessel folders (hydro/io/vessel_reader):
// the box barge against the Capytaine reference of ../shared/data, the shipped vessels'
// displacement, Cb and natural roll periods against MARIN Table 1 (method.md section 5),
// hydrostatics against closed forms, and bad vessel files.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <numbers>

#include <gtest/gtest.h>

#include "core/csv.hpp"
#include "core/error.hpp"
#include "hydro/io/vessel_reader.hpp"
#include "hydro/strip/section_geometry.hpp"
#include "hydro/strip/strip_theory.hpp"
#include "test_support.hpp"

namespace {

using namespace workability;
using namespace workability::hydro;
constexpr double pi = std::numbers::pi;

std::string vessel_dir(const std::string& name) { return (test::source_dir() / "vessels" / name).string(); }

StripTheoryOptions box_options() {
  StripTheoryOptions o;
  for (int k = 0; k <= 26; ++k) o.omega_rad_s.push_back(0.2 + 0.05 * k);  // the reference grid
  o.heading_rad = {0.0, 0.25 * pi, 0.5 * pi, 0.75 * pi, pi};
  o.g_m_s2 = 9.81;  // as in the Capytaine run
  o.rho_kg_m3 = 1025.0;
  return o;
}

// Reference A, B [omega index][i][j] from box_AB.csv (1-based DOF indices in the file).
struct Reference {
  std::vector<double> omega;
  std::map<std::pair<int, int>, std::vector<double>> a, b;
};
Reference read_reference_ab() {
  const auto t = csv::read_file((test::shared_data() / "hydro/capytaine-box-barge/box_AB.csv").string());
  Reference r;
  const auto cw = t.column("omega_rad_s"), ci = t.column("i"), cj = t.column("j"), ca = t.column("A"),
             cb = t.column("B");
  for (const auto& row : t.rows) {
    const double w = t.number(row, cw);
    if (r.omega.empty() || w > r.omega.back() + 1e-9) r.omega.push_back(w);
    const std::pair<int, int> key{static_cast<int>(t.integer(row, ci)) - 1, static_cast<int>(t.integer(row, cj)) - 1};
    r.a[key].push_back(t.number(row, ca));
    r.b[key].push_back(t.number(row, cb));
  }
  return r;
}

TEST(VesselReader, ReadsTheShippedVesselsAndTheirPoints) {
  const VesselModel v = read_vessel(vessel_dir("dsv-80"));
  EXPECT_EQ(v.name, "dsv-80");
  EXPECT_DOUBLE_EQ(v.lpp_m, 80.0);
  ASSERT_EQ(v.points.size(), 3u);
  // Station 1 is 1/20 Lpp forward of the AP: x = (1 - 10) / 20 * 80 = -36 m; 10 m above
  // the keel is 10 - 4.4 m above the waterline.
  EXPECT_EQ(v.points[0].name, "stern_crane");
  EXPECT_DOUBLE_EQ(v.points[0].x_m, -36.0);
  EXPECT_EQ(v.points[2].name, "moonpool_crane");
  EXPECT_DOUBLE_EQ(v.points[2].x_m, -8.0);
  EXPECT_NEAR(v.points[2].z_m, 10.0 - 4.4, 1e-12);
  EXPECT_TRUE(v.loading.kxx_in_water_m.has_value());
  EXPECT_NO_THROW((void)read_vessel(vessel_dir("dsv-110")));
  EXPECT_NO_THROW((void)read_vessel(vessel_dir("box-barge-100x20x5")));
}

TEST(VesselReader, DsvSectionsCarryTheTable1DisplacementAndBlockCoefficient) {
  // MARIN Table 1: 3992 m^3 and 10303 m^3, Cb 0.70.
  for (const auto& [name, volume] : {std::pair{"dsv-80", 3992.0}, std::pair{"dsv-110", 10303.0}}) {
    const VesselModel v = read_vessel(vessel_dir(name));
    const auto hs = hull_hydrostatics(v.sections, v.draught_m, v.lpp_m, v.breadth_m);
    std::printf("%s: V = %.1f m^3 (Table 1 %.0f), Cb = %.4f, LCB = %.2f m, KB = %.3f m, BM = %.3f m\n", name,
                hs.volume_m3, volume, hs.block_coefficient, hs.x_b_m, hs.z_b_m + v.draught_m,
                hs.i_transverse_m4 / hs.volume_m3);
    EXPECT_NEAR(hs.volume_m3 / volume, 1.0, 0.005) << name;
    EXPECT_NEAR(hs.block_coefficient, 0.70, 0.005) << name;
  }
}

TEST(StripTheoryHydrostatics, BoxBargeMatchesTheClosedForm) {
  // Box L x B x T, G on the waterline: V = L B T, KB = T/2, BM = B^2 / (12 T),
  // C33 = rho g L B, C55 = rho g (B L^3 / 12 + V (z_B - z_G)).
  const VesselModel v = read_vessel(vessel_dir("box-barge-100x20x5"));
  StripTheoryOptions o = box_options();
  const MassProperties mp = mass_properties(v, o);
  const double rho = 1025.0, g = 9.81, L = 100.0, B = 20.0, T = 5.0, V = L * B * T;
  EXPECT_NEAR(mp.mass_kg, rho * V, 1e-6 * rho * V);
  EXPECT_NEAR(mp.gm_m, -T / 2.0 + B * B / (12.0 * T), 1e-9);
  EXPECT_NEAR(mp.hydrostatic_stiffness(2, 2), rho * g * L * B, 1e-6 * rho * g * L * B);
  EXPECT_NEAR(mp.hydrostatic_stiffness(4, 4), rho * g * (B * L * L * L / 12.0 - V * T / 2.0), 1e-3 * rho * g * B * L * L * L / 12.0);
  EXPECT_NEAR(mp.hydrostatic_stiffness(2, 4), 0.0, 1e-6 * rho * g * L * B * L);
  EXPECT_NEAR(mp.mass(3, 3), rho * V * 49.0, 1e-6 * rho * V * 49.0);
}

// Worst |strip / reference - 1| of A(i,i) or B(i,i) over [lo, hi] rad/s.
double worst(const HydroDB& db, const Reference& ref, bool damping, int i, double lo, double hi) {
  double e = 0.0;
  for (std::size_t iw = 0; iw < ref.omega.size(); ++iw) {
    if (ref.omega[iw] < lo - 1e-9 || ref.omega[iw] > hi + 1e-9) continue;
    const double s = damping ? db.radiation_damping[iw](i, i) : db.added_mass[iw](i, i);
    const double r = damping ? ref.b.at({i, i})[iw] : ref.a.at({i, i})[iw];
    e = std::max(e, std::abs(s / r - 1.0));
  }
  return e;
}

TEST(StripTheory, BoxBargeCoefficientsAgainstCapytaine) {
  // The validation band is 15 % over 0.3-1.2 rad/s. Strip theory meets it for heave added mass
  // above 0.6 rad/s and for roll added inertia everywhere; at long waves (kL < 5) and for
  // pitch at short waves the blunt-ended box is outside it (docs/validation/
  // strip_theory_box_barge.md). The bounds below are the measured worst cases rounded up,
  // so a regression in the solver fails here.
  WORKABILITY_REQUIRE_SHARED("hydro/capytaine-box-barge/box_AB.csv");
  const Reference ref = read_reference_ab();
  const VesselModel v = read_vessel(vessel_dir("box-barge-100x20x5"));
  const HydroDB db = strip_theory_database(v, box_options());
  ASSERT_EQ(db.omega_rad_s.size(), ref.omega.size());
  const int heave = 2, roll = 3, pitch = 4;
  std::printf("worst over 0.3-1.2 rad/s: A33 %.3f B33 %.3f A55 %.3f B55 %.3f A44 %.3f\n",
              worst(db, ref, false, heave, 0.3, 1.2), worst(db, ref, true, heave, 0.3, 1.2),
              worst(db, ref, false, pitch, 0.3, 1.2), worst(db, ref, true, pitch, 0.3, 1.2),
              worst(db, ref, false, roll, 0.3, 1.2));
  EXPECT_LT(worst(db, ref, false, heave, 0.6, 1.2), 0.15);   // measured 0.093
  EXPECT_LT(worst(db, ref, false, heave, 0.3, 1.2), 0.20);   // measured 0.194 (0.45 rad/s)
  EXPECT_LT(worst(db, ref, false, pitch, 0.4, 0.9), 0.15);   // measured 0.143
  EXPECT_LT(worst(db, ref, false, pitch, 0.3, 1.2), 0.45);   // measured 0.424 (0.30 rad/s)
  EXPECT_LT(worst(db, ref, false, roll, 0.3, 1.2), 0.06);    // measured 0.054
  // Default damping (2-D strips): within 15 % above 0.6 rad/s for heave, far above the 3-D
  // value at long waves.
  EXPECT_LT(worst(db, ref, true, heave, 0.6, 1.2), 0.15);    // measured 0.149
  EXPECT_GT(db.radiation_damping[2](2, 2) / ref.b.at({2, 2})[2], 2.0);  // 0.3 rad/s: 2.46
  EXPECT_LT(worst(db, ref, true, pitch, 0.9, 1.2), 0.50);    // measured 0.469
  // 3-D Haskind damping: close at long waves.
  auto o3d = box_options();
  o3d.damping = StripDamping::haskind_3d;
  const HydroDB db3 = strip_theory_database(v, o3d);
  std::printf("haskind_3d worst over 0.3-1.2 rad/s: B33 %.3f B55 %.3f\n", worst(db3, ref, true, heave, 0.3, 1.2),
              worst(db3, ref, true, pitch, 0.3, 1.2));
  EXPECT_LT(worst(db3, ref, true, heave, 0.7, 1.2), 0.15);   // measured 0.121
  EXPECT_LT(worst(db3, ref, true, heave, 0.3, 1.2), 0.28);   // measured 0.269 (0.50 rad/s)
  EXPECT_LT(worst(db3, ref, true, pitch, 0.9, 1.2), 0.22);   // measured 0.201
  EXPECT_LT(worst(db3, ref, true, pitch, 0.3, 1.2), 0.70);   // measured 0.672 (0.70 rad/s)
  EXPECT_LT(std::abs(db3.radiation_damping[2](2, 2) / ref.b.at({2, 2})[2] - 1.0), 0.10);
}

TEST(StripTheory, DsvNaturalRollPeriodsMatchTable1) {
  // Table 1: 9.6 s and 13.1 s, with k_xx = 0.36 B "in water" (added inertia included) and
  // GM 1.5 m: T = 2 pi k / sqrt(g GM) = 9.55 s and 13.15 s. Here the period is found
  // independently, as the root of C44 - w^2 (M44 + A44(w)) in the database.
  for (const auto& [name, table1] : {std::pair{"dsv-80", 9.6}, std::pair{"dsv-110", 13.1}}) {
    const VesselModel v = read_vessel(vessel_dir(name));
    StripTheoryOptions o;
    for (int k = 0; k <= 40; ++k) o.omega_rad_s.push_back(0.35 + 0.01 * k);
    o.heading_rad = {0.5 * pi};
    const HydroDB db = strip_theory_database(v, o);
    const MassProperties mp = mass_properties(v, o);
    const double c44 = db.hydrostatic_stiffness(3, 3), m44 = db.mass(3, 3);
    double period = 0.0;
    for (std::size_t i = 0; i + 1 < db.omega_rad_s.size(); ++i) {
      const double w0 = db.omega_rad_s[i], w1 = db.omega_rad_s[i + 1];
      const double f0 = c44 - w0 * w0 * (m44 + db.added_mass[i](3, 3));
      const double f1 = c44 - w1 * w1 * (m44 + db.added_mass[i + 1](3, 3));
      if (f0 > 0.0 && f1 <= 0.0) period = 2.0 * pi / (w0 + (w1 - w0) * f0 / (f0 - f1));
    }
    std::printf("%s: roll period %.3f s (Table 1 %.1f s); dry kxx %.3f m = %.3f B, in water %.3f m; "
                "A44/I44 %.3f; GM %.3f m\n",
                name, period, table1, mp.kxx_m, mp.kxx_m / v.breadth_m, mp.kxx_in_water_m,
                (mp.kxx_in_water_m * mp.kxx_in_water_m) / (mp.kxx_m * mp.kxx_m + std::pow(mp.centre_of_gravity_m.z(), 2)) - 1.0,
                mp.gm_m);
    EXPECT_NEAR(period / table1, 1.0, 0.01) << name;
    EXPECT_NEAR(mp.gm_m, 1.5, 1e-9) << name;
  }
}

// A vessel folder with one edit applied to a valid vessel.toml.
std::string write_vessel(const std::string& name, const std::string& toml, const std::string& sections) {
  const auto dir = test::temporary_folder("vessel_" + name);
  test::write_file(dir / "vessel.toml", toml);
  test::write_file(dir / "sections.csv", sections);
  return dir.string();
}

const std::string box_sections = "station,height_above_keel_m,half_breadth_m\n0,0,5\n0,3,5\n20,0,5\n20,3,5\n";
std::string box_toml(const std::string& loading_extra = "", const std::string& extra = "") {
  return "name = \"test\"\n" + extra +
         "[main_dimensions]\nlpp_m = 50.0\nbreadth_m = 10.0\ndraught_m = 2.0\n"
         "[hull]\nsections = \"sections.csv\"\n"
         "[loading]\ndisplacement_m3 = 1000.0\nkg_m = 2.0\nkxx_m = 4.0\nkyy_m = 12.5\nkzz_m = 12.5\n" +
         loading_extra;
}

template <class F>
InputError expect_input_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return InputError("", "", "");
}

TEST(VesselReader, AcceptsTablesOwnedByOtherReaders) {
  const auto dir = write_vessel("other_tables",
                                box_toml() + "[bilge_keels]\nlength_m = 20.0\n[anti_roll_tank]\nx = 1\n"
                                             "[moonpool]\ndiameter_m = 6.0\n[roll_damping]\nmethod = \"ikeda\"\n",
                                box_sections);
  const VesselModel v = read_vessel(dir);
  EXPECT_NEAR(hull_hydrostatics(v.sections, v.draught_m).volume_m3, 1000.0, 1e-9);
}

TEST(VesselReader, ReadsTheHydrodynamicsMethodAndRejectsBadOnes) {
  EXPECT_EQ(read_vessel(vessel_dir("dsv-80")).hydrodynamics.method, HydrodynamicMethod::strip_theory);
  const VesselModel box = read_vessel(vessel_dir("box-barge-100x20x5"));
  EXPECT_EQ(box.hydrodynamics.method, HydrodynamicMethod::panel_method);
  EXPECT_DOUBLE_EQ(box.hydrodynamics.panel_size_m, 2.0);
  {
    const auto dir = write_vessel("method", box_toml("", "[hydrodynamics]\nmethod = \"lewis\"\n"), box_sections);
    const auto e = expect_input_error([&] { (void)read_vessel(dir); });
    EXPECT_EQ(e.where(), "field hydrodynamics.method") << e.what();
    EXPECT_NE(e.problem().find("\"lewis\""), std::string::npos) << e.what();
  }
  {
    const auto dir = write_vessel("panel_size", box_toml("", "[hydrodynamics]\nmethod = \"panel-method\"\npanel_size_m = 3.0\n"),
                                  box_sections);
    const auto e = expect_input_error([&] { (void)read_vessel(dir); });
    EXPECT_EQ(e.where(), "field hydrodynamics.panel_size_m") << e.what();
  }
  {
    const auto dir = write_vessel("panel_key", box_toml("", "[hydrodynamics]\npanels = 3\n"), box_sections);
    const auto e = expect_input_error([&] { (void)read_vessel(dir); });
    EXPECT_NE(std::string(e.what()).find("panels"), std::string::npos) << e.what();
  }
}

TEST(VesselReader, BadFilesNameTheFileAndTheField) {
  {
    const auto dir = write_vessel("unknown", box_toml("", "[main_dimensions_extra]\n"), box_sections);
    const auto e = expect_input_error([&] { (void)read_vessel(dir); });
    EXPECT_NE(std::string(e.what()).find("vessel.toml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("main_dimensions_extra"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("accepted: name, description"), std::string::npos) << e.what();
  }
  {
    const auto dir = write_vessel("both", box_toml("gm_m = 1.0\n"), box_sections);
    const auto e = expect_input_error([&] { (void)read_vessel(dir); });
    EXPECT_EQ(e.where(), "field loading.kg_m") << e.what();
  }
  {
    std::string t = box_toml();
    t.replace(t.find("1000.0"), 6, "1100.0");
    const auto dir = write_vessel("displacement", t, box_sections);
    const auto e = expect_input_error([&] { (void)read_vessel(dir); });
    EXPECT_EQ(e.where(), "field loading.displacement_m3") << e.what();
    EXPECT_NE(e.problem().find("1000.0 m^3"), std::string::npos) << e.what();
  }
  {
    std::string t = box_toml();
    t.replace(t.find("kyy_m = 12.5\n"), 13, "");
    const auto dir = write_vessel("missing", t, box_sections);
    const auto e = expect_input_error([&] { (void)read_vessel(dir); });
    EXPECT_EQ(e.where(), "field loading.kyy_m") << e.what();
  }
  {
    const auto dir = write_vessel("order", box_toml(), "station,height_above_keel_m,half_breadth_m\n20,0,5\n20,3,5\n0,0,5\n0,3,5\n");
    const auto e = expect_input_error([&] { (void)read_vessel(dir); });
    EXPECT_NE(e.file().find("sections.csv"), std::string::npos) << e.what();
    EXPECT_EQ(e.where(), "line 4") << e.what();
  }
  {
    const auto dir = write_vessel("low", box_toml(), "station,height_above_keel_m,half_breadth_m\n0,0,5\n0,1.5,5\n20,0,5\n20,3,5\n");
    const auto e = expect_input_error([&] { (void)read_vessel(dir); });
    EXPECT_NE(e.problem().find("below the draught"), std::string::npos) << e.what();
  }
  {
    const auto dir = write_vessel("wide", box_toml(), "station,height_above_keel_m,half_breadth_m\n0,0,5\n0,3,6\n20,0,5\n20,3,5\n");
    const auto e = expect_input_error([&] { (void)read_vessel(dir); });
    EXPECT_NE(e.problem().find("breadth_m"), std::string::npos) << e.what();
  }
}

TEST(StripTheorySurge, LambCoefficientMatchesHisTable) {
  // Lamb (1932), art. 373, prolate spheroid, longitudinal motion: a/b = 4: 0.082,
  // a/b = 5: 0.059, a/b = 10: 0.021; the sphere: 1/2.
  EXPECT_NEAR(lamb_k1(4.0, 1.0), 0.082, 0.001);
  EXPECT_NEAR(lamb_k1(5.0, 1.0), 0.059, 0.001);
  EXPECT_NEAR(lamb_k1(10.0, 1.0), 0.021, 0.001);
  EXPECT_NEAR(lamb_k1(1.001, 1.0), 0.5, 0.001);
}

TEST(StripTheoryOptions, DefaultsNeedOnlyTheGridsAndBadValuesAreNamed) {
  StripTheoryOptions o;
  o.omega_rad_s = {0.5, 1.0};
  o.heading_rad = {0.0, pi};
  EXPECT_TRUE(validate(o).empty());
  o.omega_rad_s = {1.0, 0.5};
  ASSERT_FALSE(validate(o).empty());
  EXPECT_EQ(validate(o).front(), "omega_rad_s[1] = 0.5 is not above the previous 1");
}

}  // namespace
