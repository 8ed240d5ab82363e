// `rotorsim response` as a user runs it (docs/response_cli.md), on a FAST model (15 inflow states, modes 2,1,1, 0.3 s in
// hover): the three default variants' CSVs exist with `rotorsim fly`'s header; the control columns move as the schedule
// says at the asked times (a step and a ramp, values by hand); the variants differ where they should (fuselage off
// changes the trim, wake distortion off the transient); user variants name their files; every bad scenario key or value
// exits 2 naming file:line.
#include "cli_runner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

using rotorsim::test::run_cli;

namespace {

const std::string kBin = ROTORSIM_BINARY_DIR;
const std::string kSource = ROTORSIM_SOURCE_DIR;

std::string tmp(const std::string& name) { return kBin + "/response_cli_" + std::to_string(::getpid()) + "_" + name; }

std::string write(const std::string& name, const std::string& text) {
  const std::string path = tmp(name);
  std::ofstream(path) << text;
  return path;
}

std::string first_line(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

using Csv = rotorsim::test::ColumnCsv;
Csv read_csv(const std::string& path) { return rotorsim::test::read_column_csv(path); }

double at(const Csv& c, const std::string& column, double t_s) {
  const auto& t = c.col.at("time_s");
  for (std::size_t i = 0; i < t.size(); ++i)
    if (std::abs(t[i] - t_s) < 1e-9) return c.col.at(column)[i];
  ADD_FAILURE() << "no row at t = " << t_s;
  return NAN;
}

// The schedule: lateral +5 % step at 0.1 s; longitudinal ramp 0 -> +2 % over 0.1..0.2 s, held; collective untouched.
const std::string kFastScenario =
    "config: " + kSource + "/config/bo105.yaml\n"
    "speed_kt: 0\n"
    "duration_s: 0.3\n"
    "switches: {states: 15, modes: [2, 1, 1]}\n"
    "controls:\n"
    "  lateral: [[0.1, 0], [0.1, 5]]\n"
    "  longitudinal: [[0.1, 0], [0.2, 2]]\n";

const char* kVariants[] = {"with_fuselage", "without_fuselage", "without_wake_distortion"};

TEST(ResponseCli, ThreeVariantsFollowTheScheduleAndDifferWhereTheyShould) {
  const std::string scen = write("fast.yaml", kFastScenario);
  const std::string dir = tmp("out");
  const auto r = run_cli("response --scenario '" + scen + "' --out '" + dir + "'");
  std::printf("%s", r.out.c_str());
  ASSERT_EQ(r.exit_code, 0) << r.err;

  // fly's header, from fly itself on the same model (the contract: response writes fly's columns).
  const std::string fly_csv = tmp("fly.csv");
  const auto f = run_cli("fly --config config/bo105.yaml --states 15 --modes 2,1,1 --fuselage off --speed-kt 0 --duration 0.01 "
                         "--out '" + fly_csv + "'");
  ASSERT_EQ(f.exit_code, 0) << f.err;
  const std::string fly_header = first_line(fly_csv);
  ASSERT_NE(fly_header.find("p_rad_s"), std::string::npos);

  const std::string stem = std::filesystem::path(scen).stem().string();
  std::map<std::string, Csv> runs;
  for (const char* v : kVariants) {
    const std::string path = dir + "/" + stem + "_" + v + ".csv";
    ASSERT_TRUE(std::filesystem::exists(path)) << path;
    EXPECT_EQ(first_line(path), fly_header) << path;
    const Csv c = read_csv(path);
    EXPECT_EQ(c.rows, 31u) << path;  // 0..0.3 s at 100 Hz
    // By hand from the schedule: lateral = trim before 0.1 s, trim + 5 from 0.1 s; longitudinal = trim + 2 (t - 0.1)/0.1
    // on the ramp (+1 at 0.15 s), + 2 after it; collective = trim throughout.
    const double lat0 = at(c, "lateral_pct", 0.0), lon0 = at(c, "longitudinal_pct", 0.0), col0 = at(c, "collective_pct", 0.0);
    EXPECT_NEAR(at(c, "lateral_pct", 0.09), lat0, 1e-9);
    EXPECT_NEAR(at(c, "lateral_pct", 0.10), lat0 + 5.0, 1e-7);
    EXPECT_NEAR(at(c, "lateral_pct", 0.30), lat0 + 5.0, 1e-7);
    EXPECT_NEAR(at(c, "longitudinal_pct", 0.10), lon0, 1e-7);
    EXPECT_NEAR(at(c, "longitudinal_pct", 0.15), lon0 + 1.0, 1e-6);
    EXPECT_NEAR(at(c, "longitudinal_pct", 0.25), lon0 + 2.0, 1e-7);
    EXPECT_NEAR(at(c, "collective_pct", 0.30), col0, 1e-9);
    // Started from trim: the rates stay still before the input (issue 16: <= 0.5 deg/s).
    const double p_pre = at(c, "p_rad_s", 0.09) * 180 / M_PI, q_pre = at(c, "q_rad_s", 0.09) * 180 / M_PI;
    std::printf("%s: p, q at 0.09 s %.4f, %.4f deg/s (<= 0.5); p at 0.3 s %.4f deg/s\n", v, p_pre, q_pre,
                at(c, "p_rad_s", 0.3) * 180 / M_PI);
    EXPECT_LE(std::abs(p_pre), 0.5);
    EXPECT_LE(std::abs(q_pre), 0.5);
    runs[v] = c;
  }
  // Fuselage flow at the rotor changes the trim (the rows differ from the first); wake distortion acts on the transient
  // (the inflow's response to the rates), so its run departs once the doublet moves the aircraft.
  const double dcol = at(runs["with_fuselage"], "collective_pct", 0.0) - at(runs["without_fuselage"], "collective_pct", 0.0);
  const double p_on = at(runs["with_fuselage"], "p_rad_s", 0.3), p_nowake = at(runs["without_wake_distortion"], "p_rad_s", 0.3);
  std::printf("trim collective with - without fuselage %.4f %%; p at 0.3 s with / without wake distortion %.4f / %.4f rad/s\n",
              dcol, p_on, p_nowake);
  EXPECT_GT(std::abs(dcol), 1e-3);
  EXPECT_GT(std::abs(p_on - p_nowake), 0.01 * std::abs(p_on));
  std::filesystem::remove_all(dir);
  std::remove(scen.c_str());
  std::remove(fly_csv.c_str());
}

TEST(ResponseCli, UserVariantsNameTheirFiles) {
  const std::string scen = write("user.yaml", kFastScenario + "variants:\n  plain: {fuselage: off}\n  direct_nowake: {fuselage: direct, wake_distortion: false}\n");
  const std::string dir = tmp("user_out");
  const auto r = run_cli("response --scenario '" + scen + "' --out '" + dir + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string stem = std::filesystem::path(scen).stem().string();
  EXPECT_TRUE(std::filesystem::exists(dir + "/" + stem + "_plain.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/" + stem + "_direct_nowake.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/" + stem + "_with_fuselage.csv"));
  std::filesystem::remove_all(dir);
  std::remove(scen.c_str());
}

// fly's tumble (tests/cli/test_fly_cli.cpp: +37 % longitudinal, +36 % collective, -45 % lateral at 0.1 s, 150 kt;
// non-finite loads at t = 4.80 s): the variant that diverges (a) leaves its rows and fly's dump, the other (b, no wake
// distortion: it rides the manoeuvre out, measured 2026-12-18) still runs to the end with no dump, the command exits 3.
TEST(ResponseCli, ADivergenceDumpsAndExitsThree) {
  const std::string scen = write("tumble.yaml", "config: " + kSource + "/config/bo105.yaml\nspeed_kt: 150\nduration_s: 10\n"
                                 "switches: {states: 15, modes: [2, 1, 1]}\n"
                                 "controls:\n  longitudinal: [[0.1, 0], [0.1, 37]]\n  collective: [[0.1, 0], [0.1, 36]]\n"
                                 "  lateral: [[0.1, 0], [0.1, -45]]\n"
                                 "variants:\n  a: {fuselage: off}\n  b: {fuselage: off, wake_distortion: false}\n");
  const std::string dir = tmp("tumble_out");
  const auto r = run_cli("response --scenario '" + scen + "' --out '" + dir + "'");
  const auto last = r.err.rfind("rotorsim:");
  std::printf("exit %d; %s\n", r.exit_code, last == std::string::npos ? r.err.c_str() : r.err.substr(last).c_str());
  ASSERT_EQ(r.exit_code, 3) << "the manoeuvre no longer diverges: the divergence path is not exercised";
  const std::string stem = dir + "/" + std::filesystem::path(scen).stem().string();
  for (const char* v : {"a", "b"}) {
    EXPECT_TRUE(std::filesystem::exists(stem + "_" + v + ".csv")) << v;
    EXPECT_GT(read_csv(stem + "_" + v + ".csv").rows, 10u) << v;
  }
  EXPECT_TRUE(std::filesystem::exists(stem + "_a_divergence.txt"));
  EXPECT_FALSE(std::filesystem::exists(stem + "_b_divergence.txt"));
  EXPECT_EQ(read_csv(stem + "_b.csv").rows, 1001u);  // 10 s at the 10 ms output step, t = 0 included
  std::filesystem::remove_all(dir);
  std::remove(scen.c_str());
}

// Each bad scenario: exit 2, the message names file:line (and what was expected).
TEST(ResponseCli, BadScenarioKeysAndValuesExitTwoNamingFileAndLine) {
  struct Case {
    std::string text;
    int line;
    const char* says;
  };
  const std::string cfg = "config: " + kSource + "/config/bo105.yaml\n";  // line 1
  const std::string sw = "switches: {states: 15, modes: [2, 1, 1]}\n";
  const Case cases[] = {
      {cfg + "speed_kt: 0\nduration_s: 0.1\ncontrols: {lateral: [[0, 1]]}\nspeed: 3\n", 5, "speed"},
      {cfg + "speed_kt: 250\nduration_s: 0.1\ncontrols: {lateral: [[0, 1]]}\n", 2, "speed_kt"},
      {cfg + "speed_kt: fast\nduration_s: 0.1\ncontrols: {lateral: [[0, 1]]}\n", 2, "speed_kt"},
      {cfg + "speed_kt: 0\nduration_s: 0\ncontrols: {lateral: [[0, 1]]}\n", 3, "duration_s"},
      {cfg + "speed_kt: 0\nduration_s: 700\ncontrols: {lateral: [[0, 1]]}\n", 3, "duration_s"},
      {cfg + "speed_kt: 0\nduration_s: .nan\ncontrols: {lateral: [[0, 1]]}\n", 3, "duration_s"},
      {cfg + "speed_kt: 0\nduration_s: 0.1\ncontrols:\n  roll: [[0, 1]]\n", 5, "roll"},
      {cfg + "speed_kt: 0\nduration_s: 0.1\ncontrols:\n  lateral: [[0, 1, 2]]\n", 5, "[time_s, pct_from_trim]"},
      {cfg + "speed_kt: 0\nduration_s: 0.1\ncontrols:\n  lateral: [[0, 150]]\n", 5, "lateral"},
      {cfg + "speed_kt: 0\nduration_s: 0.1\ncontrols:\n  lateral: [[-1, 1]]\n", 5, "lateral"},
      {cfg + "speed_kt: 0\nduration_s: 0.1\ncontrols:\n  lateral:\n    - [0.5, 1]\n    - [0.2, 1]\n", 7, "in time order"},
      {cfg + "speed_kt: 0\nduration_s: 0.1\ncontrols:\n  pedal:\n    - [0.1, 1]\n    - [0.1, 2]\n    - [0.1, 3]\n", 8,
       "at most two points"},
      {cfg + "speed_kt: 0\nduration_s: 0.1\ncontrols: {lateral: [[0, 1]]}\nswitches: {states: 20}\n", 5, "states"},
      {cfg + "speed_kt: 0\nduration_s: 0.1\ncontrols: {lateral: [[0, 1]]}\nswitches: {fuselage: panel}\n", 5, "fuselage"},
      {cfg + "speed_kt: 0\nduration_s: 0.1\ncontrols: {lateral: [[0, 1]]}\nswitches: {wake: off}\n", 5, "wake"},
      {cfg + "speed_kt: 0\nduration_s: 0.1\ncontrols: {lateral: [[0, 1]]}\nvariants:\n  a: {fuselage: sometimes}\n", 6, "fuselage"},
      {cfg + "speed_kt: 0\nduration_s: 0.1\ncontrols: {lateral: [[0, 1]]}\nvariants:\n  a/b: {fuselage: off}\n", 6, "variant name"},
      // Passes the parser, refused once the trim is known: the control would leave [0, 100] % of travel.
      {cfg + "speed_kt: 0\nduration_s: 0.1\n" + sw + "controls:\n  pedal: [[0.05, 60]]\n", 6, "within [0, 100] %"},
  };
  const std::string dir = tmp("bad_out");
  for (const Case& k : cases) {
    const std::string path = write("bad.yaml", k.text);
    const auto r = run_cli("response --scenario '" + path + "' --out '" + dir + "'");
    const std::string where = path + ":" + std::to_string(k.line) + ":";
    const auto pos = r.err.find("rotorsim: error:");
    std::printf("exit %d: %s", r.exit_code, pos == std::string::npos ? r.err.c_str() : r.err.substr(pos).c_str());
    EXPECT_EQ(r.exit_code, 2) << k.text;
    EXPECT_NE(r.err.find(where), std::string::npos) << "expected " << where << " in: " << r.err;
    EXPECT_NE(r.err.find(k.says), std::string::npos) << "expected '" << k.says << "' in: " << r.err;
    std::remove(path.c_str());
  }
  const auto r = run_cli("response --scenario /no/such/scenario.yaml --out '" + dir + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--scenario"), std::string::npos) << r.err;
  std::filesystem::remove_all(dir);
}

}  // namespace
