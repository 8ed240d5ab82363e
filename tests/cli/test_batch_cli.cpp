// `rotorsim batch` as a user runs it (docs/batch_cli.md), on FAST scenarios (15 inflow states, modes 2,1,1, 0.3 s in
// hover and at 40 kt): the files it writes are those `rotorsim response` writes one scenario at a time, byte for byte,
// with 2 and 5 jobs (the second method is the plain serial command; a job count must not change a bit); a bad file,
// a colliding output name and a diverging flight do not stop the other cases, the summary names each case's status and
// the exit code is 2 (any bad input) or 3 (divergences only); every bad option exits 2 naming the option.
#include "cli_runner.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

using rotorsim::test::run_cli;

namespace {

const std::string kBin = ROTORSIM_BINARY_DIR;
const std::string kSource = ROTORSIM_SOURCE_DIR;
namespace fs = std::filesystem;

std::string tmp(const std::string& name) { return kBin + "/batch_cli_" + std::to_string(::getpid()) + "_" + name; }

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Every regular file of a directory by name, with its bytes.
std::map<std::string, std::string> files_of(const std::string& dir) {
  std::map<std::string, std::string> m;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file()) m[e.path().filename().string()] = slurp(e.path().string());
  return m;
}

// The stdout line of one case in the summary ("<case> <status> ...").
std::string summary_line(const std::string& out, const std::string& label) {
  std::stringstream ss(out);
  for (std::string line; std::getline(ss, line);)
    if (line.rfind(label + " ", 0) == 0) return line;
  return {};
}

const std::string kConfig = "config: " + kSource + "/config/bo105.yaml\n";
const std::string kFast = "switches: {states: 15, modes: [2, 1, 1]}\n";
// Hover, Fig. 17's three default variants; a lateral step and a longitudinal ramp.
const std::string kHover = kConfig + kFast + "speed_kt: 0\nduration_s: 0.3\n"
                           "controls:\n  lateral: [[0.1, 0], [0.1, 5]]\n  longitudinal: [[0.1, 0], [0.2, 2]]\n";
// 40 kt, two user variants; a pedal step.
const std::string kForward = kConfig + kFast + "speed_kt: 40\nduration_s: 0.3\ncontrols:\n  pedal: [[0.05, 0], [0.05, 2]]\n"
                             "variants:\n  plain: {fuselage: off}\n  nowake: {fuselage: direct, wake_distortion: false}\n";
// fly's tumble (tests/cli/test_fly_cli.cpp): +37 % longitudinal, +36 % collective, -45 % lateral at 0.1 s from a
// 150 kt trim; the loads go non-finite near t = 4.8 s.
const std::string kTumble = kConfig + kFast + "speed_kt: 150\nduration_s: 10\n"
                            "controls:\n  longitudinal: [[0.1, 0], [0.1, 37]]\n  collective: [[0.1, 0], [0.1, 36]]\n"
                            "  lateral: [[0.1, 0], [0.1, -45]]\nvariants:\n  a: {fuselage: off}\n";

TEST(BatchCli, SameFilesAsResponseOneByOneByteForByteWhateverTheJobCount) {
  const std::string scen = tmp("scen");
  fs::create_directories(scen);
  write(scen + "/hover.yaml", kHover);
  write(scen + "/forward.yaml", kForward);

  // The plain method: `rotorsim response` on each file, one after the other, into the directory batch will write (a
  // divergence dump names its CSV's path, so both commands get the same --out), then moved aside.
  const std::string out = tmp("out"), serial = tmp("serial");
  for (const char* f : {"forward.yaml", "hover.yaml"}) {
    const auto r = run_cli("response --scenario '" + scen + "/" + f + "' --out '" + out + "'");
    ASSERT_EQ(r.exit_code, 0) << f << ": " << r.err;
  }
  fs::rename(out, serial);
  const auto want = files_of(serial);
  ASSERT_EQ(want.size(), 5u);  // 3 hover variants + 2 forward ones

  for (const int jobs : {2, 5}) {
    const auto r = run_cli("batch --scenarios '" + scen + "' --jobs " + std::to_string(jobs) + " --out '" + out + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto got = files_of(out);
    std::set<std::string> want_names, got_names;
    for (const auto& [n, b] : want) want_names.insert(n);
    for (const auto& [n, b] : got) got_names.insert(n);
    EXPECT_EQ(got_names, want_names) << "--jobs " << jobs;
    std::size_t bytes = 0, same = 0;
    for (const auto& [name, text] : want) {
      const auto it = got.find(name);
      if (it == got.end()) continue;
      bytes += text.size();
      EXPECT_EQ(it->second, text) << name << " differs from `rotorsim response`'s with --jobs " << jobs;
      if (it->second == text) ++same;
    }
    std::printf("--jobs %d: %zu of %zu files identical to response's, %zu bytes compared\n", jobs, same, want.size(), bytes);
    // The summary: every case in file order (forward before hover), each ok.
    for (const char* c : {"forward/plain", "forward/nowake", "hover/with_fuselage", "hover/without_fuselage",
                          "hover/without_wake_distortion"}) {
      const std::string line = summary_line(r.out, c);
      EXPECT_NE(line.find(" ok "), std::string::npos) << c << " in:\n" << r.out;
    }
    EXPECT_LT(r.out.find("forward/plain"), r.out.find("hover/with_fuselage"));
    EXPECT_NE(r.err.find("5/5"), std::string::npos) << "the progress bar's last count: " << r.err;
    fs::remove_all(out);
  }
  fs::remove_all(serial);
  fs::remove_all(scen);
}

TEST(BatchCli, AFailingCaseDoesNotStopTheOthersAndSetsTheExitCode) {
  const std::string scen = tmp("mixed");
  fs::create_directories(scen);
  write(scen + "/good.yaml", kForward);
  write(scen + "/good.yml", kForward);  // the same stem: its CSVs would overwrite good.yaml's
  write(scen + "/tumble.yaml", kTumble);
  write(scen + "/bad.yaml", kConfig + "speed_kt: 0\nduration_s: 0.3\ncontrols: {lateral: [[0, 1]]}\nspeed: 3\n");  // line 5
  fs::copy_file(kSource + "/config/scenarios/demo_collective_step.yaml", scen + "/exec.yaml");  // rotorsim run's format
  write(scen + "/notes.txt", "not a scenario: ignored\n");

  // The diverging flight by the plain method first: `rotorsim response` into the directory batch will write, moved aside.
  const std::string out = tmp("mixed_out"), serial = tmp("tumble_serial");
  const auto s = run_cli("response --scenario '" + scen + "/tumble.yaml' --out '" + out + "'");
  ASSERT_EQ(s.exit_code, 3) << "the manoeuvre no longer diverges: the divergence path is not exercised\n" << s.err;
  fs::rename(out, serial);

  const auto r = run_cli("batch --scenarios '" + scen + "' --jobs 2 --out '" + out + "'");
  std::printf("%s", r.out.c_str());
  EXPECT_EQ(r.exit_code, 2) << "a bad input anywhere: exit 2 (it wins over a divergence)\n" << r.err;
  EXPECT_NE(summary_line(r.out, "bad.yaml").find("bad input"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(scen + "/bad.yaml:5:"), std::string::npos) << "the refusal names file:line\n" << r.out;
  EXPECT_NE(summary_line(r.out, "good.yml").find("bad input"), std::string::npos) << r.out;
  EXPECT_NE(summary_line(r.out, "exec.yaml").find("skipped"), std::string::npos) << r.out;
  EXPECT_NE(summary_line(r.out, "good/plain").find(" ok "), std::string::npos) << r.out;
  EXPECT_NE(summary_line(r.out, "good/nowake").find(" ok "), std::string::npos) << r.out;
  EXPECT_NE(summary_line(r.out, "tumble/a").find("diverged"), std::string::npos) << r.out;
  EXPECT_EQ(summary_line(r.out, "notes.txt"), "");
  EXPECT_TRUE(fs::exists(out + "/good_plain.csv"));
  EXPECT_TRUE(fs::exists(out + "/good_nowake.csv"));

  // The diverging flight leaves response's own CSV and dump, byte for byte.
  for (const char* f : {"tumble_a.csv", "tumble_a_divergence.txt"}) {
    EXPECT_FALSE(slurp(serial + "/" + f).empty()) << f;
    EXPECT_EQ(slurp(out + "/" + f), slurp(serial + "/" + f)) << f;
  }

  // Without the bad inputs: the divergence alone gives exit 3.
  fs::remove(scen + "/bad.yaml");
  fs::remove(scen + "/good.yml");
  const auto d = run_cli("batch --scenarios '" + scen + "' --jobs 2 --out '" + out + "'");
  EXPECT_EQ(d.exit_code, 3) << d.out << d.err;
  fs::remove_all(out);
  fs::remove_all(serial);
  fs::remove_all(scen);
}

TEST(BatchCli, BadOptionsExitTwoNamingTheOption) {
  const std::string scen = tmp("opts");
  fs::create_directories(scen);
  write(scen + "/hover.yaml", kHover);
  const std::string empty = tmp("empty");
  fs::create_directories(empty);
  const std::string a_file = tmp("a_file");
  write(a_file, "x\n");
  struct Case {
    std::string args;
    const char* names;
  };
  const Case cases[] = {
      {"--scenarios '" + scen + "' --jobs 0", "--jobs"},
      {"--scenarios '" + scen + "' --jobs 257", "--jobs"},
      {"--scenarios '" + scen + "' --jobs 1.5", "--jobs"},
      {"--scenarios '" + scen + "' --jobs two", "--jobs"},
      {"--scenarios '" + scen + "' --jobs nan", "--jobs"},
      {"--scenarios '" + scen + "' --jobs ''", "--jobs"},
      {"--scenarios '" + scen + "' --jobs 2x", "--jobs"},
      {"--scenarios /no/such/dir", "--scenarios"},
      {"--scenarios '" + a_file + "'", "--scenarios"},
      {"--scenarios '" + empty + "'", "--scenarios"},
      {"--jobs 2", "--scenarios"},
      {"--scenarios '" + scen + "' --out '" + a_file + "'", "--out"},
  };
  const std::string out = tmp("opts_out");
  for (const Case& c : cases) {
    const std::string args = c.args.find("--out") == std::string::npos ? c.args + " --out '" + out + "'" : c.args;
    const auto r = run_cli("batch " + args);
    std::printf("batch %s -> exit %d: %s", c.args.c_str(), r.exit_code, r.err.c_str());
    EXPECT_EQ(r.exit_code, 2) << c.args;
    EXPECT_NE(r.err.find(c.names), std::string::npos) << c.args << ": " << r.err;
    EXPECT_FALSE(fs::exists(out + "/hover_with_fuselage.csv")) << "nothing flown on a bad option";
  }
  fs::remove_all(scen);
  fs::remove_all(out);
  fs::remove_all(empty);
  fs::remove(a_file);
}

}  // namespace
