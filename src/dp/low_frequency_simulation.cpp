#include "dp/low_frequency_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

#include <boost/random/uniform_real_distribution.hpp>
#include <fmt/format.h>

#include "core/erk_integration.hpp"
#include "core/random_streams.hpp"

namespace workability::dp {

namespace {
constexpr double pi = std::numbers::pi;

/// The state of one DOF: x, v, the integral of the filtered position, the filtered position
/// (when filtered) and the thrust (when lagged).
struct Axis {
  LfAxis axis;
  LfGains g;
  bool filtered = false;
  bool lagged = false;
  double rate_limit = 0.0;
  std::vector<double> force;  ///< fluctuating force on the forcing grid
  double force_step = 0.25;
  int i_filter = -1, i_thrust = -1;
  int size = 3;
};

double force_at(const Axis& a, double t) {
  const double u = t / a.force_step;
  const auto i = std::min(static_cast<std::size_t>(u), a.force.size() - 2);
  const double f = u - static_cast<double>(i);
  return (1.0 - f) * a.force[i] + f * a.force[i + 1];
}

int rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
  const Axis& a = *static_cast<const Axis*>(user);
  const double* s = N_VGetArrayPointer(y);
  double* d = N_VGetArrayPointer(ydot);
  const double x = s[0], v = s[1];
  double xf = x, vf = v;
  if (a.filtered) {
    xf = s[a.i_filter];
    vf = (x - xf) / a.axis.control.position_filter_s;
    d[a.i_filter] = vf;
  }
  const double command = -(a.g.kp * xf + a.g.kd * vf + a.g.ki * s[2]);
  double thrust = command;
  if (a.lagged) {
    thrust = s[a.i_thrust];
    double rate = (command - thrust) / a.axis.control.thruster_lag_s;
    if (a.rate_limit > 0.0) rate = std::clamp(rate, -a.rate_limit, a.rate_limit);
    d[a.i_thrust] = rate;
  }
  d[0] = v;
  d[1] = (force_at(a, t) + thrust - a.axis.damping * v) / a.axis.inertia;
  d[2] = xf;
  return 0;
}

}  // namespace

double standard_deviation(const std::vector<double>& x) {
  if (x.size() < 2) return 0.0;
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  double ss = 0.0;
  for (double v : x) ss += (v - mean) * (v - mean);
  return std::sqrt(ss / static_cast<double>(x.size() - 1));
}

LfTimeSeries simulate_low_frequency(const std::array<LfAxis, 3>& axes, const LfSeaState& sea,
                                    const DriftCoefficients& drift, const LfExcursion& ex, const LfOptions& spectra,
                                    const LfSimulationOptions& o) {
  if (!(o.duration_s > 0.0) || !(o.output_step_s > 0.0) || !(o.forcing_step_s > 0.0) || o.startup_s < 0.0 ||
      o.gust_components < 1 || o.wave_components < 1)
    throw std::invalid_argument("low-frequency simulation: durations, steps and component counts must be > 0");
  if (std::abs(std::remainder(o.output_step_s, 2.0 * o.forcing_step_s)) > 1e-9 * o.output_step_s)
    throw std::invalid_argument("low-frequency simulation: the output step must be a whole number of integration steps "
                                "(twice the forcing step)");
  const double total = o.startup_s + o.duration_s;
  const auto n_force = static_cast<std::size_t>(std::ceil(total / o.forcing_step_s)) + 2;
  auto engine = make_engine(o.seed, o.record);
  boost::random::uniform_real_distribution<double> unit(0.0, 1.0);

  // Wave components (shared by the DOFs: the same sea drives them all).
  const auto nw = static_cast<std::size_t>(o.wave_components);
  const double dw = (spectra.omega_max_rad_s - spectra.omega_min_rad_s) / static_cast<double>(nw);
  std::vector<double> w(nw), a(nw), phase(nw);
  std::vector<std::array<double, 3>> d(nw);
  for (std::size_t i = 0; i < nw; ++i) {
    w[i] = spectra.omega_min_rad_s + (static_cast<double>(i) + unit(engine)) * dw;
    a[i] = std::sqrt(2.0 * waves::density(sea.spectrum, w[i]) * dw);
    phase[i] = 2.0 * pi * unit(engine);
    d[i] = drift(w[i]);
  }
  // Gust components: one realisation of the wind speed, the force per DOF proportional to it.
  const auto ng = static_cast<std::size_t>(o.gust_components);
  const double lo = std::log(ex.mu_rad_s.front()), hi = std::log(ex.mu_rad_s.back());
  std::vector<double> gw(ng), gdw(ng), gphase(ng);
  for (std::size_t j = 0; j < ng; ++j) {
    const double a0 = std::exp(lo + (hi - lo) * static_cast<double>(j) / static_cast<double>(ng));
    const double a1 = std::exp(lo + (hi - lo) * static_cast<double>(j + 1) / static_cast<double>(ng));
    gw[j] = a0 + unit(engine) * (a1 - a0);
    gdw[j] = a1 - a0;
    gphase[j] = 2.0 * pi * unit(engine);
  }

  // The forces of every DOF on the forcing grid, from one pass over time: each component a
  // phasor advanced by multiplication (cheaper than a cosine per component and step).
  std::array<double, 3> gust_gain{};
  for (std::size_t k = 0; k < lf_dofs; ++k)
    gust_gain[k] = spectra.wind_gusts && sea.wind_speed_m_s > 0.0 ? 2.0 * ex.mean_wind[k] / sea.wind_speed_m_s : 0.0;
  std::vector<double> gust_amplitude(ng);
  for (std::size_t j = 0; j < ng; ++j)
    gust_amplitude[j] = std::sqrt(2.0 * wind_gust_spectrum(sea.wind_speed_m_s, gw[j]) * gdw[j]);
  std::array<std::vector<double>, 3> weight;  // a_i |D_i|^(1/2)
  std::array<double, 3> sign{}, mean_drift{};
  for (std::size_t k = 0; k < lf_dofs; ++k) {
    weight[k].resize(nw);
    double signed_sum = 0.0;
    for (std::size_t i = 0; i < nw; ++i) {
      weight[k][i] = a[i] * std::sqrt(std::abs(d[i][k]));
      signed_sum += d[i][k] * a[i] * a[i];
      mean_drift[k] += weight[k][i] * weight[k][i];  // 2 <z^2> = sum a_i^2 |D_i|
    }
    sign[k] = signed_sum >= 0.0 ? 1.0 : -1.0;
  }
  std::array<std::vector<double>, 3> force;
  for (auto& f : force) f.assign(n_force, 0.0);
  {
    using C = std::complex<double>;
    std::vector<C> wave(nw), wave_step(nw), gust(ng), gust_step(ng);
    for (std::size_t i = 0; i < nw; ++i) {
      wave[i] = std::polar(1.0, phase[i]);
      wave_step[i] = std::polar(1.0, w[i] * o.forcing_step_s);
    }
    for (std::size_t j = 0; j < ng; ++j) {
      gust[j] = std::polar(1.0, gphase[j]);
      gust_step[j] = std::polar(1.0, gw[j] * o.forcing_step_s);
    }
    for (std::size_t n = 0; n < n_force; ++n) {
      if (n > 0 && n % 1024 == 0) {  // keep the phasors on the unit circle
        for (auto& p : wave) p /= std::abs(p);
        for (auto& p : gust) p /= std::abs(p);
      }
      double u = 0.0;
      if (spectra.wind_gusts)
        for (std::size_t j = 0; j < ng; ++j) u += gust_amplitude[j] * gust[j].real();
      // Newman's force 2 z^2 with z = Re Z, Z = sum a_i |D_i|^(1/2) e^{i(w_i t + e_i)}: its
      // slowly varying part is |Z|^2 (difference frequencies only; Re Z^2 holds the sum
      // frequencies, which the low-frequency dynamics do not follow), about its mean.
      std::array<C, 3> z{};
      if (spectra.slow_drift)
        for (std::size_t i = 0; i < nw; ++i)
          for (std::size_t k = 0; k < lf_dofs; ++k) z[k] += weight[k][i] * wave[i];
      for (std::size_t k = 0; k < lf_dofs; ++k) {
        double f = gust_gain[k] * u;
        if (spectra.slow_drift) f += sign[k] * (std::norm(z[k]) - mean_drift[k]);
        force[k][n] = f;
      }
      for (std::size_t i = 0; i < nw; ++i) wave[i] *= wave_step[i];
      for (std::size_t j = 0; j < ng; ++j) gust[j] *= gust_step[j];
    }
  }

  LfTimeSeries out;
  out.time_step_s = o.output_step_s;
  for (std::size_t k = 0; k < lf_dofs; ++k) {
    Axis ax;
    ax.axis = axes[k];
    ax.g = gains(axes[k]);
    ax.force_step = o.forcing_step_s;
    ax.rate_limit = o.thrust_rate_limit[k];
    ax.filtered = axes[k].control.position_filter_s > 0.0;
    ax.lagged = axes[k].control.thruster_lag_s > 0.0;
    if (ax.rate_limit > 0.0 && !ax.lagged)
      throw std::invalid_argument("low-frequency simulation: a thrust rate limit needs thruster_lag_s > 0");
    if (ax.filtered) ax.i_filter = ax.size++;
    if (ax.lagged) ax.i_thrust = ax.size++;
    ax.force = std::move(force[k]);

    ErkIntegration s("low-frequency simulation", ax.size);
    std::fill(s.state(), s.state() + ax.size, 0.0);
    // Explicit Runge-Kutta of order 4 with a fixed step of two forcing intervals, so that every
    // stage falls on the forcing grid: the system is not stiff (time scales from the thruster
    // lag, seconds, to the controller, minutes), and an adaptive step would only chase the
    // kinks of a tabulated force.
    s.start(rhs, &ax, 4, 2.0 * o.forcing_step_s, 100000000);
    const auto n_startup = static_cast<long>(std::llround(o.startup_s / o.output_step_s));
    const auto n_total = n_startup + static_cast<long>(std::llround(o.duration_s / o.output_step_s));
    auto& series = out.excursion[k];
    series.reserve(static_cast<std::size_t>(n_total - n_startup));
    for (long step = 1; step <= n_total; ++step) {
      (void)s.evolve(static_cast<double>(step) * o.output_step_s);
      if (step > n_startup) series.push_back(s.state()[0]);
    }
    const long steps = s.steps();
    out.steps += steps;
  }
  return out;
}

}  // namespace workability::dp
