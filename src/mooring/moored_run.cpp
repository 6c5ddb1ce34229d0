#include "mooring/moored_run.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "core/csv.hpp"
#include "core/error.hpp"
#include "waves/spectrum.hpp"

namespace workability::mooring {

namespace {
constexpr double deg = 180.0 / std::numbers::pi;
constexpr double startup_s = 300.0;
const char* const dof_names[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
}  // namespace

std::size_t nearest_heading(const hydro::HydroDB& db, double heading_rad) {
  std::size_t ib = 0;
  double gap = 1e9;
  for (std::size_t k = 0; k < db.heading_count(); ++k) {
    const double g = std::abs(std::remainder(db.heading_rad[k] - heading_rad, 2.0 * std::numbers::pi));
    if (g < gap) {
      gap = g;
      ib = k;
    }
  }
  if (gap > 5.0 / deg)
    throw InputError("--heading-deg", "",
                     fmt::format("{:g} deg: the database's nearest heading is {:g} deg away (its headings are every "
                                 "direction it was computed for)",
                                 heading_rad * deg, gap * deg));
  return ib;
}

double checked_run_heading(const hydro::HydroDB& db, double heading_rad, const waves::Spreading& spreading, unsigned seed) {
  if (spreading.kind == waves::SpreadingKind::long_crested) return db.heading_rad[nearest_heading(db, heading_rad)];
  // The draws do not depend on the spectrum: any serves.
  (void)wave_components_spread(db, heading_rad, spreading, waves::make_spectrum(waves::SpectrumParameters{}), 0.25, 1.6,
                               MooredSeaState{}.components, seed);
  return heading_rad;
}

std::vector<double> database_headings(const std::vector<double>& headings_rad, const waves::Spreading& spreading) {
  if (spreading.kind == waves::SpreadingKind::long_crested) return headings_rad;
  std::vector<double> all;
  for (int d = 0; d <= 180; d += 10) all.push_back(d / deg);
  return all;
}

double record_statistic(waves::Statistic statistic, double std) {
  if (statistic != waves::Statistic::significant && statistic != waves::Statistic::characteristic &&
      statistic != waves::Statistic::rms)
    throw std::invalid_argument("record_statistic: significant, characteristic or rms only");
  waves::SpectralMoments m;
  m.m0 = std * std;
  return waves::statistic_value({statistic}, m);
}

MooredRun run_moored(const hydro::HydroDB& db, const Berth& berth, const MooredSeaState& sea, double output_step_s,
                     const Qtf* qtf) {
  const bool short_crested = sea.spreading.kind != waves::SpreadingKind::long_crested;
  // Long-crested: the database's nearest heading; short-crested: every direction the spreading
  // draws, each checked as it is drawn.
  const std::size_t ib = short_crested ? 0 : nearest_heading(db, sea.heading_rad);
  CumminsModel model = cummins_model(db);
  model.lines = berth.lines;
  model.fenders = berth.fenders;
  waves::SpectrumParameters p;
  p.shape = waves::SpectrumShape::pierson_moskowitz;
  p.hs_m = sea.hs_m;
  p.period_s = sea.tp_s;
  p.period_kind = waves::PeriodKind::tp;
  WaveComponents comps = short_crested ? wave_components_spread(db, sea.heading_rad, sea.spreading, waves::make_spectrum(p),
                                                                0.25, 1.6, sea.components, sea.seed)
                                       : wave_components(db, ib, waves::make_spectrum(p), 0.25, 1.6, sea.components, sea.seed);
  // A full QTF replaces Newman's approximation (docs/mooring.md, "A full QTF").
  std::size_t qtf_pairs = 0;
  if (qtf && short_crested) throw InputError("--qtf", "", "a QTF is used for long-crested seas only (leave out --spreading)");
  if (qtf && !sea.second_order) throw InputError("--qtf", "", "a QTF is the second-order force: leave out --first-order-only");
  if (qtf) {
    comps.drift_per_amplitude_squared.clear();
    const auto slow = qtf_slow_components(*qtf, qtf_heading(*qtf, db.heading_rad[ib]), comps.omega_rad_s, comps.amplitude_m,
                                          comps.phase_rad, BoundWaveOptions{}.omega_max_rad_s);
    qtf_pairs = slow.size() - 1;
    comps.long_waves.insert(comps.long_waves.end(), slow.begin(), slow.end());
  }
  // Long waves (docs/mooring.md, "Long waves"): the bound long waves belong to the second-order
  // force; free long waves at the berth are a sea of their own, with phases of their own.
  std::size_t bound_pairs = 0;
  const bool long_waves = (sea.second_order && berth.bound_long_waves) || berth.long_waves;
  const LongWaveBody body = long_waves ? long_wave_body(db) : LongWaveBody{};
  if (sea.second_order && berth.bound_long_waves) {
    const auto bound = bound_long_waves(body, comps.omega_rad_s, comps.amplitude_m, comps.phase_rad,
                                        short_crested ? comps.heading_rad : std::vector<double>{db.heading_rad[ib]},
                                        berth.water_depth_m);
    bound_pairs = bound.size();
    comps.long_waves.insert(comps.long_waves.end(), bound.begin(), bound.end());
  }
  if (berth.long_waves) {
    const auto free = free_long_waves(body, *berth.long_waves, berth.water_depth_m, sea.seed + 7919U);
    comps.long_waves.insert(comps.long_waves.end(), free.begin(), free.end());
  }
  CumminsOptions o;
  o.duration_s = startup_s + sea.duration_s;
  o.output_step_s = output_step_s;
  o.ramp_s = 0.5 * startup_s;
  o.second_order = sea.second_order;
  const CumminsResult r = simulate_cummins(model, comps, o);

  MooredRun out;
  out.heading_used_rad = short_crested ? sea.heading_rad : db.heading_rad[ib];
  out.columns.push_back("time_s");
  for (int d = 0; d < 6; ++d) out.columns.push_back(std::string(dof_names[d]) + (d < 3 ? "_m" : "_deg"));
  for (const auto& l : berth.lines) out.columns.push_back(l.name + "_tension_kn");
  for (const auto& f : berth.fenders) out.columns.push_back(f.name + "_force_kn");
  const std::size_t nq = out.columns.size() - 1;
  std::vector<double> sum(nq, 0.0), sq(nq, 0.0), lo(nq, 1e300), hi(nq, -1e300);
  for (std::size_t i = 0; i < r.time_s.size(); ++i) {
    if (r.time_s[i] < startup_s - 1e-9) continue;
    std::vector<double> row{r.time_s[i] - startup_s};
    for (int d = 0; d < 6; ++d) row.push_back(r.displacement[i](d) * (d < 3 ? 1.0 : deg));
    if (!berth.lines.empty() || !berth.fenders.empty()) {
      for (double t : r.line_tension_n[i]) row.push_back(t / 1e3);
      for (double f : r.fender_force_n[i]) row.push_back(f / 1e3);
    }
    for (std::size_t q = 0; q < nq; ++q) {
      const double v = row[q + 1];
      sum[q] += v;
      sq[q] += v * v;
      lo[q] = std::min(lo[q], v);
      hi[q] = std::max(hi[q], v);
    }
    out.rows.push_back(std::move(row));
  }
  const auto n = static_cast<double>(out.rows.size());
  for (std::size_t q = 0; q < nq; ++q) {
    QuantityStatistics s;
    const std::string& c = out.columns[q + 1];
    s.name = c.substr(0, c.rfind('_'));
    s.unit = q < 3 ? "m" : (q < 6 ? "deg" : "kN");
    if (q >= 6 && q < 6 + berth.lines.size()) {
      s.name = berth.lines[q - 6].name;
      s.breaking_load = berth.lines[q - 6].breaking_load_n / 1e3;
    } else if (q >= 6) {
      s.name = berth.fenders[q - 6 - berth.lines.size()].name;
    }
    s.mean = sum[q] / n;
    s.std = std::sqrt(std::max(0.0, sq[q] / n - s.mean * s.mean));
    s.min = lo[q];
    s.max = hi[q];
    out.statistics.push_back(s);
  }
  out.notes.push_back(fmt::format(
      "Cummins equation in 6 DOF (docs/mooring.md): {} wave components of a Pierson-Moskowitz sea, Hs {:g} m, Tp {:g} s, "
      "heading {:g} deg (the database's nearest to {:g} deg), seed {}; {} s start-up not reported; retardation step {:g} s, "
      "memory {:g} s, A(inf) from {}",
      sea.components, sea.hs_m, sea.tp_s, out.heading_used_rad * deg, sea.heading_rad * deg, sea.seed, startup_s,
      model.retardation.time_step_s,
      model.retardation.time_step_s * static_cast<double>(model.retardation.kernel.size() - 1),
      model.retardation.added_mass_infinite_source));
  if (short_crested)
    out.notes.push_back(fmt::format(
        "short-crested: {} spreading (exponent {:g}) about {:g} deg, each component's direction drawn from it; the "
        "database's excitation and drift between its headings, mirrored port to starboard where it stops at 180 deg",
        waves::to_string(sea.spreading.kind), sea.spreading.exponent, sea.heading_rad * deg));
  if (sea.second_order && !comps.drift_per_amplitude_squared.empty())
    out.notes.push_back(
        "slow motions are damped only by the database's external damping and the radiation damping, which is small at "
        "their periods; without the hull's viscous damping the slow-drift amplitudes are upper estimates");
  out.notes.push_back(fmt::format(
      "hydrodynamics in deep water (finite depth is not yet modelled: docs/mooring.md) against a berth depth of {:g} m",
      berth.water_depth_m));
  if (bound_pairs > 0)
    out.notes.push_back(fmt::format(
        "bound long waves in {:g} m of water: {} component pairs with periods from 20 s, their force by the long-wave "
        "approximation of a slender ship (docs/mooring.md, \"Long waves\")",
        berth.water_depth_m, bound_pairs));
  else if (sea.second_order && !berth.bound_long_waves)
    out.notes.push_back("bound long waves: left out (bound_long_waves = false in the berth file)");
  if (berth.long_waves) {
    double m0 = 0.0;
    const auto& f = berth.long_waves->frequency_hz;
    const auto& d = berth.long_waves->density_m2_per_hz;
    for (std::size_t i = 1; i < f.size(); ++i) m0 += 0.5 * (d[i] + d[i - 1]) * (f[i] - f[i - 1]);
    out.notes.push_back(fmt::format("free long waves at the berth: Hm0 {:.3g} m from {:g} to {:g} Hz towards {:g} deg, {} components",
                                    4.0 * std::sqrt(m0), f.front(), f.back(), berth.long_waves->heading_rad * deg,
                                    berth.long_waves->components));
  }
  if (qtf_pairs > 0) {
    out.notes.push_back(fmt::format("second order: the full QTF of {} ({} component pairs with periods from 20 s, and the mean)",
                                    qtf->source, qtf_pairs));
  } else {
    out.notes.push_back(sea.second_order && !comps.drift_per_amplitude_squared.empty()
                            ? "second order: mean and slowly varying drift by Newman's approximation from the database's mean drift"
                            : (sea.second_order ? "second order: no drift, the database has no mean drift (the bound long waves, where included, say so above)"
                                                : "second order: left out (--first-order-only)"));
  }
  return out;
}

std::string format_moored_time_series_csv(const MooredRun& run) {
  csv::Writer w(run.columns);
  for (const auto& row : run.rows) {
    for (double v : row) w.cell(v);
    w.end_row();
  }
  return w.text();
}

std::string format_moored_statistics_csv(const MooredRun& run) {
  csv::Writer w({"quantity", "unit", "mean", "std", "significant", "characteristic", "min", "max", "peak_to_peak",
                 "breaking_load_kn", "utilisation"});
  for (const auto& s : run.statistics) {
    w.cell(s.name).cell(s.unit).cell(s.mean).cell(s.std).cell(2.0 * s.std).cell(2.0 * std::sqrt(2.0) * s.std);
    w.cell(s.min).cell(s.max).cell(s.max - s.min);
    if (s.breaking_load > 0.0) {
      w.cell(s.breaking_load).cell(s.max / s.breaking_load);
    } else {
      w.cell(std::string_view()).cell(std::string_view());
    }
    w.end_row();
  }
  return w.text();
}

}  // namespace workability::mooring
