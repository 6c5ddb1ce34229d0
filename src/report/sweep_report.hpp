// A sweep's tables (docs/sweep.md, "Outputs"):
//   sweep_results.csv  long format, one row per site, vessel, heading, start month and method:
//                      mean, P10, P50, P90 of the job's duration [h] and the unresolved tail;
//   sweep_sites.csv    per site and vessel: the heading with the shortest mean duration (the
//                      mean over the start months), its mean, P50 and P90 over the months, and
//                      the month with the longest P90;
//   sweep_errors.csv   the sites that failed, with their one-line reason;
//   sweep_operation_results.csv  with the study's [operation]: one row per site, vessel, start
//                      month and method: mean, P10, P50, P90 of the completed operations [h],
//                      the failed and unresolved shares [%] and each weather-limited step's Hs
//                      limit at the site [m].
#pragma once

#include <string>

#include "core/csv.hpp"
#include "core/output_folder.hpp"
#include "study/sweep.hpp"

namespace workability::report {

[[nodiscard]] std::string format_sweep_results(const study::SweepResult& r, csv::Precision precision);
[[nodiscard]] std::string format_sweep_sites(const study::SweepResult& r, csv::Precision precision);
[[nodiscard]] std::string format_sweep_errors(const study::SweepResult& r);
[[nodiscard]] std::string format_sweep_operation_results(const study::SweepSpec& spec, const study::SweepResult& r,
                                                         csv::Precision precision);

/// Stages every table of the sweep and its notes in `out` (the single-process and the MPI
/// runs write the same folder through this).
void add_sweep_tables(const study::SweepSpec& spec, const study::SweepResult& r, OutputFolder& out, csv::Precision precision);

}  // namespace workability::report
