// Angles as people read them: radians inside, degrees only in files, reports and notes
// (docs/conventions.md, "Ours").
#pragma once

#include <cmath>
#include <numbers>

namespace workability {

/// Radians to degrees, rounded to 1e-6 deg, so that an angle given in degrees is written as it
/// was given: 150 deg read as 150 pi / 180 comes back as 150, not 150.00000000000003, in CSV
/// cells, folder names and notes.
[[nodiscard]] inline double to_degrees(double rad) { return std::round(rad * 180.0 / std::numbers::pi * 1e6) / 1e6; }

}  // namespace workability
