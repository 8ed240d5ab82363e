// Decoder of the controls channel (see control_decoder.hpp).
#include "rotorsim/exec/control_decoder.hpp"

#include <rotorsim_lcm/rotorsim_controls_t.hpp>

#include <cmath>
#include <limits>

namespace rotorsim::exec {

bool decode_controls(const void* data, std::uint32_t size, ControlCommand& out, bool& clamped) noexcept {
  clamped = false;
  // LCM's decode takes an int length: a larger message is no rotorsim_controls_t anyway.
  if (size > static_cast<std::uint32_t>(std::numeric_limits<int>::max())) return false;
  rotorsim_lcm::rotorsim_controls_t m;
  // decode() checks the type fingerprint: foreign types on this channel fail here and are counted.
  if (m.decode(data, 0, static_cast<int>(size)) < 0 || static_cast<int>(size) != m.getEncodedSize()) return false;
  ControlCommand c;
  c.sequence = m.sequence;
  c.source_id = m.source_id;
  c.values = {m.collective_pct, m.longitudinal_pct, m.lateral_pct, m.pedal_pct};
  c.apply_frame = m.apply_frame < 0 ? -1 : m.apply_frame;
  for (double v : {c.values.collective_pct, c.values.longitudinal_pct, c.values.lateral_pct, c.values.pedal_pct})
    if (!std::isfinite(v)) return false;
  clamped = clamp_controls(c.values) > 0;
  out = c;
  return true;
}

}  // namespace rotorsim::exec
