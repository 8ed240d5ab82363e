// Boundary code for `rotorsim run` with `executive.model: bo105`: the aircraft of the configuration file
// (config::build_aircraft_options with the command line's model switches), trimmed in level flight at the
// requested airspeed (analysis::trim_aircraft), as the executive's FrameModel (aircraft_frame_model.hpp).
// initial_controls() is the trim, reset() returns to the trimmed state. Progress and the set-up and trim times
// go to the messages stream (stderr for the CLI).
//
// The rotor's step is the executive's frame (executive.frame_period_s): the rotor's modal transitions are built
// for it. Still air, heading north, the trim's position at the origin, time 0 at the trim.
#pragma once

#include "rotorsim/analysis/aircraft_trim.hpp"
#include "rotorsim/config/aircraft_config.hpp"
#include "rotorsim/config/aircraft_options.hpp"
#include "rotorsim/exec/run_session.hpp"
#include "rotorsim/flight/aircraft_frame_model.hpp"

#include <array>
#include <cstdio>
#include <memory>
#include <string>

namespace rotorsim::flight {

// The trim speeds `rotorsim run --speed-kt` takes: hover to mu = 0.35 of the Bo105 (0.35 x 218 m/s = 148 kt),
// the free-flight trim's validated range (docs/analysis.md).
inline constexpr double kMaxRunSpeedKt = 150.0;
// Blade-load stations published, r/R: the paper's section 3.4 stations (Figs 10-15): 0.144 the effective blade root
// (flap and chord), 0.40 torsion, 0.45 chord, 0.57 flap near mid-span. Every station carries all three moments.
inline constexpr std::array<double, 4> kLoadStationsROverR = {0.144, 0.40, 0.45, 0.57};

struct AircraftRunSettings {
  config::AircraftSwitches switches;  // --fuselage, --wake-distortion, --states, --elements, --modes, --mesh
  double speed_kt = 0.0;              // trim airspeed (level, straight, still air), 0 = hover
};

// InputError "--speed-kt: expected ... 0 to 150 kt, got ..." for a non-finite or out-of-range value.
void check_speed_kt(double speed_kt);

struct ConfiguredAircraft {
  std::unique_ptr<AircraftFrameModel> model;
  analysis::AircraftTrimResult trim;
  std::string fuselage_method;      // off | direct | neumann, as built
  std::size_t fuselage_panels = 0;
  int inflow_states = 0, n_elements = 0;
  std::array<int, 3> modes_per_dof{};
  bool wake_distortion = false;
  double build_s = 0.0, trim_s = 0.0;  // wall time of the model set-up (modes, fuselage operator) and of the trim
  // The resolved choices beyond the file (speed, switches as built): folded into the run's config fingerprint.
  std::string fingerprint_key;
};

// Builds and trims (see the top). InputError for bad settings, a configuration the physics refuses or a trim
// that does not converge (with the trim's residuals); DivergenceError when the trim's march diverges.
// `messages` may be null (silent).
ConfiguredAircraft make_configured_aircraft(const config::AircraftConfig& config, const AircraftRunSettings& settings,
                                            std::FILE* messages);

// The RunOptions::aircraft_factory that builds it (the speed is checked before anything is built).
exec::ModelFactory aircraft_model_factory(const AircraftRunSettings& settings);

}  // namespace rotorsim::flight
