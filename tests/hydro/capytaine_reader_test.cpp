#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <netcdf.h>

#include "core/csv.hpp"
#include "core/error.hpp"
#include "hydro/io/capytaine.hpp"
#include "test_support.hpp"

using namespace workability;

namespace {
std::string box() { return (test::shared_data() / "hydro/capytaine-box-barge/box.nc").string(); }

std::size_t index_of(const std::vector<double>& axis, double value) {
  for (std::size_t k = 0; k < axis.size(); ++k)
    if (std::abs(axis[k] - value) < 1e-9) return k;
  ADD_FAILURE() << value << " not on the axis";
  return 0;
}
}  // namespace

TEST(CapytaineReader, BoxBargeMatchesTheReferenceTablesInOurConvention) {
  WORKABILITY_REQUIRE_SHARED("hydro/capytaine-box-barge/box.nc");
  const hydro::HydroDB db = hydro::read_capytaine(box());
  ASSERT_EQ(db.frequency_count(), 27u);
  ASSERT_EQ(db.heading_count(), 5u);
  EXPECT_DOUBLE_EQ(db.rho_kg_m3, 1025.0);
  EXPECT_DOUBLE_EQ(db.g_m_s2, 9.81);
  EXPECT_TRUE(std::isinf(db.depth_m));
  EXPECT_NEAR(db.heading_rad[4], std::numbers::pi, 1e-12);  // wave_direction in rad, 180 deg = head seas
  EXPECT_NEAR(db.mass(0, 0), 1.025e7, 1.0);                 // inertia_matrix: 100 x 20 x 5 m x 1025

  // box_AB.csv: omega, i (force), j (motion), A, B; values as in the file (7 digits).
  const auto ab = csv::read_file((test::shared_data() / "hydro/capytaine-box-barge/box_AB.csv").string());
  std::size_t n = 0;
  for (const auto& row : ab.rows) {
    const std::size_t k = index_of(db.omega_rad_s, ab.number(row, 0));
    const auto i = static_cast<int>(ab.integer(row, 1) - 1), j = static_cast<int>(ab.integer(row, 2) - 1);
    const double a = ab.number(row, 3), b = ab.number(row, 4);
    EXPECT_NEAR(db.added_mass[k](i, j), a, 1e-6 * std::abs(a) + 1e-9 * db.added_mass[k].cwiseAbs().maxCoeff()) << i << j;
    EXPECT_NEAR(db.radiation_damping[k](i, j), b, 1e-6 * std::abs(b) + 1e-9 * db.radiation_damping[k].cwiseAbs().maxCoeff());
    ++n;
  }
  EXPECT_EQ(n, 27u * 36u);
  // box_F.csv: omega, beta_deg, i, re, im already conjugated to e^{+iwt}.
  const auto fx = csv::read_file((test::shared_data() / "hydro/capytaine-box-barge/box_F.csv").string());
  n = 0;
  for (const auto& row : fx.rows) {
    const std::size_t k = index_of(db.omega_rad_s, fx.number(row, 0));
    const std::size_t b = index_of(db.heading_rad, fx.number(row, 1) * std::numbers::pi / 180.0);
    const auto i = static_cast<int>(fx.integer(row, 2) - 1);
    const std::complex<double> expected(fx.number(row, 3), fx.number(row, 4));
    const double scale = db.excitation_at(k, b).cwiseAbs().maxCoeff();
    EXPECT_LE(std::abs(db.excitation_at(k, b)(i) - expected), 1e-6 * std::abs(expected) + 1e-9 * scale) << k << " " << b << " " << i;
    ++n;
  }
  EXPECT_EQ(n, 27u * 5u * 6u);
}

TEST(CapytaineReader, TranspositionOfRadiationIndicesIsVisibleInTheCouplings) {
  WORKABILITY_REQUIRE_SHARED("hydro/capytaine-box-barge/box.nc");
  const hydro::HydroDB db = hydro::read_capytaine(box());
  // box_AB.csv at 0.5 rad/s: A24 = -4.049909e6 (force sway, motion roll) but A42 = -5.977260e6,
  // A35 = 1087.089 but A53 = 1387.110: the matrices are not symmetric about a rotation centre
  // on the waterline, so reading [omega, radiating, influenced] the wrong way round would show.
  const std::size_t k = index_of(db.omega_rad_s, 0.5);
  EXPECT_NEAR(db.added_mass[k](1, 3), -4.049909e6, 1.0);
  EXPECT_NEAR(db.added_mass[k](3, 1), -5.977260e6, 1.0);
  EXPECT_NEAR(db.added_mass[k](2, 4), 1.087089e3, 1e-3);
  EXPECT_NEAR(db.added_mass[k](4, 2), 1.387110e3, 1e-3);
  EXPECT_NEAR(db.radiation_damping[k](2, 4), 6.443286e2, 1e-3);
  EXPECT_NEAR(db.radiation_damping[k](4, 2), 1.214054e2, 1e-3);
}

TEST(CapytaineReader, BadFilesNameTheFileAndVariable) {
  const auto dir = test::temporary_folder("capytaine_bad");
  const auto text = test::write_file(dir / "not.nc", "this is not netCDF\n").string();
  try {
    (void)hydro::read_capytaine(text);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(text + ": cannot open as netCDF:", 0), 0u) << e.what();
  }
  // A netCDF file with frequencies but no wave directions.
  const auto path = (dir / "partial.nc").string();
  int id = 0, dim = 0, var = 0;
  ASSERT_EQ(nc_create(path.c_str(), NC_CLOBBER | NC_NETCDF4, &id), NC_NOERR);
  nc_def_dim(id, "omega", 2, &dim);
  nc_def_var(id, "omega", NC_DOUBLE, 1, &dim, &var);
  nc_enddef(id);
  const double w[2] = {0.5, 1.0};
  nc_put_var_double(id, var, w);
  nc_close(id);
  try {
    (void)hydro::read_capytaine(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), (path + ": variable wave_direction: missing (expected a Capytaine dataset from capytaine.io.xarray)").c_str());
  }
}

// Hostile input (fuzz/): the header alone decides a variable's dimension lengths, so a
// coordinate defined on another dimension than the table's must be refused, not indexed past.
TEST(CapytaineReader, DimensionLengthsMustMatchTheCoordinates) {
  const auto dir = test::temporary_folder("capytaine_hostile");
  const auto path = (dir / "mismatch.nc").string();
  int id = 0, freq = 0, omega = 0, beta = 0, rad = 0, inf = 0, v = 0;
  ASSERT_EQ(nc_create(path.c_str(), NC_CLOBBER | NC_NETCDF4, &id), NC_NOERR);
  nc_def_dim(id, "freq", 3, &freq);
  nc_def_dim(id, "omega", 1, &omega);
  nc_def_dim(id, "wave_direction", 1, &beta);
  nc_def_dim(id, "radiating_dof", 1, &rad);
  nc_def_dim(id, "influenced_dof", 1, &inf);
  int w = 0, b = 0, r = 0, i = 0;
  nc_def_var(id, "omega", NC_DOUBLE, 1, &freq, &w);  // three frequencies on a dimension of its own
  nc_def_var(id, "wave_direction", NC_DOUBLE, 1, &beta, &b);
  nc_def_var(id, "radiating_dof", NC_STRING, 1, &rad, &r);
  nc_def_var(id, "influenced_dof", NC_STRING, 1, &inf, &i);
  const int dims[3] = {omega, rad, inf};
  nc_def_var(id, "added_mass", NC_DOUBLE, 3, dims, &v);
  nc_enddef(id);
  const double omegas[3] = {0.5, 1.0, 1.5}, directions[1] = {3.14}, a[1] = {1.0};
  const char* heave[1] = {"Heave"};
  nc_put_var_double(id, w, omegas);
  nc_put_var_double(id, b, directions);
  nc_put_var_string(id, r, heave);
  nc_put_var_string(id, i, heave);
  nc_put_var_double(id, v, a);
  nc_close(id);
  EXPECT_EQ(test::input_error_message([&] { (void)hydro::read_capytaine(path); }),
            path + ": variable added_mass: dimension 'omega' has length 1, expected 3 (as its coordinate has)");
}

// Hostile input (fuzz/): numbers asked of a string variable are refused by type; reading them
// through the library leaked the strings it had read.
TEST(CapytaineReader, NumbersFromStringLabelsAreRefusedByType) {
  const auto dir = test::temporary_folder("capytaine_types");
  const auto path = (dir / "labels.nc").string();
  int id = 0, dim = 0, var = 0;
  ASSERT_EQ(nc_create(path.c_str(), NC_CLOBBER | NC_NETCDF4, &id), NC_NOERR);
  nc_def_dim(id, "omega", 1, &dim);
  nc_def_var(id, "omega", NC_STRING, 1, &dim, &var);
  nc_enddef(id);
  const char* label[1] = {"Surge"};
  nc_put_var_string(id, var, label);
  nc_close(id);
  EXPECT_EQ(test::input_error_message([&] { (void)hydro::read_capytaine(path); }),
            path + ": variable omega: expected numbers (a numeric netCDF type)");
}
