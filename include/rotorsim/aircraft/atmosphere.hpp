// The ICAO standard atmosphere (ISA) troposphere, 0 to 11 km geopotential altitude, with a temperature offset: what the rotor and the
// aircraft need at the flight altitude (density, speed of sound). Source: ICAO Doc 7488 / U.S. Standard
// Atmosphere 1976 (sea level 288.15 K, 101 325 Pa; lapse rate 6.5 K/km; R = 287.05287 J/(kg K); gamma = 1.4;
// g0 = 9.80665 m/s^2). The offset dT shifts the temperature at every altitude and leaves the pressure of the
// standard day (the usual "ISA + dT" convention: pressure altitude = geometric altitude).
#pragma once

namespace rotorsim::aircraft {

struct AtmosphereState {
  double temperature_K;
  double pressure_Pa;
  double density_kg_m3;
  double speed_of_sound_m_s;
};

inline constexpr double kIsaMaxAltitude_m = 11000.0;  // the tropopause: the model's upper limit

// Throws InputError naming the altitude or the offset when not finite or outside [-500 m, 11 km] and
// [-60 K, +60 K].
AtmosphereState isa_atmosphere(double altitude_m, double temperature_offset_K = 0.0);

}  // namespace rotorsim::aircraft
