// A study vessel at a berth (docs/mooring.md, "A moored vessel in a study"): the ship's
// database and berth, its responses simulated on the study's [moored] grid of sea states, and
// the grid as the first sea-state model of the vessel, so that every criterion of the set is
// answered by the time domain.
#pragma once

#include <vector>

#include "core/progress.hpp"
#include "study/study_spec.hpp"
#include "study/vessel_responses.hpp"
#include "workability/criteria.hpp"

namespace workability::study {

/// The Tz grid of a berthed vessel when the study gives none: from the shortest to the longest
/// period the study asks for, in equal steps of at most 1 s.
[[nodiscard]] std::vector<double> default_moored_periods(const std::vector<double>& periods_needed_s);

/// Simulates the grid and puts its model first in `responses.models`; notes what it did.
/// InputError for a criterion the moored model cannot answer (study file, criterion).
void add_berthed_model(const VesselSpec& vessel, const StudySpec& spec, const std::vector<double>& periods_needed_s,
                       const operability::CriteriaSet& set, VesselResponses& responses, const Progress& progress);

}  // namespace workability::study
