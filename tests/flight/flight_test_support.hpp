// Shared by the flight tests: the configured Bo105 at the reference configuration of issue 15 (33 Peters-He
// states, fuselage direct, wake distortion on, 20 elements, 6 modes per DOF), always with explicit switches (the
// file's 62 states are not what these tests are about).
#pragma once

#include "rotorsim/config/aircraft_config.hpp"
#include "rotorsim/flight/configured_aircraft.hpp"

#include <string>

namespace rotorsim::flight::test {

inline std::string bo105_config_path() { return std::string(ROTORSIM_SOURCE_DIR) + "/config/bo105.yaml"; }

inline AircraftRunSettings reference_settings(double speed_kt = 0.0, int states = 33) {
  AircraftRunSettings s;
  s.switches.fuselage = "direct";
  s.switches.wake_distortion = true;
  s.switches.inflow_states = states;
  s.switches.n_elements = 20;
  s.switches.modes_per_dof = std::array<int, 3>{6, 6, 6};
  s.speed_kt = speed_kt;
  return s;
}

inline ConfiguredAircraft reference_aircraft(double speed_kt = 0.0, std::FILE* messages = stdout) {
  return make_configured_aircraft(config::load_aircraft_config(bo105_config_path()), reference_settings(speed_kt),
                                  messages);
}

}  // namespace rotorsim::flight::test
