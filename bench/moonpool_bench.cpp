// Moonpool response functions: 40 periods x 2 amplitudes x 8 headings (target: under
// 2 s on 2 cores). Ship RAOs of vessels/dsv-80 by strip theory are computed once, outside the
// timed loop; the timed part is the 640 time-domain simulations of the water column.
//   build-*/bench/bench_moonpool --benchmark_filter=ResponseFunctions
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "core/toml_file.hpp"
#include "hydro/io/vessel_reader.hpp"
#include "hydro/strip/strip_theory.hpp"
#include "response/equations_of_motion.hpp"
#include "response/moonpool/moonpool_io.hpp"
#include "response/moonpool/moonpool_response.hpp"

namespace {
using namespace workability;
namespace mp = response::moonpool;

struct Fixture {
  hydro::VesselModel vessel;
  mp::Moonpool moonpool;
  response::RaoSet raos;
};

const Fixture& fixture() {
  static const Fixture f = [] {
    Fixture x;
    const std::string folder = std::string(WORKABILITY_SOURCE_DIR) + "/vessels/dsv-80";
    x.vessel = hydro::read_vessel(folder);
    x.moonpool = *mp::read_moonpool(TomlTable::read_file(folder + "/vessel.toml"), x.vessel.draught_m);
    hydro::StripTheoryOptions strip;
    for (int k = 39; k >= 0; --k) strip.omega_rad_s.push_back(2.0 * std::numbers::pi / (3.0 + k / 3.0));  // 3..16 s
    for (int j = 0; j < 8; ++j) strip.heading_rad.push_back(j * std::numbers::pi / 4.0);  // 0, 45, ..., 315 deg
    x.raos = response::solve_raos(hydro::strip_theory_database(x.vessel, strip));
    return x;
  }();
  return f;
}

void ResponseFunctions(benchmark::State& state) {
  const Fixture& f = fixture();
  mp::MoonpoolResponseOptions options;
  options.amplitudes_m = {1.0, 3.0};
  options.threads = static_cast<int>(state.range(0));
  std::size_t fallbacks = 0;
  for (auto _ : state) {
    const auto r = mp::compute_moonpool_response(f.moonpool, f.vessel.lpp_m, f.raos, options);
    fallbacks = 0;
    for (const auto& c : r.cells) fallbacks += c.describing_function_fallback ? 1u : 0u;
    benchmark::DoNotOptimize(r.cells.data());
  }
  state.counters["cells"] = 40.0 * 2.0 * 8.0;
  state.counters["fallbacks"] = static_cast<double>(fallbacks);
}
BENCHMARK(ResponseFunctions)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();
}  // namespace
