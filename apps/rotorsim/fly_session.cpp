// See fly_session.hpp. Moved here from cmd_fly.cpp (issue 16 item 2) so `rotorsim fly` and `rotorsim response` run
// one loop; fly's output is unchanged.
#include "fly_session.hpp"

#include "option_numbers.hpp"

#include "rotorsim/core/errors.hpp"
#include "rotorsim/math/units.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <string>
#include <utility>

namespace rotorsim::cli {
namespace {

using math::rad_to_deg;

// A progress line on stderr unless the caller draws its own (spec.quiet: rotorsim batch).
template <typename... Args>
void say(const FlightSpec& o, fmt::format_string<Args...> f, Args&&... args) {
  if (!o.quiet) fmt::print(stderr, f, std::forward<Args>(args)...);
}

void report(const FlightSpec& o, FlightStage stage, double fraction) {
  if (o.on_stage) o.on_stage(stage, fraction);
}


// Row times are met at the frame instants n dt, which are not exact in binary (50 x 0.002 need not be 0.1): a row
// takes effect at the first frame within 1 ns of its time.
constexpr double kTimeTolerance_s = 1e-9;

double& control_of(aircraft::PilotControls& c, int k) {
  return k == 0 ? c.collective_pct : k == 1 ? c.longitudinal_pct : k == 2 ? c.lateral_pct : c.pedal_pct;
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

struct RunInfo {
  const FlightSpec* spec;
  const config::AircraftBuild* build;
  double dt_s;
  const analysis::AircraftTrimResult* trim;
};

void write_dump(const std::string& path, const RunInfo& info, long frame, double t_s, const std::string& what,
                const History& h, bool have_outputs, const aircraft::AircraftOutputs& last, long rows_written,
                double last_row_t_s) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) {
    fmt::print(stderr, "rotorsim {}: could not write the divergence dump '{}'\n", info.spec->command, path);
    return;
  }
  const FlightSpec& o = *info.spec;
  fmt::print(f, "rotorsim {}: DIVERGED at frame {} (t = {:.4f} s, the frame from t to t + {:g} s): {}\n", o.command, frame,
             t_s, info.dt_s, what);
  fmt::print(f, "trajectory: {} rows up to t = {:.4f} s written to {} (flushed; nothing non-finite written)\n\n",
             rows_written, last_row_t_s, o.out);
  fmt::print(f, "run: {}\n", o.run_line);
  fmt::print(f, "model: {} inflow states, fuselage {}, {} panels; frame {:g} s\n", info.build->inflow_states,
             info.build->fuselage_method, info.build->fuselage_panels, info.dt_s);
  const aircraft::PilotControls& tc = info.trim->point.controls;
  fmt::print(f, "trim at {:g} kt: collective {:.4f} %, longitudinal {:.4f} %, lateral {:.4f} %, pedal {:.4f} %, pitch {:.4f} deg, "
             "roll {:.4f} deg\n\n", o.speed_kt, tc.collective_pct, tc.longitudinal_pct, tc.lateral_pct, tc.pedal_pct,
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
  if (o.schedule) {
    fmt::print(f, "\nthe schedule ({}), per control:\n", o.schedule->path);
    for (int k = 0; k < kControls; ++k)
      for (const ScheduleRow& r : o.schedule->rows[static_cast<std::size_t>(k)])
        fmt::print(f, "  line {}: {:g} s, {}, {:+g} %\n", r.line, r.time_s, kControlNames[static_cast<std::size_t>(k)],
                   r.pct_from_trim);
  }
  std::fclose(f);
}


}  // namespace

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

aircraft::PilotControls scheduled_controls(const Schedule& s, const aircraft::PilotControls& trim, double t_s) {
  aircraft::PilotControls c = trim;
  for (int k = 0; k < kControls; ++k) control_of(c, k) += schedule_offset_pct(s.rows[static_cast<std::size_t>(k)], t_s);
  return c;
}


std::string trajectory_header() {
  std::string h;
  for (std::size_t i = 0; i < kColumns.size(); ++i) h += fmt::format("{}{}", i ? "," : "", kColumns[i]);
  return h;
}

std::size_t trajectory_columns() { return kColumns.size(); }

FlightResult trim_and_fly(const FlightSpec& o, const config::AircraftConfig& cfg, const config::AircraftSwitches& switches) {
  using clock = std::chrono::steady_clock;
  const char* cmd = o.command.c_str();
  const double speed_kt = o.speed_kt, duration_s = o.duration_s;
  FlightResult result;

  // 1. The model.
  report(o, FlightStage::Build, 0.0);
  const auto t_build = clock::now();
  say(o, "rotorsim {}: building the aircraft from {}...\n", cmd, o.config_path);
  const config::AircraftBuild build = config::build_aircraft_options(cfg, switches);
  const aircraft::AircraftModel model(build.options);
  const double dt = model.dt_s();
  say(o, "rotorsim {}: {} inflow states, fuselage flow {}{}, frame {:g} s ({:.2f} s)\n", cmd, build.inflow_states,
             build.fuselage_method, build.fuselage_method == "off" ? "" : fmt::format(" ({} panels)", build.fuselage_panels),
             dt, std::chrono::duration<double>(clock::now() - t_build).count());

  // Output rate: a whole number of frames per output step.
  const double frame_rate_Hz = 1.0 / dt;
  double rate_Hz = std::min(100.0, frame_rate_Hz);
  if (!o.output_rate.empty())
    rate_Hz = parse_number_of(o.command, "--output-rate-Hz", o.output_rate, {0.0, frame_rate_Hz, true, false}, "Hz");
  const long every = std::lround(frame_rate_Hz / rate_Hz);
  if (every < 1 || std::abs(static_cast<double>(every) * rate_Hz - frame_rate_Hz) > 1e-9 * frame_rate_Hz)
    bad_option_of(o.command, "--output-rate-Hz",
                  fmt::format("a rate that divides the frame rate {:g} Hz (e.g. {:g}, {:g}, {:g}, {:g})", frame_rate_Hz,
                              frame_rate_Hz, frame_rate_Hz / 2, frame_rate_Hz / 5, frame_rate_Hz / 10),
                  fmt::format("{:g} Hz ({:.4g} frames per output)", rate_Hz, frame_rate_Hz / rate_Hz));
  // The last row at the last output instant not after the duration.
  const long n_last = every * static_cast<long>(std::floor(duration_s / (static_cast<double>(every) * dt) + 1e-9));
  if (n_last == 0)
    bad_option_of(o.command, "--duration",
                  fmt::format("at least one output step ({:g} s at {:g} Hz)", static_cast<double>(every) * dt, rate_Hz),
                  fmt::format("{:g} s", duration_s));

  // 2. Trim.
  report(o, FlightStage::Trim, 0.0);
  aircraft::AircraftState state = aircraft::make_aircraft_state(model, {});
  aircraft::AircraftWorkspace ws(model);
  analysis::FlightCondition condition;
  condition.airspeed_m_s = math::kt_to_m_s(speed_kt);
  say(o, "rotorsim {}: trimming in level flight at {:g} kt ({:.3f} m/s)...\n", cmd, speed_kt, condition.airspeed_m_s);
  const auto t_trim = clock::now();
  result.trim = analysis::trim_aircraft(model, condition, {}, {}, state, ws);
  const analysis::AircraftTrimResult& trim = result.trim;
  const double trim_s = std::chrono::duration<double>(clock::now() - t_trim).count();
  result.trim_s = trim_s;
  const aircraft::PilotControls& k = trim.point.controls;
  say(o, "rotorsim {}: trimmed in {:.2f} s ({} iterations, {} marches, {} frames): collective {:.3f} %, "
             "longitudinal {:.3f} %, lateral {:.3f} %, pedal {:.3f} %, pitch {:.3f} deg, roll {:.3f} deg, power {:.1f} kW, "
             "largest residual {:.1e}\n", cmd, trim_s, trim.iterations, trim.residual_evaluations, trim.frames, k.collective_pct,
             k.longitudinal_pct, k.lateral_pct, k.pedal_pct, rad_to_deg(trim.point.pitch_rad), rad_to_deg(trim.point.roll_rad),
             1e-3 * trim.march.rotor.averages.power_W, trim.residual.cwiseAbs().maxCoeff());
  if (o.schedule) check_schedule_range(*o.schedule, k);

  // 3. Fly: frame n runs from t_n = n dt with the controls of t_n; the row of t_n is written before the state moves on.
  std::FILE* out = std::fopen(o.out.c_str(), "w");
  if (!out) bad_option_of(o.command, "--out", "a writable file", fmt::format("'{}' (cannot open it for writing)", o.out));
  std::fprintf(out, "%s\n", trajectory_header().c_str());
  report(o, FlightStage::Fly, 0.0);
  const Schedule empty;
  const Schedule& sched = o.schedule ? *o.schedule : empty;
  say(o, "rotorsim {}: flying {:g} s ({} frames, a row every {} frames){}...\n", cmd, static_cast<double>(n_last) * dt,
             n_last + 1, every,
             o.schedule ? fmt::format(" with {} schedule rows from {}", o.schedule->count(), o.schedule_source) : "");
  History history;
  aircraft::AircraftOutputs last{};
  bool have_last = false;
  long rows = 0;
  double last_row_t = 0.0;
  const Eigen::Vector3d still_air = Eigen::Vector3d::Zero();
  const long progress_every = std::max(1L, n_last / 10);
  const long stage_every = std::max(1L, n_last / 100);  // the caller's progress: every 1 %, not every frame
  aircraft::AircraftOutputs step_out{};  // reused: one frame's outputs
  // (Eigen members are not zeroed by {}: set the ones GCC cannot see aircraft_step write, for -Wmaybe-uninitialized)
  step_out.rotor.body.force_N.setZero();
  step_out.rotor.body.moment_about_cg_N_m.setZero();
  fmt::memory_buffer line;
  double step_s = 0.0;  // aircraft_step alone (the real-time budget's part)
  double first_input_s = 1e300;
  for (const auto& r : sched.rows)
    if (!r.empty()) first_input_s = std::min(first_input_s, r.front().time_s);
  const auto t_fly = clock::now();
  for (long n = 0; n <= n_last; ++n) {
    const double t = static_cast<double>(n) * dt;
    const aircraft::PilotControls c = scheduled_controls(sched, k, t);
    history.push({n, t, c, state.body});
    {
      const Eigen::Vector3d& w = state.body.pqr_rad_s;
      if (t + kTimeTolerance_s < first_input_s)
        result.max_rate_before_input_rad_s = std::max(result.max_rate_before_input_rad_s, w.cwiseAbs().maxCoeff());
      else if (std::abs(w.x()) > result.peak_abs_p_rad_s) {
        result.peak_abs_p_rad_s = std::abs(w.x());
        result.peak_p_time_s = t;
        result.q_at_peak_p_rad_s = w.y();
      }
    }
    std::string diverged;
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
      const RunInfo info{&o, &build, dt, &trim};
      write_dump(dump, info, n, t, diverged, history, have_last, last, rows, last_row_t);
      say(o, "rotorsim {}: DIVERGED at t = {:.4f} s (frame {}) after {:.2f} s of compute (time ratio {:.4f})\n", cmd, t,
                 n, compute_s, t > 0.0 ? compute_s / t : 0.0);
      result.diverged = true;
      result.rows = rows;
      result.message = fmt::format("rotorsim {}: the model diverged at t = {:.4f} s (frame {}): {}; the trajectory up to "
                                   "t = {:.4f} s ({} rows) is in {}; the last good state and the inputs that led there "
                                   "are in {}", cmd, t, n, diverged, last_row_t, rows, o.out, dump);
      return result;
    }
    last = step_out;
    have_last = true;
    if (n > 0 && n % stage_every == 0) report(o, FlightStage::Fly, static_cast<double>(n) / static_cast<double>(n_last));
    if (n > 0 && n % progress_every == 0)
      say(o, "rotorsim {}: t = {:.2f} s ({:.0f} %)\n", cmd, t, 100.0 * static_cast<double>(n) / static_cast<double>(n_last));
  }
  result.compute_s = std::chrono::duration<double>(clock::now() - t_fly).count();
  std::fclose(out);
  result.simulated_s = static_cast<double>(n_last) * dt;
  say(o, "rotorsim {}: wrote {} ({} rows, {} columns)\n", cmd, o.out, rows, kColumns.size());
  result.rows = rows;
  result.frames = n_last + 1;
  result.dt_s = dt;
  result.step_s = step_s;
  result.end = state.body;
  return result;
}

}  // namespace rotorsim::cli
