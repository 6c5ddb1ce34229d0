#include "core/monotone_interpolation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace workability {

namespace {

// One-sided end slope from the first two intervals, limited so that it keeps the data's shape.
double end_slope(double h0, double h1, double d0, double d1) {
  double s = ((2.0 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
  if (s * d0 <= 0.0) return 0.0;
  if (d0 * d1 < 0.0 && std::abs(s) > 3.0 * std::abs(d0)) return 3.0 * d0;
  return s;
}

}  // namespace

MonotoneCubic::MonotoneCubic(std::vector<double> x, std::vector<double> y) : x_(std::move(x)), y_(std::move(y)) {
  const std::size_t n = x_.size();
  if (n < 2 || y_.size() != n) throw std::invalid_argument("monotone cubic: need at least two nodes and one value each");
  for (std::size_t i = 1; i < n; ++i)
    if (!(x_[i] > x_[i - 1])) throw std::invalid_argument("monotone cubic: nodes must ascend strictly");
  std::vector<double> h(n - 1), d(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    h[i] = x_[i + 1] - x_[i];
    d[i] = (y_[i + 1] - y_[i]) / h[i];
  }
  slope_.assign(n, 0.0);
  if (n == 2) {
    slope_[0] = slope_[1] = d[0];
    return;
  }
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (d[i - 1] * d[i] <= 0.0) continue;  // a local extremum or a flat part: zero slope
    const double w1 = 2.0 * h[i] + h[i - 1], w2 = h[i] + 2.0 * h[i - 1];
    slope_[i] = (w1 + w2) / (w1 / d[i - 1] + w2 / d[i]);
  }
  slope_[0] = end_slope(h[0], h[1], d[0], d[1]);
  slope_[n - 1] = end_slope(h[n - 2], h[n - 3], d[n - 2], d[n - 3]);
}

std::size_t MonotoneCubic::interval(double t) const {
  if (x_.empty() || t < x_.front() || t > x_.back()) throw std::out_of_range("monotone cubic: outside the nodes");
  const auto it = std::upper_bound(x_.begin(), x_.end(), t);
  return std::min<std::size_t>(static_cast<std::size_t>(it - x_.begin()), x_.size() - 1) - 1;
}

double MonotoneCubic::derivative(double t) const {
  const std::size_t i = interval(t);
  const double h = x_[i + 1] - x_[i], s = (t - x_[i]) / h;
  const double d00 = 6.0 * s * (s - 1.0) / h, d10 = (1.0 - s) * (1.0 - 3.0 * s);
  const double d01 = -d00, d11 = s * (3.0 * s - 2.0);
  return d00 * y_[i] + d10 * slope_[i] + d01 * y_[i + 1] + d11 * slope_[i + 1];
}

double MonotoneCubic::operator()(double t) const {
  const std::size_t i = interval(t);
  const double h = x_[i + 1] - x_[i], s = (t - x_[i]) / h;
  const double h00 = (1.0 + 2.0 * s) * (1.0 - s) * (1.0 - s), h10 = s * (1.0 - s) * (1.0 - s);
  const double h01 = s * s * (3.0 - 2.0 * s), h11 = s * s * (s - 1.0);
  return h00 * y_[i] + h10 * h * slope_[i] + h01 * y_[i + 1] + h11 * h * slope_[i + 1];
}

}  // namespace workability
