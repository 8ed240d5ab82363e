// Control schedules an injector publishes: step, doublet, 3211, frequency sweep, hold and CSV
// (time, control, value); values in % of travel added to a base (trim read from the state channel,
// or given) or, for CSV with `absolute`, taken as they are.
#pragma once

#include "rotorsim/exec/controls.hpp"

#include <string>
#include <vector>

namespace rotorsim::exec {

enum class ControlAxis { Collective, Longitudinal, Lateral, Pedal };
enum class ScheduleKind { Step, Doublet, ThreeTwoOneOne, Sweep, Hold, Csv };

// Parses "collective", "longitudinal", "lateral", "pedal"; throws InputError naming `what` otherwise.
ControlAxis parse_axis(const std::string& name, const std::string& what);
double& axis_value(ControlInputs& u, ControlAxis a);
double axis_value(const ControlInputs& u, ControlAxis a);

struct CsvPoint {
  double time_s;
  ControlAxis axis;
  double value_pct;
};

struct ScheduleSpec {
  ScheduleKind kind = ScheduleKind::Hold;
  ControlAxis axis = ControlAxis::Lateral;
  double amplitude_pct = 0.0;
  double start_s = 0.0;
  double pulse_s = 0.5;       // doublet: each half; 3211: the unit pulse (3, 2, 1, 1 of them)
  double f0_Hz = 0.1, f1_Hz = 2.0, sweep_s = 20.0;  // linear sweep f0 -> f1 over sweep_s from start_s
  bool absolute = false;      // CSV values are absolute % of travel (else offsets from the base)
  std::vector<CsvPoint> csv;  // sorted by time
};

// Offset of the schedule's axis at time t (s since the injector started), in % of travel:
//   step: A for t >= t0; doublet: +A on [t0, t0+d), -A on [t0+d, t0+2d);
//   3211: +A 3d, -A 2d, +A d, -A d; sweep: A sin(2 pi (f0 tau + (f1 - f0) tau^2 / (2 T))), tau = t - t0 in [0, T].
double schedule_offset_pct(const ScheduleSpec& s, double t_s);

// Controls to publish at time t: base plus the offset (clamped to 0..100 %); CSV sets each listed
// control to its latest value at or before t (offset or absolute).
ControlInputs schedule_controls(const ScheduleSpec& s, const ControlInputs& base, double t_s);

// The end time of the schedule's activity (after which it holds), in s.
double schedule_end_s(const ScheduleSpec& s);

// Reads a CSV "time_s,control,value_pct" (header line optional, '#' comments); throws InputError
// "file:line: expected ..., got ..." on any defect.
std::vector<CsvPoint> read_schedule_csv(const std::string& path);

}  // namespace rotorsim::exec
