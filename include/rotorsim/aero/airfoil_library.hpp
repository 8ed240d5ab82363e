// An aerofoil as the aero module takes it (parameters + static table; config/lb_parameters_file.hpp
// reads one from files), and the analytic flat plate with textbook indicial constants used by tests and studies.
#pragma once

#include "rotorsim/aero/airfoil_table.hpp"
#include "rotorsim/aero/lb_parameters.hpp"

#include <string>

namespace rotorsim::aero {

struct AirfoilData {
  LbParameters params;
  AirfoilTable table;
};

// Thin flat plate, potential flow with Prandtl-Glauert (AirfoilTable::flat_plate, cd0 = 0.0, Mach rows
// 0..0.9 by 0.1, 0.25 deg grid) and C_Na = 2 pi / beta at the same rows. `form` picks the indicial
// constants: Compressible = Leishman-Beddoes 0.3/0.7/0.14/0.53, IncompressibleWagner = R.T. Jones
// 0.165/0.335/0.0455/0.3. No stall: cn1 = 100, -cn2 = 100; other constants are the OpenFAST defaults.
AirfoilData flat_plate_airfoil(IndicialForm form);

}  // namespace rotorsim::aero
