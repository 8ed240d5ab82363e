// `rotorsim fly` as a user runs it (docs/fly_cli.md), on a FAST model (15 inflow states, fuselage flow off, modes
// 2,1,1: a trim well under a second): the trajectory's columns and units; the blade angles against the % columns by
// the rigging of config/bo105.yaml (by hand); a schedule step and ramp read back from the CSV at the asked time and
// size; the trimmed start holds; a divergence is flushed and dumped; every bad schedule row exits 2 naming
// file:line, every bad option exits 2 naming the option.
#include "cli_runner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

using rotorsim::test::run_cli;

namespace {

const std::string kBin = ROTORSIM_BINARY_DIR;
const std::string kFast = "fly --config config/bo105.yaml --states 15 --fuselage off --modes 2,1,1 ";
constexpr double kPi = 3.14159265358979323846;

std::string tmp(const std::string& name) { return kBin + "/fly_cli_" + std::to_string(::getpid()) + "_" + name; }

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string write(const std::string& name, const std::string& text) {
  const std::string path = tmp(name);
  std::ofstream(path) << text;
  return path;
}

using Csv = rotorsim::test::ColumnCsv;
Csv read_csv(const std::string& path) { return rotorsim::test::read_column_csv(path); }

std::size_t index_at(const Csv& c, double t_s) {
  const std::vector<double>& t = c["time_s"];
  for (std::size_t i = 0; i < t.size(); ++i)
    if (std::abs(t[i] - t_s) < 1e-9) return i;
  ADD_FAILURE() << "no row at t = " << t_s;
  return 0;
}

// The columns, each with its unit (docs/fly_cli.md); lambda_mean is a ratio (over Omega R, no unit).
TEST(FlyCli, ColumnsCarryTheirUnitsAndTheAnglesFollowTheRigging) {
  const std::string out = tmp("columns.csv");
  const auto r = run_cli(kFast + "--speed-kt 40 --duration 0.3 --out '" + out + "'");
  std::printf("%s%s", r.out.c_str(), r.err.c_str());
  ASSERT_EQ(r.exit_code, 0);
  const Csv c = read_csv(out);
  const std::vector<std::string> expected = {
      "time_s", "north_m", "east_m", "down_m", "u_m_s", "v_m_s", "w_m_s", "phi_rad", "theta_rad", "psi_rad", "p_rad_s",
      "q_rad_s", "r_rad_s", "collective_pct", "longitudinal_pct", "lateral_pct", "pedal_pct", "theta0_deg", "theta1s_deg",
      "theta1c_deg", "theta0_tr_deg", "thrust_N", "torque_N_m", "power_kW", "beta0_deg", "beta1c_deg", "beta1s_deg",
      "betad_deg", "zeta0_deg", "zeta1c_deg", "zeta1s_deg", "zetad_deg", "lambda_mean", "tail_thrust_N",
      "tail_torque_N_m", "tail_power_kW"};
  EXPECT_EQ(c.header, expected);
  const std::vector<std::string> units = {"_s", "_m", "_m_s", "_rad", "_rad_s", "_pct", "_deg", "_N", "_N_m", "_kW"};
  for (const std::string& h : c.header) {
    const bool has_unit = std::any_of(units.begin(), units.end(), [&](const std::string& u) {
      return h.size() > u.size() && h.compare(h.size() - u.size(), u.size(), u) == 0;
    });
    EXPECT_TRUE(has_unit || h == "lambda_mean") << h;
  }
  // 0.3 s at the default 100 Hz: rows at 0, 0.01, ..., 0.3 (31), every value finite.
  std::printf("rows %zu (expected 31 at 100 Hz over 0.3 s), all finite: %s\n", c.rows, c.all_finite ? "yes" : "NO");
  EXPECT_EQ(c.rows, 31u);
  EXPECT_TRUE(c.all_finite);
  for (std::size_t i = 0; i < c.rows; ++i) EXPECT_NEAR(c["time_s"][i], 0.01 * static_cast<double>(i), 1e-9);
  // The rigging of config/bo105.yaml (controls:): collective 0..19.6 deg, longitudinal 7.75..-7.75, lateral 5..-5, pedal
  // -8..22 deg over 0..100 %; theta = at_0 + (at_100 - at_0) pct / 100. Written with 10 digits: 1e-6 deg.
  double worst = 0.0;
  for (std::size_t i = 0; i < c.rows; ++i) {
    worst = std::max({worst, std::abs(c["theta0_deg"][i] - 19.6 * c["collective_pct"][i] / 100.0),
                      std::abs(c["theta1s_deg"][i] - (7.75 - 15.5 * c["longitudinal_pct"][i] / 100.0)),
                      std::abs(c["theta1c_deg"][i] - (5.0 - 10.0 * c["lateral_pct"][i] / 100.0)),
                      std::abs(c["theta0_tr_deg"][i] - (-8.0 + 30.0 * c["pedal_pct"][i] / 100.0))});
  }
  std::printf("blade angles against the rigging by hand: worst error %.2e deg (tol 1e-6)\n", worst);
  EXPECT_LT(worst, 1e-6);
  // Level flight at 40 kt, Psi = 0: the aircraft moves north at about 20.6 m/s (40 kt = 20.58 m/s).
  const double north_rate = (c["north_m"].back() - c["north_m"].front()) / 0.3;
  std::printf("north speed %.3f m/s (40 kt = 20.578 m/s, tol 0.1); thrust %.0f N, power %.1f kW\n", north_rate,
              c["thrust_N"][0], c["power_kW"][0]);
  EXPECT_NEAR(north_rate, 40.0 * 1852.0 / 3600.0, 0.1);
  std::remove(out.c_str());
}

// A step of +1 % lateral at 0.1 s and a ramp of collective 0 -> +2 % between 0.2 and 0.3 s (then held), written at
// every frame (500 Hz): read back, the lateral moves by exactly 1 % at the 0.1 s row and not before, theta1c by
// 1 % of its 5..-5 deg range (-0.10 deg); the collective is +1 % at the ramp's midpoint 0.25 s and +2 % after 0.3 s.
TEST(FlyCli, AScheduleStepAndRampMoveTheControlsByTheAskedPercentAtTheAskedTime) {
  const std::string sched = write("step.csv",
                                  "# lateral step, collective ramp\n"
                                  "time_s,control,pct_from_trim\n"
                                  "0.1,lateral,1\n"
                                  "0.2,collective,0\n"
                                  "0.3,collective,2\n");
  const std::string out = tmp("step_out.csv");
  const auto r = run_cli(kFast + "--speed-kt 0 --duration 0.4 --output-rate-Hz 500 --inputs '" + sched + "' --out '" + out + "'");
  std::printf("%s%s", r.out.c_str(), r.err.c_str());
  ASSERT_EQ(r.exit_code, 0);
  const Csv c = read_csv(out);
  ASSERT_EQ(c.rows, 201u);
  const double lat0 = c["lateral_pct"][0], col0 = c["collective_pct"][0], t1c0 = c["theta1c_deg"][0];
  const std::size_t before = index_at(c, 0.098), at = index_at(c, 0.1), mid = index_at(c, 0.25), end = index_at(c, 0.3),
                    last = c.rows - 1;
  std::printf("lateral: %.8f %% at 0.098 s, %.8f %% at 0.100 s (trim %.8f, +1 asked); theta1c %+.8f deg at the step "
              "(-0.10 asked)\n", c["lateral_pct"][before], c["lateral_pct"][at], lat0, c["theta1c_deg"][at] - t1c0);
  std::printf("collective: %+.8f %% at 0.25 s (+1 asked), %+.8f %% at 0.3 s and %+.8f %% at 0.4 s (+2 asked)\n",
              c["collective_pct"][mid] - col0, c["collective_pct"][end] - col0, c["collective_pct"][last] - col0);
  EXPECT_NEAR(c["lateral_pct"][before], lat0, 1e-9);
  EXPECT_NEAR(c["lateral_pct"][at] - lat0, 1.0, 1e-6);
  EXPECT_NEAR(c["lateral_pct"][last] - lat0, 1.0, 1e-6);
  EXPECT_NEAR(c["theta1c_deg"][at] - t1c0, -0.10, 1e-6);
  EXPECT_NEAR(c["collective_pct"][index_at(c, 0.2)], col0, 1e-9);
  EXPECT_NEAR(c["collective_pct"][mid] - col0, 1.0, 1e-6);
  EXPECT_NEAR(c["collective_pct"][end] - col0, 2.0, 1e-6);
  EXPECT_NEAR(c["collective_pct"][last] - col0, 2.0, 1e-6);
  EXPECT_NEAR(c["longitudinal_pct"][last], c["longitudinal_pct"][0], 1e-12);
  EXPECT_NEAR(c["pedal_pct"][last], c["pedal_pct"][0], 1e-12);
  // The step's effect, by the sign of the flap response: right stick is theta1c < 0, the blades pitched down over the
  // tail (psi = 0, from aft with the rotation, counter-clockwise from above) and up over the nose; the flap follows
  // about 90 deg later, down over the starboard side (psi = 90 deg), so the disc and the thrust tilt to starboard
  // and the aircraft rolls RIGHT (p > 0) within 0.1 s (config/bo105.yaml `controls:`).
  const double p_after = c["p_rad_s"][index_at(c, 0.2)] * 180.0 / kPi;
  std::printf("roll rate 0.1 s after the +1 %% lateral (-0.10 deg theta1c) step: %+.4f deg/s (expected > 0: roll to "
              "starboard)\n", p_after);
  EXPECT_GT(p_after, 0.0);
  std::remove(sched.c_str());
  std::remove(out.c_str());
}

// Started from the trim with the controls held, the free aircraft keeps its rates within the 0.5 deg/s (item
// 7's equilibrium criterion) for the first 0.2 s, in hover and at 80 kt, and its velocity within 0.1 m/s (the trim's
// 1e-3 g gives 2 mm/s over 0.2 s; the rest is the 4/rev ripple of the hub loads, which the trim does not remove:
// measured 0.23 deg/s peak in roll at 80 kt, 0.004 deg/s in hover).
TEST(FlyCli, TheTrimmedStartHolds) {
  for (const int kt : {0, 80}) {
    const std::string out = tmp("hold.csv");
    const auto r = run_cli(kFast + "--speed-kt " + std::to_string(kt) + " --duration 0.2 --output-rate-Hz 500 --out '" + out + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const Csv c = read_csv(out);
    ASSERT_EQ(c.rows, 101u);
    double rate = 0.0, dv = 0.0;
    for (std::size_t i = 0; i < c.rows; ++i) {
      for (const char* k : {"p_rad_s", "q_rad_s", "r_rad_s"}) rate = std::max(rate, std::abs(c[k][i] - c[k][0]));
      for (const char* k : {"u_m_s", "v_m_s", "w_m_s"}) dv = std::max(dv, std::abs(c[k][i] - c[k][0]));
    }
    std::printf("%d kt, 0.2 s from the trim: largest rate change %.4f deg/s (tol 0.5), velocity change %.5f m/s (tol 0.1)\n",
                kt, rate * 180.0 / kPi, dv);
    EXPECT_LT(rate * 180.0 / kPi, 0.5);
    EXPECT_LT(dv, 0.1);
    std::remove(out.c_str());
  }
}

// A violent manoeuvre at 150 kt (+37 % longitudinal, +36 % collective and -45 % lateral at 0.1 s: each stick near
// the end of its travel from the trim's 60.6 %, 63.7 %, 49.2 %) tumbles the aircraft until the rotor's loads go
// non-finite (measured 2026-12-18: at t = 4.80 s). The collective was +37 % until the rotor's wake reached the
// fuselage's loads (aircraft/fuselage_wake.hpp): the trim's collective rose from 62.5 to 63.7 %, and +37 % left the
// travel. Before: -60 % longitudinal with -40 % collective (non-finite at
// 1.39 s), ridden out since the modes feel the tension of the loads (rotor/tension_stiffening.hpp; so were +37 % / -40 %,
// -60 % / +30 %, +37 % / +37 % and four more tried at 150 kt); +37 % / -40 % before the blade inside the cut-out
// carried its inertia in eq 80 (rotor/root_inertia.hpp); +38 % and, at 120 kt, +40 % / -25 % before that. The
// run exits 3, the rows before the divergence are in the CSV (all finite), the dump names the frame, the last good
// state and the inputs. Should a later model ride it out, the test fails on purpose (find a harder manoeuvre then).
TEST(FlyCli, ADivergenceIsFlushedAndDumped) {
  const std::string sched = write("tumble.csv", "time_s,control,pct_from_trim\n0.1,longitudinal,37\n0.1,collective,36\n"
                                                "0.1,lateral,-45\n");
  const std::string out = tmp("tumble.csv_out.csv"), dump = tmp("tumble.csv_out_divergence.txt");
  const auto r = run_cli(kFast + "--speed-kt 150 --duration 10 --inputs '" + sched + "' --out '" + out + "'");
  const auto last_line = r.err.rfind("rotorsim:");
  std::printf("exit %d; %s\n", r.exit_code, last_line == std::string::npos ? r.err.c_str() : r.err.substr(last_line).c_str());
  // A model that rides this manoeuvre out fails here on purpose: the divergence path must stay exercised (find a
  // harder manoeuvre then).
  ASSERT_EQ(r.exit_code, 3) << "the manoeuvre no longer diverges: the divergence path is not exercised";
  EXPECT_NE(r.err.find("diverged at t = "), std::string::npos);
  EXPECT_NE(r.err.find(dump), std::string::npos);
  const Csv c = read_csv(out);
  std::printf("rows flushed: %zu, last at t = %.3f s, all finite: %s\n", c.rows, c.rows ? c["time_s"].back() : -1.0,
              c.all_finite ? "yes" : "NO");
  EXPECT_GT(c.rows, 10u);
  EXPECT_TRUE(c.all_finite);
  const std::string d = read(dump);
  for (const char* s : {"DIVERGED at frame", "last good state", "the last 50 frames", "longitudinal, +37 %", "trim at 150 kt"})
    EXPECT_NE(d.find(s), std::string::npos) << s;
  std::remove(sched.c_str());
  std::remove(out.c_str());
  std::remove(dump.c_str());
}

// Each bad schedule: exit 2, the message names file:line (and the field). The last two pass the parser and are
// refused once the trim is known (the control would leave [0, 100] % of travel), naming the row.
TEST(FlyCli, BadScheduleRowsExitTwoNamingFileAndLine) {
  struct Case {
    const char* text;
    int line;
    const char* says;
  };
  const Case cases[] = {
      {"time,control,pct\n0.1,lateral,1\n", 1, "expected the header"},
      {"time_s,control,pct_from_trim\n0.1,lateral\n", 2, "expected three fields"},
      {"time_s,control,pct_from_trim\n0.1,lateral,1,2\n", 2, "expected three fields"},
      {"time_s,control,pct_from_trim\n0.1x,lateral,1\n", 2, "time_s"},
      {"time_s,control,pct_from_trim\n-0.1,lateral,1\n", 2, "time_s"},
      {"time_s,control,pct_from_trim\nnan,lateral,1\n", 2, "time_s"},
      {"time_s,control,pct_from_trim\n700,lateral,1\n", 2, "time_s"},
      {"time_s,control,pct_from_trim\n0.1,roll,1\n", 2, "control"},
      {"time_s,control,pct_from_trim\n0.1,lateral,\n", 2, "pct_from_trim"},
      {"time_s,control,pct_from_trim\n0.1,lateral,inf\n", 2, "pct_from_trim"},
      {"time_s,control,pct_from_trim\n0.1,lateral,150\n", 2, "pct_from_trim"},
      {"time_s,control,pct_from_trim\n# c\n0.5,pedal,1\n0.2,collective,1\n0.3,pedal,2\n", 5, "in time order"},
      {"time_s,control,pct_from_trim\n0.1,pedal,1\n0.1,pedal,2\n0.1,pedal,3\n", 4, "at most two rows"},
      {"time_s,control,pct_from_trim\n", 1, "at least one row"},
      {"time_s,control,pct_from_trim\n0.1,lateral,1\n0.2,collective,-90\n", 3, "within [0, 100] %"},
      {"time_s,control,pct_from_trim\n0.1,pedal,60\n", 2, "within [0, 100] %"},
  };
  const std::string out = tmp("bad_sched_out.csv");
  for (const Case& k : cases) {
    const std::string path = write("bad_sched.csv", k.text);
    const auto r = run_cli(kFast + "--speed-kt 0 --duration 0.1 --inputs '" + path + "' --out '" + out + "'");
    const std::string where = path + ":" + std::to_string(k.line) + ":";
    const auto at = r.err.find("rotorsim: error:");
    std::printf("exit %d: %s", r.exit_code, at == std::string::npos ? r.err.c_str() : r.err.substr(at).c_str());
    EXPECT_EQ(r.exit_code, 2) << k.text;
    EXPECT_NE(r.err.find(where), std::string::npos) << "expected " << where << " in: " << r.err;
    EXPECT_NE(r.err.find(k.says), std::string::npos) << "expected '" << k.says << "' in: " << r.err;
    std::remove(path.c_str());
  }
  const auto r = run_cli(kFast + "--speed-kt 0 --duration 0.1 --inputs /no/such/schedule.csv --out '" + out + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--inputs"), std::string::npos) << r.err;
  std::remove(out.c_str());
}

// Each bad option: exit 2, the message names the option (and for numbers the value and the range).
TEST(FlyCli, BadOptionsExitTwoNamingTheOption) {
  const std::string out = tmp("bad_opt_out.csv");
  struct Case {
    std::string args, option;
  };
  const std::string o = " --out '" + out + "'";
  const std::vector<Case> cases = {
      {"--speed-kt 250 --duration 1" + o, "--speed-kt"},
      {"--speed-kt -1 --duration 1" + o, "--speed-kt"},
      {"--speed-kt abc --duration 1" + o, "--speed-kt"},
      {"--speed-kt 40kt --duration 1" + o, "--speed-kt"},
      {"--speed-kt 0 --duration 0" + o, "--duration"},
      {"--speed-kt 0 --duration 601" + o, "--duration"},
      {"--speed-kt 0 --duration nan" + o, "--duration"},
      {"--speed-kt 0 --duration 0.001" + o, "--duration"},
      {"--speed-kt 0 --duration 1 --output-rate-Hz 300" + o, "--output-rate-Hz"},
      {"--speed-kt 0 --duration 1 --output-rate-Hz 0" + o, "--output-rate-Hz"},
      {"--speed-kt 0 --duration 1 --output-rate-Hz 1000" + o, "--output-rate-Hz"},
      {"--speed-kt 0 --duration 1 --out /no/such/dir/traj.csv", "--out"},
      {"--speed-kt 0 --duration 1", "--out"},
      {"--duration 1" + o, "--speed-kt"},
  };
  for (const Case& k : cases) {
    const auto r = run_cli(kFast + k.args);
    std::printf("exit %d: %s", r.exit_code, r.err.c_str());
    EXPECT_EQ(r.exit_code, 2) << k.args;
    EXPECT_NE(r.err.find(k.option), std::string::npos) << k.args << ": " << r.err;
  }
  // The model switches of aircraft_cli.hpp (shared with trim and run) are refused the same way.
  for (const auto& [args, option] : std::vector<std::pair<std::string, std::string>>{
           {"--states 16", "--states"}, {"--fuselage maybe", "--fuselage"}, {"--modes 1,2", "--modes"},
           {"--wake-distortion yes", "--wake-distortion"}, {"--elements 2", "--elements"}}) {
    const auto r = run_cli("fly --config config/bo105.yaml --speed-kt 0 --duration 1 " + args + o);
    std::printf("exit %d: %s", r.exit_code, r.err.c_str());
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_NE(r.err.find(option), std::string::npos) << args << ": " << r.err;
  }
  std::remove(out.c_str());
}

}  // namespace
