#include "jobs/replay.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/parallel.hpp"
#include "jobs/duration_counts.hpp"
#include "jobs/job_rules.hpp"

namespace workability::jobs {

namespace {

struct StartOutcome {
  std::uint32_t elapsed = 0;  // steps; 0: censored
  std::uint32_t waiting = 0;
  std::uint32_t penalty = 0;
  std::uint32_t interruptions = 0;
};

// The job started at slot `first` of the state sequence, stepped through the rule table
// until completion or the end of the sequence.
StartOutcome run_from(const detail::RuleTable& rules, const std::vector<int>& states, std::size_t first) {
  StartOutcome o;
  int q = rules.start_phase;
  for (std::size_t t = first; t < states.size(); ++t) {
    const detail::Action& a = rules.at(q, states[t]);
    o.waiting += a.waiting;
    o.penalty += a.penalty_steps;
    o.interruptions += a.interruption;
    if (a.next_phase < 0) {
      o.elapsed = static_cast<std::uint32_t>(t - first + 1);
      return o;
    }
    q = a.next_phase;
  }
  return StartOutcome{};
}

void check(const JobModel& job, double dt, std::size_t state_count) {
  const auto errors = validate(job, dt, state_count);
  if (!errors.empty()) throw std::invalid_argument(errors.front());
}

}  // namespace

std::vector<std::uint32_t> replay_segment(const JobModel& job, const climate::series::StateSegment& segment, double time_step_h) {
  check(job, time_step_h, job.stop_workable.size());
  const detail::RuleTable rules = detail::compile_rules(job, time_step_h);
  std::vector<std::uint32_t> out(segment.states.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = run_from(rules, segment.states, i).elapsed;
  return out;
}

ReplayResult replay(const JobModel& job, const climate::series::StateSeries& states, const ReplayOptions& options) {
  const double dt = states.time_step_h();
  check(job, dt, states.state_count);
  const detail::RuleTable rules = detail::compile_rules(job, dt);

  // Every start slot, in time order, as (segment, index) pairs; outcomes land in a vector
  // indexed the same way, so the sums below do not depend on the thread count.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> starts;
  starts.reserve(states.valid_slots());
  for (std::size_t g = 0; g < states.segments.size(); ++g)
    for (std::size_t i = 0; i < states.segments[g].states.size(); ++i)
      starts.emplace_back(static_cast<std::uint32_t>(g), static_cast<std::uint32_t>(i));
  std::vector<StartOutcome> outcome(starts.size());

  constexpr std::size_t block = 512;
  parallel_for((starts.size() + block - 1) / block, options.threads, [&](std::size_t b) {
    const std::size_t last = std::min((b + 1) * block, starts.size());
    for (std::size_t k = b * block; k < last; ++k)
      outcome[k] = run_from(rules, states.segments[starts[k].first].states, starts[k].second);
  });

  ReplayResult r;
  std::array<detail::DurationCounts, 13> counts;
  for (std::size_t m = 0; m < 13; ++m) r.by_month[m].month = static_cast<unsigned>(m);
  for (std::size_t k = 0; k < starts.size(); ++k) {
    const auto& seg = states.segments[starts[k].first];
    const std::size_t month = seg.months[starts[k].second];
    const StartOutcome& o = outcome[k];
    for (const std::size_t m : {std::size_t{0}, month}) {
      if (o.elapsed == 0) {
        ++r.by_month[m].censored;
        continue;
      }
      ++r.by_month[m].starts;
      detail::add_job(counts[m], o.elapsed, o.waiting, o.penalty, o.interruptions);
    }
  }
  for (std::size_t m = 0; m < 13; ++m) {
    ReplayStatistics& st = r.by_month[m];
    st.distribution = detail::empirical_distribution(counts[m], dt, rules.shortfall_h);
    if (st.starts == 0) continue;
    const auto n = static_cast<double>(st.starts);
    st.mean_h = mean_h(st.distribution);
    st.std_h = st.starts > 1 ? std_h(st.distribution) * std::sqrt(n / (n - 1.0)) : 0.0;
  }
  return r;
}

}  // namespace workability::jobs
