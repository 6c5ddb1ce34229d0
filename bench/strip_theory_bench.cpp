// Strip-theory database for vessels/dsv-80: 40 frequencies (0.10..2.05 rad/s) x 13 wave
// directions (0..180 deg). Target: under 1 s. Reports the threads used.
#include <numbers>
#include <thread>

#include <benchmark/benchmark.h>

#include "hydro/io/vessel_reader.hpp"
#include "hydro/strip/strip_theory.hpp"

namespace {

void BM_StripTheoryDsv80(benchmark::State& state) {
  using namespace workability::hydro;
  const VesselModel v = read_vessel(std::string(WORKABILITY_SOURCE_DIR) + "/vessels/dsv-80");
  StripTheoryOptions o;
  for (int k = 0; k < 40; ++k) o.omega_rad_s.push_back(0.10 + 0.05 * k);
  for (int k = 0; k < 13; ++k) o.heading_rad.push_back(k * std::numbers::pi / 12.0);
  o.threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    HydroDB db = strip_theory_database(v, o);
    benchmark::DoNotOptimize(db.excitation.data());
  }
  state.counters["threads"] = o.threads == 0 ? std::thread::hardware_concurrency() : o.threads;
  state.counters["cores"] = std::thread::hardware_concurrency();
}
BENCHMARK(BM_StripTheoryDsv80)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

}  // namespace
