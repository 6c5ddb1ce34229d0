// The moonpool value type, its closed forms, the frequency-domain column and the reader.
#include <gtest/gtest.h>

#include "moonpool_fixtures.hpp"

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "core/toml_file.hpp"
#include "response/moonpool/moonpool.hpp"
#include "response/moonpool/moonpool_io.hpp"
#include "response/moonpool/water_column.hpp"

using namespace workability;
using namespace workability::response::moonpool;

namespace {
constexpr double rho = 1025.0;
constexpr double g = 9.80665;

using workability::test::marin_moonpool;
}  // namespace

TEST(Moonpool, MarinMoonpoolWithDefaultsIsValid) { EXPECT_TRUE(validate(marin_moonpool()).empty()); }

TEST(Moonpool, ValidateNamesFieldValueAndRule) {
  auto m = marin_moonpool();
  m.diameter_m = -1.0;
  m.kappa = 0.9;
  const auto problems = validate(m);
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_EQ(problems[0], "diameter_m = -1 violates diameter_m > 0 (circular)");
  EXPECT_EQ(problems[1],
            "kappa = 0.9 violates 0.3 <= kappa <= 0.7 (piston-mode added-mass factor, about 0.41-0.48)");
  auto undamped = marin_moonpool();
  undamped.quadratic_loss_coefficient = 0.0;
  ASSERT_EQ(validate(undamped).size(), 1u);
}

TEST(Moonpool, ShapeParsesAndPrints) {
  for (auto s : {MoonpoolShape::circular, MoonpoolShape::rectangular})
    EXPECT_EQ(parse_moonpool_shape(to_string(s)), s);
  EXPECT_FALSE(parse_moonpool_shape("square").has_value());
}

TEST(Moonpool, PistonPeriodEqualsClosedForm) {
  // T0 = 2 pi sqrt((T + kappa sqrt(A)) / g), written out independently of the code.
  const auto m = marin_moonpool();
  const double area = std::numbers::pi * 9.0;
  const double expected = 2.0 * std::numbers::pi * std::sqrt((4.4 + 0.46 * std::sqrt(area)) / g);
  EXPECT_NEAR(piston_natural_period_s(m, rho, g), expected, 1e-12);
  EXPECT_NEAR(expected, 5.25, 0.01);  // the 80 m DSV's moonpool, for the report
  auto rect = m;
  rect.shape = MoonpoolShape::rectangular;
  rect.length_m = 8.0;
  rect.breadth_m = 4.5;
  EXPECT_NEAR(opening_area_m2(rect), 36.0, 1e-12);
  EXPECT_NEAR(piston_natural_period_s(rect, rho, g), 2.0 * std::numbers::pi * std::sqrt((4.4 + 0.46 * 6.0) / g), 1e-12);
  // A given added mass replaces the kappa formula.
  auto given = m;
  given.added_mass_kg = rho * area * 2.0;
  EXPECT_NEAR(piston_natural_period_s(given, rho, g), 2.0 * std::numbers::pi * std::sqrt(6.4 / g), 1e-12);
}

TEST(Moonpool, StationMapsToBodyX) {
  const auto m = marin_moonpool();
  const auto p = moonpool_position_m(m, 80.0);  // origin midship (vessel.md): (8 - 10) / 20 * 80
  EXPECT_NEAR(p.x(), -8.0, 1e-12);
  EXPECT_NEAR(p.y(), 0.0, 1e-12);
}

TEST(WaterColumn, KeelPressureHasSmithFactorAndWavePhase) {
  const auto m = marin_moonpool();
  const auto column = make_water_column(m, rho, g);
  const double w = 1.0;
  const double k = w * w / g;
  const Eigen::Vector2d at(10.0, 0.0);
  // Head seas (beta = 180 deg) reach x = +10 m before the origin: phase +k x.
  const auto f = keel_pressure_force(m, column, at, w, std::numbers::pi);
  const double kr = k * 3.0;
  const double disc = 2.0 * std::cyl_bessel_j(1.0, kr) / kr;
  EXPECT_NEAR(std::abs(f), rho * g * column.area_m2 * std::exp(-k * 4.4) * disc, 1e-6 * std::abs(f));
  EXPECT_NEAR(std::arg(f), k * 10.0, 1e-12);
  // Beam seas from starboard (beta = 90 deg) do not see x.
  EXPECT_NEAR(std::arg(keel_pressure_force(m, column, at, w, std::numbers::pi / 2)), 0.0, 1e-12);
}

TEST(WaterColumn, VerticalMotionFromHeaveRollPitch) {
  hydro::ComplexVector6 x = hydro::ComplexVector6::Zero();
  x(2) = 1.0;
  x(3) = 0.1;   // roll, + starboard down: a point at +y (port) rises
  x(4) = 0.01;  // pitch, + bow down
  const auto z = vertical_motion_at(x, Eigen::Vector3d(20.0, 2.0, 0.0), Eigen::Vector3d(0.0, 0.0, 0.0));
  EXPECT_NEAR(z.real(), 1.0 + 0.2 - 0.2, 1e-12);
}

TEST(WaterColumn, LongWavesGiveNoRelativeMotion) {
  // The ship follows a long wave (z = zeta) and the keel pressure is hydrostatic: h -> 0.
  const auto column = make_water_column(marin_moonpool(), rho, g);
  RegularWave wave{1e-3, 1.0, {column.stiffness_n_m(), 0.0}, {1.0, 0.0}};
  EXPECT_LT(std::abs(equivalent_linear_relative_motion(column, wave).relative_motion_m_per_m), 1e-6);
}

TEST(WaterColumn, EquivalentDampingSolvesItsFixedPoint) {
  const auto column = make_water_column(marin_moonpool(), rho, g);
  const double w = column.natural_frequency_rad_s();
  RegularWave wave{w, 2.0, {column.stiffness_n_m() * 0.6, 0.0}, {0.0, 0.0}};
  const auto r = equivalent_linear_relative_motion(column, wave);
  ASSERT_TRUE(r.converged);
  const double ha = wave.amplitude_m * std::abs(r.relative_motion_m_per_m);
  EXPECT_NEAR(r.equivalent_damping, 8.0 / (3.0 * std::numbers::pi) * w * ha * column.quadratic_damping, 1e-9 * r.equivalent_damping);
  // At resonance with quadratic damping only: F = b_eq w h_a, i.e. h_a^2 = F / ((8/(3 pi)) w^2 b2).
  const double closed = std::sqrt(wave.amplitude_m * 0.6 * column.stiffness_n_m() /
                                  (8.0 / (3.0 * std::numbers::pi) * w * w * column.quadratic_damping));
  EXPECT_NEAR(ha, closed, 1e-9 * closed);
}

TEST(MoonpoolReader, ReadsTheTable) {
  const auto t = TomlTable::parse(
      "[moonpool]\nshape = \"circular\"\ndiameter_m = 6.0\nstation = 8\nkeel_draught_m = 4.4\n", "vessel.toml");
  const auto m = read_moonpool(t);
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->diameter_m, 6.0);
  EXPECT_EQ(m->station, 8.0);
  EXPECT_EQ(m->quadratic_loss_coefficient, 0.75);
  EXPECT_FALSE(read_moonpool(TomlTable::parse("a = 1\n", "v.toml")).has_value());
  // keel_draught_m falls back on the vessel's draught.
  const auto t2 = TomlTable::parse("[moonpool]\nshape = \"circular\"\ndiameter_m = 6.0\nstation = 8\n", "v.toml");
  EXPECT_EQ(read_moonpool(t2, 6.0)->keel_draught_m, 6.0);
}

TEST(MoonpoolReader, BadDataGivesOneLineNamingFileAndField) {
  auto message = [](const std::string& text) {
    try {
      (void)read_moonpool(TomlTable::parse(text, "vessels/x/vessel.toml"));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("[moonpool]\nshape = \"circular\"\ndiameter_m = -6.0\nstation = 8\nkeel_draught_m = 4.4\n"),
            "vessels/x/vessel.toml: field moonpool.diameter_m: diameter_m = -6 violates diameter_m > 0 "
            "(circular)");
  EXPECT_EQ(message("[moonpool]\nshape = \"round\"\ndiameter_m = 6.0\nstation = 8\nkeel_draught_m = 4.4\n"),
            "vessels/x/vessel.toml: field moonpool.shape: unknown shape 'round' (expected one of: circular, "
            "rectangular)");
  EXPECT_EQ(message("[moonpool]\nshape = \"circular\"\ndiameter_m = 6.0\nstation = 28\nkeel_draught_m = 4.4\n"),
            "vessels/x/vessel.toml: field moonpool.station: station = 28 violates 0 <= station <= 20 (0 = "
            "AP, 20 = FP)");
  EXPECT_EQ(message("[moonpool]\nshape = \"circular\"\ndiameter_m = 6.0\nstation = 8\n"),
            "vessels/x/vessel.toml: field moonpool.keel_draught_m: missing (a number is required)");
  const auto unknown = message("[moonpool]\nshape = \"circular\"\ndiameter_m = 6.0\nstation = 8\nkeel_draught_m = 4.4\ndiameter = 3\n");
  EXPECT_EQ(unknown.rfind("vessels/x/vessel.toml: field moonpool.diameter: unknown key", 0), 0u) << unknown;
  EXPECT_EQ(unknown.find('\n'), std::string::npos);
}
