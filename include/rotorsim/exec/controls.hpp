// Pilot control values at the executive boundary (% of travel) and a control command as it travels
// from an injector, a scenario or a replay log to the frame at which it is latched.
#pragma once

#include <cstdint>
#include <initializer_list>

namespace rotorsim::exec {

// Four pilot controls in % of travel (0..100). Longitudinal 100 % = stick fully forward, lateral
// 100 % = stick fully right, pedal 100 % = right pedal (the aircraft config maps % to blade angles).
struct ControlInputs {
  double collective_pct = 50.0;
  double longitudinal_pct = 50.0;
  double lateral_pct = 50.0;
  double pedal_pct = 50.0;
  friend bool operator==(const ControlInputs&, const ControlInputs&) = default;
};

// Well-known source ids; injectors choose their own (any other value).
inline constexpr std::int32_t kSourceInitial = 0;   // the model's trim controls at frame 0
inline constexpr std::int32_t kSourceScenario = 1;  // events of a --scenario file
inline constexpr std::int32_t kSourceReplay = 2;    // events read back from a recorded log

struct ControlCommand {
  std::int64_t sequence = -1;
  std::int32_t source_id = kSourceInitial;
  ControlInputs values;
  std::int64_t apply_frame = -1;  // -1: at the top of the next frame
  std::uint64_t arrival = 0;      // receive order, set by the input latch (later wins)
};

// A command that took effect: what the recorder logs and the replay reproduces.
struct AppliedInput {
  std::int64_t frame = 0;  // the frame whose step used these values
  std::int64_t sequence = -1;
  std::int32_t source_id = kSourceInitial;
  ControlInputs values;
};

// Clamps each control to 0..100 %; returns how many were out of range. NaN is not handled here:
// callers reject non-finite values as malformed before.
inline int clamp_controls(ControlInputs& u) {
  int n = 0;
  for (double* v : {&u.collective_pct, &u.longitudinal_pct, &u.lateral_pct, &u.pedal_pct}) {
    if (*v < 0.0) { *v = 0.0; ++n; }
    if (*v > 100.0) { *v = 100.0; ++n; }
  }
  return n;
}

}  // namespace rotorsim::exec
