// Fuzz target: the LCM controls decoder (exec::decode_controls), fed bytes as any program on the bus may
// publish them. A decoded command holds finite values inside the control limits; nothing else is taken.
#include "fuzz_support.hpp"

#include "rotorsim/exec/control_decoder.hpp"

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using rotorsim::fuzz::check;
  rotorsim::exec::ControlCommand c;
  bool clamped = false;
  if (rotorsim::exec::decode_controls(data, static_cast<std::uint32_t>(size), c, clamped)) {
    // 8-byte type hash + int64 sequence + int32 source + 4 doubles + int64 apply_frame + int64 fingerprint.
    check(size == 68, "only a whole rotorsim_controls_t (68 bytes) decodes");
    for (double v : {c.values.collective_pct, c.values.longitudinal_pct, c.values.lateral_pct, c.values.pedal_pct})
      check(std::isfinite(v) && v >= 0.0 && v <= 100.0, "decoded controls finite and within 0..100 %");
    check(c.apply_frame >= -1, "apply_frame is a frame or -1 (next frame)");
  } else {
    check(!clamped, "a refused message reports no clamping");
  }
  return 0;
}
