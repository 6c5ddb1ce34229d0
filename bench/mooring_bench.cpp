// The Cummins equation (docs/mooring.md): one 3-hour simulation of the free-floating WAMIT
// tanker in six degrees of freedom (0.1 s steps, 40 s of memory, 300 wave components), and the
// retardation functions from its database. Needs ../shared/data (skips otherwise).
// Run: build/bench/bench_mooring
#include <benchmark/benchmark.h>

#include <filesystem>
#include <numbers>
#include <string>

#include "hydro/io/wamit.hpp"
#include "mooring/cummins.hpp"

namespace {

using namespace workability;
const std::string tanker_prefix = std::string(WORKABILITY_SHARED_DATA) + "/hydro/wamit-tanker/tanker";

void Retardation_Tanker(benchmark::State& state) {
  if (!std::filesystem::exists(tanker_prefix + ".1")) {
    state.SkipWithError("../shared/data/hydro/wamit-tanker is absent");
    return;
  }
  const auto db = hydro::read_wamit(tanker_prefix);
  for (auto _ : state) benchmark::DoNotOptimize(mooring::retardation_functions(db));
}
BENCHMARK(Retardation_Tanker)->Unit(benchmark::kMillisecond);

void Cummins_Tanker_3h_BeamSeas(benchmark::State& state) {
  if (!std::filesystem::exists(tanker_prefix + ".1")) {
    state.SkipWithError("../shared/data/hydro/wamit-tanker is absent");
    return;
  }
  const auto db = hydro::read_wamit(tanker_prefix);
  const auto model = mooring::cummins_model(db);
  waves::SpectrumParameters p;
  p.shape = waves::SpectrumShape::pierson_moskowitz;
  p.hs_m = 2.0;
  p.period_s = 10.0;
  p.period_kind = waves::PeriodKind::tp;
  std::size_t beam = 0;
  for (std::size_t k = 0; k < db.heading_count(); ++k)
    if (std::abs(db.heading_rad[k] - std::numbers::pi / 2) < 1e-6) beam = k;
  const auto comps = mooring::wave_components(db, beam, waves::make_spectrum(p), 0.25, 1.6, 300, 7u);
  mooring::CumminsOptions o;
  o.duration_s = 3.0 * 3600.0;
  long steps = 0;
  for (auto _ : state) {
    const auto r = mooring::simulate_cummins(model, comps, o);
    steps = r.steps;
    benchmark::DoNotOptimize(r.displacement.data());
  }
  state.counters["steps"] = static_cast<double>(steps);
}
BENCHMARK(Cummins_Tanker_3h_BeamSeas)->Unit(benchmark::kMillisecond);

}  // namespace

namespace {
/// The tanker at a quay on its starboard side: 10 lines (head, breast, spring and stern lines,
/// 40 to 60 m, EA 5e7 N) and 4 fenders.
void Cummins_Tanker_3h_Berthed_10Lines_4Fenders(benchmark::State& state) {
  if (!std::filesystem::exists(tanker_prefix + ".1")) {
    state.SkipWithError("../shared/data/hydro/wamit-tanker is absent");
    return;
  }
  const auto db = hydro::read_wamit(tanker_prefix);
  auto model = mooring::cummins_model(db);
  const double quay_y = -25.0;
  for (int i = 0; i < 10; ++i) {
    mooring::MooringLine l;
    l.name = "line" + std::to_string(i);
    const double x = -115.0 + 230.0 * i / 9.0;
    l.fairlead_body_m = {x, -20.0, 0.0};
    l.bollard_earth_m = {x + (i < 5 ? -30.0 : 30.0), quay_y - 5.0, 0.0};
    l.unstretched_length_m = 0.98 * (l.bollard_earth_m - l.fairlead_body_m).norm();
    l.axial_stiffness_n = 5e7;
    l.breaking_load_n = 3e6;
    model.lines.push_back(l);
  }
  for (int i = 0; i < 4; ++i) {
    mooring::Fender f;
    f.name = "fender" + std::to_string(i);
    f.contact_body_m = {-90.0 + 60.0 * i, -23.0, 0.0};
    f.face_earth_m = {-90.0 + 60.0 * i, -23.0, 0.0};
    f.normal = {0.0, 1.0, 0.0};
    f.deflection_m = {0.0, 0.5, 1.0};
    f.force_n = {0.0, 1e6, 4e6};
    f.friction = 0.2;
    model.fenders.push_back(f);
  }
  waves::SpectrumParameters p;
  p.shape = waves::SpectrumShape::pierson_moskowitz;
  p.hs_m = 1.0;
  p.period_s = 12.0;
  p.period_kind = waves::PeriodKind::tp;
  auto comps = mooring::wave_components(db, 13, waves::make_spectrum(p), 0.25, 1.6, 300, 7u);
  // state.range(0) = 1: with the bound long waves of the sea in 15 m of water (docs/mooring.md,
  // "Long waves"), built inside the timed loop as a run at a berth builds them.
  const bool bound = state.range(0) == 1;
  mooring::CumminsOptions o;
  o.duration_s = 3.0 * 3600.0;
  o.output_step_s = 0.5;
  for (auto _ : state) {
    if (bound)
      comps.long_waves = mooring::bound_long_waves(mooring::long_wave_body(db), comps.omega_rad_s, comps.amplitude_m,
                                                   comps.phase_rad, {db.heading_rad[13]}, 15.0);
    benchmark::DoNotOptimize(mooring::simulate_cummins(model, comps, o).displacement.data());
  }
  state.counters["long_wave_pairs"] = static_cast<double>(comps.long_waves.size());
}
BENCHMARK(Cummins_Tanker_3h_Berthed_10Lines_4Fenders)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
}  // namespace
