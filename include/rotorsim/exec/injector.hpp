// The control injector (rotorsim-inject, and tests): publishes a control schedule on the controls
// channel at a fixed rate on absolute deadlines, relative to the trim read from the state channel.
#pragma once

#include "rotorsim/exec/control_schedule.hpp"

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <string>

namespace rotorsim::exec {

struct InjectorOptions {
  ScheduleSpec schedule;
  std::string url;
  std::string controls_channel = "ROTORSIM_CONTROLS";
  std::string state_channel = "ROTORSIM_STATE";
  double rate_Hz = 50.0;
  double duration_s = 0.0;      // 0: until the schedule ends plus 1 s
  std::int32_t source_id = 100;
  bool base_from_state = true;  // read the applied (trim) controls from the first state message
  ControlInputs base;           // used when !base_from_state
  double state_timeout_s = 5.0;
  std::FILE* messages = stderr;
};

struct InjectorReport {
  std::int64_t published = 0;
  ControlInputs base;
};

// Throws InputError for a bad URL or options, LcmUnavailable when LCM cannot start, InputError when no
// state arrives in time. `stop` (optional) ends the run early.
InjectorReport run_injector(const InjectorOptions& o, const std::atomic<bool>* stop = nullptr);

}  // namespace rotorsim::exec
