// Reader of a difference-frequency QTF file (docs/formats/qtf.md): a CSV table of
// heading_deg, omega_1_rad_s, omega_2_rad_s, dof, re, im [N/m^2 or N m/m^2].
#pragma once

#include <string>

#include "mooring/qtf.hpp"

namespace workability::mooring {

/// Reads and checks a QTF file. InputError naming the file and, where it applies, the line and
/// column for: a missing column, an unknown DOF, a frequency or heading outside its range, a
/// grid that is not complete (every omega_1 >= omega_2 of the grid for every heading and DOF
/// given), a pair given twice that disagrees with its conjugate, a diagonal that is not real,
/// more frequencies or headings than the bounds.
[[nodiscard]] Qtf read_qtf(const std::string& path);

}  // namespace workability::mooring
