// Job-duration engine performance: the exact distribution for the MARIN 8-state
// North Sea chain and a 240 h job with lost-work:24 (target < 5 ms), and Monte Carlo
// throughput for the same case (target >= 10 million realisations per second on 2 cores;
// docs/method.md section 7, "Monte Carlo by stays").
// Workable: states 1..3 (Hs < 3 m). The planning targets at scale: a 24,000 h job on the same
// chain (target < 100 ms; the engine takes level passages, docs/method.md section 7, "Long jobs
// by level passages"; the time-step reference beside it) and a 240 h job on the hourly ERA5
// chain with 61 classes of 0.1 m counted from ../shared/data (target < 50 ms; skipped when the
// data is absent; the one-pass engine of docs/method.md section 7, with the reference engine
// beside it).
// Run: build/bench/bench_jobs
#include <benchmark/benchmark.h>

#include <filesystem>
#include <optional>

#include "climate/io/climate_reader.hpp"
#include "climate/io/series_reader.hpp"
#include "climate/series/series_statistics.hpp"
#include "jobs/job_duration.hpp"
#include "jobs/job_rules.hpp"
#include "jobs/time_steps.hpp"

namespace {

struct Case {
  workability::climate::SeaStateProcess process;
  Eigen::VectorXd start;
  workability::jobs::JobModel job;
};

Case marin_case() {
  using namespace workability;
  const auto c = climate::read_climate(std::string(WORKABILITY_SOURCE_DIR) + "/climates/northsea-marin1986");
  Case k{climate::stationary_process(c.require_chain()), climate::stationary_distribution(c.require_chain().transition), {}};
  k.job.work_h = 240.0;
  k.job.penalty = jobs::Penalty::lost_work;
  k.job.penalty_h = 24.0;
  for (int s = 0; s < 8; ++s) {
    k.job.stop_workable.push_back(s < 3);
    k.job.resume_workable.push_back(s < 3);
  }
  return k;
}

// The case's job from its start by the reference engine, column by column (the one-pass engine
// replaces it where the rules allow; docs/method.md section 7, "One pass per step").
void time_reference_engine(benchmark::State& state, const Case& k) {
  using namespace workability::jobs;
  const detail::RuleTable rules = detail::compile_rules(k.job, k.process.time_step_h);
  detail::TimeStepsRequest request;
  request.by_columns = true;
  for (auto _ : state) {
    Eigen::MatrixXd mass = Eigen::MatrixXd::Zero(rules.phases / 2, 2 * rules.states);
    mass.row(0).head(rules.states) = k.start.transpose();
    benchmark::DoNotOptimize(detail::run_time_steps(rules, k.process, std::move(mass), request));
  }
}

void ExactDistribution_Marin8_240h_LostWork24(benchmark::State& state) {
  const Case k = marin_case();
  for (auto _ : state) benchmark::DoNotOptimize(workability::jobs::exact_distribution(k.job, k.process, k.start));
}
BENCHMARK(ExactDistribution_Marin8_240h_LostWork24)->Unit(benchmark::kMillisecond);

// The shipped studies' penalty: 24 h of re-establishing the spread before work resumes.
void ExactDistribution_Marin8_240h_RestartDelay24(benchmark::State& state) {
  Case k = marin_case();
  k.job.penalty = workability::jobs::Penalty::restart_delay;
  for (auto _ : state) benchmark::DoNotOptimize(workability::jobs::exact_distribution(k.job, k.process, k.start));
}
BENCHMARK(ExactDistribution_Marin8_240h_RestartDelay24)->Unit(benchmark::kMillisecond);

void ExactDistribution_Marin8_240h_RestartDelay24_ReferenceEngine(benchmark::State& state) {
  Case k = marin_case();
  k.job.penalty = workability::jobs::Penalty::restart_delay;
  time_reference_engine(state, k);
}
BENCHMARK(ExactDistribution_Marin8_240h_RestartDelay24_ReferenceEngine)->Unit(benchmark::kMillisecond);

void ExactDistribution_Marin8_24000h_LostWork24(benchmark::State& state) {
  Case k = marin_case();
  k.job.work_h = 24'000.0;
  for (auto _ : state) benchmark::DoNotOptimize(workability::jobs::exact_distribution(k.job, k.process, k.start));
}
BENCHMARK(ExactDistribution_Marin8_24000h_LostWork24)->Unit(benchmark::kMillisecond);

void ExactDistribution_Marin8_24000h_LostWork24_TimeSteps(benchmark::State& state) {
  Case k = marin_case();
  k.job.work_h = 24'000.0;
  workability::jobs::ExactOptions options;
  options.algorithm = workability::jobs::ExactAlgorithm::time_steps;
  for (auto _ : state) benchmark::DoNotOptimize(workability::jobs::exact_distribution(k.job, k.process, k.start, options));
}
BENCHMARK(ExactDistribution_Marin8_24000h_LostWork24_TimeSteps)->Unit(benchmark::kMillisecond);

// The hourly ERA5 South China Sea series in 61 Hs classes 0, 0.1, ..., 6.0 m (a full counted
// chain, as `climate-from-series --dt 1h --classes 0,0.1,...,6.0` makes it); workable Hs < 1.5 m.
const Case* era5_case() {
  using namespace workability;
  static const std::optional<Case> k = []() -> std::optional<Case> {
    const std::string era5 = std::string(WORKABILITY_SHARED_DATA) + "/metocean/ERA5_lon109.94_lat15.51_20000101_20101231.csv";
    if (!std::filesystem::exists(era5)) return std::nullopt;
    climate::series::SeriesReadOptions o;
    o.columns.hs = "swh";
    const auto series = climate::series::read_csv_series(era5, o);
    std::vector<double> limits;
    for (int i = 0; i <= 60; ++i) limits.push_back(0.1 * i);
    const auto states = climate::series::classify(series, limits);
    const auto chain =
        climate::series::full_chain(climate::series::total_counts(climate::series::count_transitions_by_month(states)), 1.0, "all months").chain;
    Case c{climate::stationary_process(chain), climate::stationary_distribution(chain.transition), {}};
    c.job.work_h = 240.0;
    c.job.penalty = jobs::Penalty::lost_work;
    c.job.penalty_h = 24.0;
    for (std::size_t s = 0; s < c.process.state_count(); ++s) {
      c.job.stop_workable.push_back(s < 15);
      c.job.resume_workable.push_back(s < 15);
    }
    return c;
  }();
  return k ? &*k : nullptr;
}

void ExactDistribution_Era5Hourly61_240h_LostWork24(benchmark::State& state) {
  const Case* k = era5_case();
  if (!k) {
    state.SkipWithError("../shared/data/metocean is absent");
    return;
  }
  workability::jobs::ExactOptions options;
  options.threads = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(workability::jobs::exact_distribution(k->job, k->process, k->start, options));
  state.counters["states"] = static_cast<double>(k->process.state_count());
}
// Argument: threads.
BENCHMARK(ExactDistribution_Era5Hourly61_240h_LostWork24)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same job by the reference engine, column by column, which the one-pass engine replaces
// (docs/method.md section 7, "One pass per step").
void ExactDistribution_Era5Hourly61_240h_LostWork24_ReferenceEngine(benchmark::State& state) {
  const Case* k = era5_case();
  if (!k) {
    state.SkipWithError("../shared/data/metocean is absent");
    return;
  }
  time_reference_engine(state, *k);
}
BENCHMARK(ExactDistribution_Era5Hourly61_240h_LostWork24_ReferenceEngine)->Unit(benchmark::kMillisecond);

void MonteCarlo_Marin8_240h_LostWork24(benchmark::State& state) {
  const Case k = marin_case();
  workability::jobs::SimulationOptions options;
  options.realisations = 1'000'000;
  options.threads = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(workability::jobs::simulate(k.job, k.process, k.start, options));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(options.realisations));
}
BENCHMARK(MonteCarlo_Marin8_240h_LostWork24)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same on the 61-state ERA5 chain, the stay tables' set-up included (one simulate call).
void MonteCarlo_Era5Hourly61_240h_LostWork24(benchmark::State& state) {
  const Case* k = era5_case();
  if (!k) {
    state.SkipWithError("../shared/data/metocean is absent");
    return;
  }
  workability::jobs::SimulationOptions options;
  options.realisations = 1'000'000;
  options.threads = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(workability::jobs::simulate(k->job, k->process, k->start, options));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(options.realisations));
}
BENCHMARK(MonteCarlo_Era5Hourly61_240h_LostWork24)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
