// Moonpool: the description of one moonpool (a vertical well through the hull, open at the
// keel) as the water-column model needs it, and the closed forms that follow from it.
//
//   Moonpool                  value type: shape and size, position, keel-opening draught,
//                             damping, optional user coefficients (docs/formats/moonpool.md)
//   validate(Moonpool)        messages naming field, value and rule; empty when valid
//   opening_area_m2()         A (circle pi D^2/4, rectangle L B)
//   column_added_mass_kg()    a_h = rho A kappa sqrt(A) unless the user gives added_mass_kg
//   piston_natural_period_s() T0 = 2 pi sqrt((T + a_h / (rho A)) / g); with the default added
//                             mass this is T0 = 2 pi sqrt((T + kappa sqrt(A)) / g) (Fukuda 1977;
//                             Aalbers 1984; DNV-RP-H103 section 7)
//   moonpool_position_m()     (x, y) of the moonpool centre in the body frame from station
//                             (0 = AP, 20 = FP; origin midship) and offset (+ to port)
//
// What is relative motion: h is the elevation of the water surface in the moonpool RELATIVE
// TO THE SHIP (measured on the moonpool wall), positive up. The absolute elevation of the
// surface is z + h, with z the ship's vertical motion at the moonpool. The MARIN criterion
// (2.5 m single amplitude in 1000 oscillations) is a criterion on h.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace workability::response::moonpool {

enum class MoonpoolShape { circular, rectangular };
[[nodiscard]] const char* to_string(MoonpoolShape shape);
/// Parses "circular" or "rectangular"; std::nullopt otherwise.
[[nodiscard]] std::optional<MoonpoolShape> parse_moonpool_shape(const std::string& text);

struct Moonpool {
  MoonpoolShape shape = MoonpoolShape::circular;
  /// Circular: diameter [m], > 0. Unused for a rectangular moonpool.
  double diameter_m = 0.0;
  /// Rectangular: fore-aft length and transverse breadth [m], > 0. Unused when circular.
  double length_m = 0.0;
  double breadth_m = 0.0;

  /// Position of the moonpool centre: station (0 = aft perpendicular, 20 = forward
  /// perpendicular, fractions allowed, 0..20) and transverse offset [m], + to port (body y).
  double station = 10.0;
  double offset_m = 0.0;

  /// Draught of the keel opening below the still waterline [m], > 0: the length of the
  /// water column at rest.
  double keel_draught_m = 0.0;

  /// Added-mass length factor kappa in a_h = rho A kappa sqrt(A), 0.3..0.7. Default 0.46:
  /// inside the 0.41 (Fukuda 1977, circular wells) .. 0.48 range that docs/method.md quotes;
  /// the value DNV-RP-H103 (2011) section 7 uses for the piston mode of a moonpool.
  double kappa = 0.46;
  /// Optional added mass of the column [kg] (from a database or a model test); replaces the
  /// kappa formula when given. > 0.
  std::optional<double> added_mass_kg;

  /// Quadratic loss coefficient C of the keel opening, >= 0: damping force
  /// b2 h'|h'| with b2 = rho A C / 2 (pressure loss 0.5 rho C v^2 over the opening).
  /// Default 0.75: the mean of the sharp-edged entrance loss (0.5) and the free-jet exit loss
  /// (1.0) of an orifice (Idelchik, Handbook of Hydraulic Resistance), for a smooth-walled
  /// moonpool without damping devices (Aalbers 1984 found the column damping of such wells
  /// to be mainly this quadratic keel-opening loss). Calibrate against model tests if known.
  double quadratic_loss_coefficient = 0.75;
  /// Optional linear damping as a fraction of critical, b1 = 2 zeta sqrt(m c), >= 0, < 1
  /// (radiation damping of the piston mode; small for a moonpool in a ship). Default 0.
  double linear_damping_ratio = 0.0;
};

/// Messages "field = value violates rule"; empty when the moonpool is valid.
[[nodiscard]] std::vector<std::string> validate(const Moonpool& moonpool);

/// Area of the keel opening A [m^2] (the column has constant section).
[[nodiscard]] double opening_area_m2(const Moonpool& moonpool);
/// Added mass of the column a_h [kg]: added_mass_kg when given, else rho A kappa sqrt(A).
[[nodiscard]] double column_added_mass_kg(const Moonpool& moonpool, double rho_kg_m3);
/// Undamped piston-mode natural period T0 = 2 pi sqrt((rho A T + a_h) / (rho g A)) [s].
[[nodiscard]] double piston_natural_period_s(const Moonpool& moonpool, double rho_kg_m3, double g_m_s2);

/// (x, y) of the moonpool centre in the body frame of docs/formats/vessel.md (origin midship,
/// on the centre line and the waterline) [m]: x = (station - 10) / 20 * Lpp
/// (hydro::station_to_x), y = offset_m.
[[nodiscard]] Eigen::Vector2d moonpool_position_m(const Moonpool& moonpool, double lpp_m);

}  // namespace workability::response::moonpool
