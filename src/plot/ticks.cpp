#include "plot/ticks.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace workability::plot {
namespace {

// A step as mantissa (1, 2, 5) x 10^exponent, so that tick values can be computed as
// integer multiples without accumulating rounding (3 x 0.2 is 0.6, not 0.6000000000000001).
struct Step {
  double mantissa = 1;
  int exponent = 0;
  [[nodiscard]] double value() const { return scaled(1.0); }
  [[nodiscard]] double scaled(double k) const {
    const double p = std::pow(10.0, std::abs(exponent));
    return exponent >= 0 ? k * mantissa * p : k * mantissa / p;
  }
};

Step nice_step_parts(double raw) {
  if (!(raw > 0.0) || !std::isfinite(raw)) throw std::invalid_argument("nice_step: the raw step must be positive and finite");
  int exponent = static_cast<int>(std::floor(std::log10(raw)));
  for (;;) {
    for (const double m : {1.0, 2.0, 5.0}) {
      const Step s{m, exponent};
      // A relative tolerance so that a raw step of exactly 0.2 (computed as 0.2000000001) is 0.2.
      if (s.value() >= raw * (1.0 - 1e-9)) return s;
    }
    ++exponent;
  }
}

Ticks ticks_from(double lo, double hi, const Step& step, bool widen) {
  const double s = step.value();
  const double eps = 1e-9;
  const double first = widen ? std::floor(lo / s + eps) : std::ceil(lo / s - eps);
  const double last = widen ? std::ceil(hi / s - eps) : std::floor(hi / s + eps);
  Ticks t;
  t.step = s;
  t.decimals = std::max(0, -step.exponent);
  for (double k = first; k <= last; k += 1.0) t.values.push_back(step.scaled(k));
  t.lo = widen ? t.values.front() : lo;
  t.hi = widen ? t.values.back() : hi;
  return t;
}

void check_range(double lo, double hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || lo > hi) throw std::invalid_argument("ticks: the range must be finite with lo <= hi");
}

}  // namespace

double nice_step(double raw) { return nice_step_parts(raw).value(); }

Ticks nice_ticks(double lo, double hi, int max_intervals) {
  check_range(lo, hi);
  if (lo == hi) {
    // One value: a range around it (0 -> 0..1), so that the point sits inside the axis.
    if (lo == 0.0) {
      hi = 1.0;
    } else {
      const double half = std::abs(lo) * 0.1;
      lo -= half;
      hi += half;
    }
  }
  const Step step = nice_step_parts((hi - lo) / std::max(1, max_intervals));
  return ticks_from(lo, hi, step, true);
}

Ticks ticks_within(double lo, double hi, int max_intervals) {
  check_range(lo, hi);
  if (lo == hi) throw std::invalid_argument("ticks_within: an empty range");
  const Step step = nice_step_parts((hi - lo) / std::max(1, max_intervals));
  return ticks_from(lo, hi, step, false);
}

std::string tick_label(double value, int decimals) {
  const double a = std::abs(value);
  if (a != 0.0 && (a >= 1e6 || decimals > 5)) return fmt::format("{:g}", value);
  // A value that rounds to zero is "0", not "-0" or "-0.0".
  if (std::abs(value) < 0.5 * std::pow(10.0, -decimals)) return std::string(1, '0');
  return fmt::format("{:.{}f}", value, decimals);
}

}  // namespace workability::plot
