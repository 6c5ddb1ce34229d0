#include "operations/operation_engine.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "climate/sea_state_paths.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/parallel.hpp"
#include "core/random_streams.hpp"
#include "operations/phase_table.hpp"

namespace workability::operations {

long OperationOnStates::planned_steps() const {
  long n = 0;
  for (const auto& s : steps) n += s.steps;
  return n;
}

std::vector<double> operation_limits(const Operation& op) {
  std::set<double> limits;
  for (const auto& s : op.steps) {
    if (s.kind == StepKind::wait) continue;
    limits.insert(s.limit_hs_m);
    if (s.kind == StepKind::interruptible) limits.insert(s.resume_hs_m);
    if (s.kind == StepKind::window) limits.insert(s.operational_limit_hs_m());
  }
  std::vector<double> out;
  for (double h : limits)
    if (std::isfinite(h)) out.push_back(h);  // an unbounded limit needs no class edge
  return out;
}

namespace {

long whole_steps(double hours, double dt, const std::string& source, const std::string& who, const char* field) {
  const double n = hours / dt;
  const double r = std::round(n);
  if (std::abs(n - r) > 1e-6 || r < 0.0)
    throw InputError(source, who + " field " + field,
                     fmt::format("{:g} h is not a whole number of the climate's {:g} h time steps", hours, dt));
  if (r > jobs::max_work_steps)
    throw InputError(source, who + " field " + field,
                     fmt::format("{:g} h is {:g} time steps, more than the {:g} allowed", hours, r, jobs::max_work_steps));
  return static_cast<long>(r);
}

std::vector<std::uint8_t> flags(const std::vector<bool>& v) { return {v.begin(), v.end()}; }

}  // namespace

OperationOnStates on_states(const Operation& op, const OperationWeather& weather, const std::string& source) {
  for (std::size_t k = 0; k < op.steps.size(); ++k)
    if (!op.steps[k].limits_known())
      throw InputError(source, fmt::format("step {} '{}'", k + 1, op.steps[k].name),
                       op.steps[k].limit_from == LimitFrom::vessel
                           ? "limit_from = \"vessel\" takes the limits of a study's vessel: run the operation in a study ([operation])"
                           : "the step's limits table has not been looked up");
  throw_if_invalid(validate(op), source);
  OperationOnStates o;
  o.operation = op;
  o.time_step_h = weather.chain.time_step_h;
  o.states = weather.states.size();
  const double dt = o.time_step_h;
  for (std::size_t k = 0; k < op.steps.size(); ++k) {
    const OperationStep& s = op.steps[k];
    const std::string who = fmt::format("step {} '{}'", k + 1, s.name);
    StepOnStates st;
    st.name = s.name;
    st.kind = s.kind;
    st.steps = whole_steps(s.hours, dt, source, who, "hours");
    if (st.steps == 0)
      throw InputError(source, who + " field hours", fmt::format("{:g} h is shorter than one time step ({:g} h)", s.hours, dt));
    if (s.kind == StepKind::wait) {
      o.steps.push_back(std::move(st));
      continue;
    }
    st.go = flags(states_within(weather, s.limit_hs_m));
    if (s.kind == StepKind::interruptible) {
      st.start = flags(states_within(weather, s.resume_hs_m));
      st.job.work_h = s.hours;
      st.job.penalty = s.penalty.kind;
      st.job.penalty_h = s.penalty.hours;
      st.job.stop_workable = states_within(weather, s.limit_hs_m);
      st.job.resume_workable = states_within(weather, s.resume_hs_m);
      throw_if_invalid(jobs::validate(st.job, dt, o.states), source, who);
      st.rules = jobs::detail::compile_rules(st.job, dt);
    } else {
      st.start = flags(states_within(weather, s.operational_limit_hs_m()));
      if (!(std::abs(s.contingency_h / dt - std::round(s.contingency_h / dt)) < 1e-6))
        throw InputError(source, who + " field contingency_h",
                         fmt::format("T_C = {:g} h is not a whole number of the climate's {:g} h time steps", s.contingency_h, dt));
      st.reference_steps = whole_steps(s.reference_h(), dt, source, who, "contingency_h");
    }
    o.steps.push_back(std::move(st));
  }
  // The exact engines hold an action per (matrix, state, phase): bound the phases over all steps.
  double phases = 0.0;
  for (const auto& st : o.steps) phases += st.kind == StepKind::interruptible ? st.rules.phases : static_cast<double>(st.steps + 1);
  if (phases * static_cast<double>(o.states) > max_operation_cells)
    throw InputError(source, "field step",
                     fmt::format("the steps need {:g} phases x {} sea states, more than the {:g} cells allowed: use fewer or "
                                 "shorter steps, or a longer time step", phases, o.states, max_operation_cells));
  return o;
}

Eigen::VectorXd window_probability(const Eigen::MatrixXd& p, const std::vector<std::uint8_t>& within, long n) {
  const Eigen::Index S = p.rows();
  Eigen::VectorXd w(S), h(S);
  for (Eigen::Index s = 0; s < S; ++s) w(s) = within[static_cast<std::size_t>(s)] ? 1.0 : 0.0;
  h = w;  // h_1: the present step within
  for (long m = 1; m < n; ++m) h = w.cwiseProduct(p * h);  // h_{m+1}(s) = 1_W(s) sum_j P(s, j) h_m(j)
  return h;
}

StartTable current_state_starts(const OperationOnStates& op, const climate::SeaStateProcess& process, const std::string& source) {
  StartTable table;
  const double p_min = op.operation.window_min_probability;
  for (std::size_t k = 0; k < op.steps.size(); ++k) {
    const StepOnStates& st = op.steps[k];
    if (st.kind != StepKind::window) continue;
    std::vector<std::vector<std::uint8_t>> by_matrix;
    bool any = false;
    double largest = 0.0;
    for (const auto& p : process.matrices) {
      const Eigen::VectorXd h = window_probability(p, st.start, st.reference_steps);
      std::vector<std::uint8_t> allowed(op.states, 0);
      for (std::size_t s = 0; s < op.states; ++s) {
        const double x = h(static_cast<Eigen::Index>(s));
        largest = std::max(largest, x);
        allowed[s] = st.start[s] && x >= p_min * (1.0 - 1e-12) ? 1 : 0;
        any = any || allowed[s];
      }
      by_matrix.push_back(std::move(allowed));
    }
    if (!any) {
      const OperationStep& s = op.operation.steps[k];
      throw InputError(source, fmt::format("step {} '{}'", k + 1, s.name),
                       fmt::format("the window never opens: no sea state gives P(the next {:g} h within {:g} m) >= {:g} "
                                   "(the largest is {:.3g}); lower window_min_probability, shorten the step or its "
                                   "contingency, or use the perfect-forecast rule", s.reference_h(), s.operational_limit_hs_m(),
                                   p_min, largest));
    }
    table.push_back(std::move(by_matrix));
  }
  return table;
}

bool operation_on_path(const OperationOnStates& op, std::span<const int> states, WindowRule rule, const StartTable* starts,
                       const climate::SeaStateProcess* process, OperationOutcome& out) {
  // Written for reading: the rules of operation.hpp walked along the path. The exact engine
  // compiles the same rules into a phase table of its own; tests hold the two together.
  out = OperationOutcome{};
  out.in_step.assign(op.steps.size(), 0);
  const std::size_t T = states.size();
  std::size_t t = 0, window = 0;
  for (std::size_t k = 0; k < op.steps.size(); ++k) {
    const StepOnStates& st = op.steps[k];
    const std::size_t begin = t;
    const auto n = static_cast<std::size_t>(st.steps);
    if (st.kind == StepKind::wait) {
      if (t + n > T) return false;
      t += n;
    } else if (st.kind == StepKind::interruptible) {
      int q = st.rules.start_phase;
      while (true) {
        if (t >= T) return false;
        const jobs::detail::Action& a = st.rules.at(q, states[t]);
        out.waiting += a.waiting;
        out.penalty += a.penalty_steps;
        out.interruptions += a.interruption;
        ++t;
        if (a.next_phase < 0) break;
        q = a.next_phase;
      }
    } else {
      const auto nr = static_cast<std::size_t>(st.reference_steps);
      std::size_t progress = 0;
      while (progress < n) {
        if (t >= T) return false;
        const auto s = static_cast<std::size_t>(states[t]);
        if (progress == 0) {
          if (rule == WindowRule::perfect_forecast) {
            // Look ahead T_R: the first sea state outside OP_LIM, if any, rules out every start
            // up to and including it (each of those windows contains it).
            if (t + nr > T) return false;
            std::size_t bad = t + nr;
            for (std::size_t j = t; j < t + nr; ++j)
              if (!st.start[static_cast<std::size_t>(states[j])]) {
                bad = j;
                break;
              }
            if (bad < t + nr) {
              out.waiting += static_cast<std::uint32_t>(bad - t + 1);
              t = bad + 1;
              continue;
            }
          } else {
            const std::size_t m = process->schedule[(process->offset + t) % process->schedule.size()];
            if (!(*starts)[window][m][s]) {
              ++out.waiting;
              ++t;
              continue;
            }
          }
          ++progress;  // the window opens: this step is worked
          ++t;
          continue;
        }
        if (st.go[s]) {
          ++progress;
          ++t;
          continue;
        }
        // Cut off by the weather: the work done is lost.
        out.penalty += static_cast<std::uint32_t>(progress);
        ++out.waiting;
        ++out.interruptions;
        ++t;
        progress = 0;
        if (op.operation.cut_off == CutOff::fail) {
          out.failed = true;
          out.in_step[k] = static_cast<std::uint32_t>(t - begin);
          out.elapsed = static_cast<std::uint32_t>(t);
          return true;
        }
      }
      ++window;
    }
    out.in_step[k] = static_cast<std::uint32_t>(t - begin);
  }
  out.elapsed = static_cast<std::uint32_t>(t);
  return true;
}

double completed_probability(const OperationDistribution& d) {
  double mass = 0.0;
  for (double x : d.completed.pmf) mass += x;
  return mass;
}

jobs::DurationDistribution conditional(const OperationDistribution& d) {
  jobs::DurationDistribution c = d.completed;
  const double total = completed_probability(d) + c.tail_mass;
  if (total > 0.0) {
    for (double& x : c.pmf) x /= total;
    c.tail_mass /= total;
  }
  return c;
}

namespace {

void check_process(const OperationOnStates& op, const climate::SeaStateProcess& process, const Eigen::VectorXd& start) {
  if (process.state_count() != op.states || static_cast<std::size_t>(start.size()) != op.states)
    throw std::invalid_argument("operation: the process, start and operation have different numbers of states");
  if (std::abs(process.time_step_h - op.time_step_h) > 1e-9)
    throw std::invalid_argument("operation: the process and the operation have different time steps");
  if (std::abs(start.sum() - 1.0) > 1e-9 || start.minCoeff() < 0.0)
    throw std::invalid_argument("operation: the start probability is not a probability vector");
}

}  // namespace

OperationDistribution exact_distribution(const OperationOnStates& op, const climate::SeaStateProcess& process,
                                         const Eigen::VectorXd& start, WindowRule rule, const StartTable& starts,
                                         const jobs::ExactOptions& options) {
  check_process(op, process, start);
  if (rule == WindowRule::perfect_forecast) return detail::exact_perfect_forecast(op, process, start, options);
  const detail::PhaseTable table = detail::compile_phases(op, WindowRule::current_state, starts, process.matrices.size());
  const int Q = table.phases;
  const auto S = static_cast<Eigen::Index>(op.states);
  std::vector<detail::Transition> transitions;
  for (const auto& p : process.matrices) transitions.push_back(detail::sparse_of(p));

  OperationDistribution out;
  out.completed.time_step_h = op.time_step_h;
  out.mean_step_h.assign(op.steps.size(), 0.0);
  // mass(q, s): probability of being in phase q with sea state s at the start of a step.
  Eigen::MatrixXd mass = Eigen::MatrixXd::Zero(Q, S), after(Q, S);
  for (Eigen::Index s = 0; s < S; ++s) mass(table.entry[0], s) = start(s);
  double waiting = 0.0, penalty = 0.0, interruptions = 0.0;
  std::vector<double> in_step(op.steps.size(), 0.0);
  for (std::size_t t = 0; t < options.max_steps; ++t) {
    if (t % 64 == 0) throw_if_interrupted();
    const std::size_t m = process.schedule[(process.offset + t) % process.schedule.size()];
    const detail::PhaseAction* act = table.act[m].data();
    after.setZero();
    double finished = 0.0;
    for (Eigen::Index s = 0; s < S; ++s) {
      const double* col = mass.col(s).data();
      double* dst = after.col(s).data();
      const detail::PhaseAction* a = act + static_cast<std::size_t>(s) * static_cast<std::size_t>(Q);
      for (int q = 0; q < Q; ++q) {
        const double x = col[q];
        if (x == 0.0) continue;
        in_step[table.step_of_phase[static_cast<std::size_t>(q)]] += x;
        const detail::PhaseAction& p = a[q];
        waiting += p.waiting * x;
        interruptions += p.interruption * x;
        penalty += p.penalty * x;
        if (p.next >= 0) dst[p.next] += x;
        else if (p.next == detail::done_phase) finished += x;
        else out.failed += x;
      }
    }
    out.completed.pmf.push_back(finished);
    // The sea state moves on: mass(q, j) = sum_i after(q, i) P(i, j).
    mass.setZero();
    detail::add_moved(transitions[m], process.matrices[m], after, mass);
    const double remaining = mass.sum();
    if (remaining < options.tail_tolerance || t + 1 == options.max_steps) {
      out.completed.tail_mass = remaining;
      break;
    }
  }
  detail::set_expectations(out, waiting, penalty, interruptions, in_step, op.time_step_h);
  return out;
}

namespace {

__extension__ typedef unsigned __int128 Wide;  // exact sums of squared durations (GCC and Clang)

// Integer sums over realisations (or replay starts) that ended, so that the result does not
// depend on the order in which they are added (docs/architecture.md, "Parallel work").
struct Counts {
  std::vector<std::uint64_t> histogram;  // [e - 1]: completed operations of e steps
  std::uint64_t ended = 0, completed = 0, failed = 0;
  std::uint64_t waiting = 0, penalty = 0, interruptions = 0;
  std::uint64_t elapsed = 0;  // over completed
  Wide elapsed_squared = 0;  // exact, so that the merge order does not matter
  std::vector<std::uint64_t> in_step;
  void add(const OperationOutcome& o) {
    ++ended;
    waiting += o.waiting;
    penalty += o.penalty;
    interruptions += o.interruptions;
    if (in_step.size() < o.in_step.size()) in_step.resize(o.in_step.size(), 0);
    for (std::size_t k = 0; k < o.in_step.size(); ++k) in_step[k] += o.in_step[k];
    if (o.failed) {
      ++failed;
      return;
    }
    ++completed;
    elapsed += o.elapsed;
    elapsed_squared += static_cast<Wide>(o.elapsed) * o.elapsed;
    if (histogram.size() < o.elapsed) histogram.resize(o.elapsed, 0);
    ++histogram[o.elapsed - 1];
  }
  void merge(const Counts& c) {
    if (histogram.size() < c.histogram.size()) histogram.resize(c.histogram.size(), 0);
    for (std::size_t i = 0; i < c.histogram.size(); ++i) histogram[i] += c.histogram[i];
    if (in_step.size() < c.in_step.size()) in_step.resize(c.in_step.size(), 0);
    for (std::size_t i = 0; i < c.in_step.size(); ++i) in_step[i] += c.in_step[i];
    ended += c.ended;
    completed += c.completed;
    failed += c.failed;
    waiting += c.waiting;
    penalty += c.penalty;
    interruptions += c.interruptions;
    elapsed += c.elapsed;
    elapsed_squared += c.elapsed_squared;
  }
};

OperationDistribution distribution_of(const Counts& c, double dt, std::size_t steps) {
  OperationDistribution d;
  d.completed.time_step_h = dt;
  d.mean_step_h.assign(steps, 0.0);
  if (c.ended == 0) return d;
  const auto n = static_cast<double>(c.ended);
  for (auto x : c.histogram) d.completed.pmf.push_back(static_cast<double>(x) / n);
  d.failed = static_cast<double>(c.failed) / n;
  std::vector<double> in_step(steps, 0.0);
  for (std::size_t k = 0; k < steps && k < c.in_step.size(); ++k) in_step[k] = static_cast<double>(c.in_step[k]) / n;
  detail::set_expectations(d, static_cast<double>(c.waiting) / n, static_cast<double>(c.penalty) / n,
                           static_cast<double>(c.interruptions) / n, in_step, dt);
  return d;
}

void moments(const Counts& c, double dt, double& mean, double& std) {
  mean = std = 0.0;
  if (c.completed == 0) return;
  const auto n = static_cast<double>(c.completed);
  const double sum = static_cast<double>(c.elapsed);
  mean = sum / n * dt;
  if (c.completed > 1) {
    const double var = std::max(0.0, (static_cast<double>(c.elapsed_squared) - sum * sum / n) / (n - 1.0));
    std = std::sqrt(var) * dt;
  }
}

}  // namespace

OperationSimulation simulate(const OperationOnStates& op, const climate::SeaStateProcess& process, const Eigen::VectorXd& start,
                             WindowRule rule, const StartTable& starts, const jobs::SimulationOptions& options) {
  check_process(op, process, start);
  if (options.realisations == 0) throw std::invalid_argument("realisations = 0 violates: > 0");
  const auto samplers = climate::make_samplers(process);
  long lookahead = 0;
  for (const auto& s : op.steps) lookahead = std::max(lookahead, s.reference_steps);
  const std::size_t first_length = static_cast<std::size_t>(2 * op.planned_steps() + 2 * lookahead + 64);
  constexpr std::size_t block = 1024;
  const std::size_t blocks = (options.realisations + block - 1) / block;
  const int threads = thread_count(options.threads, blocks);
  // Each block's integer sums go into the total as the block ends: integers, so the result does
  // not depend on the order, and memory stays one histogram per running block.
  Counts total;
  std::mutex merge;
  parallel_for(blocks, threads, [&](std::size_t b) {
    Counts block_counts;
    std::vector<int> path;
    OperationOutcome outcome;
    const std::size_t last = std::min((b + 1) * block, options.realisations);
    for (std::size_t k = b * block; k < last; ++k) {
      auto engine = make_fast_engine(options.seed, k);
      path.assign(1, climate::draw_state(start, static_cast<double>(engine()) * 0x1p-32));
      std::size_t length = first_length;
      while (true) {
        // The path is drawn ahead of the operation (the perfect forecast looks into it) and
        // lengthened, from the same stream, when the operation outlasts it.
        while (path.size() < length) {
          const std::size_t t = path.size() - 1;
          path.push_back(samplers[process.schedule[(process.offset + t) % process.schedule.size()]].next(
              path.back(), static_cast<std::uint32_t>(engine())));
        }
        if (operation_on_path(op, path, rule, &starts, &process, outcome)) break;
        if (length >= options.max_steps)
          throw std::runtime_error(fmt::format("realisation {} of the operation did not end within {} steps", k, options.max_steps));
        length = std::min(2 * length, options.max_steps);
      }
      block_counts.add(outcome);
    }
    const std::lock_guard<std::mutex> lock(merge);
    total.merge(block_counts);
  });
  OperationSimulation r;
  r.realisations = total.ended;
  r.distribution = distribution_of(total, op.time_step_h, op.steps.size());
  moments(total, op.time_step_h, r.mean_h, r.std_h);
  r.standard_error_h = total.completed > 0 ? r.std_h / std::sqrt(static_cast<double>(total.completed)) : 0.0;
  return r;
}

std::array<OperationReplay, 13> replay(const OperationOnStates& op, const climate::series::StateSeries& history, int threads) {
  if (history.state_count != op.states) throw std::invalid_argument("replay: the history and the operation have different states");
  if (std::abs(history.time_step_h() - op.time_step_h) > 1e-9)
    throw std::invalid_argument("replay: the history and the operation have different time steps");
  std::vector<std::pair<std::uint32_t, std::uint32_t>> starts;
  for (std::size_t g = 0; g < history.segments.size(); ++g)
    for (std::size_t i = 0; i < history.segments[g].states.size(); ++i)
      starts.emplace_back(static_cast<std::uint32_t>(g), static_cast<std::uint32_t>(i));
  constexpr std::size_t block = 1024;
  const std::size_t blocks = (starts.size() + block - 1) / block;
  std::vector<std::array<Counts, 13>> partial(blocks);
  std::vector<std::array<std::size_t, 13>> censored(blocks, std::array<std::size_t, 13>{});
  parallel_for(blocks, threads, [&](std::size_t b) {
    OperationOutcome o;
    const std::size_t last = std::min((b + 1) * block, starts.size());
    for (std::size_t k = b * block; k < last; ++k) {
      const auto& seg = history.segments[starts[k].first];
      const std::size_t i = starts[k].second;
      const std::size_t month = seg.months[i];
      const std::span<const int> path(seg.states.data() + i, seg.states.size() - i);
      const bool ended = operation_on_path(op, path, WindowRule::perfect_forecast, nullptr, nullptr, o);
      for (const std::size_t m : {std::size_t{0}, month}) {
        if (ended) partial[b][m].add(o);
        else ++censored[b][m];
      }
    }
  });
  std::array<OperationReplay, 13> out;
  for (std::size_t m = 0; m < 13; ++m) {
    Counts c;
    std::size_t cens = 0;
    for (std::size_t b = 0; b < blocks; ++b) {
      c.merge(partial[b][m]);
      cens += censored[b][m];
    }
    OperationReplay& r = out[m];
    r.month = static_cast<unsigned>(m);
    r.starts = c.ended;
    r.censored = cens;
    r.distribution = distribution_of(c, op.time_step_h, op.steps.size());
    moments(c, op.time_step_h, r.mean_h, r.std_h);
  }
  return out;
}

}  // namespace workability::operations
