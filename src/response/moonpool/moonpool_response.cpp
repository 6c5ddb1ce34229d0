#include "response/moonpool/moonpool_response.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <stdexcept>
#include <numbers>

#include <fmt/format.h>

#include "core/parallel.hpp"

namespace workability::response::moonpool {

namespace {
// Ship motion at frequency omega and heading index ib, linear in omega between RAO points.
hydro::ComplexVector6 ship_motion(const RaoSet& ship, double omega, std::size_t ib) {
  const auto& w = ship.omega_rad_s;
  const auto upper = std::lower_bound(w.begin(), w.end(), omega);
  if (upper == w.begin()) return ship.at(0, ib);
  if (upper == w.end()) return ship.at(w.size() - 1, ib);
  const auto i1 = static_cast<std::size_t>(upper - w.begin());
  const std::size_t i0 = i1 - 1;
  const double f = (omega - w[i0]) / (w[i1] - w[i0]);
  return (1.0 - f) * ship.at(i0, ib) + f * ship.at(i1, ib);
}
}  // namespace

MoonpoolResponse compute_moonpool_response(const Moonpool& moonpool, double lpp_m, const RaoSet& ship,
                                           const MoonpoolResponseOptions& options) {
  if (const auto problems = validate(moonpool); !problems.empty()) throw std::invalid_argument(problems.front());
  if (const auto problems = validate(options.time_domain); !problems.empty())
    throw std::invalid_argument(problems.front());
  if (options.amplitudes_m.empty() || !std::is_sorted(options.amplitudes_m.begin(), options.amplitudes_m.end()) ||
      !(options.amplitudes_m.front() > 0.0))
    throw std::invalid_argument("amplitudes_m must be ascending and > 0");
  if (ship.omega_rad_s.empty() || ship.heading_rad.empty() ||
      ship.rao.size() != ship.omega_rad_s.size() * ship.heading_rad.size())
    throw std::invalid_argument(fmt::format("RaoSet {}: expected nw * nb = {} RAOs, got {}", ship.source,
                                            ship.omega_rad_s.size() * ship.heading_rad.size(), ship.rao.size()));
  if (!(lpp_m > 0.0)) throw std::invalid_argument("compute_moonpool_response: lpp_m must be > 0");

  MoonpoolResponse out;
  out.amplitude_m = options.amplitudes_m;
  out.omega_rad_s = options.omega_rad_s.empty() ? ship.omega_rad_s : options.omega_rad_s;
  for (const double w : out.omega_rad_s)
    if (!(w >= ship.omega_rad_s.front() * (1.0 - 1e-9) && w <= ship.omega_rad_s.back() * (1.0 + 1e-9)))
      throw std::invalid_argument(fmt::format(
          "omega_rad_s = {} is outside the ship RAOs' range {}..{} rad/s (period {:.3f} s)", w,
          ship.omega_rad_s.front(), ship.omega_rad_s.back(), 2.0 * std::numbers::pi / w));
  std::vector<std::size_t> ship_heading;
  const auto& wanted = options.heading_rad.empty() ? ship.heading_rad : options.heading_rad;
  for (const double b : wanted) {
    std::size_t found = ship.heading_rad.size();
    for (std::size_t j = 0; j < ship.heading_rad.size(); ++j)
      if (std::abs(std::remainder(ship.heading_rad[j] - b, 2.0 * std::numbers::pi)) < 1e-6) found = j;
    if (found == ship.heading_rad.size())
      throw std::invalid_argument(fmt::format("heading_rad: {} deg is not a heading of the "
                                              "ship RAOs ({})",
                                              b * 180.0 / std::numbers::pi, ship.source));
    ship_heading.push_back(found);
    out.heading_rad.push_back(b);
  }

  WaterColumn column = make_water_column(moonpool, options.rho_kg_m3, options.g_m_s2);
  column.variable_mass = options.variable_mass;
  out.piston_natural_period_s = piston_natural_period_s(moonpool, options.rho_kg_m3, options.g_m_s2);
  out.position_m = moonpool_position_m(moonpool, lpp_m);
  const Eigen::Vector3d point(out.position_m.x(), out.position_m.y(), 0.0);

  const std::size_t na = out.amplitude_m.size();
  const std::size_t nw = out.omega_rad_s.size();
  const std::size_t nb = out.heading_rad.size();
  out.cells.resize(na * nw * nb);

  out.threads_used = thread_count(options.threads, out.cells.size());
  parallel_for(out.cells.size(), out.threads_used, [&](std::size_t cell) {
    thread_local TimeDomainWorkspace workspace;  // scratch memory, reused by each thread's cells
    const std::size_t ib = cell % nb;
    const std::size_t iw = (cell / nb) % nw;
    const std::size_t ia = cell / (nb * nw);
    RegularWave wave;
    wave.omega_rad_s = out.omega_rad_s[iw];
    wave.amplitude_m = out.amplitude_m[ia];
    wave.force_n_per_m = keel_pressure_force(moonpool, column, out.position_m, wave.omega_rad_s, out.heading_rad[ib]);
    wave.ship_vertical_m_per_m =
        vertical_motion_at(ship_motion(ship, wave.omega_rad_s, ship_heading[ib]), point, ship.reference_point_m);
    const auto r = simulate_regular_wave(column, wave, options.time_domain, workspace);
    MoonpoolCell& c = out.cells[cell];
    c.ship_vertical_m_per_m = wave.ship_vertical_m_per_m;
    c.termination = r.termination;
    c.periods_simulated = r.periods_simulated;
    if (r.termination == Termination::periodic) {
      c.relative_motion_m_per_m = r.first_harmonic_m / wave.amplitude_m;
      c.max_abs_h_m = r.max_abs_h_m;
    } else {
      const auto dfm = equivalent_linear_relative_motion(column, wave);
      c.relative_motion_m_per_m = dfm.relative_motion_m_per_m;
      c.max_abs_h_m = std::abs(dfm.relative_motion_m_per_m) * wave.amplitude_m;
      c.describing_function_fallback = true;
    }
  });
  return out;
}

Eigen::MatrixXd rao_squared_for_sea_state(const MoonpoolResponse& r, double hs_m, bool* clamped) {
  const std::size_t nw = r.omega_rad_s.size();
  const std::size_t nb = r.heading_rad.size();
  const double level = hs_m / 2.0;  // significant wave amplitude
  const auto& a = r.amplitude_m;
  std::size_t i0 = 0, i1 = 0;
  double f = 0.0;
  bool outside = false;
  if (level <= a.front()) {
    outside = level < a.front();
  } else if (level >= a.back()) {
    i0 = i1 = a.size() - 1;
    outside = level > a.back();
  } else {
    i1 = static_cast<std::size_t>(std::upper_bound(a.begin(), a.end(), level) - a.begin());
    i0 = i1 - 1;
    f = (level - a[i0]) / (a[i1] - a[i0]);
  }
  if (clamped != nullptr) *clamped = outside;
  Eigen::MatrixXd out(static_cast<Eigen::Index>(nw), static_cast<Eigen::Index>(nb));
  for (std::size_t iw = 0; iw < nw; ++iw)
    for (std::size_t ib = 0; ib < nb; ++ib) {
      const double h = (1.0 - f) * std::abs(r.at(i0, iw, ib).relative_motion_m_per_m) +
                       f * std::abs(r.at(i1, iw, ib).relative_motion_m_per_m);
      out(static_cast<Eigen::Index>(iw), static_cast<Eigen::Index>(ib)) = h * h;
    }
  return out;
}

RelativeMotionStatistics relative_motion_statistics(const MoonpoolResponse& r, std::size_t ib,
                                                    const waves::Spectrum& spectrum) {
  if (ib >= r.heading_rad.size())
    throw std::invalid_argument(fmt::format("relative_motion_statistics: heading index {} >= {}", ib, r.heading_rad.size()));
  RelativeMotionStatistics out;
  const Eigen::MatrixXd h2 = rao_squared_for_sea_state(r, spectrum.hs_m, &out.amplitude_clamped);
  const Eigen::VectorXd s = waves::density(spectrum, r.omega_rad_s);
  const Eigen::VectorXd sh = h2.col(static_cast<Eigen::Index>(ib)).cwiseProduct(s);
  out.moments = waves::moments(r.omega_rad_s, sh);
  out.sigma_m = out.moments.sigma();
  out.tz_s = out.moments.m2 > 0.0 ? out.moments.tz_s() : 0.0;
  out.amplitude_level_m = spectrum.hs_m / 2.0;
  return out;
}

RelativeMotionStatistics relative_motion_statistics_at(const MoonpoolResponse& r, double heading_rad,
                                                       const waves::Spectrum& spectrum) {
  for (std::size_t j = 0; j < r.heading_rad.size(); ++j)
    if (std::abs(std::remainder(r.heading_rad[j] - heading_rad, 2.0 * std::numbers::pi)) < 1e-6)
      return relative_motion_statistics(r, j, spectrum);
  throw std::invalid_argument(fmt::format("relative_motion_statistics_at: {} deg is not a heading of the moonpool "
                                          "response functions",
                                          heading_rad * 180.0 / std::numbers::pi));
}

}  // namespace workability::response::moonpool
