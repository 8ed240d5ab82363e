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
  // The rotor's own steps per frame (rotor::RotorOptions::steps_per_frame), 1 to 16; 0 (the key absent) = what the
  // wake truncation needs: 2 when its highest power P is 13 or more (the 96-state preset, whose loads-inflow loop
  // diverges at 2 ms in forward flight: docs/rotor.md), else 1 (wind_tunnel_rotor_options resolves it).
  int steps_per_frame = 0;
  bool quasi_static_beyond_nyquist = false;  // rotor::RotorOptions::quasi_static_beyond_nyquist
  int root_inertia_points = 4;               // rotor::RotorOptions::root_inertia_points (0..50): inertia-only points inside the cut-out
  bool implicit_wake_coupling = false;       // rotor::RotorOptions::implicit_wake_coupling: the lift's response to the wake, implicit
  double long_step_threshold_deg = 5.5;      // rotor::RotorOptions::long_step_threshold_rad, in deg (1..180)
  bool tension_from_loads = true;            // rotor::RotorOptions::tension_from_loads
  bool inflow_forcing_extrapolated = true;   // rotor::RotorOptions::inflow_forcing_extrapolated
  int inflow_forcing_extrapolated_max_radial_index = 5;  // rotor::RotorOptions::inflow_forcing_extrapolated_max_radial_index
};
// The rotor steps per frame a Peters-He truncation needs at a 2 ms frame (see steps_per_frame above): 2 for P >= 13.
int rotor_steps_needed_for_wake(int max_harmonic, int max_power);
RotorModelConfig parse_rotor_model(const ConfigNode& section);

}  // namespace rotorsim::config
