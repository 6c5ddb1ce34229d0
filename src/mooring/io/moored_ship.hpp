// The ship of a moored run (docs/formats/berth.md): a WAMIT case or a vessel folder, its
// database for the heading asked, and the check that the berth's water is deeper than its keel.
#pragma once

#include <string>
#include <vector>

#include "core/progress.hpp"
#include "hydro/hydro_db.hpp"
#include "mooring/io/berth_reader.hpp"

namespace workability::mooring {

struct MooredShip {
  hydro::HydroDB db;
  std::string source;  ///< for the notes: where the database came from, and its drift
};

/// Exactly one of `wamit_prefix` and `vessel_folder` (InputError "--wamit / --vessel"
/// otherwise). A WAMIT case: its files, the draught from its .gdf where there is one. A vessel
/// folder: strip theory every 0.05 rad/s or the panel method (with its far-field drift) every
/// 0.1 rad/s up to 3.0 rad/s, at `headings_rad`.
[[nodiscard]] MooredShip moored_ship(const std::string& wamit_prefix, const std::string& vessel_folder,
                                     const std::vector<double>& headings_rad,
                                     const Berth& berth, const std::string& berth_file, const Progress& progress);

}  // namespace workability::mooring
