// Runs the rotorsim CLI from the source directory and captures its exit code, stdout and stderr.
#pragma once

#include <array>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <sys/wait.h>

namespace rotorsim::test {

struct CliResult {
  int exit_code;
  std::string out;  // stdout
  std::string err;  // stderr
};

inline CliResult run_cli(const std::string& args) {
  const std::string err_file = std::string(ROTORSIM_BINARY_DIR) + "/cli_test_stderr_" + std::to_string(::getpid());
  const std::string cmd = "cd '" ROTORSIM_SOURCE_DIR "' && '" ROTORSIM_CLI "' " + args + " 2>'" + err_file + "'";
  CliResult r{-1, {}, {}};
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = ::pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (FILE* e = std::fopen(err_file.c_str(), "r")) {
    while ((n = std::fread(buf.data(), 1, buf.size(), e)) > 0) r.err.append(buf.data(), n);
    std::fclose(e);
  }
  std::remove(err_file.c_str());
  return r;
}

}  // namespace rotorsim::test
