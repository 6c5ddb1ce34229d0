// Sea-state-dependent roll on the 6-DOF equations of motion (response/equations_of_motion.hpp):
// the viscous roll damping (Ikeda or simplified Ikeda, split into B1 and B2) and the U-tank
// (K_t(w) on the roll diagonal, its quadratic duct loss linearised) enter through the solver's
// impedance hook; per sea state (spectrum, Hs, Tp/Tz, heading) a fixed-point loop finds
//     B_eq = B1 + sqrt(8/pi) sigma_phidot B2,  b_tau_eq = b_tau + sqrt(8/pi) sigma_taudot b_tau2,
// sigma^2 = int w^2 |RAO_roll(w; B_eq, b_tau_eq)|^2 S(w) dw (trapezoid on the database's grid).
//
//   make_vessel_roll_model()  vessel + devices + database -> the sea-state-independent model
//   sea_state_roll()          the loop for one sea state: RaoSet + convergence status
//   roll_rao_family()         MARIN's family: roll RAOs each valid for one significant roll angle
//   tune_tank()               NLopt: tank W and h0 within bounds minimising significant roll
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "hydro/hydro_db.hpp"
#include "hydro/vessel.hpp"
#include "response/rao_set.hpp"
#include "response/roll/io/roll_devices_reader.hpp"
#include "response/roll/roll_damping.hpp"
#include "response/roll/single_dof_roll.hpp"
#include "response/tank/u_tank.hpp"
#include "waves/spectrum.hpp"

namespace workability::response::roll {

/// Everything about roll that does not depend on the sea state.
struct VesselRollModel {
  NonlinearDamping viscous;           ///< roll viscous damping about the body x axis (wave part excluded)
  RollDampingResult breakdown;        ///< components at the roll natural frequency and the reference amplitude
  double roll_natural_frequency_rad_s = 0.0;  ///< without the tank, from C44 = w^2 (M44 + A44(w))
  std::optional<tank::UTankGeometry> tank_geometry;
  std::optional<tank::UTankCoefficients> tank;  ///< coefficients of tank_geometry about the body origin
  double tank_duct_depth_below_origin_m = 0.0;  ///< z_d: duct centre below the design waterline
  double g_m_s2 = 9.80665;
  std::vector<std::string> notes;     ///< assumptions made in building the model
};

/// Ikeda's hull description from a vessel's sections: strips by the trapezoidal rule over the
/// stations, Cb from the sections, Cm of the station nearest midship, OG = -z_G of the database.
/// Appends a note on what was derived.
[[nodiscard]] IkedaHull ikeda_hull_from_vessel(const hydro::VesselModel& vessel, const hydro::HydroDB& db,
                                               bool sharp_cornered, std::vector<std::string>& notes);

/// Builds the model. `db` must be the database of `vessel` (A44, B44 and C44 are read from it).
/// Throws InputError when the devices cannot be used with this vessel.
[[nodiscard]] VesselRollModel make_vessel_roll_model(const hydro::VesselModel& vessel, const RollDevices& devices,
                                                     const hydro::HydroDB& db);

/// The tank coefficients of a geometry with its duct `duct_depth_below_origin_m` below the
/// body origin (the design waterline), which is the roll axis of the equations of motion.
[[nodiscard]] tank::UTankCoefficients tank_about_origin(tank::UTankGeometry geometry, double duct_depth_below_origin_m,
                                                        double g_m_s2);

/// The sea-state-independent part of the solve: the RAOs without viscous roll damping and tank
/// (x0), and the response to a unit roll moment (u = Z0^{-1} e_roll) per frequency. The roll
/// terms change Z0 only at (roll, roll) by d(w) = i w B_eq - K_t(w), so by Sherman-Morrison
///     x(w) = x0 - u d x0_roll / (1 + d u_roll)
/// exactly: the loop costs O(nw) per iteration instead of one 6x6 solve per frequency.
struct RollBaseResponse {
  RaoSet base;                                 ///< x0 on the database's frequencies and headings
  std::vector<hydro::ComplexVector6> unit_roll;  ///< u per frequency
};
[[nodiscard]] RollBaseResponse roll_base_response(const hydro::HydroDB& db);

struct SeaStateRollOptions {
  StochasticRollOptions loop;   ///< tolerance, iteration cap, relaxation
  double duration_s = 3.0 * 3600.0;  ///< for the tank-saturation check (most probable maximum in it)
};

struct SeaStateRollResult {
  RaoSet raos;                  ///< all headings of the database, linearised for this sea state
  double b44_eq = 0.0;          ///< viscous B_eq used [N m s/rad]
  double b_tau_eq = 0.0;        ///< tank damping used (0 without tank)
  double sigma_roll_rad = 0.0;
  double significant_roll_rad = 0.0;  ///< 2 sigma
  double sigma_roll_velocity_rad_s = 0.0;
  double sigma_tank_angle_rad = 0.0;
  double tank_angle_mpm_rad = 0.0;     ///< most probable maximum over duration_s
  double tank_angle_limit_rad = 0.0;
  int iterations = 0;
  Termination termination = Termination::converged;
  std::string message;
  std::vector<std::string> warnings;   ///< tank saturation, ...
};

/// The loop for one long-crested sea state. `heading_rad` must be one of db.heading_rad (to 1e-6).
/// Throws std::invalid_argument for a heading the database does not have.
[[nodiscard]] SeaStateRollResult sea_state_roll(const hydro::HydroDB& db, const VesselRollModel& model,
                                                const waves::Spectrum& spectrum, double heading_rad,
                                                const SeaStateRollOptions& options = {});

/// The same loop on a precomputed base response (the study stage, study/vessel_responses.cpp, computes it once per vessel).
[[nodiscard]] SeaStateRollResult sea_state_roll(const hydro::HydroDB& db, const RollBaseResponse& base,
                                                const VesselRollModel& model, const waves::Spectrum& spectrum,
                                                double heading_rad, const SeaStateRollOptions& options = {});

/// The linearised RAO set for a given B_eq and b_tau_eq (no loop), by a full 6-DOF solve.
[[nodiscard]] RaoSet linearised_raos(const hydro::HydroDB& db, const VesselRollModel& model, double b44_eq,
                                     double b_tau_eq);
/// The same from the base response (Sherman-Morrison; equal to the full solve to rounding).
[[nodiscard]] RaoSet linearised_raos(const RollBaseResponse& base, const VesselRollModel& model, double b44_eq,
                                     double b_tau_eq);

/// One RAO of MARIN's family: valid for a significant roll amplitude (2 sigma).
struct RollRaoFamilyMember {
  double significant_roll_rad = 0.0;
  double b44_eq = 0.0;
  std::vector<double> roll_rao_rad_per_m;  ///< |RAO_roll| per frequency of the database
};
/// B_eq from sigma_phidot = w_n sigma_phi (narrow-band roll), sigma_phi = significant / 2.
[[nodiscard]] std::vector<RollRaoFamilyMember> roll_rao_family(const hydro::HydroDB& db, const VesselRollModel& model,
                                                               double heading_rad,
                                                               const std::vector<double>& significant_roll_rad);

struct TankTuningBounds {
  double centre_distance_min_m = 0.0, centre_distance_max_m = 0.0;  ///< W
  double fluid_height_min_m = 0.0, fluid_height_max_m = 0.0;        ///< h0
};
struct TankTuningResult {
  tank::UTankGeometry design;
  double significant_roll_rad = 0.0;            ///< with the tuned tank
  double significant_roll_without_tank_rad = 0.0;
  double tank_period_s = 0.0;
  int evaluations = 0;
  std::string message;                          ///< NLopt's outcome in words
};
/// Minimises the significant roll in the sea state over W and h0 within bounds (NLopt, BOBYQA,
/// relative x tolerance 1e-3, at most 200 evaluations), the other tank dimensions as in the
/// model's tank. Objective: significant roll x (1 + 10 max(0, tau_mpm / tau_limit - 1)), i.e.
/// designs whose fluid would overflow or run dry in the sea state (3 h) are penalised. Throws std::invalid_argument without a tank in the model or with empty bounds.
[[nodiscard]] TankTuningResult tune_tank(const hydro::HydroDB& db, const VesselRollModel& model,
                                         const waves::Spectrum& spectrum,
                                         double heading_rad, const TankTuningBounds& bounds);

}  // namespace workability::response::roll
