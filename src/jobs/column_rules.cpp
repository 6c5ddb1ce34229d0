#include "jobs/column_rules.hpp"

#include <stdexcept>

namespace workability::jobs::detail {

std::vector<ColumnRule> column_rules(const RuleTable& rules) {
  const int S = rules.states;
  const int R = rules.phases / 2;
  // Phase q = (p * 2 + on) * L + d with L delay levels; r = p * L + d.
  const int L = rules.phases / static_cast<int>(rules.steps_needed) / 2;
  auto phase = [&](int on, int r) { return ((r / L) * 2 + on) * L + r % L; };
  auto split = [&](int q, int& on, int& r) {
    on = (q / L) % 2;
    r = (q / (2 * L)) * L + q % L;
  };
  std::vector<ColumnRule> out(static_cast<std::size_t>(2 * S));
  for (int on = 0; on < 2; ++on)
    for (int s = 0; s < S; ++s) {
      ColumnRule& c = out[static_cast<std::size_t>(on * S + s)];
      bool any_penalty = false, target_known = false;
      std::vector<double> penalty(static_cast<std::size_t>(R), 0.0);
      for (int r = 0; r < R; ++r) {
        const Action& a = rules.at(phase(on, r), s);
        int dst = -1, dst_on = 0;
        if (a.next_phase >= 0) split(a.next_phase, dst_on, dst);
        if (r == 0) {
          c.waiting = a.waiting;
          c.interruption = a.interruption;
        }
        // The destination column is the one of the first row that does not complete (in a job
        // of one step, row 0 completes).
        if (a.next_phase >= 0 && !target_known) {
          c.target_on = dst_on;
          target_known = true;
        } else if (a.next_phase >= 0 && dst_on != c.target_on) {
          throw std::logic_error("job rules: one column maps to two columns");
        }
        penalty[static_cast<std::size_t>(r)] = a.penalty_steps;
        any_penalty = any_penalty || a.penalty_steps > 0;
        Segment* last = c.segments.empty() ? nullptr : &c.segments.back();
        if (last && last->src + last->len == r) {
          if (dst == -1 && last->dst == -1) { ++last->len; continue; }
          if (dst >= 0 && last->dst >= 0 && !last->reduce && dst == last->dst + last->len) { ++last->len; continue; }
          if (dst >= 0 && last->dst == dst && (last->reduce || last->len == 1)) { last->reduce = true; ++last->len; continue; }
        }
        c.segments.push_back(Segment{r, 1, dst, false});
      }
      if (any_penalty) c.penalty = std::move(penalty);
    }
  return out;
}

}  // namespace workability::jobs::detail
