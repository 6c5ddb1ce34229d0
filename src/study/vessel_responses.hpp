// A study vessel's responses: linear RAOs at the study's headings, its named points, and the
// sea-state-dependent parts when the vessel folder has them (nonlinear roll damping and a
// U-tank through the stochastic linearisation; the moonpool water column).
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "hydro/hydro_db.hpp"
#include "response/rao_set.hpp"
#include "study/study_spec.hpp"
#include "workability/limiting_hs.hpp"

namespace workability::study {

struct VesselResponses {
  std::string name;
  /// The hydrodynamic database the RAOs were solved from (vessel folders and WAMIT runs;
  /// empty for a RAO file).
  std::shared_ptr<const hydro::HydroDB> database;
  response::RaoSet raos;  ///< linear RAOs (roll linearised at the reference amplitude if devices exist)
  std::vector<std::pair<std::string, Eigen::Vector3d>> points;
  operability::SeaStateRaos sea_state_raos;  ///< empty: the RAOs do not depend on the sea state
  /// Responses outside the RAOs that depend on the sea state (the moonpool water column).
  operability::SeaStateModels models;
  std::vector<std::string> notes;            ///< what was computed and assumed, for notes.txt
};

/// Frequencies used for vessels computed from their folders [rad/s].
[[nodiscard]] std::vector<double> study_frequencies();

/// Headings 0, 15, ..., 180 deg [rad]: those a spread sea is integrated over, and those of a
/// vessel computed from its folder when none are asked for.
[[nodiscard]] std::vector<double> default_headings();

/// Builds the responses of one vessel for the given wave headings [rad]. `for_spreading`
/// adds the 0..180 deg headings a spread sea needs.
[[nodiscard]] VesselResponses vessel_responses(const VesselSpec& spec, const std::vector<double>& heading_rad,
                                               bool for_spreading);

}  // namespace workability::study
