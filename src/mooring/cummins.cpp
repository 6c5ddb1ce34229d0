#include "mooring/cummins.hpp"

#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_serial.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdint>
#include <numbers>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "core/erk_integration.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"

namespace workability::mooring {

namespace {
using hydro::Matrix6;
using hydro::Vector6;

struct State {
  const CumminsModel* model = nullptr;
  Eigen::PartialPivLU<Matrix6> inertia;
  // The wave force tabulated every quarter step (each Runge-Kutta stage of the default order-4
  // table falls on that grid), linear between.
  double force_step = 0.0;
  std::vector<Vector6> force;
  // Velocity history at the steps, newest last, and the memory sums of the step in progress:
  // S0 = sum_{m>=1} w_m K_m v_{n-m}, S1 = sum_{m>=1} w_m K_m v_{n-m+1}; a stage at t_n + c h
  // uses (1 - c) S0 + c S1 + w_0 K_0 v_stage (velocity linear within each past step).
  std::vector<Vector6> history;
  Vector6 s0 = Vector6::Zero(), s1 = Vector6::Zero();
  double step_start = 0.0;
  // The kernel's entries that are not zero (a ship symmetric about its centre plane has no
  // coupling between (surge, heave, pitch) and (sway, roll, yaw): half the entries), each as
  // its samples times the trapezoidal weights, m = 1 .. M.
  std::vector<std::pair<int, int>> pairs;
  std::vector<std::vector<double>> weighted;
  // The catenaries' last solutions, the next Newton start (mutable: the right-hand side is
  // const to ARKODE, the guesses are only a speed-up).
  mutable std::vector<CatenaryTension> catenary_guesses;
};

/// An entry is zero when it is below 1e-8 of sqrt(|K_ii(0) K_jj(0)|) at every lag (rounding noise
/// in a database's couplings).
void sparse_kernel(State& s) {
  const auto& k = s.model->retardation.kernel;
  const double h = s.model->retardation.time_step_s;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      const double scale = 1e-8 * std::sqrt(std::abs(k[0](i, i) * k[0](j, j)));
      bool nonzero = false;
      for (const auto& km : k) nonzero = nonzero || std::abs(km(i, j)) > scale;
      if (!nonzero) continue;
      s.pairs.emplace_back(i, j);
      std::vector<double> w(k.size(), 0.0);
      for (std::size_t m = 1; m < k.size(); ++m) w[m] = (m + 1 == k.size() ? 0.5 * h : h) * k[m](i, j);
      s.weighted.push_back(std::move(w));
    }
}

/// A table of slow forces (drift, long waves) at `slow_step` covering `n_force` quarter-step
/// samples, and the bracketing slow samples with the weight of the later one at sample i: the
/// slow table is added to the quarter-step table linearly between its samples.
std::size_t slow_table_size(std::size_t n_force, double force_step, double slow_step) {
  return static_cast<std::size_t>(std::ceil(force_step * static_cast<double>(n_force) / slow_step)) + 2;
}
std::pair<std::size_t, double> slow_sample(std::size_t i, double force_step, double slow_step, std::size_t n_slow) {
  const double u = force_step * static_cast<double>(i) / slow_step;
  const auto j = std::min(static_cast<std::size_t>(u), n_slow - 2);
  return {j, u - static_cast<double>(j)};
}

Vector6 force_at(const State& s, double t) {
  if (s.force.empty()) return Vector6::Zero();
  const double u = t / s.force_step;
  const auto i = std::min(static_cast<std::size_t>(std::max(u, 0.0)), s.force.size() - 2);
  const double f = std::clamp(u - static_cast<double>(i), 0.0, 1.0);
  return (1.0 - f) * s.force[i] + f * s.force[i + 1];
}

void update_memory_sums(State& s) {
  const std::size_t n = s.history.size();  // history[n - 1] = v_n; before it the vessel was at rest
  s.s0.setZero();
  s.s1.setZero();
  for (std::size_t p = 0; p < s.pairs.size(); ++p) {
    const auto [i, j] = s.pairs[p];
    const std::vector<double>& w = s.weighted[p];
    const std::size_t m_end = std::min(w.size(), n + 1);
    double a = 0.0, b = 0.0;
    for (std::size_t m = 1; m < m_end; ++m) {
      if (m + 1 <= n) a += w[m] * s.history[n - 1 - m](j);
      b += w[m] * s.history[n - m](j);
    }
    s.s0(i) += a;
    s.s1(i) += b;
  }
}

int rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
  const State& s = *static_cast<const State*>(user);
  const double* q = N_VGetArrayPointer(y);
  double* d = N_VGetArrayPointer(ydot);
  const Eigen::Map<const Vector6> x(q), v(q + 6);
  const auto& r = s.model->retardation;
  const double c = std::clamp((t - s.step_start) / r.time_step_s, 0.0, 1.0);
  const Vector6 memory = (1.0 - c) * s.s0 + c * s.s1 + 0.5 * r.time_step_s * (r.kernel[0] * v);
  Vector6 f = force_at(s, t) - memory - s.model->damping * v - s.model->stiffness * x;
  if (!s.model->lines.empty() || !s.model->fenders.empty())
    f += mooring_forces(s.model->lines, s.model->fenders, x, v, &s.catenary_guesses).generalised;
  const Vector6 a = s.inertia.solve(f);
  for (int i = 0; i < 6; ++i) {
    d[i] = v(i);
    d[6 + i] = a(i);
  }
  return 0;
}

}  // namespace

CumminsModel cummins_model(const hydro::HydroDB& db, const RetardationOptions& options) {
  CumminsModel m;
  m.retardation = retardation_functions(db, options);
  m.inertia = db.mass + m.retardation.added_mass_infinite;
  m.stiffness = db.hydrostatic_stiffness + db.external_stiffness;
  m.damping = db.external_damping;
  return m;
}

WaveComponents wave_components(const hydro::HydroDB& db, std::size_t heading_index, const waves::Spectrum& spectrum,
                               double omega_min, double omega_max, std::size_t count, unsigned seed) {
  if (count == 0 || !(omega_max > omega_min) || heading_index >= db.heading_count())
    throw std::invalid_argument("wave components: need count > 0, omega_max > omega_min and a heading of the database");
  WaveComponents w;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> phase(0.0, 2.0 * std::numbers::pi);
  const double dw = (omega_max - omega_min) / static_cast<double>(count);
  const auto& om = db.omega_rad_s;
  for (std::size_t i = 0; i < count; ++i) {
    // Frequencies at the middle of equal bins, jittered within them so that the record does
    // not repeat within the simulation (a period of 2 pi / dw otherwise).
    const double omega = omega_min + dw * (static_cast<double>(i) + 0.5) + dw * (std::uniform_real_distribution<double>(-0.4, 0.4)(rng));
    w.omega_rad_s.push_back(omega);
    w.amplitude_m.push_back(std::sqrt(2.0 * waves::density(spectrum, omega) * dw));
    w.phase_rad.push_back(phase(rng));
    // The database's bracketing frequencies; outside its range the component has no force.
    const bool inside = omega >= om.front() && omega <= om.back();
    std::size_t k = 1;
    while (inside && k + 1 < om.size() && om[k] < omega) ++k;
    const double t = inside ? (omega - om[k - 1]) / (om[k] - om[k - 1]) : 0.0;
    hydro::ComplexVector6 f = hydro::ComplexVector6::Zero();
    if (inside) f = (1.0 - t) * db.excitation_at(k - 1, heading_index) + t * db.excitation_at(k, heading_index);
    w.force_per_amplitude.push_back(f);
    if (!db.mean_drift.empty()) {
      hydro::Vector6 d = hydro::Vector6::Zero();
      if (inside) {
        const std::size_t nb = db.heading_count();
        for (int dof : {0, 1, 5}) {
          const double a = db.mean_drift[(k - 1) * nb + heading_index](dof), b = db.mean_drift[k * nb + heading_index](dof);
          // A component the database leaves NaN (the panel method's yaw) contributes nothing.
          d(dof) = std::isnan(a) || std::isnan(b) ? 0.0 : (1.0 - t) * a + t * b;
        }
      }
      w.drift_per_amplitude_squared.push_back(d);
    }
  }
  return w;
}

namespace {
/// The database's excitation and drift at (omega, heading): linear in frequency between the
/// database's (none outside its range) and in heading between its headings, mirrored through
/// y = 0 where the database holds 0..pi only.
struct ComponentForce {
  hydro::ComplexVector6 excitation = hydro::ComplexVector6::Zero();
  hydro::Vector6 drift = hydro::Vector6::Zero();
};
ComponentForce force_at_direction(const hydro::HydroDB& db, double omega, double heading) {
  ComponentForce out;
  const auto& om = db.omega_rad_s;
  if (omega < om.front() || omega > om.back()) return out;
  std::size_t k = 1;
  while (k + 1 < om.size() && om[k] < omega) ++k;
  const double t = (omega - om[k - 1]) / (om[k] - om[k - 1]);
  // The direction as the database holds it: the same direction shifted by whole turns into its
  // range; beyond a database that stops at pi, the mirror through y = 0; across the seam of a
  // database around the whole circle (0 .. 345 deg, say), between its last and first heading.
  const auto& hb = db.heading_rad;
  const double turn = 2.0 * std::numbers::pi, tol = 5.0 * std::numbers::pi / 180.0;
  double b = heading;
  bool mirror = false, seam = false;
  auto inside = [&](double x) { return x >= hb.front() - 1e-9 && x <= hb.back() + 1e-9; };
  for (double shift : {0.0, -turn, turn, -2.0 * turn, 2.0 * turn})
    if (inside(heading + shift)) {
      b = heading + shift;
      break;
    }
  const double gap_seam = hb.front() + turn - hb.back();  // the span across the seam
  double max_gap = 0.0;
  for (std::size_t q = 1; q < hb.size(); ++q) max_gap = std::max(max_gap, hb[q] - hb[q - 1]);
  if (!inside(b)) {
    const double m = std::remainder(-heading, turn);  // the mirror image -beta, in (-pi, pi]
    if (hb.front() >= -1e-9 && hb.back() <= std::numbers::pi + 1e-9 && inside(m)) {
      b = m;
      mirror = true;
    } else if (hb.size() > 1 && gap_seam <= max_gap + 1e-9) {
      seam = true;  // around the whole circle: between the last heading and the first plus a turn
      b = std::fmod(heading - hb.back(), turn);
      if (b < 0.0) b += turn;
      b += hb.back();
    } else {
      // Within 5 deg of an end of the database's range: that end's values; beyond: refused.
      double nearest = 1e9;
      for (double shift : {0.0, -turn, turn})
        for (double end : {hb.front(), hb.back()})
          if (std::abs(heading + shift - end) < nearest) {
            nearest = std::abs(heading + shift - end);
            b = end;
          }
      if (nearest > tol)
        throw InputError("--heading-deg", "",
                         fmt::format("a short-crested sea reaches {:.0f} deg, beyond the database's headings ({:.0f} to {:.0f} deg)",
                                     heading * 180.0 / std::numbers::pi, hb.front() * 180.0 / std::numbers::pi,
                                     hb.back() * 180.0 / std::numbers::pi));
    }
  }
  std::size_t j0 = 0, j1 = 0;
  double u = 0.0;
  if (seam) {
    j0 = hb.size() - 1;
    j1 = 0;
    u = (b - hb.back()) / gap_seam;
  } else if (hb.size() > 1) {
    std::size_t j = 1;
    while (j + 1 < hb.size() && hb[j] < b) ++j;
    j0 = j - 1;
    j1 = j;
    u = std::clamp((b - hb[j - 1]) / (hb[j] - hb[j - 1]), 0.0, 1.0);
  }
  auto exc = [&](std::size_t iw, std::size_t ib) { return db.excitation_at(iw, ib); };
  out.excitation = (1.0 - t) * ((1.0 - u) * exc(k - 1, j0) + u * exc(k - 1, j1)) + t * ((1.0 - u) * exc(k, j0) + u * exc(k, j1));
  if (!db.mean_drift.empty()) {
    const std::size_t nb = hb.size();
    for (int dof : {0, 1, 5}) {
      const double v[4] = {db.mean_drift[(k - 1) * nb + j0](dof), db.mean_drift[(k - 1) * nb + j1](dof),
                           db.mean_drift[k * nb + j0](dof), db.mean_drift[k * nb + j1](dof)};
      const bool nan = std::isnan(v[0]) || std::isnan(v[1]) || std::isnan(v[2]) || std::isnan(v[3]);
      out.drift(dof) = nan ? 0.0 : (1.0 - t) * ((1.0 - u) * v[0] + u * v[1]) + t * ((1.0 - u) * v[2] + u * v[3]);
    }
  }
  if (mirror)
    for (int dof : {1, 3, 5}) {
      out.excitation(dof) = -out.excitation(dof);
      out.drift(dof) = -out.drift(dof);
    }
  return out;
}
}  // namespace

hydro::ComplexVector6 excitation_at_direction(const hydro::HydroDB& db, double omega_rad_s, double heading_rad) {
  return force_at_direction(db, omega_rad_s, heading_rad).excitation;
}

WaveComponents wave_components_spread(const hydro::HydroDB& db, double mean_heading, const waves::Spreading& spreading,
                                      const waves::Spectrum& spectrum, double omega_min, double omega_max, std::size_t count,
                                      unsigned seed) {
  if (spreading.kind == waves::SpreadingKind::long_crested) {
    std::size_t ib = 0;
    double gap = 1e9;
    for (std::size_t k = 0; k < db.heading_count(); ++k) {
      const double g = std::abs(std::remainder(db.heading_rad[k] - mean_heading, 2.0 * std::numbers::pi));
      if (g < gap) {
        gap = g;
        ib = k;
      }
    }
    return wave_components(db, ib, spectrum, omega_min, omega_max, count, seed);
  }
  // Frequencies, amplitudes and phases as a long-crested sea's (the same seed, the same
  // sequence), then each component's direction drawn from the spreading by its inverse
  // cumulative distribution on a 1-degree grid, from a stream of its own.
  WaveComponents w = wave_components(db, 0, spectrum, omega_min, omega_max, count, seed);
  std::vector<double> grid;
  for (int d = -180; d < 180; ++d) grid.push_back(mean_heading + d * std::numbers::pi / 180.0);
  const std::vector<double> weight = waves::direction_weights(spreading, mean_heading, grid);
  std::vector<double> cdf(weight.size());
  std::partial_sum(weight.begin(), weight.end(), cdf.begin());
  std::mt19937_64 rng(static_cast<std::uint64_t>(seed) * 0x9E3779B97F4A7C15ULL + 17U);
  std::uniform_real_distribution<double> uniform(0.0, cdf.back());
  for (std::size_t c = 0; c < w.omega_rad_s.size(); ++c) {
    const double x = uniform(rng);
    const auto it = std::lower_bound(cdf.begin(), cdf.end(), x);
    const double beta = grid[static_cast<std::size_t>(std::min<std::ptrdiff_t>(it - cdf.begin(), static_cast<std::ptrdiff_t>(grid.size()) - 1))];
    w.heading_rad.push_back(beta);
    const ComponentForce f = force_at_direction(db, w.omega_rad_s[c], beta);
    w.force_per_amplitude[c] = f.excitation;
    if (!w.drift_per_amplitude_squared.empty()) w.drift_per_amplitude_squared[c] = f.drift;
  }
  return w;
}

CumminsResult simulate_cummins(const CumminsModel& model, const WaveComponents& waves, const CumminsOptions& o) {
  const double h = model.retardation.time_step_s;
  if (!(o.duration_s > 0.0) || o.duration_s / h > max_cummins_steps)
    throw std::invalid_argument("Cummins simulation: the duration must be > 0 and at most 1e7 steps");
  const double out_step = o.output_step_s > 0.0 ? o.output_step_s : h;
  const auto out_every = static_cast<long>(std::llround(out_step / h));
  if (out_every < 1 || std::abs(static_cast<double>(out_every) * h - out_step) > 1e-9 * out_step)
    throw std::invalid_argument("Cummins simulation: the output step must be a multiple of the kernel's step");
  const auto n_steps = static_cast<long>(std::ceil(o.duration_s / h - 1e-9));

  State s;
  s.model = &model;
  s.inertia = Eigen::PartialPivLU<Matrix6>(model.inertia);
  if (!waves.omega_rad_s.empty() || !waves.long_waves.empty()) {
    // Tabulated by rotating each component's phasor by e^{i w dt}: no cosine per sample.
    s.force_step = 0.25 * h;
    const auto n_force = static_cast<std::size_t>(4 * n_steps + 2);
    s.force.assign(n_force, Vector6::Zero());
    for (std::size_t c = 0; c < waves.omega_rad_s.size(); ++c) {
      const std::complex<double> step = std::polar(1.0, waves.omega_rad_s[c] * s.force_step);
      std::complex<double> rot = std::polar(waves.amplitude_m[c], waves.phase_rad[c]);
      const hydro::ComplexVector6& f = waves.force_per_amplitude[c];
      for (std::size_t i = 0; i < n_force; ++i) {
        for (int d = 0; d < 6; ++d) s.force[i](d) += (f(d) * rot).real();
        rot *= step;
      }
    }
    // Second order (Newman 1974): the difference-frequency force of the components,
    // F(t) = |Z+|^2 - |Z-|^2 with Z+- = sum a_c sqrt(|D_c|) e^{i(w_c t + e_c)} over the components
    // whose drift coefficient D_c is positive (negative). Its mean is sum a_c^2 D_c, the mean
    // drift; where D keeps one sign this is Newman's approximation with the geometric mean
    // sqrt(D_i D_j) for the off-diagonal coefficients.
    // It varies at the difference frequencies, which a moored ship follows only well below the
    // wave frequencies: it is tabulated every 0.5 s (linear interpolation loses 0.3 % at a
    // one-minute period) and added to the quarter-step table.
    if (o.second_order && !waves.drift_per_amplitude_squared.empty()) {
      const double slow_step = 0.5;
      const std::size_t n_slow = slow_table_size(n_force, s.force_step, slow_step);
      for (int dof : {0, 1, 5}) {
        const std::size_t nc = waves.omega_rad_s.size();
        std::vector<std::complex<double>> rot(nc), step(nc);
        std::vector<bool> positive(nc);
        bool any = false;
        for (std::size_t c = 0; c < nc; ++c) {
          const double d = waves.drift_per_amplitude_squared[c](dof);
          any = any || d != 0.0;
          positive[c] = d >= 0.0;
          rot[c] = std::polar(waves.amplitude_m[c] * std::sqrt(std::abs(d)), waves.phase_rad[c]);
          step[c] = std::polar(1.0, waves.omega_rad_s[c] * slow_step);
        }
        if (!any) continue;
        std::vector<double> slow(n_slow);
        for (std::size_t i = 0; i < n_slow; ++i) {
          std::complex<double> zp = 0.0, zm = 0.0;
          for (std::size_t c = 0; c < nc; ++c) {
            (positive[c] ? zp : zm) += rot[c];
            rot[c] *= step[c];
          }
          slow[i] = std::norm(zp) - std::norm(zm);
        }
        for (std::size_t i = 0; i < n_force; ++i) {
          const auto [j, f] = slow_sample(i, s.force_step, slow_step, n_slow);
          s.force[i](dof) += (1.0 - f) * slow[j] + f * slow[j + 1];
        }
      }
    }
    // Long waves (periods from 20 s) tabulated every second: linear interpolation loses 1.2 %
    // of a 20 s wave's amplitude and 0.1 % at one minute.
    if (!waves.long_waves.empty()) {
      const double slow_step = 1.0;
      const std::size_t n_slow = slow_table_size(n_force, s.force_step, slow_step);
      // Thousands of bound-wave pairs: the phasors and forces as plain arrays, one sweep per
      // sample, so that the sums vectorise.
      const std::size_t nc = waves.long_waves.size();
      std::vector<double> rr(nc, 1.0), ri(nc, 0.0), sr(nc), si(nc);
      std::array<std::vector<double>, 6> fr, fi;
      for (int d = 0; d < 6; ++d) {
        fr[d].resize(nc);
        fi[d].resize(nc);
      }
      for (std::size_t c = 0; c < nc; ++c) {
        sr[c] = std::cos(waves.long_waves[c].omega_rad_s * slow_step);
        si[c] = std::sin(waves.long_waves[c].omega_rad_s * slow_step);
        for (int d = 0; d < 6; ++d) {
          fr[d][c] = waves.long_waves[c].force(d).real();
          fi[d][c] = waves.long_waves[c].force(d).imag();
        }
      }
      std::vector<Vector6> slow(n_slow, Vector6::Zero());
      for (std::size_t i = 0; i < n_slow; ++i) {
        for (int d = 0; d < 6; ++d) {
          const double* a = fr[d].data();
          const double* b = fi[d].data();
          // Four partial sums: independent chains the compiler may keep in vector registers.
          double sum[4] = {0.0, 0.0, 0.0, 0.0};
          std::size_t c = 0;
          for (; c + 4 <= nc; c += 4)
            for (int u = 0; u < 4; ++u) sum[u] += a[c + u] * rr[c + u] - b[c + u] * ri[c + u];
          for (; c < nc; ++c) sum[0] += a[c] * rr[c] - b[c] * ri[c];
          slow[i](d) = (sum[0] + sum[1]) + (sum[2] + sum[3]);
        }
        for (std::size_t c = 0; c < nc; ++c) {
          const double re = rr[c] * sr[c] - ri[c] * si[c];
          ri[c] = rr[c] * si[c] + ri[c] * sr[c];
          rr[c] = re;
        }
      }
      for (std::size_t i = 0; i < n_force; ++i) {
        const auto [j, f] = slow_sample(i, s.force_step, slow_step, n_slow);
        s.force[i] += (1.0 - f) * slow[j] + f * slow[j + 1];
      }
    }
    if (o.ramp_s > 0.0)
      for (std::size_t i = 0; i < n_force; ++i) {
        const double t = s.force_step * static_cast<double>(i);
        if (t < o.ramp_s) s.force[i] *= 0.5 * (1.0 - std::cos(std::numbers::pi * t / o.ramp_s));
      }
  }
  sparse_kernel(s);
  s.history.push_back(Vector6::Zero());
  update_memory_sums(s);

  ErkIntegration su("Cummins simulation", 12);
  double* y0 = su.state();
  for (int i = 0; i < 6; ++i) {
    y0[i] = o.initial_displacement(i);
    y0[6 + i] = 0.0;
  }
  su.start(rhs, &s, 4, h, static_cast<long>(max_cummins_steps) + 10);

  CumminsResult out;
  out.time_s.push_back(0.0);
  out.displacement.emplace_back(Eigen::Map<const Vector6>(y0));
  out.velocity.emplace_back(Eigen::Map<const Vector6>(y0 + 6));
  auto record_mooring = [&]() {
    if (model.lines.empty() && model.fenders.empty()) return;
    const PointForces pf = mooring_forces(model.lines, model.fenders, out.displacement.back(), out.velocity.back());
    out.line_tension_n.push_back(pf.line_tension_n);
    out.fender_force_n.push_back(pf.fender_force_n);
  };
  record_mooring();
  for (long n = 1; n <= n_steps; ++n) {
    if (n % 1024 == 0) throw_if_interrupted();  // a long run stops on SIGINT (core/interrupt.hpp)
    s.step_start = h * static_cast<double>(n - 1);
    const double t = su.evolve(h * static_cast<double>(n));
    const double* y = su.state();
    s.history.emplace_back(Eigen::Map<const Vector6>(y + 6));
    // Only the kernel's length of history is needed.
    if (s.history.size() > 2 * model.retardation.kernel.size() + 2)
      s.history.erase(s.history.begin(), s.history.begin() + static_cast<std::ptrdiff_t>(model.retardation.kernel.size()));
    update_memory_sums(s);
    if (n % out_every == 0) {
      out.time_s.push_back(t);
      out.displacement.emplace_back(Eigen::Map<const Vector6>(y));
      out.velocity.emplace_back(Eigen::Map<const Vector6>(y + 6));
      record_mooring();
    }
  }
  out.steps = su.steps();
  return out;
}

}  // namespace workability::mooring
