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
  /// content_digest (core/content_digest.hpp) of the vessel's files and of the criteria file:
  /// what a forecast compares to refuse a table built for other inputs.
  std::string vessel_digest, criteria_digest;
  std::vector<std::string> notes;  ///< the vessel's (how its responses were computed)
};
[[nodiscard]] std::string format_table_manifest(const ResponseTable& table, const TableProvenance& provenance);

/// A table read back from its folder (response_table.csv and manifest.toml).
struct StoredTable {
  ResponseTable table;  ///< values SI; checks and notes empty
  TableProvenance provenance;
  std::string folder;
};
/// Reads a table folder written by format_response_table_csv and format_table_manifest.
/// InputError naming the file and field: a missing or malformed manifest key, grid sizes
/// beyond the bounds of response_table.hpp (refused before anything is allocated), a row off
/// the manifest's grid or for a criterion it does not name, a duplicated row, a unit or stop
/// limit that disagrees with the manifest, and an incomplete grid (a criterion has a value in
/// every cell or in none).
[[nodiscard]] StoredTable read_response_table(const std::string& folder);

}  // namespace workability::operability
