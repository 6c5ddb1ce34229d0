// A study: vessels, criteria, headings, climates and a job, run through the whole chain
// Read from reports/<name>.toml (docs/formats/study.md).
#pragma once


#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hydro/vessel.hpp"
#include "jobs/job_model.hpp"
#include "jobs/job_runs.hpp"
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
};

/// The study's job (docs/formats/study.md, "[job]"), parsed and checked when the study is read.
struct JobSpec {
  jobs::JobModel model;             ///< work_h and penalty; the workable states come from each vessel's limit
  std::vector<jobs::JobMethod> methods{jobs::JobMethod::exact};  ///< exact, monte-carlo, both, replay, exact+replay
  std::vector<unsigned> start_months;  ///< 1..12; empty: the stationary chain (and all replay starts)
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
  std::string default_out;            ///< reports/out/<name> beside the study file
};

[[nodiscard]] StudySpec read_study(const std::string& path);

}  // namespace workability::study
