// A berthed ship's responses on a grid of sea states (docs/mooring.md, "A moored vessel in a
// study"): time-domain runs at every (heading, Tz, Hs) of the grid, in parallel, on one
// database (each run builds its retardation functions, 14 ms); each criterion's statistic is then
// interpolated between the grid's sea states, so that a study's limiting-Hs search, scatter
// workability and job durations run on a moored ship as on a free-floating one. A few extra
// runs between grid points estimate the interpolation error.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core/progress.hpp"
#include "hydro/hydro_db.hpp"
#include "mooring/io/berth_reader.hpp"
#include "waves/sea_state.hpp"
#include "workability/limiting_hs.hpp"

namespace workability::mooring {

/// Bounds (docs/formats/limits.md): at most 4000 runs per grid.
inline constexpr std::size_t max_grid_runs = 4000;

struct MooredGridRequest {
  std::vector<double> headings_rad;  ///< each the database's within 5 deg
  std::vector<double> tz_s;          ///< ascending; Pierson-Moskowitz, Tp = 1.4049 Tz
  std::vector<double> hs_m;          ///< ascending, > 0
  double duration_s = 1800.0;        ///< the record each sea state is judged on (after a 300 s start-up)
  unsigned seed = 1;
  bool second_order = true;
  std::size_t check_points = 4;      ///< extra runs midway between grid points, per heading
  /// Short-crested about each heading (docs/mooring.md, "Short-crested seas"); the database then
  /// needs the headings the spreading reaches.
  waves::Spreading spreading;
  int threads = 0;
};

/// What the grid keeps of each run.
struct GridValues {
  std::array<double, 6> std{};  ///< each DOF's standard deviation [m, rad]
  double line_utilisation = 0.0;  ///< worst line's max tension / breaking load
  double fender_utilisation = 0.0;  ///< worst fender's max force / rated reaction
};

/// The interpolated against the simulated value of one quantity at a point between grid points.
struct GridCheck {
  double heading_deg = 0.0, tz_s = 0.0, hs_m = 0.0;
  std::string quantity;  ///< surge_std .. yaw_std [m, rad], line_utilisation, fender_utilisation
  int dof = -1;          ///< 0..5 for the standard deviations, -1 the line utilisation, -2 the fender utilisation
  double direct = 0.0, interpolated = 0.0;
};

struct MooredResponseGrid {
  std::vector<double> headings_rad;  ///< as requested (a long-crested run takes the database's nearest, within 5 deg)
  std::vector<double> tz_s, hs_m;
  std::vector<GridValues> values;    ///< [(ih * ntz + it) * nhs + is]
  double rest_line_utilisation = 0.0;  ///< the worst line's pretension over its breaking load, at rest
  double rest_fender_utilisation = 0.0;  ///< the worst fender's force at rest over its rated reaction
  std::vector<GridCheck> checks;
  std::vector<std::string> notes;

  /// The values at a sea state between grid points: linear in Tz; in Hs, the standard
  /// deviations linear on their value per metre of Hs (exact for a linear system; held per metre
  /// below the smallest and above the largest Hs), the line and fender utilisations linear in Hs
  /// from their values at rest (at Hs 0) through the grid's, along the last slope beyond. `extrapolated` is
  /// set above the largest Hs. std::nullopt for a heading not on the grid.
  [[nodiscard]] std::optional<GridValues> at(double heading_rad, double tz_s, double hs_m, bool* extrapolated = nullptr) const;
};

/// Runs the grid. Before any run: InputError for a heading the database lacks (long-crested:
/// none within 5 deg; short-crested: a drawn direction beyond its headings), periods or heights
/// not ascending and positive, more than max_grid_runs runs.
[[nodiscard]] MooredResponseGrid moored_response_grid(const hydro::HydroDB& db, const Berth& berth,
                                                      const MooredGridRequest& request, const Progress& progress);

/// The grid as a sea-state model: it answers every rigid-body motion criterion with statistic
/// significant (2 std), characteristic (2 sqrt(2) std) or rms, line-utilisation (the worst
/// line's max tension over breaking load in the record) and fender-utilisation (the worst
/// fender's max force over its rated reaction), for Pierson-Moskowitz spectra at the
/// grid's headings. A sea state beyond the grid's periods takes the nearest period's
/// responses, and above its largest Hs the responses per metre of Hs held there; each says so
/// in a message (the study's notes count them).
[[nodiscard]] std::shared_ptr<const operability::SeaStateModel> moored_model(std::shared_ptr<const MooredResponseGrid> grid);

/// Checks a criteria set against what moored_model answers: InputError naming the file and
/// criterion otherwise (berth_motion_criteria's rules).
void require_moored_criteria(const operability::CriteriaSet& set);

}  // namespace workability::mooring
