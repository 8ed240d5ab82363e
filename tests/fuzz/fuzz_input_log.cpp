// Fuzz target: the replay readers (exec::read_input_log for --record text files, exec::read_lcm_input_log
// for lcm-logger files), chosen as `rotorsim run --replay` chooses: by the lcm-logger magic number.
// A log that reads keeps the replay's promises; anything else is refused with InputError.
#include "fuzz_support.hpp"

#include "rotorsim/core/errors.hpp"
#include "rotorsim/exec/input_log.hpp"

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using rotorsim::fuzz::check;
  static const rotorsim::fuzz::ScratchDir dir;
  const std::string path = dir.write("replay.log", data, size);
  try {
    const bool lcm = rotorsim::exec::is_lcm_log_file(path);
    const rotorsim::exec::InputLog log =
        lcm ? rotorsim::exec::read_lcm_input_log(path, "ROTORSIM_APPLIED", "ROTORSIM_STATE", "ROTORSIM_EXEC_STATS")
            : rotorsim::exec::read_input_log(path);
    if (!lcm) check(log.header.frame_period_ns > 0, "a positive frame period");
    std::int64_t last = -1;
    for (const auto& in : log.inputs) {
      check(in.frame > last, "applied frames strictly increasing");
      check(in.frame >= 0, "applied frames >= 0");
      last = in.frame;
      for (double v : {in.values.collective_pct, in.values.longitudinal_pct, in.values.lateral_pct,
                       in.values.pedal_pct})
        check(std::isfinite(v) && v >= 0.0 && v <= 100.0, "replayed controls finite and within 0..100 %");
    }
    check(log.end_frame >= last, "the end frame is at or after the last input");
  } catch (const rotorsim::InputError&) {
  }
  return 0;
}
