// Building a forecast's look-up table (docs/response_table.md): dsv-80 from its folder (strip
// theory, Ikeda roll damping linearised per sea state, the moonpool in the time domain) with
// criteria/marin-dsv.toml on 8 directions x 15 peak periods x 20 heights, on all cores.
// Target: under 30 s on this machine's 2 cores.
#include <thread>

#include <benchmark/benchmark.h>

#include "study/response_table_run.hpp"

namespace {

using namespace workability;

void BM_ResponseTableDsv80(benchmark::State& state) {
  study::ResponseTableRequest r;
  r.vessel.path = std::string(WORKABILITY_SOURCE_DIR) + "/vessels/dsv-80";
  r.vessel.name = "dsv-80";
  r.criteria_file = std::string(WORKABILITY_SOURCE_DIR) + "/criteria/marin-dsv.toml";
  for (int k = 0; k < 8; ++k) r.heading_rad.push_back(k * 3.141592653589793 / 7.0);
  for (int k = 0; k < 15; ++k) r.period_s.push_back(4.0 + 0.5 * k);
  for (int k = 1; k <= 20; ++k) r.hs_m.push_back(0.5 * k);
  r.options.period_kind = waves::PeriodKind::tp;
  std::size_t values = 0;
  for (auto _ : state) {
    const study::ResponseTableRun run = study::build_response_table(r, Progress{true});
    values = run.table.value.size();
    benchmark::DoNotOptimize(run.table.value.data());
  }
  state.counters["values"] = static_cast<double>(values);
  state.counters["cores"] = std::thread::hardware_concurrency();
}
BENCHMARK(BM_ResponseTableDsv80)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

}  // namespace
