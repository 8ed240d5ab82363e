// `rotorsim fly` (issue 15 item 8, docs/fly_cli.md): the aircraft trimmed at a speed (analysis::trim_aircraft), then
// flown by aircraft_step from the trimmed state with a control schedule (per control, % from trim, piecewise
// linear in time between its rows, held after the last, 0 before the first); every output step one CSV row of the
// body states, the controls (% and blade angles) and the rotor outputs. A divergence stops the run at the first
// non-finite frame: the rows so far are flushed, a dump holds the last good state and the inputs that led there,
// exit 3. No non-finite number is ever written to the trajectory.
#include "aircraft_cli.hpp"
#include "command_registry.hpp"
#include "option_numbers.hpp"
#include "python_tools.hpp"

#include "rotorsim/aircraft/aircraft_model.hpp"
#include "rotorsim/analysis/aircraft_trim.hpp"
#include "rotorsim/config/aircraft_config.hpp"
#include "rotorsim/config/aircraft_options.hpp"
#include "rotorsim/core/errors.hpp"
#include "rotorsim/math/units.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <iterator>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace rotorsim::cli {
namespace {

using math::deg_to_rad;
using math::rad_to_deg;

// ---- strict option parsing: finite, in range; the message names option, value and range (exit 2) ----------
[[noreturn]] void bad_option(const std::string& option, const std::string& expected, const std::string& got) {
  bad_option_of("fly", option, expected, got);
}

double parse_number(const std::string& option, const std::string& text, const Interval& range, const char* unit) {
  return parse_number_of("fly", option, text, range, unit);
}

// ---- the control schedule ---------------------------------------------------------------------------------
constexpr int kControls = 4;
constexpr std::array<const char*, kControls> kControlNames = {"collective", "longitudinal", "lateral", "pedal"};
constexpr const char* kScheduleHeader = "time_s,control,pct_from_trim";
constexpr double kMaxDuration_s = 600.0;
// Row times are met at the frame instants n dt, which are not exact in binary (50 x 0.002 need not be 0.1): a row
// takes effect at the first frame within 1 ns of its time.
constexpr double kTimeTolerance_s = 1e-9;

struct ScheduleRow {
  double time_s, pct_from_trim;
  int line;
};

struct Schedule {
  std::string path;
  std::array<std::vector<ScheduleRow>, kControls> rows;  // per control, in time order
  std::size_t count() const {
    std::size_t n = 0;
    for (const auto& r : rows) n += r.size();
    return n;
  }
};

std::string trim_blanks(const std::string& s) {
  const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

// Header `time_s,control,pct_from_trim`, then rows of a time in [0, 600] s, a control name and an offset from the
// trimmed value in [-100, 100] % of travel; '#' lines and blank lines skipped. Per control the times are
// non-decreasing; two rows at one time make a step (the second holds from that instant), a third is refused.
Schedule read_schedule(const std::string& path) {
  std::ifstream in(path);
  if (!in) bad_option("--inputs", fmt::format("a readable CSV file with the header '{}'", kScheduleHeader),
                      fmt::format("'{}' (cannot open it)", path));
  Schedule s;
  s.path = path;
  std::string line;
  int n = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (trim_blanks(line).empty() || line[0] == '#') continue;
    if (!header) {
      if (trim_blanks(line) != kScheduleHeader)
        throw InputError(fmt::format("{}:{}: expected the header '{}', got '{}'", path, n, kScheduleHeader, line));
      header = true;
      continue;
    }
    std::vector<std::string> f;
    std::size_t from = 0;
    while (true) {
      const auto comma = line.find(',', from);
      f.push_back(trim_blanks(line.substr(from, comma == std::string::npos ? std::string::npos : comma - from)));
      if (comma == std::string::npos) break;
      from = comma + 1;
    }
    if (f.size() != 3)
      throw InputError(fmt::format("{}:{}: expected three fields '{}', got {} in '{}'", path, n, kScheduleHeader, f.size(), line));
    double t = 0.0, pct = 0.0;
    if (!parse_double(f[0], t) || t < 0.0 || t > kMaxDuration_s)
      throw InputError(fmt::format("{}:{}: time_s: expected a finite time in [0, {:g}] s, got '{}'", path, n, kMaxDuration_s, f[0]));
    const auto it = std::find(kControlNames.begin(), kControlNames.end(), f[1]);
    if (it == kControlNames.end())
      throw InputError(fmt::format("{}:{}: control: expected collective, longitudinal, lateral or pedal, got '{}'", path, n, f[1]));
    if (!parse_double(f[2], pct) || pct < -100.0 || pct > 100.0)
      throw InputError(fmt::format("{}:{}: pct_from_trim: expected a finite number in [-100, 100] % of travel, got '{}'", path,
                                   n, f[2]));
    std::vector<ScheduleRow>& rows = s.rows[static_cast<std::size_t>(it - kControlNames.begin())];
    if (!rows.empty() && t < rows.back().time_s)
      throw InputError(fmt::format("{}:{}: time_s: expected the rows of {} in time order (>= {:g} s, the row of line {}), got "
                                   "{:g} s", path, n, f[1], rows.back().time_s, rows.back().line, t));
    if (rows.size() >= 2 && t == rows.back().time_s && t == rows[rows.size() - 2].time_s)
      throw InputError(fmt::format("{}:{}: time_s: expected at most two rows of {} at one time (a step), got a third at {:g} s",
                                   path, n, f[1], t));
    rows.push_back({t, pct, n});
  }
  if (!header) throw InputError(fmt::format("{}:{}: expected the header '{}', got an empty file", path, n, kScheduleHeader));
  if (s.count() == 0) throw InputError(fmt::format("{}:{}: expected at least one row after the header, got none", path, n));
  return s;
}

// The offset of one control at t: 0 before its first row, linear between rows, held after its last.
double schedule_offset_pct(const std::vector<ScheduleRow>& rows, double t_s) {
  const double t = t_s + kTimeTolerance_s;
  if (rows.empty() || t < rows.front().time_s) return 0.0;
  const auto after = std::upper_bound(rows.begin(), rows.end(), t, [](double x, const ScheduleRow& r) { return x < r.time_s; });
  const ScheduleRow& a = *(after - 1);
  if (after == rows.end()) return a.pct_from_trim;
  const ScheduleRow& b = *after;  // b.time_s > t >= a.time_s: no division by zero at a step
  return a.pct_from_trim + (b.pct_from_trim - a.pct_from_trim) * (t_s - a.time_s) / (b.time_s - a.time_s);
}

double& control_of(aircraft::PilotControls& c, int k) {
  return k == 0 ? c.collective_pct : k == 1 ? c.longitudinal_pct : k == 2 ? c.lateral_pct : c.pedal_pct;
}

aircraft::PilotControls scheduled_controls(const Schedule& s, const aircraft::PilotControls& trim, double t_s) {
  aircraft::PilotControls c = trim;
  for (int k = 0; k < kControls; ++k) control_of(c, k) += schedule_offset_pct(s.rows[static_cast<std::size_t>(k)], t_s);
  return c;
}

// The schedule's controls stay in [0, 100] % everywhere when they do at every row (linear between rows, the trim
// value before the first): checked once the trim is known, naming the row.
void check_schedule_range(const Schedule& s, const aircraft::PilotControls& trim) {
  for (int k = 0; k < kControls; ++k) {
    aircraft::PilotControls t = trim;
    const double at_trim = control_of(t, k);
    for (const ScheduleRow& r : s.rows[static_cast<std::size_t>(k)]) {
      const double v = at_trim + r.pct_from_trim;
      if (!(v >= 0.0 && v <= 100.0))
        throw InputError(fmt::format("{}:{}: pct_from_trim: {} at t = {:g} s would be {:.3f} % (trim {:.3f} % {:+g} %): "
                                     "expected the control within [0, 100] % of travel, i.e. an offset in [{:.3f}, {:.3f}] %",
                                     s.path, r.line, kControlNames[static_cast<std::size_t>(k)], r.time_s, v, at_trim,
                                     r.pct_from_trim, -at_trim, 100.0 - at_trim));
    }
  }
}

// ---- the trajectory row -----------------------------------------------------------------------------------
// Column names carry their units; states as `rotorsim run --out` names them (tools/plot_traj.py reads those too).
constexpr std::array<const char*, 36> kColumns = {
    "time_s",         "north_m",       "east_m",          "down_m",       "u_m_s",       "v_m_s",
    "w_m_s",          "phi_rad",       "theta_rad",       "psi_rad",      "p_rad_s",     "q_rad_s",
    "r_rad_s",        "collective_pct", "longitudinal_pct", "lateral_pct", "pedal_pct",   "theta0_deg",
    "theta1s_deg",    "theta1c_deg",   "theta0_tr_deg",   "thrust_N",     "torque_N_m",  "power_kW",
    "beta0_deg",      "beta1c_deg",    "beta1s_deg",      "betad_deg",    "zeta0_deg",   "zeta1c_deg",
    "zeta1s_deg",     "zetad_deg",     "lambda_mean",     "tail_thrust_N", "tail_torque_N_m", "tail_power_kW"};
using Row = std::array<double, kColumns.size()>;

// The row of the instant t_n: the body state at t_n, the controls of the frame starting there, its rotor outputs.
Row make_row(double t_s, const aircraft::RigidBodyState& b, const aircraft::PilotControls& c, const aircraft::AircraftOutputs& o) {
  const rotor::RotorOutputs& r = o.rotor;
  return {t_s,
          b.position_ned_m.x(), b.position_ned_m.y(), b.position_ned_m.z(),
          b.uvw_m_s.x(), b.uvw_m_s.y(), b.uvw_m_s.z(),
          b.euler_rad.x(), b.euler_rad.y(), b.euler_rad.z(),
          b.pqr_rad_s.x(), b.pqr_rad_s.y(), b.pqr_rad_s.z(),
          c.collective_pct, c.longitudinal_pct, c.lateral_pct, c.pedal_pct,
          rad_to_deg(o.theta0_rad), rad_to_deg(o.theta1s_rad), rad_to_deg(o.theta1c_rad), rad_to_deg(o.tail_collective_rad),
          r.performance.thrust_N, r.performance.torque_N_m, 1e-3 * r.performance.power_W,
          rad_to_deg(r.flap.collective), rad_to_deg(r.flap.cos1), rad_to_deg(r.flap.sin1), rad_to_deg(r.flap.differential),
          rad_to_deg(r.lag.collective), rad_to_deg(r.lag.cos1), rad_to_deg(r.lag.sin1), rad_to_deg(r.lag.differential),
          r.lambda_mean,
          o.tail.thrust_N, o.tail.torque_N_m, 1e-3 * o.tail.power_W};
}

int first_non_finite(const Row& row) {
  for (std::size_t i = 0; i < row.size(); ++i)
    if (!std::isfinite(row[i])) return static_cast<int>(i);
  return -1;
}

std::string stem_of(const std::string& path) {
  const auto dot = path.rfind(".csv");
  return dot != std::string::npos && dot + 4 == path.size() ? path.substr(0, dot) : path;
}

// ---- the divergence dump ----------------------------------------------------------------------------------
// The last frames before a divergence (fixed ring: no allocation in the loop).
struct History {
  static constexpr int kFrames = 50;  // 0.1 s at 2 ms
  struct Entry {
    long frame;
    double t_s;
    aircraft::PilotControls controls;
    aircraft::RigidBodyState body;  // at the start of the frame
  };
  std::array<Entry, kFrames> ring{};
  long count = 0;
  void push(const Entry& e) { ring[static_cast<std::size_t>(count++ % kFrames)] = e; }
};

struct FlyOptions {
  std::string config, speed_kt, duration, inputs, out, plot, output_rate;
  std::shared_ptr<AircraftSwitchArgs> switches = std::make_shared<AircraftSwitchArgs>();
};

struct RunInfo {
  const FlyOptions* o;
  const config::AircraftBuild* build;
  double speed_kt, duration_s, dt_s;
  const analysis::AircraftTrimResult* trim;
  const Schedule* schedule;
};

void write_dump(const std::string& path, const RunInfo& info, long frame, double t_s, const std::string& what,
                const History& h, bool have_outputs, const aircraft::AircraftOutputs& last, long rows_written,
                double last_row_t_s) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) {
    fmt::print(stderr, "rotorsim fly: could not write the divergence dump '{}'\n", path);
    return;
  }
  const FlyOptions& o = *info.o;
  fmt::print(f, "rotorsim fly: DIVERGED at frame {} (t = {:.4f} s, the frame from t to t + {:g} s): {}\n", frame, t_s,
             info.dt_s, what);
  fmt::print(f, "trajectory: {} rows up to t = {:.4f} s written to {} (flushed; nothing non-finite written)\n\n",
             rows_written, last_row_t_s, o.out);
  fmt::print(f, "run: --config {} --speed-kt {:g} --duration {:g} --inputs {} --output-rate-Hz {}\n", o.config, info.speed_kt,
             info.duration_s, o.inputs.empty() ? "(none)" : o.inputs, o.output_rate.empty() ? "(default)" : o.output_rate);
  fmt::print(f, "model: {} inflow states, fuselage {}, {} panels; frame {:g} s\n", info.build->inflow_states,
             info.build->fuselage_method, info.build->fuselage_panels, info.dt_s);
  const aircraft::PilotControls& tc = info.trim->point.controls;
  fmt::print(f, "trim at {:g} kt: collective {:.4f} %, longitudinal {:.4f} %, lateral {:.4f} %, pedal {:.4f} %, pitch {:.4f} deg, "
             "roll {:.4f} deg\n\n", info.speed_kt, tc.collective_pct, tc.longitudinal_pct, tc.lateral_pct, tc.pedal_pct,
             rad_to_deg(info.trim->point.pitch_rad), rad_to_deg(info.trim->point.roll_rad));
  if (h.count > 0) {
    const History::Entry& e = h.ring[static_cast<std::size_t>((h.count - 1) % History::kFrames)];
    const aircraft::RigidBodyState& b = e.body;
    fmt::print(f, "last good state (t = {:.4f} s, the start of the frame that diverged):\n", e.t_s);
    fmt::print(f, "  position north, east, down {:.6g}, {:.6g}, {:.6g} m\n", b.position_ned_m.x(), b.position_ned_m.y(),
               b.position_ned_m.z());
    fmt::print(f, "  velocity u, v, w {:.6g}, {:.6g}, {:.6g} m/s (body axes)\n", b.uvw_m_s.x(), b.uvw_m_s.y(), b.uvw_m_s.z());
    fmt::print(f, "  attitude phi, theta, psi {:.6g}, {:.6g}, {:.6g} deg\n", rad_to_deg(b.euler_rad.x()),
               rad_to_deg(b.euler_rad.y()), rad_to_deg(b.euler_rad.z()));
    fmt::print(f, "  rates p, q, r {:.6g}, {:.6g}, {:.6g} deg/s\n", rad_to_deg(b.pqr_rad_s.x()), rad_to_deg(b.pqr_rad_s.y()),
               rad_to_deg(b.pqr_rad_s.z()));
  }
  if (have_outputs) {
    const rotor::RotorOutputs& r = last.rotor;
    fmt::print(f, "last good frame's outputs (t = {:.4f} s):\n", t_s - info.dt_s);
    fmt::print(f, "  total load about the CG: F {:.6g}, {:.6g}, {:.6g} N; M {:.6g}, {:.6g}, {:.6g} N m (body axes)\n",
               last.total.force_N.x(), last.total.force_N.y(), last.total.force_N.z(), last.total.moment_N_m.x(),
               last.total.moment_N_m.y(), last.total.moment_N_m.z());
    fmt::print(f, "  main rotor: thrust {:.6g} N, torque {:.6g} N m, power {:.6g} kW, lambda_mean {:.6g}\n",
               r.performance.thrust_N, r.performance.torque_N_m, 1e-3 * r.performance.power_W, r.lambda_mean);
    fmt::print(f, "  flap beta0, beta1c, beta1s, betad {:.5g}, {:.5g}, {:.5g}, {:.5g} deg; lag zeta0, zeta1c, zeta1s, zetad "
               "{:.5g}, {:.5g}, {:.5g}, {:.5g} deg\n", rad_to_deg(r.flap.collective), rad_to_deg(r.flap.cos1),
               rad_to_deg(r.flap.sin1), rad_to_deg(r.flap.differential), rad_to_deg(r.lag.collective),
               rad_to_deg(r.lag.cos1), rad_to_deg(r.lag.sin1), rad_to_deg(r.lag.differential));
    fmt::print(f, "  tail rotor: thrust {:.6g} N, torque {:.6g} N m\n", last.tail.thrust_N, last.tail.torque_N_m);
  }
  const long first = std::max(0L, h.count - History::kFrames);
  fmt::print(f, "\nthe last {} frames (controls applied over each frame, % of travel; body state at its start):\n",
             h.count - first);
  fmt::print(f, "frame,time_s,collective_pct,longitudinal_pct,lateral_pct,pedal_pct,u_m_s,v_m_s,w_m_s,p_deg_s,q_deg_s,r_deg_s,"
                "phi_deg,theta_deg,psi_deg\n");
  for (long i = first; i < h.count; ++i) {
    const History::Entry& e = h.ring[static_cast<std::size_t>(i % History::kFrames)];
    const aircraft::RigidBodyState& b = e.body;
    fmt::print(f, "{},{:.4f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}\n", e.frame,
               e.t_s, e.controls.collective_pct, e.controls.longitudinal_pct, e.controls.lateral_pct, e.controls.pedal_pct,
               b.uvw_m_s.x(), b.uvw_m_s.y(), b.uvw_m_s.z(), rad_to_deg(b.pqr_rad_s.x()), rad_to_deg(b.pqr_rad_s.y()),
               rad_to_deg(b.pqr_rad_s.z()), rad_to_deg(b.euler_rad.x()), rad_to_deg(b.euler_rad.y()),
               rad_to_deg(b.euler_rad.z()));
  }
  if (info.schedule) {
    fmt::print(f, "\nthe schedule ({}), per control:\n", info.schedule->path);
    for (int k = 0; k < kControls; ++k)
      for (const ScheduleRow& r : info.schedule->rows[static_cast<std::size_t>(k)])
        fmt::print(f, "  line {}: {:g} s, {}, {:+g} %\n", r.line, r.time_s, kControlNames[static_cast<std::size_t>(k)],
                   r.pct_from_trim);
  }
  std::fclose(f);
}

// ---- the command -----------------------------------------------------------------------------------------
void run_fly(const FlyOptions& o) {
  using clock = std::chrono::steady_clock;
  // 1. Options that need no model: strict numbers, the schedule's own rows.
  const double speed_kt = parse_number("--speed-kt", o.speed_kt, {0.0, 200.0}, "kt");
  const double duration_s = parse_number("--duration", o.duration, {0.0, kMaxDuration_s, true, false}, "s");
  const config::AircraftSwitches switches = o.switches->switches();
  std::unique_ptr<Schedule> schedule;
  if (!o.inputs.empty()) schedule = std::make_unique<Schedule>(read_schedule(o.inputs));
  {
    // Fail now, not after the trim; an existing file is left as it is until the flight starts.
    const bool existed = std::filesystem::exists(o.out);
    std::FILE* probe = std::fopen(o.out.c_str(), "a");
    if (!probe) bad_option("--out", "a writable file", fmt::format("'{}' (cannot open it for writing)", o.out));
    std::fclose(probe);
    if (!existed) std::filesystem::remove(o.out);
  }

  // 2. The model.
  const auto t_build = clock::now();
  const config::AircraftConfig cfg = config::load_aircraft_config(o.config);
  fmt::print(stderr, "rotorsim fly: building the aircraft from {}...\n", o.config);
  const config::AircraftBuild build = config::build_aircraft_options(cfg, switches);
  const aircraft::AircraftModel model(build.options);
  const double dt = model.dt_s();
  fmt::print(stderr, "rotorsim fly: {} inflow states, fuselage flow {}{}, frame {:g} s ({:.2f} s)\n", build.inflow_states,
             build.fuselage_method, build.fuselage_method == "off" ? "" : fmt::format(" ({} panels)", build.fuselage_panels),
             dt, std::chrono::duration<double>(clock::now() - t_build).count());

  // Output rate: a whole number of frames per output step.
  const double frame_rate_Hz = 1.0 / dt;
  double rate_Hz = std::min(100.0, frame_rate_Hz);
  if (!o.output_rate.empty()) rate_Hz = parse_number("--output-rate-Hz", o.output_rate, {0.0, frame_rate_Hz, true, false}, "Hz");
  const long every = std::lround(frame_rate_Hz / rate_Hz);
  if (every < 1 || std::abs(static_cast<double>(every) * rate_Hz - frame_rate_Hz) > 1e-9 * frame_rate_Hz)
    bad_option("--output-rate-Hz", fmt::format("a rate that divides the frame rate {:g} Hz (e.g. {:g}, {:g}, {:g}, {:g})",
                                               frame_rate_Hz, frame_rate_Hz, frame_rate_Hz / 2, frame_rate_Hz / 5, frame_rate_Hz / 10),
               fmt::format("{:g} Hz ({:.4g} frames per output)", rate_Hz, frame_rate_Hz / rate_Hz));
  // The last row at the last output instant not after --duration.
  const long n_last = every * static_cast<long>(std::floor(duration_s / (static_cast<double>(every) * dt) + 1e-9));
  if (n_last == 0)
    bad_option("--duration", fmt::format("at least one output step ({:g} s at {:g} Hz)", static_cast<double>(every) * dt, rate_Hz),
               fmt::format("{:g} s", duration_s));

  // 3. Trim.
  aircraft::AircraftState state = aircraft::make_aircraft_state(model, {});
  aircraft::AircraftWorkspace ws(model);
  analysis::FlightCondition condition;
  condition.airspeed_m_s = math::kt_to_m_s(speed_kt);
  fmt::print(stderr, "rotorsim fly: trimming in level flight at {:g} kt ({:.3f} m/s)...\n", speed_kt, condition.airspeed_m_s);
  const auto t_trim = clock::now();
  const analysis::AircraftTrimResult trim = analysis::trim_aircraft(model, condition, {}, {}, state, ws);
  const double trim_s = std::chrono::duration<double>(clock::now() - t_trim).count();
  const aircraft::PilotControls& k = trim.point.controls;
  fmt::print(stderr, "rotorsim fly: trimmed in {:.2f} s ({} iterations, {} marches, {} frames): collective {:.3f} %, "
             "longitudinal {:.3f} %, lateral {:.3f} %, pedal {:.3f} %, pitch {:.3f} deg, roll {:.3f} deg, power {:.1f} kW, "
             "largest residual {:.1e}\n", trim_s, trim.iterations, trim.residual_evaluations, trim.frames, k.collective_pct,
             k.longitudinal_pct, k.lateral_pct, k.pedal_pct, rad_to_deg(trim.point.pitch_rad), rad_to_deg(trim.point.roll_rad),
             1e-3 * trim.march.rotor.averages.power_W, trim.residual.cwiseAbs().maxCoeff());
  if (schedule) check_schedule_range(*schedule, k);

  // 4. Fly: frame n runs from t_n = n dt with the controls of t_n; the row of t_n is written before the state moves on.
  std::FILE* out = std::fopen(o.out.c_str(), "w");
  if (!out) bad_option("--out", "a writable file", fmt::format("'{}' (cannot open it for writing)", o.out));
  for (std::size_t i = 0; i < kColumns.size(); ++i) std::fprintf(out, "%s%s", i ? "," : "", kColumns[i]);
  std::fprintf(out, "\n");
  const Schedule empty;
  const Schedule& sched = schedule ? *schedule : empty;
  fmt::print(stderr, "rotorsim fly: flying {:g} s ({} frames, a row every {} frames){}...\n", static_cast<double>(n_last) * dt,
             n_last + 1, every, schedule ? fmt::format(" with {} schedule rows from {}", schedule->count(), o.inputs) : "");
  History history;
  aircraft::AircraftOutputs last{};
  bool have_last = false;
  long rows = 0;
  double last_row_t = 0.0;
  const Eigen::Vector3d still_air = Eigen::Vector3d::Zero();
  const long progress_every = std::max(1L, n_last / 10);
  fmt::memory_buffer line;
  double step_s = 0.0;  // aircraft_step alone (the real-time budget's part)
  const auto t_fly = clock::now();
  for (long n = 0; n <= n_last; ++n) {
    const double t = static_cast<double>(n) * dt;
    const aircraft::PilotControls c = scheduled_controls(sched, k, t);
    history.push({n, t, c, state.body});
    std::string diverged;
    aircraft::AircraftOutputs step_out;
    try {
      const auto t_step = clock::now();
      step_out = aircraft::aircraft_step(model, c, still_air, dt, state, ws);
      step_s += std::chrono::duration<double>(clock::now() - t_step).count();
      const Row row = make_row(t, history.ring[static_cast<std::size_t>(n % History::kFrames)].body, c, step_out);
      if (const int bad = first_non_finite(row); bad >= 0)
        diverged = fmt::format("non-finite {} ({})", kColumns[static_cast<std::size_t>(bad)], row[static_cast<std::size_t>(bad)]);
      else if (n % every == 0) {
        line.clear();  // keeps its capacity: no allocation after the first row
        for (std::size_t i = 0; i < row.size(); ++i) fmt::format_to(std::back_inserter(line), "{}{:.10g}", i ? "," : "", row[i] + 0.0);
        line.push_back('\n');  // (+ 0 above: no "-0")
        std::fwrite(line.data(), 1, line.size(), out);
        ++rows;
        last_row_t = t;
      }
    } catch (const DivergenceError& e) {
      diverged = e.what();
    }
    if (!diverged.empty()) {
      std::fclose(out);
      const double compute_s = std::chrono::duration<double>(clock::now() - t_fly).count();
      const std::string dump = stem_of(o.out) + "_divergence.txt";
      const RunInfo info{&o, &build, speed_kt, duration_s, dt, &trim, schedule.get()};
      write_dump(dump, info, n, t, diverged, history, have_last, last, rows, last_row_t);
      fmt::print(stderr, "rotorsim fly: DIVERGED at t = {:.4f} s (frame {}) after {:.2f} s of compute (time ratio {:.4f})\n", t, n,
                 compute_s, t > 0.0 ? compute_s / t : 0.0);
      if (!o.plot.empty() && rows > 1 && run_python_tool("plot_fly.py", {o.out, "-o", o.plot}) == 0)
        fmt::print(stderr, "rotorsim fly: wrote {} (the trajectory up to the divergence)\n", o.plot);
      throw DivergenceError(fmt::format("rotorsim fly: the model diverged at t = {:.4f} s (frame {}): {}; the trajectory up to "
                                        "t = {:.4f} s ({} rows) is in {}; the last good state and the inputs that led there "
                                        "are in {}", t, n, diverged, last_row_t, rows, o.out, dump));
    }
    last = step_out;
    have_last = true;
    if (n > 0 && n % progress_every == 0)
      fmt::print(stderr, "rotorsim fly: t = {:.2f} s ({:.0f} %)\n", t, 100.0 * static_cast<double>(n) / static_cast<double>(n_last));
  }
  const double compute_s = std::chrono::duration<double>(clock::now() - t_fly).count();
  std::fclose(out);
  const double simulated_s = static_cast<double>(n_last) * dt;
  fmt::print(stderr, "rotorsim fly: wrote {} ({} rows, {} columns)\n", o.out, rows, kColumns.size());
  if (!o.plot.empty()) {
    if (run_python_tool("plot_fly.py", {o.out, "-o", o.plot}) != 0) {
      set_exit_code(kExitFailure);
      return;
    }
    fmt::print(stderr, "rotorsim fly: wrote {}\n", o.plot);
  }
  const aircraft::RigidBodyState& b = state.body;
  fmt::print("rotorsim fly: {:g} s from the {:g} kt trim ({} frames of {:g} s): at the end u, v, w {:.3f}, {:.3f}, {:.3f} m/s, "
             "p, q, r {:.3f}, {:.3f}, {:.3f} deg/s, phi, theta, psi {:.3f}, {:.3f}, {:.3f} deg\n", simulated_s, speed_kt, n_last + 1,
             dt, b.uvw_m_s.x(), b.uvw_m_s.y(), b.uvw_m_s.z(), rad_to_deg(b.pqr_rad_s.x()), rad_to_deg(b.pqr_rad_s.y()),
             rad_to_deg(b.pqr_rad_s.z()), rad_to_deg(b.euler_rad.x()), rad_to_deg(b.euler_rad.y()), rad_to_deg(b.euler_rad.z()));
  fmt::print("rotorsim fly: compute {:.3f} s for {:.3f} s simulated: time ratio {:.4f} (aircraft_step alone {:.4f}; trim {:.2f} s)\n",
             compute_s, simulated_s, compute_s / simulated_s, step_s / simulated_s, trim_s);
  set_exit_code(kExitOk);
}

const CommandRegistration kFly{"fly", 47, [](CLI::App& app) {
  auto o = std::make_shared<FlyOptions>();
  auto* c = app.add_subcommand("fly", "Trim the aircraft at a speed, then fly it from the trim with a control schedule; the "
                                      "trajectory (states, controls, rotor outputs) to a CSV (docs/fly_cli.md)");
  c->add_option("--config", o->config, "Aircraft YAML (e.g. config/bo105.yaml)")->required();
  c->add_option("--speed-kt", o->speed_kt, "Trim airspeed in kt, level flight in still air, [0, 200] (0: hover)")->required();
  c->add_option("--duration", o->duration, "Simulated time in s after the trim, (0, 600]")->required();
  c->add_option("--inputs", o->inputs, "Control schedule CSV, header time_s,control,pct_from_trim: time in s, control "
                                       "collective|longitudinal|lateral|pedal, offset from the trimmed value in % of travel; "
                                       "piecewise linear between a control's rows, held after its last, 0 before its first "
                                       "(default: none, the controls stay at the trim)");
  c->add_option("--out", o->out, "Trajectory CSV: a row per output step, units in the column names (docs/fly_cli.md)")->required();
  c->add_option("--plot", o->plot, "Also write a PNG of the trajectory (tools/plot_fly.py: numpy, matplotlib)");
  c->add_option("--output-rate-Hz", o->output_rate, "Rows per simulated second, in Hz, dividing the frame rate (default 100; "
                                                    "500 = every 2 ms frame)");
  add_aircraft_switches(c, o->switches);
  c->callback([o] { run_fly(*o); });
}};

}  // namespace
}  // namespace rotorsim::cli
