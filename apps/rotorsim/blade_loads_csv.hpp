// Blade moments vs azimuth and their harmonics as CSV, written once for `rotorsim rotor --loads-out` and
// `rotorsim loads` (docs/rotor_cli.md, docs/loads_cli.md) from an analysis::BladeLoadRecorder.
//
// F.csv: blade 0 over the last revolution of the recorded window, one row per frame and station:
//   psi_deg,r_over_R,flap_N_m,lag_N_m,torsion_N_m,flap_vibratory_N_m,lag_vibratory_N_m,torsion_vibratory_N_m,
//   flap_blade_sum_N_m
// (the vibratory part: the harmonics k = m N_b of the fit below; flap_blade_sum: the flap moments of all blades at
// that station summed at the same instant, analysis/blade_loads.hpp).
// F_harmonics.csv: r_over_R,moment,harmonic,amplitude_N_m,phase_deg,vibratory for harmonics 0..8 (0 = the mean,
// phase 0), x = A cos(k psi - phi), vibratory = 1 for k = m N_b. The fit: least squares over the whole window on the
// samples' own azimuths (math/harmonics.hpp).
#pragma once

#include "rotorsim/analysis/blade_loads.hpp"
#include "rotorsim/math/harmonics.hpp"

#include <array>
#include <string>
#include <vector>

namespace rotorsim::cli {

inline constexpr int kBladeLoadHarmonics = 8;  // issue 16's 1P..8P

// Per station: the fits of flap, lag, torsion (BladeMomentKind order). InputError naming `who` when the window
// has too few samples for 8 harmonics.
std::vector<std::array<math::HarmonicFit, 3>> fit_blade_loads(const analysis::BladeLoadRecorder& rec, const std::string& who);

// "F.csv" -> "F_harmonics.csv".
std::string harmonics_path(const std::string& loads_path);

// Writes F.csv and F_harmonics.csv (above). `who` ("rotorsim rotor: --loads-out") names the output in errors.
void write_blade_loads(const std::string& path, const std::string& who, const analysis::BladeLoadRecorder& rec,
                       const std::vector<std::array<math::HarmonicFit, 3>>& fits, double radius_m);

}  // namespace rotorsim::cli
