#include "workability/criteria.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
#include "response/point_motion.hpp"

namespace workability::operability {

const char* to_string(Response r) {
  switch (r) {
    case Response::motion: return "motion";
    case Response::displacement: return "displacement";
    case Response::velocity: return "velocity";
    case Response::acceleration: return "acceleration";
    case Response::transverse_acceleration_felt: return "transverse-acceleration-felt";
    case Response::relative_vertical_motion: return "relative-vertical-motion";
    case Response::moonpool_relative_motion: return "moonpool-relative-motion";
    case Response::dp_excursion: return "dp-excursion";
    case Response::dp_utilisation: return "dp-utilisation";
    case Response::line_utilisation: return "line-utilisation";
    case Response::fender_utilisation: return "fender-utilisation";
  }
  return "?";
}

bool is_linear_rao_response(Response r) {
  return r != Response::moonpool_relative_motion && r != Response::dp_excursion && r != Response::dp_utilisation &&
         r != Response::line_utilisation && r != Response::fender_utilisation;
}

void resolve_points(CriteriaSet& set, const std::vector<std::pair<std::string, Eigen::Vector3d>>& points) {
  for (auto& c : set.criteria) {
    if (c.point_name.empty()) continue;
    bool found = false;
    for (const auto& [name, p] : points)
      if (name == c.point_name) {
        c.point_m = p;
        found = true;
      }
    if (!found) {
      std::string known;
      for (const auto& [name, p] : points) known += (known.empty() ? "" : ", ") + name;
      throw InputError(set.file, "criterion " + c.name + ", field point",
                       fmt::format("unknown point '{}' (the vessel has: {})", c.point_name, known.empty() ? "none" : known));
    }
  }
}

std::complex<double> transfer_function(const Criterion& c, const response::RaoSet& raos, std::size_t iw, std::size_t ib,
                                       double g) {
  const hydro::ComplexVector6& x = raos.at(iw, ib);
  if (c.response == Response::motion) return x(static_cast<int>(c.dof));
  if (!c.point_m) throw std::logic_error("criterion " + c.name + ": point not resolved");
  const Eigen::Vector3d r = *c.point_m - raos.reference_point_m;
  const double w = raos.omega_rad_s[iw];
  switch (c.response) {
    case Response::displacement: return response::point_displacement(x, r)(c.axis);
    case Response::velocity: return response::point_velocity(x, r, w)(c.axis);
    case Response::acceleration: return response::point_acceleration(x, r, w)(c.axis);
    case Response::transverse_acceleration_felt: return response::transverse_acceleration_with_gravity(x, r, w, g);
    case Response::relative_vertical_motion:
      return response::relative_vertical_motion(x, *c.point_m, r, w, raos.heading_rad[ib], g);
    default: break;
  }
  throw std::logic_error("criterion " + c.name + ": response is not a linear RAO response");
}

Eigen::MatrixXd transfer_function_squared(const Criterion& c, const response::RaoSet& raos, double g) {
  const auto nw = raos.frequency_count(), nb = raos.heading_count();
  Eigen::MatrixXd h2(static_cast<Eigen::Index>(nw), static_cast<Eigen::Index>(nb));
  for (std::size_t iw = 0; iw < nw; ++iw)
    for (std::size_t ib = 0; ib < nb; ++ib)
      h2(static_cast<Eigen::Index>(iw), static_cast<Eigen::Index>(ib)) = std::norm(transfer_function(c, raos, iw, ib, g));
  return h2;
}

}  // namespace workability::operability
