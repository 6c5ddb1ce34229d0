// The berth reader on the shipped example (docs/formats/berth.md): units converted (kN to N),
// normals made unit, the lines' pretension from their length; the run's tables.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <gtest/gtest.h>

#include "hydro/io/vessel_reader.hpp"
#include "hydro/vessel_database.hpp"
#include "mooring/io/berth_reader.hpp"
#include "mooring/moored_run.hpp"
#include "core/error.hpp"
#include "core/text_file.hpp"
#include "test_support.hpp"

namespace mooring = workability::mooring;

TEST(Berth, TheShippedDsv80QuayIsReadInSi) {
  const std::string file = (workability::test::source_dir() / "berths/dsv80-quay.toml").string();
  const mooring::Berth b = mooring::read_berth(file);
  EXPECT_EQ(b.name, "dsv80-quay");
  EXPECT_DOUBLE_EQ(b.water_depth_m, 12.0);
  ASSERT_EQ(b.lines.size(), 8u);
  ASSERT_EQ(b.fenders.size(), 3u);
  EXPECT_EQ(b.lines[0].name, "head_1");
  EXPECT_DOUBLE_EQ(b.lines[0].breaking_load_n, 800e3);
  EXPECT_DOUBLE_EQ(b.lines[0].axial_stiffness_n, 1e7);
  EXPECT_DOUBLE_EQ(b.fenders[0].force_n[1], 250e3);
  EXPECT_NEAR(b.fenders[0].normal.norm(), 1.0, 1e-15);
  // Each line is 0.5 % shorter than its distance (to the file's 2 decimals): pretension
  // EA (d / L0 - 1), about 50 kN.
  for (const auto& l : b.lines) {
    const double d = (l.bollard_earth_m - l.fairlead_body_m).norm();
    const double t = mooring::line_tension(l, d);
    EXPECT_NEAR(t, 1e7 * (1.0 / 0.995 - 1.0), 0.01 * 1e7 * (1.0 / 0.995 - 1.0) + 1e7 * 0.005 / l.unstretched_length_m) << l.name;
  }
  EXPECT_NO_THROW(mooring::require_water_under_keel(b, file, 4.4));
  EXPECT_THROW(mooring::require_water_under_keel(b, file, 12.0), workability::InputError);
}

TEST(Berth, ARunGivesOneColumnPerQuantityAndStatisticsThatMatchTheSeries) {
  const auto v = workability::hydro::read_vessel((workability::test::source_dir() / "vessels/dsv-80").string());
  workability::hydro::DatabaseRequest r;
  for (int k = 0; k < 40; ++k) r.omega_rad_s.push_back(0.1 + 0.05 * k);
  r.heading_rad = {std::acos(-1.0)};
  const auto db = workability::hydro::vessel_database(v, r);
  const mooring::Berth b = mooring::read_berth((workability::test::source_dir() / "berths/dsv80-quay.toml").string());
  mooring::MooredSeaState sea;
  sea.hs_m = 1.0;
  sea.tp_s = 8.0;
  sea.heading_rad = std::acos(-1.0);
  sea.duration_s = 600.0;
  const mooring::MooredRun run = mooring::run_moored(db, b, sea);
  ASSERT_EQ(run.columns.size(), 1u + 6u + 8u + 3u);
  EXPECT_EQ(run.columns[7], "head_1_tension_kn");
  EXPECT_EQ(run.columns.back(), "fender_3_force_kn");
  ASSERT_EQ(run.rows.size(), 1201u);  // 600 s at 0.5 s, both ends
  EXPECT_DOUBLE_EQ(run.rows.front()[0], 0.0);
  // The statistics are those of the columns.
  double mx = -1e300, sum = 0.0;
  for (const auto& row : run.rows) {
    mx = std::max(mx, row[7]);
    sum += row[7];
  }
  EXPECT_DOUBLE_EQ(run.statistics[6].max, mx);
  EXPECT_NEAR(run.statistics[6].mean, sum / static_cast<double>(run.rows.size()), 1e-9);
  EXPECT_EQ(run.statistics[6].unit, "kN");
  EXPECT_DOUBLE_EQ(run.statistics[6].breaking_load, 800.0);
  EXPECT_GT(run.statistics[6].max, 0.0);
  const std::string csv = mooring::format_moored_statistics_csv(run);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "quantity,unit,mean,std,significant,characteristic,min,max,peak_to_peak,breaking_load_kn,utilisation");
}

TEST(Berth, ALongWaveSpectrumIsReadAndItsBoundsHeld) {
  const std::string base = (workability::test::source_dir() / "berths/dsv80-quay.toml").string();
  const std::string text = workability::read_text_file(base);
  const auto dir = std::filesystem::temp_directory_path() / "workability_berth_long_waves";
  std::filesystem::create_directories(dir);
  auto write = [&](const std::string& extra) {
    const std::string path = (dir / "b.toml").string();
    std::ofstream(path) << "bound_long_waves = false\n" << text << "\n" << extra;  // top-level keys before the tables
    return path;
  };
  const mooring::Berth b = mooring::read_berth(write(
      "[long_waves]\nfrequency_hz = [0.005, 0.01, 0.02]\ndensity_m2_per_hz = [0.0, 2.0, 0.5]\ndirection_deg = 90\ncomponents = 50\n"));
  EXPECT_FALSE(b.bound_long_waves);
  ASSERT_TRUE(b.long_waves.has_value());
  EXPECT_EQ(b.long_waves->components, 50u);
  EXPECT_NEAR(b.long_waves->heading_rad, std::numbers::pi / 2, 1e-15);
  EXPECT_DOUBLE_EQ(b.long_waves->density_m2_per_hz[1], 2.0);
  // Beyond 0.05 Hz, falling frequencies, a negative density: one line naming the field.
  for (const char* bad : {"frequency_hz = [0.005, 0.06]\ndensity_m2_per_hz = [0.0, 1.0]\n",
                          "frequency_hz = [0.01, 0.005]\ndensity_m2_per_hz = [0.0, 1.0]\n",
                          "frequency_hz = [0.005, 0.01]\ndensity_m2_per_hz = [0.0, -1.0]\n",
                          "frequency_hz = [0.005, 0.01]\ndensity_m2_per_hz = [0.0]\n"}) {
    try {
      (void)mooring::read_berth(write(std::string("[long_waves]\n") + bad + "direction_deg = 90\n"));
      ADD_FAILURE() << "accepted: " << bad;
    } catch (const workability::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("long_waves."), std::string::npos) << e.what();
    }
  }
  std::filesystem::remove_all(dir);
}
