// `rotorsim derivs` as a user runs it, on config/bo105.yaml with a FAST model (15 inflow states, fuselage flow off,
// modes 2,1,1: a trim and 20 perturbation marches in about 3 s): the JSON document's keys (every derivative by name,
// A, B, A8, B8, eigenvalues), the assembly of A8 against closed forms of the JSON's own trim (X_q - Xq = -w0,
// Z_q - Zq = u0, X_Theta = -g cos Theta0, the Euler rows), the control senses (M_theta1s = -B[M][longitudinal] for a
// rigging whose + % is nose-down), the modes' times against ln 2 / |Re|, --threads 2 giving the same numbers as 1,
// the CSV, --table1 with the paper's numbers, and every bad option refused with exit code 2 naming it.
#include "cli_runner.hpp"
#include "rotorsim/analysis/aircraft_trim.hpp"
#include "rotorsim/analysis/derivatives.hpp"
#include "rotorsim/config/aircraft_config.hpp"
#include "rotorsim/config/aircraft_options.hpp"
#include "rotorsim/math/units.hpp"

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
const std::string kFast = "derivs --config config/bo105.yaml --speed-kt 80 --states 15 --fuselage off --modes 2,1,1 ";
constexpr double kG = 9.80665, kPi = 3.14159265358979323846;

std::string tmp(const std::string& name) { return kBin + "/derivs_cli_" + std::to_string(::getpid()) + "_" + name; }


const rotorsim::test::CliResult& fast_json() {
  static const rotorsim::test::CliResult r = run_cli(kFast + "--json");
  return r;
}

TEST(DerivsCli, JsonHoldsEveryDerivativeByNameAndTheSystem) {
  const auto& r = fast_json();
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Progress: one line per perturbation march on stderr.
  EXPECT_NE(r.err.find("20/20 pedal-"), std::string::npos) << r.err;
  // 36 stability + 24 control derivatives, each a finite number; the Table 1 names among them.
  const std::string names =
      "['X','Y','Z','L','M','N'][i] + c for i in range(6) for c in ['u','v','w','p','q','r']";
  const auto all = json_values(r.out, "len([k for k in d['derivatives']]), sum(1 for n in [" + names +
                                          "] if n in d['derivatives']), sum(1 for r in 'XYZLMN' for c in "
                                          "['theta0','theta1s','theta1c','theta0tr'] if r + '_' + c in d['derivatives'])");
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all[0], 60.0);
  EXPECT_EQ(all[1], 36.0);
  EXPECT_EQ(all[2], 24.0);
  const auto shapes = json_values(r.out, "len(d['A']), len(d['A'][0]), len(d['B']), len(d['B'][0]), len(d['A8']), "
                                         "len(d['A8'][0]), len(d['B8']), len(d['eigenvalues']), "
                                         "all(isinstance(v, (int, float)) for v in d['derivatives'].values())");
  ASSERT_EQ(shapes.size(), 9u);
  EXPECT_EQ(shapes[0], 6.0);
  EXPECT_EQ(shapes[1], 6.0);
  EXPECT_EQ(shapes[2], 6.0);
  EXPECT_EQ(shapes[3], 4.0);
  EXPECT_EQ(shapes[4], 8.0);
  EXPECT_EQ(shapes[5], 8.0);
  EXPECT_EQ(shapes[6], 8.0);
  EXPECT_GE(shapes[7], 4.0);  // 8 eigenvalues, a complex pair listed once
  EXPECT_EQ(shapes[8], 1.0);
}

TEST(DerivsCli, SystemAssembledAsTheClosedForms) {
  const auto& r = fast_json();
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto v = json_values(
      r.out,
      "d['trim']['u_m_s'], d['trim']['w_m_s'], d['trim']['pitch_deg'], d['trim']['roll_deg'], "
      "d['A8'][0][4] - d['derivatives']['Xq'], d['A8'][2][4] - d['derivatives']['Zq'], d['A8'][0][7], d['A8'][1][6], "
      "d['A8'][6][3], d['A8'][7][4], d['A8'][0][0] - d['derivatives']['Xu'], "
      "d['derivatives']['M_theta1s'], d['B'][4][1], d['derivatives']['L_theta1c'], d['B'][3][2], "
      "d['derivatives']['Z_theta0'], d['B'][2][0], d['condition']['mu']");
  ASSERT_EQ(v.size(), 18u);
  const double u0 = v[0], w0 = v[1], theta = v[2] * kPi / 180.0, phi = v[3] * kPi / 180.0;
  std::printf("trim u0 %.4f m/s, w0 %.4f m/s, Theta %.4f deg, Phi %.4f deg; A8 X_q - Xq = %.6f (expected -w0 = %.6f), "
              "Z_q - Zq = %.6f (expected u0)\n", u0, w0, v[2], v[3], v[4], -w0, v[5]);
  // Eq 39 u_dot = -(w q - v r) + ...: the kinematic part of X_q is -w0; eq 41: of Z_q, +u0 (JSON's 10 digits).
  EXPECT_NEAR(v[4], -w0, 1e-6);
  EXPECT_NEAR(v[5], u0, 1e-6);
  EXPECT_NEAR(v[6], -kG * std::cos(theta), 1e-6);                  // X_Theta
  EXPECT_NEAR(v[7], kG * std::cos(theta) * std::cos(phi), 1e-6);   // Y_Phi
  EXPECT_EQ(v[8], 1.0);                                            // Phi_dot = p + ...
  EXPECT_NEAR(v[9], std::cos(phi), 1e-9);                          // Theta_dot = q cos Phi - ...
  EXPECT_NEAR(v[10], 0.0, 1e-9);                                   // X_u has no kinematic part at r = q = 0
  // config/bo105.yaml: longitudinal 100 % = theta1s -11 deg (nose down): M_theta1s is per % of aft stick = -B;
  // lateral 100 % = right stick (theta1c -7 deg): L_theta1c = +B; the collective the same sense.
  EXPECT_EQ(v[11], -v[12]);
  EXPECT_EQ(v[13], v[14]);
  EXPECT_EQ(v[15], v[16]);
  // Table 1's on-axis signs follow (the rigging's senses, docs/trim_cli.md): nose up, roll right, thrust up.
  EXPECT_GT(v[11], 0.0);
  EXPECT_GT(v[13], 0.0);
  EXPECT_LT(v[15], 0.0);
  // mu = V / (Omega R) = 80 kt * 0.514444 / (44.4 * 4.91).
  EXPECT_NEAR(v[17], 80.0 * 0.514444 / (44.4 * 4.91), 1e-9);
  // Each mode: the time to half (or double) amplitude is ln 2 / |Re|, the period 2 pi / Im.
  const auto m = json_values(r.out, "' '.join('%r %r %r %r %r' % (e['re'], e['im'], e['time_to_half_s'] or 0, "
                                    "e['time_to_double_s'] or 0, e['period_s'] or 0) for e in d['eigenvalues'])");
  ASSERT_EQ(m.size() % 5, 0u);
  for (std::size_t i = 0; i < m.size(); i += 5) {
    const double re = m[i], im = m[i + 1];
    if (re < 0) { EXPECT_NEAR(m[i + 2], std::log(2.0) / -re, 1e-6 * m[i + 2]); }
    if (re > 0) { EXPECT_NEAR(m[i + 3], std::log(2.0) / re, 1e-6 * m[i + 3]); }
    if (im > 0) { EXPECT_NEAR(m[i + 4], 2.0 * kPi / im, 1e-6 * m[i + 4]); }
  }
}

TEST(DerivsCli, ThreadsGiveTheSameDerivatives) {
  const auto& one = fast_json();
  const auto two = run_cli(kFast + "--json --threads 2");
  ASSERT_EQ(two.exit_code, 0) << two.err;
  const std::string expr = "' '.join(repr(v) for v in list(d['derivatives'].values()) + sum(d['A8'], []))";
  const auto a = json_values(one.out, expr), b = json_values(two.out, expr);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.size(), 124u);
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]) << "entry " << i;
}

TEST(DerivsCli, CsvAndTable1) {
  const std::string csv = tmp("d.csv");
  const auto r = run_cli(kFast + "--out '" + csv + "' --table1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(csv);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line, "name,value,unit,unprimed,fuselage");
  std::map<std::string, std::string> rows;
  int n = 0;
  while (std::getline(in, line)) {
    rows[line.substr(0, line.find(','))] = line;
    ++n;
  }
  EXPECT_GE(n, 60 + 64 + 24 + 8);
  EXPECT_NE(rows.count("Xu"), 0u);
  EXPECT_NE(rows["Mu"].find("rad/(m s)"), std::string::npos) << rows["Mu"];
  EXPECT_NE(rows["Z_theta0"].find("m/(s^2 %)"), std::string::npos) << rows["Z_theta0"];
  EXPECT_NE(rows.count("A8_7_7"), 0u);
  std::remove(csv.c_str());
  // Table 1: the 19 rows beside the paper's (tests/data/table1_bo105.csv): Xu's Sim.(nf) -0.0301, AFDD -0.0380;
  // the second run is the fuselage-interaction one (direct).
  EXPECT_NE(r.out.find("nf = fuselage off, wf = fuselage direct"), std::string::npos) << r.out;
  for (const char* name : {"Xu ", "Yv ", "Zw ", "Mu ", "Mw ", "Lv ", "Lw ", "Mq ", "Lp ", "Mp ", "Lq ", "Nr ", "Lr ", "Np ",
                           "Z_theta0 ", "M_theta1s ", "L_theta1c ", "M_theta1c ", "L_theta1s "})
    EXPECT_NE(r.out.find(std::string("\n  ") + name), std::string::npos) << name;
  EXPECT_NE(r.out.find("-0.0301"), std::string::npos);
  EXPECT_NE(r.out.find("-0.0380"), std::string::npos);
  EXPECT_NE(r.out.find("inside the AFDD-DLR-NAE range"), std::string::npos);
}

// rotorsim derivs refreshes the wake's skew matrix every frame (analysis/derivatives.hpp says why). Second method:
// the library's derivatives of the same fast model (the CLI's switches, whole frames per revolution, 80 kt at sea
// level), trimmed and differenced here with skew_refresh_tolerance 0: the CLI's JSON matches them to its printed
// digits (1e-7 relative). Printed beside them, the real-time tolerance's numbers (the config's 5e-3), which differ by
// far more: L_w 0.108 against 0.171 /(m s) when this was written, so the test fails if the CLI stops refreshing.
TEST(DerivsCli, TheWakesSkewMatrixIsRefreshedEveryFrame) {
  const auto& r = fast_json();
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("the wake's skew matrix refreshed every frame"), std::string::npos) << r.err;
  const auto cli = json_values(r.out, "d['derivatives']['Lw'], d['derivatives']['Mu'], d['derivatives']['Lu']");
  ASSERT_EQ(cli.size(), 3u);
  const auto library = [](double tolerance) {
    rotorsim::config::AircraftSwitches s;
    s.fuselage = "off";
    s.inflow_states = 15;
    s.modes_per_dof = std::array<int, 3>{2, 1, 1};
    rotorsim::aircraft::AircraftOptions o =
        rotorsim::config::build_aircraft_options(rotorsim::config::load_aircraft_config(std::string(ROTORSIM_SOURCE_DIR) + "/config/bo105.yaml"), s)
            .options;
    rotorsim::rotor::RotorOptions& mr = o.main_rotor;
    mr.dt_s = 2.0 * kPi / (mr.omega_rad_s * std::round(2.0 * kPi / (mr.omega_rad_s * mr.dt_s)));
    if (tolerance >= 0.0) mr.peters_he.skew_refresh_tolerance = tolerance;
    const rotorsim::aircraft::AircraftModel model(o);
    rotorsim::analysis::FlightCondition c;
    c.airspeed_m_s = 80.0 * 0.514444;
    rotorsim::aircraft::AircraftState st =
        rotorsim::aircraft::make_aircraft_state(model, rotorsim::analysis::trim_body_state(c, 0.0, 0.0));
    rotorsim::aircraft::AircraftWorkspace ws(model);
    const rotorsim::analysis::AircraftTrimResult trim = rotorsim::analysis::trim_aircraft(model, c, {}, {}, st, ws);
    const rotorsim::analysis::FlightDerivatives d = rotorsim::analysis::aircraft_derivatives(model, trim, st, {});
    return std::array<double, 3>{d.stability(3, 2), d.stability(4, 0), d.stability(3, 0)};  // L'w, M_u, L'u
  };
  const std::array<double, 3> every = library(0.0), real_time = library(-1.0);
  const char* names[3] = {"L_w", "M_u", "L_u"};
  for (std::size_t k = 0; k < 3; ++k) {
    std::printf("%s: CLI %.7g, library with the skew refreshed every frame %.7g (tol 1e-7 relative), with the real-time "
                "tolerance %.7g\n", names[k], cli[k], every[k], real_time[k]);
    EXPECT_NEAR(cli[k], every[k], 1e-7 * std::abs(every[k]) + 1e-12) << names[k];
  }
  EXPECT_GT(std::abs(every[0] - real_time[0]), 0.1 * std::abs(every[0])) << "L_w: the refresh no longer matters here";
}

// --oscillation-rad-s: the JSON's "oscillation" object holds all 60 derivatives in phase and in quadrature, named and
// signed as "derivatives"; at 0.25 rad/s the in-phase parts are the quasi-static ones (the library's second-method
// validation, tests/analysis/test_oscillation_derivatives_validation.cpp, on this fast model: within 2 % of the
// largest of each row), and the text output prints the table.
TEST(DerivsCli, ForcedOscillationInPhaseAndQuadratureByName) {
  const auto r = run_cli(kFast + "--oscillation-rad-s 0.25 --threads 2 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("forced oscillation at 0.25 rad/s"), std::string::npos) << r.err;
  const auto v = json_values(r.out, "len(d['oscillation']['in_phase']), len(d['oscillation']['quadrature']), "
                                    "d['oscillation']['frequency_rad_s'], "
                                    "max(abs(d['oscillation']['in_phase'][k] - d['derivatives'][k]) / max(abs(d['derivatives'][j]) "
                                    "for j in d['derivatives'] if j[0] == k[0] and (('_' in j) == ('_' in k))) "
                                    "for k in d['derivatives'])");
  ASSERT_EQ(v.size(), 4u);
  EXPECT_EQ(std::vector<double>(v.begin(), v.begin() + 3), (std::vector<double>{60.0, 60.0, 0.25}));  // names, frequency
  std::printf("forced oscillation at 0.25 rad/s vs the quasi-static derivatives (fast model): largest difference %.2e of its "
              "row's largest (tol 2e-2)\n", v[3]);
  EXPECT_LT(v[3], 2e-2);
  const std::string csv = tmp("oscillation.csv");
  const auto text = run_cli(kFast + "--oscillation-rad-s 2 --threads 2 --out " + csv);
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("forced oscillation at 2 rad/s"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("L_theta1s"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("lag_ms"), std::string::npos) << text.out;
  std::ifstream in(csv);
  int rows = 0;
  for (std::string line; std::getline(in, line);) rows += line.rfind("in_phase_", 0) == 0 || line.rfind("quadrature_", 0) == 0;
  EXPECT_EQ(rows, 120) << "60 in phase and 60 in quadrature";
  std::remove(csv.c_str());
}

TEST(DerivsCli, BadOptionsExit2NamingThem) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"derivs --config config/bo105.yaml --speed-kt abc", "--speed-kt"},
      {"derivs --config config/bo105.yaml --speed-kt 250", "--speed-kt"},
      {"derivs --config config/bo105.yaml --speed-kt nan", "--speed-kt"},
      {kFast + "--step-scale 0", "--step-scale"},
      {kFast + "--step-scale 1e400", "--step-scale"},
      {kFast + "--threads 1.5", "--threads"},
      {kFast + "--threads 21", "--threads"},
      {kFast + "--altitude-m 30000", "--altitude-m"},
      {kFast + "--json --out x.csv", "--json and --out"},
      {kFast + "--table1-file x.csv", "--table1-file"},
      {kFast + "--table1 --table1-file /nonexistent/t1.csv", "--table1-file"},
      {kFast + "--out /nonexistent/dir/d.csv", "--out"},
      {kFast + "--oscillation-rad-s 0", "--oscillation-rad-s"},
      {kFast + "--oscillation-rad-s 25", "--oscillation-rad-s"},
      {kFast + "--oscillation-rad-s inf", "--oscillation-rad-s"},
      {"derivs --config config/bo105.yaml --speed-kt 80 --fuselage bogus", "fuselage"},
  };
  for (const auto& [args, needle] : cases) {
    const auto r = run_cli(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << args << "\n" << r.err;
  }
  const auto missing = run_cli("derivs --config config/bo105.yaml");
  EXPECT_EQ(missing.exit_code, 2) << missing.err;
  EXPECT_NE(missing.err.find("--speed-kt"), std::string::npos) << missing.err;
}

}  // namespace
