// Fault injection through the `rotorsim` binary: SIGINT / SIGTERM mid-run (records flushed and closed, summary
// printed, the stopped log replays to the same trajectory), the divergent demonstration model (exit 3, dump,
// finite CSV), an LCM URL that cannot be opened, and `rotorsim panel` refusing non-physical numbers (exit 2) and
// never writing a non-finite value (exit 3).
#include "exec_test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace {

using rotorsim::exec::test::read_file;
using rotorsim::exec::test::source_config;
using rotorsim::exec::test::temp_path;

std::string bin() { return std::string(ROTORSIM_BINARY_DIR) + "/bin/rotorsim"; }

// Runs rotorsim `args` with stdout and stderr to `log`; sends `sig` after `after_ms` if sig != 0. Exit code.
int run(const std::vector<std::string>& args, const std::string& log, int sig = 0, int after_ms = 0) {
  const pid_t pid = fork();
  if (pid == 0) {
    FILE* f = std::fopen(log.c_str(), "w");
    dup2(fileno(f), 1);
    dup2(fileno(f), 2);
    std::vector<char*> argv;
    const std::string b = bin();
    argv.push_back(const_cast<char*>(b.c_str()));
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  if (sig != 0) {
    std::this_thread::sleep_for(std::chrono::milliseconds(after_ms));
    kill(pid, sig);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  const int rc = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  std::printf("$ rotorsim %s ... -> exit %d\n", args.empty() ? "" : args[0].c_str(), rc);
  return rc;
}

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

// Starts `path args` with stdout and stderr to `log`; returns its pid.
pid_t spawn(const std::string& path, const std::vector<std::string>& args, const std::string& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    FILE* f = std::fopen(log.c_str(), "w");
    dup2(fileno(f), 1);
    dup2(fileno(f), 2);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(path.c_str()));
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

int wait_exit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

TEST(FaultsCli, SigintAndSigtermFlushCloseAndSummarise) {
  for (int sig : {SIGINT, SIGTERM}) {
    const std::string tag = sig == SIGINT ? "int" : "term";
    const std::string log = temp_path("sig_" + tag + ".txt"), rec = temp_path("sig_" + tag + ".log"),
                      csv = temp_path("sig_" + tag + ".csv");
    ASSERT_EQ(run({"run", "--config", source_config(), "--lcm", "none", "--record", rec, "--out", csv}, log, sig, 1500), 0)
        << read_file(log);
    const std::string out = read_file(log);
    EXPECT_NE(out.find("stopped by signal " + std::to_string(sig) + "; records flushed"), std::string::npos) << out;
    EXPECT_NE(out.find("compute per frame"), std::string::npos) << out;  // the summary
    // Closed log: the end line with the frame count; complete CSV: ends with a newline, one row per 5 frames.
    const std::string r = read_file(rec);
    const auto end = r.rfind("\nend ");
    ASSERT_NE(end, std::string::npos) << r;
    const long frames = std::stol(r.substr(end + 5));
    EXPECT_NE(r.find(" stopped\n", end), std::string::npos);
    const std::string c = read_file(csv);
    ASSERT_FALSE(c.empty());
    EXPECT_EQ(c.back(), '\n');
    const long lines = static_cast<long>(std::count(c.begin(), c.end(), '\n'));
    std::printf("signal %d: %ld frames, %ld CSV lines\n", sig, frames, lines);
    EXPECT_GT(frames, 100);
    EXPECT_EQ(lines, 1 + frames / 5 + 1);  // header, frames 0, 5, ..., <= frames
    // The stopped log replays to the same trajectory, byte for byte.
    const std::string csv2 = temp_path("sig_" + tag + "_replay.csv");
    ASSERT_EQ(run({"run", "--config", source_config(), "--lcm", "none", "--mode", "fast", "--replay", rec, "--out", csv2},
                  log), 0) << read_file(log);
    EXPECT_EQ(read_file(csv2), c);
  }
}

// The real thing: rotorsim-inject (another process) publishing over UDP multicast is killed with SIGKILL mid-run.
// The run completes, holds the injector's last value (lateral 60 %) to the end and warns once. Skipped when
// multicast does not work on this machine (no route: `rotorsim run` then refuses the explicit URL).
TEST(FaultsCli, InjectorProcessKilledMidRunTheLastInputHolds) {
  const std::string url = "udpm://239.255.76.67:" + std::to_string(7700 + getpid() % 100) + "?ttl=0";
  const std::string log = temp_path("kill_run.txt"), ilog = temp_path("kill_inject.txt"), rec = temp_path("kill.log");
  const pid_t sim = spawn(bin(), {"run", "--config", source_config(), "--mode", "realtime", "--duration", "3", "--lcm",
                                  url, "--record", rec}, log);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const pid_t inj = spawn(std::string(ROTORSIM_BINARY_DIR) + "/bin/rotorsim-inject",
                          {"--lcm", url, "--base-pct", "50,50,60,50", "--rate-Hz", "50", "--duration-s", "20", "hold"},
                          ilog);
  std::this_thread::sleep_for(std::chrono::milliseconds(800));
  kill(inj, SIGKILL);
  const int inj_rc = wait_exit(inj);
  const int rc = wait_exit(sim);
  const std::string out = read_file(log);
  std::printf("rotorsim run -> %d, rotorsim-inject killed -> %d\n%s", rc, inj_rc, out.c_str());
  if (rc == 2 && out.find("expected LCM to start") != std::string::npos) {
    // CI routes multicast over loopback (.ci/run) and says so: there the skip would hide a real failure.
    if (std::getenv("ROTORSIM_REQUIRE_MULTICAST")) FAIL() << "LCM over udpm did not start although multicast is routed";
    GTEST_SKIP() << "no multicast route on this machine";
  }
  ASSERT_EQ(rc, 0) << out;
  EXPECT_EQ(inj_rc, 128 + SIGKILL);
  EXPECT_NE(out.find("completed"), std::string::npos) << out;
  EXPECT_NE(out.find("no control input for more than 1 s: holding the last input"), std::string::npos) << out;
  // The last applied input is the injector's (source 100) at 60 % lateral; nothing after it.
  const std::string r = read_file(rec);
  const auto last = r.rfind("\ninput ");
  ASSERT_NE(last, std::string::npos) << r;
  std::istringstream line(r.substr(last + 7));
  long long frame = 0, seq = 0;
  int source = 0;
  std::string v[4];
  line >> frame >> seq >> source >> v[0] >> v[1] >> v[2] >> v[3];
  std::printf("last applied input: frame %lld, sequence %lld, source %d, lateral %s = %g %%\n", frame, seq, source,
              v[2].c_str(), std::strtod(v[2].c_str(), nullptr));
  EXPECT_EQ(source, 100);
  EXPECT_EQ(std::strtod(v[2].c_str(), nullptr), 60.0);
  EXPECT_LT(frame, 1500);  // before the end of the 3 s run: the injector died around 1.1 s
}

TEST(FaultsCli, DivergentDemoExitsThreeWithDumpAndFiniteRecords) {
  const std::string scen = temp_path("cli_plus50.yaml");
  write(scen, "scenario:\n  description: +50 % lateral held\n  duration_s: 600\n  controls: relative_to_initial\n"
              "  events:\n    - {time_s: 0.0, lateral_pct: 50.0}\n");
  const std::string log = temp_path("cli_div.txt"), csv = temp_path("cli_div.csv"), rec = temp_path("cli_div.log");
  EXPECT_EQ(run({"run", "--config", source_config(), "--lcm", "none", "--mode", "fast", "--scenario", scen, "--record",
                 rec, "--out", csv}, log), 3) << read_file(log);
  const std::string out = read_file(log);
  EXPECT_NE(out.find("the model diverged in frame"), std::string::npos) << out;
  EXPECT_NE(out.find("divergence guard"), std::string::npos) << out;
  EXPECT_EQ(out.find("completed"), std::string::npos) << out;
  EXPECT_NE(read_file(csv + ".divergence.txt").find("controls_of_the_failed_step_pct"), std::string::npos);
  const std::string c = read_file(csv);
  // Data rows only (the header has ",inflow_mean").
  const std::string rows = c.substr(c.find('\n'));
  for (const char* bad : {",nan", ",-nan", ",inf", ",-inf"}) EXPECT_EQ(rows.find(bad), std::string::npos) << bad;
  EXPECT_NE(read_file(rec).find(" diverged\n"), std::string::npos);
}

TEST(FaultsCli, AnExplicitLcmUrlThatCannotBeOpenedIsRefused) {
  const std::string log = temp_path("cli_badurl.txt");
  EXPECT_EQ(run({"run", "--config", source_config(), "--mode", "fast", "--duration", "0.2", "--lcm",
                 "file:///nonexistent-rotorsim-dir/x.lcm?mode=w"}, log), 2) << read_file(log);
  EXPECT_NE(read_file(log).find("expected LCM to start"), std::string::npos) << read_file(log);
}

// `rotorsim panel --mesh`: the 1e300 onset speed (Cp = -nan with a finite Cp_min printed) and a field point
// at x = 1e300 (NaN velocities written) are refused naming the option or the file and line; a zero local onset at a
// panel (Cp undefined there) fails with exit 3 and writes no file.
TEST(FaultsCli, PanelRefusesNonPhysicalNumbersAndNeverWritesNonFinite) {
  // A unit cube centred on the origin: its top face's centroid (0, 0, 0.5) lies on the z axis.
  const std::string mesh = temp_path("cube.obj");
  write(mesh, "v -0.5 -0.5 -0.5\nv 0.5 -0.5 -0.5\nv 0.5 0.5 -0.5\nv -0.5 0.5 -0.5\n"
              "v -0.5 -0.5 0.5\nv 0.5 -0.5 0.5\nv 0.5 0.5 0.5\nv -0.5 0.5 0.5\n"
              "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n");
  const std::string log = temp_path("cli_panel.txt"), surf = temp_path("cube_surface.csv"),
                    pts = temp_path("cube_points.csv"), out = temp_path("cube_out.csv");
  // A sane case first: everything finite, exit 0.
  write(pts, "x,y,z\n2,0,0\n0,3,0\n");
  ASSERT_EQ(run({"panel", "--mesh", mesh, "--vinf", "10,0,0", "--surface", surf, "--points", pts, "--out", out}, log), 0)
      << read_file(log);
  EXPECT_EQ(read_file(surf).find("nan"), std::string::npos);

  EXPECT_EQ(run({"panel", "--mesh", mesh, "--vinf", "1e300,0,0", "--surface", surf}, log), 2);
  EXPECT_NE(read_file(log).find("--vinf: expected three finite numbers X,Y,Z in [-1000, 1000] m/s, got 1e+300"), std::string::npos)
      << read_file(log);
  EXPECT_EQ(run({"panel", "--mesh", mesh, "--vinf", "10,0,0", "--omega", "0,0,1e9", "--surface", surf}, log), 2);
  EXPECT_NE(read_file(log).find("--omega: expected three finite numbers X,Y,Z in [-100, 100] rad/s"), std::string::npos)
      << read_file(log);
  write(pts, "x,y,z\n2,0,0\n1e300,0,0\n");
  EXPECT_EQ(run({"panel", "--mesh", mesh, "--vinf", "10,0,0", "--points", pts, "--out", out}, log), 2);
  EXPECT_NE(read_file(log).find("cube_points.csv:3: expected x,y,z in metres, each in [-1e6, 1e6], got '1e300,0,0'"),
            std::string::npos) << read_file(log);
  EXPECT_EQ(run({"panel", "--mesh", mesh, "--vinf", "0,0,0", "--surface", surf}, log), 2);
  EXPECT_NE(read_file(log).find("expected a nonzero onset"), std::string::npos) << read_file(log);
  // Rotation about z only: the onset -omega x r vanishes at the top and bottom centroids (on the axis).
  const std::string surf2 = temp_path("cube_surface_axis.csv");
  std::remove(surf2.c_str());
  EXPECT_EQ(run({"panel", "--mesh", mesh, "--vinf", "0,0,0", "--omega", "0,0,1", "--surface", surf2}, log), 3)
      << read_file(log);
  EXPECT_NE(read_file(log).find("not written"), std::string::npos) << read_file(log);
  EXPECT_FALSE(std::ifstream(surf2).good());
}
