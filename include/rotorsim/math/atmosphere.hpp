// International Standard Atmosphere (ISO 2533 / ICAO Doc 7488): troposphere and the isothermal layer
// of the lower stratosphere, to 20 km geopotential altitude, with an optional ISA temperature offset
// (pressure follows the standard profile; density from the gas law with the offset temperature).
#pragma once

#include <cmath>

namespace rotorsim::math {

struct IsaState {
  double temperature_K;
  double pressure_Pa;
  double density_kg_m3;
  double speed_of_sound_m_s;
};

namespace isa {
inline constexpr double kT0_K = 288.15;
inline constexpr double kP0_Pa = 101325.0;
inline constexpr double kRho0_kg_m3 = 1.225;
inline constexpr double kLapse_K_m = -0.0065;        // troposphere
inline constexpr double kTropopause_m = 11000.0;
inline constexpr double kG0_m_s2 = 9.80665;
inline constexpr double kR_J_kgK = 287.05287;        // specific gas constant of dry air
inline constexpr double kGamma = 1.4;
}  // namespace isa

// `altitude_m` is geopotential altitude in [-500, 20000] m (callers validate the range at the boundary).
inline IsaState isa_atmosphere(double altitude_m, double temperature_offset_K = 0.0) {
  using namespace isa;
  double T_std, p;
  if (altitude_m <= kTropopause_m) {
    T_std = kT0_K + kLapse_K_m * altitude_m;
    p = kP0_Pa * std::pow(T_std / kT0_K, -kG0_m_s2 / (kLapse_K_m * kR_J_kgK));
  } else {
    const double T11 = kT0_K + kLapse_K_m * kTropopause_m;
    const double p11 = kP0_Pa * std::pow(T11 / kT0_K, -kG0_m_s2 / (kLapse_K_m * kR_J_kgK));
    T_std = T11;
    p = p11 * std::exp(-kG0_m_s2 * (altitude_m - kTropopause_m) / (kR_J_kgK * T11));
  }
  const double T = T_std + temperature_offset_K;
  return {T, p, p / (kR_J_kgK * T), std::sqrt(kGamma * kR_J_kgK * T)};
}

}  // namespace rotorsim::math
