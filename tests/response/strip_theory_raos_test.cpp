// Strip theory through the equations of motion (response::solve_raos): the box barge against
// the Capytaine reference (../shared/data/hydro/capytaine-box-barge/box.nc) solved with the
// same mass and hydrostatics, long-wave limits of every shipped vessel, and the natural roll
// periods of the MARIN DSVs (method.md section 5, Table 1).
// docs/validation/strip_theory_box_barge.csv is checked against the code
// (WORKABILITY_UPDATE_VALIDATION=1 rewrites it).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <gtest/gtest.h>

#include "core/csv.hpp"
#include "hydro/io/capytaine.hpp"
#include "hydro/io/vessel_reader.hpp"
#include "hydro/strip/strip_theory.hpp"
#include "response/equations_of_motion.hpp"
#include "hydro_db_checks.hpp"
#include "test_support.hpp"

namespace {

using namespace workability;
using namespace workability::hydro;
constexpr double pi = std::numbers::pi;

using test::heading_index;
using test::roll_natural_frequency;
using test::vessel_dir;

StripTheoryOptions box_options() {
  StripTheoryOptions o;
  for (int k = 0; k <= 26; ++k) o.omega_rad_s.push_back(0.2 + 0.05 * k);  // the reference grid
  o.heading_rad = {0.0, 0.25 * pi, 0.5 * pi, 0.75 * pi, pi};
  o.g_m_s2 = 9.81;  // as in the Capytaine run
  return o;
}

TEST(StripTheoryRaos, BoxBargeAgreesWithTheCapytaineDatabase) {
  WORKABILITY_REQUIRE_SHARED("hydro/capytaine-box-barge/box.nc");
  const VesselModel v = read_vessel(vessel_dir("box-barge-100x20x5"));
  const HydroDB strip = strip_theory_database(v, box_options());
  HydroDB ref = read_capytaine((test::shared_data() / "hydro/capytaine-box-barge/box.nc").string());
  ASSERT_EQ(ref.omega_rad_s.size(), strip.omega_rad_s.size());
  // The same mass and hydrostatics for both (the brief: only the hydrodynamics differ).
  ref.mass = strip.mass;
  ref.hydrostatic_stiffness = strip.hydrostatic_stiffness;
  ref.external_damping.setZero();
  ref.external_stiffness.setZero();
  const auto rs = response::solve_raos(strip);
  const auto rr = response::solve_raos(ref);
  const std::size_t head = heading_index(ref, pi), beam = heading_index(ref, 0.5 * pi);

  csv::Writer out({"omega_rad_s", "A33_strip_kg", "A33_ref_kg", "B33_strip_kg_s", "B33_ref_kg_s", "A55_strip_kg_m2",
                   "A55_ref_kg_m2", "B55_strip_kg_m2_s", "B55_ref_kg_m2_s", "A44_strip_kg_m2", "A44_ref_kg_m2",
                   "heave_head_strip_m_m", "heave_head_ref_m_m", "heave_beam_strip_m_m", "heave_beam_ref_m_m",
                   "pitch_head_strip_deg_m", "pitch_head_ref_deg_m", "roll_beam_strip_deg_m", "roll_beam_ref_deg_m"});
  // Two measures over 0.3-1.2 rad/s: the relative difference |s/r - 1| (meaningless near the
  // cancellation frequencies of head seas, where the reference is near zero), and the
  // difference as a fraction of the reference's peak over the band.
  double rel_heave_head = 0.0, rel_heave_beam = 0.0, rel_pitch = 0.0;
  double pk_heave_head = 0.0, pk_heave_beam = 0.0, pk_pitch = 0.0;
  double peak_hh = 0.0, peak_hb = 0.0, peak_p = 0.0;
  for (std::size_t iw = 0; iw < ref.omega_rad_s.size(); ++iw) {
    if (ref.omega_rad_s[iw] < 0.3 - 1e-9 || ref.omega_rad_s[iw] > 1.2 + 1e-9) continue;
    peak_hh = std::max(peak_hh, std::abs(rr.at(iw, head)(2)));
    peak_hb = std::max(peak_hb, std::abs(rr.at(iw, beam)(2)));
    peak_p = std::max(peak_p, std::abs(rr.at(iw, head)(4)));
  }
  for (std::size_t iw = 0; iw < ref.omega_rad_s.size(); ++iw) {
    const double w = ref.omega_rad_s[iw];
    const auto& as = strip.added_mass[iw];
    const auto& ar = ref.added_mass[iw];
    const auto& bs = strip.radiation_damping[iw];
    const auto& br = ref.radiation_damping[iw];
    const double hs_h = std::abs(rs.at(iw, head)(2)), hr_h = std::abs(rr.at(iw, head)(2));
    const double hs_b = std::abs(rs.at(iw, beam)(2)), hr_b = std::abs(rr.at(iw, beam)(2));
    const double ps = std::abs(rs.at(iw, head)(4)), pr = std::abs(rr.at(iw, head)(4));
    const double deg = 180.0 / pi;
    out.cell(w).cell(as(2, 2)).cell(ar(2, 2)).cell(bs(2, 2)).cell(br(2, 2)).cell(as(4, 4)).cell(ar(4, 4));
    out.cell(bs(4, 4)).cell(br(4, 4)).cell(as(3, 3)).cell(ar(3, 3)).cell(hs_h).cell(hr_h).cell(hs_b).cell(hr_b);
    out.cell(ps * deg).cell(pr * deg).cell(std::abs(rs.at(iw, beam)(3)) * deg).cell(std::abs(rr.at(iw, beam)(3)) * deg);
    out.end_row();
    if (w < 0.3 - 1e-9 || w > 1.2 + 1e-9) continue;
    std::printf("w %.2f heave head %.4f/%.4f beam %.4f/%.4f pitch %.5f/%.5f\n", w, hs_h, hr_h, hs_b, hr_b, ps, pr);
    rel_heave_head = std::max(rel_heave_head, std::abs(hs_h / hr_h - 1.0));
    rel_heave_beam = std::max(rel_heave_beam, std::abs(hs_b / hr_b - 1.0));
    rel_pitch = std::max(rel_pitch, std::abs(ps / pr - 1.0));
    pk_heave_head = std::max(pk_heave_head, std::abs(hs_h - hr_h) / peak_hh);
    pk_heave_beam = std::max(pk_heave_beam, std::abs(hs_b - hr_b) / peak_hb);
    pk_pitch = std::max(pk_pitch, std::abs(ps - pr) / peak_p);
  }
  std::printf("0.3-1.2 rad/s, worst |s/r - 1|: heave head %.3f, heave beam %.3f, pitch head %.3f; "
              "worst |s - r| / peak: %.3f, %.3f, %.3f\n",
              rel_heave_head, rel_heave_beam, rel_pitch, pk_heave_head, pk_heave_beam, pk_pitch);
  test::check_or_update_validation_table("strip_theory_box_barge.csv", out.text());
  // The validation band: within 10 %. Met for heave in beam seas pointwise (measured 0.090), for heave
  // in head seas as a fraction of the peak (0.081); pitch in head seas is outside it (measured bound below; see
  // docs/validation/strip_theory_box_barge.md).
  EXPECT_LT(rel_heave_beam, 0.10);
  EXPECT_LT(pk_heave_head, 0.10);
  EXPECT_LT(pk_heave_beam, 0.10);
  EXPECT_LT(pk_pitch, 0.30);  // measured 0.260

  const double wn_strip = roll_natural_frequency(strip), wn_ref = roll_natural_frequency(ref);
  std::printf("roll natural period: strip %.3f s, Capytaine %.3f s\n", 2 * pi / wn_strip, 2 * pi / wn_ref);
  EXPECT_NEAR(wn_ref / wn_strip, 1.0, 0.05);
}

TEST(StripTheoryRaos, LongWavesGiveTheWaveMotionForEveryShippedVessel) {
  // kL -> 0: the hull follows the surface: heave -> 1, pitch (head seas) and roll (beam
  // seas) -> the wave slope k (Newman 1977, section 6.20).
  for (const char* name : {"dsv-80", "dsv-110", "box-barge-100x20x5", "dsv-80-tank"}) {
    const VesselModel v = read_vessel(vessel_dir(name));
    StripTheoryOptions o;
    o.omega_rad_s = {0.03, 0.05};
    o.heading_rad = {0.5 * pi, pi};
    const HydroDB db = strip_theory_database(v, o);
    const auto r = response::solve_raos(db);
    for (std::size_t iw = 0; iw < 2; ++iw) {
      const double k = db.omega_rad_s[iw] * db.omega_rad_s[iw] / db.g_m_s2;
      EXPECT_NEAR(std::abs(r.at(iw, 1)(2)), 1.0, 0.02) << name << " heave head, w " << db.omega_rad_s[iw];
      EXPECT_NEAR(std::abs(r.at(iw, 0)(2)), 1.0, 0.02) << name << " heave beam";
      EXPECT_NEAR(std::abs(r.at(iw, 1)(4)) / k, 1.0, 0.03) << name << " pitch head";
      EXPECT_NEAR(std::abs(r.at(iw, 0)(3)) / k, 1.0, 0.03) << name << " roll beam";
      if (iw == 1)
        std::printf("%s at %.2f rad/s: heave %.4f (head) %.4f (beam), pitch/k %.4f, roll/k %.4f\n", name,
                    db.omega_rad_s[iw], std::abs(r.at(iw, 1)(2)), std::abs(r.at(iw, 0)(2)),
                    std::abs(r.at(iw, 1)(4)) / k, std::abs(r.at(iw, 0)(3)) / k);
    }
  }
}

}  // namespace
