// The decoder of the controls channel (LcmBridge's subscriber; on its own so the fuzz target reaches it alone).
#pragma once

#include "rotorsim/exec/controls.hpp"

#include <cstdint>

namespace rotorsim::exec {

// Decodes one message of the controls channel into `out`: false (malformed) unless it is exactly one
// rotorsim_controls_t (size and type fingerprint) with finite values. Values outside the control limits
// are clamped; `clamped` tells whether any was. Never throws (bytes come from programs we do not control).
bool decode_controls(const void* data, std::uint32_t size, ControlCommand& out, bool& clamped) noexcept;

}  // namespace rotorsim::exec
