// Reader of a berth file (docs/formats/berth.md): the water depth, the mooring lines and the
// fenders of a ship at a quay or on its anchors, in SI except where a key's name says kN.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "mooring/lines.hpp"
#include "mooring/long_waves.hpp"

namespace workability::mooring {

/// Bounds (docs/formats/limits.md).
inline constexpr std::size_t max_berth_lines = 64;
inline constexpr std::size_t max_berth_fenders = 64;
inline constexpr std::size_t max_curve_points = 200;
inline constexpr std::size_t max_long_wave_components = 2000;

struct Berth {
  std::string name;
  std::string file;  ///< where it was read from (for messages); empty for a berth built in code
  double water_depth_m = 0.0;
  std::vector<MooringLine> lines;
  std::vector<Fender> fenders;
  /// The bound long waves of the wind sea in this depth, with the second-order force
  /// (docs/mooring.md, "Long waves"); `bound_long_waves = false` in the file leaves them out.
  bool bound_long_waves = true;
  /// Free long waves at the berth ([long_waves]: a harbour model's or model tests' spectrum).
  std::optional<LongWaveSpectrum> long_waves;
};

/// Reads and checks a berth file. InputError naming the file and field, among others, for: a line of zero
/// (or negative) length, EA <= 0 without a load-extension curve, a curve that does not start
/// at 0 or decreases, a fender curve that is not monotone, a zero normal, a name that is not
/// 1..64 of A-Z a-z 0-9 . _ - or appears twice, more lines or fenders than the bounds.
[[nodiscard]] Berth read_berth(const std::string& path);

/// InputError (the berth file, field water_depth_m) when the water is not deeper than the
/// ship's keel (its draught) [m].
void require_water_under_keel(const Berth& berth, const std::string& berth_file, double draught_m);

}  // namespace workability::mooring
