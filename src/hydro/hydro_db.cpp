#include "hydro/hydro_db.hpp"

namespace workability::hydro {

const char* to_string(DatabaseOrigin origin) {
  switch (origin) {
    case DatabaseOrigin::wamit: return "wamit";
    case DatabaseOrigin::capytaine: return "capytaine";
    case DatabaseOrigin::strip_theory: return "strip-theory";
    case DatabaseOrigin::panel_method: return "panel-method";
  }
  return "?";
}

const char* to_string(Dof dof) {
  switch (dof) {
    case Dof::surge: return "surge";
    case Dof::sway: return "sway";
    case Dof::heave: return "heave";
    case Dof::roll: return "roll";
    case Dof::pitch: return "pitch";
    case Dof::yaw: return "yaw";
  }
  return "?";
}

std::optional<Dof> parse_dof(const std::string& name) {
  for (int i = 0; i < dof_count; ++i)
    if (name == to_string(static_cast<Dof>(i))) return static_cast<Dof>(i);
  return std::nullopt;
}

}  // namespace workability::hydro
