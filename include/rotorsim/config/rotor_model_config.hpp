// The `rotor_model:` section (optional, every key optional) of a rotor or aircraft file: the discretisation of the
// assembled rotor (config/rotor_config.hpp, config/aircraft_options.hpp).
#pragma once

#include "rotorsim/config/config_node.hpp"
#include "rotorsim/rotor/rotor_model.hpp"

#include <array>

namespace rotorsim::config {

struct RotorModelConfig {
  int n_elements = 20;                                        // per blade (issue 14's default)
  rotor::ElementSpacing spacing = rotor::ElementSpacing::EqualAnnuli;
  std::array<int, 3> modes_per_dof = {6, 6, 6};               // flap, lag, torsion (paper: 6 each)
  std::array<double, 3> damping_ratio = {0.01, 0.01, 0.01};   // structural, of critical, per DOF
  double dt_s = 0.002;                                        // the 2 ms frame
};
RotorModelConfig parse_rotor_model(const ConfigNode& section);

}  // namespace rotorsim::config
