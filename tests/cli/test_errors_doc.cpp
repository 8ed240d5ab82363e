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
  // The issue's cases and more of the same kinds: fewer rows means the table was cut.
  EXPECT_GE(rows.size(), 40u) << "docs/errors.md: expected at least 40 case rows";
  for (const Row& row : rows) {
#if defined(__SANITIZE_ADDRESS__)
    // AddressSanitizer reserves terabytes of address space for its shadow memory at start-up, so a process under
    // `ulimit -v` dies before main (asan's own "failed to allocate"): the out-of-memory case runs in the ordinary build.
    if (row.command.rfind("(ulimit -v", 0) == 0) {
      std::printf("docs/errors.md:%d: %s -> skipped under AddressSanitizer (ulimit -v leaves no room for its shadow)\n",
                  row.line, row.command.c_str());
      continue;
    }
#endif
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

// The options of `<command> --help` that CLI11 converts to a number (shown as FLOAT, INT, UINT), with whether a
// validator is attached (CLI11 prints "FLOAT:<validator description>").
struct NumericOption {
  std::string name;
  bool checked = false;
};

std::vector<NumericOption> numeric_options(const std::string& help) {
  std::vector<NumericOption> out;
  const std::regex option(R"(^  (?:-\w,)?(--[\w-]+) (FLOAT|INT|UINT)(:?))");
  std::size_t b = 0;
  while (b < help.size()) {
    const std::size_t e = std::min(help.find('\n', b), help.size());
    const std::string line = help.substr(b, e - b);
    std::smatch m;
    if (std::regex_search(line, m, option)) out.push_back({m[1], m[3] == ":"});
    b = e + 1;
  }
  return out;
}

std::vector<std::string> subcommands(const std::string& help) {
  std::vector<std::string> out;
  const std::size_t at = help.find("Subcommands:\n");
  if (at == std::string::npos) return out;
  const std::regex sub(R"(^  ([\w-]+) )");
  for (std::size_t b = at + 13; b < help.size();) {
    const std::size_t e = std::min(help.find('\n', b), help.size());
    const std::string line = help.substr(b, e - b);
    std::smatch m;
    if (std::regex_search(line, m, sub)) out.push_back(m[1]);
    b = e + 1;
  }
  return out;
}

// Issue 18's rule on every command without a list kept by hand: each numeric option of every command and subcommand
// (from its --help) has a validator, and "nan" and "" are refused with exit 2 naming the option and what it expects.
TEST(OptionAudit, EveryNumericOptionOfEveryCommandIsCheckedAndRefusesNanAndEmpty) {
  std::vector<std::string> paths;
  for (const std::string top : {"rotorsim", "rotorsim-inject"}) {
    paths.push_back(top);
    for (const auto& c : subcommands(run(top + " --help").output)) {
      paths.push_back(top + " " + c);
      for (const auto& c2 : subcommands(run(top + " " + c + " --help").output)) paths.push_back(top + " " + c + " " + c2);
    }
  }
  EXPECT_GE(paths.size(), 20u) << "expected the rotorsim commands and the injector's schedules";
  int n_options = 0;
  for (const auto& path : paths) {
    for (const auto& o : numeric_options(run(path + " --help").output)) {
      ++n_options;
      EXPECT_TRUE(o.checked) << path << " " << o.name << ": a numeric option without a range check (option_validators.hpp)";
      for (const std::string value : {"nan", ""}) {
        const Result r = run(path + " " + o.name + " '" + value + "'");
        const std::string first = r.output.substr(0, r.output.find('\n'));
        std::printf("%s %s '%s' -> exit %d: %s\n", path.c_str(), o.name.c_str(), value.c_str(), r.exit_code, first.c_str());
        EXPECT_EQ(r.exit_code, 2) << path << " " << o.name << " '" << value << "'\n" << r.output;
        EXPECT_NE(r.output.find(o.name + ": expected a"), std::string::npos) << path << " " << o.name << "\n" << r.output;
      }
    }
  }
  std::printf("%zu command paths, %d numeric options checked\n", paths.size(), n_options);
  EXPECT_GE(n_options, 30);
}

}  // namespace
