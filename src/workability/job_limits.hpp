// Where a vessel's limiting-Hs curve meets the weather (docs/method.md, "Job limits").
//
// Chain climate: its states carry a representative Tz; through the states' representative Hs
// (class centre; the open top class: its lower limit plus half the width of the class below)
// and Tz runs the climate's Tz(Hs) relation, piecewise linear, held constant below the first
// and above the last state. The job limit at a heading is the first Hs from calm at which the
// limiting-Hs curve Hlim(Tz) (linear between the table's periods) falls to Hs on that relation:
// the smallest H with Hlim(Tz(H)) <= H. Both curves are piecewise linear, so the crossing is
// found exactly between their break points. It always exists: above the last state Tz is
// constant and Hlim with it.
//
// Series climate: every step has its own Tz, and its limit is Hlim at that Tz (step_limits).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "climate/climate.hpp"
#include "climate/series/time_series.hpp"
#include "workability/limiting_hs.hpp"

namespace workability::operability {

/// The periods [s] at which a job-limit table should be evaluated for `states`: their
/// representative Tz and three points between each consecutive pair (ascending, unique).
[[nodiscard]] std::vector<double> job_limit_periods(const std::vector<climate::SeaStateClass>& states);

/// The states' representative Hs [m] (class centre; the open top class as the header says).
[[nodiscard]] std::vector<double> representative_hs_m(const std::vector<climate::SeaStateClass>& states);

struct JobLimit {
  double stop_hs_m = 0.0;    ///< the stop limit on the climate's Tz(Hs) relation [m]
  double stop_tz_s = 0.0;    ///< Tz there [s]
  double resume_hs_m = 0.0;  ///< the resume limit likewise [m] (<= stop_hs_m)
  double resume_tz_s = 0.0;
};

/// The job limit at heading ih of `table` (whose periods are Tz, covering the states' Tz) on
/// the Tz(Hs) relation of `states` (each with tz_s). InputError naming `source` when a state
/// has no Tz; std::invalid_argument when the table does not cover the states' Tz.
[[nodiscard]] JobLimit job_limit_on_states(const LimitTable& table, std::size_t ih,
                                           const std::vector<climate::SeaStateClass>& states, const std::string& source);

/// The set's stop and resume limit at heading ih for every step's Tz (linear in Tz between the
/// table's periods); NaN where the step has no Tz. A Tz outside the table's periods is an
/// InputError naming `table_source` and the step's time.
struct StepLimits {
  std::vector<double> stop_hs_m, resume_hs_m;
};
[[nodiscard]] StepLimits step_limits(const LimitTable& table, std::size_t ih, const climate::series::TimeSeries& series,
                                     const std::string& table_source);

/// A limiting_hs.csv (written by `limits` or a study, docs/formats/study.md) back into a table
/// of the set's limits: one pseudo-criterion "all" per heading and period. Every heading must
/// have the same periods (a complete grid), or an InputError names the file and row.
[[nodiscard]] LimitTable read_limit_table(const std::string& path);

/// The index of heading_deg in the table (within 1e-6 deg); InputError naming `path` and
/// listing the headings it has otherwise.
[[nodiscard]] std::size_t heading_index(const LimitTable& table, double heading_deg, const std::string& path);

}  // namespace workability::operability
