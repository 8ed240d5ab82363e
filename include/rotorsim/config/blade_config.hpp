// Blade-file schema (stand-alone blade files and the `blade:` section of an aircraft file, same keys):
// radius_m, root_offset_m, omega_rad_s, root{flap, lag, torsion_spring_N_m_per_rad}, stations{...}.
#pragma once

#include "rotorsim/blade/blade_description.hpp"
#include "rotorsim/config/config_node.hpp"

#include <string>

namespace rotorsim::config {

struct BladeConfig {
  std::string source_file;
  blade::BladeDescription description;
};

// Parses the blade keys of `node`; every error is an InputError at the offending key or list element.
BladeConfig parse_blade(const ConfigNode& node);

// The `blade:` section of an aircraft file: as parse_blade, and radius_m / omega_rad_s must equal the
// main rotor's (one rotor, one speed).
BladeConfig parse_blade_section(const ConfigNode& node, double main_rotor_radius_m, double main_rotor_omega_rad_s);

// A stand-alone blade file (config/blades/*.yaml).
BladeConfig load_blade_file(const std::string& path, std::vector<ConfigNode::Resolved>* resolved = nullptr);

}  // namespace rotorsim::config
