// How the vessel's heading relative to the waves is chosen during a job (docs/method.md,
// "Heading policy"):
//   fixed       the relative heading is one of the study's headings, kept for the whole job
//               (one result per heading; over the heading distribution, a heading drawn at the
//               start and kept);
//   best        the vessel may turn: a sea state is workable when any of the study's headings
//               is (typical of a DP vessel heading into the weather), so the limit is the upper
//               envelope of the headings' limits;
//   geographic  the vessel keeps a heading over ground (e.g. along a pipeline): the relative
//               heading follows each step's wave direction, and so does the limit.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "climate/series/time_series.hpp"
#include "workability/job_limits.hpp"
#include "workability/limiting_hs.hpp"

namespace workability::operability {

enum class HeadingPolicy { fixed, best, geographic };
[[nodiscard]] const char* to_string(HeadingPolicy p);
/// "fixed", "best" or "geographic"; InputError(file, where) otherwise.
[[nodiscard]] HeadingPolicy parse_heading_policy(const std::string& text, const std::string& file, const std::string& where);

/// The best-heading limits: a table with one heading (heading_rad NaN: no single heading) whose
/// cells at each period are those of the heading with the highest set stop limit there (for the
/// stop limits) and of the heading with the highest set resume limit (for the resume limits).
/// So its set limits are the maxima over the headings, at least each heading's own.
struct BestHeadingLimits {
  LimitTable table;
  std::vector<std::size_t> stop_heading;  ///< per period: the heading index that gives the stop limit
};
[[nodiscard]] BestHeadingLimits best_heading_limits(const LimitTable& table);

/// Share of the scatter's workable probability that each heading governs under `best`: per Tz
/// column the probability of the workable cells (their whole Hs class under the best limit)
/// goes to the heading giving the stop limit there. Sums to 1 over the headings (0 when nothing
/// is workable). `best` from best_heading_limits of a table on the scatter's Tz centres.
[[nodiscard]] std::vector<double> best_heading_shares(const BestHeadingLimits& best, std::size_t heading_count,
                                                      const climate::ScatterDiagram& scatter);

/// The wave heading relative to the bow [rad] in the convention of docs/conventions.md (the
/// propagation direction from the bow, 180 deg head seas, 90 deg waves from starboard) of waves
/// coming from `wave_from_deg_true` for a vessel heading `vessel_heading_deg_true` (both compass
/// degrees, clockwise from north), folded to 0..180 deg: port and starboard are taken alike.
[[nodiscard]] double relative_wave_heading_rad(double wave_from_deg_true, double vessel_heading_deg_true);

/// Per step: the set's stop and resume limits at the step's Tz and at its relative heading
/// (relative_wave_heading_rad of its direction), linear in Tz as step_limits and linear in
/// heading between the table's headings, which must span the relative headings that occur (an
/// InputError naming `table_source` otherwise). NaN where the step has no Tz or no direction.
struct GeographicStepLimits {
  StepLimits limits;
  std::vector<double> relative_heading_rad;  ///< per step; NaN without a direction
};
[[nodiscard]] GeographicStepLimits geographic_step_limits(const LimitTable& table, const climate::series::TimeSeries& series,
                                                          double vessel_heading_deg_true, const std::string& table_source);

}  // namespace workability::operability
