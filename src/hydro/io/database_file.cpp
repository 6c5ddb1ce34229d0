#include "hydro/io/database_file.hpp"

#include "hydro/io/capytaine.hpp"
#include "hydro/io/wamit.hpp"

namespace workability::hydro {

HydroDB load_database(DatabaseFile kind, const std::string& path) {
  return kind == DatabaseFile::wamit ? read_wamit(path) : read_capytaine(path);
}

}  // namespace workability::hydro
