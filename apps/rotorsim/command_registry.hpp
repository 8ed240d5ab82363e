// Subcommand registry of the rotorsim CLI: each cmd_<name>.cpp registers itself with a static
// CommandRegistration, so adding a subcommand touches no shared file.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace rotorsim::cli {

// Exit codes shared by every subcommand.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;   // the work itself failed (e.g. a validation did not hold)
inline constexpr int kExitBadInput = 2;  // bad file, bad option, bad configuration
inline constexpr int kExitDiverged = 3;  // the model diverged inside a step (a non-finite state)

// `setup` adds the subcommand to `app` and sets its callback. The callback reports its exit code
// through `set_exit_code`; errors on input throw rotorsim::InputError (caught in main, exit 2); a
// divergence inside a step throws rotorsim::DivergenceError (exit 3).
struct Command {
  std::string name;
  int order;  // position in --help
  std::function<void(CLI::App& app)> setup;
};

std::vector<Command>& command_list();
void set_exit_code(int code);
int exit_code();

struct CommandRegistration {
  CommandRegistration(std::string name, int order, std::function<void(CLI::App&)> setup) {
    command_list().push_back({std::move(name), order, std::move(setup)});
  }
};

}  // namespace rotorsim::cli
