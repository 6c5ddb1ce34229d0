// A study: vessels, criteria, headings, climates and a job, run through the whole chain
// Read from reports/<name>.toml (docs/formats/study.md).
#pragma once


#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hydro/vessel.hpp"
#include "jobs/job_cost.hpp"
#include "jobs/job_model.hpp"
#include "operations/operation.hpp"
#include "operations/operation_runs.hpp"
#include "jobs/job_runs.hpp"
#include "workability/heading_policy.hpp"
#include "workability/limiting_hs.hpp"

namespace workability::study {

/// Where a vessel's responses come from.
enum class VesselSource {
  vessel_folder,  ///< vessels/<name>/: its hydrodynamics (strip theory or the panel method) + equations of motion (+ devices)
  raos_csv,       ///< a RAO file in the project's CSV format
  wamit,          ///< a WAMIT run (prefix: .1 .3 .hst .frc) solved with our equations of motion
  capytaine,      ///< a Capytaine NetCDF database solved with our equations of motion
};

struct VesselSpec {
  std::string name;          ///< for reports
  VesselSource source = VesselSource::vessel_folder;
  std::string path;          ///< folder, file or prefix (resolved relative to the study file)
  std::string points_from;   ///< optional vessel folder giving named points for RAO/WAMIT sources
  /// Vessel folders: overrides the folder's [hydrodynamics] method (study key `hydrodynamics`).
  std::optional<hydro::HydrodynamicMethod> hydrodynamics;
  /// Vessel folders solved by the panel method: the site's water depth [m] (study key
  /// water_depth_m; docs/panel_method.md, "Finite water depth"); empty: deep water.
  std::optional<double> water_depth_m;
  /// Where the depth came from, for messages ("--water-depth", or the study file and field).
  std::string water_depth_source;
  /// How the heading is chosen during the job (study key heading_policy, or the vessel's own).
  operability::HeadingPolicy heading_policy = operability::HeadingPolicy::fixed;
  /// For the geographic policy: the vessel's heading over ground [deg true, clockwise from north].
  std::optional<double> vessel_heading_deg_true;
  /// [vessel.cost]: the job's cost (docs/formats/study.md, "Costs"); empty: no cost columns.
  std::optional<jobs::CostRates> cost;
  /// Vessel folders with thrusters: the power case of their DP criteria (study key
  /// dp_power_case, a name in each thruster's power_case_kw); empty: power_kw.
  std::optional<std::string> dp_power_case;
  /// A berth file (docs/formats/berth.md): the vessel is a ship at that berth, its responses
  /// from time-domain runs on the study's [moored] grid (docs/mooring.md, "A moored vessel in
  /// a study"); empty: a free-floating vessel.
  std::string berth;
};

/// [moored]: the grid of sea states on which a berthed vessel's responses are simulated.
struct MooredGridSpec {
  std::vector<double> tz_s;  ///< empty: from the study's shortest to its longest period, every 1 s at most
  std::vector<double> hs_m{0.25, 0.5, 1.0, 1.5, 2.0, 3.0};
  double duration_h = 1.0;
  unsigned seed = 1;
  bool second_order = true;
  std::size_t check_points = 4;
};

/// What the study ranks its vessels by (study key rank_by): the mean or P90 of the job's
/// duration or cost under each vessel's heading policy.
enum class RankBy { mean_duration, p90_duration, mean_cost, p90_cost };
[[nodiscard]] const char* to_string(RankBy r);
[[nodiscard]] bool ranks_by_cost(RankBy r);

/// The study's job (docs/formats/study.md, "[job]"), parsed and checked when the study is read.
struct JobSpec {
  jobs::JobModel model;             ///< work_h and penalty; the workable states come from each vessel's limit
  std::vector<jobs::JobMethod> methods{jobs::JobMethod::exact};  ///< exact, monte-carlo, both, replay, exact+replay
  std::vector<unsigned> start_months;  ///< 1..12; empty: the stationary chain (and all replay starts)
  std::size_t realisations = 100'000;
  std::uint64_t seed = 1;
};

/// [operation]: an operation made of steps (docs/formats/operation.md) run for every vessel,
/// steps with limit_from = "vessel" taking that vessel's limits.
struct OperationSpec {
  std::string file;                   ///< the operation file
  operations::Operation operation;    ///< as read (vessel limits unresolved)
  std::string climate;                ///< climate folder with a chain
  std::vector<operations::OperationMethod> methods{operations::OperationMethod::exact};
  std::vector<unsigned> start_months;
  std::size_t realisations = 100'000;
  std::uint64_t seed = 1;
};

struct StudySpec {
  std::string name;
  std::string description;
  std::string file;                   ///< the study file
  std::vector<VesselSpec> vessels;
  std::string criteria_file;
  std::vector<double> heading_rad;    ///< wave direction relative to the bow (180 deg head seas)
  std::vector<double> heading_weight; ///< probability of each heading, sums to one
  operability::LimitOptions limits;
  std::string scatter_climate;        ///< climate folder with a scatter diagram (workability %)
  std::string job_climate;            ///< climate folder with a chain (job durations)
  JobSpec job;
  std::optional<OperationSpec> operation;
  std::string default_out;            ///< reports/out/<name> beside the study file
  RankBy rank_by = RankBy::p90_duration;  ///< default: P90 cost when every vessel has costs
  std::string currency = "EUR";       ///< the unit of every cost (a label; no conversion)
  MooredGridSpec moored;              ///< for vessels with a berth
};

[[nodiscard]] StudySpec read_study(const std::string& path);

}  // namespace workability::study
