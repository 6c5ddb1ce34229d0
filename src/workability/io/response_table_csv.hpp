// A response table as files (docs/response_table.md, "Files"):
//   response_table.csv      heading_deg, tz_s or tp_s, hs_m, criterion, value, unit, stop_limit,
//                           utilisation (value / stop_limit): one row per sea state and criterion,
//                           values in the criteria file's units ("not evaluated" rows left out);
//   interpolation_check.csv the checks midway between grid points;
//   manifest.toml           what the table was built from and with: the version, the vessel and
//                           criteria files, the spectrum, the grid, the notes.
#pragma once

#include <string>
#include <vector>

#include "workability/response_table.hpp"

namespace workability::operability {

[[nodiscard]] std::string format_response_table_csv(const ResponseTable& table);
[[nodiscard]] std::string format_table_checks_csv(const ResponseTable& table);

/// Where the table came from, for its manifest.
struct TableProvenance {
  std::string vessel;         ///< the vessel folder or RAO file
  std::string criteria_file;
  std::vector<std::string> notes;  ///< the vessel's (how its responses were computed)
};
[[nodiscard]] std::string format_table_manifest(const ResponseTable& table, const TableProvenance& provenance);

}  // namespace workability::operability
