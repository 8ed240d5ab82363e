// Runs the rotorsim CLI from the source directory and captures its exit code, stdout and stderr.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>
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

// Runs python3 (the standard library's json) on a JSON document; `expr` (over `d`, the document) prints
// space-separated values (True/False as 1/0, None as NaN). Scratch files in the build directory, per process.
inline std::vector<double> json_values(const std::string& json, const std::string& expr) {
  const std::string base = std::string(ROTORSIM_BINARY_DIR) + "/cli_json_" + std::to_string(::getpid());
  const std::string doc = base + "_doc.json", script = base + "_read.py";
  std::ofstream(doc) << json;
  std::ofstream(script) << "import json, sys\nd = json.load(open(sys.argv[1]))\nprint(" << expr << ")\n";
  FILE* p = ::popen(("python3 '" + script + "' '" + doc + "'").c_str(), "r");
  std::string out;
  char buf[4096];
  std::size_t n;
  while (p && (n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int status = p ? ::pclose(p) : -1;
  EXPECT_EQ(status, 0) << "python3 could not read the JSON:\n" << json;
  std::remove(doc.c_str());
  std::remove(script.c_str());
  std::vector<double> v;
  std::stringstream ss(out);
  for (std::string t; ss >> t;) v.push_back(t == "True" ? 1.0 : t == "False" ? 0.0 : t == "None" ? NAN : std::stod(t));
  return v;
}

}  // namespace rotorsim::test
