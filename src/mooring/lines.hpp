// Mooring lines and fenders as forces on the body (docs/mooring.md, "Lines and fenders"):
// each a function of the body's displacement (and, for fender friction, its velocity), with
// small rotations: a body point p moves to p + x_t + theta x p. The generalised force is the
// force and its moment about the body-frame origin (the arm the displaced point's).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "hydro/hydro_db.hpp"
#include "mooring/catenary.hpp"

namespace workability::mooring {

/// Tension against strain, for lines whose load-extension is not linear (nylon, nylon with a
/// steel tail): strain (extension over unstretched length) ascending from 0, tension [N] from 0,
/// non-decreasing; linear between, along the last slope beyond.
struct LoadExtension {
  std::vector<double> strain;
  std::vector<double> tension_n;
};

struct MooringLine {
  std::string name;
  Eigen::Vector3d fairlead_body_m = Eigen::Vector3d::Zero();  ///< on the ship, body frame
  Eigen::Vector3d bollard_earth_m = Eigen::Vector3d::Zero();  ///< on the quay or an anchor, earth frame (origin at the body's mean position)
  double unstretched_length_m = 0.0;
  /// Linear elastic (steel wire, or a linearised fibre line): T = EA strain for strain > 0.
  double axial_stiffness_n = 0.0;
  /// Where given, replaces EA: the line's load-extension curve.
  std::vector<LoadExtension> curve;  ///< empty or one curve
  double breaking_load_n = 0.0;      ///< for the utilisation
  /// > 0: an elastic catenary (chain or wire on the seabed, mooring/catenary.hpp) of this
  /// submerged weight [N/m] with EA, the bollard its anchor on the seabed; 0: a straight line.
  double weight_n_per_m = 0.0;
};

/// A fender on the quay: it pushes on the ship's contact point when that point has moved past
/// the fender's face along `normal` (the quay's outward normal, earth frame), by the
/// force-deflection curve; friction mu N opposes the sliding velocity, smoothed over 0.01 m/s.
struct Fender {
  std::string name;
  Eigen::Vector3d contact_body_m = Eigen::Vector3d::Zero();  ///< on the ship's side, body frame
  Eigen::Vector3d face_earth_m = Eigen::Vector3d::Zero();    ///< a point of the fender's face at zero deflection
  Eigen::Vector3d normal = Eigen::Vector3d::UnitY();          ///< unit, from the quay towards the ship
  std::vector<double> deflection_m;  ///< ascending from 0
  std::vector<double> force_n;       ///< from 0, non-decreasing (compression only)
  double friction = 0.0;
};

/// A fender's rated reaction [N]: the largest force of its curve, which ends at its rated
/// deflection (docs/formats/berth.md). A fender's utilisation is its force over this.
[[nodiscard]] inline double rated_reaction_n(const Fender& f) { return f.force_n.empty() ? 0.0 : f.force_n.back(); }

/// Tension of a line at length l [N]: 0 when slack.
[[nodiscard]] double line_tension(const MooringLine& line, double length_m);

struct PointForces {
  hydro::Vector6 generalised = hydro::Vector6::Zero();  ///< [N, N m] about the origin
  std::vector<double> line_tension_n;
  std::vector<double> fender_force_n;  ///< the normal force of each fender
};

/// The lines' and fenders' forces at displacement x and velocity v. A catenary line's tension
/// is the fairlead's sqrt(H^2 + V^2); `catenary_guesses` (one per line, updated) starts each
/// catenary's Newton iteration from its last solution.
[[nodiscard]] PointForces mooring_forces(const std::vector<MooringLine>& lines, const std::vector<Fender>& fenders,
                                         const hydro::Vector6& x, const hydro::Vector6& v,
                                         std::vector<CatenaryTension>* catenary_guesses = nullptr);

/// Their stiffness about the mean position, -dF/dx by central differences (1 mm, 1e-5 rad):
/// what a frequency-domain model adds as C_ext.
[[nodiscard]] hydro::Matrix6 mooring_stiffness(const std::vector<MooringLine>& lines, const std::vector<Fender>& fenders);

}  // namespace workability::mooring
