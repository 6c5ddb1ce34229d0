// A full difference-frequency QTF (docs/mooring.md, "A full QTF"; docs/formats/qtf.md): the
// reader fills the conjugate half and refuses an incomplete or inconsistent grid; a QTF built
// as Newman's approximation of the tanker's .9 reproduces the Newman path's slow surge (two
// independent sums: the double sum over pairs against |Z+|^2 - |Z-|^2).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "hydro/io/wamit.hpp"
#include "mooring/cummins.hpp"
#include "mooring/io/qtf_reader.hpp"
#include "mooring/qtf.hpp"
#include "mooring_test_support.hpp"
#include "test_support.hpp"

namespace mooring = workability::mooring;
namespace hydro = workability::hydro;
namespace waves = workability::waves;
using workability::mooring::test::record_variance;
constexpr double pi = std::numbers::pi;

namespace {
std::string write(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "workability_qtf";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}
}  // namespace

TEST(Qtf, TheReaderFillsTheConjugateHalfAndHoldsTheGrid) {
  const std::string head = "# test QTF, N/m^2\nheading_deg,omega_1_rad_s,omega_2_rad_s,dof,re,im\n";
  const std::string rows = "180,0.5,0.5,surge,-100,0\n180,0.6,0.5,surge,-110,20\n180,0.6,0.6,surge,-120,0\n";
  const mooring::Qtf q = mooring::read_qtf(write("ok.csv", head + rows));
  ASSERT_EQ(q.omega_rad_s.size(), 2u);
  EXPECT_DOUBLE_EQ(q.heading_rad[0], pi);
  EXPECT_EQ(q.at(0, 0, 0.6, 0.5), std::complex<double>(-110, 20));
  EXPECT_EQ(q.at(0, 0, 0.5, 0.6), std::complex<double>(-110, -20));  // Q(w2, w1) = conj Q(w1, w2)
  EXPECT_EQ(q.at(0, 1, 0.6, 0.5), std::complex<double>(0, 0));       // a DOF not given
  EXPECT_NEAR(q.at(0, 0, 0.55, 0.55).real(), 0.25 * (-100 - 110 - 110 - 120), 1e-9);  // bilinear
  auto message = [&](const std::string& body) {
    try {
      (void)mooring::read_qtf(write("bad.csv", head + body));
    } catch (const workability::InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("180,0.5,0.5,surge,-100,0\n180,0.6,0.6,surge,-120,0\n").find("the pair (0.6, 0.5) rad/s is missing"),
            std::string::npos);
  EXPECT_NE(message(rows + "180,0.5,0.6,surge,-110,5\n").find("is not the conjugate"), std::string::npos);
  EXPECT_NE(message("180,0.5,0.5,surge,-100,3\n180,0.6,0.5,surge,-110,20\n180,0.6,0.6,surge,-120,0\n").find("must be real"),
            std::string::npos);
  EXPECT_NE(message("180,0.5,0.5,surf,-100,0\n").find("unknown DOF 'surf'"), std::string::npos);
}

TEST(Qtf, NewmansQtfReproducesTheNewmanPath) {
  WORKABILITY_REQUIRE_SHARED("hydro/wamit-tanker/tanker.9");
  const auto db = hydro::read_wamit((workability::test::shared_data() / "hydro/wamit-tanker/tanker").string());
  std::size_t head = 0;
  for (std::size_t i = 0; i < db.heading_count(); ++i)
    if (std::abs(db.heading_rad[i] - pi) < 1e-6) head = i;
  // The QTF of Newman's approximation on the database's frequencies in the sea's band, in surge:
  // Q_ij = s sqrt(|D_i D_j|) where D_i and D_j share the sign s, 0 where they do not.
  std::string text = "# Newman's approximation of tanker.9, head seas, surge [N/m^2]\nheading_deg,omega_1_rad_s,omega_2_rad_s,dof,re,im\n";
  std::vector<std::size_t> band;
  for (std::size_t k = 0; k < db.omega_rad_s.size(); ++k)
    if (db.omega_rad_s[k] > 0.2 && db.omega_rad_s[k] < 1.7) band.push_back(k);
  const std::size_t nb = db.heading_count();
  for (std::size_t a : band)
    for (std::size_t b : band) {
      if (db.omega_rad_s[b] > db.omega_rad_s[a]) continue;
      const double da = db.mean_drift[a * nb + head](0), dbb = db.mean_drift[b * nb + head](0);
      const double q = (da >= 0) == (dbb >= 0) ? (da >= 0 ? 1.0 : -1.0) * std::sqrt(std::abs(da * dbb)) : 0.0;
      text += fmt::format("180,{:.10g},{:.10g},surge,{:.10g},0\n", db.omega_rad_s[a], db.omega_rad_s[b], q);
    }
  const mooring::Qtf qtf = mooring::read_qtf(write("newman.csv", text));

  mooring::CumminsModel m = mooring::cummins_model(db);
  m.lines = mooring::test::four_taut_lines(1e7);
  const double k = mooring::mooring_stiffness(m.lines, {})(0, 0);
  m.damping(0, 0) += 0.2 * std::sqrt(k * (db.mass(0, 0) + (*db.added_mass_zero)(0, 0)));
  const auto newman = mooring::wave_components(db, head, mooring::test::pierson_moskowitz(3.0, 9.0), 0.25, 1.6, 300, 11u);
  mooring::WaveComponents with_qtf = newman;
  with_qtf.drift_per_amplitude_squared.clear();
  with_qtf.long_waves = mooring::qtf_slow_components(qtf, 0, newman.omega_rad_s, newman.amplitude_m, newman.phase_rad,
                                                     mooring::BoundWaveOptions{}.omega_max_rad_s);
  mooring::CumminsOptions o;
  o.duration_s = 3.0 * 3600.0 + 600.0;
  o.ramp_s = 300.0;
  const auto a = mooring::simulate_cummins(m, newman, o);
  const auto b = mooring::simulate_cummins(m, with_qtf, o);
  auto mean_surge = [](const mooring::CumminsResult& r) {
    double s = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < r.time_s.size(); ++i)
      if (r.time_s[i] >= 600.0) {
        s += r.displacement[i](0);
        ++n;
      }
    return s / n;
  };
  const double ma = mean_surge(a), mb = mean_surge(b);
  const double sa = std::sqrt(record_variance(a, 600.0)(0)), sb = std::sqrt(record_variance(b, 600.0)(0));
  std::printf("tanker on four lines, head seas Hs 3 m Tp 9 s: mean surge %.5f m (Newman) / %.5f m (QTF); surge std %.5f / %.5f m\n",
              ma, mb, sa, sb);
  EXPECT_NEAR(mb / ma, 1.0, 0.01);
  EXPECT_NEAR(sb / sa, 1.0, 0.02);
}
