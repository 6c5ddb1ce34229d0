// A climate: the sea states of a site and how they follow each other.
// Read from a folder under climates/ (docs/formats/climate.md): a manifest climate.toml and
// CSV tables. The numerical code takes this plain value, never file names.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "climate/markov_chain.hpp"
#include "climate/series/monthly_process.hpp"

namespace workability::climate {

/// One discrete sea state of a chain (1-based in files, 0-based in code), ordered by severity.
struct SeaStateClass {
  std::string label;                 ///< e.g. "1" or "Hs 0-1 m"
  double hs_lower_m = 0.0;           ///< class lower limit [m], >= 0
  double hs_upper_m = std::numeric_limits<double>::infinity();  ///< upper limit [m]; inf for the top class
  std::optional<double> tz_lower_s;  ///< optional Tz range of the class [s]
  std::optional<double> tz_upper_s;
  std::optional<double> tz_s;        ///< optional representative zero-crossing period [s]
};

/// A wave scatter diagram: probability of Hs class i and Tz class j (rows Hs, columns Tz).
struct ScatterDiagram {
  std::vector<double> hs_lower_m, hs_upper_m, hs_centre_m;  ///< per row [m]
  std::vector<double> tz_lower_s, tz_upper_s, tz_centre_s;  ///< per column [s]
  Eigen::MatrixXd probability;  ///< sums to one
};

struct Climate {
  std::string name;
  std::string description;
  std::string source;   ///< provenance as given in the manifest
  std::string folder;   ///< where it was read from
  std::vector<SeaStateClass> states;  ///< the chain's states (empty for a scatter-only climate)
  std::optional<Eigen::VectorXd> frequency;  ///< given frequencies of occurrence of the states
  std::optional<MarkovChain> chain;          ///< explicit, or Rothkopf's from persistence
  std::string chain_origin;                  ///< "transition matrix file ..." or "Rothkopf ..."
  std::optional<ScatterDiagram> scatter;
  /// Optional seasonal chains, one per calendar month, on the chain's time step
  /// ([monthly_transition_matrices], docs/formats/climate.md "Monthly transition matrices").
  std::optional<MonthlyChains> monthly;
  /// Optional historical state series for replay ([state_series], written by
  /// climate-from-series; read on demand with series::read_state_series): resolved path or "".
  std::string state_series_file;
  /// Optional metocean series on the chain's time step ([series], written by
  /// climate-from-series: time_utc, hs_m, tz_s, tp_s, direction_deg): resolved path or "".
  /// With it, jobs at a limiting Hs are counted from the series itself (docs/method.md,
  /// "Job limits on series climates").
  std::string series_file;
  std::vector<std::string> notes;            ///< normalisations and assumptions made while reading

  /// The chain, or an InputError naming the folder when the climate has none.
  [[nodiscard]] const MarkovChain& require_chain() const;
};

}  // namespace workability::climate
