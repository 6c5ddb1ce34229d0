// Shape-preserving piecewise-cubic Hermite interpolation (Fritsch & Carlson 1980, with the
// Fritsch-Butland weighted harmonic mean of the neighbouring slopes; the one-sided end slopes of
// Moler, "Numerical Computing with MATLAB", section 3.4). Monotone data give a monotone curve,
// and no value overshoots its neighbouring nodes (docs/method.md, "Limits between class edges").
#pragma once

#include <vector>

namespace workability {

class MonotoneCubic {
 public:
  MonotoneCubic() = default;
  /// Nodes x (strictly ascending, at least two) and values y.
  MonotoneCubic(std::vector<double> x, std::vector<double> y);
  /// The curve at t; t outside [x.front(), x.back()] throws std::out_of_range.
  [[nodiscard]] double operator()(double t) const;
  /// Its derivative at t (same range).
  [[nodiscard]] double derivative(double t) const;
  /// The slopes at the first and last node.
  [[nodiscard]] double first_slope() const { return slope_.front(); }
  [[nodiscard]] double last_slope() const { return slope_.back(); }
  [[nodiscard]] const std::vector<double>& values() const { return y_; }
  [[nodiscard]] const std::vector<double>& nodes() const { return x_; }

 private:
  std::vector<double> x_, y_, slope_;
  [[nodiscard]] std::size_t interval(double t) const;
};

}  // namespace workability
