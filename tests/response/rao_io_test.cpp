#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "core/error.hpp"
#include "response/io/rao_csv.hpp"
#include "response/io/wamit_rao.hpp"
#include "response/rao_interpolation.hpp"
#include "test_support.hpp"

using namespace workability;

namespace {
constexpr double deg = std::numbers::pi / 180.0;


response::RaoSet small_set() {
  response::RaoSet r;
  r.omega_rad_s = {0.4, 0.8};
  r.heading_rad = {90 * deg, 180 * deg};
  r.source = "hand-made";
  for (std::size_t k = 0; k < 4; ++k) {
    hydro::ComplexVector6 x;
    for (int d = 0; d < 6; ++d) x(d) = std::polar(0.1 * (d + 1) + 0.01 * static_cast<double>(k), (-170.0 + 50.0 * d + static_cast<double>(k)) * deg);
    r.rao.push_back(x);
  }
  return r;
}
}  // namespace

TEST(RaoCsv, RoundTripKeepsAmplitudeAndPhaseAndUsesDegreesForRotations) {
  const response::RaoSet r = small_set();
  const std::string text = response::format_rao_csv(r);
  EXPECT_NE(text.find("period_s,omega_rad_s,heading_deg,dof,amplitude,phase_deg\n"), std::string::npos);
  // Row for heading 90, omega 0.4, roll: amplitude 0.4 rad/m -> 22.9183118 deg/m, phase -20 deg.
  EXPECT_NE(text.find("15.70796327,0.4,90,roll,22.91831181,-20\n"), std::string::npos) << text;
  const response::RaoSet back = response::parse_rao_csv(text, "mem.csv");
  ASSERT_EQ(back.frequency_count(), 2u);
  ASSERT_EQ(back.heading_count(), 2u);
  for (std::size_t k = 0; k < 4; ++k)
    for (int d = 0; d < 6; ++d) EXPECT_LE(std::abs(back.rao[k](d) - r.rao[k](d)), 1e-9 * std::abs(r.rao[k](d)));
}

TEST(RaoCsv, BadFilesNameFileLineAndColumn) {
  const std::string header = "period_s,omega_rad_s,heading_deg,dof,amplitude,phase_deg\n";
  EXPECT_EQ(test::input_error_message([&] { (void)response::parse_rao_csv(header + "15.70796327,0.4,90,rol,1,0\n", "r.csv"); }),
            "r.csv: line 2, column dof: expected one of surge, sway, heave, roll, pitch, yaw, got 'rol'");
  EXPECT_EQ(test::input_error_message([&] { (void)response::parse_rao_csv(header + "10,0.4,90,roll,1,0\n", "r.csv"); }),
            "r.csv: line 2, column period_s: 10 s is not 2 pi / omega_rad_s = 15.707963267948966 s");
  EXPECT_EQ(test::input_error_message([&] { (void)response::parse_rao_csv(header + "15.70796327,0.4,90,roll,1,0\n", "r.csv"); }),
            "r.csv: incomplete grid: no row for omega 0.4 rad/s, heading 90 deg, dof surge");
  EXPECT_EQ(test::input_error_message([&] { (void)response::parse_rao_csv(header + "15.70796327,0.4,90,roll,-1,0\n", "r.csv"); }),
            "r.csv: line 2, column amplitude: expected >= 0, got -1");
  EXPECT_EQ(test::input_error_message([&] { (void)response::parse_rao_csv(header + "15.70796327,0.4,90,roll,x,0\n", "r.csv"); }),
            "r.csv: line 2, column amplitude: expected a finite number, got 'x'");
}

TEST(RaoInterpolation, LinearAndRefusesToExtrapolate) {
  const response::RaoSet r = small_set();
  const response::RaoSet m = response::interpolate(r, {0.6}, {135 * deg});
  const auto expected = 0.25 * (r.at(0, 0) + r.at(0, 1) + r.at(1, 0) + r.at(1, 1));
  EXPECT_LE((m.at(0, 0) - expected).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(test::input_error_message([&] { (void)response::interpolate(r, {1.0}, {}); }),
            "hand-made: omega = 1 rad/s: outside the available range 0.4 .. 0.8 rad/s; refusing to extrapolate");
}

TEST(WamitRaoReader, TankerLongWaveLimitsProveScalingAndPhaseConvention) {
  WORKABILITY_REQUIRE_SHARED("hydro/wamit-tanker/tanker.4");
  const response::RaoSet r = response::read_wamit_raos((test::shared_data() / "hydro/wamit-tanker/tanker.4").string());
  ASSERT_EQ(r.frequency_count(), 58u);
  ASSERT_EQ(r.heading_count(), 19u);
  const double w = r.omega_rad_s.front();  // T = 163.88 s, the longest period
  EXPECT_NEAR(2 * std::numbers::pi / w, 163.88, 1e-9);
  const double k = w * w / 9.80665;  // deep-water wave number = wave slope per unit amplitude
  for (std::size_t b = 0; b < r.heading_count(); ++b) {
    // Heave follows the surface: amplitude 1 m/m, in phase with the crest at the origin.
    EXPECT_NEAR(std::abs(r.at(0, b)(2)), 1.0, 0.01) << b;
    EXPECT_NEAR(std::arg(r.at(0, b)(2)), 0.0, 1.0 * deg) << b;
  }
  // Head seas (beta = 180 deg): eta = cos(wt + kx), the bow-down pitch that follows the slope is
  // theta = -i k (amplitude k rad/m, phase -90 deg) in e^{+iwt}.
  const auto pitch = r.at(0, 18)(4);
  EXPECT_NEAR(std::abs(pitch), k, 0.01 * k);
  EXPECT_NEAR(std::arg(pitch), -90.0 * deg, 1.0 * deg);
  // Following seas: theta = +i k.
  EXPECT_NEAR(std::abs(r.at(0, 0)(4)), k, 0.01 * k);
  EXPECT_NEAR(std::arg(r.at(0, 0)(4)), 90.0 * deg, 1.0 * deg);
  // Beam seas from starboard (beta = 90 deg): roll follows the slope of eta = cos(wt - ky):
  // deck angle about +x = d eta / dy = ... = -i k, phase -90 deg (long-wave limit, well below roll resonance).
  EXPECT_NEAR(std::abs(r.at(0, 9)(3)), k, 0.02 * k);
  EXPECT_NEAR(std::arg(r.at(0, 9)(3)), -90.0 * deg, 2.0 * deg);
}

TEST(WamitRaoReader, RotationsAreDividedByUlen) {
  const auto dir = test::temporary_folder("wamit4_ulen");
  const auto path = test::write_file(dir / "s.4",
                                     "  0.100000E+02  0.180000E+03     3  1.000000E+00  0.000000E+00  1.000000E+00  0.000000E+00\n"
                                     "  0.100000E+02  0.180000E+03     5  4.000000E-01 -9.000000E+01  0.000000E+00 -4.000000E-01\n")
                        .string();
  const response::RaoSet r = response::read_wamit_raos(path, {.ulen_m = 10.0});
  EXPECT_DOUBLE_EQ(std::abs(r.at(0, 0)(2)), 1.0);
  EXPECT_DOUBLE_EQ(r.at(0, 0)(4).imag(), -0.04);  // xi = xibar A / ULEN
  EXPECT_NEAR(r.omega_rad_s[0], 2 * std::numbers::pi / 10.0, 1e-12);
}

// Hostile input (fuzz/): rows of scattered frequencies and headings are refused as an
// incomplete grid without allocating the grid of their product first.
TEST(RaoCsv, ScatteredRowsAreAnIncompleteGridWithoutTheGrid) {
  std::string text = "period_s,omega_rad_s,heading_deg,dof,amplitude,phase_deg\n";
  for (int k = 1; k <= 3000; ++k) {
    const double omega = 0.001 * k;
    text += fmt::format("{:.17g},{:.17g},{:.17g},heave,1,0\n", 2.0 * std::numbers::pi / omega, omega, 0.1 * k);
  }
  EXPECT_EQ(test::input_error_message([&] { (void)response::parse_rao_csv(text, "r.csv"); }),
            "r.csv: incomplete grid: no row for omega 0.001 rad/s, heading 0.1 deg, dof surge");
  // The first repeat in file order is named, as before.
  const std::string header = "period_s,omega_rad_s,heading_deg,dof,amplitude,phase_deg\n";
  const std::string row = "15.70796327,0.4,90,roll,1,0\n", other = "15.70796327,0.4,90,heave,1,0\n";
  EXPECT_EQ(test::input_error_message([&] { (void)response::parse_rao_csv(header + row + other + other + row, "r.csv"); }),
            "r.csv: line 4: this (omega, heading, dof) appears a second time");
}
