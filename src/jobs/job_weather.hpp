// What a job sees of the weather (docs/method.md, "Job limits"; docs/formats/jobs.md):
// a sea-state process on states of its own, which of them are workable (stop and resume
// limits), and for replay the historical sequence of those states. Three ways to get one:
//   weather_on_states()   the climate's own classes, states 1..K workable (--workable-states)
//   weather_at_limits()   a limiting Hs (stop, resume): on a chain climate the chain refined at
//                         the limits (climate/limit_refinement.hpp); on a climate with its
//                         series, the series counted with the limits among the class edges
//   weather_from_series() a limit per step (e.g. Hlim at each step's Tz): the series classified
//                         by utilisation u = Hs / Hlim, chains counted on those classes, so that
//                         the chain and the replay see the same workable steps
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "climate/climate.hpp"
#include "climate/series/series_statistics.hpp"
#include "climate/series/time_series.hpp"

namespace workability::jobs {

struct JobWeather {
  std::string description;                         ///< one line for notes.txt
  climate::MarkovChain chain;                      ///< stationary chain on the job's states
  std::optional<climate::MonthlyChains> monthly;   ///< seasonal chains on the same states
  std::vector<climate::SeaStateClass> states;      ///< the job's states (labels and Hs or u ranges)
  std::vector<bool> stop_workable, resume_workable;
  std::optional<climate::series::StateSeries> history;  ///< the observed states, for replay
  /// Fraction of time within the stop limit [-]: stationary probability of the chain's
  /// stop-workable states, or for a series the fraction of its valid steps.
  double workable_fraction = 0.0;
  std::vector<std::string> notes;
};

/// States 1..stop_k continue work, 1..resume_k restart it (resume_k <= stop_k). `with_history`
/// reads the climate's state series for replay (an InputError when it has none).
[[nodiscard]] JobWeather weather_on_states(const climate::Climate& climate, std::size_t stop_k, std::size_t resume_k,
                                           bool with_history);

/// Work continues while Hs < stop_hs_m and restarts only while Hs < resume_hs_m (<= stop_hs_m).
/// A climate with its series ([series], written by climate-from-series) is counted from the
/// series; otherwise its chain (and, with `seasonal`, its monthly chains) are refined at the
/// limits. `seasonal`: also the monthly chains (for start months).
[[nodiscard]] JobWeather weather_at_limits(const climate::Climate& climate, double stop_hs_m, double resume_hs_m,
                                           bool seasonal = false);

/// Classes of the utilisation u = Hs / stop limit; their lower edges [-]. 1 must be among them.
struct SeriesWeatherOptions {
  std::vector<double> utilisation_edges{0.0, 0.2, 0.4, 0.6, 0.8, 1.0, 1.25, 1.5, 2.0, 3.0};
  bool monthly = false;                     ///< also one chain per calendar month
  climate::series::ChainEstimateOptions estimate;
  std::string source;                       ///< the series, for messages and notes
};

/// Per step of `series`: work continues while Hs < stop_hs_m[t] and restarts while Hs <
/// resume_hs_m[t] (each the size of the series; NaN where the step has no limit, e.g. no Tz:
/// such steps are gaps, and a note counts them). A class of u holding steps on both sides of
/// the resume limit (the resume-to-stop ratio varies) is split in two by it, so the chain's
/// states decide stop and resume exactly as the replay does.
[[nodiscard]] JobWeather weather_from_series(const climate::series::TimeSeries& series, const std::vector<double>& stop_hs_m,
                                             const std::vector<double>& resume_hs_m, const SeriesWeatherOptions& options);

/// The climate's own series ([series]), on the climate's time step.
[[nodiscard]] climate::series::TimeSeries climate_series(const climate::Climate& climate);

}  // namespace workability::jobs
