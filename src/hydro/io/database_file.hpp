// A hydrodynamic database read from files, whichever solver wrote them: the one place that knows
// the file kinds, used by `raos`, `moonpool` and the study alike.
#pragma once

#include <string>

#include "hydro/hydro_db.hpp"

namespace workability::hydro {

enum class DatabaseFile {
  wamit,      ///< a WAMIT run: PREFIX.1 .3 .hst .frc (hydro/io/wamit.hpp)
  capytaine,  ///< a Capytaine NetCDF file (hydro/io/capytaine.hpp)
};

/// Reads the database; InputError naming the file on bad input.
[[nodiscard]] HydroDB load_database(DatabaseFile kind, const std::string& path);

}  // namespace workability::hydro
