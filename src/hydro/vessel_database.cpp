#include "hydro/vessel_database.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/error.hpp"

#include "hydro/panel/panel_method.hpp"
#include "hydro/strip/strip_theory.hpp"

namespace workability::hydro {

const char* to_string(HydrodynamicMethod m) {
  return m == HydrodynamicMethod::panel_method ? "panel-method" : "strip-theory";
}

HydrodynamicMethod parse_hydrodynamic_method(const std::string& text, const std::string& file, const std::string& where) {
  if (text == "strip-theory") return HydrodynamicMethod::strip_theory;
  if (text == "panel-method") return HydrodynamicMethod::panel_method;
  throw InputError(file, where, fmt::format("expected \"strip-theory\" or \"panel-method\", got \"{}\"", text));
}

HydroDB vessel_database(const VesselModel& vessel, const DatabaseRequest& request) {
  const HydrodynamicMethod method = request.method.value_or(vessel.hydrodynamics.method);
  if (method == HydrodynamicMethod::panel_method) {
    PanelMethodOptions o;
    o.omega_rad_s = request.omega_rad_s;
    o.heading_rad = request.heading_rad;
    o.rho_kg_m3 = request.rho_kg_m3;
    o.g_m_s2 = request.g_m_s2;
    o.threads = request.threads;
    o.panel_size_m = vessel.hydrodynamics.panel_size_m;
    o.mean_drift = request.panel_mean_drift;
    o.water_depth_m = request.water_depth_m;
    return panel_method_database(vessel, o);
  }
  if (std::isfinite(request.water_depth_m))
    throw InputError(request.depth_source, "",
                     fmt::format("{:g} m of water needs the panel method: strip theory's sections are deep-water "
                                 "sections (set [hydrodynamics] method = \"panel-method\" for {})",
                                 request.water_depth_m, vessel.name));
  StripTheoryOptions o;
  o.omega_rad_s = request.omega_rad_s;
  o.heading_rad = request.heading_rad;
  o.rho_kg_m3 = request.rho_kg_m3;
  o.g_m_s2 = request.g_m_s2;
  o.threads = request.threads;
  return strip_theory_database(vessel, o);
}

}  // namespace workability::hydro
