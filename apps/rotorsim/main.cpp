// rotorsim CLI entry point: builds the subcommands registered by cmd_*.cpp and maps errors to exit codes.
#include "command_registry.hpp"
#include "unknown_words.hpp"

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
  if (const std::string m = unknown_command_message(app, argc, argv, "rotorsim"); !m.empty()) {
    std::fprintf(stderr, "%s\n", m.c_str());
    return kExitBadInput;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (dynamic_cast<const CLI::RequiredError*>(&e) && std::string(e.what()).find("subcommand") != std::string::npos)
      if (const std::string m = unknown_command_message(app, argc, argv, "rotorsim", true); !m.empty()) {
        std::fprintf(stderr, "%s\n", m.c_str());
        return kExitBadInput;
      }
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
