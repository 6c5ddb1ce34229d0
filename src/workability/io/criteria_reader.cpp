#include "workability/io/criteria_reader.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <numbers>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/text_file.hpp"
#include "core/toml_file.hpp"

namespace workability::operability {

namespace {

struct ResponseName {
  const char* name;
  Response response;
  int axis;  // -1: a rigid-body DOF
  std::optional<hydro::Dof> dof;
};

// Names a file may use for `response`.
const ResponseName response_names[] = {
    {"surge", Response::motion, -1, hydro::Dof::surge},
    {"sway", Response::motion, -1, hydro::Dof::sway},
    {"heave", Response::motion, -1, hydro::Dof::heave},
    {"roll", Response::motion, -1, hydro::Dof::roll},
    {"pitch", Response::motion, -1, hydro::Dof::pitch},
    {"yaw", Response::motion, -1, hydro::Dof::yaw},
    {"longitudinal-motion", Response::displacement, 0, {}},
    {"transverse-motion", Response::displacement, 1, {}},
    {"vertical-motion", Response::displacement, 2, {}},
    {"longitudinal-velocity", Response::velocity, 0, {}},
    {"transverse-velocity", Response::velocity, 1, {}},
    {"vertical-velocity", Response::velocity, 2, {}},
    {"longitudinal-acceleration", Response::acceleration, 0, {}},
    {"transverse-acceleration", Response::acceleration, 1, {}},
    {"vertical-acceleration", Response::acceleration, 2, {}},
    {"transverse-acceleration-felt", Response::transverse_acceleration_felt, 1, {}},
    {"relative-vertical-motion", Response::relative_vertical_motion, 2, {}},
    {"moonpool-relative-motion", Response::moonpool_relative_motion, 2, {}},
    {"dp-excursion", Response::dp_excursion, -1, {}},
    {"dp-utilisation", Response::dp_utilisation, -1, {}},
    {"line-utilisation", Response::line_utilisation, -1, {}},
    {"fender-utilisation", Response::fender_utilisation, -1, {}},
};

enum class Dimension { length, angle, velocity, acceleration, fraction };

Dimension dimension_of(Response r, std::optional<hydro::Dof> dof) {
  switch (r) {
    case Response::motion:
      return (dof == hydro::Dof::roll || dof == hydro::Dof::pitch || dof == hydro::Dof::yaw) ? Dimension::angle : Dimension::length;
    case Response::velocity: return Dimension::velocity;
    case Response::acceleration:
    case Response::transverse_acceleration_felt: return Dimension::acceleration;
    case Response::dp_utilisation:
    case Response::line_utilisation:
    case Response::fender_utilisation: return Dimension::fraction;
    default: return Dimension::length;
  }
}

double unit_factor(Dimension d, const std::string& unit, const std::string& file, const std::string& where) {
  struct U { const char* name; Dimension d; double f; };
  static const U units[] = {{"m", Dimension::length, 1.0},        {"deg", Dimension::angle, std::numbers::pi / 180.0},
                            {"rad", Dimension::angle, 1.0},       {"m/s", Dimension::velocity, 1.0},
                            {"m/s2", Dimension::acceleration, 1.0}, {"g", Dimension::acceleration, 9.80665},
                            {"fraction", Dimension::fraction, 1.0}, {"%", Dimension::fraction, 0.01}};
  std::string accepted;
  for (const auto& u : units)
    if (u.d == d) {
      if (unit == u.name) return u.f;
      accepted += (accepted.empty() ? "" : ", ") + std::string(u.name);
    }
  throw InputError(file, where, fmt::format("unit '{}' does not fit this response (accepted: {})", unit, accepted));
}

}  // namespace

CriteriaSet parse_criteria(const std::string& text, const std::string& path) {
  const auto toml = TomlTable::parse(text, path);
  toml.check_keys({"operation", "description", "source", "criterion"});
  CriteriaSet set;
  set.file = path;
  set.operation = toml.string("operation");
  set.description = toml.optional_string("description").value_or("");
  set.source = toml.optional_string("source").value_or("");
  const auto tables = toml.tables("criterion");
  if (tables.empty()) throw InputError(path, "criterion", "no [[criterion]] entries");
  for (const auto& t : tables) {
    t.check_keys({"name", "response", "point", "point_m", "statistic", "oscillations", "duration_h", "stop", "resume", "unit"});
    Criterion c;
    c.name = t.string("name");
    const std::string where = "criterion " + c.name;
    for (const auto& other : set.criteria)
      if (other.name == c.name) throw InputError(path, where, "criterion name given twice");
    const std::string response = t.string("response");
    const ResponseName* found = nullptr;
    for (const auto& r : response_names)
      if (response == r.name) found = &r;
    if (!found) {
      std::string accepted;
      for (const auto& r : response_names) accepted += (accepted.empty() ? "" : ", ") + std::string(r.name);
      throw InputError(path, where + ", field response", fmt::format("unknown response '{}' (accepted: {})", response, accepted));
    }
    c.response = found->response;
    if (found->dof) c.dof = *found->dof;
    if (found->axis >= 0) c.axis = found->axis;
    const bool dp = c.response == Response::dp_excursion || c.response == Response::dp_utilisation;
    // The berth's record maxima: the worst line's and the worst fender's utilisation.
    const bool lines = c.response == Response::line_utilisation || c.response == Response::fender_utilisation;
    const bool needs_point = c.response != Response::motion && !dp && !lines;
    if (auto name = t.optional_string("point")) c.point_name = *name;
    if (t.contains("point_m")) {
      const auto p = t.numbers("point_m");
      if (p.size() != 3) throw InputError(path, where + ", field point_m", "expected [x, y, z] in m");
      c.point_m = Eigen::Vector3d(p[0], p[1], p[2]);
    }
    if (needs_point && c.point_name.empty() && !c.point_m)
      throw InputError(path, where, "this response needs a point: give point = \"name\" (a vessel point) or point_m = [x, y, z]");
    if (!needs_point && (!c.point_name.empty() || c.point_m))
      throw InputError(path, where + ", field point",
                       dp      ? "a DP response is the vessel's, at midship; remove the point"
                       : lines ? "a line or fender utilisation is the berth's worst line or fender; remove the point"
                               : "a rigid-body motion is given at the reference point; remove the point");
    c.statistic.statistic = waves::parse_statistic(t.string("statistic"), path, where + ", field statistic");
    // The utilisation is a quasi-static check and nothing else is.
    if ((c.response == Response::dp_utilisation) != (c.statistic.statistic == waves::Statistic::quasi_static))
      throw InputError(path, where + ", field statistic",
                       c.response == Response::dp_utilisation
                           ? "dp-utilisation is checked under the mean loads: statistic = \"quasi-static\""
                           : "quasi-static is for dp-utilisation only");
    // A line's utilisation is judged on its largest tension over the record, and only it is.
    if (lines != (c.statistic.statistic == waves::Statistic::record_max))
      throw InputError(path, where + ", field statistic",
                       lines ? fmt::format("{} is the largest over the simulated record: statistic = \"record-max\"",
                                           to_string(c.response))
                             : std::string("record-max is for line-utilisation and fender-utilisation only"));
    if (auto n = t.optional_number("oscillations")) c.statistic.oscillations = *n;
    if (auto d = t.optional_number("duration_h")) c.statistic.duration_s = *d * 3600.0;
    throw_if_invalid(waves::validate(c.statistic), path, where);
    c.unit = t.string("unit");
    c.unit_to_si = unit_factor(dimension_of(c.response, found->dof), c.unit, path, where + ", field unit");
    const double stop = t.number("stop");
    if (!(stop > 0.0)) throw InputError(path, where + ", field stop", fmt::format("limit must be > 0, got {}", stop));
    const double resume = t.optional_number("resume").value_or(stop);
    if (!(resume > 0.0) || resume > stop)
      throw InputError(path, where + ", field resume",
                       fmt::format("resume limit {} must be > 0 and not above the stop limit {}", resume, stop));
    if (c.unit == "rad" && stop > 1.0)
      throw InputError(path, where + ", field stop", fmt::format("{} rad is over 57 deg: a limit in degrees given as radians?", stop));
    c.stop_limit = stop * c.unit_to_si;
    c.resume_limit = resume * c.unit_to_si;
    set.criteria.push_back(c);
  }
  return set;
}

CriteriaSet read_criteria(const std::string& path) {
  return parse_criteria(read_text_file(path, "a criteria file"), path);
}

}  // namespace workability::operability
