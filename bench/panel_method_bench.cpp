// 3-D panel method (src/hydro/panel) on vessels/box-barge-100x20x5 at its own 2 m panels:
// the study's frequency grid (48 frequencies, 0.15..2.5 rad/s) x 13 wave directions, the
// whole database; and one frequency alone (influence matrices and the two LU solves). The
// same in 10 m of water (5 m under the keel; finite_depth_green.hpp), whose Green function
// costs more per panel pair.
// Target (ours, no issue sets one): the study grid in under 60 s on this machine's 2 cores.
#include <cmath>
#include <limits>
#include <numbers>
#include <thread>

#include <benchmark/benchmark.h>

#include "hydro/io/vessel_reader.hpp"
#include "hydro/panel/panel_method.hpp"

namespace {

using namespace workability::hydro;

PanelMethodOptions options(int frequencies) {
  PanelMethodOptions o;
  for (int i = 0; i < frequencies; ++i)
    o.omega_rad_s.push_back(frequencies == 1 ? 0.8 : 0.15 * std::pow(2.5 / 0.15, static_cast<double>(i) / (frequencies - 1)));
  for (int k = 0; k < 13; ++k) o.heading_rad.push_back(k * std::numbers::pi / 12.0);
  return o;
}

// The box barge's database on state.range(0) frequencies, in water `depth_m` deep.
void run_box_barge(benchmark::State& state, double depth_m) {
  const VesselModel v = read_vessel(std::string(WORKABILITY_SOURCE_DIR) + "/vessels/box-barge-100x20x5");
  PanelMethodOptions o = options(static_cast<int>(state.range(0)));
  o.panel_size_m = v.hydrodynamics.panel_size_m;
  o.water_depth_m = depth_m;
  for (auto _ : state) {
    HydroDB db = panel_method_database(v, o);
    benchmark::DoNotOptimize(db.excitation.data());
  }
  state.counters["frequencies"] = static_cast<double>(o.omega_rad_s.size());
  state.counters["cores"] = std::thread::hardware_concurrency();
}

void BM_PanelMethodBoxBarge(benchmark::State& state) { run_box_barge(state, std::numeric_limits<double>::infinity()); }
BENCHMARK(BM_PanelMethodBoxBarge)->Arg(1)->Arg(48)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

void BM_PanelMethodBoxBargeTenMetresOfWater(benchmark::State& state) { run_box_barge(state, 10.0); }
BENCHMARK(BM_PanelMethodBoxBargeTenMetresOfWater)->Arg(1)->Arg(48)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

}  // namespace
