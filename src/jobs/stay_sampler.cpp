#include "jobs/stay_sampler.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace workability::jobs::detail {

namespace {

// Walker's alias method in Vose's form: bucket i keeps outcome i with probability q_i = n p_i
// (when q_i < 1) and gives its alias otherwise; full buckets alias themselves.
void build_alias(const std::vector<double>& p, std::size_t first, std::size_t count, std::vector<std::uint32_t>& threshold,
                 std::vector<std::uint32_t>& alias) {
  double total = 0.0;
  for (std::size_t i = 0; i < count; ++i) total += p[first + i];
  std::vector<double> q(count);
  std::vector<std::size_t> small, large;
  for (std::size_t i = 0; i < count; ++i) {
    q[i] = p[first + i] / total * static_cast<double>(count);
    (q[i] < 1.0 ? small : large).push_back(i);
  }
  for (std::size_t i = 0; i < count; ++i) alias[first + i] = static_cast<std::uint32_t>(first + i);
  while (!small.empty() && !large.empty()) {
    const std::size_t s = small.back(), l = large.back();
    small.pop_back();
    threshold[first + s] = static_cast<std::uint32_t>(std::min(std::floor(q[s] * 0x1p32), 0x1p32 - 1.0));
    alias[first + s] = static_cast<std::uint32_t>(first + l);
    q[l] -= 1.0 - q[s];
    if (q[l] < 1.0) {
      large.pop_back();
      small.push_back(l);
    }
  }
  // What is left is full up to round-off: keep the bucket always.
  for (const std::size_t i : small) threshold[first + i] = UINT32_MAX, alias[first + i] = static_cast<std::uint32_t>(first + i);
  for (const std::size_t i : large) threshold[first + i] = UINT32_MAX, alias[first + i] = static_cast<std::uint32_t>(first + i);
}

}  // namespace

StaySampler::StaySampler(const Eigen::MatrixXd& p, const std::vector<bool>& in_set, std::uint64_t longest_needed) {
  const std::uint64_t horizon_cap = std::max<std::uint64_t>(1, std::min(max_horizon, longest_needed));
  const auto n = static_cast<std::size_t>(p.rows());
  if (in_set.size() != n || p.cols() != p.rows()) throw std::invalid_argument("stay sampler: one flag per state of a square chain");
  // The non-zeros of each row: counted chains have few (docs/method.md section 7).
  std::vector<std::vector<std::pair<int, double>>> row(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      if (p(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) != 0.0)
        row[i].emplace_back(static_cast<int>(j), p(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)));
  const auto members = static_cast<std::size_t>(std::count(in_set.begin(), in_set.end(), true));
  const std::size_t budget = members == 0 ? 0 : max_outcomes / members;

  entries_.resize(n);
  std::vector<double> v(n), next(n), leaving(n);
  for (std::size_t e = 0; e < n; ++e) {
    if (!in_set[e]) continue;
    Entry& entry = entries_[e];
    entry.first = static_cast<std::uint32_t>(outcome_.size());
    std::fill(v.begin(), v.end(), 0.0);
    v[e] = 1.0;  // the first step of the stay is spent in e
    for (std::uint64_t length = 1;; ++length) {
      // v: probability of being in each state of the set at step `length`, not having left.
      std::fill(next.begin(), next.end(), 0.0);
      std::fill(leaving.begin(), leaving.end(), 0.0);
      for (std::size_t i = 0; i < n; ++i) {
        if (v[i] == 0.0) continue;
        for (const auto& [j, pij] : row[i]) (in_set[static_cast<std::size_t>(j)] ? next : leaving)[static_cast<std::size_t>(j)] += v[i] * pij;
      }
      for (std::size_t j = 0; j < n; ++j)
        if (leaving[j] > 0.0) {
          outcome_.push_back(Outcome{static_cast<std::uint32_t>(length), static_cast<std::int32_t>(j)});
          probability_.push_back(leaving[j]);
        }
      double survival = 0.0;
      for (const double x : next) survival += x;
      const bool last = survival <= continuation_probability || length >= horizon_cap ||
                        outcome_.size() - entry.first + members >= budget;
      if (survival == 0.0 || last) {
        for (std::size_t x = 0; x < n; ++x)
          if (next[x] > 0.0) {
            outcome_.push_back(Outcome{static_cast<std::uint32_t>(length), -static_cast<std::int32_t>(x) - 1});
            probability_.push_back(next[x]);
          }
        entry.horizon = length;
        break;
      }
      v.swap(next);
    }
    entry.count = static_cast<std::uint32_t>(outcome_.size() - entry.first);
    if (entry.count == 0) throw std::logic_error("stay sampler: a state with no outcome");
  }
  threshold_.resize(outcome_.size());
  alias_.resize(outcome_.size());
  for (const Entry& entry : entries_)
    if (entry.count > 0) build_alias(probability_, entry.first, entry.count, threshold_, alias_);
}

double StaySampler::tabulated(int entry, std::uint64_t length, int exit) const {
  const Entry& e = entries_.at(static_cast<std::size_t>(entry));
  for (std::uint32_t i = e.first; i < e.first + e.count; ++i)
    if (outcome_[i].length == length && outcome_[i].state == exit) return probability_[i];
  return 0.0;
}

}  // namespace workability::jobs::detail
