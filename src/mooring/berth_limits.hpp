// Limiting sea states of a ship at its berth (docs/mooring.md, "Limits at a berth"): per
// heading and zero-crossing period, the largest Hs at which every berth criterion holds over a simulated
// record, by bisection on Hs with the same random phases (so that the record changes only
// through Hs). Written as a limiting_hs.csv (docs/formats/study.md), which the job engine and
// operations read as they read a vessel's, so that berth downtime follows from a climate.
#pragma once

#include <string>
#include <vector>

#include "hydro/hydro_db.hpp"
#include "mooring/io/berth_reader.hpp"
#include "waves/sea_state.hpp"
#include "waves/statistics.hpp"

namespace workability::mooring {

/// A motion criterion of a berthed ship (the Sea21 table, docs/mooring.md, "Limits at a
/// berth"): a statistic of one DOF's record, significant (2 std), characteristic (2 sqrt(2) std)
/// or rms (std).
struct MotionCriterion {
  std::string name;
  int dof = 0;  ///< 0 surge .. 5 yaw
  waves::Statistic statistic = waves::Statistic::characteristic;
  double limit = 0.0;  ///< SI: m, rad
};

/// Criteria; a limit of 0 is not checked.
struct BerthCriteria {
  double max_surge_peak_to_peak_m = 0.0;
  double max_sway_peak_to_peak_m = 0.0;
  double max_line_utilisation = 0.0;  ///< max tension / breaking load, worst line
  double max_fender_force_kn = 0.0;   ///< worst fender
  double max_fender_utilisation = 0.0;  ///< max force / rated reaction, worst fender
  std::vector<MotionCriterion> motions;
};

/// Bounds (docs/formats/limits.md): at most 36 headings and 50 periods.
inline constexpr std::size_t max_berth_headings = 36;

struct BerthLimitRequest {
  std::vector<double> tz_s;          ///< ascending, > 0; Pierson-Moskowitz with Tp = 1.4049 Tz
  std::vector<double> headings_rad;  ///< wave propagation directions, 1 to 36
  double duration_s = 3600.0;    ///< the record each criterion is judged on
  unsigned seed = 1;
  bool second_order = true;
  double hs_max_m = 8.0;         ///< the search's upper end; a criterion still held there is "capped"
  double tolerance_m = 0.02;     ///< bisection to this Hs
  /// Also find the limit midway between neighbouring periods and compare it with the linear
  /// interpolation the job engine makes there: the grid's interpolation error.
  bool check_interpolation = false;
  waves::Spreading spreading;    ///< short-crested about each heading (docs/mooring.md, "Short-crested seas")
  int threads = 0;               ///< over headings and periods
};

struct BerthLimitCell {
  double heading_deg = 0.0;           ///< the database's heading used
  double tz_s = 0.0;
  std::vector<double> limiting_hs_m;  ///< per criterion, in the order of criterion_names
  std::vector<bool> capped;           ///< held at hs_max_m
  double all_hs_m = 0.0;              ///< the smallest: the set's limit
  std::string governing;
};

/// The set's limit midway between two periods: found directly and interpolated linearly in Tz
/// between its neighbours.
struct InterpolationCheck {
  double heading_deg = 0.0, tz_s = 0.0;
  double direct_hs_m = 0.0, interpolated_hs_m = 0.0;
};

struct BerthLimits {
  std::vector<std::string> criterion_names;  ///< surge_peak_to_peak, sway_peak_to_peak, line_utilisation, fender_force, fender_utilisation, then the motions' names (those checked)
  std::vector<BerthLimitCell> cells;         ///< heading by heading, periods ascending within each
  std::vector<double> headings_deg;          ///< in the request's order: the database's nearest (long-crested) or as asked (short-crested)
  std::vector<InterpolationCheck> checks;    ///< with check_interpolation
};

/// InputError (file "criteria") when no criterion is given, (file "--tz") for periods that
/// are not ascending and positive, (file "--heading-deg") for no heading, more than 36, or one
/// the database does not have within 5 deg.
[[nodiscard]] BerthLimits berth_limiting_hs(const hydro::HydroDB& db, const Berth& berth, const BerthCriteria& criteria,
                                            const BerthLimitRequest& request);

/// As limiting_hs.csv: heading_deg, tz_s, criterion, limiting_hs_m, resume_limiting_hs_m (the
/// same: a berth has no separate resume limit), status (ok or capped), governing_criterion.
[[nodiscard]] std::string format_berth_limiting_hs_csv(const BerthLimits& limits);

/// interpolation_check.csv: heading_deg, tz_s, direct_limiting_hs_m, interpolated_limiting_hs_m,
/// difference_m (interpolated - direct).
[[nodiscard]] std::string format_interpolation_check_csv(const BerthLimits& limits);

}  // namespace workability::mooring
