// `rotorsim loads`: oscillatory blade loads at the paper's §3.4 conditions (issue 16 item 3, Figs 10-15;
// docs/loads_cli.md). Per case (mu = 0.197, alpha_s = -4.0 deg; mu = 0.306, alpha_s = -7.7 deg) the isolated
// rotor of the aircraft file in a wind tunnel at that shaft angle is trimmed to a thrust and hub moments
// (analysis::trim_rotor) without and with the fuselage interaction, then marched once more with the blade-load
// recorder (analysis/blade_loads.hpp): flap bending at r/R 0.144 and 0.57, chord (lag) bending at 0.144 and 0.45,
// torsion at 0.40 over one revolution, harmonics 1P..8P, the vibratory root flap moment (k = m N_b, Fig. 15).
// The targets (the paper trims to the flight test's thrust and hub moments, which our copy does not give):
// by default the main rotor's C_T and hub roll and pitch moment coefficients of the flying aircraft trimmed at the
// case's airspeed V = mu Omega R / cos(alpha_s) (analysis::trim_aircraft, with the same model switches), the same
// targets for every fuselage setting of the case; --targets weight: C_T = m g / (rho pi R^2 (Omega R)^2), zero hub
// moments [E] (no aircraft trim: fast).
#include "aircraft_cli.hpp"
#include "blade_loads_csv.hpp"
#include "command_registry.hpp"
#include "json_text.hpp"
#include "option_numbers.hpp"
#include "python_tools.hpp"
#include "whole_frame_aircraft.hpp"

#include "rotorsim/analysis/aircraft_trim.hpp"
#include "rotorsim/analysis/blade_loads.hpp"
#include "rotorsim/analysis/rotor_march.hpp"
#include "rotorsim/analysis/rotor_trim.hpp"
#include "rotorsim/analysis/wind_tunnel.hpp"
#include "rotorsim/config/aircraft_options.hpp"
#include "rotorsim/config/rotor_config.hpp"
#include "rotorsim/core/errors.hpp"
#include "rotorsim/inflow/state_set.hpp"
#include "rotorsim/math/harmonics.hpp"
#include "rotorsim/math/units.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace rotorsim::cli {
namespace {

using analysis::BladeMomentKind;
using math::deg_to_rad;
using math::rad_to_deg;
using Clock = std::chrono::steady_clock;
constexpr double kKnot_m_s = 0.514444;  // 1 kt = 1852 m / 3600 s

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// The paper's §3.4 conditions (straight and level flight of the Bo105 flight test, Ref. 54).
struct LoadCase {
  const char* name;
  double mu, shaft_alpha_deg;
};
constexpr std::array<LoadCase, 2> kCases{{{"mu0197", 0.197, -4.0}, {"mu0306", 0.306, -7.7}}};

// The recorder's stations (r/R) and the five loads of Figs 10-14 on them.
constexpr std::array<double, 4> kStations{0.144, 0.40, 0.45, 0.57};
struct Quantity {
  const char* key;    // JSON / CSV name
  const char* label;  // text
  int station;        // index into kStations
  BladeMomentKind kind;
  const char* figure;
};
constexpr std::array<Quantity, 5> kQuantities{{{"flap_0.144", "flap  r/R 0.144", 0, BladeMomentKind::Flap, "Fig. 10"},
                                               {"flap_0.57", "flap  r/R 0.57 ", 3, BladeMomentKind::Flap, "Fig. 11"},
                                               {"chord_0.144", "chord r/R 0.144", 0, BladeMomentKind::Lag, "Fig. 12"},
                                               {"chord_0.45", "chord r/R 0.45 ", 2, BladeMomentKind::Lag, "Fig. 13"},
                                               {"torsion_0.40", "tors. r/R 0.40 ", 1, BladeMomentKind::Torsion, "Fig. 14"}}};

struct LoadsCliOptions {
  std::string config, case_name = "all", targets = "aircraft", out;
  bool json = false, plot = false;
};

[[noreturn]] void bad_option(const std::string& option, const std::string& expected, const std::string& got) {
  bad_option_of("loads", option, expected, got);
}

struct Targets {
  std::string source;  // "aircraft" | "weight"
  double thrust_coefficient = 0, roll_coefficient = 0, pitch_coefficient = 0;
  double thrust_N = 0, roll_N_m = 0, pitch_N_m = 0;
  // The aircraft trim (source aircraft).
  double aircraft_pitch_deg = 0, aircraft_roll_deg = 0, aircraft_shaft_alpha_deg = 0, aircraft_mu = 0, aircraft_s = 0;
  analysis::RotorControls aircraft_controls;
  int aircraft_iterations = 0;
};

struct RunResult {
  std::string fuselage;
  std::size_t panels = 0;
  analysis::RotorControls controls;
  analysis::RotorTrimResult trim;
  analysis::MarchResult march;
  std::vector<std::array<math::HarmonicFit, 3>> fits;  // per station
  double vibratory_root_flap_p2p_N_m = 0;              // peak to peak of the k = m N_b part at r/R 0.144
  double blade_sum_max_error_N_m = 0;  // max |sum_i flap_i - N_b (mean + vibratory)| at r/R 0.144 (blade_loads.hpp)
  double blade_sum_p2p_N_m = 0;        // peak to peak of the sum
  std::string csv;
  double wall_s = 0;
  const math::HarmonicFit& fit(const Quantity& q) const {
    return fits[static_cast<std::size_t>(q.station)][static_cast<std::size_t>(q.kind)];
  }
};

struct CaseResult {
  LoadCase c;
  double speed_m_s = 0, lambda_freestream = 0;
  Targets targets;
  std::vector<RunResult> runs;
  double wall_s = 0;
  std::string plot;
};

// The peak to peak of a harmonic fit's vibratory part over one revolution (720 points: 0.5 deg, far finer than 8P).
double vibratory_peak_to_peak(const math::HarmonicFit& f, int n_blades) {
  double lo = 0, hi = 0;
  for (int i = 0; i < 720; ++i) {
    const double v = f.vibratory(math::kTwoPi * i / 720.0, n_blades);
    lo = i == 0 ? v : std::min(lo, v);
    hi = i == 0 ? v : std::max(hi, v);
  }
  return hi - lo;
}

// The flying aircraft trimmed at the case's airspeed: its main rotor's thrust and hub moment coefficients.
Targets aircraft_targets(const config::AircraftConfig& cfg, const config::AircraftSwitches& switches, double speed_m_s) {
  const Clock::time_point t0 = Clock::now();
  const WholeFrameAircraft a = make_whole_frame_aircraft(cfg, switches);
  fmt::print(stderr, "rotorsim loads: trimming the aircraft at {:.1f} kt (fuselage {}, {} inflow states) for the targets...\n",
             speed_m_s / kKnot_m_s, a.build.fuselage_method, a.build.inflow_states);
  analysis::FlightCondition condition;
  condition.airspeed_m_s = speed_m_s;
  aircraft::AircraftState state = aircraft::make_aircraft_state(*a.model, analysis::trim_body_state(condition, 0.0, 0.0));
  aircraft::AircraftWorkspace ws(*a.model);
  const analysis::AircraftTrimResult tr = analysis::trim_aircraft(*a.model, condition, {}, {}, state, ws);
  Targets t;
  t.source = "aircraft";
  const analysis::RevolutionAverages& av = tr.march.rotor.averages;
  t.thrust_coefficient = av.thrust_coefficient;
  t.roll_coefficient = av.roll_moment_coefficient;
  t.pitch_coefficient = av.pitch_moment_coefficient;
  t.aircraft_pitch_deg = rad_to_deg(tr.point.pitch_rad);
  t.aircraft_roll_deg = rad_to_deg(tr.point.roll_rad);
  // Level flight: the body's incidence is its pitch attitude (aircraft_trim.hpp), the shaft is tilted forward by
  // the configured tilt, so its angle to the air (nose-up +) is Theta - tilt (roll and sideslip neglected here).
  t.aircraft_shaft_alpha_deg = t.aircraft_pitch_deg - rad_to_deg(cfg.main_rotor.shaft_tilt_forward_rad);
  t.aircraft_mu = speed_m_s / a.omega_R_m_s;
  t.aircraft_controls = {tr.theta0_rad, tr.theta1c_rad, tr.theta1s_rad};
  t.aircraft_iterations = tr.iterations;
  t.aircraft_s = seconds_since(t0);
  fmt::print(stderr, "rotorsim loads: aircraft trimmed in {:.1f} s ({} iterations): pitch {:.2f} deg, C_T {:.6f}\n", t.aircraft_s,
             tr.iterations, t.aircraft_pitch_deg, t.thrust_coefficient);
  return t;
}

// One fuselage setting of a case: trim the tunnel rotor to the targets, march with the recorder, fit.
RunResult run_one(const config::RotorConfig& rc, const config::AircraftSwitches& switches, const LoadCase& lc,
                  const std::string& method, const Targets& targets, const analysis::RotorControls& guess,
                  const std::string& out_dir) {
  const Clock::time_point t0 = Clock::now();
  RunResult r;
  r.fuselage = method;
  rotor::RotorOptions options = config::wind_tunnel_rotor_options(rc, switches.inflow_states);
  // A whole number of frames per revolution (as the aircraft trim, whole_frame_aircraft.hpp): the discrete rotor is
  // then exactly 1P-periodic and every revolution samples the same azimuths.
  const double n = std::round(math::kTwoPi / (options.omega_rad_s * options.dt_s));
  options.dt_s = math::kTwoPi / (options.omega_rad_s * n);
  if (method != "off") {
    fmt::print(stderr, "rotorsim loads: {}: building the {} fuselage-flow operator...\n", lc.name, method);
    const config::RotorFuselageFlow fus = config::build_wind_tunnel_fuselage(rc, options, method);
    options.fuselage = fus.op;
    r.panels = fus.n_panels;
  }
  const rotor::RotorModel model(options);
  rotor::RotorState state = make_rotor_state(model);
  rotor::RotorWorkspace ws(model);
  const analysis::WindTunnelCondition condition =
      analysis::condition_for_advance_ratio(model, lc.mu, deg_to_rad(lc.shaft_alpha_deg));

  analysis::RotorTrimTarget target;
  target.thrust_coefficient = targets.thrust_coefficient;
  target.kind = analysis::MomentTarget::HubMoments;
  target.first = targets.roll_coefficient;
  target.second = targets.pitch_coefficient;
  analysis::RotorTrimOptions to;
  fmt::print(stderr, "rotorsim loads: {}: fuselage {}: trimming the rotor to C_T = {:.6f}, hub roll {:.1f} N m, pitch {:.1f} N m...\n",
             lc.name, method, targets.thrust_coefficient, targets.roll_N_m, targets.pitch_N_m);
  r.trim = analysis::trim_rotor(model, condition, target, to, guess, state, ws);
  r.controls = r.trim.controls;
  if (!r.trim.converged)
    throw InputError(fmt::format("rotorsim loads: {} fuselage {}: the rotor trim did not converge in {} iterations: residuals "
                                 "{:.3e}, {:.3e}, {:.3e}",
                                 lc.name, method, r.trim.iterations, r.trim.residual(0), r.trim.residual(1), r.trim.residual(2)));

  // The loads: one more march from the trimmed state, the recorder on its averaging window.
  analysis::BladeLoadRecorder rec(model, [&] {
    std::vector<double> s;
    for (const double x : kStations) s.push_back(x * options.radius_m);
    return s;
  }());
  r.march = analysis::march_to_periodic(model, analysis::wind_tunnel_inputs(condition, r.controls), to.march, state, ws, &rec);
  if (!std::isfinite(r.march.averages.thrust_N)) throw DivergenceError("rotorsim loads: the rotor diverged (non-finite hub loads)");
  if (!r.march.periodic)
    throw InputError(fmt::format("rotorsim loads: {} fuselage {}: the loads march did not reach 1P periodicity in {} revolutions "
                                 "(error {:.3e} deg)",
                                 lc.name, method, r.march.revolutions, rad_to_deg(r.march.periodicity_error_rad)));
  const std::string who = fmt::format("rotorsim loads: {} fuselage {}", lc.name, method);
  r.fits = fit_blade_loads(rec, who);

  // The closed form of blade_loads.hpp at the root station: sum over the blades = N_b (mean + vibratory).
  const int nb = model.n_blades();
  const math::HarmonicFit& root = r.fits[0][0];
  const std::vector<double> sum = rec.blade_sum(0, BladeMomentKind::Flap);
  double lo = sum.front(), hi = sum.front();
  for (std::size_t j = 0; j < sum.size(); ++j) {
    const double expect = nb * (root.mean + root.vibratory(rec.psi_rad()[j], nb));
    r.blade_sum_max_error_N_m = std::max(r.blade_sum_max_error_N_m, std::abs(sum[j] - expect));
    lo = std::min(lo, sum[j]);
    hi = std::max(hi, sum[j]);
  }
  r.blade_sum_p2p_N_m = hi - lo;
  r.vibratory_root_flap_p2p_N_m = vibratory_peak_to_peak(root, nb);
  if (!out_dir.empty()) {
    r.csv = (std::filesystem::path(out_dir) / fmt::format("loads_{}_{}.csv", lc.name, method)).string();
    write_blade_loads(r.csv, who, rec, r.fits, options.radius_m);
  }
  r.wall_s = seconds_since(t0);
  fmt::print(stderr, "rotorsim loads: {}: fuselage {}: trimmed in {} iterations, loads recorded ({} frames), {:.1f} s\n", lc.name,
             method, r.trim.iterations, rec.n_samples(), r.wall_s);
  return r;
}

std::string amplitudes_text(const math::HarmonicFit& f) {
  std::string s = fmt::format("{:9.1f} |", f.mean);
  for (const double a : f.amplitude) s += fmt::format(" {:8.1f}", a);
  return s;
}

void print_summary(const std::string& config, const config::RotorConfig& rc, int states, const std::vector<CaseResult>& cases,
                   double total_s) {
  const auto& m = rc.rotor_model;
  fmt::print("rotorsim loads: {} ({}), {} inflow states, modes {},{},{}, {} elements, wake distortion {}\n", rc.name, config, states,
             m.modes_per_dof[0], m.modes_per_dof[1], m.modes_per_dof[2], m.n_elements, rc.inflow.wake_distortion ? "on" : "off");
  for (const CaseResult& c : cases) {
    const Targets& t = c.targets;
    fmt::print("\ncase {}: mu = {:.3f}, alpha_s = {:.1f} deg (nose-up +), V = {:.2f} m/s ({:.1f} kt), lambda_freestream = {:.5f}\n",
               c.c.name, c.c.mu, c.c.shaft_alpha_deg, c.speed_m_s, c.speed_m_s / kKnot_m_s, c.lambda_freestream);
    if (t.source == "aircraft")
      fmt::print("  targets from the aircraft trimmed at {:.1f} kt ({:.1f} s, {} iterations; pitch {:.2f} deg, roll {:.2f} deg: "
                 "its shaft at alpha_s = {:.2f} deg):\n",
                 c.speed_m_s / kKnot_m_s, t.aircraft_s, t.aircraft_iterations, t.aircraft_pitch_deg, t.aircraft_roll_deg,
                 t.aircraft_shaft_alpha_deg);
    else
      fmt::print("  targets from the weight [E] (C_T = m g / (rho pi R^2 (Omega R)^2), zero hub moments):\n");
    fmt::print("    C_T = {:.6f} (T = {:.1f} N), hub roll {:.1f} N m (right down +), pitch {:.1f} N m (nose up +)\n",
               t.thrust_coefficient, t.thrust_N, t.roll_N_m, t.pitch_N_m);
    for (const RunResult& r : c.runs)
      fmt::print("  fuselage {:7s}: theta0 {:.3f} deg, theta1s {:.3f} deg, theta1c {:.3f} deg; trim {} iterations, residual "
                 "{:.1e}; {:.1f} s\n",
                 r.fuselage, rad_to_deg(r.controls.theta0_rad), rad_to_deg(r.controls.theta1s_rad),
                 rad_to_deg(r.controls.theta1c_rad), r.trim.iterations, r.trim.residual.cwiseAbs().maxCoeff(), r.wall_s);
    fmt::print("  harmonic amplitudes, N m (x = mean + sum A_k cos(k psi - phi_k)):\n");
    fmt::print("    {:15s} {:8s} {:>9s} | {:>8s} {:>8s} {:>8s} {:>8s} {:>8s} {:>8s} {:>8s} {:>8s}\n", "load", "fuselage", "mean", "1P", "2P",
               "3P", "4P", "5P", "6P", "7P", "8P");
    for (const Quantity& q : kQuantities)
      for (const RunResult& r : c.runs) fmt::print("    {:15s} {:8s} {}\n", q.label, r.fuselage, amplitudes_text(r.fit(q)));
    for (const RunResult& r : c.runs)
      fmt::print("  vibratory root flap (k = m N_b, Fig. 15), fuselage {}: peak to peak {:.1f} N m; blade sum vs N_b (mean + "
                 "vibratory): max difference {:.2f} N m of {:.1f} N m peak to peak\n",
                 r.fuselage, r.vibratory_root_flap_p2p_N_m, r.blade_sum_max_error_N_m, r.blade_sum_p2p_N_m);
    fmt::print("  case wall time {:.1f} s\n", c.wall_s);
  }
  fmt::print("\ntotal wall time {:.1f} s\n", total_s);
}

void print_json(const std::string& config, const config::RotorConfig& rc, int states, const std::vector<CaseResult>& cases,
                double total_s) {
  const auto& m = rc.rotor_model;
  auto controls = [](const analysis::RotorControls& c) {
    return fmt::format("{{\"theta0_deg\": {}, \"theta1s_deg\": {}, \"theta1c_deg\": {}}}", json_number(rad_to_deg(c.theta0_rad)),
                       json_number(rad_to_deg(c.theta1s_rad)), json_number(rad_to_deg(c.theta1c_rad)));
  };
  auto list = [](const std::vector<double>& v, bool deg) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + json_number(deg ? rad_to_deg(v[i]) : v[i]);
    return s + "]";
  };
  std::string s = "{\n";
  s += fmt::format("  \"config\": {}, \"name\": {},\n  \"model\": {{\"inflow_states\": {}, \"modes_per_dof\": [{}, {}, {}], "
                   "\"elements\": {}, \"wake_distortion\": {}}},\n",
                   json_string(config), json_string(rc.name), states, m.modes_per_dof[0], m.modes_per_dof[1], m.modes_per_dof[2],
                   m.n_elements, rc.inflow.wake_distortion ? "true" : "false");
  s += "  \"cases\": [\n";
  for (std::size_t ci = 0; ci < cases.size(); ++ci) {
    const CaseResult& c = cases[ci];
    const Targets& t = c.targets;
    s += fmt::format("    {{\"case\": {}, \"mu\": {}, \"shaft_alpha_deg\": {}, \"speed_m_s\": {}, \"lambda_freestream\": {}, "
                     "\"wall_s\": {},\n",
                     json_string(c.c.name), json_number(c.c.mu), json_number(c.c.shaft_alpha_deg), json_number(c.speed_m_s),
                     json_number(c.lambda_freestream), json_number(c.wall_s));
    s += fmt::format("     \"targets\": {{\"source\": {}, \"thrust_coefficient\": {}, \"roll_moment_coefficient\": {}, "
                     "\"pitch_moment_coefficient\": {}, \"thrust_N\": {}, \"roll_moment_N_m\": {}, \"pitch_moment_N_m\": {}",
                     json_string(t.source), json_number(t.thrust_coefficient), json_number(t.roll_coefficient),
                     json_number(t.pitch_coefficient), json_number(t.thrust_N), json_number(t.roll_N_m), json_number(t.pitch_N_m));
    if (t.source == "aircraft")
      s += fmt::format(", \"aircraft\": {{\"pitch_deg\": {}, \"roll_deg\": {}, \"shaft_alpha_deg\": {}, \"mu\": {}, \"controls\": {}, "
                       "\"iterations\": {}, \"wall_s\": {}}}",
                       json_number(t.aircraft_pitch_deg), json_number(t.aircraft_roll_deg), json_number(t.aircraft_shaft_alpha_deg),
                       json_number(t.aircraft_mu), controls(t.aircraft_controls), t.aircraft_iterations, json_number(t.aircraft_s));
    s += "},\n     \"runs\": [\n";
    for (std::size_t ri = 0; ri < c.runs.size(); ++ri) {
      const RunResult& r = c.runs[ri];
      s += fmt::format("      {{\"fuselage\": {}, \"panels\": {}, \"controls\": {}, \"trim\": {{\"iterations\": {}, \"residual_evaluations\": "
                       "{}, \"max_abs_residual\": {}, \"converged\": {}}}, \"thrust_coefficient\": {}, \"wall_s\": {}, \"csv\": {},\n",
                       json_string(r.fuselage), r.panels, controls(r.controls), r.trim.iterations, r.trim.residual_evaluations,
                       json_number(r.trim.residual.cwiseAbs().maxCoeff()), r.trim.converged ? "true" : "false",
                       json_number(r.march.averages.thrust_coefficient), json_number(r.wall_s),
                       r.csv.empty() ? std::string("null") : json_string(r.csv));
      s += fmt::format("       \"vibratory_root_flap_peak_to_peak_N_m\": {}, \"blade_sum_max_error_N_m\": {}, \"blade_sum_peak_to_peak_N_m\": {},\n",
                       json_number(r.vibratory_root_flap_p2p_N_m), json_number(r.blade_sum_max_error_N_m),
                       json_number(r.blade_sum_p2p_N_m));
      s += "       \"loads\": {";
      for (std::size_t qi = 0; qi < kQuantities.size(); ++qi) {
        const Quantity& q = kQuantities[qi];
        const math::HarmonicFit& f = r.fit(q);
        s += fmt::format("{}\n        {}: {{\"r_over_R\": {}, \"mean_N_m\": {}, \"amplitude_N_m\": {}, \"phase_deg\": {}}}", qi ? "," : "",
                         json_string(q.key), json_number(kStations[static_cast<std::size_t>(q.station)]), json_number(f.mean),
                         list(f.amplitude, false), list(f.phase_rad, true));
      }
      s += fmt::format("}}}}{}\n", ri + 1 < c.runs.size() ? "," : "");
    }
    s += fmt::format("     ]}}{}\n", ci + 1 < cases.size() ? "," : "");
  }
  s += fmt::format("  ],\n  \"total_s\": {}\n}}\n", json_number(total_s));
  std::fputs(s.c_str(), stdout);
  std::fflush(stdout);
}

// DIR/loads_harmonics.csv: every case, setting and quantity in one long table.
void write_summary_csv(const std::string& dir, const std::vector<CaseResult>& cases) {
  const std::string path = (std::filesystem::path(dir) / "loads_harmonics.csv").string();
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw InputError(fmt::format("rotorsim loads: --out: expected a writable directory, got an error opening '{}'", path));
  std::fprintf(f, "case,mu,shaft_alpha_deg,fuselage,load,r_over_R,moment,harmonic,amplitude_N_m,phase_deg\n");
  static const char* kMoment[3] = {"flap", "lag", "torsion"};
  for (const CaseResult& c : cases)
    for (const RunResult& r : c.runs)
      for (const Quantity& q : kQuantities) {
        const math::HarmonicFit& h = r.fit(q);
        const double rr = kStations[static_cast<std::size_t>(q.station)];
        std::fprintf(f, "%s,%.3f,%.1f,%s,%s,%.3f,%s,0,%.9e,0\n", c.c.name, c.c.mu, c.c.shaft_alpha_deg, r.fuselage.c_str(), q.key, rr,
                     kMoment[static_cast<int>(q.kind)], h.mean);
        for (std::size_t k = 0; k < h.amplitude.size(); ++k)
          std::fprintf(f, "%s,%.3f,%.1f,%s,%s,%.3f,%s,%zu,%.9e,%.4f\n", c.c.name, c.c.mu, c.c.shaft_alpha_deg, r.fuselage.c_str(), q.key,
                       rr, kMoment[static_cast<int>(q.kind)], k + 1, h.amplitude[k], rad_to_deg(h.phase_rad[k]));
      }
  std::fclose(f);
  fmt::print(stderr, "rotorsim loads: wrote {}\n", path);
}

void run_loads(const LoadsCliOptions& o, const AircraftSwitchArgs& sw) {
  const Clock::time_point t_start = Clock::now();
  // 1. Options that need no configuration.
  std::vector<LoadCase> cases;
  for (const LoadCase& c : kCases)
    if (o.case_name == "all" || o.case_name == c.name) cases.push_back(c);
  if (cases.empty()) bad_option("--case", "mu0197, mu0306 or all", "'" + o.case_name + "'");
  if (o.targets != "aircraft" && o.targets != "weight") bad_option("--targets", "aircraft or weight", "'" + o.targets + "'");
  if (o.plot && o.out.empty()) throw InputError("rotorsim loads: --plot: expected with --out (the directory of the CSV it plots), got it alone");
  const config::AircraftSwitches switches = sw.switches();
  if (!o.out.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(o.out, ec);
    if (ec || !std::filesystem::is_directory(o.out))
      throw InputError(fmt::format("rotorsim loads: --out: expected a directory that can be created, got '{}' ({})", o.out,
                                   ec ? ec.message() : "not a directory"));
  }

  // 2. The configuration: the aircraft file (its mass and, for --targets aircraft, the aircraft itself) and its
  // main rotor as the tunnel's rotor with the same switches (every switch refused here, before any work).
  const config::AircraftConfig cfg = config::load_aircraft_config(o.config);
  const config::RotorConfig rc = config::wind_tunnel_rotor_config(cfg, switches);
  const std::string method = switches.fuselage.empty() ? cfg.fuselage_mesh.method : switches.fuselage;
  std::vector<std::string> methods{"off"};
  if (method != "off") methods.push_back(method);
  const rotor::RotorOptions probe_options = config::wind_tunnel_rotor_options(rc, switches.inflow_states);
  const double WR = probe_options.omega_rad_s * probe_options.radius_m;
  const double rho = probe_options.density_kg_m3, R = probe_options.radius_m;
  const double thrust_ref_N = rho * math::kPi * R * R * WR * WR;
  const double moment_ref_N_m = analysis::hub_moment_reference_N_m(probe_options);
  const int states = inflow::state_count(probe_options.peters_he.max_harmonic, probe_options.peters_he.max_power);

  // 3. The cases.
  std::vector<CaseResult> results;
  for (const LoadCase& lc : cases) {
    const Clock::time_point t_case = Clock::now();
    CaseResult c;
    c.c = lc;
    const double alpha = deg_to_rad(lc.shaft_alpha_deg);
    c.speed_m_s = lc.mu * WR / std::cos(alpha);  // mu = V cos(alpha_s) / (Omega R)
    c.lambda_freestream = -c.speed_m_s * std::sin(alpha) / WR;
    fmt::print(stderr, "rotorsim loads: case {} (mu {:.3f}, alpha_s {:.1f} deg, {:.1f} kt)\n", lc.name, lc.mu, lc.shaft_alpha_deg,
               c.speed_m_s / kKnot_m_s);
    analysis::RotorControls guess;
    if (o.targets == "aircraft") {
      c.targets = aircraft_targets(cfg, switches, c.speed_m_s);
      guess = c.targets.aircraft_controls;  // the same rotor near the same state: a close first guess
    } else {
      c.targets.source = "weight";
      c.targets.thrust_coefficient = cfg.mass.mass_kg * cfg.environment.gravity_m_s2 / thrust_ref_N;
      guess = analysis::hover_collective_guess(probe_options, c.targets.thrust_coefficient, cfg.main_rotor.lift_slope_per_rad);
    }
    c.targets.thrust_N = c.targets.thrust_coefficient * thrust_ref_N;
    c.targets.roll_N_m = c.targets.roll_coefficient * moment_ref_N_m;
    c.targets.pitch_N_m = c.targets.pitch_coefficient * moment_ref_N_m;
    for (const std::string& m : methods) c.runs.push_back(run_one(rc, switches, lc, m, c.targets, guess, o.out));
    c.wall_s = seconds_since(t_case);
    results.push_back(std::move(c));
  }
  const double total_s = seconds_since(t_start);
  if (o.json) print_json(o.config, rc, states, results, total_s);
  else print_summary(o.config, rc, states, results, total_s);
  if (!o.out.empty()) {
    write_summary_csv(o.out, results);
    for (const CaseResult& c : results)
      for (const RunResult& r : c.runs) fmt::print(stderr, "rotorsim loads: wrote {} and {}\n", r.csv, harmonics_path(r.csv));
  }
  if (o.plot) {
    for (const CaseResult& c : results) {
      const std::string png = (std::filesystem::path(o.out) / fmt::format("loads_{}.png", c.c.name)).string();
      std::vector<std::string> args{png, fmt::format("mu = {:.3f}, alpha_s = {:.1f} deg", c.c.mu, c.c.shaft_alpha_deg)};
      for (const RunResult& r : c.runs) args.push_back(r.fuselage + "=" + r.csv);
      if (run_python_tool("plot_loads.py", args) != 0) {
        set_exit_code(kExitFailure);
        return;
      }
      fmt::print(stderr, "rotorsim loads: wrote {}\n", png);
    }
  }
  set_exit_code(kExitOk);
}

const CommandRegistration kLoads{"loads", 47, [](CLI::App& app) {
  auto o = std::make_shared<LoadsCliOptions>();
  auto sw = std::make_shared<AircraftSwitchArgs>();
  auto* c = app.add_subcommand(
      "loads", "Oscillatory blade loads at the paper's section 3.4 conditions (Figs 10-15): the aircraft's rotor in a wind tunnel "
               "trimmed to thrust and hub moments, without and with the fuselage interaction; flap, chord and torsion "
               "moments vs azimuth, harmonics 1P..8P, the vibratory root flap moment (docs/loads_cli.md)");
  c->add_option("--config", o->config, "Aircraft YAML (e.g. config/bo105.yaml): its main rotor, mass and fuselage mesh")->required();
  c->add_option("--case", o->case_name, "mu0197 (mu = 0.197, alpha_s = -4.0 deg, about 84 kt for the Bo105) | mu0306 (mu = 0.306, "
                                        "alpha_s = -7.7 deg, about 131 kt) | all (default)");
  c->add_option("--targets", o->targets, "Trim targets: aircraft (default: the main rotor's C_T and hub roll and pitch moments of "
                                         "the aircraft trimmed at the case's airspeed V = mu Omega R / cos(alpha_s) with the same "
                                         "switches) | weight (C_T = m g / (rho pi R^2 (Omega R)^2), zero hub moments: an estimate, fast)");
  add_aircraft_switches(c, sw);
  c->add_option("--out", o->out, "Directory for the CSV files (created): loads_<case>_<fuselage>.csv (blade 0's moments in N m vs "
                                 "azimuth in deg at r/R 0.144, 0.40, 0.45, 0.57, with the vibratory part and the blade sum), "
                                 "loads_<case>_<fuselage>_harmonics.csv (mean and 1P..8P, N m and deg), loads_harmonics.csv "
                                 "(the five loads of Figs 10-14, all cases and settings)");
  c->add_flag("--json", o->json, "Write the results as one JSON document on stdout (instead of the summary)");
  c->add_flag("--plot", o->plot, "With --out: DIR/loads_<case>.png (tools/plot_loads.py), the five loads and the vibratory root "
                                 "flap moment over one revolution, every fuselage setting in each panel (Figs 10-15)");
  c->footer("The fuselage setting (--fuselage, default the config's fuselage_mesh.method) is the WITH-fuselage run; the run "
            "without (off) is always made for the comparison (--fuselage off: only it). Azimuth psi from downstream in the "
            "direction of rotation; flap > 0 loads up, chord (lag) > 0 loads lagging, torsion > 0 nose up (N m); "
            "x = mean + sum_k A_k cos(k psi - phi_k).");
  c->callback([o, sw] { run_loads(*o, *sw); });
}};

}  // namespace
}  // namespace rotorsim::cli
