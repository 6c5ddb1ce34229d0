// Job-duration engine performance (issue 2): the exact distribution for the MARIN 8-state
// North Sea chain and a 240 h job with lost-work:24 (target < 5 ms), and Monte Carlo
// throughput for the same case (target >= 2 million realisations per second on 2 cores).
// Workable: states 1..3 (Hs < 3 m). Run: build/bench/bench_jobs
#include <benchmark/benchmark.h>

#include "climate/io/climate_reader.hpp"
#include "jobs/job_duration.hpp"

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

void ExactDistribution_Marin8_240h_LostWork24(benchmark::State& state) {
  const Case k = marin_case();
  for (auto _ : state) benchmark::DoNotOptimize(workability::jobs::exact_distribution(k.job, k.process, k.start));
}
BENCHMARK(ExactDistribution_Marin8_240h_LostWork24)->Unit(benchmark::kMillisecond);

void MonteCarlo_Marin8_240h_LostWork24(benchmark::State& state) {
  const Case k = marin_case();
  workability::jobs::SimulationOptions options;
  options.realisations = 1'000'000;
  options.threads = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(workability::jobs::simulate(k.job, k.process, k.start, options));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(options.realisations));
}
BENCHMARK(MonteCarlo_Marin8_240h_LostWork24)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
