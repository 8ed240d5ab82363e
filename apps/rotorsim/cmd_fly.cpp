// `rotorsim fly` (issue 15 item 8, docs/fly_cli.md): the aircraft trimmed at a speed (analysis::trim_aircraft), then
// flown by aircraft_step from the trimmed state with a control schedule (per control, % from trim, piecewise
// linear in time between its rows, held after the last, 0 before the first); every output step one CSV row of the
// body states, the controls (% and blade angles) and the rotor outputs. A divergence stops the run at the first
// non-finite frame: the rows so far are flushed, a dump holds the last good state and the inputs that led there,
// exit 3. No non-finite number is ever written to the trajectory.
#include "aircraft_cli.hpp"
#include "fly_session.hpp"
#include "command_registry.hpp"
#include "option_numbers.hpp"
#include "python_tools.hpp"

#include "rotorsim/aircraft/aircraft_model.hpp"
#include "rotorsim/analysis/aircraft_trim.hpp"
#include "rotorsim/config/aircraft_config.hpp"
#include "rotorsim/config/aircraft_options.hpp"
#include "rotorsim/config/text_file.hpp"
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
#include <sstream>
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
constexpr const char* kScheduleHeader = "time_s,control,pct_from_trim";
constexpr double kMaxDuration_s = kMaxFlyDuration_s;

std::string trim_blanks(const std::string& s) {
  const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

// Header `time_s,control,pct_from_trim`, then rows of a time in [0, 600] s, a control name and an offset from the
// trimmed value in [-100, 100] % of travel; '#' lines and blank lines skipped. Per control the times are
// non-decreasing; two rows at one time make a step (the second holds from that instant), a third is refused.
Schedule read_schedule(const std::string& path) {
  if (const std::string p = config::input_file_problem(path); !p.empty())
    bad_option("--inputs", fmt::format("a readable CSV file with the header '{}'", kScheduleHeader),
               fmt::format("'{}' ({})", path, p));
  std::istringstream in(config::read_text_file(path, "--inputs schedule"));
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

struct FlyOptions {
  std::string config, speed_kt, duration, inputs, out, plot, output_rate;
  std::shared_ptr<AircraftSwitchArgs> switches = std::make_shared<AircraftSwitchArgs>();
};

// ---- the command -----------------------------------------------------------------------------------------
void run_fly(const FlyOptions& o) {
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

  // 2. Build, trim, fly (fly_session.cpp).
  FlightSpec spec;
  spec.command = "fly";
  spec.config_path = o.config;
  spec.out = o.out;
  spec.run_line = fmt::format("--config {} --speed-kt {:g} --duration {:g} --inputs {} --output-rate-Hz {}", o.config, speed_kt,
                              duration_s, o.inputs.empty() ? "(none)" : o.inputs, o.output_rate.empty() ? "(default)" : o.output_rate);
  spec.schedule_source = o.inputs;
  spec.output_rate = o.output_rate;
  spec.speed_kt = speed_kt;
  spec.duration_s = duration_s;
  spec.schedule = schedule.get();
  const config::AircraftConfig cfg = config::load_aircraft_config(o.config);
  const FlightResult r = trim_and_fly(spec, cfg, switches);
  if (r.diverged) {
    if (!o.plot.empty() && r.rows > 1 && run_python_tool("plot_fly.py", {o.out, "-o", o.plot}) == 0)
      fmt::print(stderr, "rotorsim fly: wrote {} (the trajectory up to the divergence)\n", o.plot);
    throw DivergenceError(r.message);
  }
  if (!o.plot.empty()) {
    if (run_python_tool("plot_fly.py", {o.out, "-o", o.plot}) != 0) {
      set_exit_code(kExitFailure);
      return;
    }
    fmt::print(stderr, "rotorsim fly: wrote {}\n", o.plot);
  }
  const aircraft::RigidBodyState& b = r.end;
  fmt::print("rotorsim fly: {:g} s from the {:g} kt trim ({} frames of {:g} s): at the end u, v, w {:.3f}, {:.3f}, {:.3f} m/s, "
             "p, q, r {:.3f}, {:.3f}, {:.3f} deg/s, phi, theta, psi {:.3f}, {:.3f}, {:.3f} deg\n", r.simulated_s, speed_kt, r.frames,
             r.dt_s, b.uvw_m_s.x(), b.uvw_m_s.y(), b.uvw_m_s.z(), rad_to_deg(b.pqr_rad_s.x()), rad_to_deg(b.pqr_rad_s.y()),
             rad_to_deg(b.pqr_rad_s.z()), rad_to_deg(b.euler_rad.x()), rad_to_deg(b.euler_rad.y()), rad_to_deg(b.euler_rad.z()));
  fmt::print("rotorsim fly: compute {:.3f} s for {:.3f} s simulated: time ratio {:.4f} (aircraft_step alone {:.4f}; trim {:.2f} s)\n",
             r.compute_s, r.simulated_s, r.compute_s / r.simulated_s, r.step_s / r.simulated_s, r.trim_s);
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
