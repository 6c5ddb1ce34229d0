// Whole stays of a stationary Markov chain in a set of states, drawn at once (internal to the
// jobs stage; docs/method.md section 7, "Monte Carlo by stays").
//
// A stay in a set A begins with a step in an entry state e of A and lasts while the chain
// remains in A. Its length L >= 1 (steps spent in A) and the first state j outside A have the
// joint law
//     P(L, j) = [Q^(L-1) R](e, j),   Q = P restricted to A x A,  R = P restricted to A x (not A),
// tabulated here for L up to a per-entry horizon H(e) and drawn with one alias-table look-up
// (Walker 1977; Vose 1991). The rest of the law, stays longer than H(e), is one more outcome
// per state x of A, "still in A, in state x at step H(e) + 1", with probability [Q^H(e)](e, x);
// drawing it continues the stay with a fresh draw from x, which the Markov property makes exact.
// So the drawn (L, j) follow the law above exactly, up to the 2^-32 resolution of the tables.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Dense>

namespace workability::jobs::detail {

class StaySampler {
 public:
  /// Tables for stays in the states s with in_set[s] of the chain P (rows summing to one).
  /// `longest_needed`: no caller needs to know more of a stay than this many steps (a job's
  /// work and delay), so no horizon goes beyond it.
  StaySampler(const Eigen::MatrixXd& p, const std::vector<bool>& in_set, std::uint64_t longest_needed = max_horizon);

  struct Stay {
    std::uint64_t length = 0;  ///< steps spent in the set, >= 1
    int exit = -1;             ///< first state outside the set; -1 when the draw stopped at `enough`
  };

  /// One stay from `entry` (in the set). Stops continuing once the length reaches `enough`
  /// (the caller needs no more of it); then exit = -1. `next32` returns uniform 32-bit words.
  template <class Next32>
  [[nodiscard]] Stay draw(int entry, std::uint64_t enough, Next32&& next32) const {
    Stay stay;
    int state = entry;
    while (true) {
      const Entry& e = entries_[static_cast<std::size_t>(state)];
      const std::uint32_t bucket_word = next32(), coin = next32();
      const auto bucket =
          e.first + static_cast<std::uint32_t>((static_cast<std::uint64_t>(bucket_word) * e.count) >> 32);
      const Outcome& o = outcome_[coin < threshold_[bucket] ? bucket : alias_[bucket]];
      stay.length += o.length;
      if (o.state >= 0) {
        stay.exit = o.state;
        return stay;
      }
      if (stay.length >= enough) return stay;
      state = -o.state - 1;  // still in the set after the horizon: continue from there
    }
  }

  /// Probability of a tabulated outcome: the stay from `entry` ends after exactly `length`
  /// steps in `exit` (0 beyond the entry's horizon, where the stay is continued). For tests.
  [[nodiscard]] double tabulated(int entry, std::uint64_t length, int exit) const;
  /// The entry's horizon H(e) [steps].
  [[nodiscard]] std::uint64_t horizon(int entry) const { return entries_[static_cast<std::size_t>(entry)].horizon; }

  /// Continue past H(e) draws once the probability of a longer stay falls below this: about
  /// one draw in 20 then needs a second.
  static constexpr double continuation_probability = 0.05;
  /// Bounds on the tables' memory: H(e) <= max_horizon steps, at most max_outcomes in all.
  static constexpr std::uint64_t max_horizon = 1u << 14;
  static constexpr std::size_t max_outcomes = 1u << 22;

 private:
  struct Outcome {
    std::uint32_t length = 0;  // steps of this piece of the stay
    std::int32_t state = 0;    // >= 0: exit state; < 0: -(state in the set) - 1, continued
  };
  struct Entry {
    std::uint32_t first = 0, count = 0;  // outcomes [first, first + count)
    std::uint64_t horizon = 0;
  };
  std::vector<Entry> entries_;            // per chain state (count 0 outside the set)
  std::vector<Outcome> outcome_;
  std::vector<double> probability_;       // per outcome, for tabulated()
  std::vector<std::uint32_t> threshold_;  // alias method: keep the bucket when coin < threshold
  std::vector<std::uint32_t> alias_;
};

}  // namespace workability::jobs::detail
