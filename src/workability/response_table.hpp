// Look-up tables of every criterion's characteristic value on a grid of sea states (heading x
// period x Hs), built in advance so that a forecast needs only interpolation
// (docs/response_table.md). The values come from CriterionStatistics, by the route the limit
// search takes: sea-state models (the moonpool, a berthed ship's grid), the sea state's own
// RAOs (roll with its nonlinear damping and the anti-roll tank), or the linear RAOs.
//
// Interpolation between grid points: linear in heading and in period; in Hs, linear in the
// value per metre of Hs (exact for a linear response, whose value is proportional to Hs), held
// per metre below the smallest Hs. Nothing is extrapolated: a sea state outside the grid's
// headings, periods or above its largest Hs has no value (at() returns std::nullopt), and the
// caller says so. A few sea states midway between grid points are also evaluated directly:
// the table's interpolation error, reported with it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "workability/limiting_hs.hpp"

namespace workability::operability {

/// Bounds (docs/formats/limits.md): at most 36 headings, 60 periods, 60 heights and 200,000
/// values (cells x criteria).
inline constexpr std::size_t max_table_headings = 36, max_table_periods = 60, max_table_heights = 60;
inline constexpr std::size_t max_table_values = 200'000;

/// The interpolated against the directly evaluated value of one criterion at a sea state
/// between grid points.
struct TableCheck {
  std::string criterion;
  double heading_rad = 0.0, period_s = 0.0, hs_m = 0.0;
  double direct = 0.0, interpolated = 0.0;  ///< SI
  double stop_limit = 0.0;                  ///< SI, for context (the error is reported relative to direct)
};

struct ResponseTable {
  std::vector<double> heading_rad;   ///< ascending
  std::vector<double> period_s;      ///< ascending; meaning: period_kind
  std::vector<double> hs_m;          ///< ascending, > 0
  waves::PeriodKind period_kind = waves::PeriodKind::tz;
  waves::SpectrumShape shape = waves::SpectrumShape::pierson_moskowitz;
  double gamma = 3.3;
  std::vector<std::string> criteria;  ///< names, in the set's order
  std::vector<std::string> units;     ///< the criteria file's units
  std::vector<double> unit_to_si;
  std::vector<double> stop_limit;     ///< SI
  /// Values [SI], NaN where a criterion is not evaluated; [((ih * np + ip) * nhs + is) * nc + ic].
  std::vector<double> value;
  std::vector<TableCheck> checks;
  std::vector<std::string> notes;

  [[nodiscard]] std::size_t index(std::size_t ih, std::size_t ip, std::size_t is, std::size_t ic) const {
    return ((ih * period_s.size() + ip) * hs_m.size() + is) * criteria.size() + ic;
  }
  /// Criterion ic's value [SI] at a sea state, interpolated (see above); std::nullopt outside
  /// the grid or where the criterion is not evaluated.
  [[nodiscard]] std::optional<double> at(std::size_t ic, double heading_rad, double period_s, double hs_m) const;
};

/// The values of a grid axis at which the `check_points` checks lie: midway between neighbours,
/// spread over the axis in turn (the grid's value when it has one). A vessel whose responses
/// are solved per heading needs the check headings too.
[[nodiscard]] std::vector<double> check_axis(const std::vector<double>& axis, std::size_t check_points);

/// Builds the table on `statistics`' headings and periods and the heights `hs_m` (ascending,
/// > 0), in parallel over the (heading, period) cells on `threads` threads (0: all cores), with
/// `check_points` direct evaluations between grid points per heading. InputError (field named)
/// for heights not ascending or positive and for grids beyond the bounds above.
[[nodiscard]] ResponseTable response_table(const CriterionStatistics& statistics, const std::vector<double>& hs_m,
                                           std::size_t check_points = 4, int threads = 0);

}  // namespace workability::operability
