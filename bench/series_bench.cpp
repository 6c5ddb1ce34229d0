// Climates from the 11-year hourly ERA5 South China Sea series: building the 12
// monthly chains (classification, transition counts, counted matrices with the minimum-count
// rule, and Rothkopf's tri-diagonal chains), and the replay of a 240 h job with a 1.5 m limit
// from every one of the 96,432 hourly start times. Target: under 1 s each. The file is read
// once outside the timed loop (its reading is timed on its own). Needs ../shared/data.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "climate/io/series_reader.hpp"
#include "climate/series/series_statistics.hpp"
#include "jobs/replay.hpp"

namespace {

using namespace workability;
using namespace workability::climate::series;

const std::string era5 = std::string(WORKABILITY_SHARED_DATA) + "/metocean/ERA5_lon109.94_lat15.51_20000101_20101231.csv";
const std::vector<double> limits{0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 4.0};

const TimeSeries* series() {
  static const TimeSeries s = [] {
    SeriesReadOptions o;
    o.columns.hs = "swh";
    o.columns.tp = "pp1d";
    return read_csv_series(era5, o);
  }();
  return &s;
}

void BM_ReadEra5Csv(benchmark::State& state) {
  if (!std::filesystem::exists(era5)) {
    state.SkipWithError("../shared/data/metocean is absent");
    return;
  }
  SeriesReadOptions o;
  o.columns.hs = "swh";
  o.columns.tp = "pp1d";
  for (auto _ : state) {
    auto s = read_csv_series(era5, o);
    benchmark::DoNotOptimize(s.hs_m.data());
  }
}
BENCHMARK(BM_ReadEra5Csv)->Unit(benchmark::kMillisecond);

void BM_TwelveMonthlyChainsEra5(benchmark::State& state) {
  if (!std::filesystem::exists(era5)) {
    state.SkipWithError("../shared/data/metocean is absent");
    return;
  }
  const TimeSeries& s = *series();
  for (auto _ : state) {
    const StateSeries states = classify(s, limits);
    const auto counts = count_transitions_by_month(states);
    const ChainEstimate annual = full_chain(total_counts(counts), 1.0, "all months");
    for (std::size_t m = 0; m < 12; ++m) {
      auto full = full_chain(counts[m], 1.0, "month", &annual.chain);
      auto tri = tridiagonal_chain(counts[m], 1.0, "month");
      benchmark::DoNotOptimize(full.chain.transition.data());
      benchmark::DoNotOptimize(tri.chain.transition.data());
    }
  }
  state.counters["hours"] = static_cast<double>(s.size());
}
BENCHMARK(BM_TwelveMonthlyChainsEra5)->Unit(benchmark::kMillisecond);

void BM_ReplayAllStartsEra5(benchmark::State& state) {
  if (!std::filesystem::exists(era5)) {
    state.SkipWithError("../shared/data/metocean is absent");
    return;
  }
  const StateSeries states = classify(*series(), limits);
  jobs::JobModel job;
  job.work_h = 240.0;
  for (double l : limits) {
    job.stop_workable.push_back(l < 1.5);
    job.resume_workable.push_back(l < 1.5);
  }
  jobs::ReplayOptions options;
  options.threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    const auto r = jobs::replay(job, states, options);
    benchmark::DoNotOptimize(r.by_month[0].mean_h);
  }
  state.counters["starts"] = static_cast<double>(states.valid_slots());
}
BENCHMARK(BM_ReplayAllStartsEra5)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
