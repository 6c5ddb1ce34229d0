// One fixed-step explicit Runge-Kutta integration with SUNDIALS ARKODE's ERKStep (SUNDIALS 6,
// SUNContext API), shared by the time-domain simulations that integrate a non-stiff system on
// a fixed grid (dp/low_frequency_simulation.cpp, mooring/cummins.cpp). It owns the context, the
// state vector and the integrator memory and frees them whatever happens; every ARKODE call is
// checked, and a failure names the simulation, the call and the flag.
// Header-only: only stages that link SUNDIALS' arkode and nvecserial include it.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

#include <arkode/arkode_erkstep.h>
#include <fmt/format.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

namespace workability {

class ErkIntegration {
 public:
  /// `who` names the simulation in messages ("Cummins simulation").
  ErkIntegration(std::string who, sunindextype size) : who_(std::move(who)) {
    if (SUNContext_Create(nullptr, &ctx_) != 0) throw std::runtime_error(who_ + ": SUNContext_Create failed");
    y_ = N_VNew_Serial(size, ctx_);
    if (!y_) {
      SUNContext_Free(&ctx_);
      throw std::runtime_error(who_ + ": N_VNew_Serial failed");
    }
  }
  ~ErkIntegration() {
    if (mem_) ERKStepFree(&mem_);
    if (y_) N_VDestroy(y_);
    if (ctx_) SUNContext_Free(&ctx_);
  }
  ErkIntegration(const ErkIntegration&) = delete;
  ErkIntegration& operator=(const ErkIntegration&) = delete;

  /// The state, to set the initial condition before start() and to read after each evolve().
  [[nodiscard]] double* state() { return N_VGetArrayPointer(y_); }

  /// Creates the integrator at t = 0 for y' = rhs(t, y, user): order `order`, fixed step `step`
  /// [s], at most `max_steps` steps in all.
  void start(ARKRhsFn rhs, void* user, int order, double step, long max_steps) {
    mem_ = ERKStepCreate(rhs, 0.0, y_, ctx_);
    if (!mem_) throw std::runtime_error(who_ + ": ERKStepCreate failed");
    check(ERKStepSetUserData(mem_, user), "ERKStepSetUserData");
    check(ERKStepSetOrder(mem_, order), "ERKStepSetOrder");
    check(ERKStepSetFixedStep(mem_, step), "ERKStepSetFixedStep");
    check(ERKStepSetMaxNumSteps(mem_, max_steps), "ERKStepSetMaxNumSteps");
  }

  /// Integrates to `t_out` [s]; the time reached (t_out, up to round-off).
  double evolve(double t_out) {
    sunrealtype t = 0.0;
    check(ERKStepEvolve(mem_, t_out, y_, &t, ARK_NORMAL), "ERKStepEvolve");
    return t;
  }

  /// Steps taken so far.
  [[nodiscard]] long steps() const {
    long n = 0;
    ERKStepGetNumSteps(mem_, &n);
    return n;
  }

 private:
  void check(int flag, const char* what) const {
    if (flag < 0) throw std::runtime_error(fmt::format("{}: {} failed with ARKODE flag {}", who_, what, flag));
  }
  std::string who_;
  SUNContext ctx_ = nullptr;
  N_Vector y_ = nullptr;
  void* mem_ = nullptr;
};

}  // namespace workability
