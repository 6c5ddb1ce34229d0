// The 3-D panel method (hydro/panel/panel_method.hpp) through the equations of motion: the
// box barge against the Capytaine database, both solved with the same mass and hydrostatics
// (the RAO and coefficient bands of docs/validation/panel_method_box_barge.md, written to docs/validation/panel_method_box_barge.csv,
// with strip theory beside it), and the long-wave limits.
#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "core/csv.hpp"
#include "hydro/io/capytaine.hpp"
#include "hydro/io/vessel_reader.hpp"
#include "hydro/panel/panel_method.hpp"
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

TEST(PanelMethodRaos, BoxBargeAgreesWithTheCapytaineDatabase) {
  WORKABILITY_REQUIRE_SHARED("hydro/capytaine-box-barge/box.nc");
  HydroDB ref = read_capytaine((test::shared_data() / "hydro/capytaine-box-barge/box.nc").string());
  const VesselModel v = read_vessel(vessel_dir("box-barge-100x20x5"));
  // The reference grid below the first irregular frequency (1.537 rad/s; refused above 0.95 x).
  PanelMethodOptions o;
  for (const double w : ref.omega_rad_s)
    if (w < 1.46) o.omega_rad_s.push_back(w);
  o.heading_rad = ref.heading_rad;
  o.g_m_s2 = 9.81;
  o.panel_size_m = 2.0;
  const HydroDB panel = panel_method_database(v, o);
  StripTheoryOptions so;
  so.omega_rad_s = o.omega_rad_s;
  so.heading_rad = o.heading_rad;
  so.g_m_s2 = 9.81;
  const HydroDB strip = strip_theory_database(v, so);
  // The same mass and hydrostatics for all three (only the hydrodynamics differ).
  ref.mass = panel.mass;
  ref.hydrostatic_stiffness = panel.hydrostatic_stiffness;
  ref.external_damping.setZero();
  ref.external_stiffness.setZero();
  const auto rp = response::solve_raos(panel), rr = response::solve_raos(ref), rs = response::solve_raos(strip);
  const std::size_t head = heading_index(ref, pi), beam = heading_index(ref, 0.5 * pi);

  csv::Writer out({"omega_rad_s", "A33_panel_kg", "A33_strip_kg", "A33_ref_kg", "B33_panel_kg_s", "B33_strip_kg_s",
                   "B33_ref_kg_s", "A55_panel_kg_m2", "A55_strip_kg_m2", "A55_ref_kg_m2", "B55_panel_kg_m2_s",
                   "B55_strip_kg_m2_s", "B55_ref_kg_m2_s", "A44_panel_kg_m2", "A44_ref_kg_m2", "heave_head_panel_m_m",
                   "heave_head_strip_m_m", "heave_head_ref_m_m", "heave_beam_panel_m_m", "heave_beam_strip_m_m",
                   "heave_beam_ref_m_m", "pitch_head_panel_deg_m", "pitch_head_strip_deg_m", "pitch_head_ref_deg_m"});
  const double deg = 180.0 / pi;
  double peak_hh = 0.0, peak_hb = 0.0, peak_p = 0.0;
  for (std::size_t iw = 0; iw < panel.omega_rad_s.size(); ++iw) {
    if (panel.omega_rad_s[iw] < 0.3 - 1e-9 || panel.omega_rad_s[iw] > 1.2 + 1e-9) continue;
    peak_hh = std::max(peak_hh, std::abs(rr.at(iw, head)(2)));
    peak_hb = std::max(peak_hb, std::abs(rr.at(iw, beam)(2)));
    peak_p = std::max(peak_p, std::abs(rr.at(iw, head)(4)));
  }
  double coef[4] = {0, 0, 0, 0};  // worst |panel / ref - 1| of A33, B33, A55, B55 over 0.3-1.2
  double rel[3] = {0, 0, 0}, of_peak[3] = {0, 0, 0};  // heave head, heave beam, pitch head
  for (std::size_t iw = 0; iw < panel.omega_rad_s.size(); ++iw) {
    const double w = panel.omega_rad_s[iw];
    const auto &ap = panel.added_mass[iw], &as = strip.added_mass[iw], &ar = ref.added_mass[iw];
    const auto &bp = panel.radiation_damping[iw], &bs = strip.radiation_damping[iw], &br = ref.radiation_damping[iw];
    const double hh[3] = {std::abs(rp.at(iw, head)(2)), std::abs(rs.at(iw, head)(2)), std::abs(rr.at(iw, head)(2))};
    const double hb[3] = {std::abs(rp.at(iw, beam)(2)), std::abs(rs.at(iw, beam)(2)), std::abs(rr.at(iw, beam)(2))};
    const double pp[3] = {std::abs(rp.at(iw, head)(4)), std::abs(rs.at(iw, head)(4)), std::abs(rr.at(iw, head)(4))};
    out.cell(w).cell(ap(2, 2)).cell(as(2, 2)).cell(ar(2, 2)).cell(bp(2, 2)).cell(bs(2, 2)).cell(br(2, 2));
    out.cell(ap(4, 4)).cell(as(4, 4)).cell(ar(4, 4)).cell(bp(4, 4)).cell(bs(4, 4)).cell(br(4, 4)).cell(ap(3, 3)).cell(ar(3, 3));
    for (const double* x : {hh, hb}) out.cell(x[0]).cell(x[1]).cell(x[2]);
    out.cell(pp[0] * deg).cell(pp[1] * deg).cell(pp[2] * deg);
    out.end_row();
    if (w < 0.3 - 1e-9 || w > 1.2 + 1e-9) continue;
    const double c[4] = {ap(2, 2) / ar(2, 2), bp(2, 2) / br(2, 2), ap(4, 4) / ar(4, 4), bp(4, 4) / br(4, 4)};
    for (int k = 0; k < 4; ++k) coef[k] = std::max(coef[k], std::abs(c[k] - 1.0));
    const double* r[3] = {hh, hb, pp};
    const double peaks[3] = {peak_hh, peak_hb, peak_p};
    for (int k = 0; k < 3; ++k) {
      rel[k] = std::max(rel[k], std::abs(r[k][0] / r[k][2] - 1.0));
      of_peak[k] = std::max(of_peak[k], std::abs(r[k][0] - r[k][2]) / peaks[k]);
    }
  }
  test::check_or_update_validation_table("panel_method_box_barge.csv", out.text());
  std::printf("panel method vs Capytaine, 0.3-1.2 rad/s: A33 %.4f B33 %.4f A55 %.4f B55 %.4f\n", coef[0], coef[1], coef[2],
              coef[3]);
  std::printf("RAOs, worst |panel / ref - 1|: heave head %.4f, heave beam %.4f, pitch head %.4f; "
              "worst |panel - ref| / peak: %.4f, %.4f, %.4f\n",
              rel[0], rel[1], rel[2], of_peak[0], of_peak[1], of_peak[2]);
  // The validation bands: coefficients within 15 %, RAOs within 10 %.
  for (const double c : coef) EXPECT_LT(c, 0.15);
  EXPECT_LT(rel[1], 0.10);       // heave, beam seas, pointwise
  EXPECT_LT(of_peak[0], 0.10);   // heave, head seas: pointwise is meaningless at its zero near 0.8 rad/s
  EXPECT_LT(of_peak[2], 0.10);   // pitch, head seas
  // Pointwise where the reference is above 20 % of its peak: heave and pitch in head seas.
  for (std::size_t iw = 0; iw < panel.omega_rad_s.size(); ++iw) {
    const double w = panel.omega_rad_s[iw];
    if (w < 0.3 - 1e-9 || w > 1.2 + 1e-9) continue;
    if (std::abs(rr.at(iw, head)(2)) > 0.2 * peak_hh) {
      EXPECT_NEAR(std::abs(rp.at(iw, head)(2)) / std::abs(rr.at(iw, head)(2)), 1.0, 0.10) << "heave head, w " << w;
    }
    if (std::abs(rr.at(iw, head)(4)) > 0.2 * peak_p) {
      EXPECT_NEAR(std::abs(rp.at(iw, head)(4)) / std::abs(rr.at(iw, head)(4)), 1.0, 0.10) << "pitch head, w " << w;
    }
  }
  const double wn_panel = roll_natural_frequency(panel), wn_ref = roll_natural_frequency(ref);
  std::printf("roll natural period: panel method %.3f s, Capytaine %.3f s\n", 2 * pi / wn_panel, 2 * pi / wn_ref);
  EXPECT_NEAR(wn_ref / wn_panel, 1.0, 0.05);
}

TEST(PanelMethodRaos, LongWavesGiveTheWaveMotion) {
  // kL -> 0: heave -> 1, pitch (head seas) and roll (beam seas) -> the wave slope k.
  for (const char* name : {"box-barge-100x20x5", "dsv-80"}) {
    const VesselModel v = read_vessel(vessel_dir(name));
    PanelMethodOptions o;
    o.omega_rad_s = {0.05};
    o.heading_rad = {0.5 * pi, pi};
    o.panel_size_m = 4.0;
    const HydroDB db = panel_method_database(v, o);
    const auto r = response::solve_raos(db);
    const double k = 0.05 * 0.05 / db.g_m_s2;
    std::printf("%s, panel method at 0.05 rad/s: heave %.4f (head) %.4f (beam), pitch/k %.4f, roll/k %.4f\n", name,
                std::abs(r.at(0, 1)(2)), std::abs(r.at(0, 0)(2)), std::abs(r.at(0, 1)(4)) / k, std::abs(r.at(0, 0)(3)) / k);
    EXPECT_NEAR(std::abs(r.at(0, 1)(2)), 1.0, 0.02) << name;
    EXPECT_NEAR(std::abs(r.at(0, 0)(2)), 1.0, 0.02) << name;
    EXPECT_NEAR(std::abs(r.at(0, 1)(4)) / k, 1.0, 0.03) << name;
    EXPECT_NEAR(std::abs(r.at(0, 0)(3)) / k, 1.0, 0.03) << name;
  }
}

}  // namespace

namespace {

// Strip theory against the panel method on the shipped DSV (same sections, mass and
// hydrostatics): how far the default (strip theory) is from a 3-D solution for a ship-shaped
// hull of L/B = 4.9. Written to docs/validation/strip_vs_panel_dsv80.csv; the bounds are the
// measured differences rounded up (a regression check, not a target).
TEST(PanelMethodRaos, StripTheoryOnDsv80AgainstThePanelMethod) {
  const VesselModel v = read_vessel(vessel_dir("dsv-80"));
  PanelMethodOptions o;
  for (int k = 0; k <= 22; ++k) o.omega_rad_s.push_back(0.3 + 0.05 * k);  // 0.30..1.40 rad/s
  o.heading_rad = {0.5 * pi, pi};
  const HydroDB panel = panel_method_database(v, o);
  StripTheoryOptions so;
  so.omega_rad_s = o.omega_rad_s;
  so.heading_rad = o.heading_rad;
  const HydroDB strip = strip_theory_database(v, so);
  const auto rp = response::solve_raos(panel), rs = response::solve_raos(strip);
  const double deg = 180.0 / pi;
  csv::Writer out({"omega_rad_s", "heave_head_strip_m_m", "heave_head_panel_m_m", "heave_beam_strip_m_m",
                   "heave_beam_panel_m_m", "pitch_head_strip_deg_m", "pitch_head_panel_deg_m", "roll_beam_strip_deg_m",
                   "roll_beam_panel_deg_m", "A33_strip_over_panel", "B33_strip_over_panel", "A55_strip_over_panel",
                   "B55_strip_over_panel"});
  // (heading index, dof): heave head, heave beam, pitch head, roll beam.
  const std::array<std::pair<std::size_t, int>, 4> cases{{{1, 2}, {0, 2}, {1, 4}, {0, 3}}};
  std::array<double, 4> peak{}, worst{};
  for (std::size_t iw = 0; iw < o.omega_rad_s.size(); ++iw)
    for (std::size_t c = 0; c < 4; ++c) peak[c] = std::max(peak[c], std::abs(rp.at(iw, cases[c].first)(cases[c].second)));
  for (std::size_t iw = 0; iw < o.omega_rad_s.size(); ++iw) {
    out.cell(o.omega_rad_s[iw]);
    for (std::size_t c = 0; c < 4; ++c) {
      const double scale = cases[c].second >= 3 ? deg : 1.0;
      const double s = std::abs(rs.at(iw, cases[c].first)(cases[c].second)), p = std::abs(rp.at(iw, cases[c].first)(cases[c].second));
      out.cell(s * scale).cell(p * scale);
      worst[c] = std::max(worst[c], std::abs(s - p) / peak[c]);
    }
    out.cell(strip.added_mass[iw](2, 2) / panel.added_mass[iw](2, 2))
        .cell(strip.radiation_damping[iw](2, 2) / panel.radiation_damping[iw](2, 2))
        .cell(strip.added_mass[iw](4, 4) / panel.added_mass[iw](4, 4))
        .cell(strip.radiation_damping[iw](4, 4) / panel.radiation_damping[iw](4, 4));
    out.end_row();
  }
  test::check_or_update_validation_table("strip_vs_panel_dsv80.csv", out.text());
  std::printf("dsv-80, 0.3-1.4 rad/s, worst |strip - panel| / panel peak: heave head %.3f, heave beam %.3f, "
              "pitch head %.3f, roll beam %.3f (no viscous roll damping)\n",
              worst[0], worst[1], worst[2], worst[3]);
  EXPECT_LT(worst[0], 0.12);  // measured 0.086
  EXPECT_LT(worst[1], 0.03);  // measured 0.015
  EXPECT_LT(worst[2], 0.22);  // measured 0.180, near the head-sea pitch cancellation
  EXPECT_LT(worst[3], 0.08);  // at resonance with potential damping only (measured 0.057)
}

}  // namespace

namespace {

// MARIN Table 1 gives k_xx "in water" (added inertia included): the panel method derives the dry
// k_xx from its own A44, so its natural roll period is T = 2 pi k / sqrt(g GM) = 9.554 s for
// dsv-80 (Table 1: 9.6 s), found here independently as the root of C44 - w^2 (M44 + A44(w)).
TEST(PanelMethodRaos, Dsv80NaturalRollPeriodFromKxxInWater) {
  const VesselModel v = read_vessel(vessel_dir("dsv-80"));
  PanelMethodOptions o;
  for (int k = 0; k <= 6; ++k) o.omega_rad_s.push_back(0.62 + 0.01 * k);
  o.heading_rad = {0.5 * pi};
  o.panel_size_m = 3.0;
  const HydroDB db = panel_method_database(v, o);
  ASSERT_TRUE(v.loading.kxx_in_water_m && v.loading.gm_m);
  const double expected = 2 * pi * *v.loading.kxx_in_water_m / std::sqrt(db.g_m_s2 * *v.loading.gm_m);
  const double period = 2 * pi / roll_natural_frequency(db);
  std::printf("dsv-80, panel method: natural roll period %.3f s (2 pi k / sqrt(g GM) = %.3f s; Table 1: 9.6 s); %s\n",
              period, expected, db.provenance.notes.c_str());
  EXPECT_NEAR(period / expected, 1.0, 2e-3);
}

}  // namespace
