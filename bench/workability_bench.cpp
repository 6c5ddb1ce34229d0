// Limiting-Hs table: one vessel (dsv-80 by strip theory, linear RAOs), 8 headings,
// the IACS Rec. 34 scatter diagram's 18 Tz columns, the MARIN criteria (the moonpool criterion
// has no model here and is reported "not evaluated"). Target < 20 ms.
// Run: build/bench/bench_workability
#include <benchmark/benchmark.h>

#include <numbers>

#include "climate/io/climate_reader.hpp"
#include "hydro/io/vessel_reader.hpp"
#include "hydro/strip/strip_theory.hpp"
#include "response/equations_of_motion.hpp"
#include "study/vessel_responses.hpp"
#include "workability/io/criteria_reader.hpp"
#include "workability/limiting_hs.hpp"
#include "study/study_spec.hpp"

namespace {

void LimitingHs_Dsv80_8Headings_Iacs(benchmark::State& state) {
  using namespace workability;
  const std::string root = WORKABILITY_SOURCE_DIR;
  const auto vessel = hydro::read_vessel(root + "/vessels/dsv-80");
  std::vector<double> headings;
  for (int i = 0; i < 8; ++i) headings.push_back(i * std::numbers::pi / 7.0);
  hydro::StripTheoryOptions strip;
  strip.omega_rad_s = study::study_frequencies();
  strip.heading_rad = headings;
  const auto raos = response::solve_raos(hydro::strip_theory_database(vessel, strip));
  auto set = operability::read_criteria(root + "/criteria/marin-dsv.toml");
  std::vector<std::pair<std::string, Eigen::Vector3d>> points;
  for (const auto& p : vessel.points) points.emplace_back(p.name, Eigen::Vector3d(p.x_m, p.y_m, p.z_m));
  operability::resolve_points(set, points);
  const auto climate = climate::read_climate(root + "/climates/northatlantic-iacs-rec34");
  for (auto _ : state)
    benchmark::DoNotOptimize(operability::limiting_hs(raos, set, headings, climate.scatter->tz_centre_s, {}));
}
BENCHMARK(LimitingHs_Dsv80_8Headings_Iacs)->Unit(benchmark::kMillisecond);

}  // namespace

namespace {

// Limiting-Hs table of dsv-80 with its U-tank: 8 headings on the IACS Rec. 34
// scatter diagram's 18 Tz columns, ship-motion criteria, including the stochastic roll
// linearisation per sea state (the ratio iteration on Hs). Target < 0.5 s. The vessel's
// responses (strip theory, roll model) are rebuilt outside the timing for every iteration so
// that no sea state is served from the previous iteration's cache.
void LimitingHs_Dsv80Tank_8Headings_Iacs_StochasticRoll(benchmark::State& state) {
  using namespace workability;
  const std::string root = WORKABILITY_SOURCE_DIR;
  std::vector<double> headings;
  for (int i = 0; i < 8; ++i) headings.push_back(i * std::numbers::pi / 7.0);
  study::VesselSpec spec;
  spec.name = "dsv-80-tank";
  spec.path = root + "/vessels/dsv-80-tank";
  const auto climate = climate::read_climate(root + "/climates/northatlantic-iacs-rec34");
  auto base_set = operability::read_criteria(root + "/criteria/marin-dsv-motions.toml");
  for (auto _ : state) {
    state.PauseTiming();
    const auto responses = study::vessel_responses(spec, headings, false);
    auto set = base_set;
    operability::resolve_points(set, responses.points);
    state.ResumeTiming();
    benchmark::DoNotOptimize(operability::limiting_hs(responses.raos, set, headings, climate.scatter->tz_centre_s, {}, {},
                                                      responses.sea_state_raos));
  }
}
BENCHMARK(LimitingHs_Dsv80Tank_8Headings_Iacs_StochasticRoll)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
