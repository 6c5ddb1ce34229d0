// Interruption: SIGINT (Ctrl-C) and SIGTERM ask a run to stop. The handler only sets a flag;
// long loops call throw_if_interrupted() between units of work (parallel_for does so before
// every task), so the run unwinds normally, no output is committed, and main exits with status
// 130 (docs/architecture.md, "Errors"). A second signal ends the process at once.
#pragma once

#include <stdexcept>

namespace workability {

/// Thrown by throw_if_interrupted(); not an InputError: the input was fine.
class Interrupted : public std::runtime_error {
 public:
  Interrupted() : std::runtime_error("interrupted") {}
};

/// Installs the SIGINT and SIGTERM handlers (the executable calls this once at start).
void watch_for_interrupts();

/// True once a signal has asked the run to stop.
[[nodiscard]] bool interrupt_requested() noexcept;

/// Throws Interrupted when a signal has asked the run to stop.
void throw_if_interrupted();

/// Sets the flag as a signal would (tests).
void request_interrupt() noexcept;
/// Clears the flag (tests).
void clear_interrupt() noexcept;

}  // namespace workability
