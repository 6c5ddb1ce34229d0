#include "jobs/job_duration.hpp"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "climate/sea_state_paths.hpp"
#include "core/interrupt.hpp"
#include "core/parallel.hpp"
#include "core/random_streams.hpp"
#include "jobs/duration_counts.hpp"
#include "jobs/job_rules.hpp"
#include "jobs/level_passages.hpp"
#include "jobs/time_steps.hpp"
#include "jobs/stay_sampler.hpp"

namespace workability::jobs {

double duration_at(const DurationDistribution& d, std::size_t k) {
  return static_cast<double>(k) * d.time_step_h - d.shortfall_h;
}

double mean_h(const DurationDistribution& d) {
  double sum = 0.0, mass = 0.0;
  for (std::size_t k = 0; k < d.pmf.size(); ++k) {
    sum += d.pmf[k] * duration_at(d, k + 1);
    mass += d.pmf[k];
  }
  return mass > 0.0 ? sum / mass : 0.0;  // conditional on completion within the horizon
}

double std_h(const DurationDistribution& d) {
  const double m = mean_h(d);
  double sum = 0.0, mass = 0.0;
  for (std::size_t k = 0; k < d.pmf.size(); ++k) {
    const double x = duration_at(d, k + 1) - m;
    sum += d.pmf[k] * x * x;
    mass += d.pmf[k];
  }
  return mass > 0.0 ? std::sqrt(sum / mass) : 0.0;
}

double quantile_h(const DurationDistribution& d, double p) {
  if (!(p > 0.0 && p < 1.0)) throw std::invalid_argument("quantile probability must be in (0, 1)");
  double cumulative = 0.0;
  for (std::size_t k = 0; k < d.pmf.size(); ++k) {
    cumulative += d.pmf[k];
    // A relative guard against round-off in the summation (probabilities ~ 1e-16).
    if (cumulative >= p - 1e-12) return duration_at(d, k + 1);
  }
  throw std::domain_error(fmt::format("quantile {} lies in the unresolved tail (mass {:.3g})", p, d.tail_mass));
}

namespace {

void check_inputs(const JobModel& job, const climate::SeaStateProcess& process, const Eigen::VectorXd& start) {
  const auto errors = validate(job, process.time_step_h, process.state_count());
  if (!errors.empty()) throw std::invalid_argument(errors.front());
  if (static_cast<std::size_t>(start.size()) != process.state_count())
    throw std::invalid_argument("start probability size differs from the number of states");
  if (std::abs(start.sum() - 1.0) > 1e-9 || start.minCoeff() < 0.0)
    throw std::invalid_argument("start probability must be a probability vector");
}

}  // namespace

namespace {

// The step-by-step engine (time_steps.hpp) from the job's start: progress 0, work off.
DurationDistribution exact_by_time_steps(const JobModel& job, const climate::SeaStateProcess& process,
                                         const Eigen::VectorXd& start_probability, const ExactOptions& options) {
  const detail::RuleTable rules = detail::compile_rules(job, process.time_step_h);
  const int S = rules.states;
  Eigen::MatrixXd mass = Eigen::MatrixXd::Zero(rules.phases / 2, 2 * S);
  for (int s = 0; s < S; ++s) mass(0, s) = start_probability(s);
  detail::TimeStepsRequest request;
  request.tail_tolerance = options.tail_tolerance;
  request.max_steps = options.max_steps;
  request.threads = options.threads;
  const detail::TimeStepsRun run = detail::run_time_steps(rules, process, std::move(mass), request);
  DurationDistribution out;
  out.time_step_h = process.time_step_h;
  out.shortfall_h = rules.shortfall_h;
  out.pmf = run.finished;
  out.tail_mass = run.remaining;
  out.mean_interruptions = run.interruptions;
  out.mean_waiting_h = run.waiting_steps * process.time_step_h;
  out.mean_penalty_h = run.penalty_steps * process.time_step_h;
  return out;
}

}  // namespace

DurationDistribution exact_distribution(const JobModel& job, const climate::SeaStateProcess& process,
                                        const Eigen::VectorXd& start_probability, const ExactOptions& options) {
  check_inputs(job, process, start_probability);
  if (options.algorithm != ExactAlgorithm::time_steps) {
    detail::LevelPassageOutcome fast = detail::level_passage_distribution(job, process, start_probability, options);
    if (fast.distribution) return std::move(*fast.distribution);
    if (options.algorithm == ExactAlgorithm::level_passages)
      throw std::invalid_argument("exact by level passages does not apply: " + fast.reason);
  }
  return exact_by_time_steps(job, process, start_probability, options);
}

DurationDistribution mixture(const std::vector<DurationDistribution>& parts, const std::vector<double>& weight) {
  if (parts.empty() || parts.size() != weight.size()) throw std::invalid_argument("mixture: one weight per distribution");
  DurationDistribution out;
  out.time_step_h = parts.front().time_step_h;
  out.shortfall_h = parts.front().shortfall_h;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const DurationDistribution& d = parts[i];
    if (std::abs(d.time_step_h - out.time_step_h) > 1e-12 || std::abs(d.shortfall_h - out.shortfall_h) > 1e-12)
      throw std::invalid_argument("mixture: distributions on different grids");
    if (d.pmf.size() > out.pmf.size()) out.pmf.resize(d.pmf.size(), 0.0);
    for (std::size_t k = 0; k < d.pmf.size(); ++k) out.pmf[k] += weight[i] * d.pmf[k];
    out.tail_mass += weight[i] * d.tail_mass;
    out.mean_interruptions += weight[i] * d.mean_interruptions;
    out.mean_waiting_h += weight[i] * d.mean_waiting_h;
    out.mean_penalty_h += weight[i] * d.mean_penalty_h;
  }
  return out;
}

namespace {

struct Accumulator {
  detail::DurationCounts counts;
  std::vector<StepOutcome>* outcomes = nullptr;  // realisation k at [k], when kept
  std::uint64_t elapsed = 0;
  std::uint64_t elapsed_squared = 0;  // overflow checked when accumulating
  void merge(const Accumulator& o) {
    detail::add_counts(counts, o.counts);
    elapsed += o.elapsed;
    elapsed_squared += o.elapsed_squared;
  }
};

void record(Accumulator& acc, std::uint64_t elapsed, std::uint64_t waiting, std::uint64_t penalty,
            std::uint64_t interruptions, long steps_needed, std::size_t k) {
  // Bookkeeping identity of job_model.hpp: elapsed = work + waiting + penalty, in steps.
  if (elapsed != static_cast<std::uint64_t>(steps_needed) + waiting + penalty)
    throw std::logic_error(fmt::format("realisation {}: elapsed {} != work {} + waiting {} + penalty {} steps", k,
                                       elapsed, steps_needed, waiting, penalty));
  detail::add_job(acc.counts, elapsed, waiting, penalty, interruptions);
  acc.elapsed += elapsed;
  if (elapsed > (1ULL << 31) || acc.elapsed_squared > UINT64_MAX - elapsed * elapsed)
    throw std::overflow_error("too many or too long realisations for the integer statistics");
  acc.elapsed_squared += elapsed * elapsed;
  if (acc.outcomes) {
    if (elapsed > UINT32_MAX) throw std::overflow_error("a realisation too long to keep its outcome");
    (*acc.outcomes)[k] = StepOutcome{static_cast<std::uint32_t>(elapsed), static_cast<std::uint32_t>(waiting),
                                     static_cast<std::uint32_t>(penalty), static_cast<std::uint32_t>(interruptions)};
  }
}

// Seasonal processes: one transition drawn per step, with the matrix of that step.
void simulate_range_stepwise(const detail::RuleTable& rules, const climate::SeaStateProcess& process,
                             const std::vector<climate::TransitionSampler>& samplers, const Eigen::VectorXd& start,
                             const SimulationOptions& options, std::size_t first, std::size_t last, Accumulator& acc) {
  for (std::size_t k = first; k < last; ++k) {
    auto engine = make_fast_engine(options.seed, k);
    int s = climate::draw_state(start, static_cast<double>(engine()) * 0x1p-32);
    int q = rules.start_phase;
    std::uint64_t waiting = 0, penalty = 0, interruptions = 0, t = 0;
    while (true) {
      const detail::Action& act = rules.at(q, s);
      waiting += act.waiting;
      interruptions += act.interruption;
      penalty += act.penalty_steps;
      if (act.next_phase < 0) break;
      q = act.next_phase;
      s = samplers[process.schedule[(process.offset + t) % process.schedule.size()]].next(s, static_cast<std::uint32_t>(engine()));
      if (++t >= options.max_steps)
        throw std::runtime_error(fmt::format("realisation {} did not finish within {} steps", k, options.max_steps));
    }
    record(acc, t + 1, waiting, penalty, interruptions, rules.steps_needed, k);
  }
}

// Stationary processes: stay by stay (docs/method.md section 7, "Monte Carlo by stays"). Work
// that is on goes on for as long as the sea state stays within the stop limit, and work that is
// off waits for as long as it stays outside the resume limit, so one realisation alternates
// whole stays in those two sets, each drawn at once with its exit state (jobs/stay_sampler.hpp).
// Within a worked stay the restart delay is served first and the rest is progress; the stay's
// exit is an interruption, with its penalty, and begins the wait. The law of the path is that
// of step-by-step sampling, and the rules are those of job_model.hpp; a test holds this engine
// to the exact distribution.
struct StayModel {
  detail::StaySampler worked;   // stays within the stop limit
  detail::StaySampler waiting;  // stays outside the resume limit
  std::vector<bool> resume;
  std::uint64_t steps_needed = 0;
  std::uint64_t penalty_steps = 0;
  Penalty penalty = Penalty::none;
  static std::vector<bool> outside(const std::vector<bool>& set) {
    std::vector<bool> out(set.size());
    for (std::size_t i = 0; i < set.size(); ++i) out[i] = !set[i];
    return out;
  }
  StayModel(const JobModel& job, const detail::RuleTable& rules, const Eigen::MatrixXd& p, double dt)
      : worked(p, job.stop_workable,
               static_cast<std::uint64_t>(rules.steps_needed) + static_cast<std::uint64_t>(std::llround(job.penalty_h / dt))),
        waiting(p, outside(job.resume_workable)), resume(job.resume_workable),
        steps_needed(static_cast<std::uint64_t>(rules.steps_needed)),
        penalty_steps(static_cast<std::uint64_t>(std::llround(job.penalty_h / dt))), penalty(job.penalty) {}
};

void simulate_range_stays(const StayModel& model, const Eigen::VectorXd& start, const SimulationOptions& options,
                          std::size_t first, std::size_t last, Accumulator& acc) {
  const auto cap = static_cast<std::uint64_t>(options.max_steps);
  const std::uint64_t n = model.steps_needed;
  for (std::size_t k = first; k < last; ++k) {
    auto engine = make_fast_engine(options.seed, k);
    auto next32 = [&engine] { return static_cast<std::uint32_t>(engine()); };
    int s = climate::draw_state(start, static_cast<double>(engine()) * 0x1p-32);
    std::uint64_t t = 0, waiting = 0, penalty = 0, interruptions = 0, progress = 0, delay = 0;
    auto wait_from = [&](int state) {  // the steps outside the resume limit, from `state` on
      const auto stay = model.waiting.draw(state, cap - std::min(t, cap), next32);
      t += stay.length;
      waiting += stay.length;
      if (t >= cap) throw std::runtime_error(fmt::format("realisation {} did not finish within {} steps", k, cap));
      return stay.exit;
    };
    if (!model.resume[static_cast<std::size_t>(s)]) s = wait_from(s);  // the first start needs the resume limit
    while (true) {
      const std::uint64_t to_finish = delay + (n - progress);
      const auto stay = model.worked.draw(s, to_finish, next32);
      if (stay.length >= to_finish) {  // done within this stay: the delay served, then the work
        t += to_finish;
        penalty += delay;
        break;
      }
      const std::uint64_t served = std::min(stay.length, delay);
      t += stay.length;
      penalty += served;
      delay -= served;
      progress += stay.length - served;
      // The exit step: an interruption (job_model.hpp), waited, with the penalty.
      ++interruptions;
      if (model.penalty == Penalty::lost_work) {
        const std::uint64_t lost = std::min(progress, model.penalty_steps);
        progress -= lost;
        penalty += lost;
      } else if (model.penalty == Penalty::restart_delay) {
        delay = model.penalty_steps;
      }
      s = wait_from(stay.exit);
    }
    record(acc, t, waiting, penalty, interruptions, model.steps_needed, k);
  }
}

}  // namespace

SimulationResult simulate(const JobModel& job, const climate::SeaStateProcess& process,
                          const Eigen::VectorXd& start_probability, const SimulationOptions& options) {
  check_inputs(job, process, start_probability);
  if (options.realisations == 0) throw std::invalid_argument("realisations = 0 violates: > 0");
  const detail::RuleTable rules = detail::compile_rules(job, process.time_step_h);
  const auto samplers = climate::make_samplers(process);
  const bool seasonal = process.schedule.size() > 1;
  // Stay tables only for a stationary process (a schedule of one matrix).
  const std::optional<StayModel> stays =
      seasonal ? std::nullopt : std::optional<StayModel>(std::in_place, job, rules, process.matrices.front(), process.time_step_h);
  // Realisations are handed out in blocks; each uses its own stream (seed, k), each block its
  // own accumulator, and the sums are integers merged in block order, so the result is the
  // same for any number of threads.
  constexpr std::size_t block = 2048;
  const std::size_t blocks = (options.realisations + block - 1) / block;
  const int threads = thread_count(options.threads, blocks);
  std::vector<Accumulator> partial(blocks);
  std::vector<StepOutcome> outcomes(options.keep_outcomes ? options.realisations : 0);
  if (options.keep_outcomes)
    for (auto& p : partial) p.outcomes = &outcomes;
  parallel_for(blocks, threads, [&](std::size_t b) {
    const std::size_t first = b * block, last = std::min(first + block, options.realisations);
    if (seasonal)
      simulate_range_stepwise(rules, process, samplers, start_probability, options, first, last, partial[b]);
    else
      simulate_range_stays(*stays, start_probability, options, first, last, partial[b]);
  });
  Accumulator total;
  for (const auto& p : partial) total.merge(p);

  SimulationResult r;
  r.realisations = total.counts.jobs;
  r.threads_used = threads;
  const double dt = process.time_step_h;
  const auto n = static_cast<double>(total.counts.jobs);
  r.distribution = detail::empirical_distribution(total.counts, dt, rules.shortfall_h);
  const double mean_steps = static_cast<double>(total.elapsed) / n;
  r.mean_h = mean_steps * dt - rules.shortfall_h;
  if (total.counts.jobs > 1) {
    // Sample variance with N / (N - 1), computed from integer sums (exact up to the division).
    const double sum = static_cast<double>(total.elapsed);
    const double sum2 = static_cast<double>(total.elapsed_squared);
    const double var_steps = std::max(0.0, (sum2 - sum * sum / n) / (n - 1.0));
    r.std_h = std::sqrt(var_steps) * dt;
  }
  r.standard_error_h = r.std_h / std::sqrt(n);
  r.outcomes = std::move(outcomes);
  return r;
}

}  // namespace workability::jobs
