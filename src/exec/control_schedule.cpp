// Injector control schedules (see control_schedule.hpp).
#include "rotorsim/exec/control_schedule.hpp"

#include "rotorsim/config/text_file.hpp"
#include "rotorsim/core/errors.hpp"
#include "rotorsim/math/units.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

namespace rotorsim::exec {

ControlAxis parse_axis(const std::string& n, const std::string& what) {
  if (n == "collective") return ControlAxis::Collective;
  if (n == "longitudinal") return ControlAxis::Longitudinal;
  if (n == "lateral") return ControlAxis::Lateral;
  if (n == "pedal") return ControlAxis::Pedal;
  throw InputError(fmt::format("{}: expected collective, longitudinal, lateral or pedal, got '{}'", what, n));
}

double& axis_value(ControlInputs& u, ControlAxis a) {
  switch (a) {
    case ControlAxis::Collective: return u.collective_pct;
    case ControlAxis::Longitudinal: return u.longitudinal_pct;
    case ControlAxis::Lateral: return u.lateral_pct;
    case ControlAxis::Pedal: break;
  }
  return u.pedal_pct;
}

double axis_value(const ControlInputs& u, ControlAxis a) {
  ControlInputs copy = u;
  return axis_value(copy, a);
}

double schedule_offset_pct(const ScheduleSpec& s, double t) {
  const double A = s.amplitude_pct, d = s.pulse_s, tau = t - s.start_s;
  if (tau < 0.0) return 0.0;
  switch (s.kind) {
    case ScheduleKind::Step: return A;
    case ScheduleKind::Doublet: return tau < d ? A : tau < 2.0 * d ? -A : 0.0;
    case ScheduleKind::ThreeTwoOneOne:
      return tau < 3.0 * d ? A : tau < 5.0 * d ? -A : tau < 6.0 * d ? A : tau < 7.0 * d ? -A : 0.0;
    case ScheduleKind::Sweep: {
      if (tau > s.sweep_s) return 0.0;
      const double phase = math::kTwoPi * (s.f0_Hz * tau + (s.f1_Hz - s.f0_Hz) * tau * tau / (2.0 * s.sweep_s));
      return A * std::sin(phase);
    }
    case ScheduleKind::Hold:
    case ScheduleKind::Csv: return 0.0;
  }
  return 0.0;
}

ControlInputs schedule_controls(const ScheduleSpec& s, const ControlInputs& base, double t) {
  ControlInputs u = base;
  if (s.kind == ScheduleKind::Csv) {
    for (const CsvPoint& p : s.csv) {
      if (p.time_s > t) break;
      const double b = axis_value(base, p.axis);
      axis_value(u, p.axis) = s.absolute ? p.value_pct : b + p.value_pct;
    }
  } else {
    axis_value(u, s.axis) += schedule_offset_pct(s, t);
  }
  clamp_controls(u);
  return u;
}

double schedule_end_s(const ScheduleSpec& s) {
  switch (s.kind) {
    case ScheduleKind::Step: return s.start_s;
    case ScheduleKind::Doublet: return s.start_s + 2.0 * s.pulse_s;
    case ScheduleKind::ThreeTwoOneOne: return s.start_s + 7.0 * s.pulse_s;
    case ScheduleKind::Sweep: return s.start_s + s.sweep_s;
    case ScheduleKind::Hold: return 0.0;
    case ScheduleKind::Csv: return s.csv.empty() ? 0.0 : s.csv.back().time_s;
  }
  return 0.0;
}

std::vector<CsvPoint> read_schedule_csv(const std::string& path) {
  if (const std::string p = config::input_file_problem(path); !p.empty())
    throw InputError(fmt::format("{}: the schedule: {}", path, p));
  std::ifstream in(path);
  if (!in) throw InputError(fmt::format("{}: cannot open the schedule: {}", path, std::strerror(errno)));
  std::vector<CsvPoint> pts;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (n == 1 && line.rfind("time", 0) == 0) continue;  // header
    std::stringstream ss(line);
    std::string t, axis, v;
    if (!std::getline(ss, t, ',') || !std::getline(ss, axis, ',') || !std::getline(ss, v) )
      throw InputError(fmt::format("{}:{}: expected 'time_s,control,value_pct', got '{}'", path, n, line));
    char* end = nullptr;
    CsvPoint p{};
    p.time_s = std::strtod(t.c_str(), &end);
    if (end == t.c_str() || *end != '\0' || !std::isfinite(p.time_s) || p.time_s < 0.0)
      throw InputError(fmt::format("{}:{}: expected a time in s >= 0, got '{}'", path, n, t));
    p.axis = parse_axis(axis, fmt::format("{}:{}", path, n));
    p.value_pct = std::strtod(v.c_str(), &end);
    if (end == v.c_str() || *end != '\0' || !std::isfinite(p.value_pct) || p.value_pct < -100.0 || p.value_pct > 100.0)
      throw InputError(fmt::format("{}:{}: expected a value in % of travel (-100..100), got '{}'", path, n, v));
    if (!pts.empty() && p.time_s < pts.back().time_s)
      throw InputError(fmt::format("{}:{}: expected times in increasing order (>= {:g} s), got {:g} s", path, n,
                                   pts.back().time_s, p.time_s));
    pts.push_back(p);
  }
  if (pts.empty()) throw InputError(fmt::format("{}: expected at least one 'time_s,control,value_pct' line, got none", path));
  return pts;
}

}  // namespace rotorsim::exec
