// `rotorsim trim`: the free-flight trim of the aircraft (issue 15 item 8, docs/trim_cli.md): one airspeed or a
// sweep over the advance ratio, the four pilot controls (deg and % of travel), the attitudes, main-rotor power and
// thrust, first-harmonic flapping, iterations and residuals; a table on stdout, one JSON document (--json) or a CSV
// (--out); a sweep plot (--plot) of the paper's Fig. 9 quantities with and without the fuselage interaction.
// The model: config::build_aircraft_options (the one place the file becomes physics options) with the aircraft
// switches of aircraft_cli.hpp; the trim: analysis::trim_aircraft / trim_aircraft_sweep (KINSOL; a sweep point starts
// from the previous point's solution and state).
// Conventions: mu = V / (Omega R) (the airspeed over the main rotor's tip speed, not V cos(alpha) / (Omega R));
// theta(psi) = theta0 + theta1c cos psi + theta1s sin psi at the blade's reference (theta0 at 0.75 R, where the
// linear twist is zero); pitch Theta nose-up +, roll Phi starboard side down +; flapping beta1c, beta1s the
// multi-blade coordinates of the equivalent tip angles (eq 61).
#include "aircraft_cli.hpp"
#include "command_registry.hpp"
#include "json_text.hpp"
#include "option_numbers.hpp"
#include "whole_frame_aircraft.hpp"
#include "python_tools.hpp"

#include "rotorsim/analysis/aircraft_trim.hpp"
#include "rotorsim/config/aircraft_config.hpp"
#include "rotorsim/config/aircraft_options.hpp"
#include "rotorsim/core/errors.hpp"
#include "rotorsim/math/units.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <unistd.h>

namespace rotorsim::cli {
namespace {

using math::deg_to_rad;
using math::rad_to_deg;
constexpr double kKnot_m_s = 0.514444;  // 1 kt = 1852 m / 3600 s
constexpr double kMaxSpeed_kt = 200.0;
constexpr double kMaxMu = 0.5;
constexpr std::size_t kMaxSweepPoints = 100;

// ---- strict option parsing: finite, in range; the message names option, value and range (exit 2) ----------
[[noreturn]] void bad_option(const std::string& option, const std::string& expected, const std::string& got) {
  bad_option_of("trim", option, expected, got);
}

double parse_number(const std::string& option, const std::string& text, const Interval& range, const char* unit = "") {
  return parse_number_of("trim", option, text, range, unit);
}

// --sweep-mu A:B:STEP -> A, A + STEP, ..., the last at most B (B itself when (B - A) / STEP is whole to 1e-9).
std::vector<double> parse_sweep(const std::string& text) {
  const char* form = "A:B:STEP (advance ratios, 0 <= A <= B <= 0.5, STEP > 0, at most 100 points)";
  const auto c1 = text.find(':');
  const auto c2 = c1 == std::string::npos ? std::string::npos : text.find(':', c1 + 1);
  if (c1 == std::string::npos || c2 == std::string::npos || text.find(':', c2 + 1) != std::string::npos)
    bad_option("--sweep-mu", form, "'" + text + "'");
  const double a = parse_number("--sweep-mu", text.substr(0, c1), {0.0, kMaxMu});
  const double b = parse_number("--sweep-mu", text.substr(c1 + 1, c2 - c1 - 1), {0.0, kMaxMu});
  const double step = parse_number("--sweep-mu", text.substr(c2 + 1), {0.0, kMaxMu, true, false});
  if (a > b) bad_option("--sweep-mu", fmt::format("{}: A <= B", form), fmt::format("A = {:g} > B = {:g}", a, b));
  const double n_steps = std::floor((b - a) / step + 1e-9);
  if (n_steps + 1.0 > static_cast<double>(kMaxSweepPoints))
    bad_option("--sweep-mu", form, fmt::format("'{}' ({:.0f} points)", text, n_steps + 1.0));
  std::vector<double> mu;
  for (int k = 0; k <= static_cast<int>(n_steps); ++k) mu.push_back(std::min(a + k * step, b));
  return mu;
}

struct TrimCliOptions {
  std::string config;
  std::string speed_kt, mu, sweep_mu, altitude_m, climb_deg, sideslip_deg, turn_rate_deg_s, max_iterations;
  std::string out, plot;
  bool json = false;
};

// ---- one trimmed point, as printed ---------------------------------------------------------------------------
struct Row {
  std::string fuselage;  // off | direct | neumann: the model it was trimmed with
  std::string start;     // cold (default guess), warm (from the previous point), retry (cold after a failed warm start)
  double mu = 0, speed_kt = 0, seconds = 0;
  analysis::AircraftTrimResult r;
};

double residual_max(const analysis::AircraftTrimResult& r) { return r.residual.cwiseAbs().maxCoeff(); }

// The model a sweep runs on, and what it was built from.
using Aircraft = WholeFrameAircraft;
Aircraft make_aircraft(const config::AircraftConfig& cfg, const config::AircraftSwitches& switches) {
  return make_whole_frame_aircraft(cfg, switches);
}

// Progress on stderr after each point (point k of n, speed, iterations, seconds): a bar redrawn in place on a
// terminal, one line per point otherwise (a log). It records the rows; `offset` maps the index of a sweep that
// resumes at a later point (after a cold restart, below) to the whole sweep's.
class ProgressBar final : public analysis::TrimProgress {
 public:
  ProgressBar(std::string label, std::vector<double> mu, double omega_R_m_s, std::vector<Row>* rows, std::string fuselage)
      : label_(std::move(label)), mu_(std::move(mu)), omega_R_(omega_R_m_s), rows_(rows), fuselage_(std::move(fuselage)),
        tty_(::isatty(STDERR_FILENO) == 1), start_(Clock::now()), last_(start_) {}
  std::size_t offset = 0;
  std::string start = "cold";  // how the next point starts: cold (the default guess), warm (the previous point), retry
  void announce(std::size_t k) const {
    if (tty_) return;  // the bar says it
    fmt::print(stderr, "rotorsim trim: {}: trimming point {}/{} at {:.1f} kt (mu {:.4f}, {} start)...\n", label_, k + 1,
               mu_.size(), mu_[k] * omega_R_ / kKnot_m_s, mu_[k], start == "warm" ? "warm" : "cold");
  }
  void trimmed(std::size_t local, std::size_t, const analysis::AircraftTrimResult& r,
               const aircraft::AircraftState&) override {
    const std::size_t index = offset + local, count = mu_.size();
    const Clock::time_point now = Clock::now();
    Row row;
    row.fuselage = fuselage_;
    row.start = start;
    row.mu = mu_[index];
    row.speed_kt = r.condition.airspeed_m_s / kKnot_m_s;
    row.seconds = std::chrono::duration<double>(now - last_).count();
    row.r = r;
    rows_->push_back(row);
    last_ = now;
    start = "warm";
    const int width = 30, done = static_cast<int>(std::lround(width * static_cast<double>(index + 1) / count));
    fmt::print(stderr, "{}rotorsim trim [{}{}] {}: point {}/{}, {:.1f} kt (mu {:.4f}): {} iterations, residual {:.1e}, "
               "{:.2f} s (total {:.1f} s){}",
               tty_ ? "\r" : "", std::string(static_cast<std::size_t>(done), '#'),
               std::string(static_cast<std::size_t>(width - done), '.'), label_, index + 1, count, row.speed_kt, row.mu,
               r.iterations, residual_max(r), row.seconds, std::chrono::duration<double>(now - start_).count(),
               tty_ ? "   " : "\n");
    if (index + 1 < count) announce(index + 1);
    else if (tty_) fmt::print(stderr, "\n");
  }

 private:
  using Clock = std::chrono::steady_clock;
  std::string label_;
  std::vector<double> mu_;
  double omega_R_;
  std::vector<Row>* rows_;
  std::string fuselage_;
  bool tty_;
  Clock::time_point start_, last_;
};

// Trims the points in order on `a`: analysis::trim_aircraft_sweep, each point warm-started from the previous
// point's solution and state (the first from the default guess, cold). A warm-started point that fails to trim
// is tried once more cold (default guess, a fresh state) before the command gives up, and the sweep resumes warm
// after it: the empennage's in-wake switch makes the trim residual jump near mu 0.2-0.25 (the tailplane leaves the
// skewed wake column: docs/trim_cli.md), where a warm Newton step across the jump can stall KINSOL's line search
// although the point trims from cold. The rows (the progress saw them) are kept when a point fails for good.
void trim_points(const Aircraft& a, const analysis::FlightCondition& condition, const std::vector<double>& mu,
                 const analysis::AircraftTrimOptions& options, const std::string& label, std::vector<Row>& rows) {
  std::vector<double> speeds;
  for (double m : mu) speeds.push_back(m * a.omega_R_m_s);
  const auto fresh_state = [&] {
    return aircraft::make_aircraft_state(*a.model, analysis::trim_body_state(condition, 0.0, 0.0));
  };
  aircraft::AircraftState state = fresh_state();
  aircraft::AircraftWorkspace ws(*a.model);
  ProgressBar bar(label, mu, a.omega_R_m_s, &rows, a.build.fuselage_method);
  bar.announce(0);
  const std::size_t rows_before = rows.size();
  analysis::AircraftTrimPoint guess;  // the default guess (aircraft_trim.hpp): cold
  std::size_t next = 0;
  while (next < speeds.size()) {
    bar.offset = next;
    const std::vector<double> rest(speeds.begin() + static_cast<std::ptrdiff_t>(next), speeds.end());
    try {
      if (rest.size() == 1) {
        // One point: the trim itself (its error without the sweep's "point 1 of 1" prefix).
        analysis::FlightCondition c = condition;
        c.airspeed_m_s = rest[0];
        bar.trimmed(0, 1, analysis::trim_aircraft(*a.model, c, options, guess, state, ws), state);
      } else {
        analysis::trim_aircraft_sweep(*a.model, condition, rest, options, guess, state, ws, &bar);
      }
      return;
    } catch (const InputError& warm) {
      const std::size_t k = rows.size() - rows_before;  // the failing point (the progress saw those before it)
      if (bar.start != "warm") throw;                   // a cold start failed: nothing else to try
      fmt::print(stderr, "rotorsim trim: {}: point {}/{} ({:.1f} kt) did not trim from point {}'s solution; trying it "
                 "once more from the cold guess and a fresh state...\n", label, k + 1, mu.size(), speeds[k] / kKnot_m_s, k);
      state = fresh_state();
      bar.offset = k;
      bar.start = "retry";
      analysis::FlightCondition c = condition;
      c.airspeed_m_s = speeds[k];
      try {
        bar.trimmed(0, 1, analysis::trim_aircraft(*a.model, c, options, {}, state, ws), state);
      } catch (const InputError& cold) {
        throw InputError(fmt::format("{}: point {}/{} (mu {:g}): warm start from point {}: {} || cold restart: {}", label, k + 1,
                                     mu.size(), mu[k], k, warm.what(), cold.what()));
      }
      guess = rows.back().r.point;
      next = k + 1;
    }
  }
}

// ---- outputs ---------------------------------------------------------------------------------------------------

// The printed quantities of a row, in the CSV's order (the 14 columns first, then ours).
struct Column {
  const char* name;
  double (*value)(const Row&);
  const char* format;
};
double deg(double rad) { return rad_to_deg(rad); }
const Column kColumns[] = {
    {"mu", [](const Row& w) { return w.mu; }, "{:.6f}"},
    {"speed_kt", [](const Row& w) { return w.speed_kt; }, "{:.4f}"},
    {"theta0_deg", [](const Row& w) { return deg(w.r.theta0_rad); }, "{:.5f}"},
    {"theta1s_deg", [](const Row& w) { return deg(w.r.theta1s_rad); }, "{:.5f}"},
    {"theta1c_deg", [](const Row& w) { return deg(w.r.theta1c_rad); }, "{:.5f}"},
    {"theta0_tr_deg", [](const Row& w) { return deg(w.r.tail_collective_rad); }, "{:.5f}"},
    {"pitch_deg", [](const Row& w) { return deg(w.r.point.pitch_rad); }, "{:.5f}"},
    {"roll_deg", [](const Row& w) { return deg(w.r.point.roll_rad); }, "{:.5f}"},
    {"power_kW", [](const Row& w) { return 1e-3 * w.r.march.rotor.averages.power_W; }, "{:.4f}"},
    {"thrust_N", [](const Row& w) { return w.r.march.rotor.averages.thrust_N; }, "{:.3f}"},
    {"beta1c_deg", [](const Row& w) { return deg(w.r.march.rotor.averages.flap.cos1); }, "{:.5f}"},
    {"beta1s_deg", [](const Row& w) { return deg(w.r.march.rotor.averages.flap.sin1); }, "{:.5f}"},
    {"iterations", [](const Row& w) { return static_cast<double>(w.r.iterations); }, "{:.0f}"},
    {"residual", [](const Row& w) { return residual_max(w.r); }, "{:.4e}"},
    // Ours: the controls in % of travel, the periodicity, the work, the tail rotor, the air speed in m/s.
    {"collective_pct", [](const Row& w) { return w.r.point.controls.collective_pct; }, "{:.4f}"},
    {"longitudinal_pct", [](const Row& w) { return w.r.point.controls.longitudinal_pct; }, "{:.4f}"},
    {"lateral_pct", [](const Row& w) { return w.r.point.controls.lateral_pct; }, "{:.4f}"},
    {"pedal_pct", [](const Row& w) { return w.r.point.controls.pedal_pct; }, "{:.4f}"},
    {"periodicity_error_rad", [](const Row& w) { return w.r.march.rotor.periodicity_error_rad; }, "{:.4e}"},
    {"residual_evaluations", [](const Row& w) { return static_cast<double>(w.r.residual_evaluations); }, "{:.0f}"},
    {"frames", [](const Row& w) { return static_cast<double>(w.r.frames); }, "{:.0f}"},
    {"trim_s", [](const Row& w) { return w.seconds; }, "{:.3f}"},
    {"speed_m_s", [](const Row& w) { return w.r.condition.airspeed_m_s; }, "{:.5f}"},
    {"tail_thrust_N", [](const Row& w) { return w.r.march.tail_rotor_thrust_N; }, "{:.3f}"},
    {"tail_power_kW", [](const Row& w) { return 1e-3 * w.r.march.tail_rotor_power_W; }, "{:.4f}"},
    {"fuselage_Z_N", [](const Row& w) { return w.r.march.fuselage.force_N.z(); }, "{:.3f}"},
};

std::string cell(const Column& c, const Row& w) {
  const double v = c.value(w);
  return std::isfinite(v) ? fmt::format(fmt::runtime(c.format), v) : "nan";
}

void write_csv(const std::string& path, const std::vector<Row>& rows) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw InputError(fmt::format("rotorsim trim: --out: expected a writable file, got an error opening '{}'", path));
  for (const Column& c : kColumns) std::fprintf(f, "%s,", c.name);
  std::fprintf(f, "start,fuselage\n");
  for (const Row& w : rows) {
    for (const Column& c : kColumns) std::fprintf(f, "%s,", cell(c, w).c_str());
    std::fprintf(f, "%s,%s\n", w.start.c_str(), w.fuselage.c_str());
  }
  std::fclose(f);
}

struct Header {
  std::string config, name;
  const Aircraft* aircraft = nullptr;
  double altitude_m = 0, climb_deg = 0, sideslip_deg = 0, turn_rate_deg_s = 0, tolerance = 0, total_s = 0;
};

std::string modes_text(const rotor::RotorOptions& o) {
  return fmt::format("{},{},{}", o.modes_per_dof[0], o.modes_per_dof[1], o.modes_per_dof[2]);
}

void print_table(const Header& h, const std::vector<Row>& rows) {
  const aircraft::AircraftOptions& o = h.aircraft->build.options;
  const double weight = o.mass.mass_kg * o.gravity_m_s2;
  fmt::print("rotorsim trim: {} ({}): {} inflow states, wake distortion {}, {} elements, modes {} (flap, lag, torsion), "
             "fuselage {}\n",
             h.name, h.config, h.aircraft->build.inflow_states, o.main_rotor.peters_he.distortion.enabled ? "on" : "off",
             o.main_rotor.n_elements, modes_text(o.main_rotor), h.aircraft->build.fuselage_method);
  fmt::print("  air: ISA {:g} m, density {:.5f} kg/m^3; mass {:g} kg (weight {:.1f} N); Omega R {:.3f} m/s; {:.0f} frames "
             "per revolution (dt {:.5f} ms)\n",
             h.altitude_m, o.main_rotor.density_kg_m3, o.mass.mass_kg, weight, h.aircraft->omega_R_m_s,
             h.aircraft->frames_per_revolution, 1e3 * o.main_rotor.dt_s);
  fmt::print("  condition: climb {:g} deg, sideslip {:g} deg, turn rate {:g} deg/s; mu = V / (Omega R); trim tolerance "
             "{:g} (max |scaled residual|: accelerations / g, angular / (g / R))\n",
             h.climb_deg, h.sideslip_deg, h.turn_rate_deg_s, h.tolerance);
  fmt::print("  {:>7} {:>8} {:>15} {:>15} {:>15} {:>15} {:>8} {:>8} {:>8} {:>9} {:>7} {:>7} {:>4} {:>8} {:>8} {:>6} {}\n", "mu",
             "V_kt", "theta0_deg (%)", "theta1s_deg (%)", "theta1c_deg (%)", "tail_deg (%)", "pitch", "roll", "power_kW",
             "thrust_N", "beta1c", "beta1s", "iter", "residual", "period", "time_s", "start, fuselage");
  for (const Row& w : rows) {
    const analysis::AircraftTrimResult& r = w.r;
    const aircraft::PilotControls& k = r.point.controls;
    const analysis::RevolutionAverages& a = r.march.rotor.averages;
    const auto ctl = [](double rad, double pct) { return fmt::format("{:7.3f} ({:5.1f})", deg(rad), pct); };
    fmt::print("  {:7.4f} {:8.2f} {:>15} {:>15} {:>15} {:>15} {:8.3f} {:8.3f} {:8.1f} {:9.1f} {:7.3f} {:7.3f} {:4d} {:8.1e} "
               "{:8.1e} {:6.2f} {}, {}\n",
               w.mu, w.speed_kt, ctl(r.theta0_rad, k.collective_pct), ctl(r.theta1s_rad, k.longitudinal_pct),
               ctl(r.theta1c_rad, k.lateral_pct), ctl(r.tail_collective_rad, k.pedal_pct), deg(r.point.pitch_rad),
               deg(r.point.roll_rad), 1e-3 * a.power_W, a.thrust_N, deg(a.flap.cos1), deg(a.flap.sin1), r.iterations,
               residual_max(r), r.march.rotor.periodicity_error_rad, w.seconds, w.start, w.fuselage);
  }
  fmt::print("  (angles in deg, controls also in % of travel; pitch nose-up +, roll starboard down +; period = the 1P "
             "periodicity error in rad; trimmed in {:.2f} s)\n",
             h.total_s);
}

void print_json(const Header& h, const std::vector<Row>& rows) {
  const aircraft::AircraftOptions& o = h.aircraft->build.options;
  std::string s = "{\n";
  s += fmt::format("  \"config\": {}, \"name\": {},\n", json_string(h.config), json_string(h.name));
  s += fmt::format("  \"model\": {{\"fuselage\": {}, \"inflow_states\": {}, \"wake_distortion\": {}, \"elements\": {}, "
                   "\"modes_per_dof\": [{}], \"frames_per_revolution\": {}, \"dt_s\": {}}},\n",
                   json_string(h.aircraft->build.fuselage_method), h.aircraft->build.inflow_states,
                   o.main_rotor.peters_he.distortion.enabled ? "true" : "false", o.main_rotor.n_elements,
                   modes_text(o.main_rotor), json_number(h.aircraft->frames_per_revolution), json_number(o.main_rotor.dt_s));
  s += fmt::format("  \"air\": {{\"altitude_m\": {}, \"density_kg_m3\": {}}}, \"mass_kg\": {}, \"weight_N\": {}, "
                   "\"omega_R_m_s\": {},\n",
                   json_number(h.altitude_m), json_number(o.main_rotor.density_kg_m3), json_number(o.mass.mass_kg),
                   json_number(o.mass.mass_kg * o.gravity_m_s2), json_number(h.aircraft->omega_R_m_s));
  s += fmt::format("  \"condition\": {{\"climb_deg\": {}, \"sideslip_deg\": {}, \"turn_rate_deg_s\": {}}}, \"tolerance\": "
                   "{}, \"total_s\": {},\n",
                   json_number(h.climb_deg), json_number(h.sideslip_deg), json_number(h.turn_rate_deg_s),
                   json_number(h.tolerance), json_number(h.total_s));
  s += "  \"points\": [";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& w = rows[i];
    s += i ? ",\n    {" : "\n    {";
    for (const Column& c : kColumns) s += fmt::format("\"{}\": {}, ", c.name, json_number(c.value(w)));
    std::string res;
    for (int k = 0; k < 6; ++k) res += fmt::format("{}{}", k ? ", " : "", json_number(w.r.residual(k)));
    s += fmt::format("\"residuals\": [{}], \"converged\": {}, \"periodic\": {}, \"start\": {}, \"fuselage\": {}}}", res,
                     w.r.converged ? "true" : "false", w.r.march.rotor.periodic ? "true" : "false", json_string(w.start),
                     json_string(w.fuselage));
  }
  s += "\n  ]\n}\n";
  std::fputs(s.c_str(), stdout);
  std::fflush(stdout);
}

// ---- the command -----------------------------------------------------------------------------------------------
void run_trim(const TrimCliOptions& o, const AircraftSwitchArgs& sw) {
  using Clock = std::chrono::steady_clock;
  // 1. Options that need no configuration.
  const int given = !o.speed_kt.empty() + !o.mu.empty() + !o.sweep_mu.empty();
  if (given != 1)
    throw InputError(fmt::format("rotorsim trim: --speed-kt, --mu and --sweep-mu: expected exactly one of them, got {}",
                                 given == 0 ? "none" : std::to_string(given)));
  std::vector<double> mu;  // the points as advance ratios; --speed-kt is turned into one below (needs Omega R)
  double speed_kt = -1.0;
  if (!o.speed_kt.empty()) speed_kt = parse_number("--speed-kt", o.speed_kt, {0.0, kMaxSpeed_kt}, "kt");
  if (!o.mu.empty()) mu.push_back(parse_number("--mu", o.mu, {0.0, kMaxMu}));
  if (!o.sweep_mu.empty()) mu = parse_sweep(o.sweep_mu);
  analysis::FlightCondition condition;
  const double climb_deg = o.climb_deg.empty() ? 0.0 : parse_number("--climb-deg", o.climb_deg, {-90.0, 90.0, true, true}, "deg");
  const double sideslip_deg =
      o.sideslip_deg.empty() ? 0.0 : parse_number("--sideslip-deg", o.sideslip_deg, {-90.0, 90.0, true, true}, "deg");
  const double turn_deg_s =
      o.turn_rate_deg_s.empty() ? 0.0 : parse_number("--turn-rate-deg-s", o.turn_rate_deg_s, {-30.0, 30.0}, "deg/s");
  condition.flight_path_rad = deg_to_rad(climb_deg);
  condition.sideslip_rad = deg_to_rad(sideslip_deg);
  condition.turn_rate_rad_s = deg_to_rad(turn_deg_s);
  analysis::AircraftTrimOptions trim_options;
  if (!o.max_iterations.empty()) {
    const double n = parse_number("--max-iterations", o.max_iterations, {1.0, 200.0});
    if (std::floor(n) != n) bad_option("--max-iterations", "an integer in [1, 200]", "'" + o.max_iterations + "'");
    trim_options.max_iterations = static_cast<int>(n);
  }
  if (o.json && !o.out.empty())
    throw InputError("rotorsim trim: --json and --out: expected at most one of them (JSON on stdout or a CSV file), got both");
  if (!o.plot.empty() && o.out.empty())
    throw InputError("rotorsim trim: --plot: expected with --out (the CSV it plots), got it alone");
  if (!o.plot.empty() && o.sweep_mu.empty())
    throw InputError("rotorsim trim: --plot: expected with --sweep-mu (it plots the trim against mu), got a single point");
  if (!o.plot.empty() && mu.size() < 2)
    bad_option("--sweep-mu", "at least two points with --plot", fmt::format("'{}' (1 point)", o.sweep_mu));
  const config::AircraftSwitches switches = sw.switches();
  if (!o.out.empty()) {
    // Refused before the trim, not after it (opened for appending: an existing file is kept until the end).
    std::FILE* f = std::fopen(o.out.c_str(), "a");
    if (!f) throw InputError(fmt::format("rotorsim trim: --out: expected a writable file, got an error opening '{}'", o.out));
    std::fclose(f);
  }

  // 2. The configuration: the altitude replaces environment.altitude_m before the build (the file's range).
  config::AircraftConfig cfg = config::load_aircraft_config(o.config);
  if (!o.altitude_m.empty()) cfg.environment.altitude_m = parse_number("--altitude-m", o.altitude_m, {-500.0, 20000.0}, "m");
  fmt::print(stderr, "rotorsim trim: building the aircraft model ({})...\n", o.config);
  const Clock::time_point t_build = Clock::now();
  const Aircraft aircraft = make_aircraft(cfg, switches);
  fmt::print(stderr, "rotorsim trim: model built in {:.2f} s ({} inflow states, fuselage {}{})\n",
             std::chrono::duration<double>(Clock::now() - t_build).count(), aircraft.build.inflow_states,
             aircraft.build.fuselage_method,
             aircraft.build.fuselage_panels ? fmt::format(", {} panels", aircraft.build.fuselage_panels) : std::string());
  if (speed_kt >= 0.0) mu.push_back(speed_kt * kKnot_m_s / aircraft.omega_R_m_s);

  // 3. The trim (and for a sweep plot the same sweep with the fuselage interaction off).
  std::vector<Row> rows;
  const Clock::time_point t0 = Clock::now();
  const auto finish = [&] {
    Header h;
    h.config = o.config;
    h.name = cfg.name;
    h.aircraft = &aircraft;
    h.altitude_m = cfg.environment.altitude_m;
    h.climb_deg = climb_deg;
    h.sideslip_deg = sideslip_deg;
    h.turn_rate_deg_s = turn_deg_s;
    h.tolerance = trim_options.relative_tolerance;
    h.total_s = std::chrono::duration<double>(Clock::now() - t0).count();
    if (o.json) print_json(h, rows);
    else print_table(h, rows);
    if (!o.out.empty()) {
      write_csv(o.out, rows);
      fmt::print(stderr, "rotorsim trim: wrote {} ({} rows)\n", o.out, rows.size());
    }
  };
  try {
    trim_points(aircraft, condition, mu, trim_options, "fuselage " + aircraft.build.fuselage_method, rows);
    if (!o.plot.empty()) {
      if (aircraft.build.fuselage_method == "off") {
        fmt::print(stderr, "rotorsim trim: --plot: the fuselage interaction is already off: one sweep plotted\n");
      } else {
        config::AircraftSwitches off = switches;
        off.fuselage = "off";
        fmt::print(stderr, "rotorsim trim: --plot: the same sweep with the fuselage interaction off, for the comparison...\n");
        const Aircraft isolated = make_aircraft(cfg, off);
        trim_points(isolated, condition, mu, trim_options, "fuselage off", rows);
      }
    }
  } catch (const InputError&) {
    // An unreachable point: what was trimmed before it is printed, then the trim's message (exit 2).
    if (!rows.empty()) finish();
    throw;
  } catch (const DivergenceError&) {
    // The aircraft diverged at every trial point of a trim (exit 3): the points before it are printed first.
    if (!rows.empty()) finish();
    throw;
  }
  finish();
  if (!o.plot.empty()) {
    if (run_python_tool("plot_trim.py", {o.out, o.plot}) != 0) {
      set_exit_code(kExitFailure);
      return;
    }
    fmt::print(stderr, "rotorsim trim: wrote {}\n", o.plot);
  }
  set_exit_code(kExitOk);
}

const CommandRegistration kTrim{"trim", 46, [](CLI::App& app) {
  auto o = std::make_shared<TrimCliOptions>();
  auto sw = std::make_shared<AircraftSwitchArgs>();
  auto* c = app.add_subcommand("trim", "Free-flight trim of the aircraft at one airspeed or over a sweep of mu: controls, "
                                       "attitudes, power, thrust, flapping, residuals (docs/trim_cli.md)");
  c->add_option("--config", o->config, "Aircraft YAML (e.g. config/bo105.yaml)")->required();
  c->add_option("--speed-kt", o->speed_kt, "Airspeed in kt, [0, 200] (one of --speed-kt, --mu, --sweep-mu)");
  c->add_option("--mu", o->mu, "Advance ratio mu = V / (Omega R) (airspeed over the main rotor's tip speed), [0, 0.5]");
  c->add_option("--sweep-mu", o->sweep_mu, "Sweep A:B:STEP of mu = V / (Omega R): A, A+STEP, ... up to B; 0 <= A <= B <= 0.5, "
                                           "STEP > 0, at most 100 points; each point starts from the previous trim");
  c->add_option("--altitude-m", o->altitude_m, "ISA altitude in m, [-500, 20000] (default environment.altitude_m of the config)");
  c->add_option("--climb-deg", o->climb_deg, "Flight-path angle in deg, climb +, (-90, 90) (default 0: level)");
  c->add_option("--sideslip-deg", o->sideslip_deg, "Sideslip beta = asin(v / V) in deg, (-90, 90) (default 0)");
  c->add_option("--turn-rate-deg-s", o->turn_rate_deg_s, "Heading rate in deg/s, starboard +, [-30, 30] (default 0: straight)");
  add_aircraft_switches(c, sw);
  c->add_option("--max-iterations", o->max_iterations, "Newton iterations per point, integer in [1, 200] (default 30)");
  c->add_flag("--json", o->json, "Write the results as one JSON document on stdout (instead of the table)");
  c->add_option("--out", o->out, "Also write a CSV: mu, speed_kt, theta0_deg, theta1s_deg, theta1c_deg, theta0_tr_deg, "
                                 "pitch_deg, roll_deg, power_kW, thrust_N, beta1c_deg, beta1s_deg, iterations, residual, then "
                                 "the controls in %, periodicity, work, tail rotor, and a last column fuselage");
  c->add_option("--plot", o->plot, "With --sweep-mu and --out: a PNG (tools/plot_trim.py) of the paper's Fig. 9 quantities "
                                   "against mu WITH and WITHOUT the fuselage interaction: the sweep is trimmed a second "
                                   "time with --fuselage off and both go into the CSV (column fuselage)");
  c->callback([o, sw] { run_trim(*o, *sw); });
}};

}  // namespace
}  // namespace rotorsim::cli
