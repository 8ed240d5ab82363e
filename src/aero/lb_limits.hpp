#pragma once
// Limits shared by the scalar reference (leishman_beddoes.cpp) and the batch (lb_batch.cpp): one
// definition, so the two cannot drift apart.

#include "rotorsim/math/units.hpp"

namespace rotorsim::aero::detail {

inline constexpr double kMaxMach = 0.95;                       // keeps beta > 0; the tables stop at 0.9
inline constexpr double kCutoutBlendRad = math::kPi / 36.0;    // 5 deg: unsteady weight falls from 1 to 0 below the cut-out
inline constexpr double kMaxEffectiveRad = 0.5 * math::kPi;    // static lookups of alpha_E stay on the forward half in transients

}  // namespace rotorsim::aero::detail
