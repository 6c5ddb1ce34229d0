// Reading a moonpool from a vessel manifest: the optional [moonpool] table of vessel.toml
// (docs/formats/moonpool.md). Bad data becomes one InputError naming the file and the field
// ("vessel.toml: field moonpool.diameter_m: Moonpool::diameter_m = -1 violates ...").
#pragma once

#include <optional>
#include <string>

#include "core/toml_file.hpp"
#include "hydro/vessel.hpp"
#include "response/moonpool/moonpool.hpp"
#include "response/moonpool/moonpool_response.hpp"

namespace workability::response::moonpool {

/// Reads a [moonpool] table (the table itself, not its parent). keel_draught_m defaults to
/// `default_keel_draught_m` (the vessel's draught) when the table does not give it.
[[nodiscard]] Moonpool read_moonpool_table(const TomlTable& table,
                                           std::optional<double> default_keel_draught_m = std::nullopt);

/// The [moonpool] table of a manifest, or std::nullopt when the manifest has none.
[[nodiscard]] std::optional<Moonpool> read_moonpool(const TomlTable& manifest,
                                                    std::optional<double> default_keel_draught_m = std::nullopt);

/// The vessel's [moonpool] (keel opening at the vessel's draught unless given), checked to lie
/// inside the hull: within the length, within the local breadth at its station and opening no
/// deeper than the keel. InputError naming vessel.toml and the field otherwise.
[[nodiscard]] std::optional<Moonpool> read_moonpool(const hydro::VesselModel& vessel);

/// OUT/moonpool_response.csv (docs/formats/moonpool.md): one row per amplitude level, period
/// and heading, periods ascending within a heading:
///   period_s, omega_rad_s, heading_deg, amplitude_m, relative_motion_rao_m_per_m, phase_deg,
///   ship_vertical_rao_m_per_m, max_relative_motion_m, periods_simulated, method
/// method = "time_domain" or "describing_function" (the time domain was not periodic or the
/// column emptied; the equivalent-linear value is given instead).
[[nodiscard]] std::string format_moonpool_response_csv(const MoonpoolResponse& response);

}  // namespace workability::response::moonpool
