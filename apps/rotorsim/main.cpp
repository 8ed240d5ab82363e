// rotorsim CLI entry point: builds the subcommands registered by cmd_*.cpp and maps errors to exit codes.
#include "command_registry.hpp"

#include "rotorsim/core/errors.hpp"
#include "rotorsim/version.hpp"

#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>

namespace rotorsim::cli {
std::vector<Command>& command_list() {
  static std::vector<Command> commands;
  return commands;
}
namespace {
int g_exit_code = kExitOk;
}
void set_exit_code(int code) { g_exit_code = code; }
int exit_code() { return g_exit_code; }
}  // namespace rotorsim::cli

int main(int argc, char** argv) {
  using namespace rotorsim::cli;
  CLI::App app{
      "rotorsim: real-time flight dynamics of a hingeless-rotor helicopter (Bo105-like).\n"
      "SI units inside; angles in degrees only where an option or key says _deg.",
      "rotorsim"};
  app.set_version_flag("--version", std::string("rotorsim ") + rotorsim::kVersion);
  app.require_subcommand(1);
  auto& commands = command_list();
  std::sort(commands.begin(), commands.end(),
            [](const Command& a, const Command& b) { return a.order < b.order; });
  for (auto& c : commands) c.setup(app);
  // CLI11 answers an unknown first word (`rotorsim --bogus`, `rotorsim bogus`) with "A subcommand is required":
  // name the word and list the commands instead.
  if (argc > 1) {
    const std::string first = argv[1];
    const bool known_flag = first == "-h" || first == "--help" || first == "--version";
    bool known_command = false;
    std::string names;
    for (const auto& c : commands) {
      known_command = known_command || c.name == first;
      names += (names.empty() ? "" : ", ") + c.name;
    }
    if (!known_flag && !known_command) {
      std::fprintf(stderr, "rotorsim: error: unknown %s '%s'; expected one of the commands: %s (rotorsim --help)\n",
                   first.rfind('-', 0) == 0 ? "option" : "command", first.c_str(), names.c_str());
      return kExitBadInput;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : kExitBadInput;
  } catch (const rotorsim::InputError& e) {
    std::fprintf(stderr, "rotorsim: error: %s\n", e.what());
    return kExitBadInput;
  } catch (const rotorsim::DivergenceError& e) {
    std::fprintf(stderr, "rotorsim: diverged: %s\n", e.what());
    return kExitDiverged;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rotorsim: failed: %s\n", e.what());
    return kExitFailure;
  }
  return exit_code();
}
