// VesselModel: what the project knows about a vessel at the design stage, as plain values
// (main dimensions, hull sections, loading, points of interest). Read from a vessel folder by
// hydro::read_vessel (hydro/io/vessel_reader.hpp, format in docs/formats/vessel.md); the
// numerical code (hydro/strip/strip_theory.hpp) takes this value, never a file name.
//
// Body frame (docs/conventions.md): origin on the centre line, at midship (station 10, half-way
// between the perpendiculars) and on the design waterline; x forward, y to port, z up.
// Stations: 0 at the aft perpendicular, 20 at the forward one, x = (station - 10) / 20 * Lpp.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/toml_file.hpp"

namespace workability::hydro {

/// One transverse section (port half; the hull is symmetric about the centre line).
struct HullSection {
  double station = 0.0;  ///< 0 = aft perpendicular, 20 = forward perpendicular
  double x_m = 0.0;      ///< body-frame x of the station [m]
  /// Offsets along the girth from the bottom up to the design waterline: height above the
  /// base line [m] (non-decreasing) and half breadth [m] (>= 0). The first point lies on the
  /// bottom (a half breadth > 0 there is a flat bottom from the centre line out to it), the
  /// last exactly at the design draught. Empty for a station with no immersed section.
  std::vector<double> height_above_keel_m;
  std::vector<double> half_breadth_m;
};

/// A point where motions are reported (crane, moonpool, ...), in the body frame [m].
struct PointOfInterest {
  std::string name;
  double x_m = 0.0;
  double y_m = 0.0;
  double z_m = 0.0;  ///< above the design waterline (negative below it)
};

/// Loading condition. Exactly one of kg_m / gm_m, and of kxx_m / kxx_in_water_m, is set.
struct Loading {
  double displacement_m3 = 0.0;           ///< stated displacement volume, checked against the sections
  double displacement_tolerance = 0.01;   ///< accepted |V_sections / V_stated - 1|
  std::optional<double> kg_m;             ///< centre of gravity above the base line [m]
  std::optional<double> gm_m;             ///< transverse metacentric height [m] (fluid-free)
  /// Roll radius of gyration of the dry ship about the longitudinal axis through G [m].
  std::optional<double> kxx_m;
  /// Roll radius of gyration "in water": sqrt((I44 + A44(w_roll)) / m) about the body-frame
  /// x axis (on the waterline), added inertia included, as MARIN Table 1 gives it [m].
  std::optional<double> kxx_in_water_m;
  double kyy_m = 0.0;  ///< pitch radius of gyration about the transverse axis through G [m]
  double kzz_m = 0.0;  ///< yaw radius of gyration about the vertical axis through G [m]
};

/// Which method turns the sections into hydrodynamics (hydro/vessel_database.hpp).
enum class HydrodynamicMethod {
  strip_theory,  ///< zero-speed strip theory (hydro/strip): fast, for slender ships (L/B > about 6)
  panel_method,  ///< 3-D panel method (hydro/panel): for short or blunt hulls, about 100 x slower
};
[[nodiscard]] const char* to_string(HydrodynamicMethod m);  ///< "strip-theory", "panel-method"
/// Parses "strip-theory" or "panel-method"; std::nullopt for anything else.
/// "strip-theory" or "panel-method"; InputError(file, where) otherwise.
[[nodiscard]] HydrodynamicMethod parse_hydrodynamic_method(const std::string& text, const std::string& file,
                                                           const std::string& where);

struct HydrodynamicsSettings {
  HydrodynamicMethod method = HydrodynamicMethod::strip_theory;
  double panel_size_m = 2.0;  ///< panel method: target panel edge [m]
};

struct VesselModel {
  std::string name;
  std::string folder;  ///< the vessel folder as given to read_vessel (other readers use it)
  double lpp_m = 0.0;
  double breadth_m = 0.0;
  double draught_m = 0.0;
  std::vector<HullSection> sections;  ///< ascending in station, at least two
  Loading loading;
  std::vector<PointOfInterest> points;
  HydrodynamicsSettings hydrodynamics;  ///< [hydrodynamics] of vessel.toml (default: strip theory)
  /// vessel.toml as parsed, for the readers of the tables this struct does not hold (roll
  /// devices, the moonpool): the file is read once per vessel.
  std::shared_ptr<const TomlTable> manifest;
};

/// Body-frame x of a station [m]: x = (station - 10) / 20 * Lpp.
[[nodiscard]] inline double station_to_x(double station, double lpp_m) {
  return (station - 10.0) / 20.0 * lpp_m;
}

}  // namespace workability::hydro
