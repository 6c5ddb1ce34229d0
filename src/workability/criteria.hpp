// Operability criteria: what response, which statistic, what limit (docs/method.md section 4).
// A criteria set names an operation and lists criteria; files in criteria/*.toml
// (docs/formats/criteria.md). Limits are SI inside (rad, m, m/s, m/s^2); the file's unit is
// kept for reports.
#pragma once

#include <complex>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "hydro/hydro_db.hpp"
#include "response/rao_set.hpp"
#include "waves/statistics.hpp"

namespace workability::operability {

/// The response a criterion limits.
enum class Response {
  motion,                       ///< one rigid-body DOF at the reference point (dof)
  displacement,                 ///< displacement of a point along an axis
  velocity,                     ///< velocity of a point along an axis
  acceleration,                 ///< acceleration of a point along an axis (no gravity)
  transverse_acceleration_felt, ///< a_y + g roll at a point (deck accelerometer, see point_motion.hpp)
  relative_vertical_motion,     ///< undisturbed wave minus the point's vertical motion
  moonpool_relative_motion,     ///< water column in the moonpool relative to the ship (needs a moonpool model)
  dp_excursion,                 ///< low-frequency horizontal excursion on DP, the larger of surge and sway (needs thrusters)
  dp_utilisation,               ///< thrust utilisation under the mean loads, quasi-static (needs thrusters)
  line_utilisation,             ///< a berthed ship's worst line, max tension / breaking load over the record (needs a berth)
  fender_utilisation,           ///< a berthed ship's worst fender, max force / rated reaction over the record (needs a berth)
};
[[nodiscard]] const char* to_string(Response r);

struct Criterion {
  std::string name;          ///< as in reports ("roll", "vert_acc_stern_crane")
  Response response = Response::motion;
  hydro::Dof dof = hydro::Dof::heave;     ///< for Response::motion
  int axis = 2;                           ///< 0 x, 1 y, 2 z for point responses
  std::string point_name;                 ///< a vessel point, resolved by resolve_points()
  std::optional<Eigen::Vector3d> point_m; ///< body-frame position [m] (given or resolved)
  waves::StatisticSpec statistic;
  double stop_limit = 0.0;                ///< SI (rad for rotations)
  double resume_limit = 0.0;              ///< SI; equal to stop_limit when not given
  std::string unit;                       ///< the file's unit ("deg", "m", "m/s2")
  double unit_to_si = 1.0;                ///< SI value = file value * unit_to_si
};

struct CriteriaSet {
  std::string operation;
  std::string description;
  std::string source;
  std::string file;  ///< where it was read from
  std::vector<Criterion> criteria;
};

/// Fills point_m of criteria that name a vessel point; throws InputError naming the criteria
/// file and the criterion when a point is unknown (listing the known ones).
void resolve_points(CriteriaSet& set, const std::vector<std::pair<std::string, Eigen::Vector3d>>& points);

/// True when the response can be computed from linear rigid-body RAOs alone.
[[nodiscard]] bool is_linear_rao_response(Response r);

/// The criterion's complex transfer function [SI unit per m of wave amplitude] at frequency
/// iw and heading ib of the RAO set. Requires is_linear_rao_response(c.response) and, for
/// point responses, a resolved point.
[[nodiscard]] std::complex<double> transfer_function(const Criterion& c, const response::RaoSet& raos, std::size_t iw,
                                                     std::size_t ib, double g_m_s2 = 9.80665);

/// |H(omega_i, beta_j)|^2 on the whole RAO grid (nw x nb).
[[nodiscard]] Eigen::MatrixXd transfer_function_squared(const Criterion& c, const response::RaoSet& raos,
                                                        double g_m_s2 = 9.80665);

}  // namespace workability::operability
