// `rotorsim trim` as a user runs it, on config/bo105.yaml with a FAST model (15 inflow states, fuselage flow off,
// modes 2,1,1: each trim well under a second): the CSV's header and columns, the JSON document's keys, a printed
// hover trim that is an equilibrium by a hand balance of its own printed numbers, the mu <-> speed and % <-> deg
// conversions against their closed forms, the sweep's warm starts, and every bad input refused with exit code 2 and
// the option named; an unreachable trim is exit 2 with the residuals and the last iterate, a divergence exit 3.
#include "cli_runner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

using rotorsim::test::json_values;
using rotorsim::test::run_cli;

namespace {

const std::string kBin = ROTORSIM_BINARY_DIR;
const std::string kFast = "trim --config config/bo105.yaml --states 15 --fuselage off --modes 2,1,1 ";
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
// config/bo105.yaml: Omega 44.4 rad/s, R 4.91 m, 2200 kg, g 9.80665; the rigging ranges in deg; the tailplane area.
constexpr double kOmegaR = 44.4 * 4.91, kWeight = 2200.0 * 9.80665, kKnot = 0.514444;

std::string tmp(const std::string& name) { return kBin + "/trim_cli_" + std::to_string(::getpid()) + "_" + name; }

// The CSV as a header and rows of name -> cell.
struct Csv {
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  double num(std::size_t i, const std::string& col) const { return std::stod(rows.at(i).at(col)); }
};
Csv read_csv(const std::string& path) {
  Csv c;
  std::ifstream in(path);
  std::string line;
  const auto split = [](const std::string& s) {
    std::vector<std::string> cells;
    std::stringstream ss(s);
    for (std::string x; std::getline(ss, x, ',');) cells.push_back(x);
    return cells;
  };
  if (!std::getline(in, line)) return c;
  c.header = split(line);
  while (std::getline(in, line)) {
    const auto cells = split(line);
    std::map<std::string, std::string> row;
    for (std::size_t k = 0; k < cells.size() && k < c.header.size(); ++k) row[c.header[k]] = cells[k];
    EXPECT_EQ(cells.size(), c.header.size()) << line;
    c.rows.push_back(row);
  }
  return c;
}

// The hover trim: the CSV header starts with the issue's 14 columns in order; the row is the trim (residual below
// the trim's tolerance 1e-3) AND an equilibrium by hand, from its own printed numbers:
//  - vertical: T (sin 3 deg sin Theta + cos 3 deg cos Phi cos Theta) (the shaft 3 deg forward) plus the tail
//    rotor's thrust along body y (up component -T_tr sin Phi cos Theta) = W + the tailplane's download in the wake,
//    by hand 1.193 T S / A (test_aircraft_trim_validation.cpp derives it; S = 0.803 m^2, A = pi R^2) + the fuselage's
//    (0 in hover); tolerance 2e-3 W (the trim's 1e-3 g and the hub's in-plane forces, left out);
//  - yaw: the tail rotor's thrust at its arm, T_tr 6.0163 m = the main-rotor torque's yaw part Q cos 3 deg, Q = P /
//    Omega; tolerance 2 % (the hub's side force at the hub's 0.0163 m arm, 0.3 %, and the tail rotor's in-plane
//    forces are left out; the trim's 1e-3 a_ref x Izz is 0.1 %).
// The % columns against the rigging of config/bo105.yaml (closed forms): theta0 = 22 c / 100, theta1s = -11 + 22 l /
// 100, theta1c = -7 + 14 a / 100, tail = -8 + 30 p / 100 deg.
TEST(TrimCli, HoverCsvIsAnEquilibriumByHand) {
  const std::string out = tmp("hover.csv");
  const auto r = run_cli(kFast + "--speed-kt 0 --out " + out);
  std::printf("exit %d\n%s%s", r.exit_code, r.out.c_str(), r.err.c_str());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Csv c = read_csv(out);
  const std::vector<std::string> issue = {"mu",          "speed_kt",  "theta0_deg", "theta1s_deg", "theta1c_deg",
                                          "theta0_tr_deg", "pitch_deg", "roll_deg",   "power_kW",    "thrust_N",
                                          "beta1c_deg",  "beta1s_deg", "iterations", "residual"};
  ASSERT_GE(c.header.size(), issue.size());
  EXPECT_EQ(std::vector<std::string>(c.header.begin(), c.header.begin() + 14), issue);
  EXPECT_EQ(c.header.back(), "fuselage");
  ASSERT_EQ(c.rows.size(), 1u);
  EXPECT_EQ(c.rows[0].at("fuselage"), "off");
  EXPECT_EQ(c.rows[0].at("start"), "cold");
  EXPECT_EQ(c.num(0, "mu"), 0.0);
  EXPECT_EQ(c.num(0, "speed_kt"), 0.0);
  EXPECT_LT(c.num(0, "residual"), 1e-3);
  EXPECT_GE(c.num(0, "iterations"), 1.0);
  EXPECT_LT(c.num(0, "periodicity_error_rad"), 1e-5);

  const double T = c.num(0, "thrust_N"), theta = c.num(0, "pitch_deg") * kDeg, phi = c.num(0, "roll_deg") * kDeg;
  const double T_tr = c.num(0, "tail_thrust_N"), P = 1e3 * c.num(0, "power_kW");
  const double lift = T * (std::sin(3.0 * kDeg) * std::sin(theta) + std::cos(3.0 * kDeg) * std::cos(phi) * std::cos(theta));
  const double tail_up = -T_tr * std::sin(phi) * std::cos(theta);
  const double download = 1.193 * T * 0.803 / (kPi * 4.91 * 4.91) + c.num(0, "fuselage_Z_N");
  const double vertical = (lift + tail_up - kWeight - download) / kWeight;
  const double yaw_hand = P / 44.4 * std::cos(3.0 * kDeg) / 6.0163;
  std::printf("hover: T/W %.4f; vertical balance by hand %.2e W (tol 2e-3); tail-rotor thrust %.1f N against the torque "
              "balance %.1f N: %.2f %% (tol 2 %%)\n", T / kWeight, vertical, T_tr, yaw_hand, 100.0 * (T_tr / yaw_hand - 1.0));
  EXPECT_LT(std::abs(vertical), 2e-3);
  EXPECT_NEAR(T_tr / yaw_hand, 1.0, 0.02);
  // The fuselage in the rotor wake carries a download (its size by hand: tests/analysis/test_aircraft_trim_validation.cpp c.).
  EXPECT_GT(c.num(0, "fuselage_Z_N"), 0.0);

  // The rigging (% of travel -> deg), to the CSV's 4-5 decimals.
  EXPECT_NEAR(c.num(0, "theta0_deg"), 19.6 * c.num(0, "collective_pct") / 100.0, 1e-3);    // 0..19.6 deg
  EXPECT_NEAR(c.num(0, "theta1s_deg"), 7.75 - 15.5 * c.num(0, "longitudinal_pct") / 100.0, 1e-3);  // 7.75..-7.75 deg
  EXPECT_NEAR(c.num(0, "theta1c_deg"), 5.0 - 10.0 * c.num(0, "lateral_pct") / 100.0, 1e-3);       // 5..-5 deg
  EXPECT_NEAR(c.num(0, "theta0_tr_deg"), -8.0 + 30.0 * c.num(0, "pedal_pct") / 100.0, 1e-3);

  // The same command again: the same numbers, bit for bit (all but the wall time trim_s).
  const std::string again = tmp("hover_again.csv");
  ASSERT_EQ(run_cli(kFast + "--speed-kt 0 --out " + again).exit_code, 0);
  const Csv c2 = read_csv(again);
  ASSERT_EQ(c2.rows.size(), 1u);
  for (const auto& [col, cell] : c.rows[0])
    if (col != "trim_s") {
      EXPECT_EQ(c2.rows[0].at(col), cell) << col;
    }
  std::remove(again.c_str());

  // The table on stdout carries the units and the model; progress on stderr.
  for (const char* s : {"15 inflow states", "fuselage off", "theta0_deg (%)", "power_kW", "thrust_N", "mu = V / (Omega R)",
                        "71 frames per revolution", "weight 21574.6 N"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
  EXPECT_NE(r.err.find("point 1/1"), std::string::npos);
  std::remove(out.c_str());
}

// A two-point sweep as JSON: one document with the model and the points in order; mu = V / (Omega R) against the
// speed (closed form with the file's Omega R); the first point cold, the second warm (from the first); both
// converged below the tolerance, with six residuals each.
TEST(TrimCli, SweepJsonHasThePointsInOrder) {
  const auto r = run_cli(kFast + "--sweep-mu 0.05:0.1:0.05 --json");
  std::printf("exit %d\n%s%s", r.exit_code, r.out.c_str(), r.err.c_str());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<double> v = json_values(
      r.out,
      "len(d['points']), d['model']['inflow_states'], d['model']['fuselage'] == 'off', d['model']['modes_per_dof'][0], "
      "d['omega_R_m_s'], d['weight_N'], d['air']['density_kg_m3'], d['tolerance'], "
      "d['points'][0]['mu'], d['points'][0]['speed_kt'], d['points'][1]['mu'], d['points'][1]['speed_kt'], "
      "d['points'][0]['start'] == 'cold', d['points'][1]['start'] == 'warm', "
      "d['points'][0]['converged'], d['points'][1]['converged'], len(d['points'][0]['residuals']), "
      "d['points'][1]['residual'], max(abs(x) for x in d['points'][1]['residuals']), "
      "all(k in d['points'][0] for k in ['theta0_deg', 'theta1s_deg', 'theta1c_deg', 'theta0_tr_deg', 'pitch_deg', "
      "'roll_deg', 'power_kW', 'thrust_N', 'beta1c_deg', 'beta1s_deg', 'iterations', 'collective_pct', 'pedal_pct', "
      "'periodicity_error_rad', 'trim_s'])");
  ASSERT_EQ(v.size(), 20u);
  EXPECT_EQ(v[0], 2.0);
  EXPECT_EQ(v[1], 15.0);
  EXPECT_EQ(v[2], 1.0);
  EXPECT_EQ(v[3], 2.0);
  EXPECT_NEAR(v[4], kOmegaR, 1e-9);
  EXPECT_NEAR(v[5], kWeight, 1e-6);
  EXPECT_NEAR(v[6], 1.225, 1e-3);  // ISA sea level
  EXPECT_EQ(v[7], 1e-3);
  EXPECT_NEAR(v[8], 0.05, 1e-12);
  EXPECT_NEAR(v[9], 0.05 * kOmegaR / kKnot, 1e-6);
  EXPECT_NEAR(v[10], 0.10, 1e-12);
  EXPECT_NEAR(v[11], 0.10 * kOmegaR / kKnot, 1e-6);
  EXPECT_EQ(v[12], 1.0);
  EXPECT_EQ(v[13], 1.0);
  EXPECT_EQ(v[14], 1.0);
  EXPECT_EQ(v[15], 1.0);
  EXPECT_EQ(v[16], 6.0);
  EXPECT_LT(v[17], 1e-3);
  EXPECT_NEAR(v[18], v[17], 1e-12);  // residual = max |residuals|
  EXPECT_EQ(v[19], 1.0);
}

// --speed-kt 80 is mu = 80 kt / (Omega R) (closed form); --altitude-m replaces the file's altitude: ISA density at
// 1000 m, 1.1117 kg/m^3 (ISO 2533).
TEST(TrimCli, SpeedAndAltitudeOptions) {
  const std::string out = tmp("speed.csv");
  const auto r = run_cli(kFast + "--speed-kt 80 --altitude-m 1000 --out " + out);
  std::printf("exit %d\n%s%s", r.exit_code, r.out.c_str(), r.err.c_str());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Csv c = read_csv(out);
  ASSERT_EQ(c.rows.size(), 1u);
  EXPECT_NEAR(c.num(0, "speed_kt"), 80.0, 1e-4);
  EXPECT_NEAR(c.num(0, "mu"), 80.0 * kKnot / kOmegaR, 1e-6);
  EXPECT_LT(c.num(0, "residual"), 1e-3);
  EXPECT_NE(r.out.find("ISA 1000 m, density 1.11"), std::string::npos);
  std::remove(out.c_str());
}

// Every bad input: exit 2, the message names the option (and for numbers the value and the range), before any trim.
TEST(TrimCli, BadOptionsExitTwoNamingTheOption) {
  const std::string base = "trim --config config/bo105.yaml ";
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {"--speed-kt 250", {"--speed-kt", "[0, 200]", "250"}},
      {"--speed-kt -1", {"--speed-kt", "[0, 200]"}},
      {"--speed-kt abc", {"--speed-kt", "'abc'"}},
      {"--speed-kt nan", {"--speed-kt", "'nan'"}},
      {"--speed-kt 80kt", {"--speed-kt", "'80kt'"}},
      {"--mu 0.6", {"--mu", "[0, 0.5]", "0.6"}},
      {"--mu -0.01", {"--mu", "[0, 0.5]"}},
      {"--sweep-mu 0.3:0.1:0.05", {"--sweep-mu", "A <= B", "A = 0.3 > B = 0.1"}},
      {"--sweep-mu 0:0.3:0", {"--sweep-mu", "(0, 0.5]", "0"}},
      {"--sweep-mu 0:0.3:-0.1", {"--sweep-mu"}},
      {"--sweep-mu 0:0.5:0.001", {"--sweep-mu", "at most 100 points", "501 points"}},
      {"--sweep-mu 0:0.3", {"--sweep-mu", "A:B:STEP"}},
      {"--sweep-mu 0:0.3:0.1:2", {"--sweep-mu", "A:B:STEP"}},
      {"--sweep-mu a:b:c", {"--sweep-mu", "'a'"}},
      {"--sweep-mu 0:0.6:0.1", {"--sweep-mu", "[0, 0.5]", "0.6"}},
      {"--speed-kt 10 --mu 0.1", {"--speed-kt, --mu and --sweep-mu", "exactly one", "got 2"}},
      {"", {"--speed-kt, --mu and --sweep-mu", "exactly one", "got none"}},
      {"--speed-kt 0 --altitude-m 30000", {"--altitude-m", "[-500, 20000]", "30000"}},
      {"--speed-kt 0 --climb-deg 90", {"--climb-deg", "(-90, 90)", "90"}},
      {"--speed-kt 0 --sideslip-deg -95", {"--sideslip-deg", "(-90, 90)"}},
      {"--speed-kt 0 --turn-rate-deg-s 45", {"--turn-rate-deg-s", "[-30, 30]", "45"}},
      {"--speed-kt 0 --max-iterations 0", {"--max-iterations", "[1, 200]"}},
      {"--speed-kt 0 --max-iterations 2.5", {"--max-iterations", "an integer"}},
      {"--speed-kt 0 --json --out x.csv", {"--json and --out", "at most one"}},
      {"--sweep-mu 0:0.1:0.05 --plot x.png", {"--plot", "expected with --out"}},
      {"--speed-kt 0 --out x.csv --plot x.png", {"--plot", "expected with --sweep-mu"}},
      {"--sweep-mu 0.1:0.1:0.05 --out x.csv --plot x.png", {"--sweep-mu", "at least two points with --plot"}},
      {"--speed-kt 0 --fuselage panel", {"--fuselage", "off, direct or neumann", "'panel'"}},
      {"--speed-kt 0 --wake-distortion maybe", {"--wake-distortion", "on or off"}},
      {"--speed-kt 0 --states 20", {"--states"}},
      {"--speed-kt 0 --elements 2", {"--elements", "a whole number in [4, 100]", "2"}},
      {"--speed-kt 0 --modes 11,1,1", {"--modes", "a whole number in [0, 10]", "11"}},
      {"--speed-kt 0 --mesh /no/such.obj", {"--mesh", "no such file"}},
      {"--speed-kt 0 --out /no/such/dir/trim.csv", {"--out", "writable", "/no/such/dir/trim.csv"}},
  };
  for (const auto& [args, needles] : cases) {
    const auto r = run_cli(base + args);
    std::printf("rotorsim %s%s -> exit %d: %s", base.c_str(), args.c_str(), r.exit_code, r.err.c_str());
    EXPECT_EQ(r.exit_code, 2) << args;
    for (const std::string& s : needles) EXPECT_NE(r.err.find(s), std::string::npos) << args << ": expected '" << s << "'";
    EXPECT_EQ(r.err.find("trimming point"), std::string::npos) << args << ": refused after the trim started";
  }
  const auto missing = run_cli("trim --config /no/such/aircraft.yaml --speed-kt 0");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("/no/such/aircraft.yaml"), std::string::npos) << missing.err;
  const auto modes = run_cli(base + "--speed-kt 0 --modes 1,2");  // CLI11 counts the values
  EXPECT_EQ(modes.exit_code, 2);
  EXPECT_NE(modes.err.find("--modes"), std::string::npos) << modes.err;
}

// 200 kt (mu 0.47) is beyond this aircraft (here: no solution nearby at the control limits): exit 2, the message
// carries the condition, the last iterate in % and deg, the six residuals and the solver's reason.
TEST(TrimCli, UnreachableTrimIsExitTwoWithTheResidualsAndTheLastIterate) {
  const auto r = run_cli(kFast + "--speed-kt 200");
  std::printf("exit %d\n%s", r.exit_code, r.err.c_str());
  EXPECT_EQ(r.exit_code, 2);
  for (const char* s : {"not trimmed at V = 102.889 m/s (200 kt)", "Last iterate: collective", "%, longitudinal",
                        "pitch", "residuals (u_dot, v_dot, w_dot over g", "tolerance 0.001", "Solver:"})
    EXPECT_NE(r.err.find(s), std::string::npos) << s;
  EXPECT_TRUE(r.out.empty()) << r.out;  // nothing was trimmed: no table
}

// A trim whose every trial point diverges is exit 3 (the model diverged, not a bad request). The case: a 40 deg climb
// at 100 kt, 33 m/s through the disc at the guess's collective, flown by the rotor with the modes' nominal tension only
// (rotor_model.tension_from_loads: false, a copy of config/bo105.yaml with its file paths made absolute): that rotor
// diverges in the first marches (measured 2026-12-18). The default rotor, with the tension of its loads
// (rotor/tension_stiffening.hpp), finds this climb unreachable instead (exit 2), and no other fast-model trim tried
// diverged (climbs and descents of 40-89 deg at 60-200 kt, sideslip 80-85 deg, a 30 deg/s turn, 20 km altitude).
// Should this rotor trim it or find it unreachable, the test fails on purpose (find another diverging case then).
TEST(TrimCli, DivergenceIsExitThree) {
  const std::string source = ROTORSIM_SOURCE_DIR;
  std::ifstream in(source + "/config/bo105.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string cfg = text.str();
  auto replace = [&cfg](const std::string& from, const std::string& to) {
    const auto at = cfg.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    cfg.replace(at, from.size(), to);
  };
  replace("mesh: ../meshes/", "mesh: " + source + "/meshes/");
  replace("blade_airfoil_file: airfoils/", "blade_airfoil_file: " + source + "/config/airfoils/");
  replace("\n  tension_from_loads: true", "\n  tension_from_loads: false");
  const std::string path = tmp("nominal_tension.yaml");
  std::ofstream(path) << cfg;
  const auto r = run_cli("trim --config '" + path + "' --states 15 --fuselage off --modes 2,1,1 --speed-kt 100 --climb-deg 40");
  std::printf("exit %d\n%s", r.exit_code, r.err.c_str());
  std::remove(path.c_str());
  // A model that trims this fails here on purpose: the divergence path must stay exercised (find another case then).
  ASSERT_EQ(r.exit_code, 3) << "the 40 deg climb at 100 kt no longer diverges: find another diverging case";
  EXPECT_NE(r.err.find("rotorsim: diverged:"), std::string::npos);
  EXPECT_NE(r.err.find("diverged at the initial guess"), std::string::npos);
  EXPECT_NE(r.err.find("not trimmed at V = 51.4444 m/s (100 kt), flight path 40 deg"), std::string::npos);
}

}  // namespace
