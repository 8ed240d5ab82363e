// REGRESSION PIN (not validation against truth): 2 s of the elastic Bo105 rotor in forward flight through the
// whole frame step, its outputs at the end compared with numbers the UNOPTIMISED step produced on the day they
// were pinned (h/perf, 2026-12-17, before the issue-14 speed-ups). The numbers say nothing about whether the
// model is right (the validation tests do that); what they catch is any change of the arithmetic of
// rotor_step and everything under it (kinematics, L-B, modal forcing and response, Peters-He, hub loads)
// while the step is optimised.
//
// Case: the Bo105-like blade of config/blades/bo105.yaml, 6 modes per DOF, 4 blades x 20 elements (equal
// annuli from 0.2 R), NACA 0012 (config/airfoils/naca0012_lb.yaml) through full Leishman-Beddoes, Peters-He
// 33 states (M = 4, P = 8) with the wake distortion of config/bo105.yaml's `inflow:` section (copied here so
// that an edit of the config does not move the pin), mu = 0.2 at alpha_s = -4 deg (shaft tilted forward,
// the free stream down through the disc), theta0 8 deg, theta1s -4 deg, theta1c 1 deg, 2 ms, 1000 frames
// from undeflected blades and a wake without circulation (the start-up transient refactors the Peters-He
// gain often, so the refresh is exercised as well).
//
// Pinned: the hub force and moment (true O and body), thrust, torque, power, the multi-blade flap and lag
// coordinates (eqs 48-50) of the last frame; the first two modal coordinates of each DOF (and their rates)
// of blades 0 and 2; lambda_m and the first Peters-He states; the thrust every 50 frames. Stored with 17
// significant digits (exact round trip).
//
// Tolerance: a pure optimisation keeps every number bit for bit where the arithmetic is unchanged; where a
// reordering of sums is unavoidable, within 1e-10 of the largest magnitude of the number's group (the three
// components of one vector, one DOF's modal coordinates, ...): round-off (1e-16) grown over 1000 frames of a
// damped response stays many orders below that, a change of a formula does not. The test prints the largest
// relative difference and whether the run is bit-identical. A change of physics is not an optimisation: it
// must be measured against this pin and bounded by a test of its own before the pin is regenerated.
//
// ROTORSIM_ROTOR_REGRESSION_DUMP=file writes the run's numbers in the same format (to diff two builds).
// Regenerate (only after an intended change of the model, committed with the reason), from a Release build:
//   ROTORSIM_REGENERATE_ROTOR_REGRESSION=1 build/release/tests/rotor/rotor_regression_tests --gtest_filter='RotorRegression.*'
#include "bo105_rotor.hpp"
#include "rotorsim/config/blade_config.hpp"
#include "rotorsim/config/lb_parameters_file.hpp"
#include "rotorsim/inflow/state_set.hpp"
#include "rotorsim/math/units.hpp"
#include "rotorsim/rotor/rotor_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace rotorsim::rotor {
namespace {

constexpr int kFrames = 1000;        // 2 s at 2 ms
constexpr int kThrustEvery = 50;     // thrust history
constexpr double kRelTol = 1e-10;    // of the group's largest magnitude (see the top of the file)

std::string pin_path() { return std::string(ROTORSIM_SOURCE_DIR) + "/tests/data/rotor/bo105_mu02_regression.csv"; }

RotorOptions pin_options() {
  RotorOptions o;
  test::use_bo105_blade(o);
  o.n_blades = 4;
  o.n_elements = 20;
  o.modes_per_dof = {6, 6, 6};
  o.airfoil = config::load_airfoil(std::string(ROTORSIM_SOURCE_DIR) + "/config/airfoils/naca0012_lb.yaml");
  o.lb = {aero::LbMode::Full, false};
  o.inflow = InflowChoice::PetersHe;
  const inflow::StatePreset s = inflow::preset_for_state_count(33);
  o.peters_he.max_harmonic = s.max_harmonic;
  o.peters_he.max_power = s.max_power;
  // config/bo105.yaml `inflow:` (2026-12-17): distortion on, K_Re 1.5 to 20 kt then linear to 0 at 40 kt,
  // tau coefficients 0.6790635, curvature floor 1e-3, skew refresh tolerance 5e-3, mass-flow floor 1e-6.
  inflow::WakeDistortionParams& d = o.peters_he.distortion;
  d.enabled = true;
  const double kt = 1852.0 / 3600.0;
  d.curvature_gain_schedule.emplace(std::vector<double>{0.0, 20.0 * kt, 40.0 * kt, 160.0 * kt},
                                    std::vector<double>{1.5, 1.5, 0.0, 0.0});
  d.tau_x_coefficient = d.tau_s_coefficient = d.tau_r_coefficient = 0.6790635;
  d.curvature_denominator_min = 1e-3;
  o.peters_he.skew_refresh_tolerance = 5e-3;
  o.peters_he.min_mass_flow = 1e-6;
  return o;
}

// name -> (group, value), in a fixed order.
struct Entry {
  std::string name, group;
  double value;
};

std::vector<Entry> run_case() {
  const RotorOptions o = pin_options();
  const RotorModel m(o);
  RotorState st = make_rotor_state(m);
  RotorWorkspace ws(m);
  RotorInputs in;
  in.theta0_rad = math::deg_to_rad(8.0);
  in.theta1s_rad = math::deg_to_rad(-4.0);
  in.theta1c_rad = math::deg_to_rad(1.0);
  const double alpha_s = math::deg_to_rad(-4.0), V = 0.2 * o.omega_rad_s * o.radius_m / std::cos(alpha_s);
  in.wind_body_m_s = {-V * std::cos(alpha_s), 0.0, -V * std::sin(alpha_s)};  // mu = V cos(alpha_s) / (Omega R) = 0.2
  std::vector<Entry> e;
  RotorOutputs out;
  for (int n = 0; n < kFrames; ++n) {
    out = rotor_step(m, in, o.dt_s, st, ws);
    if ((n + 1) % kThrustEvery == 0) e.push_back({"thrust_N_frame_" + std::to_string(n + 1), "thrust_history", out.performance.thrust_N});
  }
  const char* xyz[3] = {"x", "y", "z"};
  for (int c = 0; c < 3; ++c) e.push_back({std::string("force_on_hub_O_N_") + xyz[c], "force_O", out.force_on_hub_O_N(c)});
  for (int c = 0; c < 3; ++c) e.push_back({std::string("moment_on_hub_O_N_m_") + xyz[c], "moment_O", out.moment_on_hub_O_N_m(c)});
  for (int c = 0; c < 3; ++c) e.push_back({std::string("body_force_N_") + xyz[c], "force_body", out.body.force_N(c)});
  for (int c = 0; c < 3; ++c) e.push_back({std::string("body_moment_N_m_") + xyz[c], "moment_body", out.body.moment_about_cg_N_m(c)});
  e.push_back({"thrust_N", "thrust", out.performance.thrust_N});
  e.push_back({"torque_N_m", "torque", out.performance.torque_N_m});
  e.push_back({"power_W", "power", out.performance.power_W});
  const MultiBlade* mb[2] = {&out.flap, &out.lag};
  const char* mbn[2] = {"flap", "lag"};
  for (int k = 0; k < 2; ++k) {
    const std::string g = std::string(mbn[k]) + "_multiblade";
    e.push_back({std::string(mbn[k]) + "_0_rad", g, mb[k]->collective});
    e.push_back({std::string(mbn[k]) + "_1c_rad", g, mb[k]->cos1});
    e.push_back({std::string(mbn[k]) + "_1s_rad", g, mb[k]->sin1});
    e.push_back({std::string(mbn[k]) + "_d_rad", g, mb[k]->differential});
  }
  const char* dof[3] = {"flap", "lag", "torsion"};
  for (int d = 0; d < 3; ++d)
    for (int blade : {0, 2})
      for (int k = 0; k < 2; ++k) {
        const int row = m.modal.first[d] + k;
        const std::string id = std::string(dof[d]) + "_mode_" + std::to_string(k) + "_blade_" + std::to_string(blade);
        e.push_back({"q_" + id, std::string("q_") + dof[d], st.modal.q(row, blade)});
        e.push_back({"q_dot_" + id, std::string("q_dot_") + dof[d], st.modal.q_dot(row, blade)});
      }
  e.push_back({"lambda_m", "lambda_m", st.peters_he.lambda_m});
  for (int i = 0; i < 3; ++i) e.push_back({"peters_he_alpha_" + std::to_string(i), "peters_he", st.peters_he.alpha(i)});
  for (int i = 0; i < 2; ++i) e.push_back({"peters_he_beta_" + std::to_string(i), "peters_he", st.peters_he.beta(i)});
  e.push_back({"skew_x", "skew", st.peters_he.distortion.skew_x});
  return e;
}

std::map<std::string, double> read_pin(bool& ok) {
  std::map<std::string, double> p;
  std::ifstream f(pin_path());
  ok = static_cast<bool>(f);
  std::string line;
  while (std::getline(f, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("name,", 0) == 0) continue;
    const std::size_t a = line.find(','), b = line.find(',', a + 1);
    if (a == std::string::npos || b == std::string::npos) {
      ok = false;
      continue;
    }
    p[line.substr(0, a)] = std::strtod(line.c_str() + b + 1, nullptr);
  }
  return p;
}

void write_pin(const std::vector<Entry>& e, const std::string& path = pin_path()) {
  std::ofstream f(path);
  f << "# REGRESSION PIN, not truth: the elastic Bo105 rotor, mu = 0.2, 2 s (tests/rotor/test_rotor_regression.cpp).\n"
       "# Regenerate only after an intended change of the model:\n"
       "#   ROTORSIM_REGENERATE_ROTOR_REGRESSION=1 build/release/tests/rotor/rotor_regression_tests --gtest_filter='RotorRegression.*'\n"
       "name,group,value\n";
  char buf[64];
  for (const Entry& x : e) {
    std::snprintf(buf, sizeof buf, "%.17g", x.value);
    f << x.name << "," << x.group << "," << buf << "\n";
  }
}

TEST(RotorRegression, ElasticBo105ForwardFlightTwoSecondsMatchesItsPin) {
  const std::vector<Entry> run = run_case();
  // Optimisation work: ROTORSIM_ROTOR_REGRESSION_DUMP=file writes this run's numbers in the pin's format, so
  // that two builds can be compared bit for bit (diff) after the pin itself is no longer matched exactly.
  if (const char* dump = std::getenv("ROTORSIM_ROTOR_REGRESSION_DUMP"); dump && *dump) write_pin(run, dump);
  if (const char* env = std::getenv("ROTORSIM_REGENERATE_ROTOR_REGRESSION"); env && std::string(env) == "1") {
    write_pin(run);
    std::printf("REGENERATED %s (%zu numbers)\n", pin_path().c_str(), run.size());
    return;
  }
  bool ok = false;
  const std::map<std::string, double> pin = read_pin(ok);
  ASSERT_TRUE(ok && pin.size() == run.size())
      << "cannot read the pin " << pin_path() << " (" << pin.size() << " of " << run.size()
      << " numbers); regenerate: ROTORSIM_REGENERATE_ROTOR_REGRESSION=1 rotor_regression_tests";
  std::map<std::string, double> scale;  // largest pinned magnitude per group
  for (const Entry& x : run) {
    ASSERT_TRUE(pin.count(x.name)) << x.name << " is not in the pin";
    scale[x.group] = std::max(scale[x.group], std::abs(pin.at(x.name)));
  }
  int identical = 0;
  double worst = 0.0;
  std::string worst_name;
  for (const Entry& x : run) {
    const double p = pin.at(x.name), s = scale[x.group] > 0.0 ? scale[x.group] : 1.0;
    const double rel = std::abs(x.value - p) / s;
    identical += x.value == p ? 1 : 0;  // %.17g round-trips a double exactly
    if (rel > worst) worst = rel, worst_name = x.name;
    EXPECT_LE(rel, kRelTol) << x.name << ": run " << x.value << ", pin " << p << " (group " << x.group << ", scale " << s << ")";
  }
  std::printf("rotor regression pin (Bo105 elastic, mu 0.2, Peters-He 33 states, full L-B, 2 s): %d of %zu numbers "
              "bit-identical (%s); largest difference %.2e of its group's magnitude%s%s (tol %.0e)\n",
              identical, run.size(), identical == static_cast<int>(run.size()) ? "bit-identical run" : "NOT bit-identical",
              worst, worst_name.empty() ? "" : " at ", worst_name.c_str(), kRelTol);
}

}  // namespace
}  // namespace rotorsim::rotor
