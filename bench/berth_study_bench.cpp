// The shipped berth study, reports/berth-longwave.toml (docs/mooring.md, "The berth example"):
// the 294 m container ship on nylon and on nylon-steel lines, each simulated on its grid of sea
// states (in parallel over the machine's cores), then scatter workability and job durations.
// Target: under 60 s on 2 cores. Run: build/bench/bench_berth_study
#include <benchmark/benchmark.h>

#include <string>

#include "study/run_study.hpp"

namespace {

void BerthStudy_Shipped(benchmark::State& state) {
  using namespace workability;
  const auto spec = study::read_study(std::string(WORKABILITY_SOURCE_DIR) + "/reports/berth-longwave.toml");
  for (auto _ : state) benchmark::DoNotOptimize(study::run_study(spec, Progress{true}).vessels.size());
}
BENCHMARK(BerthStudy_Shipped)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace
