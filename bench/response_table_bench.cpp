// Building a forecast's look-up table (docs/response_table.md): dsv-80 from its folder (strip
// theory, Ikeda roll damping linearised per sea state, the moonpool in the time domain) with
// criteria/marin-dsv.toml on 8 directions x 15 peak periods x 20 heights, on all cores.
// Target: under 30 s on this machine's 2 cores.
#include <thread>

#include <benchmark/benchmark.h>

#include "dsv80_table_request.hpp"
#include "study/response_table_run.hpp"

namespace {

using namespace workability;

void BM_ResponseTableDsv80(benchmark::State& state) {
  const study::ResponseTableRequest r = bench::dsv80_table_request();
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
