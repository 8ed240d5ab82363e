// The trim-then-fly session shared by `rotorsim fly` (docs/fly_cli.md) and `rotorsim response` (docs/response_cli.md):
// the control schedule (per control, % from trim, piecewise linear between its points, held after the last, 0 before
// the first), the trajectory CSV row (units in the column names), and the run itself: build the model, trim it in level
// flight at a speed (analysis::trim_aircraft), fly it from the trim with aircraft_step, a row per output step. A
// divergence stops the run at the first non-finite frame: the rows so far are flushed, a dump holds the last good
// state and the inputs that led there; the caller turns it into exit 3. No non-finite number is ever written.
#pragma once

#include "rotorsim/aircraft/aircraft_model.hpp"
#include "rotorsim/analysis/aircraft_trim.hpp"
#include "rotorsim/config/aircraft_config.hpp"
#include "rotorsim/config/aircraft_options.hpp"

#include <array>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace rotorsim::cli {

constexpr int kControls = 4;
constexpr std::array<const char*, kControls> kControlNames = {"collective", "longitudinal", "lateral", "pedal"};
constexpr double kMaxFlyDuration_s = 600.0;

struct ScheduleRow {
  double time_s, pct_from_trim;
  int line;  // of the file the point came from (messages, the dump)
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

// The offset of one control at t: 0 before its first row, linear between rows, held after its last.
double schedule_offset_pct(const std::vector<ScheduleRow>& rows, double t_s);
// The trim controls plus the schedule's offsets at t.
aircraft::PilotControls scheduled_controls(const Schedule& s, const aircraft::PilotControls& trim, double t_s);

// The trajectory's columns, each with its unit; the header line without its newline.
std::string trajectory_header();
std::size_t trajectory_columns();

// The session's stages, for a caller's progress display (FlightSpec::on_stage).
enum class FlightStage { Build, Trim, Fly };

struct FlightSpec {
  std::string command;      // "fly", "response": messages begin "rotorsim <command>: "
  std::string config_path;  // for the progress lines
  std::string out;          // the trajectory CSV
  std::string run_line;     // the dump's "run: ..." line, after "run: "
  std::string schedule_source;  // the progress line's "from ..." (empty: no schedule)
  std::string output_rate;  // --output-rate-Hz text; empty: 100 Hz
  double speed_kt = 0, duration_s = 0;
  const Schedule* schedule = nullptr;  // null: the controls stay at the trim
  bool quiet = false;  // no progress lines on stderr (rotorsim batch draws one bar for all its flights)
  // Called at the start of each stage and, while flying, every 1 % of the frames with the fraction flown (outside
  // aircraft_step; the callee must be cheap and thread-safe for its own data).
  std::function<void(FlightStage, double fraction)> on_stage;
};

struct FlightResult {
  bool diverged = false;
  std::string message;  // the DivergenceError text when diverged
  long rows = 0, frames = 0;
  double dt_s = 0, simulated_s = 0, compute_s = 0, step_s = 0, trim_s = 0;
  aircraft::RigidBodyState end{};
  // Rates over the frames (body state at each frame's start): the largest |p|, |q|, |r| before the schedule's first
  // point (all frames without a schedule), the on-axis roll peak |p| after it with its time and q there.
  double max_rate_before_input_rad_s = 0, peak_abs_p_rad_s = 0, peak_p_time_s = 0, q_at_peak_p_rad_s = 0;
  analysis::AircraftTrimResult trim{};
};

// Builds the model from `cfg` with `switches`, trims it, checks the schedule keeps every control in [0, 100] %, and
// flies it to spec.out. Option and trim errors are InputError (exit 2); a divergence returns diverged = true with the
// dump written next to spec.out (<stem>_divergence.txt).
FlightResult trim_and_fly(const FlightSpec& spec, const config::AircraftConfig& cfg, const config::AircraftSwitches& switches);

}  // namespace rotorsim::cli
