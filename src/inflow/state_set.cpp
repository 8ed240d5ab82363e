// Enumeration of the Peters–He states for a (highest harmonic, highest radial power) truncation.
#include "rotorsim/inflow/state_set.hpp"

#include "rotorsim/core/errors.hpp"

#include <algorithm>
#include <string>

namespace rotorsim::inflow {

int radial_count(int r, int max_power) { return r > max_power ? 0 : (max_power - r) / 2 + 1; }

int state_count(int max_harmonic, int max_power) {
  int n = radial_count(0, max_power);
  for (int r = 1; r <= std::min(max_harmonic, max_power); ++r) n += 2 * radial_count(r, max_power);
  return n;
}

StateSet make_state_set(int max_harmonic, int max_power) {
  if (max_harmonic < 0 || max_harmonic > kMaxHarmonic || max_power < max_harmonic || max_power > kMaxPower) {
    throw InputError("inflow state set: expected highest harmonic M in 0.." + std::to_string(kMaxHarmonic) +
                     " and highest radial power P with M <= P <= " + std::to_string(kMaxPower) + ", got M = " +
                     std::to_string(max_harmonic) + ", P = " + std::to_string(max_power));
  }
  StateSet s;
  s.max_harmonic = max_harmonic;
  s.max_power = max_power;
  for (int r = 0; r <= max_harmonic; ++r) {
    // j = r+1, r+3, ... while the highest power of rbar in phi_j^r, j-1, stays <= P.
    for (int j = r + 1; j - 1 <= max_power; j += 2) {
      s.cosine.push_back({r, j});
      if (r > 0) s.sine.push_back({r, j});
    }
  }
  s.n_mean = radial_count(0, max_power);
  return s;
}

StatePreset preset_for_state_count(int states) {
  for (const StatePreset& p : kStatePresets)
    if (p.states == states) return p;
  throw InputError("inflow states: expected one of the presets 15, 33, 47, 62, 96 (or give M and P), got " +
                   std::to_string(states));
}

}  // namespace rotorsim::inflow
