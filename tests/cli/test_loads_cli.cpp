// `rotorsim loads` as a user runs it (docs/loads_cli.md), on config/bo105.yaml with a FAST model (15 inflow states,
// modes 2,1,1, 10 elements, targets from the weight: no aircraft trim): the JSON document's keys and the five loads'
// harmonics, the per-run CSV files and the summary CSV, the targets' definition by hand, and every bad option
// refused with exit code 2 naming the option.
#include "cli_runner.hpp"

#include "../support/test_files.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <cstdio>
#include <string>
#include <vector>

namespace rotorsim::test {
namespace {

const std::string kBase = "loads --config config/bo105.yaml --states 15 ";
const std::string kFast = kBase + "--modes 2,1,1 --elements 10 --targets weight ";

// One case, without and with the fuselage (direct): two runs, each trimmed to the weight's C_T with zero hub moments.
TEST(LoadsCli, JsonAndFiles) {
  const std::string dir = scratch_path("loads_cli", "out");
  const auto r = run_cli(kFast + "--case mu0197 --fuselage direct --json --out " + dir);
  std::printf("exit %d\n%s", r.exit_code, r.err.c_str());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The case and its targets: C_T = m g / (rho pi R^2 (Omega R)^2) by hand: 2200 kg x 9.80665 m/s^2 over
  // 1.225 kg/m^3 (ISA sea level) x pi 4.91^2 m^2 x (44.4 x 4.91 m/s)^2 = 21574.6 N / 4.40938e6 N = 4.8929e-3.
  const auto c = json_values(r.out, "len(d['cases']), d['cases'][0]['mu'], d['cases'][0]['shaft_alpha_deg'], "
                                    "d['cases'][0]['targets']['thrust_coefficient'], d['cases'][0]['targets']['roll_moment_N_m'], "
                                    "len(d['cases'][0]['runs']), d['model']['inflow_states']");
  ASSERT_EQ(c.size(), 7u);
  EXPECT_EQ(c[0], 1.0);
  EXPECT_DOUBLE_EQ(c[1], 0.197);
  EXPECT_DOUBLE_EQ(c[2], -4.0);
  EXPECT_NEAR(c[3], 4.8929e-3, 1e-7);  // the hand computation's rounding
  EXPECT_EQ(c[4], 0.0);
  EXPECT_EQ(c[5], 2.0);
  EXPECT_EQ(c[6], 15.0);
  for (int run = 0; run < 2; ++run) {
    const std::string p = "d['cases'][0]['runs'][" + std::to_string(run) + "]";
    const auto v = json_values(r.out, p + "['fuselage'] == ('off', 'direct')[" + std::to_string(run) + "], " + p +
                                          "['trim']['converged'], abs(" + p + "['thrust_coefficient'] / d['cases'][0]['targets']"
                                          "['thrust_coefficient'] - 1), len(" + p + "['loads']), len(" + p +
                                          "['loads']['flap_0.144']['amplitude_N_m']), " + p + "['loads']['torsion_0.40']['r_over_R']");
    ASSERT_EQ(v.size(), 6u);
    EXPECT_EQ(v[0], 1.0);
    EXPECT_EQ(v[1], 1.0);
    EXPECT_LT(v[2], 2e-3);  // the trim's tolerance 1e-3 plus the second march's scatter (rotor_trim.hpp)
    EXPECT_EQ(v[3], 5.0);   // flap 0.144, 0.57, chord 0.144, 0.45, torsion 0.40
    EXPECT_EQ(v[4], 8.0);   // 1P..8P
    EXPECT_DOUBLE_EQ(v[5], 0.40);
  }
  // The per-run CSV: 9 columns, one revolution at the whole-frame step (71 frames) per station, 4 stations.
  for (const char* f : {"off", "direct"}) {
    const ColumnCsv t = read_column_csv(dir + "/loads_mu0197_" + f + ".csv");
    EXPECT_EQ(t.header.size(), 9u);
    EXPECT_EQ(t.rows, 4u * 71u);
    EXPECT_TRUE(t.all_finite);
    const ColumnCsv h = read_column_csv(dir + "/loads_mu0197_" + std::string(f) + "_harmonics.csv");
    EXPECT_EQ(h.rows, 4u * 3u * 9u);  // stations x moments x harmonics 0..8
  }
  // The summary: 2 runs x 5 loads x harmonics 0..8.
  const ColumnCsv s = read_column_csv(dir + "/loads_harmonics.csv");
  EXPECT_EQ(s.rows, 2u * 5u * 9u);
  EXPECT_NE(r.err.find("trimming the rotor"), std::string::npos);  // progress on stderr
}

TEST(LoadsCli, HelpNamesUnits) {
  const auto r = run_cli("loads --help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* s : {"--case", "mu0197", "--targets", "--out", "--plot", "--json", "--fuselage", "--states", "N m", "deg"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
}

struct BadRun {
  const char* name;
  std::string args;
  std::string message;
};

void PrintTo(const BadRun& b, std::ostream* os) { *os << b.name; }

class LoadsCliBad : public ::testing::TestWithParam<BadRun> {};

TEST_P(LoadsCliBad, ExitTwoNamingTheOption) {
  const auto r = run_cli(GetParam().args);
  std::printf("%s -> exit %d: %s", GetParam().args.c_str(), r.exit_code, r.err.c_str());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(GetParam().message), std::string::npos) << r.err;
}

INSTANTIATE_TEST_SUITE_P(
    Options, LoadsCliBad,
    ::testing::Values(BadRun{"case", kFast + "--case mu02", "--case: expected mu0197, mu0306 or all, got 'mu02'"},
                      BadRun{"targets", kBase + "--modes 2,1,1 --targets thrust", "--targets: expected aircraft or weight, got 'thrust'"},
                      BadRun{"plot_alone", kFast + "--plot", "--plot: expected with --out"},
                      BadRun{"fuselage", kFast + "--fuselage panel", "--fuselage: expected off, direct or neumann, got 'panel'"},
                      BadRun{"states", "loads --config config/bo105.yaml --states 16 --targets weight", "--states:"},
                      BadRun{"modes", kBase + "--targets weight --modes 11,1,1", "--modes: expected a whole number in [0, 10], got 11"},
                      BadRun{"elements", kBase + "--targets weight --elements 2", "--elements: expected a whole number in [4, 100], got 2"},
                      BadRun{"mesh", kFast + "--mesh no_such_mesh.obj", "--mesh: expected a mesh file"},
                      BadRun{"out_is_a_file", kFast + "--out README.md", "--out: expected a directory"},
                      BadRun{"config", "loads --config no_such.yaml", "no_such.yaml"},
                      BadRun{"config_missing", "loads --case all", "--config"}),
    [](const auto& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace rotorsim::test
