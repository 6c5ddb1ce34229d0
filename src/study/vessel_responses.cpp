#include "study/vessel_responses.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <mutex>
#include <numbers>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/toml_file.hpp"
#include "hydro/io/vessel_reader.hpp"
#include "hydro/io/database_file.hpp"
#include "hydro/vessel_database.hpp"
#include "response/equations_of_motion.hpp"
#include "response/io/rao_csv.hpp"
#include "response/moonpool/moonpool_io.hpp"
#include "response/moonpool/moonpool_response.hpp"
#include "response/roll/equivalent_linearisation.hpp"
#include "response/roll/sea_state_roll.hpp"
#include "workability/criteria.hpp"
#include "workability/sea_state_models.hpp"
#include "dp/hull_particulars.hpp"
#include "dp/io/dp_vessel_reader.hpp"

namespace workability::study {

namespace {
// The most sea states whose roll-linearised RAOs a vessel keeps (see sea_state_raos below).
constexpr std::size_t max_cached_sea_states = 2048;
}  // namespace

std::vector<double> study_frequencies() {
  // 0.15..2.5 rad/s (periods 2.5..42 s), 48 points, geometric: resolves the roll and heave
  // resonances of 80-110 m vessels and the spectra of the scatter diagrams' periods.
  std::vector<double> w(48);
  for (std::size_t i = 0; i < w.size(); ++i) w[i] = 0.15 * std::pow(2.5 / 0.15, static_cast<double>(i) / 47.0);
  return w;
}

std::vector<double> default_headings() {
  std::vector<double> h;
  for (int d = 0; d <= 180; d += 15) h.push_back(d * std::numbers::pi / 180.0);
  return h;
}

namespace {

std::vector<std::pair<std::string, Eigen::Vector3d>> points_of(const hydro::VesselModel& v) {
  std::vector<std::pair<std::string, Eigen::Vector3d>> out;
  for (const auto& p : v.points) out.emplace_back(p.name, Eigen::Vector3d(p.x_m, p.y_m, p.z_m));
  return out;
}

std::vector<double> headings_for(const std::vector<double>& study_headings, bool for_spreading) {
  std::vector<double> h = study_headings;
  if (for_spreading)
    for (double d : default_headings()) h.push_back(d);
  std::sort(h.begin(), h.end());
  h.erase(std::unique(h.begin(), h.end(), [](double a, double b) { return std::abs(a - b) < 1e-9; }), h.end());
  return h;
}

}  // namespace

VesselResponses vessel_responses(const VesselSpec& spec, const std::vector<double>& heading_rad, bool for_spreading) {
  VesselResponses out;
  out.name = spec.name;
  if (spec.source == VesselSource::raos_csv) {
    out.raos = response::read_rao_csv(spec.path);
    out.notes.push_back(fmt::format("{}: RAOs read from {}", spec.name, spec.path));
  } else if (spec.source == VesselSource::wamit || spec.source == VesselSource::capytaine) {
    const bool wamit = spec.source == VesselSource::wamit;
    out.database = std::make_shared<const hydro::HydroDB>(
        hydro::load_database(wamit ? hydro::DatabaseFile::wamit : hydro::DatabaseFile::capytaine, spec.path));
    out.raos = response::solve_raos(*out.database);
    out.notes.push_back(fmt::format("{}: RAOs from the {} database {} and our equations of motion", spec.name,
                                    wamit ? "WAMIT" : "Capytaine", spec.path));
  }
  if (spec.source != VesselSource::vessel_folder) {
    if (!spec.points_from.empty()) out.points = points_of(hydro::read_vessel(spec.points_from));
    return out;
  }

  const hydro::VesselModel vessel = hydro::read_vessel(spec.path);
  out.points = points_of(vessel);
  hydro::DatabaseRequest request;
  request.omega_rad_s = study_frequencies();
  request.heading_rad = headings_for(heading_rad, for_spreading);
  request.method = spec.hydrodynamics;
  if (spec.water_depth_m) {
    request.water_depth_m = *spec.water_depth_m;
    request.depth_source = spec.water_depth_source.empty() ? spec.name + ": water_depth_m" : spec.water_depth_source;
  }
  auto db = std::make_shared<const hydro::HydroDB>(hydro::vessel_database(vessel, request));
  const bool panel = db->provenance.origin == hydro::DatabaseOrigin::panel_method;
  out.notes.push_back(fmt::format("{}: {} on {} frequencies {:.2f}..{:.2f} rad/s and {} headings{}", spec.name,
                                  panel ? "3-D panel method" : "strip theory", request.omega_rad_s.size(),
                                  request.omega_rad_s.front(), request.omega_rad_s.back(), request.heading_rad.size(),
                                  panel ? " (" + db->provenance.notes + ")" : std::string()));

  out.database = db;
  const TomlTable& manifest = *vessel.manifest;
  const bool roll_devices =
      manifest.contains("roll_damping") || manifest.contains("bilge_keels") || manifest.contains("anti_roll_tank");
  if (roll_devices) {
    const auto devices = response::roll::read_roll_devices(vessel);
    auto model = std::make_shared<const response::roll::VesselRollModel>(response::roll::make_vessel_roll_model(vessel, devices, *db));
    for (const auto& n : model->notes) out.notes.push_back(spec.name + ": " + n);
    // Linear RAOs for the linear parts of a report: roll damping linearised for regular roll
    // at the reference amplitude and the natural frequency (equal energy per cycle,
    // response/roll/equivalent_linearisation.hpp).
    const double b44_reference = response::roll::equivalent_damping_regular(
        model->viscous, devices.settings.reference_roll_amplitude_rad, model->roll_natural_frequency_rad_s);
    out.raos = response::roll::linearised_raos(*db, *model, b44_reference, 0.0);
    // Sea-state RAOs: the stochastic linearisation per sea state, cached per (heading, Tp, Hs).
    // The cache is emptied when it holds max_cached_sea_states RAO sets (about 40 kB each):
    // a limit search revisits its own sea states, but a sweep's every site brings new ones,
    // and an unbounded cache grew by 115 MB a site.
    auto base = std::make_shared<const response::roll::RollBaseResponse>(response::roll::roll_base_response(*db));
    auto cache = std::make_shared<std::map<std::tuple<double, double, double>, response::RaoSet>>();
    auto mutex = std::make_shared<std::mutex>();
    out.sea_state_raos = [db, base, model, cache, mutex](double heading, const waves::Spectrum& s) {
      const auto key = std::make_tuple(heading, s.tp_s, s.hs_m);
      {
        std::lock_guard<std::mutex> lock(*mutex);
        if (auto it = cache->find(key); it != cache->end()) return operability::SeaStateRaoResult{it->second, {}};
      }
      const auto r = response::roll::sea_state_roll(*db, *base, *model, s, heading);
      // What the loop reported (non-convergence, tank saturation), once per sea state computed.
      operability::SeaStateRaoResult result{r.raos, r.warnings};
      if (r.termination != response::roll::Termination::converged)
        result.messages.insert(result.messages.begin(), "roll linearisation: " + r.message);
      std::lock_guard<std::mutex> lock(*mutex);
      if (cache->size() >= max_cached_sea_states) cache->clear();
      cache->emplace(key, r.raos);
      return result;
    };
    out.notes.push_back(fmt::format("{}: roll damping by {}, stochastically linearised per sea state{}", spec.name,
                                    response::roll::to_string(devices.settings.method),
                                    devices.tank ? ", with the U-tube anti-roll tank" : ""));
  } else {
    out.raos = response::solve_raos(*db);
    out.notes.push_back(spec.name + ": no roll damping devices: roll has potential damping only");
  }

  if (auto mp = response::moonpool::read_moonpool(vessel)) {
    response::moonpool::MoonpoolResponseOptions mo;
    mo.heading_rad = heading_rad;
    auto response = std::make_shared<const response::moonpool::MoonpoolResponse>(
        response::moonpool::compute_moonpool_response(*mp, vessel.lpp_m, out.raos, mo));
    out.notes.push_back(fmt::format("{}: moonpool water column in the time domain at amplitudes {} m; piston period {:.2f} s",
                                    spec.name, fmt::join(mo.amplitudes_m, ", "), response->piston_natural_period_s));
    out.models.push_back(operability::moonpool_model(response));
  }
  if (dp::has_thrusters(vessel)) {
    // Dynamic positioning (docs/dp.md): the DP criteria of the set, when it has any, find the
    // vessel's thrusters and windage here; the power case is the study's choice.
    const dp::DpVessel dpv = dp::read_dp_vessel(vessel, spec.dp_power_case, "field dp_power_case of vessel " + spec.name);
    const auto axes = dp::lf_axes(vessel, dp::LfController{}, db->rho_kg_m3);
    out.notes.push_back(fmt::format(
        "{}: DP criteria, where the set has them, by {} thrusters{} ({}; low-frequency excursion with a PID of {:g} s natural "
        "period and {:g} damping ratio, docs/dp.md)",
        spec.name, dpv.thrusters.size(), spec.dp_power_case ? ", power case " + *spec.dp_power_case : std::string(),
        dp::load_models(dpv.hull),
        axes[0].control.natural_period_s, axes[0].control.damping_ratio));
    out.models.push_back(operability::dp_model(dpv, axes));
  }
  return out;
}

}  // namespace workability::study
