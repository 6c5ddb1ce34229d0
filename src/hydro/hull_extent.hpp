// Where the hull is, for checks that a device placed in it (bilge keels, a moonpool, a tank)
// fits: the largest half breadth of the immersed sections at a station, interpolated linearly
// in station between the given sections (docs/formats/vessel.md).
#pragma once

#include "hydro/vessel.hpp"

namespace workability::hydro {

/// Largest half breadth [m] of the immersed hull at `station` (0 = AP, 20 = FP); 0 outside the
/// sections' span.
[[nodiscard]] double max_half_breadth_at(const VesselModel& vessel, double station);

}  // namespace workability::hydro
