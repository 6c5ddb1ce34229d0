#include "waves/site_transformation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include <fmt/format.h>

#include "core/csv.hpp"
#include "core/error.hpp"
#include "core/text_file.hpp"
#include "waves/dispersion.hpp"
#include "waves/statistics.hpp"

namespace workability::waves {

namespace {

constexpr double pi = std::numbers::pi;
constexpr double two_pi = 2.0 * std::numbers::pi;
constexpr double deg = std::numbers::pi / 180.0;

// An angle in [0, 2 pi).
double wrapped(double angle) {
  double a = std::fmod(angle, two_pi);
  if (a < 0.0) a += two_pi;
  return a >= two_pi ? 0.0 : a;
}

// Positive and not nan; infinity (deep water) allowed.
bool valid_depth(double h) { return h > 0.0; }

}  // namespace

DirectionalSpectrum spectrum_on_directions(std::vector<double> omega_rad_s, std::vector<double> bin_width_rad_s,
                                           std::span<const double> direction_rad, Eigen::MatrixXd density) {
  DirectionalSpectrum s;
  s.direction_rad.resize(static_cast<Eigen::Index>(omega_rad_s.size()), static_cast<Eigen::Index>(direction_rad.size()));
  for (Eigen::Index i = 0; i < s.direction_rad.rows(); ++i)
    for (Eigen::Index j = 0; j < s.direction_rad.cols(); ++j)
      s.direction_rad(i, j) = direction_rad[static_cast<std::size_t>(j)];
  s.omega_rad_s = std::move(omega_rad_s);
  s.bin_width_rad_s = std::move(bin_width_rad_s);
  s.density = std::move(density);
  return s;
}

std::vector<std::string> validate(const DirectionalSpectrum& s) {
  std::vector<std::string> m;
  const std::size_t nw = s.omega_rad_s.size();
  const auto nd = static_cast<std::size_t>(s.density.cols());
  // Sizes first: nothing below runs on a spectrum beyond the bounds or of mismatched shapes.
  if (nw < 1 || nw > max_site_frequencies)
    m.push_back(fmt::format("omega_rad_s has {} frequencies, violates 1 <= count <= {}", nw, max_site_frequencies));
  if (nd < 1 || nd > max_site_directions)
    m.push_back(fmt::format("density has {} direction columns, violates 1 <= count <= {}", nd, max_site_directions));
  if (!m.empty()) return m;
  if (s.bin_width_rad_s.size() != nw)
    m.push_back(fmt::format("bin_width_rad_s has {} values, expected one per frequency ({})", s.bin_width_rad_s.size(), nw));
  if (static_cast<std::size_t>(s.density.rows()) != nw)
    m.push_back(fmt::format("density has {} rows, expected one per frequency ({})", s.density.rows(), nw));
  if (s.direction_rad.rows() != s.density.rows() || s.direction_rad.cols() != s.density.cols())
    m.push_back(fmt::format("direction_rad is {} x {}, expected the shape of density ({} x {})", s.direction_rad.rows(),
                            s.direction_rad.cols(), s.density.rows(), s.density.cols()));
  if (!m.empty()) return m;
  for (std::size_t i = 0; i < nw; ++i) {
    const double w = s.omega_rad_s[i];
    if (!(w > 0.0) || !std::isfinite(w)) {
      m.push_back(fmt::format("omega_rad_s[{}] = {} violates 0 < omega < inf", i, w));
      break;
    }
    if (i > 0 && !(w > s.omega_rad_s[i - 1])) {
      m.push_back(fmt::format("omega_rad_s[{}] = {} does not exceed omega_rad_s[{}] = {}: expected strictly ascending",
                              i, w, i - 1, s.omega_rad_s[i - 1]));
      break;
    }
  }
  for (std::size_t i = 0; i < nw; ++i)
    if (const double b = s.bin_width_rad_s[i]; !(b > 0.0) || !std::isfinite(b)) {
      m.push_back(fmt::format("bin_width_rad_s[{}] = {} violates 0 < width < inf", i, b));
      break;
    }
  if (!s.direction_rad.allFinite()) m.push_back("direction_rad holds a value that is not finite");
  bool density_ok = true;
  for (Eigen::Index i = 0; i < s.density.rows() && density_ok; ++i)
    for (Eigen::Index j = 0; j < s.density.cols() && density_ok; ++j)
      if (const double v = s.density(i, j); !(v >= 0.0) || !std::isfinite(v)) {
        m.push_back(fmt::format("density({}, {}) = {} violates 0 <= density < inf", i, j, v));
        density_ok = false;
      }
  return m;
}

double variance(const DirectionalSpectrum& s) {
  double m0 = 0.0;
  for (std::size_t i = 0; i < s.omega_rad_s.size(); ++i)
    m0 += s.density.row(static_cast<Eigen::Index>(i)).sum() * s.bin_width_rad_s[i];
  return m0;
}

std::optional<SeaStateSummary> summarise(const DirectionalSpectrum& s) {
  const std::size_t nw = s.omega_rad_s.size();
  double m0 = 0.0, m2 = 0.0, east = 0.0, north = 0.0;
  std::vector<double> point(nw, 0.0);
  for (std::size_t i = 0; i < nw; ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    const double w = s.omega_rad_s[i], b = s.bin_width_rad_s[i];
    point[i] = s.density.row(r).sum();
    m0 += point[i] * b;
    m2 += w * w * point[i] * b;
    for (Eigen::Index j = 0; j < s.density.cols(); ++j) {
      // Clockwise from north: the direction's unit vector is (sin theta, cos theta) in (east, north).
      const double e = s.density(r, j) * b;
      east += e * std::sin(s.direction_rad(r, j));
      north += e * std::cos(s.direction_rad(r, j));
    }
  }
  if (!(m0 > 0.0)) return std::nullopt;
  SeaStateSummary out;
  out.hs_m = 4.0 * std::sqrt(m0);
  out.tz_s = two_pi * std::sqrt(m0 / m2);
  const std::size_t p = static_cast<std::size_t>(std::max_element(point.begin(), point.end()) - point.begin());
  double omega_peak = s.omega_rad_s[p];
  if (p > 0 && p + 1 < nw) {
    // Vertex of the parabola through the peak bin and its neighbours (any spacing). With the
    // middle value the largest, the vertex lies between the neighbours.
    const double x0 = s.omega_rad_s[p - 1], x1 = s.omega_rad_s[p], x2 = s.omega_rad_s[p + 1];
    const double y0 = point[p - 1], y1 = point[p], y2 = point[p + 1];
    const double num = (x1 - x0) * (x1 - x0) * (y1 - y2) - (x1 - x2) * (x1 - x2) * (y1 - y0);
    const double den = (x1 - x0) * (y1 - y2) - (x1 - x2) * (y1 - y0);
    if (den != 0.0) omega_peak = std::clamp(x1 - 0.5 * num / den, x0, x2);
  }
  out.tp_s = two_pi / omega_peak;
  out.mean_direction_rad = wrapped(std::atan2(east, north));
  out.mean_resultant_length = std::min(1.0, std::hypot(east, north) / m0);
  return out;
}

SiteTransformation transform_along_profile(const DirectionalSpectrum& offshore, double shoreward_rad,
                                           std::span<const double> depths_m, double g, const std::string& source) {
  throw_if_invalid(validate(offshore), source, "field offshore spectrum");
  if (depths_m.size() < 2 || depths_m.size() > max_profile_depths)
    throw InputError(source, "field depths_m",
                     fmt::format("{} depths given, violates 2 <= count <= {} (offshore first, the site last)",
                                 depths_m.size(), max_profile_depths));
  for (std::size_t d = 0; d < depths_m.size(); ++d)
    if (!valid_depth(depths_m[d]))
      throw InputError(source, "field depths_m",
                       fmt::format("depths_m[{}] = {} violates depth > 0 (infinity for deep water)", d, depths_m[d]));
  if (!std::isfinite(shoreward_rad))
    throw InputError(source, "field shoreward_rad", fmt::format("shoreward_rad = {} is not finite", shoreward_rad));
  if (!(g > 0.0) || !std::isfinite(g)) throw InputError(source, "field g", fmt::format("g = {} violates 0 < g < inf", g));
  const double total = variance(offshore);
  if (!(total > 0.0)) throw InputError(source, "field offshore spectrum", "the spectrum holds no energy (every density is 0)");

  const auto nw = static_cast<Eigen::Index>(offshore.omega_rad_s.size());
  const Eigen::Index nd = offshore.density.cols();
  const std::size_t nh = depths_m.size();
  SiteTransformation out;
  out.site = offshore;
  out.energy_factor = Eigen::MatrixXd::Zero(nw, nd);
  out.fate.assign(static_cast<std::size_t>(nw * nd), ComponentFate::reaches);
  out.offshore_variance_m2 = total;
  double offshore_energy = 0.0, turned_energy = 0.0;
  std::vector<double> k(nh), cg(nh);
  for (Eigen::Index i = 0; i < nw; ++i) {
    const double omega = offshore.omega_rad_s[static_cast<std::size_t>(i)];
    const double width = offshore.bin_width_rad_s[static_cast<std::size_t>(i)];
    for (std::size_t d = 0; d < nh; ++d) {
      k[d] = wave_number(omega, depths_m[d], g);
      cg[d] = group_velocity(omega, depths_m[d], g);
    }
    for (Eigen::Index j = 0; j < nd; ++j) {
      const double energy = offshore.density(i, j) * width;
      auto& fate = out.fate[static_cast<std::size_t>(i * nd + j)];
      const double alpha0 = std::remainder(offshore.direction_rad(i, j) - shoreward_rad, two_pi);
      if (std::abs(alpha0) >= 0.5 * pi - along_contour_tolerance_rad) {
        fate = ComponentFate::travels_offshore;
        offshore_energy += energy;
        out.site.density(i, j) = 0.0;
        continue;
      }
      // Snell's invariant: the wavenumber along the contours, k sin alpha, is the same at every
      // depth. Each step keeps the energy flux between neighbouring rays, c_g cos alpha times
      // the energy; the product over the steps telescopes to the end depths' ratio.
      const double along = k[0] * std::sin(alpha0);
      double cos_alpha = std::cos(alpha0), sin_alpha = std::sin(alpha0), factor = 1.0;
      for (std::size_t d = 1; d < nh && fate == ComponentFate::reaches; ++d) {
        const double s = along / k[d];
        if (std::abs(s) >= 1.0) {
          fate = ComponentFate::turned_back;
          break;
        }
        const double c = std::sqrt((1.0 - s) * (1.0 + s));  // cos alpha, accurate near 90 deg
        factor *= (cg[d - 1] * cos_alpha) / (cg[d] * c);
        cos_alpha = c;
        sin_alpha = s;
      }
      if (fate == ComponentFate::turned_back) {
        turned_energy += energy;
        out.site.density(i, j) = 0.0;
        continue;
      }
      out.energy_factor(i, j) = factor;
      out.site.density(i, j) = offshore.density(i, j) * factor;
      out.site.direction_rad(i, j) = wrapped(shoreward_rad + std::atan2(sin_alpha, cos_alpha));
    }
  }
  out.travelling_offshore_fraction = offshore_energy / total;
  out.turned_back_fraction = turned_energy / total;
  out.offshore = *summarise(offshore);
  out.site_summary = summarise(out.site);
  return out;
}

SiteTransformation transform_to_site(const DirectionalSpectrum& offshore, const Contours& contours, double g,
                                     const std::string& source) {
  if (!valid_depth(contours.offshore_depth_m))
    throw InputError(source, "field offshore_depth_m",
                     fmt::format("offshore_depth_m = {} violates depth > 0 (infinity for deep water)", contours.offshore_depth_m));
  if (!valid_depth(contours.site_depth_m))
    throw InputError(source, "field site_depth_m",
                     fmt::format("site_depth_m = {} violates depth > 0 (infinity for deep water)", contours.site_depth_m));
  const double depths[] = {contours.offshore_depth_m, contours.site_depth_m};
  return transform_along_profile(offshore, contours.shoreward_rad, depths, g, source);
}

DirectionalSpectrum offshore_spectrum(const OffshoreSea& sea, const SiteGrid& grid, const std::string& source) {
  // Bounds before anything is allocated (docs/site_waves.md, "Bounds").
  if (grid.frequencies.count < 3 || static_cast<std::size_t>(grid.frequencies.count) > max_site_frequencies)
    throw InputError(source, "field frequencies.count",
                     fmt::format("frequencies.count = {} violates 3 <= count <= {}", grid.frequencies.count, max_site_frequencies));
  if (grid.direction_count < 1 || static_cast<std::size_t>(grid.direction_count) > max_site_directions)
    throw InputError(source, "field direction_count",
                     fmt::format("direction_count = {} violates 1 <= count <= {}", grid.direction_count, max_site_directions));
  if (!std::isfinite(sea.mean_direction_rad))
    throw InputError(source, "field mean_direction_rad", fmt::format("mean_direction_rad = {} is not finite", sea.mean_direction_rad));
  throw_if_invalid(validate(grid.frequencies), source, "field frequencies");
  const Spectrum spectrum = make_spectrum(sea.spectrum, source);
  std::vector<double> omega = frequency_grid(grid.frequencies);
  const Eigen::VectorXd q = quadrature_weights(omega, Quadrature::trapezoid);
  std::vector<double> widths(q.data(), q.data() + q.size());
  std::vector<double> directions(static_cast<std::size_t>(grid.direction_count));
  for (std::size_t j = 0; j < directions.size(); ++j)
    directions[j] = two_pi * static_cast<double>(j) / static_cast<double>(directions.size());
  const auto weights = direction_weights(sea.spreading, wrapped(sea.mean_direction_rad), directions);
  Eigen::MatrixXd s = directional_spectrum(density(spectrum, omega), weights);
  return spectrum_on_directions(std::move(omega), std::move(widths), directions, std::move(s));
}

SiteTransformation transform_sea_state(const OffshoreSea& sea, const Contours& contours, const SiteGrid& grid, double g,
                                       const std::string& source) {
  return transform_to_site(offshore_spectrum(sea, grid, source), contours, g, source);
}

// ----- harbour amplification ---------------------------------------------------------------------

std::vector<std::string> validate(const HarbourTable& t) {
  std::vector<std::string> m;
  const std::size_t np = t.period_s.size(), nd = t.direction_rad.size();
  if (np < 2 || np > max_harbour_periods)
    m.push_back(fmt::format("{} periods, violates 2 <= count <= {}", np, max_harbour_periods));
  if (nd < 2 || nd > max_harbour_directions)
    m.push_back(fmt::format("{} directions, violates 2 <= count <= {}", nd, max_harbour_directions));
  if (!m.empty()) return m;
  if (static_cast<std::size_t>(t.amplification.rows()) != np || static_cast<std::size_t>(t.amplification.cols()) != nd)
    m.push_back(fmt::format("amplification is {} x {}, expected periods x directions ({} x {})", t.amplification.rows(),
                            t.amplification.cols(), np, nd));
  for (std::size_t i = 0; i < np; ++i)
    if (!(t.period_s[i] > 0.0) || !std::isfinite(t.period_s[i]) || (i > 0 && !(t.period_s[i] > t.period_s[i - 1]))) {
      m.push_back(fmt::format("period_s[{}] = {}: expected finite periods > 0, strictly ascending", i, t.period_s[i]));
      break;
    }
  for (std::size_t j = 0; j < nd; ++j)
    if (!std::isfinite(t.direction_rad[j]) || (j > 0 && !(t.direction_rad[j] > t.direction_rad[j - 1]))) {
      m.push_back(fmt::format("direction_rad[{}] = {}: expected finite directions, strictly ascending", j, t.direction_rad[j]));
      break;
    }
  if (m.empty() && t.direction_rad.back() - t.direction_rad.front() > two_pi + 1e-9)
    m.push_back(fmt::format("directions span {} deg, more than a full circle", (t.direction_rad.back() - t.direction_rad.front()) / deg));
  if (m.empty())
    for (Eigen::Index i = 0; i < t.amplification.rows(); ++i)
      for (Eigen::Index j = 0; j < t.amplification.cols(); ++j)
        if (const double f = t.amplification(i, j); !(f >= 0.0) || !std::isfinite(f)) {
          m.push_back(fmt::format("amplification({}, {}) = {} violates 0 <= factor < inf", i, j, f));
          return m;
        }
  return m;
}

namespace {

// Where x lies on an ascending axis: the lower index and the fraction towards the next, or
// std::nullopt outside it. Points within a relative 1e-9 of an end count as on it (a period
// from 2 pi / omega, a direction from degrees).
std::optional<std::pair<std::size_t, double>> locate(const std::vector<double>& axis, double x, double tolerance) {
  if (x < axis.front() - tolerance || x > axis.back() + tolerance || !std::isfinite(x)) return std::nullopt;
  x = std::clamp(x, axis.front(), axis.back());
  std::size_t hi = static_cast<std::size_t>(std::upper_bound(axis.begin(), axis.end(), x) - axis.begin());
  hi = std::clamp<std::size_t>(hi, 1, axis.size() - 1);
  const std::size_t lo = hi - 1;
  return std::pair{lo, (x - axis[lo]) / (axis[hi] - axis[lo])};
}

}  // namespace

std::optional<double> amplification_at(const HarbourTable& t, double period_s, double direction_rad) {
  // The direction onto first .. first + 2 pi; one just below first (by rounding) stays at first.
  const double first = t.direction_rad.front();
  double r = std::remainder(direction_rad - first, two_pi);
  if (r < 0.0) r = r > -1e-9 ? 0.0 : r + two_pi;
  const auto p = locate(t.period_s, period_s, 1e-9 * t.period_s.back());
  const auto d = locate(t.direction_rad, first + r, 1e-9);
  if (!p || !d) return std::nullopt;
  const auto [i, u] = *p;
  const auto [j, v] = *d;
  const auto a = [&](std::size_t ii, std::size_t jj) {
    return t.amplification(static_cast<Eigen::Index>(ii), static_cast<Eigen::Index>(jj));
  };
  return (1.0 - u) * (1.0 - v) * a(i, j) + u * (1.0 - v) * a(i + 1, j) + (1.0 - u) * v * a(i, j + 1) +
         u * v * a(i + 1, j + 1);
}

HarbourResponse amplify(const DirectionalSpectrum& site, const HarbourTable& table, const HarbourOptions& options) {
  throw_if_invalid(validate(table), table.source);
  throw_if_invalid(validate(site), "harbour amplification", "field site spectrum");
  if (!(options.max_outside_fraction >= 0.0 && options.max_outside_fraction <= 1.0))
    throw InputError("harbour amplification", "field max_outside_fraction",
                     fmt::format("max_outside_fraction = {} violates 0 <= fraction <= 1", options.max_outside_fraction));
  HarbourResponse out;
  out.spectrum = site;
  double total = 0.0, outside = 0.0;
  for (Eigen::Index i = 0; i < site.density.rows(); ++i) {
    const double omega = site.omega_rad_s[static_cast<std::size_t>(i)];
    const double width = site.bin_width_rad_s[static_cast<std::size_t>(i)];
    for (Eigen::Index j = 0; j < site.density.cols(); ++j) {
      if (site.density(i, j) == 0.0) continue;  // dropped on the way, or no energy: nothing to look up
      const double energy = site.density(i, j) * width;
      total += energy;
      if (const auto f = amplification_at(table, two_pi / omega, site.direction_rad(i, j))) {
        out.spectrum.density(i, j) = site.density(i, j) * *f * *f;
      } else {
        outside += energy;
        out.spectrum.density(i, j) = 0.0;
      }
    }
  }
  out.outside_fraction = total > 0.0 ? outside / total : 0.0;
  if (out.outside_fraction > options.max_outside_fraction)
    throw InputError(table.source, "",
                     fmt::format("{:.3g} % of the site's wave energy lies outside the table (periods {:g}..{:g} s, "
                                 "directions {:g}..{:g} deg), more than the {:g} % allowed (max_outside_fraction)",
                                 100.0 * out.outside_fraction, table.period_s.front(), table.period_s.back(),
                                 table.direction_rad.front() / deg, table.direction_rad.back() / deg,
                                 100.0 * options.max_outside_fraction));
  out.summary = summarise(out.spectrum);
  return out;
}

HarbourTable parse_harbour_table(std::string_view text, const std::string& path) {
  const csv::Table csv_table = csv::parse(text, path);
  const std::size_t c_period = csv_table.column("period_s");
  const std::size_t c_direction = csv_table.column("direction_deg");
  const std::size_t c_factor = csv_table.column("amplification");
  constexpr std::size_t max_cells = max_harbour_periods * max_harbour_directions;
  if (csv_table.rows.size() > max_cells)
    throw InputError(path, fmt::format("line {}", csv_table.rows[max_cells].line),
                     fmt::format("{} rows, more than the {} cells of a {} x {} table allowed", csv_table.rows.size(),
                                 max_cells, max_harbour_periods, max_harbour_directions));
  struct Cell {
    double period_s, direction_deg, factor;
    std::size_t line;
  };
  std::vector<Cell> cells;
  cells.reserve(csv_table.rows.size());
  for (const auto& row : csv_table.rows) {
    const auto where = [&](std::string_view column) { return fmt::format("line {}, column {}", row.line, column); };
    const double period = csv_table.number(row, c_period);
    const double direction = csv_table.number(row, c_direction);
    const double factor = csv_table.number(row, c_factor);
    if (!(period > 0.0))
      throw InputError(path, where("period_s"), fmt::format("period_s = {} violates period > 0 (a wave period in s)", period));
    if (!(factor >= 0.0))
      throw InputError(path, where("amplification"),
                       fmt::format("amplification = {} violates factor >= 0 (an amplitude ratio)", factor));
    cells.push_back(Cell{period, direction, factor, row.line});
  }
  std::vector<double> periods, directions;
  for (const auto& c : cells) {
    periods.push_back(c.period_s);
    directions.push_back(c.direction_deg);
  }
  for (auto* axis : {&periods, &directions}) {
    std::sort(axis->begin(), axis->end());
    axis->erase(std::unique(axis->begin(), axis->end()), axis->end());
  }
  if (periods.size() < 2 || periods.size() > max_harbour_periods)
    throw InputError(path, "column period_s",
                     fmt::format("{} distinct periods, violates 2 <= count <= {}", periods.size(), max_harbour_periods));
  if (directions.size() < 2 || directions.size() > max_harbour_directions)
    throw InputError(path, "column direction_deg",
                     fmt::format("{} distinct directions, violates 2 <= count <= {}", directions.size(), max_harbour_directions));
  if (directions.back() - directions.front() > 360.0)
    throw InputError(path, "column direction_deg",
                     fmt::format("directions {:g}..{:g} deg span more than 360 deg", directions.front(), directions.back()));
  const std::size_t np = periods.size(), nd = directions.size();
  HarbourTable t;
  t.source = path;
  t.period_s = periods;
  for (double d : directions) t.direction_rad.push_back(d * deg);
  t.amplification = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(np), static_cast<Eigen::Index>(nd));
  std::vector<std::size_t> line_of(np * nd, 0);
  for (const auto& c : cells) {
    const auto i = static_cast<std::size_t>(std::lower_bound(periods.begin(), periods.end(), c.period_s) - periods.begin());
    const auto j = static_cast<std::size_t>(std::lower_bound(directions.begin(), directions.end(), c.direction_deg) -
                                            directions.begin());
    std::size_t& seen = line_of[i * nd + j];
    if (seen != 0)
      throw InputError(path, fmt::format("line {}", c.line),
                       fmt::format("the cell period_s = {:g}, direction_deg = {:g} is given twice (first on line {})",
                                   c.period_s, c.direction_deg, seen));
    seen = c.line;
    t.amplification(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = c.factor;
  }
  if (cells.size() != np * nd) {
    const auto missing = static_cast<std::size_t>(std::find(line_of.begin(), line_of.end(), 0) - line_of.begin());
    throw InputError(path, "",
                     fmt::format("incomplete grid: {} periods x {} directions need {} rows, got {}; no row for "
                                 "period_s = {:g}, direction_deg = {:g}",
                                 np, nd, np * nd, cells.size(), periods[missing / nd], directions[missing % nd]));
  }
  throw_if_invalid(validate(t), path);
  return t;
}

HarbourTable read_harbour_table(const std::string& path) {
  return parse_harbour_table(read_text_file(path, "a harbour amplification table (CSV)"), path);
}

}  // namespace workability::waves
