#include "jobs/level_passages.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>
#include <unsupported/Eigen/FFT>

#include "core/parallel.hpp"
#include "jobs/job_rules.hpp"
#include "jobs/time_steps.hpp"

namespace workability::jobs::detail {

namespace {

using Complex = std::complex<double>;
using ComplexMatrix = Eigen::Matrix<Complex, Eigen::Dynamic, Eigen::Dynamic>;

// Jobs shorter than this [steps of work] go step by step under `automatic` without trying.
constexpr long kShortestAutomatic = 64;
constexpr std::size_t kLongestAutomaticPassage = 100'000;
// The longest Fourier grid tried [steps]; beyond it the time-step engine is used.
constexpr std::size_t kLongestTransform = std::size_t{1} << 24;

// The job with the same rules and `steps` whole steps of work: the first K levels, or one
// passage with K levels below it.
JobModel job_of_steps(const JobModel& job, long steps, double dt) {
  JobModel j = job;
  j.work_h = static_cast<double>(steps) * dt;
  return j;
}

// The smallest 2^a 3^b 5^c >= n (lengths the FFT handles without a slow prime factor).
std::size_t smooth_length(double n) {
  const auto target = static_cast<std::size_t>(std::ceil(std::max(n, 16.0)));
  std::size_t best = std::size_t{1} << 40;
  for (std::size_t a = 1; a < best; a *= 2)
    for (std::size_t b = a; b < best; b *= 3)
      for (std::size_t c = b; c < best; c *= 5)
        if (c >= target) {
          best = c;
          break;
        }
  return best;
}

// Truncated power series in e (z = 1 + e) with matrix coefficients: value, first and second
// coefficient, enough for the mean and variance of a sum of passages.
struct Jet {
  Eigen::MatrixXd v0, v1, v2;
};

Jet multiply(const Jet& a, const Jet& b) {
  return {a.v0 * b.v0, a.v0 * b.v1 + a.v1 * b.v0, a.v0 * b.v2 + a.v1 * b.v1 + a.v2 * b.v0};
}

Jet power(Jet base, long exponent) {
  const auto w = base.v0.rows();
  Jet out{Eigen::MatrixXd::Identity(w, w), Eigen::MatrixXd::Zero(w, w), Eigen::MatrixXd::Zero(w, w)};
  for (; exponent > 0; exponent >>= 1) {
    if (exponent & 1) out = multiply(out, base);
    if (exponent > 1) base = multiply(base, base);
  }
  return out;
}

ComplexMatrix power(ComplexMatrix base, long exponent) {
  ComplexMatrix out = ComplexMatrix::Identity(base.rows(), base.cols());
  for (; exponent > 0; exponent >>= 1) {
    if (exponent & 1) out = out * base;
    if (exponent > 1) base = base * base;
  }
  return out;
}

// A series by index d, folded onto [0, N): the Fourier grid sees d mod N.
std::vector<Complex> half_spectrum(Eigen::FFT<double>& fft, const std::vector<double>& series, std::size_t N) {
  std::vector<double> folded(N, 0.0);
  for (std::size_t d = 0; d < series.size(); ++d) folded[d % N] += series[d];
  std::vector<Complex> out;
  fft.fwd(out, folded);
  return out;
}

struct Passages {
  long levels_below = 0;                     // K
  std::vector<TimeStepsRun> runs;            // [a]: from a hit in sea state hits[a]
  double floor_per_passage = 0.0;            // max over a of the floor bound at depth K
  double floor_per_passage_higher = 0.0;     // the same at depth K - probe (see choose_levels)
  long probe = 0;
};

// One level's passage from each hit state: progress K (the level) with K levels below it, work
// on, the sea state moving on from the hit state; it ends at the first step that reaches K + 1.
// With lost work, mass interrupted in rows below the lost steps P would be rolled back past
// zero: in the passage from a level k > K that mass would fall further than this table lets it,
// so its sum bounds the probability that the two passages differ (until the first such
// interruption they are the same path); per row it also bounds the same for a depth K - j
// (rows below P + j).
Passages run_passages(const JobModel& job, const climate::SeaStateProcess& process, const std::vector<int>& hits, long K,
                      long lost_steps, double tail, std::size_t max_steps, int threads) {
  const double dt = process.time_step_h;
  const RuleTable rules = compile_rules(job_of_steps(job, K + 1, dt), dt);
  const int S = rules.states;
  const long levels = rules.phases / 2 / rules.steps_needed;
  Passages out;
  out.levels_below = K;
  out.runs.resize(hits.size());
  parallel_for(hits.size(), threads, [&](std::size_t a) {
    Eigen::MatrixXd mass = Eigen::MatrixXd::Zero(rules.phases / 2, 2 * S);
    mass.row(K * levels).rightCols(S) = process.matrices.front().row(hits[a]);
    TimeStepsRequest request;
    request.tail_tolerance = tail;
    request.max_steps = max_steps;
    request.first_progress = K;
    request.finished_by_state = true;
    request.interrupted_by_row = lost_steps > 0;
    out.runs[a] = run_time_steps(rules, process, std::move(mass), request);
  });
  if (lost_steps > 0) {
    out.probe = std::max<long>(1, (K - lost_steps) / 2);
    for (const auto& r : out.runs) {
      double below = 0.0, higher = 0.0;
      for (long row = 0; row < lost_steps + out.probe && row <= K; ++row) {
        (row < lost_steps ? below : higher) += r.interrupted_by_row[static_cast<std::size_t>(row)];
      }
      out.floor_per_passage = std::max(out.floor_per_passage, below);
      out.floor_per_passage_higher = std::max(out.floor_per_passage_higher, below + higher);
    }
  }
  return out;
}

}  // namespace

LevelPassageOutcome level_passage_distribution(const JobModel& job, const climate::SeaStateProcess& process,
                                               const Eigen::VectorXd& start_probability, const ExactOptions& options,
                                               long levels) {
  LevelPassageOutcome outcome;
  if (process.matrices.size() != 1 || process.schedule.size() != 1) {
    outcome.reason = "the process is seasonal (the passage between levels depends on the date)";
    return outcome;
  }
  const double dt = process.time_step_h;
  const RuleTable rules = compile_rules(job, dt);
  const int S = rules.states;
  const long n = rules.steps_needed;
  const long lost_steps = job.penalty == Penalty::lost_work ? std::lround(job.penalty_h / dt) : 0;
  if (options.algorithm == ExactAlgorithm::automatic && n < kShortestAutomatic) {
    outcome.reason = fmt::format("a job of {} steps of work is quick step by step", n);
    return outcome;
  }
  std::vector<int> hits;  // sea states in which a level can be reached: work goes on there
  std::vector<int> hit_index(static_cast<std::size_t>(S), -1);
  for (int s = 0; s < S; ++s)
    if (job.stop_workable[static_cast<std::size_t>(s)]) {
      hit_index[static_cast<std::size_t>(s)] = static_cast<int>(hits.size());
      hits.push_back(s);
    }
  if (hits.empty()) {
    outcome.reason = "no sea state is workable";
    return outcome;
  }
  // The method's own truncations share a hundredth of the tail tolerance: the floor bound, the
  // passages' unfinished tails (times the number of passages) and the first levels' tail.
  const double budget = 0.01 * options.tail_tolerance;

  // 1. K: enough levels below that the floor of lost work is out of reach (docs/method.md
  //    section 7). Without lost work progress never falls and one level suffices.
  // Under `automatic` a passage that has not ended in kLongestAutomaticPassage steps (a sea
  // state that traps the job, say) sends the job to the time-step engine without more cost.
  const std::size_t passage_steps =
      options.algorithm == ExactAlgorithm::automatic ? std::min(options.max_steps, kLongestAutomaticPassage) : options.max_steps;
  long K = levels > 0 ? levels : lost_steps > 0 ? std::max<long>(8 * lost_steps, 32) : 1;
  Passages passages;
  for (int attempt = 0;; ++attempt) {
    if (4 * K > n) {
      outcome.reason = fmt::format("the job ({} steps of work) is shorter than four times the {} levels the floor of lost work reaches", n, K);
      return outcome;
    }
    passages = run_passages(job, process, hits, K, lost_steps, 0.4 * budget / static_cast<double>(n - K), passage_steps,
                            options.threads);
    outcome.floor_bound = static_cast<double>(n - K) * passages.floor_per_passage;
    if (outcome.floor_bound <= 0.4 * budget || levels > 0) break;
    if (attempt == 3) {
      outcome.reason = fmt::format("the floor of lost work is felt {} levels up ({:.3g} per passage)", K, passages.floor_per_passage);
      return outcome;
    }
    // The bound falls about geometrically with depth: its rate over the probe's rows says how
    // much deeper the table must go.
    const double below = passages.floor_per_passage, higher = passages.floor_per_passage_higher;
    if (below > 0.0 && higher > below) {
      const double rate = std::log(higher / below) / static_cast<double>(passages.probe);
      const double need = std::log(outcome.floor_bound / (0.4 * budget)) / rate;
      K += static_cast<long>(std::ceil(need)) + lost_steps;
    } else {
      K *= 2;
    }
  }
  outcome.levels_by_time_steps = K;
  const long m = n - K;  // passages after the first K levels

  // 2. The first K levels from the job's start, by sea state of the step that reaches level K.
  const RuleTable first_rules = compile_rules(job_of_steps(job, K, dt), dt);
  Eigen::MatrixXd mass = Eigen::MatrixXd::Zero(first_rules.phases / 2, 2 * S);
  for (int s = 0; s < S; ++s) mass(0, s) = start_probability(s);
  TimeStepsRequest request;
  request.tail_tolerance = 0.1 * budget;
  request.max_steps = options.max_steps;
  request.finished_by_state = true;
  const TimeStepsRun first = run_time_steps(first_rules, process, std::move(mass), request);

  // Series by the time beyond the work (d = steps - levels gained), by hit state.
  const auto w = static_cast<Eigen::Index>(hits.size());
  const auto wz = static_cast<std::size_t>(w);
  auto by_state = [&](const TimeStepsRun& run, long gained, std::vector<std::vector<double>>& series) {
    series.assign(wz, {});
    for (std::size_t t = 0; t < run.finished.size(); ++t)
      for (int s = 0; s < S; ++s) {
        const double x = run.finished_by_state[t * static_cast<std::size_t>(S) + static_cast<std::size_t>(s)];
        if (x == 0.0) continue;
        const long d = static_cast<long>(t) + 1 - gained;
        if (hit_index[static_cast<std::size_t>(s)] < 0 || d < 0) throw std::logic_error("level passages: a level reached where no work is done");
        auto& v = series[static_cast<std::size_t>(hit_index[static_cast<std::size_t>(s)])];
        if (v.size() <= static_cast<std::size_t>(d)) v.resize(static_cast<std::size_t>(d) + 1, 0.0);
        v[static_cast<std::size_t>(d)] += x;
      }
  };
  std::vector<std::vector<double>> h;                 // [a][d]: reach level K in hits[a] at d
  std::vector<std::vector<double>> g(wz * wz);        // [a * w + b][d]: passage from hits[a] to hits[b]
  by_state(first, K, h);
  for (std::size_t a = 0; a < wz; ++a) {
    std::vector<std::vector<double>> row;
    by_state(passages.runs[a], 1, row);
    for (std::size_t b = 0; b < wz; ++b) g[a * wz + b] = std::move(row[b]);
  }

  // 3. Mean and variance of the time beyond the work, from the series' first moments (a jet at
  //    z = 1), to size the Fourier grid.
  auto moments = [](const std::vector<double>& v, double& m0, double& m1, double& m2) {
    m0 = m1 = m2 = 0.0;
    for (std::size_t d = 0; d < v.size(); ++d) {
      const auto x = static_cast<double>(d);
      m0 += v[d];
      m1 += x * v[d];
      m2 += 0.5 * x * (x - 1.0) * v[d];
    }
  };
  Jet step{Eigen::MatrixXd(w, w), Eigen::MatrixXd(w, w), Eigen::MatrixXd(w, w)};
  for (std::size_t a = 0; a < wz; ++a)
    for (std::size_t b = 0; b < wz; ++b)
      moments(g[a * wz + b], step.v0(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)),
              step.v1(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)), step.v2(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)));
  Jet reach{Eigen::MatrixXd(1, w), Eigen::MatrixXd(1, w), Eigen::MatrixXd(1, w)};
  for (std::size_t a = 0; a < wz; ++a) {
    const auto i = static_cast<Eigen::Index>(a);
    moments(h[a], reach.v0(0, i), reach.v1(0, i), reach.v2(0, i));
  }
  const Jet total = multiply(reach, power(step, m));
  const double f0 = total.v0.sum(), mean = total.v1.sum() / f0;
  const double variance = std::max(0.0, 2.0 * total.v2.sum() / f0 + mean - mean * mean);
  // A job that may never finish (a sea state that traps it) leaves mass in no passage's series;
  // the time-step engine reports that as its unresolved tail.
  const double span = mean + 20.0 * std::sqrt(variance) + 32.0;
  if (!(f0 > 1.0 - 1e-6) || !std::isfinite(span) || span > static_cast<double>(kLongestTransform)) {
    outcome.reason = fmt::format("the passages resolve only {:.6g} of the probability, or spread beyond the longest Fourier grid", f0);
    return outcome;
  }
  std::size_t N = smooth_length(span);

  if (options.algorithm == ExactAlgorithm::automatic) {
    // Operation counts: the time-step engine carries every row over the horizon; this one
    // takes matrix powers at every frequency.
    const double horizon = static_cast<double>(n) + mean + 10.0 * std::sqrt(variance);
    const double nonzeros = static_cast<double>((process.matrices.front().array() != 0.0).count());
    const double time_steps = static_cast<double>(rules.phases / 2) * (horizon - 0.5 * static_cast<double>(n)) * (nonzeros + 2.0 * S);
    const double passages_cost = static_cast<double>(N / 2 + 1) * 2.0 * std::ceil(std::log2(static_cast<double>(m) + 1.0)) *
                                 std::pow(static_cast<double>(w), 3) * 4.0;
    if (passages_cost > 0.5 * time_steps) {
      outcome.reason = "time steps are about as fast for this job";
      return outcome;
    }
  }

  // 4. The product of generating functions on a Fourier grid of N points; the grid grows until
  //    its top quarter holds less than the budget (the duration's pmf is eventually geometric,
  //    so less still lies beyond and folds onto the grid).
  std::vector<double> beyond;  // pmf of the time beyond the work, d = 0 .. N - 1
  for (;;) {
    Eigen::FFT<double> fft;
    fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);
    std::vector<std::vector<Complex>> hs(wz), gs(wz * wz);
    for (std::size_t a = 0; a < wz; ++a) hs[a] = half_spectrum(fft, h[a], N);
    for (std::size_t i = 0; i < wz * wz; ++i) gs[i] = half_spectrum(fft, g[i], N);
    std::vector<Complex> spectrum(N / 2 + 1);
    ComplexMatrix G(w, w);
    Eigen::Matrix<Complex, 1, Eigen::Dynamic> start(w);
    for (std::size_t k = 0; k <= N / 2; ++k) {
      for (std::size_t a = 0; a < wz; ++a) {
        start(static_cast<Eigen::Index>(a)) = hs[a][k];
        for (std::size_t b = 0; b < wz; ++b) G(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)) = gs[a * wz + b][k];
      }
      spectrum[k] = (start * power(G, m)).sum();
    }
    fft.inv(beyond, spectrum, N);
    // Round-off: m-fold products by squaring lose about m machine epsilons relative at each
    // frequency, which the inverse transform spreads evenly over the grid as the mean of |F|.
    double spread = std::abs(spectrum.front()) + std::abs(spectrum.back());
    for (std::size_t k = 1; k < N / 2; ++k) spread += 2.0 * std::abs(spectrum[k]);
    outcome.round_off = 4.0 * static_cast<double>(m) * std::numeric_limits<double>::epsilon() * spread / static_cast<double>(N);
    double top = 0.0;
    for (std::size_t d = 3 * N / 4; d < N; ++d) top += beyond[d];
    if (std::abs(top) <= 0.5 * budget) break;
    if (2 * N > kLongestTransform) {
      outcome.reason = "the duration's spread exceeds the longest Fourier grid";
      return outcome;
    }
    N = smooth_length(2.0 * static_cast<double>(N));
  }
  outcome.transform_length = N;

  DurationDistribution out;
  out.time_step_h = dt;
  out.shortfall_h = rules.shortfall_h;
  out.pmf.assign(static_cast<std::size_t>(n - 1), 0.0);  // the job takes at least n steps
  double cumulative = 0.0;
  for (std::size_t d = 0; d < N && out.pmf.size() < options.max_steps; ++d) {
    // Entries within the round-off are not resolved: zero (the true ones lie in the tails).
    const double p = beyond[d] > outcome.round_off ? beyond[d] : 0.0;
    out.pmf.push_back(p);
    cumulative += p;
    if (1.0 - cumulative < options.tail_tolerance) break;
  }
  out.tail_mass = std::max(0.0, 1.0 - cumulative);

  // 5. Expectations: the first levels' plus each passage's, weighted by the law of the sea state
  //    at each level (that law is row vector x G^k, G the passages' total probabilities).
  Eigen::RowVectorXd at_level = reach.v0;
  double interruptions = first.interruptions, waiting = first.waiting_steps, penalty = first.penalty_steps;
  Eigen::VectorXd per_interruptions(w), per_waiting(w), per_penalty(w);
  for (std::size_t a = 0; a < wz; ++a) {
    const auto i = static_cast<Eigen::Index>(a);
    per_interruptions(i) = passages.runs[a].interruptions;
    per_waiting(i) = passages.runs[a].waiting_steps;
    per_penalty(i) = passages.runs[a].penalty_steps;
  }
  for (long k = 0; k < m; ++k) {
    interruptions += at_level.dot(per_interruptions);
    waiting += at_level.dot(per_waiting);
    penalty += at_level.dot(per_penalty);
    at_level = at_level * step.v0;
  }
  out.mean_interruptions = interruptions;
  out.mean_waiting_h = waiting * dt;
  out.mean_penalty_h = penalty * dt;
  outcome.distribution = std::move(out);
  return outcome;
}

}  // namespace workability::jobs::detail
