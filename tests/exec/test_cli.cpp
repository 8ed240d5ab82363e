// The `rotorsim run` and `rotorsim-inject` executables: exit code 0 on success, 2 on bad input (bad
// URL, truncated replay, bad options, bad CSV), and SIGINT stops a realtime run with its records flushed.
#include "exec_test_support.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <fstream>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace {

std::string bin(const std::string& name) { return std::string(ROTORSIM_BINARY_DIR) + "/bin/" + name; }

// Runs `args` with stdout/stderr to `log`; sends SIGINT after `interrupt_ms` if > 0. Returns the exit code.
int run(const std::vector<std::string>& args, const std::string& log, int interrupt_ms = 0) {
  const pid_t pid = fork();
  if (pid == 0) {
    FILE* f = std::fopen(log.c_str(), "w");
    dup2(fileno(f), 1);
    dup2(fileno(f), 2);
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  if (interrupt_ms > 0) {
    std::this_thread::sleep_for(std::chrono::milliseconds(interrupt_ms));
    kill(pid, SIGINT);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  const int rc = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  std::printf("$ %s ... -> exit %d\n", args.size() > 1 ? (args[0] + " " + args[1]).c_str() : args[0].c_str(), rc);
  return rc;
}

}  // namespace

using rotorsim::exec::test::read_file;
using rotorsim::exec::test::source_config;
using rotorsim::exec::test::temp_path;

TEST(Cli, FastRunRecordsAndReplaysIdentically) {
  const std::string log = temp_path("cli_fast.txt");
  ASSERT_EQ(run({bin("rotorsim"), "run", "--config", source_config(), "--mode", "fast", "--duration", "1", "--lcm", "none",
                 "--scenario", std::string(ROTORSIM_SOURCE_DIR) + "/config/scenarios/demo_lateral_doublet.yaml",
                 "--record", temp_path("cli_rec.log"), "--out", temp_path("cli_a.csv")}, log), 0) << read_file(log);
  EXPECT_NE(read_file(log).find("time ratio"), std::string::npos);
  ASSERT_EQ(run({bin("rotorsim"), "run", "--config", source_config(), "--mode", "scaled", "--rate", "20", "--lcm", "none",
                 "--replay", temp_path("cli_rec.log"), "--out", temp_path("cli_b.csv")}, log), 0) << read_file(log);
  EXPECT_EQ(read_file(temp_path("cli_a.csv")), read_file(temp_path("cli_b.csv")));
}

TEST(Cli, BadInputExitsWithCodeTwo) {
  const std::string log = temp_path("cli_bad.txt");
  const std::string cfg = source_config();
  EXPECT_EQ(run({bin("rotorsim"), "run", "--config", cfg, "--mode", "fast", "--duration", "1", "--lcm", "udpm://1.2.3.4:1"}, log), 2);
  EXPECT_NE(read_file(log).find("multicast group"), std::string::npos) << read_file(log);
  std::ofstream(temp_path("cli_trunc.log")) << "# rotorsim applied-input log v1\nconfig_fingerprint 12\n";
  EXPECT_EQ(run({bin("rotorsim"), "run", "--config", cfg, "--mode", "fast", "--lcm", "none", "--replay",
                 temp_path("cli_trunc.log")}, log), 2);
  EXPECT_NE(read_file(log).find("truncated"), std::string::npos) << read_file(log);
  EXPECT_EQ(run({bin("rotorsim"), "run", "--config", cfg, "--mode", "sometimes"}, log), 2);
  EXPECT_EQ(run({bin("rotorsim"), "run", "--config", cfg, "--mode", "fast", "--lcm", "none"}, log), 2);  // no duration
  EXPECT_EQ(run({bin("rotorsim-inject"), "--lcm", "udpm://1.2.3.4:1", "--absolute", "hold"}, log), 2);
  std::ofstream(temp_path("cli_bad.csv")) << "time_s,control,value_pct\n0.0,lateral,5\n1.0,rudder,3\n";
  EXPECT_EQ(run({bin("rotorsim-inject"), "--lcm", "memq://", "--absolute", "csv", temp_path("cli_bad.csv")}, log), 2);
  EXPECT_NE(read_file(log).find("cli_bad.csv:3:"), std::string::npos) << read_file(log);
}

TEST(Cli, InjectorPublishesItsSchedule) {
  const std::string log = temp_path("cli_inject.txt");
  EXPECT_EQ(run({bin("rotorsim-inject"), "--lcm", "memq://", "--absolute", "--rate-Hz", "100", "--duration-s", "0.2",
                 "doublet", "--amplitude-pct", "10", "--pulse-s", "0.05"}, log), 0) << read_file(log);
  EXPECT_NE(read_file(log).find("published 21 messages"), std::string::npos) << read_file(log);
}

TEST(Cli, SigintStopsARealtimeRunAndFlushesTheRecord) {
  const std::string log = temp_path("cli_sigint.txt");
  const std::string rec = temp_path("cli_sigint.log");
  EXPECT_EQ(run({bin("rotorsim"), "run", "--config", source_config(), "--lcm", "none", "--record", rec, "--out",
                 temp_path("cli_sigint.csv")}, log, 700), 0) << read_file(log);
  EXPECT_NE(read_file(log).find("stopped by signal 2"), std::string::npos) << read_file(log);
  EXPECT_NE(read_file(rec).find(" stopped\n"), std::string::npos) << read_file(rec);
}
