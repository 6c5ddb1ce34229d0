// Jobs at the vessel's own limit (docs/method.md, "Job limits"):
//  - the job part of a study: 3 vessels x 8 headings x 12 start months, exact, a 240 h job with
//    a 24 h restart delay, on monthly chains counted from the NORA3 North Sea year at 2 h steps
//    (1 m classes) and refined at each row's limit. Target: under 1 s on 2 cores.
//  - the per-step evaluation of 11 years of hourly ERA5 against one limit table (the limit at
//    each step's period, the utilisation classes, the counted chain and its replay states).
//    Target: under 50 ms.
// Needs ../shared/data (skipped with a message otherwise).
// Measured on 2 cores: the study's job
// part 0.41 s with no penalty (963 steps per run) and 8.8 s with a 24 h restart delay (1691
// steps per run, 13 delay levels per step of progress: the exact engine's state space is 13
// times larger); the ERA5 per-step evaluation 5.6 ms.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>

#include "climate/io/series_reader.hpp"
#include "climate/series/series_statistics.hpp"
#include "jobs/job_weather.hpp"
#include "study/job_durations.hpp"
#include "workability/job_limits.hpp"

namespace {

using namespace workability;
using namespace workability::climate::series;

const std::string shared = WORKABILITY_SHARED_DATA;
const std::string nora3 = shared + "/metocean/NORA3_wind_wave_lon1.32_lat53.324_20000101_20001231.csv";
const std::string era5 = shared + "/metocean/ERA5_lon109.94_lat15.51_20000101_20101231.csv";

// A limit table with Hlim(T) = scale * (1 + 0.08 (T - 6)) over 1..30 s, a little different per heading.
operability::LimitTable synthetic_table(double scale, std::size_t headings) {
  operability::LimitTable t;
  t.criteria = {"all"};
  t.status_reason = {""};
  for (std::size_t ih = 0; ih < headings; ++ih) t.heading_rad.push_back(std::numbers::pi * static_cast<double>(ih) / 8.0);
  for (double p = 1.0; p <= 30.0 + 1e-9; p += 0.5) t.period_s.push_back(p);
  for (std::size_t ih = 0; ih < headings; ++ih)
    for (const double p : t.period_s) {
      const double h = scale * (1.0 - 0.04 * static_cast<double>(ih)) * (1.0 + 0.08 * (p - 6.0));
      t.stop_hs_m.push_back(h);
      t.resume_hs_m.push_back(0.9 * h);
      t.status.push_back(operability::CellStatus::ok);
    }
  t.energy_outside_raos.assign(t.period_s.size(), 0.0);
  return t;
}

// A chain climate with monthly chains from NORA3 at 2 h, 1 m classes, and each class's mean Tz.
const study::JobClimate* nora3_climate() {
  static const study::JobClimate c = [] {
    SeriesReadOptions o;
    o.columns.hs = "hs";
    o.columns.tz = "tm2";
    const TimeSeries hourly = read_csv_series(nora3, o);
    const TimeSeries s = resample(hourly, 7200, ResampleRule::block_mean);
    const std::vector<double> limits{0.0, 1.0, 2.0, 3.0, 4.0, 5.0};
    const StateSeries states = classify(s, limits);
    const auto counts = count_transitions_by_month(states);
    const ChainEstimate annual = full_chain(total_counts(counts), 2.0, "all months");
    study::JobClimate jc;
    jc.climate.name = "nora3-2h";
    jc.climate.folder = "(bench)";
    jc.climate.chain = annual.chain;
    climate::MonthlyChains m;
    m.time_step_h = 2.0;
    for (std::size_t k = 0; k < 12; ++k) m.transition[k] = full_chain(counts[k], 2.0, "month", &annual.chain).chain.transition;
    jc.climate.monthly = m;
    for (std::size_t i = 0; i < limits.size(); ++i) {
      climate::SeaStateClass cls;
      cls.label = std::to_string(i + 1);
      cls.hs_lower_m = limits[i];
      cls.hs_upper_m = i + 1 < limits.size() ? limits[i + 1] : std::numeric_limits<double>::infinity();
      cls.tz_s = 3.6 + 0.7 * static_cast<double>(i);
      jc.climate.states.push_back(cls);
    }
    return jc;
  }();
  return &c;
}

// state.range(0): 0 no penalty, 1 restart-delay:24.
void BM_StudyJobPart_3Vessels8Headings12Months(benchmark::State& state) {
  if (!std::filesystem::exists(nora3)) {
    state.SkipWithError("../shared/data/metocean is absent");
    return;
  }
  const study::JobClimate& jc = *nora3_climate();
  study::JobSpec spec;
  spec.model.work_h = 240.0;
  if (state.range(0) == 1) {
    spec.model.penalty = jobs::Penalty::restart_delay;
    spec.model.penalty_h = 24.0;
  }
  for (unsigned m = 1; m <= 12; ++m) spec.start_months.push_back(m);
  std::vector<operability::LimitTable> vessels{synthetic_table(1.5, 8), synthetic_table(1.9, 8), synthetic_table(2.4, 8)};
  double steps = 0.0, runs = 0.0;
  for (auto _ : state) {
    double sum = 0.0;
    steps = runs = 0.0;
    for (const auto& t : vessels)
      for (const auto& hj : study::job_durations(spec, jc, t, "bench"))
        for (const auto& r : hj.runs) {
          sum += r.mean_h;
          steps += static_cast<double>(r.distribution.pmf.size());
          runs += 1.0;
        }
    benchmark::DoNotOptimize(sum);
  }
  state.counters["steps_per_run"] = steps / runs;
  state.counters["rows"] = 3 * 8 * 12;
  state.SetLabel(state.range(0) == 1 ? "restart-delay:24" : "no penalty");
}
BENCHMARK(BM_StudyJobPart_3Vessels8Headings12Months)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_StepLimitsEra5_11Years(benchmark::State& state) {
  if (!std::filesystem::exists(era5)) {
    state.SkipWithError("../shared/data/metocean is absent");
    return;
  }
  SeriesReadOptions o;
  o.columns.hs = "swh";
  o.columns.tz = "pp1d";  // Tp used as the period of the table: the cost is the same
  const TimeSeries s = read_csv_series(era5, o);
  const operability::LimitTable table = synthetic_table(1.8, 1);
  jobs::SeriesWeatherOptions wo;
  wo.monthly = true;
  wo.source = "ERA5";
  for (auto _ : state) {
    const auto limits = operability::step_limits(table, 0, s, "table");
    const auto w = jobs::weather_from_series(s, limits.stop_hs_m, limits.resume_hs_m, wo);
    benchmark::DoNotOptimize(w.workable_fraction);
  }
  state.counters["steps"] = static_cast<double>(s.size());
}
BENCHMARK(BM_StepLimitsEra5_11Years)->Unit(benchmark::kMillisecond);

}  // namespace
