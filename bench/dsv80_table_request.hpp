// The look-up table request two benchmarks share (bench/response_table_bench.cpp builds it,
// bench/forecast_bench.cpp judges forecasts against it): dsv-80 from its folder with
// criteria/marin-dsv.toml on 8 wave directions (0..180 deg) x 15 peak periods (4..11 s) x 20
// significant heights (0.5..10 m).
#pragma once

#include <numbers>
#include <string>

#include "study/response_table_run.hpp"

namespace workability::bench {

inline study::ResponseTableRequest dsv80_table_request() {
  study::ResponseTableRequest r;
  r.vessel.path = std::string(WORKABILITY_SOURCE_DIR) + "/vessels/dsv-80";
  r.vessel.name = "dsv-80";
  r.criteria_file = std::string(WORKABILITY_SOURCE_DIR) + "/criteria/marin-dsv.toml";
  for (int k = 0; k < 8; ++k) r.heading_rad.push_back(k * std::numbers::pi / 7.0);
  for (int k = 0; k < 15; ++k) r.period_s.push_back(4.0 + 0.5 * k);
  for (int k = 1; k <= 20; ++k) r.hs_m.push_back(0.5 * k);
  r.options.period_kind = waves::PeriodKind::tp;
  return r;
}

}  // namespace workability::bench
