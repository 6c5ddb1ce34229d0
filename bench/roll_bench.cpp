// Performance of the sea-state roll loop: dsv-80 with the MARIN tank,
// the stochastic linearisation (roll B_eq and the tank's duct loss) on the 6-DOF solver for every
// Tz column of the IACS Rec. 34 scatter diagram (1.5 .. 18.5 s, 18 columns) and 8 headings, at one
// Hs per cell. The strip-theory database (8 headings, 111 frequencies) is built once, untimed.
// The limiting-Hs search itself belongs to the workability stage; this measures the part the
// roll adds to it (one loop per Tz and heading).
#include <numbers>

#include <benchmark/benchmark.h>

#include "hydro/io/vessel_reader.hpp"
#include "hydro/strip/strip_theory.hpp"
#include "response/roll/io/roll_devices_reader.hpp"
#include "response/roll/sea_state_roll.hpp"

namespace {
using namespace workability;
constexpr double pi = std::numbers::pi;

struct Fixture {
  hydro::HydroDB db;
  response::roll::VesselRollModel model;
  response::roll::RollBaseResponse base;
  Fixture() {
    const std::string folder = std::string(WORKABILITY_SOURCE_DIR) + "/vessels/dsv-80-tank";
    const auto vessel = hydro::read_vessel(folder);
    const auto devices = response::roll::read_roll_devices(folder);
    hydro::StripTheoryOptions o;
    for (int i = 0; i <= 110; ++i) o.omega_rad_s.push_back(0.25 + 0.0125 * i);
    for (int k = 0; k < 8; ++k) o.heading_rad.push_back(k * pi / 4.0);
    db = hydro::strip_theory_database(vessel, o);
    model = response::roll::make_vessel_roll_model(vessel, devices, db);
    base = response::roll::roll_base_response(db);  // once per vessel, as the workability stage does
  }
};
const Fixture& fixture() {
  static const Fixture f;
  return f;
}

void BM_SeaStateRoll_Iacs18Tz_8Headings(benchmark::State& state) {
  const auto& f = fixture();
  int iterations = 0;
  for (auto _ : state) {
    for (int k = 0; k < 8; ++k) {
      for (int j = 0; j < 18; ++j) {
        waves::SpectrumParameters p;
        p.shape = waves::SpectrumShape::pierson_moskowitz;
        p.hs_m = 3.0;
        p.period_s = 2.0 + j;  // Tz class centres 1.5 .. 18.5 s (2 s is the spectrum's lower limit)
        p.period_kind = waves::PeriodKind::tz;
        const auto r = response::roll::sea_state_roll(f.db, f.base, f.model, waves::make_spectrum(p, "bench"),
                                                      f.db.heading_rad[k]);
        iterations += r.iterations;
        benchmark::DoNotOptimize(r.sigma_roll_rad);
      }
    }
  }
  state.counters["loop_iterations_per_table"] =
      benchmark::Counter(iterations, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_SeaStateRoll_Iacs18Tz_8Headings)->Unit(benchmark::kMillisecond);
}  // namespace
