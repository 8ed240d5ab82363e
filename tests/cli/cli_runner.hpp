// Runs the rotorsim CLI from the source directory and captures its exit code, stdout and stderr.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <map>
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

// A CSV read by columns (header line, then numbers): every row must have the header's width; all_finite is false
// when any cell is nan or inf.
struct ColumnCsv {
  std::vector<std::string> header;
  std::map<std::string, std::vector<double>> col;
  std::size_t rows = 0;
  bool all_finite = true;
  const std::vector<double>& operator[](const std::string& name) const {
    static const std::vector<double> none;
    const auto it = col.find(name);
    EXPECT_NE(it, col.end()) << "no column " << name;
    return it == col.end() ? none : it->second;
  }
};

inline ColumnCsv read_column_csv(const std::string& path) {
  ColumnCsv c;
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line)) return c;
  std::stringstream hs(line);
  for (std::string f; std::getline(hs, f, ',');) c.header.push_back(f);
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::size_t k = 0;
    for (std::string f; std::getline(ls, f, ','); ++k) {
      const double v = std::strtod(f.c_str(), nullptr);
      if (!std::isfinite(v) || f.find("nan") != std::string::npos || f.find("inf") != std::string::npos) c.all_finite = false;
      if (k < c.header.size()) c.col[c.header[k]].push_back(v);
    }
    EXPECT_EQ(k, c.header.size()) << "row " << c.rows + 1 << " of " << path;
    ++c.rows;
  }
  return c;
}

}  // namespace rotorsim::test
