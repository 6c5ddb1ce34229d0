// A forecast's sea states moved from the forecast point to the site (docs/forecast.md, "From
// offshore to the site"): each step's spectrum (the table's shape at the step's Hs, period and
// mean direction, spread cos-2s) refracted and shoaled over straight parallel contours
// (waves/site_transformation.hpp), a harbour's amplification table applied when given, and the
// bound long wave of the site's spectrum estimated (second-order difference-frequency theory,
// mooring/long_waves.hpp) as an extra quantity.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "forecast/forecast.hpp"
#include "waves/site_transformation.hpp"

namespace workability::forecast {

struct SiteSettings {
  /// Depth contours: shoreward_rad is the direction of decreasing depth, travelling towards,
  /// clockwise from north [rad]; depths [m].
  waves::Contours contours;
  waves::Spreading spreading{waves::SpreadingKind::cos_2s, 10.0};
  /// The spectrum the steps are built with (the table's).
  waves::SpectrumShape shape = waves::SpectrumShape::pierson_moskowitz;
  double gamma = 3.3;
  std::optional<waves::HarbourTable> harbour;
  /// The long wave: difference frequencies up to this [rad/s] (periods from 20 s).
  double long_wave_omega_max_rad_s = 2.0 * 3.141592653589793 / 20.0;
};

/// The bound long wave's significant height [m] under a spectrum in water `depth_m`, the
/// components taken collinear (an upper estimate: directional spreading weakens the set-down):
/// 4 sqrt(sum over pairs i > j with w_i - w_j <= omega_max of (a_i a_j D_ij)^2 / 2), a_i the
/// component amplitudes sqrt(2 S_i dw_i), D the difference-frequency transfer function
/// (Hasselmann 1962; mooring::bound_wave_coefficients). For a narrow band it tends to
/// |D(w, w)| Hs^2 / 4, D(w, w) the set-down of Longuet-Higgins and Stewart (1962).
[[nodiscard]] double bound_long_wave_hs(const waves::DirectionalSpectrum& spectrum, double depth_m, double omega_max_rad_s,
                                        double g = 9.81);

/// Each step at the site. A step missing Hs, a period or its direction cannot be moved there:
/// it keeps its values but gets a missing_reason, so it is never judged with its offshore
/// values; a calm step stays calm. The notes say what was assumed, how many steps could not be
/// moved and the largest share of energy that did not reach the site. InputError naming
/// `source` and the step's time for a step whose spectrum cannot be built, for invalid contours
/// or spreading, and from the harbour table when a step's energy lies outside it.
[[nodiscard]] std::vector<ForecastSeaState> at_site(const std::vector<ForecastSeaState>& offshore, waves::PeriodKind period_kind,
                                                    const SiteSettings& site, const std::string& source,
                                                    std::vector<std::string>& notes);

}  // namespace workability::forecast
