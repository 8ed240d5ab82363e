// Scenario files (config/scenarios/*.yaml): timed control events in simulated time, absolute or
// relative to the model's initial (trim) controls, turned into frame-stamped commands.
#pragma once

#include "rotorsim/exec/controls.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace rotorsim::exec {

struct Scenario {
  std::string description;
  double duration_s = 0.0;  // 0: not given
  std::vector<ControlCommand> commands;  // source kSourceScenario, apply_frame = round(time / period)
};

// Throws InputError "file:line:col: key: expected ..., got ..." on any defect. An event sets any of
// collective_pct, longitudinal_pct, lateral_pct, pedal_pct; the others keep their previous values.
Scenario load_scenario(const std::string& path, const ControlInputs& initial, std::int64_t frame_period_ns);

}  // namespace rotorsim::exec
