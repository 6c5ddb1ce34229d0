// The hydrodynamic database of a vessel folder, by the method its vessel.toml asks for
// ([hydrodynamics] method, docs/formats/vessel.md): zero-speed strip theory
// (hydro/strip/strip_theory.hpp) or the 3-D panel method (hydro/panel/panel_method.hpp).
// Both give the same mass and hydrostatics (from the sections); only A, B and F differ.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "hydro/hydro_db.hpp"
#include "hydro/vessel.hpp"

namespace workability::hydro {

struct DatabaseRequest {
  std::vector<double> omega_rad_s;  ///< [rad/s], ascending
  std::vector<double> heading_rad;  ///< wave propagation directions [rad], ascending
  double rho_kg_m3 = 1025.0;
  double g_m_s2 = 9.80665;
  int threads = 0;  ///< 0: all cores
  /// Overrides the vessel's [hydrodynamics] method (e.g. the raos command's --hydrodynamics).
  std::optional<HydrodynamicMethod> method;
  /// The panel method's far-field mean drift (docs/panel_method.md, "Mean wave drift"); strip
  /// theory gives none.
  bool panel_mean_drift = false;
  /// The sea floor's depth [m]; infinity: deep water. Only the panel method solves in finite
  /// depth (strip theory's sections are deep-water sections): a finite depth with strip
  /// theory is an InputError naming `depth_source`.
  double water_depth_m = std::numeric_limits<double>::infinity();
  std::string depth_source = "water depth";
};

/// The database; provenance.origin says which method made it.
[[nodiscard]] HydroDB vessel_database(const VesselModel& vessel, const DatabaseRequest& request);

}  // namespace workability::hydro
