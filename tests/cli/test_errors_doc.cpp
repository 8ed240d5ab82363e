// docs/errors.md is the list of the errors the CLI gives; its tables of cases are run here, row by row, so the doc
// and the behaviour cannot drift (issue 18, items 1 and 2). A case row is
//   | `command line` | exit code | `message substring` | cause | remedy |
// The command runs through /bin/sh in the source directory with the build's bin/ first on PATH (so `rotorsim` and
// `rotorsim-inject` are the binaries just built); the substring must appear in its stderr or stdout.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <regex>
#include <string>
#include <vector>
#include <sys/wait.h>
#include <unistd.h>

namespace {

struct Row {
  int line = 0;
  std::string command, message;
  int exit_code = -1;
};

std::string strip_ticks(std::string s) {
  while (!s.empty() && s.front() == ' ') s.erase(s.begin());
  while (!s.empty() && s.back() == ' ') s.pop_back();
  if (s.size() >= 2 && s.front() == '`' && s.back() == '`') s = s.substr(1, s.size() - 2);
  return s;
}

// Cells are split on " | " (a '|' inside a cell is written "\|", markdown's own escape, and read back as '|').
std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (std::size_t i = 1; i < line.size(); ++i) {
    if (line[i] == '\\' && i + 1 < line.size() && line[i + 1] == '|') {
      cur += '|';
      ++i;
    } else if (line[i] == '|') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += line[i];
    }
  }
  return out;
}

std::vector<Row> read_cases(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << "cannot read " << path;
  std::vector<Row> rows;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.rfind("| `rotorsim", 0) != 0 && line.rfind("| `(", 0) != 0 && line.rfind("| `ROTORSIM_", 0) != 0) continue;
    const auto c = cells(line);
    if (c.size() < 5) {
      ADD_FAILURE() << path << ":" << n << ": a case row needs 5 cells, got " << c.size();
      continue;
    }
    Row r;
    r.line = n;
    r.command = strip_ticks(c[0]);
    r.exit_code = std::stoi(strip_ticks(c[1]));
    r.message = strip_ticks(c[2]);
    rows.push_back(r);
  }
  return rows;
}

struct Result {
  int exit_code = -1;
  std::string output;  // stderr then stdout
};

Result run(const std::string& command) {
  const std::string base = std::string(ROTORSIM_BINARY_DIR) + "/errors_doc_" + std::to_string(::getpid());
  const std::string cmd = "cd '" ROTORSIM_SOURCE_DIR "' && PATH='" ROTORSIM_BINARY_DIR "/bin':\"$PATH\" ROTORSIM_ALLOW_LARGE= "
                          "/bin/sh -c '" + std::regex_replace(command, std::regex("'"), "'\\''") + "' >'" + base +
                          ".out' 2>'" + base + ".err' </dev/null";
  const int status = std::system(cmd.c_str());
  Result r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, {}};
  for (const char* ext : {".err", ".out"}) {
    if (FILE* f = std::fopen((base + ext).c_str(), "r")) {
      std::array<char, 4096> buf{};
      std::size_t n;
      while ((n = std::fread(buf.data(), 1, buf.size(), f)) > 0) r.output.append(buf.data(), n);
      std::fclose(f);
    }
    std::remove((base + ext).c_str());
  }
  return r;
}

TEST(ErrorsDoc, EveryDocumentedCaseGivesItsExitCodeAndMessage) {
  const std::string doc = std::string(ROTORSIM_SOURCE_DIR) + "/docs/errors.md";
  const std::vector<Row> rows = read_cases(doc);
  // The cases and more of the same kinds: fewer rows means the table was cut.
  EXPECT_GE(rows.size(), 40u) << "docs/errors.md: expected at least 40 case rows";
  for (const Row& row : rows) {
    const Result r = run(row.command);
    const std::string first = r.output.substr(0, r.output.find('\n'));
    std::printf("docs/errors.md:%d: %s -> exit %d (expected %d): %s\n", row.line, row.command.c_str(), r.exit_code,
                row.exit_code, first.c_str());
    EXPECT_EQ(r.exit_code, row.exit_code) << "docs/errors.md:" << row.line << ": " << row.command << "\n" << r.output;
    EXPECT_NE(r.output.find(row.message), std::string::npos)
        << "docs/errors.md:" << row.line << ": " << row.command << "\nexpected the message to contain: " << row.message
        << "\ngot:\n" << r.output;
    // A refusal never shows a Python traceback or a bare std::bad_alloc.
    EXPECT_EQ(r.output.find("Traceback"), std::string::npos) << row.command;
    EXPECT_EQ(r.output.find("std::bad_alloc"), std::string::npos) << row.command;
  }
}

}  // namespace
