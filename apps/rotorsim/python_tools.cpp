// Runs tools/*.py scripts for plots: locates the interpreter and the tools directory, forks and waits.
#include "python_tools.hpp"

#include "data_paths.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <sys/wait.h>
#include <unistd.h>

namespace rotorsim::cli {

std::string python_interpreter() {
  if (const char* env = std::getenv("ROTORSIM_PYTHON"); env && *env) return env;
  if (::access("/usr/bin/python3", X_OK) == 0) return "/usr/bin/python3";
  return "python3";
}

namespace {
std::filesystem::path tools_dir() { return shipped_data("tools"); }
}  // namespace

int run_python_tool(const std::string& script, const std::vector<std::string>& args) {
  const std::string python = python_interpreter();
  const std::string path = (tools_dir() / script).string();
  std::vector<std::string> argv_s{python, path};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::string shown;
  for (const auto& a : argv_s) shown += (shown.empty() ? "" : " ") + a;
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execvp(argv[0], argv.data());
    std::_Exit(127);
  }
  int status = 0;
  if (pid < 0 || ::waitpid(pid, &status, 0) < 0) {
    fmt::print(stderr, "rotorsim: plotting failed: could not start '{}'\n", shown);
    return 127;
  }
  const int rc = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
  if (rc != 0)
    fmt::print(stderr,
               "rotorsim: plotting failed (exit {}): {}\n  (needs Python 3 with numpy and matplotlib; set "
               "ROTORSIM_PYTHON to choose the interpreter)\n",
               rc, shown);
  return rc;
}

}  // namespace rotorsim::cli
