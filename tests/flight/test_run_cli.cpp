// `rotorsim run` with the aircraft (executive.model: bo105), as a user runs it: --help names the aircraft's options,
// bad --speed-kt and model switches exit 2 naming the option and its range, and a short fast run trims and flies.
#include "../cli/cli_runner.hpp"

#include <gtest/gtest.h>

#include <string>

using rotorsim::test::run_cli;

TEST(RunCli, HelpExplainsTheAircraftOptions) {
  const auto r = run_cli("run --help");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (const char* s : {"--speed-kt", "kt", "hover", "--states", "--fuselage", "--wake-distortion", "--elements",
                        "--modes", "--mesh", "--divergence-dump", "bo105", "DEMONSTRATION", "exit code 3"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
}

TEST(RunCli, BadSpeedAndSwitchesExitTwoNamingTheOption) {
  for (const char* v : {"-1", "151", "nan", "inf", "12kt"}) {
    const auto r = run_cli(std::string("run --config config/bo105.yaml --mode fast --duration 1 --lcm none --speed-kt ") + v);
    std::printf("--speed-kt %s -> exit %d: %s", v, r.exit_code, r.err.c_str());
    EXPECT_EQ(r.exit_code, 2) << v;
    EXPECT_NE(r.err.find("--speed-kt"), std::string::npos) << v << ": " << r.err;
  }
  const auto s = run_cli("run --config config/bo105.yaml --mode fast --duration 1 --lcm none --states 7");
  EXPECT_EQ(s.exit_code, 2);
  EXPECT_NE(s.err.find("--states"), std::string::npos) << s.err;
  const auto f = run_cli("run --config config/bo105.yaml --mode fast --duration 1 --lcm none --fuselage maybe");
  EXPECT_EQ(f.exit_code, 2);
  EXPECT_NE(f.err.find("--fuselage"), std::string::npos) << f.err;
}

TEST(RunCli, AShortFastRunTrimsTheAircraftAndFliesIt) {
  const auto r = run_cli("run --config config/bo105.yaml --states 33 --speed-kt 0 --mode fast --duration 0.2 --lcm none");
  std::printf("%s%s", r.err.c_str(), r.out.c_str());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("33 Peters-He states"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("trimmed in"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bo105 (the aircraft, from its trim at 0 kt)"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("run: 100 frames"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("time ratio"), std::string::npos) << r.out;
}
