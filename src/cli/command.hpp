// The command line: one file per command in src/cli/, each registering itself here.
// This folder is the only place that reads options; it wires the stages together.
#pragma once

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/progress.hpp"

namespace workability::cli {

/// Options shared by every command.
struct GlobalOptions {
  bool quiet = false;  ///< --quiet: no progress on stderr
  [[nodiscard]] Progress progress() const { return Progress{quiet}; }
};

/// A command's set-up: declares its options on `sub` and returns the function that runs it
/// (called only when that sub-command was chosen, after parsing). The runner throws
/// InputError on bad input; main turns it into one line and exit status 2.
using CommandSetup = std::function<std::function<void()>(CLI::App& sub, const GlobalOptions& globals)>;

struct CommandEntry {
  std::string name;
  std::string description;
  CommandSetup setup;
};

/// A number option's bounds, checked with its own message ("expected a number >= 0, got -5"):
/// CLI11's own range checks print the largest double in full.
inline CLI::Validator number_at_least(double lowest) {
  return CLI::Validator(
      [lowest](std::string& text) -> std::string {
        double v = 0.0;
        if (!CLI::detail::lexical_cast(text, v) || !std::isfinite(v) || v < lowest)
          return "expected a finite number >= " + CLI::detail::to_string(lowest) + ", got " + text;
        return std::string();
      },
      ">= " + CLI::detail::to_string(lowest));
}

/// Every FLOAT option of every command refuses nan and inf (main adds it to all of them).
inline CLI::Validator finite_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0.0;
        if (CLI::detail::lexical_cast(text, v) && !std::isfinite(v)) return "expected a finite number, got " + text;
        return std::string();
      },
      "");
}

/// The largest --threads: more than any machine this runs on, few enough to refuse a typo.
inline constexpr int max_threads = 1024;
/// Declares --threads (0: all cores) with its bounds, the same in every command.
inline CLI::Option* add_threads_option(CLI::App& sub, int& threads, const std::string& description) {
  return sub.add_option("--threads", threads, description + " (0: all cores, at most 1024)")
      ->check(CLI::Range(0, max_threads));
}

/// Thrown by a command that completed and wrote its outputs although part of its work failed
/// (a sweep's failed sites): one line on stderr and exit status 4.
struct PartialFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Registers a command; returns true so that a file can register at static initialisation:
///   const bool registered = register_command("jobs", "...", [](CLI::App& sub, ...) {...});
bool register_command(std::string name, std::string description, CommandSetup setup);
[[nodiscard]] std::vector<CommandEntry>& registered_commands();

}  // namespace workability::cli
