// Directional sea states: one or more spectra, each with its own mean direction and spreading,
// sampled on a given set of directions (normally the RAO headings).
//
// Takes Spectrum values (waves/spectrum.hpp), mean directions and spreading laws; gives weights
// per discrete direction (summing to one) and the directional spectrum S(omega, beta_j) as an
// Eigen matrix, nw x nb, whose rows sum to the point spectrum.
//
// Directions are wave propagation directions relative to the vessel's +x axis [rad]
// (docs/conventions.md: 180 deg head seas, 90 deg beam seas from starboard, 0 following seas).
//
// Spreading laws, D(theta) with Delta = theta - theta_mean:
//   long_crested  all energy in theta_mean.
//   cos_2s        D ~ cos^{2s}(Delta / 2) on the whole circle (Longuet-Higgins, Cartwright &
//                 Smith 1963; Mitsuyasu's form). s > 0; s -> inf is long-crested.
//   cos_n         D ~ cos^n(Delta) for |Delta| <= 90 deg, 0 beyond (DNV-RP-C205 (2010)
//                 section 3.5.8, normalised by Gamma(1+n/2) / (sqrt(pi) Gamma(1/2+n/2));
//                 n = 2, "cos^2", is the common seakeeping choice for wind sea).
// Discretisation: the continuous D is evaluated at each given direction and the values are
// normalised to sum to one (a rectangle rule on the circle). This assumes the directions are
// equally spaced over the support of D. For RAOs known only on 0..180 deg, either mirror them onto
// the full circle first or, for responses symmetric about x, use folded_direction_weights();
// plain direction_weights() on a half circle weights the mean direction wrongly. Large exponents are
// evaluated in logs, so s = 1e6 gives all weight to the direction nearest theta_mean.
// Long-crested seas whose mean direction is not one of the directions are split linearly
// between the two nearest directions either side (interpolation of |H|^2 in beta).
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Dense>

#include "waves/spectrum.hpp"

namespace workability::waves {

enum class SpreadingKind { long_crested, cos_2s, cos_n };
/// "long-crested", "cos-2s", "cos-n".
[[nodiscard]] const char* to_string(SpreadingKind kind);
/// Accepts the names of to_string (case-insensitive); throws InputError(file, where, ...) otherwise.
[[nodiscard]] SpreadingKind parse_spreading_kind(std::string_view text, const std::string& file,
                                                 const std::string& where);

struct Spreading {
  SpreadingKind kind = SpreadingKind::long_crested;
  /// s for cos_2s, n for cos_n [-], > 0; ignored for long_crested.
  double exponent = 2.0;
};
/// Messages naming field, value and rule; empty when valid.
[[nodiscard]] std::vector<std::string> validate(const Spreading& spreading);

/// Weight of each direction [-], summing to one; size = direction_rad.size().
/// Throws InputError("directions", ...) when direction_rad is empty, a spreading is invalid, or
/// no direction lies within the support of a cos_n spreading (within 90 deg of the mean).
[[nodiscard]] std::vector<double> direction_weights(const Spreading& spreading, double mean_direction_rad,
                                                    std::span<const double> direction_rad);

/// Weights for a response symmetric about the x axis, |H|^2(beta) = |H|^2(-beta), known only on
/// directions in [0, pi] (a port-starboard symmetric hull, for a single DOF or a point on the
/// centreline; not for a point off the centreline, whose |H|^2 mixes roll with its sign).
/// The spreading is evaluated on the directions and their mirror images -beta (0 and pi are their
/// own mirrors), and each mirror's weight is added to its original; sums to one.
/// Throws InputError("directions", ...) when a direction lies outside [0, pi].
[[nodiscard]] std::vector<double> folded_direction_weights(const Spreading& spreading, double mean_direction_rad,
                                                           std::span<const double> direction_rad);

/// One system of waves: a spectrum travelling about a mean direction.
struct SeaComponent {
  Spectrum spectrum;               ///< point spectrum of this system
  double mean_direction_rad = 0.0; ///< mean propagation direction [rad], relative to +x
  Spreading spreading;             ///< how energy is spread about the mean direction
};

/// A directional sea state: the sum of its components (e.g. wind sea + swell, each with its own
/// direction). The total m0 is the sum of the components' m0.
struct SeaState {
  std::vector<SeaComponent> components;
};

/// A one-component, long-crested sea.
[[nodiscard]] SeaState long_crested_sea(const Spectrum& spectrum, double direction_rad);

/// S(omega_i, beta_j) [m^2 s/rad, per direction: sum over j gives the point spectrum S(omega_i)],
/// nw x nb with nw = omega_rad_s.size(), nb = direction_rad.size().
[[nodiscard]] Eigen::MatrixXd directional_spectrum(const SeaState& sea, std::span<const double> omega_rad_s,
                                                   std::span<const double> direction_rad);

/// The same from a sampled point spectrum (size nw) and direction weights (size nb): the outer
/// product point_spectrum * weights^T. Cheap path for a spectrum evaluated once at unit Hs.
[[nodiscard]] Eigen::MatrixXd directional_spectrum(const Eigen::VectorXd& point_spectrum,
                                                   std::span<const double> weights);

}  // namespace workability::waves
