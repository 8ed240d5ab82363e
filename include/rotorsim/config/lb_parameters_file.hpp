// Boundary code (config layer): the reader of per-aerofoil Leishman-Beddoes parameter files
// (config/airfoils/*_lb.yaml) with physical-range checks located at file:line:col: key, and the loading
// of a whole aerofoil (its parameter file and the static table it names) into aero's plain values.
#pragma once

#include "rotorsim/aero/airfoil_library.hpp"
#include "rotorsim/aero/lb_parameters.hpp"
#include "rotorsim/config/config_node.hpp"

#include <string>

namespace rotorsim::config {

using aero::AirfoilData;

// Parses the parameter document at `node` (the whole YAML file); `directory` resolves table_file.
aero::LbParameters parse_lb_parameters(const ConfigNode& node, const std::string& directory);
aero::LbParameters load_lb_parameters(const std::string& path);

// Reads `lb_yaml_path` and the table_file it names (relative to it). Errors are located InputErrors.
AirfoilData load_airfoil(const std::string& lb_yaml_path);

}  // namespace rotorsim::config
