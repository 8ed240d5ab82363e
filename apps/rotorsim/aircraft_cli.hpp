// The aircraft's model switches on the command line, written once for every command that flies or trims the
// Bo105 (trim, fly, run, ...): --fuselage off|direct|neumann, --wake-distortion on|off, --states N,
// --elements N, --modes F,L,T, --mesh FILE. Each absent option keeps the configuration file's choice
// (config/aircraft_options.hpp: AircraftSwitches). Parsed strictly; a refusal names the option (exit 2).
#pragma once

#include "option_validators.hpp"

#include "rotorsim/config/aircraft_options.hpp"
#include "rotorsim/config/build_limits.hpp"
#include "rotorsim/core/errors.hpp"

#include <CLI/CLI.hpp>

#include <fmt/format.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace rotorsim::cli {

struct AircraftSwitchArgs {
  std::string fuselage, wake_distortion, mesh;
  int states = 0, elements = 0;
  std::vector<int> modes;
  bool allow_large = false;

  config::AircraftSwitches switches() const {
    config::AircraftSwitches s;
    if (!fuselage.empty()) s.fuselage = config::parse_fuselage_switch(fuselage);
    if (!wake_distortion.empty()) {
      if (wake_distortion != "on" && wake_distortion != "off")
        throw InputError(fmt::format("--wake-distortion: expected on or off, got '{}'", wake_distortion));
      s.wake_distortion = wake_distortion == "on";
    }
    s.inflow_states = states;
    s.n_elements = elements;
    if (!modes.empty()) {
      if (modes.size() != 3)
        throw InputError(fmt::format("--modes: expected three counts F,L,T (flap, lag, torsion), got {}", modes.size()));
      s.modes_per_dof = std::array<int, 3>{modes[0], modes[1], modes[2]};
    }
    s.mesh_path = mesh;
    if (allow_large) config::set_allow_large_builds(true);
    return s;
  }
};

// Which switches a command takes: `rotorsim bench` sweeps the state count and makes its own meshes, so it leaves
// --states and --mesh out (its own --states is a list).
struct AircraftSwitchSet {
  bool states = true, mesh = true;
};

// Adds the switches to `command`; the values land in *args when the command line is parsed.
inline void add_aircraft_switches(CLI::App* command, const std::shared_ptr<AircraftSwitchArgs>& args,
                                  AircraftSwitchSet set = {}) {
  command->add_option("--fuselage", args->fuselage,
                      "Fuselage-induced flow at the blades: off | direct (paper eq. 8) | neumann (full solve); "
                      "default fuselage_mesh.method of the config");
  command->add_option("--wake-distortion", args->wake_distortion,
                      "Peters-He wake distortion (paper eqs 16-19): on | off; default inflow.wake_distortion");
  if (set.states)
    command->add_option("--states", args->states, "Peters-He inflow states: preset 15, 33, 47, 62 or 96; default the config's")
        ->check(one_of({15, 33, 47, 62, 96}, "a preset state count, 15, 33, 47, 62 or 96"));
  command->add_option("--elements", args->elements, "Blade elements per blade, 4 to 100 (default 20)")->check(whole_in(4, 100));
  command->add_option("--modes", args->modes, "Blade modes per DOF F,L,T (flap, lag, torsion), each 0 to 10 (default 6,6,6)")
      ->delimiter(',')
      ->expected(3)
      ->check(whole_in(0, 10));
  command->add_flag("--allow-large", args->allow_large,
                    "Build a fuselage panel model estimated above 2 GB (refused otherwise; docs/errors.md)");
  if (set.mesh) command->add_option("--mesh", args->mesh, "Fuselage mesh file replacing fuselage_mesh.mesh (same transform)");
}

}  // namespace rotorsim::cli
