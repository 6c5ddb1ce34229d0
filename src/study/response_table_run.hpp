// A vessel's response table (docs/response_table.md): its responses as a study computes them
// (study/vessel_responses.hpp: strip theory or the panel method, roll with its devices per sea
// state, the moonpool), its criteria with their points resolved, then every criterion's value on
// a grid of sea states.
#pragma once

#include <string>
#include <vector>

#include "core/progress.hpp"
#include "study/study_spec.hpp"
#include "workability/io/response_table_csv.hpp"
#include "workability/response_table.hpp"

namespace workability::study {

struct ResponseTableRequest {
  VesselSpec vessel;                     ///< a vessel folder, RAO file or WAMIT/Capytaine database
  std::string criteria_file;
  std::vector<double> heading_rad;       ///< ascending
  std::vector<double> period_s;          ///< ascending; options.period_kind says which period
  std::vector<double> hs_m;              ///< ascending, > 0
  operability::LimitOptions options;     ///< the spectrum (shape, gamma, period kind)
  std::size_t check_points = 4;
  int threads = 0;
  /// A berthed ship (vessel.berth set): the length of each time-domain run of its grid [h]
  /// (docs/mooring.md, "A moored vessel in a study"); the grid is the table's.
  double moored_duration_h = 1.0;
};

struct ResponseTableRun {
  operability::ResponseTable table;
  operability::TableProvenance provenance;
};

/// The content digest (core/content_digest.hpp) of what a vessel's responses are computed from:
/// its folder, RAO file or database files, and its berth file when it has one.
[[nodiscard]] std::string vessel_digest(const VesselSpec& vessel);

/// InputError for the vessel's and the criteria's files as their readers say, and for grids the
/// table refuses (response_table.hpp).
[[nodiscard]] ResponseTableRun build_response_table(const ResponseTableRequest& request, const Progress& progress);

}  // namespace workability::study
