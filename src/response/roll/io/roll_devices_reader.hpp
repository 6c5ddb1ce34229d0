// Reads the roll-damping devices of a vessel folder (docs/formats/roll_damping.md) from
// <folder>/vessel.toml: the tables [bilge_keels], [anti_roll_tank] and [roll_damping], which the
// vessel reader (hydro/io/vessel_reader.hpp) accepts and leaves to this reader. Every table is
// optional; unknown keys are an InputError naming the file and the field.
#pragma once

#include "core/toml_file.hpp"

#include <optional>
#include <string>

#include "hydro/vessel.hpp"
#include "response/roll/roll_damping.hpp"
#include "response/tank/u_tank.hpp"

namespace workability::response::roll {

enum class DampingMethod { ikeda, simplified_ikeda, none };
[[nodiscard]] const char* to_string(DampingMethod m);
/// "ikeda", "simplified-ikeda", "none"; InputError(file, where, ...) otherwise.
[[nodiscard]] DampingMethod parse_damping_method(const std::string& text, const std::string& file,
                                                 const std::string& where);

/// [roll_damping]
struct RollDampingSettings {
  DampingMethod method = DampingMethod::ikeda;  ///< method
  bool sharp_cornered = false;                  ///< sharp_cornered: Ikeda's barge eddy formula
  /// reference_roll_amplitude_deg: amplitude at which the amplitude-dependent parts (friction,
  /// bilge keel pressure distribution) are evaluated when splitting B1 / B2 [rad].
  double reference_roll_amplitude_rad = 5.0 * 3.14159265358979323846 / 180.0;
  double kinematic_viscosity_m2_s = 1.14e-6;    ///< kinematic_viscosity_m2_s
  /// additional_linear_fraction_of_critical: a linear roll damping added to Ikeda's, as a
  /// fraction of critical 2 sqrt(C44 (I44 + A44)) [-], >= 0 (default 0).
  double additional_linear_fraction_of_critical = 0.0;
};

struct RollDevices {
  std::string file;  ///< the vessel.toml read
  std::optional<BilgeKeels> bilge_keels;
  std::optional<tank::UTankGeometry> tank;
  /// Height of the duct centre above the keel [m], as given (converted into the depth below
  /// the roll axis by the caller, who knows the axis).
  double tank_duct_centre_above_keel_m = 0.0;
  RollDampingSettings settings;
};

/// Reads <folder>/vessel.toml. Throws InputError for a bad or unknown field.
[[nodiscard]] RollDevices read_roll_devices(const std::string& folder);
/// The same from vessel.toml already parsed (hydro::VesselModel::manifest).
[[nodiscard]] RollDevices read_roll_devices(const TomlTable& manifest);
/// The vessel's devices, checked to fit its hull: bilge keels no longer than Lpp and lower than
/// a quarter of the breadth, a tank no longer than Lpp and no wider than the breadth.
[[nodiscard]] RollDevices read_roll_devices(const hydro::VesselModel& vessel);

}  // namespace workability::response::roll
