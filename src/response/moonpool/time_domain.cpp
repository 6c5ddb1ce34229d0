#include "response/moonpool/time_domain.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <numbers>
#include <stdexcept>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <fmt/format.h>

namespace workability::response::moonpool {

namespace {
constexpr sunindextype state_size = 5;  // h, h', W_in, W_damp, W_mass
// The column counts as emptied when its length T + h falls below this fraction of T.
constexpr double emptied_fraction = 0.05;

// Numerical outcomes are reported as a Termination with a message; SUNDIALS' own printing to
// stderr is switched off.
void silent_error_handler(int, const char*, const char*, char*, void*) {}

struct RhsData {
  WaterColumn column;
  RegularWave wave;
  bool emptied = false;
};

int column_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data) {
  auto& d = *static_cast<RhsData*>(user_data);
  const double* s = N_VGetArrayPointer(y);
  double* ds = N_VGetArrayPointer(ydot);
  const double h = s[0];
  const double v = s[1];
  const WaterColumn& c = d.column;
  if (c.draught_m + h <= emptied_fraction * c.draught_m) {
    // The surface has (nearly) dropped to the keel opening: air would enter and the model no
    // longer applies. Stopping a little before h = -T also keeps the fixed-point iteration
    // away from the vanishing column mass (m -> a_h) where steps would shrink without end.
    d.emptied = true;
    return -1;
  }
  const double w = d.wave.omega_rad_s;
  const std::complex<double> rotor = std::polar(d.wave.amplitude_m, w * t);
  const double z = (d.wave.ship_vertical_m_per_m * rotor).real();
  const double zdd = -w * w * z;
  const double force = (d.wave.force_n_per_m * rotor).real();
  const double m = c.mass_kg(h);
  const double k = c.stiffness_n_m();
  const double generalised = force - m * zdd - k * z;
  const double damping = c.linear_damping * v + c.quadratic_damping * v * std::abs(v);
  ds[0] = v;
  ds[1] = (generalised - damping - k * h) / m;
  ds[2] = generalised * v;
  ds[3] = damping * v;
  const double dm_dh = c.variable_mass ? c.rho_kg_m3 * c.area_m2 : 0.0;
  ds[4] = 0.5 * dm_dh * v * v * v;
  return 0;
}

void check(int flag, const char* what) {
  if (flag < 0) throw std::runtime_error(fmt::format("SUNDIALS {} failed with flag {}", what, flag));
}
}  // namespace

struct TimeDomainWorkspace::Impl {
  SUNContext context = nullptr;
  N_Vector y = nullptr;
  N_Vector abstol = nullptr;
  SUNNonlinearSolver nonlinear = nullptr;
  void* cvode = nullptr;
  RhsData data;

  Impl() {
    check(SUNContext_Create(nullptr, &context), "SUNContext_Create");
    y = N_VNew_Serial(state_size, context);
    abstol = N_VNew_Serial(state_size, context);
    if (y == nullptr || abstol == nullptr) throw std::runtime_error("SUNDIALS N_VNew_Serial failed");
    N_VConst(0.0, y);
    cvode = CVodeCreate(CV_ADAMS, context);
    if (cvode == nullptr) throw std::runtime_error("SUNDIALS CVodeCreate failed");
    check(CVodeInit(cvode, column_rhs, 0.0, y), "CVodeInit");
    // Adams-Moulton with fixed-point iteration: the column is a lightly damped oscillator,
    // not stiff, so no Jacobian or linear solver is needed.
    nonlinear = SUNNonlinSol_FixedPoint(y, 0, context);
    check(CVodeSetNonlinearSolver(cvode, nonlinear), "CVodeSetNonlinearSolver");
    check(CVodeSetUserData(cvode, &data), "CVodeSetUserData");
    // Between two output times (1/samples_per_period of a period) a regular run takes a few
    // steps; thousands mean the solution is leaving the model's range.
    check(CVodeSetMaxNumSteps(cvode, 5000), "CVodeSetMaxNumSteps");
    check(CVodeSetMaxHnilWarns(cvode, -1), "CVodeSetMaxHnilWarns");
    check(CVodeSetErrHandlerFn(cvode, silent_error_handler, nullptr), "CVodeSetErrHandlerFn");
  }
  ~Impl() {
    if (cvode != nullptr) CVodeFree(&cvode);
    if (nonlinear != nullptr) SUNNonlinSolFree(nonlinear);
    if (abstol != nullptr) N_VDestroy(abstol);
    if (y != nullptr) N_VDestroy(y);
    if (context != nullptr) SUNContext_Free(&context);
  }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
};

TimeDomainWorkspace::TimeDomainWorkspace() : impl_(std::make_unique<Impl>()) {}
TimeDomainWorkspace::~TimeDomainWorkspace() = default;

std::vector<std::string> validate(const TimeDomainOptions& o) {
  std::vector<std::string> out;
  auto rule = [&out](const char* field, double value, const std::string& text) {
    out.push_back(fmt::format("{} = {} violates {}", field, value, text));
  };
  if (!(o.relative_tolerance > 0.0 && o.relative_tolerance < 1e-2))
    rule("relative_tolerance", o.relative_tolerance, "0 < relative_tolerance < 1e-2");
  if (!(o.absolute_tolerance_per_m > 0.0)) rule("absolute_tolerance_per_m", o.absolute_tolerance_per_m, "> 0");
  if (o.samples_per_period < 8) rule("samples_per_period", o.samples_per_period, "samples_per_period >= 8");
  if (o.average_periods < 1) rule("average_periods", o.average_periods, "average_periods >= 1");
  if (o.min_periods < 1) rule("min_periods", o.min_periods, "min_periods >= 1");
  if (o.max_periods < std::max(o.min_periods, o.average_periods) + 1)
    rule("max_periods", o.max_periods,
         fmt::format("max_periods > max(min_periods, average_periods) (= {})", std::max(o.min_periods, o.average_periods)));
  if (o.shooting_iterations < 0) rule("shooting_iterations", o.shooting_iterations, "shooting_iterations >= 0");
  if (!(o.periodic_tolerance > 0.0)) rule("periodic_tolerance", o.periodic_tolerance, "periodic_tolerance > 0");
  return out;
}

const char* to_string(Termination t) {
  switch (t) {
    case Termination::periodic: return "periodic";
    case Termination::not_periodic: return "not_periodic";
    case Termination::column_emptied: return "column_emptied";
    case Termination::solver_failure: return "solver_failure";
  }
  return "solver_failure";
}

RegularWaveResult simulate_regular_wave(const WaterColumn& column, const RegularWave& wave,
                                        const TimeDomainOptions& options, TimeDomainWorkspace& workspace) {
  if (const auto problems = validate(options); !problems.empty()) throw std::invalid_argument(problems.front());
  if (!(wave.omega_rad_s > 0.0) || !(wave.amplitude_m > 0.0))
    throw std::invalid_argument("simulate_regular_wave: omega_rad_s and amplitude_m must be > 0");
  auto& ws = workspace.impl();
  ws.data.column = column;
  ws.data.wave = wave;
  ws.data.emptied = false;

  const double w = wave.omega_rad_s;
  const double period = 2.0 * std::numbers::pi / w;
  // Start on the describing-function solution: only the nonlinear correction is transient.
  std::complex<double> h0 =
      wave.amplitude_m * equivalent_linear_relative_motion(column, wave).relative_motion_m_per_m;
  const double expected_m = std::abs(h0);  // scale for the tolerances, also when starting from rest
  if (options.start_from_rest) h0 = 0.0;
  // A start beyond the keel opening would stop at once; start lower and let the wave decide.
  if (std::abs(h0) > 0.8 * column.draught_m) h0 *= 0.8 * column.draught_m / std::abs(h0);
  std::array<double, 2> start{h0.real(), (std::complex<double>(0.0, w) * h0).real()};

  // Tolerances: h and h' / w scale with the wave amplitude; the work integrals with c a^2.
  const double scale_m = wave.amplitude_m * std::max(1.0, expected_m / wave.amplitude_m);
  double* atol = N_VGetArrayPointer(ws.abstol);
  atol[0] = options.absolute_tolerance_per_m * scale_m;
  atol[1] = options.absolute_tolerance_per_m * scale_m * w;
  atol[2] = atol[3] = atol[4] = options.absolute_tolerance_per_m * column.stiffness_n_m() * scale_m * scale_m;

  // Integrates one wave period from `from` at t = 0 (the wave is periodic, so any period is
  // the first one); false when the integration failed.
  auto one_period = [&](const std::array<double, 2>& from, std::array<double, 2>& to) {
    double* yy = N_VGetArrayPointer(ws.y);
    yy[0] = from[0];
    yy[1] = from[1];
    yy[2] = yy[3] = yy[4] = 0.0;
    ws.data.emptied = false;
    if (CVodeReInit(ws.cvode, 0.0, ws.y) < 0) return false;
    if (CVodeSVtolerances(ws.cvode, options.relative_tolerance, ws.abstol) < 0) return false;
    double tt = 0.0;
    if (CVode(ws.cvode, period, ws.y, &tt, CV_NORMAL) < 0) return false;
    yy = N_VGetArrayPointer(ws.y);
    to = {yy[0], yy[1]};
    return true;
  };
  // Shooting (optional): Newton on y(T) - y(0) = 0 for (h, h'), Jacobian by finite
  // differences. It only moves the start closer to the periodic orbit; the periodicity test
  // below is applied to the simulation that follows, unchanged.
  long shooting_steps = 0;
  for (int it = 0; it < options.shooting_iterations; ++it) {
    std::array<double, 2> end{}, end_h{}, end_v{};
    if (!one_period(start, end)) break;
    long s0 = 0;
    CVodeGetNumSteps(ws.cvode, &s0);
    shooting_steps += s0;
    const double r0 = end[0] - start[0];
    const double r1 = end[1] - start[1];
    if (std::abs(r0) + std::abs(r1) / w <= 0.3 * options.periodic_tolerance * std::max(expected_m, 1e-12 * wave.amplitude_m))
      break;
    const double dh = 1e-3 * scale_m;
    const double dv = dh * w;
    if (!one_period({start[0] + dh, start[1]}, end_h) || !one_period({start[0], start[1] + dv}, end_v)) break;
    shooting_steps += 2 * s0;  // about the same as the unperturbed period
    // J = dPhi/dy0 - I.
    const double j00 = (end_h[0] - end[0]) / dh - 1.0;
    const double j10 = (end_h[1] - end[1]) / dh;
    const double j01 = (end_v[0] - end[0]) / dv;
    const double j11 = (end_v[1] - end[1]) / dv - 1.0;
    const double det = j00 * j11 - j01 * j10;
    if (!(std::abs(det) > 0.0)) break;
    std::array<double, 2> next{start[0] - (j11 * r0 - j01 * r1) / det, start[1] - (-j10 * r0 + j00 * r1) / det};
    if (std::hypot(next[0], next[1] / w) > column.draught_m) break;  // left the model's range
    start = next;
  }

  double* y = N_VGetArrayPointer(ws.y);
  y[0] = start[0];
  y[1] = start[1];
  y[2] = y[3] = y[4] = 0.0;
  ws.data.emptied = false;
  check(CVodeReInit(ws.cvode, 0.0, ws.y), "CVodeReInit");
  check(CVodeSVtolerances(ws.cvode, options.relative_tolerance, ws.abstol), "CVodeSVtolerances");

  RegularWaveResult result;
  const int n = options.samples_per_period;
  std::vector<double> previous_state(y, y + state_size);
  std::complex<double> previous_harmonic{0.0, 0.0};
  std::deque<std::complex<double>> harmonics;
  std::deque<double> maxima;
  std::deque<std::vector<double>> sample_periods;
  const double floor_m = 1e-12 * wave.amplitude_m;
  double t = 0.0;
  for (int k = 1; k <= options.max_periods; ++k) {
    std::complex<double> harmonic{0.0, 0.0};
    double max_abs = 0.0;
    std::vector<double> samples;
    if (options.keep_samples) samples.reserve(static_cast<std::size_t>(n));
    for (int j = 1; j <= n; ++j) {
      const double tout = (k - 1) * period + j * period / n;
      const int flag = CVode(ws.cvode, tout, ws.y, &t, CV_NORMAL);
      if (flag < 0) {
        result.termination = ws.data.emptied ? Termination::column_emptied : Termination::solver_failure;
        result.message = ws.data.emptied
                             ? fmt::format("the water surface reached the keel opening (h <= -{} m) in period {}",
                                           (1.0 - emptied_fraction) * column.draught_m, k)
                             : fmt::format("CVODE failed with flag {} at t = {} s", flag, t);
        result.periods_simulated = k;
        return result;
      }
      y = N_VGetArrayPointer(ws.y);
      // Fourier sum of the first harmonic over one period (equally spaced samples).
      harmonic += y[0] * std::polar(1.0, -w * tout);
      max_abs = std::max(max_abs, std::abs(y[0]));
      if (options.keep_samples) samples.push_back(y[0]);
    }
    harmonic *= 2.0 / n;
    const double norm = std::max(std::abs(harmonic), floor_m);
    const double e_harmonic = std::abs(harmonic - previous_harmonic) / norm;
    const double e_state = (std::abs(y[0] - previous_state[0]) + std::abs(y[1] - previous_state[1]) / w) / norm;
    result.periodicity_error = std::max(e_harmonic, e_state);
    result.work_input_j = y[2] - previous_state[2];
    result.work_damping_j = y[3] - previous_state[3];
    result.work_mass_change_j = y[4] - previous_state[4];
    previous_state.assign(y, y + state_size);
    previous_harmonic = harmonic;
    harmonics.push_back(harmonic);
    maxima.push_back(max_abs);
    if (options.keep_samples) sample_periods.push_back(std::move(samples));
    if (static_cast<int>(harmonics.size()) > options.average_periods) {
      harmonics.pop_front();
      maxima.pop_front();
      if (options.keep_samples) sample_periods.pop_front();
    }
    result.periods_simulated = k;
    const bool enough = k >= std::max(options.min_periods, options.average_periods + 1);
    if ((enough && result.periodicity_error <= options.periodic_tolerance) || k == options.max_periods) {
      result.termination = result.periodicity_error <= options.periodic_tolerance ? Termination::periodic
                                                                                   : Termination::not_periodic;
      break;
    }
  }
  std::complex<double> mean{0.0, 0.0};
  for (const auto& hk : harmonics) mean += hk;
  mean /= static_cast<double>(harmonics.size());
  result.first_harmonic_m = mean;
  result.relative_motion_rao = std::abs(mean) / wave.amplitude_m;
  result.phase_rad = std::arg(mean);
  result.max_abs_h_m = *std::max_element(maxima.begin(), maxima.end());
  long steps = 0;
  CVodeGetNumSteps(ws.cvode, &steps);
  result.steps = steps + shooting_steps;
  result.message = result.termination == Termination::periodic
                       ? fmt::format("periodic after {} periods (change {:.2e} <= {:.2e})", result.periods_simulated,
                                     result.periodicity_error, options.periodic_tolerance)
                       : fmt::format("not periodic after {} periods (change {:.2e} > {:.2e})",
                                     result.periods_simulated, result.periodicity_error, options.periodic_tolerance);
  if (options.keep_samples) {
    const int first_period = result.periods_simulated - static_cast<int>(sample_periods.size());
    for (std::size_t p = 0; p < sample_periods.size(); ++p)
      for (int j = 1; j <= n; ++j) {
        result.time_s.push_back((first_period + static_cast<int>(p)) * period + j * period / n);
        result.h_m.push_back(sample_periods[p][static_cast<std::size_t>(j - 1)]);
      }
  }
  return result;
}

RegularWaveResult simulate_regular_wave(const WaterColumn& column, const RegularWave& wave,
                                        const TimeDomainOptions& options) {
  TimeDomainWorkspace workspace;
  return simulate_regular_wave(column, wave, options, workspace);
}

namespace {
int upward_crossing(sunrealtype, N_Vector y, sunrealtype* g, void*) {
  g[0] = N_VGetArrayPointer(y)[0];
  return 0;
}
}  // namespace

FreeDecayResult simulate_free_decay(const WaterColumn& column, double h0_m, double duration_s,
                                    const TimeDomainOptions& options) {
  if (const auto problems = validate(options); !problems.empty()) throw std::invalid_argument(problems.front());
  if (!(duration_s > 0.0)) throw std::invalid_argument("simulate_free_decay: duration_s must be > 0");
  TimeDomainWorkspace workspace;
  auto& ws = workspace.impl();
  ws.data.column = column;
  ws.data.wave = RegularWave{1.0, 1.0, {0.0, 0.0}, {0.0, 0.0}};  // no forcing
  double* y = N_VGetArrayPointer(ws.y);
  y[0] = h0_m;
  y[1] = y[2] = y[3] = y[4] = 0.0;
  double* atol = N_VGetArrayPointer(ws.abstol);
  const double scale = std::max(std::abs(h0_m), 1e-6);
  atol[0] = atol[1] = options.absolute_tolerance_per_m * scale;
  atol[2] = atol[3] = atol[4] = options.absolute_tolerance_per_m * column.stiffness_n_m() * scale * scale;
  check(CVodeReInit(ws.cvode, 0.0, ws.y), "CVodeReInit");
  check(CVodeSVtolerances(ws.cvode, options.relative_tolerance, ws.abstol), "CVodeSVtolerances");
  check(CVodeRootInit(ws.cvode, 1, upward_crossing), "CVodeRootInit");
  int direction = 1;  // only upward crossings
  check(CVodeSetRootDirection(ws.cvode, &direction), "CVodeSetRootDirection");
  FreeDecayResult out;
  double t = 0.0;
  while (t < duration_s) {
    const int flag = CVode(ws.cvode, duration_s, ws.y, &t, CV_NORMAL);
    check(flag, "CVode");
    if (flag == CV_ROOT_RETURN) out.upward_zero_crossings_s.push_back(t);
  }
  if (out.upward_zero_crossings_s.size() >= 2)
    out.mean_period_s = (out.upward_zero_crossings_s.back() - out.upward_zero_crossings_s.front()) /
                        static_cast<double>(out.upward_zero_crossings_s.size() - 1);
  return out;
}

}  // namespace workability::response::moonpool
