// Waves at a site from waves offshore: linear refraction and shoaling of a directional spectrum
// over straight, parallel depth contours, and a harbour's amplification table applied at the
// site (docs/site_waves.md).
//
// Takes plain values: a directional spectrum as components (omega_i, theta_ij), each with its
// variance S_ij d omega_i; the contours' shoreward normal; the depths. Gives the site's spectrum
// component by component, what became of each component, and summaries (Hs, Tz, Tp, mean
// direction). Linear theory only: no breaking, bottom friction, currents or diffraction.
//
// Frame: a direction is where the waves travel towards, in rad clockwise from north (compass,
// "going to"); the shoreward normal (the direction of decreasing depth) is in the same frame.
// Only differences of directions enter, so the physics holds in any frame used for both; results
// come back in the frame given. A "coming from" direction is this one plus pi.
//
// Per component, alpha is the signed angle from the shoreward normal to its direction, in
// (-pi, pi]; k and c_g come from the finite-depth dispersion relation (waves/dispersion.hpp):
//   Snell's law    k(h) sin alpha(h) = k0 sin alpha0: the wavenumber along straight, parallel
//                  contours is conserved (Dean & Dalrymple 1991, chapter 4).
//   energy flux    E1 / E0 = Ks^2 Kr^2 = (c_g0 cos alpha0) / (c_g1 cos alpha1): the flux between
//                  two neighbouring rays is conserved. In spectral form it is Longuet-Higgins
//                  (1957): the spectrum in wavenumber space is carried unchanged along rays, so
//                  the density per unit direction changes by (k1 c_g0) / (k0 c_g1) and the
//                  direction bin by d alpha1 / d alpha0 = (k0 cos alpha0) / (k1 cos alpha1).
//   shallow limit  normal incidence with kh << 1 everywhere: Ks = (h0 / h1)^(1/4), Green's law.
// Both relations relate the ends of a ray only, so over straight parallel contours the depths in
// between do not matter, as long as no ray turns back on the way (a depth greater than offshore
// can turn the most oblique components).
// Dropped components, never silently: those travelling away from the shore (|alpha0| >= 90 deg)
// do not reach the site; those with k0 |sin alpha0| >= k(h) at a depth of the path turn back.
// Both are zero at the site and their share of the offshore variance is reported.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Dense>

#include "waves/sea_state.hpp"
#include "waves/spectrum.hpp"

namespace workability::waves {

// ----- bounds (docs/site_waves.md, "Bounds") -------------------------------------------------

/// The most frequencies of a spectrum to transform: the default frequency_grid() (256) fits.
inline constexpr std::size_t max_site_frequencies = 256;
/// The most directions of a spectrum to transform: 1 deg steps on the whole circle.
inline constexpr std::size_t max_site_directions = 360;
/// The most depths of a profile: one dispersion solution per frequency and depth.
inline constexpr std::size_t max_profile_depths = 10'000;
/// The most periods and directions of a harbour amplification table.
inline constexpr std::size_t max_harbour_periods = 200;
inline constexpr std::size_t max_harbour_directions = 360;
/// A component within this angle of the contours [rad] travels along them, not towards the
/// shore, and is dropped with those travelling offshore (cos alpha0 would be rounding noise).
inline constexpr double along_contour_tolerance_rad = 1e-9;

// ----- spectra as components ------------------------------------------------------------------

/// A discretised directional spectrum: component (i, j) has frequency omega_rad_s[i], direction
/// direction_rad(i, j) and variance density(i, j) * bin_width_rad_s[i] [m^2]. Each row's
/// directions may differ (after refraction they do); density is per direction bin, so that a
/// row sums to the point spectrum S(omega_i), as directional_spectrum() of sea_state.hpp gives.
struct DirectionalSpectrum {
  std::vector<double> omega_rad_s;      ///< nw frequencies [rad/s], strictly ascending, > 0
  std::vector<double> bin_width_rad_s;  ///< nw bin widths [rad/s], > 0
  Eigen::MatrixXd direction_rad;        ///< nw x nd directions, travelling towards [rad]
  Eigen::MatrixXd density;              ///< nw x nd [m^2 s/rad per direction bin], >= 0
};

/// The usual case: the same nd directions in every row (density nw x nd).
[[nodiscard]] DirectionalSpectrum spectrum_on_directions(std::vector<double> omega_rad_s,
                                                         std::vector<double> bin_width_rad_s,
                                                         std::span<const double> direction_rad,
                                                         Eigen::MatrixXd density);

/// Messages naming field, value and rule; empty when valid. Sizes are checked first, against
/// 1 <= nw <= max_site_frequencies and 1 <= nd <= max_site_directions.
[[nodiscard]] std::vector<std::string> validate(const DirectionalSpectrum& spectrum);

/// Variance of the whole spectrum, m0 = sum S_ij d omega_i [m^2].
[[nodiscard]] double variance(const DirectionalSpectrum& spectrum);

/// What a sea state is reported by.
struct SeaStateSummary {
  double hs_m = 0.0;                   ///< 4 sqrt(m0) [m]
  double tz_s = 0.0;                   ///< 2 pi sqrt(m0 / m2) [s]
  /// 2 pi / omega_peak [s]: the bin of the largest S(omega_i) = sum_j S_ij, refined by the
  /// vertex of the parabola through it and its neighbours (not at the grid's ends).
  double tp_s = 0.0;
  double mean_direction_rad = 0.0;     ///< energy-weighted circular mean, in [0, 2 pi) [rad]
  /// |sum E e^{i theta}| / sum E [-]: 1 long-crested, near 0 when the mean direction means
  /// little (e.g. two equal opposite systems).
  double mean_resultant_length = 0.0;
};

/// The summary of a spectrum (which must be valid); std::nullopt when it holds no energy.
[[nodiscard]] std::optional<SeaStateSummary> summarise(const DirectionalSpectrum& spectrum);

// ----- refraction and shoaling ----------------------------------------------------------------

/// Straight, parallel depth contours between an offshore point and the site.
struct Contours {
  /// The shoreward normal: the direction of decreasing depth, same frame as the spectrum [rad].
  double shoreward_rad = 0.0;
  double offshore_depth_m = 100.0;  ///< h0 [m], > 0; infinity for deep water
  double site_depth_m = 20.0;       ///< h1 [m], > 0; infinity for deep water
};

enum class ComponentFate : unsigned char {
  reaches,           ///< refracted and shoaled to the site
  travels_offshore,  ///< |alpha0| >= 90 deg (within along_contour_tolerance_rad): never reaches
  turned_back,       ///< k0 |sin alpha0| >= k(h) at a depth of the path: refracted back
};

struct SiteTransformation {
  /// The site's spectrum: same frequencies and bin widths; each component at its refracted
  /// direction shoreward_rad + alpha1, in [0, 2 pi); a dropped component has density 0 and keeps
  /// its offshore direction.
  DirectionalSpectrum site;
  /// E1 / E0 = (c_g0 cos alpha0) / (c_g1 cos alpha1) per component [-], nw x nd; 0 when dropped.
  Eigen::MatrixXd energy_factor;
  /// What became of component (i, j): fate[i * nd + j].
  std::vector<ComponentFate> fate;
  double offshore_variance_m2 = 0.0;          ///< m0 offshore [m^2]
  double travelling_offshore_fraction = 0.0;  ///< of the offshore variance [-]
  double turned_back_fraction = 0.0;          ///< of the offshore variance [-]
  SeaStateSummary offshore;                   ///< of the spectrum given
  std::optional<SeaStateSummary> site_summary;  ///< std::nullopt when nothing reaches the site

  /// All energy that does not reach the site, as a fraction of the offshore variance [-].
  [[nodiscard]] double dropped_fraction() const { return travelling_offshore_fraction + turned_back_fraction; }
};

/// Refracts and shoals `offshore` from contours.offshore_depth_m to contours.site_depth_m.
/// Throws InputError(source, "field ...", ...) for an invalid spectrum (validate()), one without
/// energy, a depth that is not > 0 (nan included), a non-finite normal, or g not > 0.
[[nodiscard]] SiteTransformation transform_to_site(const DirectionalSpectrum& offshore, const Contours& contours,
                                                   double g = 9.81,
                                                   const std::string& source = "site transformation");

/// The same along a depth profile: depths_m[0] offshore .. depths_m.back() at the site, 2 to
/// max_profile_depths of them, each > 0. Snell's law and the flux are applied from depth to depth;
/// the result equals transform_to_site() with the end depths unless a component turns back on
/// the way, which only a depth greater than the offshore one can do.
[[nodiscard]] SiteTransformation transform_along_profile(const DirectionalSpectrum& offshore, double shoreward_rad,
                                                         std::span<const double> depths_m, double g = 9.81,
                                                         const std::string& source = "site transformation");

// ----- from sea-state parameters --------------------------------------------------------------

/// An offshore sea state as it is usually given.
struct OffshoreSea {
  SpectrumParameters spectrum;       ///< shape, Hs, Tp | Tz | T1 (waves/spectrum.hpp)
  double mean_direction_rad = 0.0;   ///< travelling towards, same frame as the contours [rad]
  Spreading spreading;               ///< about the mean direction (waves/sea_state.hpp)
};

/// How an OffshoreSea is discretised.
struct SiteGrid {
  /// Frequencies (frequency_grid()); bin widths are the trapezoid weights (statistics.hpp), so
  /// that m0 is the trapezoid integral. count <= max_site_frequencies.
  FrequencyGridOptions frequencies;
  /// Directions 360 j / n deg, j = 0 .. n - 1; 1 <= n <= max_site_directions (72: every 5 deg).
  int direction_count = 72;
};

/// The offshore spectrum S(omega_i) D(theta_j) of `sea` on `grid` (direction_weights()).
/// Throws InputError(source, ...) for invalid parameters or grid.
[[nodiscard]] DirectionalSpectrum offshore_spectrum(const OffshoreSea& sea, const SiteGrid& grid = {},
                                                    const std::string& source = "offshore sea");

/// offshore_spectrum() transformed by transform_to_site(); the site's Hs, Tz, Tp and mean
/// direction are in site_summary, the energy that does not reach in dropped_fraction().
[[nodiscard]] SiteTransformation transform_sea_state(const OffshoreSea& sea, const Contours& contours,
                                                     const SiteGrid& grid = {}, double g = 9.81,
                                                     const std::string& source = "offshore sea");

// ----- harbour amplification ------------------------------------------------------------------

/// Amplitude factors on a full grid of wave period x direction, from a harbour agitation model or
/// physical model tests: the wave amplitude at the berth over the amplitude at the site.
/// Directions are in the spectrum's frame (travelling towards).
struct HarbourTable {
  std::string source = "harbour table";  ///< the file, for messages
  std::vector<double> period_s;          ///< np periods [s], strictly ascending, > 0, np >= 2
  /// nd directions [rad], strictly ascending, nd >= 2, last - first <= 2 pi. The table covers
  /// first..last only: to cover the whole circle give both 0 and 360 deg.
  std::vector<double> direction_rad;
  Eigen::MatrixXd amplification;         ///< np x nd amplitude factors [-], >= 0
};

/// Messages naming field, value and rule; empty when valid (np, nd within the bounds).
[[nodiscard]] std::vector<std::string> validate(const HarbourTable& table);

/// The factor at (period, direction) by bilinear interpolation in period and direction;
/// std::nullopt outside the table (nothing is extrapolated). A direction is taken modulo 2 pi
/// onto first..last. The table must be valid.
[[nodiscard]] std::optional<double> amplification_at(const HarbourTable& table, double period_s, double direction_rad);

struct HarbourOptions {
  /// The largest share of the site's variance that may lie outside the table [-], 0..1. Beyond
  /// it the table does not describe the sea state and amplify() refuses it.
  double max_outside_fraction = 0.01;
};

struct HarbourResponse {
  /// The site's components with energy times factor^2; components outside the table are 0.
  DirectionalSpectrum spectrum;
  /// The site's variance outside the table's periods or directions, over the site's variance [-].
  double outside_fraction = 0.0;
  std::optional<SeaStateSummary> summary;  ///< std::nullopt when nothing is left
};

/// Applies the table per component at T = 2 pi / omega_i and the component's direction.
/// Components outside the table are dropped and reported in outside_fraction; more than
/// options.max_outside_fraction of the energy outside is an InputError(table.source, ...).
[[nodiscard]] HarbourResponse amplify(const DirectionalSpectrum& site, const HarbourTable& table,
                                      const HarbourOptions& options = {});

/// A harbour table from CSV text with columns period_s, direction_deg, amplification (any order,
/// other columns ignored; core/csv.hpp conventions): one row per cell of a full grid. A missing
/// or duplicated cell, a value that is not a number, a period not > 0, a negative factor, more
/// than max_harbour_periods x max_harbour_directions cells, or fewer than 2 periods or directions
/// is an InputError naming `path` and the line and column (or the missing cell).
[[nodiscard]] HarbourTable parse_harbour_table(std::string_view text, const std::string& path);
/// The same from a file (read_text_file()).
[[nodiscard]] HarbourTable read_harbour_table(const std::string& path);

}  // namespace workability::waves
