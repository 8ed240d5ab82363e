// `rotorsim rotor` as a user runs it: a short prescribed-controls run of config/model_rotor_robin.yaml (its
// JSON parses and holds every field; the numbers that have a closed form match it), the --points and
// --loads-out files, and each bad input refused with exit code 2 and the option named.
#include "cli_runner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

using rotorsim::test::json_values;
using rotorsim::test::run_cli;

namespace {

const std::string kBin = ROTORSIM_BINARY_DIR;
// Few states and revolutions, a loose periodicity tolerance: each run well under a second.
const std::string kShort =
    "rotor --config config/model_rotor_robin.yaml --states 15 --min-revolutions 2 --max-revolutions 8 "
    "--periodicity-tolerance-deg 5 ";

std::string tmp(const std::string& name) { return kBin + "/rotor_cli_" + std::to_string(::getpid()) + "_" + name; }

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::vector<std::string>> csv_rows(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

// Prescribed controls, mu = 0.1, alpha_s = -3 deg: the JSON has every field; the controls and the condition
// come back as given; lambda_freestream = -V sin(alpha_s)/(Omega R) = -mu tan(alpha_s) (BRIEF_S3: alpha_s < 0
// puts the free stream down through the disc); C_T = T/(rho pi R^2 (Omega R)^2) with the ISA sea-level
// density 1.225 kg/m^3 and the file's R and Omega (2113 rpm); power = torque x Omega.
TEST(RotorCli, PrescribedControlsJsonParsesAndHoldsTheFields) {
  const auto r = run_cli(kShort + "--mu 0.1 --shaft-alpha-deg -3 --controls-deg 6,-1,0.5 --json");
  std::printf("exit %d\n%s%s", r.exit_code, r.out.c_str(), r.err.c_str());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<double> v = json_values(
      r.out,
      "d['controls']['theta0_deg'], d['controls']['theta1s_deg'], d['controls']['theta1c_deg'], "
      "d['condition']['mu'], d['condition']['shaft_alpha_deg'], d['condition']['lambda_freestream'], "
      "d['condition']['omega_rad_s'], d['condition']['radius_m'], d['performance']['thrust_N'], "
      "d['performance']['thrust_coefficient'], d['performance']['torque_N_m'], d['performance']['power_W'], "
      "len(d['hub']['force_O_N']), len(d['hub']['moment_O_N_m']), len(d['hub']['moment_body_N_m']), "
      "d['flap']['collective_deg'], d['flap']['cos1_deg'], d['flap']['sin1_deg'], d['lag']['differential_deg'], "
      "d['march']['revolutions'], d['march']['periodicity_error_deg'], d['march']['periodic'], d['trim'] is None, d['states']");
  ASSERT_EQ(v.size(), 24u);
  EXPECT_EQ(v[0], 6.0);
  EXPECT_EQ(v[1], -1.0);
  EXPECT_EQ(v[2], 0.5);
  EXPECT_NEAR(v[3], 0.1, 1e-9);
  EXPECT_EQ(v[4], -3.0);
  const double pi = 3.14159265358979323846;
  EXPECT_NEAR(v[5], -0.1 * std::tan(-3.0 * pi / 180.0), 1e-9);
  EXPECT_GT(v[5], 0.0);
  EXPECT_NEAR(v[6], 2113.0 * 2.0 * pi / 60.0, 1e-4);
  EXPECT_EQ(v[7], 0.8606);
  const double WR = v[6] * v[7];
  std::printf("thrust %.3f N, C_T %.6f; recomputed %.6f\n", v[8], v[9], v[8] / (1.225 * pi * v[7] * v[7] * WR * WR));
  EXPECT_NEAR(v[9], v[8] / (1.225 * pi * v[7] * v[7] * WR * WR), 1e-6 * v[9]);
  EXPECT_NEAR(v[11], v[10] * v[6], 1e-6 * v[11]);
  EXPECT_GT(v[8], 0.0);  // 6 deg collective lifts
  EXPECT_EQ(v[12], 3.0);
  EXPECT_EQ(v[13], 3.0);
  EXPECT_EQ(v[14], 3.0);
  for (int k = 15; k <= 18; ++k) EXPECT_TRUE(std::isfinite(v[static_cast<std::size_t>(k)]));
  EXPECT_GE(v[19], 2.0);
  EXPECT_LT(v[20], 5.0);
  EXPECT_EQ(v[21], 1.0);
  EXPECT_EQ(v[22], 1.0);
  EXPECT_EQ(v[23], 15.0);
}

TEST(RotorCli, SummaryCarriesUnits) {
  const auto r = run_cli(kShort + "--shaft-alpha-deg 0 --controls-deg 5,0,0");
  std::printf("exit %d\n%s", r.exit_code, r.out.c_str());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* s : {"theta0 = 5.0000 deg", "hub force, O axes", " N\n", "N m", "power", " W;", "C_T = ", "beta1c",
                        "zeta1s", "1P periodicity, error", "(periodic)", "mu = 0.00000"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
  EXPECT_NE(r.err.find("marching to 1P-periodic"), std::string::npos);  // progress on stderr
}

// --points: the columns; lambda_induced = wake + fuselage and lambda_total = induced + freestream row by row;
// lambda_freestream = -mu tan(alpha_s) (the tunnel's wind through wind_tunnel_inputs: the sign pin of the
// BRIEF_S3 convention at the rotor's input), constant (std 0); no wake value beyond the tip. --loads-out: one
// revolution of blade 0 per station, harmonics 0..8 for flap, lag, torsion, vibratory marks at 4P and 8P.
TEST(RotorCli, PointsAndLoadsFiles) {
  const std::string pts = tmp("pts.csv"), inflow = tmp("inflow.csv"), loads = tmp("loads.csv");
  std::ofstream(pts) << "r_over_R,psi_deg\n# a comment\n0.3,180\n0.6,0\n0.75,90\n1.1,270\n";
  const auto r = run_cli(kShort + "--mu 0.15 --shaft-alpha-deg -4 --controls-deg 7,-2,0.5 --fuselage direct --points " +
                         pts + " --inflow-out " + inflow + " --loads-out " + loads + " --stations 0.2,0.5");
  std::printf("exit %d\n%s", r.exit_code, r.err.c_str());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = csv_rows(inflow);
  ASSERT_EQ(rows.size(), 5u);
  const std::vector<std::string> header = {"r_over_R", "psi_deg", "lambda_wake", "lambda_fuselage", "lambda_induced",
                                           "lambda_freestream", "lambda_total", "lambda_wake_std", "lambda_fuselage_std",
                                           "lambda_induced_std", "lambda_freestream_std", "lambda_total_std"};
  EXPECT_EQ(rows[0], header);
  const double lambda_f = -0.15 * std::tan(-4.0 * 3.14159265358979323846 / 180.0);
  for (std::size_t i = 1; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), header.size());
    std::vector<double> x;
    for (const auto& c : rows[i]) x.push_back(std::stod(c));
    std::printf("r/R %.2f psi %.0f: wake %.5f fuselage %.5f induced %.5f free %.5f total %.5f\n", x[0], x[1], x[2], x[3],
                x[4], x[5], x[6]);
    EXPECT_NEAR(x[5], lambda_f, 1e-8);
    EXPECT_EQ(x[10], 0.0);
    if (x[0] > 1.0) {
      EXPECT_TRUE(std::isnan(x[2]));
      EXPECT_TRUE(std::isfinite(x[3]));
      continue;
    }
    EXPECT_NEAR(x[4], x[2] + x[3], 1e-8);
    EXPECT_NEAR(x[6], x[4] + x[5], 1e-8);
    EXPECT_GT(x[7], 0.0);  // the wake at a fixed point varies with the blade passage
  }
  const auto lr = csv_rows(loads);
  ASSERT_GT(lr.size(), 10u);
  EXPECT_EQ(lr[0][0], "psi_deg");
  EXPECT_EQ(lr[0].size(), 9u);  // ... and flap_blade_sum_N_m
  const auto hr = csv_rows(tmp("loads_harmonics.csv"));
  ASSERT_FALSE(hr.empty());
  EXPECT_EQ(hr[0], (std::vector<std::string>{"r_over_R", "moment", "harmonic", "amplitude_N_m", "phase_deg", "vibratory"}));
  int vibratory = 0;
  for (std::size_t i = 1; i < hr.size(); ++i) {
    const int k = std::stoi(hr[i][2]);
    EXPECT_EQ(hr[i][5], (k > 0 && k % 4 == 0) ? "1" : "0");
    vibratory += hr[i][5] == "1";
  }
  const std::size_t stations = (hr.size() - 1) / 27;  // 3 moments x harmonics 0..8
  EXPECT_EQ((hr.size() - 1) % 27, 0u);
  EXPECT_EQ(vibratory, static_cast<int>(stations) * 3 * 2);
  // One revolution of blade 0 at 5.07 deg per frame: 71 rows per station.
  EXPECT_EQ(lr.size() - 1, stations * 71);
  for (const auto& f : {pts, inflow, loads, tmp("loads_harmonics.csv")}) std::remove(f.c_str());
}

// Trim to C_T* = 0.006 with zero first-harmonic flapping at mu = 0.2, alpha_s = -4 deg: the reported (final
// re-march) C_T within 0.1 % of the target and beta1c, beta1s within 1e-3 rad (the trim's relative tolerance:
// rotor_trim.hpp scales the flapping by 1 rad); C_T recomputed from the thrust as in the prescribed test.
TEST(RotorCli, TrimToThrustAndZeroFlapping) {
  const auto r = run_cli("rotor --config config/model_rotor_robin.yaml --states 15 --mu 0.2 --shaft-alpha-deg -4 "
                         "--trim-ct 0.006 --json");
  std::printf("exit %d\n%s%s", r.exit_code, r.out.c_str(), r.err.c_str());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto v = json_values(r.out, "d['trim']['converged'], d['trim']['iterations'], d['performance']['thrust_coefficient'], "
                                    "d['flap']['cos1_deg'], d['flap']['sin1_deg'], d['mode'] == 'trim', d['march']['periodic']");
  ASSERT_EQ(v.size(), 7u);
  EXPECT_EQ(v[0], 1.0);
  EXPECT_GE(v[1], 1.0);
  EXPECT_NEAR(v[2], 0.006, 1e-3 * 0.006);
  const double rad_deg = 180.0 / 3.14159265358979323846;
  EXPECT_LT(std::abs(v[3]), 1e-3 * rad_deg);
  EXPECT_LT(std::abs(v[4]), 1e-3 * rad_deg);
  EXPECT_EQ(v[5], 1.0);
  EXPECT_EQ(v[6], 1.0);
  EXPECT_NE(r.err.find("trimming to C_T = 0.006"), std::string::npos);  // progress on stderr
}

// Trim to hub moments given in N m (body axes: roll 5 N m right side down, pitch -3 N m nose down): the
// command converts them to the trim's coefficients; the final hub moments in body axes meet them within
// 1e-3 T* R (the trim's tolerance on a moment: rotor_trim.hpp, s_M = C_T*), T* = C_T* rho pi R^2 (Omega R)^2.
TEST(RotorCli, TrimToHubMomentsInNewtonMetres) {
  const auto r = run_cli("rotor --config config/model_rotor_robin.yaml --states 15 --mu 0.2 --shaft-alpha-deg -4 "
                         "--trim-ct 0.006 --trim-moments 5,-3 --json");
  std::printf("exit %d\n%s", r.exit_code, r.out.c_str());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto v = json_values(r.out, "d['trim']['converged'], *d['hub']['moment_body_N_m'], d['condition']['omega_rad_s'], "
                                    "d['condition']['radius_m']");
  ASSERT_EQ(v.size(), 6u);
  EXPECT_EQ(v[0], 1.0);
  const double pi = 3.14159265358979323846, R = v[5], WR = v[4] * v[5];
  const double tol = 1e-3 * 0.006 * 1.225 * pi * R * R * WR * WR * R;
  std::printf("roll %.4f N m (target 5), pitch %.4f N m (target -3), tolerance %.3f N m\n", v[1], v[2], tol);
  EXPECT_NEAR(v[1], 5.0, tol);
  EXPECT_NEAR(v[2], -3.0, tol);
}

// A thrust beyond stall: the trim gives up within its bounds; exit 2 with the target, the last iterate and the
// residuals named.
TEST(RotorCli, UnreachableThrustIsExitCode2WithTheLastIterate) {
  const auto r = run_cli("rotor --config config/model_rotor_robin.yaml --states 15 --mu 0.1 --shaft-alpha-deg 0 "
                         "--trim-ct 0.029 --max-iterations 3 --max-revolutions 20");
  std::printf("exit %d: %s", r.exit_code, r.err.c_str());
  EXPECT_EQ(r.exit_code, 2);
  for (const char* s : {"target not reached", "C_T = 0.029", "Last iterate theta0 = ", "residuals"})
    EXPECT_NE(r.err.find(s), std::string::npos) << s;
}

TEST(RotorCli, ConfigCheckOfTheRotorFile) {
  const auto r = run_cli("config check --rotor config/model_rotor_robin.yaml");
  std::printf("exit %d; first line: %s\n", r.exit_code, r.out.substr(0, r.out.find('\n')).c_str());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("valid rotor configuration 'model_rotor_robin'"), std::string::npos);
  EXPECT_NE(r.out.find("rotor_model.dt_s"), std::string::npos);
  EXPECT_NE(r.out.find("= 0.0004 s\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("main_rotor.omega_rad_s"), std::string::npos);
}

struct BadRun {
  const char* name;
  std::string args;
  std::string message;  // expected in stderr
};

// The test's name in listings (not the struct's bytes).
void PrintTo(const BadRun& b, std::ostream* os) { *os << b.name; }

class RotorCliBadInput : public ::testing::TestWithParam<BadRun> {};

TEST_P(RotorCliBadInput, ExitCode2AndTheOptionNamed) {
  const BadRun b = GetParam();
  const auto r = run_cli("rotor --config config/model_rotor_robin.yaml " + b.args);
  std::printf("%s: exit %d: %s", b.name, r.exit_code, r.err.c_str());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(b.message), std::string::npos) << r.err;
}

INSTANTIATE_TEST_SUITE_P(
    Options, RotorCliBadInput,
    ::testing::Values(
        BadRun{"mu_nan", "--mu nan --shaft-alpha-deg 0 --controls-deg 6,0,0", "--mu: expected a finite number in [0, 1], got 'nan'"},
        BadRun{"mu_text", "--mu fast --shaft-alpha-deg 0 --controls-deg 6,0,0", "--mu: expected a finite number in [0, 1], got 'fast'"},
        BadRun{"mu_range", "--mu 1.5 --shaft-alpha-deg 0 --controls-deg 6,0,0", "--mu: expected a finite number in [0, 1], got 1.5"},
        BadRun{"mu_and_speed", "--mu 0.1 --speed-m-s 10 --shaft-alpha-deg 0 --controls-deg 6,0,0", "--mu and --speed-m-s"},
        BadRun{"speed_inf", "--speed-m-s inf --shaft-alpha-deg 0 --controls-deg 6,0,0", "--speed-m-s: expected a finite number in [0, 300] m/s, got 'inf'"},
        BadRun{"alpha_range", "--shaft-alpha-deg 95 --controls-deg 6,0,0", "--shaft-alpha-deg: expected a finite number in (-90, 90) deg, got 95"},
        BadRun{"alpha_missing", "--controls-deg 6,0,0", "--shaft-alpha-deg is required"},
        BadRun{"omega_supersonic", "--shaft-alpha-deg 0 --controls-deg 6,0,0 --omega-rad-s 400", "--omega-rad-s: expected a rotor speed in (0, 395.073) rad/s"},
        BadRun{"neither_mode", "--shaft-alpha-deg 0", "--trim-ct and --controls-deg: expected exactly one of them, got neither"},
        BadRun{"both_modes", "--shaft-alpha-deg 0 --trim-ct 0.005 --controls-deg 6,0,0", "got both"},
        BadRun{"controls_count", "--shaft-alpha-deg 0 --controls-deg 6,0", "--controls-deg: expected T0,T1S,T1C in deg (3 comma-separated numbers), got '6,0' (2 values)"},
        BadRun{"controls_range", "--shaft-alpha-deg 0 --controls-deg 6,0,45", "--controls-deg: expected a finite number in [-40, 40] deg, got 45"},
        BadRun{"trim_ct_range", "--shaft-alpha-deg 0 --trim-ct 0.2", "--trim-ct: expected a finite number in (0, 0.03), got 0.2"},
        BadRun{"trim_ct_zero", "--shaft-alpha-deg 0 --trim-ct 0", "--trim-ct: expected a finite number in (0, 0.03), got 0"},
        BadRun{"trim_both_targets", "--shaft-alpha-deg 0 --trim-ct 0.005 --trim-moments 0,0 --trim-flapping 0,0", "--trim-moments and --trim-flapping"},
        BadRun{"flapping_without_trim", "--shaft-alpha-deg 0 --controls-deg 6,0,0 --trim-flapping 0,0", "--trim-flapping: expected only with --trim-ct"},
        BadRun{"flapping_count", "--shaft-alpha-deg 0 --trim-ct 0.005 --trim-flapping 1", "--trim-flapping: expected B1C,B1S"},
        BadRun{"fuselage_choice", "--shaft-alpha-deg 0 --controls-deg 6,0,0 --fuselage panels", "--fuselage: expected one of none | direct | neumann, got 'panels'"},
        BadRun{"states_preset", "--shaft-alpha-deg 0 --controls-deg 6,0,0 --states 20", "--states: expected a Peters-He preset 15, 33, 47, 62 or 96, got '20'"},
        BadRun{"station_inside_hub", "--shaft-alpha-deg 0 --controls-deg 6,0,0 --loads-out x.csv --stations 0.5,0.05", "--stations: expected stations on the blade, r/R in [0.0753544, 1]"},
        BadRun{"station_beyond_tip", "--shaft-alpha-deg 0 --controls-deg 6,0,0 --loads-out x.csv --stations 1.01", "--stations: expected stations on the blade, r/R in [0.0753544, 1] (root offset 0.06485 m to the tip 0.8606 m), got 1.01"},
        BadRun{"stations_alone", "--shaft-alpha-deg 0 --controls-deg 6,0,0 --stations 0.5", "--stations: expected together with --loads-out"},
        BadRun{"points_alone", "--shaft-alpha-deg 0 --controls-deg 6,0,0 --points p.csv", "--points: expected together with --inflow-out"},
        BadRun{"points_missing_file", "--shaft-alpha-deg 0 --controls-deg 6,0,0 --points no_such.csv --inflow-out o.csv", "no_such.csv: CSV file with columns r_over_R,psi_deg: not found"},
        BadRun{"plot_without_output", "--shaft-alpha-deg 0 --controls-deg 6,0,0 --plot p.png", "--plot: expected with --loads-out or --inflow-out"},
        BadRun{"revolutions_not_integer", "--shaft-alpha-deg 0 --controls-deg 6,0,0 --max-revolutions 2.5", "--max-revolutions: expected an integer, got '2.5'"},
        BadRun{"min_revolutions_one", "--shaft-alpha-deg 0 --controls-deg 6,0,0 --min-revolutions 1", "--min-revolutions: expected a finite number in [2, 1000], got 1"},
        BadRun{"revolutions_order", "--shaft-alpha-deg 0 --controls-deg 6,0,0 --min-revolutions 9 --max-revolutions 5", "--min-revolutions: expected at most --max-revolutions = 5, got 9"},
        BadRun{"not_periodic", "--states 15 --shaft-alpha-deg 0 --controls-deg 6,0,0 --min-revolutions 2 --max-revolutions 2",
               "the march did not reach 1P periodicity in"}),
    [](const ::testing::TestParamInfo<BadRun>& p) { return std::string(p.param.name); });

// A points file with a point beyond r/R = 1.2, and with a malformed row: the file and line named.
TEST(RotorCli, BadPointsFileNamesTheLine) {
  const std::string pts = tmp("bad_pts.csv");
  std::ofstream(pts) << "r_over_R,psi_deg\n0.3,180\n1.3,0\n";
  auto r = run_cli("rotor --config config/model_rotor_robin.yaml --shaft-alpha-deg 0 --controls-deg 6,0,0 --points " + pts +
                   " --inflow-out " + tmp("o.csv"));
  std::printf("exit %d: %s", r.exit_code, r.err.c_str());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(pts + ":3: r_over_R: expected a number in [0, 1.2], got 1.3"), std::string::npos) << r.err;
  std::ofstream(pts) << "r_over_R,psi_deg\n0.3;180\n";
  r = run_cli("rotor --config config/model_rotor_robin.yaml --shaft-alpha-deg 0 --controls-deg 6,0,0 --points " + pts +
              " --inflow-out " + tmp("o.csv"));
  std::printf("exit %d: %s", r.exit_code, r.err.c_str());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(pts + ":2: expected two finite numbers 'r_over_R,psi_deg', got '0.3;180'"), std::string::npos) << r.err;
  std::remove(pts.c_str());
}

// A copy of config/model_rotor_robin.yaml with `from` replaced by `to` (its relative paths made absolute).
std::string robin_variant(const std::string& name, const std::string& from, const std::string& to) {
  std::string t = read(std::string(ROTORSIM_SOURCE_DIR) + "/config/model_rotor_robin.yaml");
  auto replace = [&t](const std::string& a, const std::string& b) {
    const auto at = t.find(a);
    EXPECT_NE(at, std::string::npos) << a;
    if (at != std::string::npos) t.replace(at, a.size(), b);
  };
  replace("mesh: ../meshes/robin_900.obj", std::string("mesh: ") + ROTORSIM_SOURCE_DIR + "/meshes/robin_900.obj");
  replace("blade_airfoil_file: airfoils/", std::string("blade_airfoil_file: ") + ROTORSIM_SOURCE_DIR + "/config/airfoils/");
  replace(from, to);
  const std::string cfg = tmp(name);
  std::ofstream(cfg) << t;
  return cfg;
}

// The ROBIN body raised by 0.2 m: the disc plane passes through the pylon; refused at set-up, exit 2.
TEST(RotorCli, BodyMeshCuttingTheDiscIsRefused) {
  const std::string cfg = robin_variant("low_hub.yaml", "z: 0.326508}", "z: 0.126508}");
  const auto r = run_cli("rotor --config " + cfg + " --states 15 --shaft-alpha-deg 0 --controls-deg 6,0,0 --fuselage direct");
  std::printf("exit %d: %s", r.exit_code, r.err.c_str());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("fuselage_mesh: '"), std::string::npos);
  EXPECT_NE(r.err.find("expected a body mesh clear of the rotor disc"), std::string::npos);
  std::remove(cfg.c_str());
}

// The mirror image: the rotor over the ROBIN body moved 0.3 m to starboard, and the rotor turning the other
// way over the body moved 0.3 m to port (the ROBIN mesh is mirror-symmetric, panel/robin.hpp; fuselage on,
// forward flight, cyclic). The body off the centre line makes the fuselage flow asymmetric, so a lookup in
// the wrong azimuth direction would put the body on the wrong side and break the mirror. Seen from the blades (azimuth in the direction of rotation) nothing changes:
// thrust, torque, power and the multi-blade coordinates are equal; in O (x aft, y starboard, z up) the side
// force and the moment about x change sign, the moment about z (the torque reaction) too, the pitch moment
// stays. Tolerance 1e-6 relative to the thrust (the JSON's 10 significant digits; the body is mirror-
// symmetric to round-off).
TEST(RotorCli, ClockwiseRotorOverRobinIsTheMirrorImage) {
  const std::string body = "translation_m: {x: 0.705744, y: 0.0, z: 0.326508}";
  std::string cw = robin_variant("cw0.yaml", "rotation: counterclockwise_from_above", "rotation: clockwise_from_above");
  {
    std::string t = read(cw);
    t.replace(t.find(body), body.size(), "translation_m: {x: 0.705744, y: -0.3, z: 0.326508}");
    cw = tmp("cw.yaml");
    std::ofstream(cw) << t;
    std::remove(tmp("cw0.yaml").c_str());
  }
  const std::string ccw = robin_variant("ccw.yaml", body, "translation_m: {x: 0.705744, y: 0.3, z: 0.326508}");
  const std::string args = " --states 15 --min-revolutions 3 --max-revolutions 6 --periodicity-tolerance-deg 5 --mu 0.2 "
                           "--shaft-alpha-deg -4 --controls-deg 7,-2,1 --fuselage direct --json";
  const auto a = run_cli("rotor --config " + ccw + args), b = run_cli("rotor --config " + cw + args);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const std::string expr =
      "d['performance']['thrust_N'], d['performance']['torque_N_m'], d['performance']['power_W'], "
      "*d['hub']['force_O_N'], *d['hub']['moment_O_N_m'], d['flap']['collective_deg'], d['flap']['cos1_deg'], "
      "d['flap']['sin1_deg'], d['lag']['cos1_deg'], d['lag']['sin1_deg']";
  const std::vector<double> p = json_values(a.out, expr), q = json_values(b.out, expr);
  ASSERT_EQ(p.size(), 14u);
  ASSERT_EQ(q.size(), 14u);
  const double sign[14] = {1, 1, 1, 1, -1, 1, -1, 1, -1, 1, 1, 1, 1, 1};
  const double tol = 1e-6;
  for (std::size_t k = 0; k < 14; ++k) {
    const double scale = k < 9 ? std::abs(p[k < 3 ? k : (k < 6 ? 0 : 1)]) : 1.0;  // forces by thrust, moments by torque, angles in deg
    std::printf("  [%zu] ccw %.9g  cw %.9g  (sign %+g)\n", k, p[k], q[k], sign[k]);
    EXPECT_NEAR(q[k], sign[k] * p[k], tol * std::max(scale, 1.0)) << k;
  }
  std::remove(cw.c_str());
  std::remove(ccw.c_str());
}

}  // namespace
