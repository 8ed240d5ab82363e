// The aircraft as the trim and the derivatives march it, written once for `rotorsim trim` and `rotorsim derivs`:
// built from the configuration (config::build_aircraft_options) with its rotor stepping at a whole number of frames
// per revolution, the one nearest the configured step (2 ms: 70.76 -> 71, dt = 1.9931 ms). At a fraction of a frame
// the discrete rotor is only quasi-periodic, and a march may never settle below a 1e-5 rad (trim) or 1e-7 rad
// (derivatives) periodicity (docs/analysis.md, "Frames per revolution").
#pragma once

#include "rotorsim/aircraft/aircraft_model.hpp"
#include "rotorsim/config/aircraft_options.hpp"
#include "rotorsim/math/units.hpp"

#include <cmath>
#include <memory>

namespace rotorsim::cli {

struct WholeFrameAircraft {
  config::AircraftBuild build;
  std::unique_ptr<aircraft::AircraftModel> model;
  double omega_R_m_s = 0, frames_per_revolution = 0;
};

// wake_skew_every_frame: Peters-He refreshes its L(X) whenever the skew moves (skew_refresh_tolerance 0) instead of
// past the real-time tolerance, so that a small perturbation's skew change reaches the wake (rotorsim derivs).
inline WholeFrameAircraft make_whole_frame_aircraft(const config::AircraftConfig& cfg,
                                                    const config::AircraftSwitches& switches,
                                                    bool wake_skew_every_frame = false) {
  WholeFrameAircraft a;
  a.build = config::build_aircraft_options(cfg, switches);
  rotor::RotorOptions& mr = a.build.options.main_rotor;
  if (wake_skew_every_frame) mr.peters_he.skew_refresh_tolerance = 0.0;
  const double n = std::round(2.0 * math::kPi / (mr.omega_rad_s * mr.dt_s));
  mr.dt_s = 2.0 * math::kPi / (mr.omega_rad_s * n);
  a.frames_per_revolution = n;
  a.model = std::make_unique<aircraft::AircraftModel>(a.build.options);
  a.omega_R_m_s = mr.omega_rad_s * mr.radius_m;
  return a;
}

}  // namespace rotorsim::cli
