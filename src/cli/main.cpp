// workability: the executable. Thin: it parses the command line, runs one command, and turns
// bad input into one line on stderr with exit status 2 (docs/architecture.md, "Errors").
#include <algorithm>
#include <cstdio>
#include <exception>
#include <map>
#include <memory>

#include "cli/command.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"

namespace workability::cli {

std::vector<CommandEntry>& registered_commands() {
  static std::vector<CommandEntry> commands;
  return commands;
}

bool register_command(std::string name, std::string description, CommandSetup setup) {
  registered_commands().push_back(CommandEntry{std::move(name), std::move(description), std::move(setup)});
  return true;
}

}  // namespace workability::cli

int main(int argc, char** argv) {
  using namespace workability;
  CLI::App app{"Workability: workability and downtime planning for offshore vessels (Dallinga & Aalbers, MARIN 1986)",
               "workability"};
  app.set_version_flag("--version", std::string("workability ") + WORKABILITY_VERSION);
  auto globals = std::make_shared<cli::GlobalOptions>();
  app.add_flag("-q,--quiet", globals->quiet, "No progress messages on stderr");
  app.require_subcommand(1);

  auto commands = cli::registered_commands();
  std::sort(commands.begin(), commands.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  std::map<CLI::App*, std::function<void()>> runners;
  for (const auto& command : commands) {
    CLI::App* sub = app.add_subcommand(command.name, command.description);
    sub->add_flag("-q,--quiet", globals->quiet, "No progress messages on stderr");
    runners[sub] = command.setup(*sub, *globals);
    for (CLI::Option* option : sub->get_options())
      if (option->get_type_name() == "FLOAT") option->check(cli::finite_number());
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::string message = e.what();
    for (char& c : message)
      if (c == '\n') c = ' ';
    std::fprintf(stderr, "workability: %s (see workability --help)\n", message.c_str());
    return 2;
  }

  watch_for_interrupts();
  try {
    for (auto& [sub, run] : runners)
      if (sub->parsed()) run();
  } catch (const InputError& e) {
    std::fprintf(stderr, "workability: error: %s\n", e.what());
    return 2;
  } catch (const cli::PartialFailure& e) {
    // The run completed and wrote its outputs, but part of it failed (docs/sweep.md).
    std::fprintf(stderr, "workability: finished with failures: %s\n", e.what());
    return 4;
  } catch (const Interrupted&) {
    std::fprintf(stderr, "workability: interrupted; no output was written\n");
    return 130;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "workability: internal error: %s\n", e.what());
    return 3;
  }
  return 0;
}
