// `rotorsim derivs` (issue 16 item 1, docs/derivs_cli.md): the stability and control derivatives of the trimmed
// aircraft at one airspeed (analysis::trim_aircraft, then analysis::aircraft_derivatives: +- perturbations of
// u, v, w, p, q, r and the four controls, each marched to 1P periodicity, central differences), normalised as the
// paper's Table 1 (per unit mass, per inertia, L and N primed; control derivatives per % of travel), the linear
// 8-state system A8, B8 and its modes; a table on stdout, one JSON document (--json) or a CSV (--out).
// --table1: two derivative runs (fuselage off, and with the fuselage interaction) beside the paper's Table 1
// (tests/data/table1_bo105.csv).
// Control senses of the named control derivatives (Table 1's): theta0 = collective up (+ %), theta1s = the sense
// of increasing theta1s (aft stick: nose up), theta1c = the sense of decreasing theta1c (right stick: roll right for
// the counterclockwise rotor), theta0tr = pedal + % (right pedal). Table 1's on-axis derivatives are positive in
// these senses in all five of its sources. A and B themselves are per + % of the PilotControls.
#include "aircraft_cli.hpp"
#include "command_registry.hpp"
#include "json_text.hpp"
#include "option_numbers.hpp"
#include "whole_frame_aircraft.hpp"
#include "data_paths.hpp"

#include "rotorsim/analysis/aircraft_trim.hpp"
#include "rotorsim/analysis/derivatives.hpp"
#include "rotorsim/analysis/oscillation_derivatives.hpp"
#include "rotorsim/config/aircraft_config.hpp"
#include "rotorsim/config/aircraft_options.hpp"
#include "rotorsim/config/text_file.hpp"
#include "rotorsim/core/errors.hpp"
#include "rotorsim/math/units.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace rotorsim::cli {
namespace {

using math::rad_to_deg;
constexpr double kKnot_m_s = 0.514444;  // 1 kt = 1852 m / 3600 s
constexpr double kMaxSpeed_kt = 200.0;

// ---- strict option parsing (as rotorsim trim): finite, in range; the message names option, value and range ----
[[noreturn]] void bad_option(const std::string& option, const std::string& expected, const std::string& got) {
  bad_option_of("derivs", option, expected, got);
}

double parse_number(const std::string& option, const std::string& text, const Interval& range, const char* unit = "") {
  return parse_number_of("derivs", option, text, range, unit);
}

struct DerivsCliOptions {
  std::string config, speed_kt, altitude_m, step_scale, threads, out, table1_file, periodicity_rad, oscillation_rad_s;
  bool json = false, table1 = false;
};

using Aircraft = WholeFrameAircraft;
// The wake's skew refreshed every frame (DerivativeOptions in analysis/derivatives.hpp says why).
Aircraft make_aircraft(const config::AircraftConfig& cfg, const config::AircraftSwitches& switches) {
  return make_whole_frame_aircraft(cfg, switches, true);
}

// Progress on stderr: one line per perturbation march (a bar redrawn in place on a terminal).
class Progress final : public analysis::DerivativeProgress {
 public:
  explicit Progress(std::string label) : label_(std::move(label)), tty_(::isatty(STDERR_FILENO) == 1), start_(Clock::now()) {}
  void perturbed(int done, int count, const analysis::PerturbationResult& r) override {
    const int width = 20, filled = width * done / count;
    fmt::print(stderr, "{}rotorsim derivs [{}{}] {}: {}/{} {}{}: {} frames, periodicity {:.1e} rad{}, {:.1f} s{}",
               tty_ ? "\r" : "", std::string(static_cast<std::size_t>(filled), '#'),
               std::string(static_cast<std::size_t>(width - filled), '.'), label_, done, count,
               analysis::kPerturbedNames[static_cast<std::size_t>(r.index / 2)], r.step > 0 ? "+" : "-", r.frames,
               r.periodicity_error_rad, r.periodic ? "" : " (NOT periodic)",
               std::chrono::duration<double>(Clock::now() - start_).count(), tty_ ? "   " : "\n");
    if (tty_ && done == count) fmt::print(stderr, "\n");
  }

 private:
  using Clock = std::chrono::steady_clock;
  std::string label_;
  bool tty_;
  Clock::time_point start_;
};

// ---- one run: trim + derivatives ---------------------------------------------------------------------------
struct Run {
  std::string fuselage;
  analysis::AircraftTrimResult trim;
  analysis::FlightDerivatives d;
  double trim_s = 0, derivs_s = 0;
  std::array<double, 4> sense{1, 1, 1, 1};  // Table 1's control senses per + % of PilotControls (top)
  std::optional<analysis::OscillationDerivatives> oscillation;  // --oscillation-rad-s
  double oscillation_s = 0;
};

Run run_once(const Aircraft& a, double speed_m_s, const analysis::DerivativeOptions& options, double oscillation_rad_s = 0.0) {
  using Clock = std::chrono::steady_clock;
  Run run;
  run.fuselage = a.build.fuselage_method;
  analysis::FlightCondition condition;
  condition.airspeed_m_s = speed_m_s;
  aircraft::AircraftState state = aircraft::make_aircraft_state(*a.model, analysis::trim_body_state(condition, 0.0, 0.0));
  aircraft::AircraftWorkspace ws(*a.model);
  fmt::print(stderr, "rotorsim derivs: fuselage {}: trimming at {:.2f} kt (mu {:.4f})...\n", run.fuselage,
             speed_m_s / kKnot_m_s, speed_m_s / a.omega_R_m_s);
  const Clock::time_point t0 = Clock::now();
  run.trim = analysis::trim_aircraft(*a.model, condition, {}, {}, state, ws);
  run.trim_s = std::chrono::duration<double>(Clock::now() - t0).count();
  fmt::print(stderr, "rotorsim derivs: fuselage {}: trimmed in {:.2f} s ({} iterations, residual {:.1e}); 20 perturbation "
             "marches...\n", run.fuselage, run.trim_s, run.trim.iterations, run.trim.residual.cwiseAbs().maxCoeff());
  Progress progress("fuselage " + run.fuselage);
  const Clock::time_point t1 = Clock::now();
  run.d = analysis::aircraft_derivatives(*a.model, run.trim, state, options, &progress);
  run.derivs_s = std::chrono::duration<double>(Clock::now() - t1).count();
  if (oscillation_rad_s > 0.0) {
    analysis::OscillationOptions oo;
    oo.frequency_rad_s = oscillation_rad_s;
    oo.steps = options;
    fmt::print(stderr, "rotorsim derivs: fuselage {}: forced oscillation at {:g} rad/s (ten oscillations)...\n", run.fuselage,
               oscillation_rad_s);
    const Clock::time_point t2 = Clock::now();
    run.oscillation = analysis::oscillation_derivatives(*a.model, run.trim, state, oo);
    run.oscillation_s = std::chrono::duration<double>(Clock::now() - t2).count();
    fmt::print(stderr, "rotorsim derivs: fuselage {}: forced oscillation done in {:.2f} s ({} frames)\n", run.fuselage,
               run.oscillation_s, run.oscillation->frames);
  }
  const rotor::MainRotorRigging& rig = a.build.options.main_rigging;
  run.sense = {1.0, rig.longitudinal_cyclic.at_100_pct_rad > rig.longitudinal_cyclic.at_0_pct_rad ? 1.0 : -1.0,
               rig.lateral_cyclic.at_100_pct_rad < rig.lateral_cyclic.at_0_pct_rad ? 1.0 : -1.0, 1.0};
  return run;
}

// ---- names and units ---------------------------------------------------------------------------------------
const char* const kRows[6] = {"X", "Y", "Z", "L", "M", "N"};
const char* const kCols[6] = {"u", "v", "w", "p", "q", "r"};
const char* const kControls[4] = {"theta0", "theta1s", "theta1c", "theta0tr"};
const char* const kPilot[4] = {"collective", "longitudinal", "lateral", "pedal"};

std::string stability_unit(int row, int col) {
  const bool force = row < 3, velocity = col < 3;
  if (force) return velocity ? "1/s" : "m/(s rad)";
  return velocity ? "rad/(m s)" : "1/s";
}
std::string control_unit(int row) { return row < 3 ? "m/(s^2 %)" : "rad/(s^2 %)"; }

struct Named {
  std::string name, unit;
  double value, unprimed;  // unprimed: the (1/Ixx) dL, (1/Izz) dN value for L, N rows (else = value)
};

// The 60 derivatives in their order, f(name, row, column): the stability ones (column 0..5: u v w p q r), then the
// control ones (column 6 + k: collective, longitudinal, lateral, pedal).
template <class F>
void for_each_derivative(F&& f) {
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) f(fmt::format("{}{}", kRows[i], kCols[j]), i, j);
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i < 6; ++i) f(fmt::format("{}_{}", kRows[i], kControls[k]), i, 6 + k);
}

std::vector<Named> named(const Run& run) {
  std::vector<Named> v;
  const analysis::FlightDerivatives& d = run.d;
  for_each_derivative([&](std::string name, int i, int c) {
    if (c < 6) {
      const double un = i == 3 ? d.unprimed_stability(0, c) : i == 5 ? d.unprimed_stability(1, c) : d.stability(i, c);
      v.push_back({std::move(name), stability_unit(i, c), d.stability(i, c), un});
    } else {
      const int k = c - 6;
      const double s = run.sense[static_cast<std::size_t>(k)];
      const double un = i == 3 ? d.unprimed_control(0, k) : i == 5 ? d.unprimed_control(1, k) : d.control(i, k);
      v.push_back({std::move(name), control_unit(i), s * d.control(i, k), s * un});
    }
  });
  return v;
}

// The forced oscillation's in-phase (quadrature = false) or quadrature parts, named and signed as `named`.
std::vector<std::pair<std::string, double>> named_oscillation(const Run& run, bool quadrature) {
  std::vector<std::pair<std::string, double>> v;
  const analysis::OscillationDerivatives& d = *run.oscillation;
  const analysis::Matrix6d& a = quadrature ? d.stability_quadrature : d.stability_in_phase;
  const analysis::Matrix64d& b = quadrature ? d.control_quadrature : d.control_in_phase;
  for_each_derivative([&](std::string name, int i, int c) {
    v.emplace_back(std::move(name), c < 6 ? a(i, c) : run.sense[static_cast<std::size_t>(c - 6)] * b(i, c - 6));
  });
  return v;
}

// Table 1's 19 derivatives, in its order.
const char* const kTable1Names[19] = {"Xu", "Yv", "Zw", "Mu", "Mw", "Lv", "Lw", "Mq", "Lp", "Mp", "Lq", "Nr", "Lr", "Np",
                                      "Z_theta0", "M_theta1s", "L_theta1c", "M_theta1c", "L_theta1s"};

double lookup(const std::vector<Named>& v, const std::string& name) {
  for (const Named& n : v)
    if (n.name == name) return n.value;
  return NAN;
}

// ---- Table 1 --------------------------------------------------------------------------------------------------
struct Table1Row {
  std::string name, unit;
  double afdd = NAN, dlr = NAN, nae = NAN, nf = NAN, wf = NAN, rel = NAN;
};

std::vector<Table1Row> read_table1(const std::string& path) {
  std::istringstream in(config::read_text_file(path, "rotorsim derivs: --table1-file"));
  std::vector<Table1Row> rows;
  std::string line;
  bool header = true;
  int line_no = 0;
  const auto cell = [&](const std::string& s, int col) -> double {
    if (s.empty()) return NAN;
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (*end != '\0' || !std::isfinite(v))
      throw InputError(fmt::format("rotorsim derivs: {}:{}: column {}: expected a number or empty, got '{}'", path, line_no, col, s));
    return v;
  };
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    if (header) { header = false; continue; }
    std::vector<std::string> c;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) c.push_back(x);
    while (c.size() < 11) c.emplace_back();
    if (c.size() != 11)
      throw InputError(fmt::format("rotorsim derivs: {}:{}: expected 11 columns, got {}", path, line_no, c.size()));
    rows.push_back({c[0], c[1], cell(c[2], 3), cell(c[4], 5), cell(c[6], 7), cell(c[8], 9), cell(c[9], 10), cell(c[10], 11)});
  }
  if (rows.size() != 19) throw InputError(fmt::format("rotorsim derivs: {}: expected Table 1's 19 rows, got {}", path, rows.size()));
  return rows;
}

std::string cellf(double v, const char* f = "{:9.4f}") { return std::isfinite(v) ? fmt::format(fmt::runtime(f), v) : fmt::format("{:>9}", "-"); }

// What AFDD, DLR and NAE identified for one derivative: the range they span and the sign of their majority (0: a tie).
struct IdentificationBand {
  double lo = INFINITY, hi = -INFINITY;
  int majority = 0;
  bool sign_ok(double v) const { return majority == 0 || (v > 0) == (majority > 0); }
  bool inside(double v) const { return v >= lo && v <= hi; }
};
IdentificationBand band_of(const Table1Row& r) {
  IdentificationBand b;
  int pos = 0, neg = 0;
  for (double id : {r.afdd, r.dlr, r.nae})
    if (std::isfinite(id)) { b.lo = std::min(b.lo, id); b.hi = std::max(b.hi, id); (id > 0 ? pos : neg)++; }
  b.majority = pos > neg ? 1 : neg > pos ? -1 : 0;
  return b;
}

void print_table1(std::FILE* f, const std::vector<Table1Row>& t, const Run& nf, const Run& wf) {
  const std::vector<Named> a = named(nf), b = named(wf);
  fmt::print(f, "\nTable 1 (paper, tests/data/table1_bo105.csv) beside ours: nf = fuselage off, wf = fuselage {}; rel = (wf - nf) / nf\n",
             wf.fuselage);
  fmt::print(f, "  {:<10} {:<12} {:>9} {:>9} {:>8} | {:>9} {:>9} {:>8} | {:>9} {:>9} {:>9} {:>6} {:>6}\n", "deriv", "unit",
             "ours_nf", "ours_wf", "rel_%", "paper_nf", "paper_wf", "rel_%", "AFDD", "DLR", "NAE", "sign", "range");
  int in_range_nf = 0, in_range_wf = 0, sign_nf = 0, sign_wf = 0;
  for (const Table1Row& r : t) {
    const double x = lookup(a, r.name), y = lookup(b, r.name);
    const IdentificationBand band = band_of(r);
    const auto sign_ok = [&band](double v) { return band.sign_ok(v); };
    const auto inside = [&band](double v) { return band.inside(v); };
    in_range_nf += inside(x); in_range_wf += inside(y); sign_nf += sign_ok(x); sign_wf += sign_ok(y);
    fmt::print(f, "  {:<10} {:<12} {} {} {:8.2f} | {} {} {:8.3f} | {} {} {} {:>3}/{:<2} {:>2}/{:<2}\n", r.name, r.unit, cellf(x), cellf(y),
               100.0 * (y - x) / x, cellf(r.nf), cellf(r.wf), r.rel, cellf(r.afdd), cellf(r.dlr), cellf(r.nae),
               sign_ok(x) ? "ok" : "NO", sign_ok(y) ? "ok" : "NO", inside(x) ? "in" : "-", inside(y) ? "in" : "-");
  }
  fmt::print(f, "  sign of the identification majority: {}/19 (nf), {}/19 (wf); inside the AFDD-DLR-NAE range: {}/19 (nf), "
             "{}/19 (wf)  [paper: 8/19 nf, 7/19 wf]\n", sign_nf, sign_wf, in_range_nf, in_range_wf);
  for (const Run* run : {&nf, &wf}) {
    if (!run->oscillation) continue;
    const auto osc = named_oscillation(*run, false);
    int sign = 0, in = 0;
    for (const Table1Row& r : t) {
      double v = NAN;
      for (const auto& [name, value] : osc)
        if (name == r.name) v = value;
      const IdentificationBand band = band_of(r);
      sign += band.sign_ok(v);
      in += band.inside(v);
    }
    fmt::print(f, "  forced oscillation at {:g} rad/s, fuselage {} (in-phase parts; not Table 1's quasi-static method): sign "
               "{}/19, inside the range {}/19\n", run->oscillation->frequency_rad_s, run->fuselage, sign, in);
  }
}

// ---- outputs ---------------------------------------------------------------------------------------------------
template <typename M>
std::string json_matrix(const M& m) {
  std::string s = "[";
  for (int i = 0; i < m.rows(); ++i) {
    s += i ? ", [" : "[";
    for (int j = 0; j < m.cols(); ++j) s += (j ? ", " : "") + json_number(m(i, j));
    s += "]";
  }
  return s + "]";
}

void print_text(const Run& run, const Aircraft& a, double speed_m_s, const DerivsCliOptions&) {
  const analysis::FlightDerivatives& d = run.d;
  const aircraft::PilotControls& c = run.trim.point.controls;
  fmt::print("rotorsim derivs: fuselage {}, {} inflow states, {} elements, modes {},{},{}; {:.2f} kt (mu {:.4f}), density {:.5f} kg/m^3\n",
             run.fuselage, a.build.inflow_states, a.build.options.main_rotor.n_elements,
             a.build.options.main_rotor.modes_per_dof[0], a.build.options.main_rotor.modes_per_dof[1],
             a.build.options.main_rotor.modes_per_dof[2], speed_m_s / kKnot_m_s, speed_m_s / a.omega_R_m_s,
             a.build.options.main_rotor.density_kg_m3);
  fmt::print("  trim: collective {:.3f} %, longitudinal {:.3f} %, lateral {:.3f} %, pedal {:.3f} %, pitch {:.3f} deg, roll {:.3f} deg "
             "({:.2f} s); derivatives {:.2f} s, {} frames, max periodicity {:.1e} rad{}\n",
             c.collective_pct, c.longitudinal_pct, c.lateral_pct, c.pedal_pct, rad_to_deg(run.trim.point.pitch_rad),
             rad_to_deg(run.trim.point.roll_rad), run.trim_s, run.derivs_s, d.frames, d.max_periodicity_error_rad,
             d.all_periodic ? "" : " (NOT all periodic)");
  fmt::print("  steps: +-{:g} m/s (u v), +-{:g} m/s (w), +-{:g} rad/s (p q r), +-{:g} % (controls)\n", d.steps[0], d.steps[2],
             d.steps[3], d.steps[6]);
  fmt::print("\n  stability derivatives (X, Y, Z per mass; M per Iyy; L, N primed): rows X Y Z L M N, columns u v w (per m/s) p q r (per rad/s)\n");
  for (int i = 0; i < 6; ++i) {
    fmt::print("  {:>3}", kRows[i]);
    for (int j = 0; j < 6; ++j) fmt::print(" {:11.5f}", d.stability(i, j));
    fmt::print("\n");
  }
  fmt::print("\n  control derivatives per % (Table 1 senses: theta0 collective up, theta1s aft stick, theta1c right stick, theta0tr right pedal)\n");
  fmt::print("  {:>3} {:>11} {:>11} {:>11} {:>11}\n", "", "theta0", "theta1s", "theta1c", "theta0tr");
  for (int i = 0; i < 6; ++i) {
    fmt::print("  {:>3}", kRows[i]);
    for (int k = 0; k < 4; ++k) fmt::print(" {:11.6f}", run.sense[static_cast<std::size_t>(k)] * d.control(i, k));
    fmt::print("\n");
  }
  if (run.oscillation) {
    const std::vector<Named> qs = named(run);
    const auto in = named_oscillation(run, false), quad = named_oscillation(run, true);
    fmt::print("\n  forced oscillation at {:g} rad/s ({:.2f} s, {} frames): Table 1's derivatives in phase with the motion and in "
               "quadrature (90 deg ahead), beside the quasi-static\n", run.oscillation->frequency_rad_s, run.oscillation_s,
               run.oscillation->frames);
    // lag_ms: the delay tau of a load D x(t - tau) with these parts, atan(-Q/P) / w (positive: the load lags the motion)
    fmt::print("  {:<10} {:>12} {:>12} {:>12} {:>7} {:>8}\n", "deriv", "in_phase", "quadrature", "quasi_static", "ratio",
               "lag_ms");
    for (const char* name : kTable1Names) {
      double p = NAN, q = NAN;
      for (std::size_t i = 0; i < in.size(); ++i)
        if (in[i].first == name) p = in[i].second, q = quad[i].second;
      const double quasi = lookup(qs, name);
      fmt::print("  {:<10} {:12.5f} {:12.5f} {:12.5f} {:7.3f} {:8.1f}\n", name, p, q, quasi, p / quasi,
                 1e3 * std::atan(-q / p) / run.oscillation->frequency_rad_s);
    }
  }
  fmt::print("\n  A8 (states u v w p q r Phi Theta; the derivatives plus the rigid-body kinematics and gravity)\n");
  for (int i = 0; i < 8; ++i) {
    fmt::print("  ");
    for (int j = 0; j < 8; ++j) fmt::print(" {:10.5f}", d.A8(i, j));
    fmt::print("\n");
  }
  fmt::print("\n  modes of A8 (wn rad/s, zeta, period s, t_half / t_double s)\n");
  fmt::print("  {:<28} {:>22} {:>8} {:>8} {:>8} {:>9} {:>9}  {}\n", "mode", "eigenvalue 1/s", "wn", "zeta", "period",
             "t_half", "t_double", "dominant");
  for (const analysis::FlightMode& m : d.modes) {
    const std::string ev = m.oscillatory ? fmt::format("{:.4f} +- {:.4f}i", m.eigenvalue.real(), m.eigenvalue.imag())
                                         : fmt::format("{:.4f}", m.eigenvalue.real());
    fmt::print("  {:<28} {:>22} {:8.4f} {:8.4f} {} {} {}  {}\n", m.name, ev, m.natural_frequency_rad_s, m.damping_ratio,
               m.oscillatory ? fmt::format("{:8.3f}", m.period_s) : fmt::format("{:>8}", "-"),
               m.time_to_half_s > 0 ? fmt::format("{:9.3f}", m.time_to_half_s) : fmt::format("{:>9}", "-"),
               m.time_to_double_s > 0 ? fmt::format("{:9.3f}", m.time_to_double_s) : fmt::format("{:>9}", "-"), m.dominant);
  }
}

std::string json_run(const Run& run, const Aircraft& a, double speed_m_s, const std::string& indent) {
  const analysis::FlightDerivatives& d = run.d;
  const aircraft::PilotControls& c = run.trim.point.controls;
  std::string s = "{\n";
  s += fmt::format("{}  \"model\": {{\"fuselage\": \"{}\", \"inflow_states\": {}, \"wake_distortion\": {}, \"elements\": {}, "
                   "\"modes_per_dof\": [{},{},{}], \"frames_per_revolution\": {}}},\n",
                   indent, run.fuselage, a.build.inflow_states,
                   a.build.options.main_rotor.peters_he.distortion.enabled ? "true" : "false",
                   a.build.options.main_rotor.n_elements, a.build.options.main_rotor.modes_per_dof[0],
                   a.build.options.main_rotor.modes_per_dof[1], a.build.options.main_rotor.modes_per_dof[2],
                   json_number(a.frames_per_revolution));
  s += fmt::format("{}  \"condition\": {{\"speed_kt\": {}, \"speed_m_s\": {}, \"mu\": {}, \"density_kg_m3\": {}}},\n", indent,
                   json_number(speed_m_s / kKnot_m_s), json_number(speed_m_s), json_number(speed_m_s / a.omega_R_m_s),
                   json_number(a.build.options.main_rotor.density_kg_m3));
  s += fmt::format("{}  \"trim\": {{\"collective_pct\": {}, \"longitudinal_pct\": {}, \"lateral_pct\": {}, \"pedal_pct\": {}, "
                   "\"pitch_deg\": {}, \"roll_deg\": {}, \"u_m_s\": {}, \"v_m_s\": {}, \"w_m_s\": {}, \"iterations\": {}, "
                   "\"residual\": {}, \"seconds\": {}}},\n",
                   indent, json_number(c.collective_pct), json_number(c.longitudinal_pct), json_number(c.lateral_pct),
                   json_number(c.pedal_pct), json_number(rad_to_deg(run.trim.point.pitch_rad)),
                   json_number(rad_to_deg(run.trim.point.roll_rad)), json_number(run.trim.body.uvw_m_s.x()),
                   json_number(run.trim.body.uvw_m_s.y()), json_number(run.trim.body.uvw_m_s.z()), run.trim.iterations,
                   json_number(run.trim.residual.cwiseAbs().maxCoeff()), json_number(run.trim_s));
  s += fmt::format("{}  \"steps\": {{\"velocity_m_s\": {}, \"vertical_velocity_m_s\": {}, \"rate_rad_s\": {}, \"control_pct\": {}}}, "
                   "\"seconds\": {}, \"frames\": {}, \"max_periodicity_error_rad\": {}, \"all_periodic\": {},\n",
                   indent, json_number(d.steps[0]), json_number(d.steps[2]), json_number(d.steps[3]), json_number(d.steps[6]), json_number(run.derivs_s),
                   d.frames, json_number(d.max_periodicity_error_rad), d.all_periodic ? "true" : "false");
  const std::vector<Named> v = named(run);
  s += indent + "  \"derivatives\": {";
  for (std::size_t i = 0; i < v.size(); ++i) s += fmt::format("{}\"{}\": {}", i ? ", " : "", v[i].name, json_number(v[i].value));
  s += "},\n" + indent + "  \"units\": {";
  for (std::size_t i = 0; i < v.size(); ++i) s += fmt::format("{}\"{}\": \"{}\"", i ? ", " : "", v[i].name, v[i].unit);
  s += "},\n" + indent + "  \"unprimed\": {";
  bool first = true;
  for (const Named& n : v)
    if (n.name[0] == 'L' || n.name[0] == 'N') {
      s += fmt::format("{}\"{}\": {}", first ? "" : ", ", n.name, json_number(n.unprimed));
      first = false;
    }
  s += "},\n";
  s += fmt::format("{}  \"control_senses\": {{\"theta0\": \"collective +%\", \"theta1s\": \"longitudinal {}%\", \"theta1c\": "
                   "\"lateral {}%\", \"theta0tr\": \"pedal +%\"}},\n",
                   indent, run.sense[1] > 0 ? "+" : "-", run.sense[2] > 0 ? "+" : "-");
  s += fmt::format("{}  \"states\": [\"u\", \"v\", \"w\", \"p\", \"q\", \"r\", \"Phi\", \"Theta\"], \"controls\": [\"collective\", "
                   "\"longitudinal\", \"lateral\", \"pedal\"],\n", indent);
  s += fmt::format("{}  \"A\": {},\n{}  \"A_attitude\": {},\n{}  \"B\": {},\n{}  \"A8\": {},\n{}  \"B8\": {},\n", indent,
                   json_matrix(d.A), indent, json_matrix(d.A_attitude), indent, json_matrix(d.control), indent, json_matrix(d.A8),
                   indent, json_matrix(d.B8));
  s += indent + "  \"eigenvalues\": [";
  for (std::size_t i = 0; i < d.modes.size(); ++i) {
    const analysis::FlightMode& m = d.modes[i];
    s += fmt::format("{}\n{}    {{\"name\": \"{}\", \"re\": {}, \"im\": {}, \"oscillatory\": {}, \"natural_frequency_rad_s\": {}, "
                     "\"damping_ratio\": {}, \"period_s\": {}, \"time_to_half_s\": {}, \"time_to_double_s\": {}, \"dominant\": \"{}\", "
                     "\"share\": {}}}",
                     i ? "," : "", indent, m.name, json_number(m.eigenvalue.real()), json_number(m.eigenvalue.imag()),
                     m.oscillatory ? "true" : "false", json_number(m.natural_frequency_rad_s), json_number(m.damping_ratio),
                     m.oscillatory ? json_number(m.period_s) : "null", m.time_to_half_s > 0 ? json_number(m.time_to_half_s) : "null",
                     m.time_to_double_s > 0 ? json_number(m.time_to_double_s) : "null", m.dominant,
                     json_matrix(m.share.transpose()).substr(1, json_matrix(m.share.transpose()).size() - 2));
  }
  s += "\n" + indent + "  ]";
  if (run.oscillation) {
    s += fmt::format(",\n{}  \"oscillation\": {{\"frequency_rad_s\": {}, \"seconds\": {}, \"frames\": {}", indent,
                     json_number(run.oscillation->frequency_rad_s), json_number(run.oscillation_s), run.oscillation->frames);
    for (const bool quadrature : {false, true}) {
      s += fmt::format(", \"{}\": {{", quadrature ? "quadrature" : "in_phase");
      const auto parts = named_oscillation(run, quadrature);
      for (std::size_t i = 0; i < parts.size(); ++i)
        s += fmt::format("{}\"{}\": {}", i ? ", " : "", parts[i].first, json_number(parts[i].second));
      s += "}";
    }
    s += "}";
  }
  s += "\n" + indent + "}";
  return s;
}

void write_csv(const std::string& path, const Run& run) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw InputError(fmt::format("rotorsim derivs: --out: expected a writable file, got an error opening '{}'", path));
  std::fprintf(f, "name,value,unit,unprimed,fuselage\n");
  for (const Named& n : named(run))
    std::fprintf(f, "%s,%.10g,%s,%.10g,%s\n", n.name.c_str(), n.value, n.unit.c_str(), n.unprimed, run.fuselage.c_str());
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j) std::fprintf(f, "A8_%d_%d,%.10g,,,%s\n", i, j, run.d.A8(i, j), run.fuselage.c_str());
  for (int i = 0; i < 6; ++i)
    for (int k = 0; k < 4; ++k) std::fprintf(f, "B_%d_%s,%.10g,,,%s\n", i, kPilot[k], run.d.control(i, k), run.fuselage.c_str());
  for (std::size_t i = 0; i < run.d.modes.size(); ++i) {
    const analysis::FlightMode& m = run.d.modes[i];
    std::fprintf(f, "mode_%zu_re,%.10g,1/s,,%s\nmode_%zu_im,%.10g,1/s,,%s\n", i, m.eigenvalue.real(), run.fuselage.c_str(), i,
                 m.eigenvalue.imag(), run.fuselage.c_str());
  }
  if (run.oscillation) {  // --oscillation-rad-s: the in-phase and quadrature parts, the units of the named derivatives
    const std::vector<Named> units = named(run);
    for (const bool quadrature : {false, true}) {
      const auto parts = named_oscillation(run, quadrature);
      for (std::size_t i = 0; i < parts.size(); ++i)
        std::fprintf(f, "%s_%s_at_%g_rad_s,%.10g,%s,,%s\n", quadrature ? "quadrature" : "in_phase", parts[i].first.c_str(),
                     run.oscillation->frequency_rad_s, parts[i].second, units[i].unit.c_str(), run.fuselage.c_str());
    }
  }
  std::fclose(f);
}

// ---- the command -----------------------------------------------------------------------------------------------
void run_derivs(const DerivsCliOptions& o, const AircraftSwitchArgs& sw) {
  const double speed_kt = parse_number("--speed-kt", o.speed_kt, {0.0, kMaxSpeed_kt}, "kt");
  analysis::DerivativeOptions options;
  if (!o.step_scale.empty()) {
    const double k = parse_number("--step-scale", o.step_scale, {0.05, 5.0}, "(times the default steps)");
    options.velocity_step_m_s *= k;
    options.vertical_velocity_step_m_s *= k;
    options.rate_step_rad_s *= k;
    options.control_step_pct *= k;
  }
  if (!o.periodicity_rad.empty())
    options.march.periodicity_tolerance_rad = parse_number("--periodicity-rad", o.periodicity_rad, {1e-8, 1e-4}, "rad");
  if (!o.threads.empty()) {
    const double n = parse_number("--threads", o.threads, {1.0, 20.0});
    if (std::floor(n) != n) bad_option("--threads", "an integer in [1, 20]", "'" + o.threads + "'");
    options.threads = static_cast<int>(n);
  }
  if (o.json && !o.out.empty())
    throw InputError("rotorsim derivs: --json and --out: expected at most one of them (JSON on stdout or a CSV file), got both");
  const double oscillation_rad_s =
      o.oscillation_rad_s.empty() ? 0.0 : parse_number("--oscillation-rad-s", o.oscillation_rad_s, {0.05, 20.0}, "rad/s");
  const config::AircraftSwitches switches = sw.switches();
  if (!o.out.empty()) {
    std::FILE* f = std::fopen(o.out.c_str(), "a");
    if (!f) throw InputError(fmt::format("rotorsim derivs: --out: expected a writable file, got an error opening '{}'", o.out));
    std::fclose(f);
  }
  std::vector<Table1Row> table;
  if (o.table1) table = read_table1(o.table1_file.empty() ? shipped_data("tests/data/table1_bo105.csv").string() : o.table1_file);
  else if (!o.table1_file.empty()) throw InputError("rotorsim derivs: --table1-file: expected with --table1, got it alone");

  config::AircraftConfig cfg = config::load_aircraft_config(o.config);
  if (!o.altitude_m.empty()) cfg.environment.altitude_m = parse_number("--altitude-m", o.altitude_m, {-500.0, 20000.0}, "m");
  fmt::print(stderr, "rotorsim derivs: building the aircraft model ({})...\n", o.config);
  const auto t_build = std::chrono::steady_clock::now();
  const Aircraft aircraft = make_aircraft(cfg, switches);
  fmt::print(stderr, "rotorsim derivs: model built in {:.2f} s ({} inflow states, fuselage {}{}; the wake's skew matrix "
             "refreshed every frame)\n",
             std::chrono::duration<double>(std::chrono::steady_clock::now() - t_build).count(), aircraft.build.inflow_states,
             aircraft.build.fuselage_method,
             aircraft.build.fuselage_panels ? fmt::format(", {} panels", aircraft.build.fuselage_panels) : std::string());
  const double speed_m_s = speed_kt * kKnot_m_s;
  const Run run = run_once(aircraft, speed_m_s, options, oscillation_rad_s);

  // --table1: the other fuselage setting (off if this one had the interaction, else direct, the paper's).
  std::unique_ptr<Aircraft> other;
  Run other_run;
  if (o.table1) {
    config::AircraftSwitches s2 = switches;
    s2.fuselage = run.fuselage == "off" ? "direct" : "off";
    fmt::print(stderr, "rotorsim derivs: --table1: the same derivatives with fuselage {}...\n", s2.fuselage);
    other = std::make_unique<Aircraft>(make_aircraft(cfg, s2));
    other_run = run_once(*other, speed_m_s, options);
  }
  if (o.json) {
    std::string s = "{\n";
    s += fmt::format("  \"config\": {}, \"name\": {}, \"altitude_m\": {},\n", json_string(o.config), json_string(cfg.name),
                     json_number(cfg.environment.altitude_m));
    s += "  \"normalisation\": \"X, Y, Z per mass; M per Iyy; L, N primed (Ixz coupling solved: L' = (Izz dL + Ixz dN) / D, "
         "N' = (Ixz dL + Ixx dN) / D); controls per % of travel\",\n";
    const std::string body = json_run(run, aircraft, speed_m_s, "");
    s += body.substr(2, body.size() - 3);  // the run's fields at the top level
    if (o.table1) s += ",\n  \"table1_other\": " + json_run(other_run, *other, speed_m_s, "  ");
    s += "\n}\n";
    std::fputs(s.c_str(), stdout);
  } else {
    print_text(run, aircraft, speed_m_s, o);
  }
  if (o.table1) {
    const Run& nf = run.fuselage == "off" ? run : other_run;
    const Run& wf = run.fuselage == "off" ? other_run : run;
    print_table1(o.json ? stderr : stdout, table, nf, wf);  // with --json the document stays alone on stdout
  }
  if (!o.out.empty()) {
    write_csv(o.out, run);
    fmt::print(stderr, "rotorsim derivs: wrote {}\n", o.out);
  }
  std::fflush(stdout);
  set_exit_code(kExitOk);
}

const CommandRegistration kDerivs{"derivs", 48, [](CLI::App& app) {
  auto o = std::make_shared<DerivsCliOptions>();
  auto sw = std::make_shared<AircraftSwitchArgs>();
  auto* c = app.add_subcommand("derivs", "Stability and control derivatives of the trimmed aircraft (Table 1's normalisation), "
                                         "the linear system A8, B8 and its modes (docs/derivs_cli.md)");
  c->add_option("--config", o->config, "Aircraft YAML (e.g. config/bo105.yaml)")->required();
  c->add_option("--speed-kt", o->speed_kt, "Airspeed in kt, [0, 200] (the paper's Table 1: 80 kt)")->required();
  c->add_option("--altitude-m", o->altitude_m, "ISA altitude in m, [-500, 20000] (default environment.altitude_m; Table 1: 914)");
  add_aircraft_switches(c, sw);
  c->add_option("--step-scale", o->step_scale, "Multiply the perturbation steps (u, v 1 m/s; w 0.1 m/s; p, q, r 0.02 rad/s; controls 0.5 %) by K, [0.05, 5]");
  c->add_option("--periodicity-rad", o->periodicity_rad, "1P periodicity of each perturbation march in rad, [1e-8, 1e-4] "
                                                         "(default 1e-7)");
  c->add_option("--threads", o->threads, "Perturbation marches run at once, integer in [1, 20] (default 1; same results)");
  c->add_flag("--json", o->json, "One JSON document on stdout: derivatives by name, A, B, A8, B8, eigenvalues");
  c->add_option("--out", o->out, "Write a CSV: name,value,unit,unprimed,fuselage (the named derivatives, A8, B, modes)");
  c->add_flag("--table1", o->table1, "Also run the other fuselage setting (off / direct) and print Table 1 beside ours "
                                     "(on stderr with --json)");
  c->add_option("--table1-file", o->table1_file, "Table 1 CSV (default tests/data/table1_bo105.csv)");
  c->add_option("--oscillation-rad-s", o->oscillation_rad_s,
                "Also the derivatives by forced oscillation at W rad/s, [0.05, 20]: each state or control oscillated alone at "
                "the steps' amplitudes, the loads' parts in phase and in quadrature (docs/derivs_cli.md)");
  c->callback([o, sw] { run_derivs(*o, *sw); });
}};

}  // namespace
}  // namespace rotorsim::cli
