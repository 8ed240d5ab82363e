// Peters–He state set: which (harmonic r, radial index j) pairs are kept for a truncation
// (highest harmonic M, highest radial power P), and the named presets 15/33/47/62/96 (paper eq. 13).
#pragma once

#include <vector>

namespace rotorsim::inflow {

inline constexpr int kMaxHarmonic = 12;
inline constexpr int kMaxPower = 20;

struct HarmonicIndex {
  int r;  // azimuthal harmonic
  int j;  // radial index, j = r+1, r+3, ..., highest power of rbar in phi_j^r is j-1 <= P
};

// Cosine states alpha_j^r (r = 0..M) ordered by r then j, so (0,1) is first; sine states beta_j^r
// (r = 1..M) in the same order, so sine[s] has the (r, j) of cosine[s + n_mean].
struct StateSet {
  int max_harmonic = 0;  // M
  int max_power = 0;     // P
  std::vector<HarmonicIndex> cosine;
  std::vector<HarmonicIndex> sine;
  int n_mean = 0;  // number of r = 0 states (cosine[0 .. n_mean-1])
  int total() const { return static_cast<int>(cosine.size() + sine.size()); }
};

// Number of radial functions for harmonic r under power truncation P: floor((P - r)/2) + 1.
int radial_count(int r, int max_power);
// N(M, P) = c(0) + 2 sum_{r=1..M} c(r).
int state_count(int max_harmonic, int max_power);
// Throws rotorsim::InputError unless 0 <= M <= 12, M <= P <= 20.
StateSet make_state_set(int max_harmonic, int max_power);

// Named presets of the paper's sensitivity study: 15 = (4,4), 33 = (4,8), 47 = (6,9), 62 = (8,10),
// 96 = (8,14) (peters_he_inflow.md §3; the (M,P) behind 15/33/47/96 is inferred, not published).
struct StatePreset {
  int states, max_harmonic, max_power;
};
inline constexpr StatePreset kStatePresets[] = {{15, 4, 4}, {33, 4, 8}, {47, 6, 9}, {62, 8, 10}, {96, 8, 14}};
// Throws rotorsim::InputError naming the presets when `states` is not one of them.
StatePreset preset_for_state_count(int states);

}  // namespace rotorsim::inflow
