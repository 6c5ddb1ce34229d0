// An operability forecast against a built table (docs/forecast.md): dsv-80's table from its
// folder with criteria/marin-dsv.toml (8 directions x 15 peak periods x 20 heights, built once
// outside the timing), then a 48 h forecast at 1 h steps judged step by step, the windows
// found and the files formatted. Target: under 10 ms.
// A second benchmark times the hindcast replayed as forecasts: a year of hourly steps,
// T_POP 12 h, 20 realisations of a lognormal Hs error, five alphas.
#include <cmath>
#include <thread>

#include <benchmark/benchmark.h>

#include "forecast/forecast.hpp"
#include "forecast/forecast_check.hpp"
#include "forecast/forecast_files.hpp"
#include "dsv80_table_request.hpp"
#include "study/response_table_run.hpp"

namespace {

using namespace workability;

const operability::ResponseTable& dsv80_table() {
  static const operability::ResponseTable table = [] {
    study::ResponseTableRequest r = bench::dsv80_table_request();
    r.check_points = 0;
    return study::build_response_table(r, Progress{true}).table;
  }();
  return table;
}

// A storm passing: Hs rising from 1 to 3.5 m and falling, Tp following, the direction veering.
std::vector<forecast::ForecastSeaState> storm(std::size_t steps) {
  std::vector<forecast::ForecastSeaState> out;
  for (std::size_t i = 0; i < steps; ++i) {
    const double x = static_cast<double>(i % 48) / 47.0;
    forecast::ForecastSeaState s;
    s.time_s = 946684800 + static_cast<std::int64_t>(i) * 3600;
    s.hs_m = 1.0 + 2.5 * std::sin(3.141592653589793 * x);
    s.tp_s = 6.0 + 4.0 * std::sin(3.141592653589793 * x);
    s.wave_from_deg = std::fmod(200.0 + 120.0 * x + static_cast<double>(i / 48) * 7.0, 360.0);
    out.push_back(s);
  }
  return out;
}

void BM_Forecast48Hours(benchmark::State& state) {
  const auto& table = dsv80_table();
  const auto sea = storm(48);
  forecast::ForecastSettings settings;
  settings.heading.heading_deg_true = 30.0;
  settings.alpha = forecast::constant_alpha(0.8);
  std::size_t go = 0;
  for (auto _ : state) {
    const forecast::ForecastRun run = forecast::forecast_operability(table, sea, 3600, settings);
    const auto windows = forecast::workable_windows(run);
    const std::string csv = forecast::format_forecast_csv(run);
    const std::string svg = forecast::timeline_svg(run, windows, "dsv-80");
    benchmark::DoNotOptimize(csv.data());
    benchmark::DoNotOptimize(svg.data());
    go = 0;
    for (const auto& s : run.steps) go += s.status == forecast::StepStatus::go;
  }
  state.counters["go_steps"] = static_cast<double>(go);
}
BENCHMARK(BM_Forecast48Hours)->Unit(benchmark::kMillisecond);

void BM_HindcastCheckOneYear(benchmark::State& state) {
  const auto& table = dsv80_table();
  const auto sea = storm(8784);
  forecast::VesselHeading heading;
  heading.heading_deg_true = 30.0;
  forecast::ForecastErrorModel error{0.1, 0.1, 20, 1};
  for (auto _ : state) {
    const auto check = forecast::hindcast_check(table, sea, 3600, heading, 12.0, {0.6, 0.7, 0.8, 0.9, 1.0}, error, 0);
    benchmark::DoNotOptimize(check.rows.data());
  }
  state.counters["cores"] = std::thread::hardware_concurrency();
}
BENCHMARK(BM_HindcastCheckOneYear)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
