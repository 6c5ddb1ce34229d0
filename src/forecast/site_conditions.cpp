#include "forecast/site_conditions.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "core/error.hpp"
#include "mooring/long_waves.hpp"

namespace workability::forecast {

namespace {
constexpr double deg = std::numbers::pi / 180.0;

double compass_deg(double rad) {
  double d = std::fmod(rad / deg, 360.0);
  return d < 0.0 ? d + 360.0 : d;
}
}  // namespace

double bound_long_wave_hs(const waves::DirectionalSpectrum& s, double depth_m, double omega_max, double g) {
  const std::size_t nw = s.omega_rad_s.size();
  std::vector<double> a(nw);
  double largest = 0.0;
  for (std::size_t i = 0; i < nw; ++i) {
    a[i] = std::sqrt(2.0 * s.density.row(static_cast<Eigen::Index>(i)).sum() * s.bin_width_rad_s[i]);
    largest = std::max(largest, a[i]);
  }
  double variance = 0.0;
  for (std::size_t i = 0; i < nw; ++i) {
    if (a[i] < 1e-4 * largest) continue;  // the tails: 1e-8 of the pair products
    for (std::size_t j = 0; j < i; ++j) {
      if (s.omega_rad_s[i] - s.omega_rad_s[j] > omega_max || a[j] < 1e-4 * largest) continue;
      const double d = mooring::bound_wave_coefficients(s.omega_rad_s[i], s.omega_rad_s[j], depth_m, g).elevation;
      const double amplitude = a[i] * a[j] * d;
      variance += 0.5 * amplitude * amplitude;
    }
  }
  return 4.0 * std::sqrt(variance);
}

std::vector<ForecastSeaState> at_site(const std::vector<ForecastSeaState>& offshore, waves::PeriodKind period_kind,
                                      const SiteSettings& site, const std::string& source, std::vector<std::string>& notes) {
  if (!(site.contours.offshore_depth_m > 0.0) || !(site.contours.site_depth_m > 0.0))
    throw InputError("--site-depth", "", "the offshore and site depths must be > 0 m");
  if (site.contours.site_depth_m > site.contours.offshore_depth_m)
    throw InputError("--site-depth", "", fmt::format("{:g} m is deeper than the forecast point's {:g} m: the contours run the other way",
                                                     site.contours.site_depth_m, site.contours.offshore_depth_m));
  waves::SiteGrid grid;
  grid.frequencies = {0.1, 4.0, 160};  // periods 1.6..63 s, 0.024 rad/s bins
  grid.direction_count = 72;
  std::vector<ForecastSeaState> out;
  out.reserve(offshore.size());
  double worst_dropped = 0.0, worst_harbour = 0.0, largest_long = 0.0;
  std::size_t moved = 0, unmoved = 0;
  for (const auto& s : offshore) {
    const std::optional<double> period = s.tp_s ? s.tp_s : s.tz_s;
    if (s.hs_m && *s.hs_m == 0.0) {  // calm offshore, calm at the site
      out.push_back(s);
      out.back().long_wave_hs_m = 0.0;
      continue;
    }
    if (!s.hs_m || !period || !s.wave_from_deg) {
      out.push_back(s);
      out.back().missing_reason = fmt::format("cannot be moved to the site without {}",
                                              !s.hs_m ? "an Hs" : !period ? "a period" : "a wave direction");
      ++unmoved;
      continue;
    }
    waves::OffshoreSea sea;
    sea.spectrum.shape = site.shape;
    sea.spectrum.gamma = site.gamma;
    sea.spectrum.hs_m = *s.hs_m;
    sea.spectrum.period_s = *period;
    sea.spectrum.period_kind = s.tp_s ? waves::PeriodKind::tp : waves::PeriodKind::tz;
    sea.mean_direction_rad = (*s.wave_from_deg + 180.0) * deg;  // coming from -> travelling towards
    sea.spreading = site.spreading;
    const std::string where = fmt::format("{} at {}", source, climate::series::format_utc(s.time_s));
    const waves::SiteTransformation t = waves::transform_sea_state(sea, site.contours, grid, 9.81, where);
    worst_dropped = std::max(worst_dropped, t.dropped_fraction());
    waves::DirectionalSpectrum spectrum = t.site;
    std::optional<waves::SeaStateSummary> summary = t.site_summary;
    if (site.harbour && summary) {
      waves::HarbourResponse h;
      try {
        h = waves::amplify(spectrum, *site.harbour);
      } catch (const InputError& e) {
        throw InputError(e.file(), e.where(), fmt::format("{} (the step of {})", e.problem(), where));
      }
      worst_harbour = std::max(worst_harbour, h.outside_fraction);
      spectrum = h.spectrum;
      summary = h.summary;
    }
    ForecastSeaState at = s;
    if (!summary) {
      at.hs_m = 0.0;  // nothing reaches the site: calm there
      at.long_wave_hs_m = 0.0;
    } else {
      at.hs_m = summary->hs_m;
      at.tp_s = summary->tp_s;
      at.tz_s = summary->tz_s;
      at.wave_from_deg = compass_deg(summary->mean_direction_rad + std::numbers::pi);
      at.long_wave_hs_m = bound_long_wave_hs(spectrum, site.contours.site_depth_m, site.long_wave_omega_max_rad_s);
      largest_long = std::max(largest_long, *at.long_wave_hs_m);
    }
    // The table is built on one of the periods: keep that one, from the site's spectrum.
    if (period_kind == waves::PeriodKind::tp) at.tz_s.reset();
    else at.tp_s.reset();
    out.push_back(at);
    ++moved;
  }
  notes.push_back(fmt::format("site: {} steps refracted and shoaled from {:g} m to {:g} m of water over straight parallel contours "
                              "(shoreward {:.0f} deg true), cos-2s spreading s = {:g}; the site's Hs, {} and mean direction "
                              "from its spectrum, judged as if of the table's {} shape (docs/forecast.md)",
                              moved, site.contours.offshore_depth_m, site.contours.site_depth_m, compass_deg(site.contours.shoreward_rad),
                              site.spreading.exponent, period_kind == waves::PeriodKind::tp ? "Tp" : "Tz", waves::to_string(site.shape)));
  if (unmoved > 0)
    notes.push_back(fmt::format("site: {} steps without Hs, a period or a direction could not be moved to the site: not judged",
                                unmoved));
  notes.push_back(fmt::format("site: at most {:.1f} % of a step's energy travels offshore or turns back and does not reach the site",
                              100.0 * worst_dropped));
  if (site.harbour)
    notes.push_back(fmt::format("harbour table {}: at most {:.2f} % of a step's energy lies outside it (dropped)", site.harbour->source,
                                100.0 * worst_harbour));
  notes.push_back(fmt::format("long wave: the bound long wave of each site spectrum in {:g} m (collinear: an upper estimate), "
                              "periods from {:.0f} s; largest Hs {:.3f} m; reported, not a criterion of the table",
                              site.contours.site_depth_m, 2.0 * std::numbers::pi / site.long_wave_omega_max_rad_s, largest_long));
  return out;
}

}  // namespace workability::forecast
