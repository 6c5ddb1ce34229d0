// A full difference-frequency quadratic transfer function (QTF) for the slowly varying wave
// force (docs/mooring.md, "A full QTF"; the file format: docs/formats/qtf.md), in place of
// Newman's approximation where a database provides one. Units: N/m^2 for forces, N m/m^2 for
// moments, per product of wave amplitudes.
#pragma once

#include <array>
#include <complex>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "mooring/long_waves.hpp"

namespace workability::mooring {

/// Bounds (docs/formats/limits.md).
inline constexpr std::size_t max_qtf_frequencies = 200;
inline constexpr std::size_t max_qtf_headings = 36;

/// Q(w1, w2) per heading and DOF on one frequency grid, Hermitian: Q(w2, w1) = conj(Q(w1, w2)),
/// Q(w, w) the mean drift coefficient. The slowly varying force of a long-crested sea
/// eta = sum a_i cos(w_i t + e_i) at the origin is
///   F(t) = Re sum_i sum_j a_i a_j Q(w_i, w_j) e^{i((w_i - w_j) t + e_i - e_j)}.
struct Qtf {
  std::vector<double> omega_rad_s;  ///< ascending
  std::vector<double> heading_rad;  ///< ascending
  /// [heading][dof]: nw x nw, empty for a DOF the source does not give.
  std::vector<std::array<Eigen::MatrixXcd, 6>> values;
  std::string source;

  /// Bilinear in (w1, w2) on the grid, zero outside it; std::nullopt-free: a DOF not given is 0.
  [[nodiscard]] std::complex<double> at(std::size_t heading, int dof, double w1, double w2) const;
};

/// The slowly varying force of the components (omega, amplitude, phase of a long-crested sea
/// towards heading `heading`, an index of the QTF's headings) as slow components: the mean
/// (frequency 0) and one per pair with a difference frequency of at most `omega_max`.
[[nodiscard]] std::vector<SlowComponent> qtf_slow_components(const Qtf& qtf, std::size_t heading,
                                                             const std::vector<double>& omega,
                                                             const std::vector<double>& amplitude,
                                                             const std::vector<double>& phase, double omega_max_rad_s);

/// The QTF's heading nearest `heading_rad`; InputError (file `qtf.source`, field heading_deg)
/// when none lies within 5 deg.
[[nodiscard]] std::size_t qtf_heading(const Qtf& qtf, double heading_rad);

}  // namespace workability::mooring
