#include "waves/dispersion.hpp"

#include <cmath>
#include <stdexcept>

namespace workability::waves {

double wave_number(double omega, double depth, double g) {
  if (!(omega > 0.0) || !(depth > 0.0)) throw std::invalid_argument("wave_number: need omega > 0 and depth > 0");
  const double k_deep = omega * omega / g;
  if (depth >= deep_water_depth_m || k_deep * depth > 20.0) return k_deep;  // tanh(kh) = 1 to 1e-17
  // Eckart (1952): k h = y / sqrt(tanh y) with y = w^2 h / g, within 5 %; Newton on
  // f(k) = g k tanh(k h) - w^2 then converges in a few steps from either side.
  const double y = k_deep * depth;
  double k = y / std::sqrt(std::tanh(y)) / depth;
  for (int it = 0; it < 50; ++it) {
    const double t = std::tanh(k * depth);
    const double f = g * k * t - omega * omega;
    const double df = g * t + g * k * depth * (1.0 - t * t);
    const double step = f / df;
    k -= step;
    if (std::abs(step) <= 1e-12 * k) break;
  }
  return k;
}

double group_velocity(double omega, double depth, double g) {
  const double k = wave_number(omega, depth, g);
  const double c = omega / k;
  const double kh = k * depth;
  if (kh > 20.0) return 0.5 * c;
  return 0.5 * c * (1.0 + 2.0 * kh / std::sinh(2.0 * kh));
}

}  // namespace workability::waves
