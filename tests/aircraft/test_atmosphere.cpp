// ISA troposphere (aircraft/atmosphere.hpp) against the published ICAO table (Doc 7488, geopotential altitude;
// the same as the U.S. Standard Atmosphere 1976 below 32 km): temperature, pressure and density to half a unit
// in the table's last digit. (Tables by geometric altitude differ at 5 km by 4e-4 in density: not these.)
#include "rotorsim/aircraft/atmosphere.hpp"
#include "rotorsim/core/errors.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace rotorsim::aircraft {
namespace {

// ICAO standard atmosphere, geopotential altitude: h (m), T (K), p (Pa, 0.1 Pa digits), rho (kg/m^3, 1e-4 digits).
struct Row { double h, T, p, rho; };
constexpr Row kTable[] = {{0.0, 288.15, 101325.0, 1.2250},  {1000.0, 281.65, 89874.6, 1.1116},
                          {2000.0, 275.15, 79495.2, 1.0065}, {3000.0, 268.65, 70108.5, 0.9091},
                          {5000.0, 255.65, 54019.9, 0.7361}, {11000.0, 216.65, 22632.1, 0.3639}};

TEST(Atmosphere, IsaMatchesTheStandardTable) {
  for (const Row& r : kTable) {
    const AtmosphereState a = isa_atmosphere(r.h);
    std::printf("ISA %6.0f m: T %.3f K (%.2f), p %.2f Pa (%.1f), rho %.6f (%.4f) kg/m^3, a %.2f m/s (tol: half a unit in "
                "the table's last digit)\n", r.h, a.temperature_K, r.T, a.pressure_Pa, r.p, a.density_kg_m3, r.rho,
                a.speed_of_sound_m_s);
    EXPECT_NEAR(a.temperature_K, r.T, 0.005);
    // Pressure: 0.05 Pa digits, and 2e-6 relative for the gas constant's editions (ISO 2533 287.05287, US 1976
    // 287.0531 J/(kg K)): 0.02 Pa at 11 km.
    EXPECT_NEAR(a.pressure_Pa, r.p, 0.05 + 2e-6 * r.p);
    EXPECT_NEAR(a.density_kg_m3, r.rho, 0.00005 + 1e-12);
  }
  EXPECT_NEAR(isa_atmosphere(0.0).speed_of_sound_m_s, 340.294, 1e-3);  // the standard's sea-level a0
}

// ISA + dT: the pressure of the standard day, the temperature shifted, the density by the ideal gas law:
// rho(dT) / rho(0) = T_std / (T_std + dT), by hand.
TEST(Atmosphere, TemperatureOffsetKeepsThePressureAndScalesTheDensity) {
  const AtmosphereState a = isa_atmosphere(1000.0), b = isa_atmosphere(1000.0, 20.0);
  EXPECT_DOUBLE_EQ(a.pressure_Pa, b.pressure_Pa);
  EXPECT_NEAR(b.density_kg_m3 / a.density_kg_m3, 281.65 / 301.65, 1e-12);
  EXPECT_NEAR(b.speed_of_sound_m_s / a.speed_of_sound_m_s, std::sqrt(301.65 / 281.65), 1e-12);
}

TEST(Atmosphere, OutOfRangeAltitudeOrOffsetIsRefusedByName) {
  EXPECT_THROW(isa_atmosphere(12000.0), InputError);
  EXPECT_THROW(isa_atmosphere(std::nan("")), InputError);
  EXPECT_THROW(isa_atmosphere(0.0, 100.0), InputError);
  try {
    isa_atmosphere(-1000.0);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("altitude_m"), std::string::npos);
  }
}

}  // namespace
}  // namespace rotorsim::aircraft
