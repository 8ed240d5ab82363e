// Boundary code (config layer): the one place an aircraft configuration becomes the physics' options
// (issue 15 item 6). config/bo105.yaml's sections -> aircraft::AircraftOptions: the elastic main rotor
// (rotor_config.hpp's mapping, on the aircraft's hub and shaft), the tail rotor, the empennage, the fuselage's
// own loads, the mass, the control rigging, ISA air at the configured altitude, and - unless switched off -
// the fuselage-flow operator of the body under the main rotor (the rotor-plane operator on the rotor's own
// element stations).
//
// The switches are the run-time choices a CLI offers on top of the file (each empty/zero = the file's value).
#pragma once

#include "rotorsim/aircraft/aircraft_model.hpp"
#include "rotorsim/config/aircraft_config.hpp"
#include "rotorsim/config/rotor_config.hpp"
#include "rotorsim/panel/mesh.hpp"

#include <array>
#include <cstddef>
#include <optional>
#include <string>

namespace rotorsim::config {

// "off" (isolated rotor flow: no fuselage-induced velocity at the blades), "direct" (paper eq. 8) or
// "neumann" (the full no-penetration solve); empty = fuselage_mesh.method of the file.
struct AircraftSwitches {
  std::string fuselage;
  std::optional<bool> wake_distortion;           // empty: inflow.wake_distortion of the file
  int inflow_states = 0;                         // 0: the file's; else a preset (15, 33, 47, 62, 96)
  int n_elements = 0;                            // 0: the file's rotor_model.n_elements (20 without the section)
  std::optional<std::array<int, 3>> modes_per_dof;  // flap, lag, torsion; empty: the file's (6 each without it)
  std::string mesh_path;                         // empty: fuselage_mesh.mesh of the file
};

// Parses a --fuselage value (off | direct | neumann); InputError naming `option` otherwise.
std::string parse_fuselage_switch(const std::string& value, const std::string& option = "--fuselage");

struct AircraftBuild {
  aircraft::AircraftOptions options;
  std::string fuselage_method;  // "off", "direct" or "neumann": what was built
  std::size_t fuselage_panels = 0;
  panel::MeshReport mesh_report;
  int inflow_states = 0;        // Peters-He states of the rotor
};

// The aircraft file's main rotor as the isolated rotor of a wind tunnel (rotor_config.hpp: feed it to
// wind_tunnel_rotor_options with switches.inflow_states and to build_wind_tunnel_fuselage), with the switches
// applied as build_aircraft_options applies them: elements, modes, wake distortion, the mesh file. The same
// refusals (InputError naming the switch), --states and --mesh checked here too; the fuselage method is not
// read (the caller picks it).
RotorConfig wind_tunnel_rotor_config(const AircraftConfig& config, const AircraftSwitches& switches = {});

// Throws InputError (naming the switch or the file's section) for a bad switch, a mesh that cuts the disc or a
// mesh file that cannot be read.
AircraftBuild build_aircraft_options(const AircraftConfig& config, const AircraftSwitches& switches = {});

}  // namespace rotorsim::config
