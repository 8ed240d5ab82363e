// Runs tools/*.py scripts for plots: locates the interpreter and the tools directory, forks and waits.
#include "python_tools.hpp"

#include "data_paths.hpp"

#include <fmt/format.h>

#include <cerrno>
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
  // An image to write in a directory that does not exist is said so here, before Python blames its packages.
  for (const auto& a : args) {
    const std::filesystem::path p(a);
    const std::string ext = p.extension().string();
    if (ext != ".png" && ext != ".svg" && ext != ".pdf") continue;
    const std::filesystem::path dir = p.parent_path();
    std::error_code ec;
    if (!dir.empty() && !std::filesystem::is_directory(dir, ec)) {
      fmt::print(stderr, "rotorsim: plotting failed: the directory '{}' of the plot '{}' does not exist (create it "
                 "first)\n", dir.string(), a);
      return 2;
    }
  }
  std::vector<std::string> argv_s{python, path};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::string shown;
  for (const auto& a : argv_s) shown += (shown.empty() ? "" : " ") + a;
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  // The script's stderr is read back: on failure only the last line of a traceback (the exception) is shown.
  int fds[2];
  if (::pipe(fds) != 0) {
    fmt::print(stderr, "rotorsim: plotting failed: could not start '{}'\n", shown);
    return 127;
  }
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    ::dup2(fds[1], 2);
    ::close(fds[1]);
    ::execvp(argv[0], argv.data());
    std::_Exit(127);
  }
  ::close(fds[1]);
  std::string err;
  char buf[4096];
  for (ssize_t n; pid > 0 && (n = ::read(fds[0], buf, sizeof buf)) != 0;) {
    if (n < 0) {
      if (errno == EINTR) continue;
      break;
    }
    err.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  int status = 0;
  if (pid < 0 || ::waitpid(pid, &status, 0) < 0) {
    fmt::print(stderr, "rotorsim: plotting failed: could not start '{}'\n", shown);
    return 127;
  }
  const int rc = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
  if (rc == 0) {
    if (!err.empty()) fmt::print(stderr, "{}", err);  // warnings of a plot that worked
    return 0;
  }
  std::string last;  // the last non-empty line: the exception of a traceback, or the script's own message
  for (std::size_t e = err.size(); e > 0 && last.empty();) {
    const std::size_t b = err.rfind('\n', e - 1);
    last = err.substr(b == std::string::npos ? 0 : b + 1, e - (b == std::string::npos ? 0 : b + 1));
    while (!last.empty() && (last.back() == '\n' || last.back() == '\r' || last.back() == ' ')) last.pop_back();
    e = b == std::string::npos ? 0 : b;
  }
  const bool missing_package = last.find("ModuleNotFoundError") != std::string::npos ||
                               last.find("ImportError") != std::string::npos;
  fmt::print(stderr, "rotorsim: plotting failed (exit {}): {}\n  {}\n", rc, shown,
             rc == 127 ? "the Python interpreter could not be started (set ROTORSIM_PYTHON to choose it)"
             : missing_package ? last + " (needs Python 3 with numpy and matplotlib; set ROTORSIM_PYTHON to choose the "
                                        "interpreter)"
                               : last.empty() ? std::string("(no message)") : last);
  return rc;
}

}  // namespace rotorsim::cli
