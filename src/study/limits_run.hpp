// `workability limits` as a stage: one vessel's limiting Hs and its workability on one scatter
// diagram, with the same care as a study (study/run_study.hpp): the scatter's Hs label
// convention read from the data, the energy outside the RAOs noted, and notes that name the
// headings, the interpolation between RAO headings, the spectrum and each criterion's statistic
// (docs/formats/limits.md, "The scatter diagram's Hs labels"). The CLI only parses and prints.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "climate/climate.hpp"
#include "core/progress.hpp"
#include "study/study_spec.hpp"
#include "workability/criteria.hpp"
#include "workability/limiting_hs.hpp"

namespace workability::study {

struct LimitsSpec {
  VesselSpec vessel;
  std::string criteria_file;
  /// A climate folder (its climate.toml states the Hs labels) or a scatter CSV.
  std::string scatter;
  std::optional<std::string> hs_labels;  ///< --hs-labels; only for a CSV that states no convention
  std::string spectrum = "pierson-moskowitz";
  std::optional<double> gamma;           ///< --gamma; JONSWAP only (3.3 when not given)
  std::vector<double> heading_rad;
};

struct LimitsResult {
  std::string scatter_name;  ///< the climate's name, or the CSV's path
  operability::CriteriaSet criteria;
  operability::LimitOptions options;
  operability::LimitTable table;  ///< periods: the scatter's Tz centres
  /// [criterion index, or criteria.size() for the set][heading] workability [-]
  std::vector<std::vector<double>> workability;
  std::vector<std::string> notes;  ///< for notes.txt, in order
};

[[nodiscard]] LimitsResult run_limits(const LimitsSpec& spec, const Progress& progress);

/// A note per scatter period at which more than 1 % of the wave energy lies outside the RAO
/// frequencies (run_study and run_limits; docs/method.md): `who` starts each note.
void note_energy_outside(const operability::LimitTable& table, const std::string& who, std::vector<std::string>& notes);

/// What the limits were computed with, for notes.txt: the headings, the interpolation between
/// RAO headings, the spectrum and each criterion's statistic.
[[nodiscard]] std::vector<std::string> limit_method_notes(const operability::CriteriaSet& set,
                                                          const std::vector<double>& heading_rad,
                                                          const operability::LimitOptions& options);

}  // namespace workability::study
