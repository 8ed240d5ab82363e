// ISA troposphere (atmosphere.hpp for the source and the constants).
#include "rotorsim/aircraft/atmosphere.hpp"

#include "rotorsim/core/errors.hpp"

#include <cmath>
#include <string>

namespace rotorsim::aircraft {

AtmosphereState isa_atmosphere(double altitude_m, double temperature_offset_K) {
  if (!(std::isfinite(altitude_m) && altitude_m >= -500.0 && altitude_m <= kIsaMaxAltitude_m))
    throw InputError("atmosphere: altitude_m must be finite and in [-500, 11000] m (ISA troposphere; got " +
                     std::to_string(altitude_m) + ")");
  if (!(std::isfinite(temperature_offset_K) && std::abs(temperature_offset_K) <= 60.0))
    throw InputError("atmosphere: isa_temperature_offset_K must be finite and in [-60, 60] K (got " +
                     std::to_string(temperature_offset_K) + ")");
  constexpr double T0 = 288.15, p0 = 101325.0, lapse = 0.0065, R = 287.05287, g0 = 9.80665, gamma = 1.4;
  const double T_std = T0 - lapse * altitude_m;
  AtmosphereState a;
  a.pressure_Pa = p0 * std::pow(T_std / T0, g0 / (R * lapse));  // hydrostatic with a linear lapse
  a.temperature_K = T_std + temperature_offset_K;
  a.density_kg_m3 = a.pressure_Pa / (R * a.temperature_K);  // ideal gas
  a.speed_of_sound_m_s = std::sqrt(gamma * R * a.temperature_K);
  return a;
}

}  // namespace rotorsim::aircraft
