// Issue 18's first rule on the commands it names: every numeric option parsed strictly (no empty string, no
// trailing text, no nan or inf) and checked in its documented range; a refusal exits 2 and names the option, the
// value and the range. The cases are the ones a new user hit (issue 18 "What a new user hit").
#include "cli_runner.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

namespace {

struct Case {
  std::string args, option, shown;  // the command line, the option the message must name, the value it must show
};

TEST(NumericOptions, NonFiniteEmptyOrOutOfRangeNumbersAreRefusedNamingTheOption) {
  const std::string inflow = "inflow --lambda 0 --ct 0.005 --out /dev/null ";
  const std::string inject = std::string("'") + ROTORSIM_BINARY_DIR + "/bin/rotorsim-inject' --lcm memq:// ";
  const std::vector<Case> cases = {
      {inflow + "--mu 0.1 --wind-azimuth-deg nan", "--wind-azimuth-deg", "'nan'"},
      {inflow + "--mu 0.1 --roll-rate-deg-s nan", "--roll-rate-deg-s", "'nan'"},
      {inflow + "--mu -0.2", "--mu", "-0.2"},
      {inflow + "--mu 0.1 --states 0", "--states", "'0'"},
      {inflow + "--mu 0.1 --step --ct0 nan", "--ct0", "'nan'"},
      {inflow + "--mu ''", "--mu", "''"},
      {inflow + "--mu nan", "--mu", "'nan'"},
      {"inflow --mu 0.1 --lambda inf --ct 0.005 --out /dev/null", "--lambda", "'inf'"},
      {inflow + "--mu 0.1 --cmc nan", "--cmc", "'nan'"},
      {inflow + "--mu 0.1 --step --omega-rad-s nan", "--omega-rad-s", "'nan'"},
      {inflow + "--mu 0.1x", "--mu", "'0.1x'"},
      {"aero --airfoil naca0012 --alpha 10+10*sin --k 0.1 --mach 0.3 --chord-m 1e300 --out /dev/null", "--chord-m", "1e+300"},
      {"aero --airfoil naca0012 --alpha 10+10*sin --k 0.1 --mach 1.5 --out /dev/null", "--mach", "1.5"},
  };
  const std::vector<Case> inject_cases = {
      {"--duration-s -1 hold", "--duration-s", "-1"},
      {"step --amplitude-pct nan", "--amplitude-pct", "'nan'"},
      {"--base-pct 500,50,50,50 hold", "--base-pct", "500"},
      {"sweep --amplitude-pct 1 --f0-Hz nan", "--f0-Hz", "'nan'"},
  };
  const auto check = [](const rotorsim::test::CliResult& r, const Case& c) {
    std::printf("%s -> exit %d: %s", c.args.c_str(), r.exit_code, r.err.substr(0, r.err.find('\n') + 1).c_str());
    EXPECT_EQ(r.exit_code, 2) << c.args;
    EXPECT_NE(r.err.find(c.option + ": expected a"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("got " + c.shown), std::string::npos) << r.err;
  };
  for (const Case& c : cases) check(rotorsim::test::run_cli(c.args), c);
  for (const Case& c : inject_cases) {
    // run_cli runs the rotorsim binary; the injector is run the same way through a shell with its own path.
    const std::string err_file = std::string(ROTORSIM_BINARY_DIR) + "/numeric_options_inject_" + std::to_string(::getpid());
    const int status = std::system((inject + c.args + " >/dev/null 2>'" + err_file + "'").c_str());
    rotorsim::test::CliResult r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, {}, {}};
    if (FILE* e = std::fopen(err_file.c_str(), "r")) {
      char buf[4096];
      std::size_t n;
      while ((n = std::fread(buf, 1, sizeof buf, e)) > 0) r.err.append(buf, n);
      std::fclose(e);
    }
    std::remove(err_file.c_str());
    check(r, c);
  }
}

}  // namespace
