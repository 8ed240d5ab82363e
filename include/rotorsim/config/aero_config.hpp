// `aero:` section of the aircraft file: the blade aerofoil (its Leishman-Beddoes parameter file and
// the static table it names, paths relative to the aircraft file) and the unsteady-model mode.
#pragma once

#include "rotorsim/aero/airfoil_library.hpp"
#include "rotorsim/aero/leishman_beddoes.hpp"
#include "rotorsim/config/config_node.hpp"

#include <string>

namespace rotorsim::config {

struct AeroConfig {
  std::string blade_airfoil_file;  // resolved path of the parameter file
  aero::AirfoilData blade_airfoil;  // parameters and table, read and checked at load time
  aero::LbOptions options;          // lb_mode and shed_wake_lag

  // The constant model the rotor steps its blade elements with.
  aero::LbModel blade_model() const { return aero::LbModel(blade_airfoil.table, blade_airfoil.params, options); }
};

// Parses an `aero:` node (used by load_aircraft_config and by stand-alone files).
AeroConfig parse_aero(const ConfigNode& node);

}  // namespace rotorsim::config
