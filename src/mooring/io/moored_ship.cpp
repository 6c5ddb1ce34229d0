#include "mooring/io/moored_ship.hpp"

#include <algorithm>
#include <filesystem>

#include <fmt/format.h>

#include "core/error.hpp"
#include "hydro/io/vessel_reader.hpp"
#include "hydro/io/wamit.hpp"
#include "hydro/io/wamit_gdf.hpp"
#include "hydro/vessel_database.hpp"

namespace workability::mooring {

MooredShip moored_ship(const std::string& wamit, const std::string& folder, const std::vector<double>& headings_rad,
                       const Berth& berth,
                       const std::string& berth_file, const Progress& progress) {
  if (wamit.empty() == folder.empty()) throw InputError("--wamit / --vessel", "", "give exactly one of them");
  MooredShip s;
  if (!wamit.empty()) {
    s.db = hydro::read_wamit(wamit);
    s.source = "WAMIT case " + wamit;
    if (std::filesystem::exists(wamit + ".gdf")) {
      double draught = 0.0;
      for (const auto& p : hydro::read_wamit_gdf(wamit + ".gdf").panels)
        for (int a = 0; a < p.vertex_count; ++a) draught = std::max(draught, -p.vertex[static_cast<std::size_t>(a)].z());
      require_water_under_keel(berth, berth_file, draught);
    } else {
      s.source += " (no .gdf: the water under the keel is not checked)";
    }
    s.source += s.db.mean_drift.empty() ? "; no mean drift (.9), so no second order" : "; mean drift from its .9";
    return s;
  }
  const hydro::VesselModel v = hydro::read_vessel(folder);
  require_water_under_keel(berth, berth_file, v.draught_m);
  const bool panel = v.hydrodynamics.method == hydro::HydrodynamicMethod::panel_method;
  // Every 0.05 rad/s by strip theory, every 0.1 by the panel method (about 100 times dearer).
  const double step = panel ? 0.1 : 0.05;
  hydro::DatabaseRequest r;
  for (double w = step; w < 3.0 + 1e-9; w += step) r.omega_rad_s.push_back(w);
  r.heading_rad = headings_rad;
  // The panel method solves in the berth's depth (docs/panel_method.md, "Finite water depth");
  // its far-field drift is written for deep water only, so the second order is then the
  // bound long waves alone. Strip theory is deep water.
  if (panel) {
    r.water_depth_m = berth.water_depth_m;
    r.depth_source = berth_file;
  }
  progress.say(fmt::format("{} hydrodynamics of {} ...", hydro::to_string(v.hydrodynamics.method), v.name));
  s.db = hydro::vessel_database(v, r);
  s.source = fmt::format("vessel {} ({}; {:g} to 3.0 rad/s every {:g} rad/s; {})", v.name, hydro::to_string(v.hydrodynamics.method),
                         step, step,
                         panel ? fmt::format("in the berth's {:g} m of water; no mean drift (the panel method's far-field "
                                             "drift is deep water only): the second order is the bound long waves alone",
                                             berth.water_depth_m)
                               : "deep-water strip theory, which gives no mean drift: the second order is the bound long "
                                 "waves alone");
  return s;
}

}  // namespace workability::mooring
