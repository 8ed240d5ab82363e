// Boundary code (config layer): reads an aerofoil table CSV (format in config/airfoils/*.csv headers and docs/validation/aero.md)
// into an aero::AirfoilTable; every defect is an InputError "file:line:col: column 'x': expected ..., got ...".
#pragma once

#include "rotorsim/aero/airfoil_table.hpp"

#include <string>

namespace rotorsim::config {

aero::AirfoilTable load_airfoil_table(const std::string& path, const std::string& name);
// Same, from text; `file_name` stands for the file in messages.
aero::AirfoilTable parse_airfoil_table(const std::string& text, const std::string& file_name, const std::string& name);

}  // namespace rotorsim::aero
