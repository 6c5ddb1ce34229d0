// Axis ticks at "nice" values: steps of 1, 2 or 5 x 10^k, so that a reader can interpolate
// between tick labels in their head.
#pragma once

#include <string>
#include <vector>

namespace workability::plot {

struct Ticks {
  double lo = 0, hi = 1;       // the axis range
  double step = 1;             // between ticks
  int decimals = 0;            // that a tick label needs to show the step
  std::vector<double> values;  // the ticks within [lo, hi], ascending
};

/// The smallest 1, 2 or 5 x 10^k that is >= raw (raw > 0 and finite).
[[nodiscard]] double nice_step(double raw);

/// Ticks over [lo, hi] widened outwards to multiples of the step, with at most about
/// max_intervals steps (e.g. 0..7.3, 5 -> 0, 2, 4, 6, 8). lo == hi is widened around the value.
[[nodiscard]] Ticks nice_ticks(double lo, double hi, int max_intervals);

/// Ticks inside the fixed range [lo, hi] (lo < hi), the range itself unchanged.
[[nodiscard]] Ticks ticks_within(double lo, double hi, int max_intervals);

/// A tick value as a label with the given decimals ("0.2", "10", "-5"); large or tiny values
/// in exponent form so that a label stays short.
[[nodiscard]] std::string tick_label(double value, int decimals);

}  // namespace workability::plot
