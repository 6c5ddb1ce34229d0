#include "mooring/qtf.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "core/error.hpp"

namespace workability::mooring {

std::complex<double> Qtf::at(std::size_t ib, int dof, double w1, double w2) const {
  const Eigen::MatrixXcd& q = values[ib][static_cast<std::size_t>(dof)];
  if (q.size() == 0) return 0.0;
  const auto& w = omega_rad_s;
  if (w1 < w.front() || w1 > w.back() || w2 < w.front() || w2 > w.back()) return 0.0;
  auto bracket = [&](double x) {
    std::size_t k = 1;
    while (k + 1 < w.size() && w[k] < x) ++k;
    return std::pair{k, (x - w[k - 1]) / (w[k] - w[k - 1])};
  };
  const auto [i, u] = bracket(w1);
  const auto [j, v] = bracket(w2);
  const auto ii = static_cast<Eigen::Index>(i), jj = static_cast<Eigen::Index>(j);
  return (1.0 - u) * ((1.0 - v) * q(ii - 1, jj - 1) + v * q(ii - 1, jj)) + u * ((1.0 - v) * q(ii, jj - 1) + v * q(ii, jj));
}

std::size_t qtf_heading(const Qtf& qtf, double heading_rad) {
  std::size_t best = 0;
  double gap = 1e9;
  for (std::size_t k = 0; k < qtf.heading_rad.size(); ++k) {
    const double g = std::abs(std::remainder(qtf.heading_rad[k] - heading_rad, 2.0 * std::numbers::pi));
    if (g < gap) {
      gap = g;
      best = k;
    }
  }
  if (gap > 5.0 * std::numbers::pi / 180.0)
    throw InputError(qtf.source, "field heading_deg",
                     fmt::format("no heading within 5 deg of {:g} deg", heading_rad * 180.0 / std::numbers::pi));
  return best;
}

std::vector<SlowComponent> qtf_slow_components(const Qtf& qtf, std::size_t ib, const std::vector<double>& omega,
                                               const std::vector<double>& amplitude, const std::vector<double>& phase,
                                               double omega_max) {
  std::vector<SlowComponent> out;
  // The mean: the diagonal, sum a_i^2 Q(w_i, w_i) (real by the Hermitian symmetry).
  SlowComponent mean;
  for (std::size_t i = 0; i < omega.size(); ++i)
    for (int d = 0; d < 6; ++d) mean.force(d) += amplitude[i] * amplitude[i] * qtf.at(ib, d, omega[i], omega[i]).real();
  out.push_back(mean);
  // Each pair i > l once, for both of its terms of the double sum: 2 Re{a_i a_l Q_il e^{i(...)}}.
  for (std::size_t i = 0; i < omega.size(); ++i)
    for (std::size_t l = 0; l < omega.size(); ++l) {
      const double dw = omega[i] - omega[l];
      if (!(dw > 0.0) || dw > omega_max) continue;
      SlowComponent c;
      c.omega_rad_s = dw;
      const std::complex<double> f = 2.0 * amplitude[i] * amplitude[l] * std::polar(1.0, phase[i] - phase[l]);
      for (int d = 0; d < 6; ++d) c.force(d) = f * qtf.at(ib, d, omega[i], omega[l]);
      out.push_back(c);
    }
  return out;
}

}  // namespace workability::mooring
