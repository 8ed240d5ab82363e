// Pilot controls in % of travel onto the main rotor's blade angles at the hub (issue 14 "Controls"): each
// control maps linearly by its range, angle = at_0 + (at_100 - at_0) pct / 100, pct in [0, 100] (the config's
// `controls:` section gives the ranges; which stick direction is 100 % is the rigging's, stated there).
// theta0 from the collective, theta1s from the longitudinal cyclic, theta1c from the lateral cyclic, for
// theta(psi) = theta0 + theta1c cos psi + theta1s sin psi (rotor_model.hpp).
#pragma once

#include "rotorsim/core/errors.hpp"

#include <cmath>
#include <string>

namespace rotorsim::rotor {

struct ControlRange {
  double at_0_pct_rad = 0.0;
  double at_100_pct_rad = 0.0;
  double angle_rad(double pct) const { return at_0_pct_rad + (at_100_pct_rad - at_0_pct_rad) * (pct / 100.0); }
  // The inverse (a trim's angle back to % of travel); at_100 != at_0 (the config refuses equal ends).
  double percent(double angle_rad_value) const {
    return 100.0 * (angle_rad_value - at_0_pct_rad) / (at_100_pct_rad - at_0_pct_rad);
  }
};

struct MainRotorRigging {
  ControlRange collective, longitudinal_cyclic, lateral_cyclic;
};

struct MainRotorControlsPercent {
  double collective_pct = 50.0, longitudinal_pct = 50.0, lateral_pct = 50.0;
};

struct MainRotorAngles {
  double theta0_rad = 0.0, theta1c_rad = 0.0, theta1s_rad = 0.0;
};

// Throws InputError naming the control when a percentage is not finite or outside [0, 100] (a control at the
// boundary of its data, e.g. an LCM message or a scenario).
inline MainRotorAngles main_rotor_angles(const MainRotorRigging& rig, const MainRotorControlsPercent& pct) {
  const auto check = [](double v, const char* name) {
    if (!(std::isfinite(v) && v >= 0.0 && v <= 100.0))
      throw InputError(std::string("main rotor control ") + name + " must be finite and in [0, 100] % of travel (got " +
                       std::to_string(v) + ")");
  };
  check(pct.collective_pct, "collective");
  check(pct.longitudinal_pct, "longitudinal cyclic");
  check(pct.lateral_pct, "lateral cyclic");
  MainRotorAngles a;
  a.theta0_rad = rig.collective.angle_rad(pct.collective_pct);
  a.theta1s_rad = rig.longitudinal_cyclic.angle_rad(pct.longitudinal_pct);
  a.theta1c_rad = rig.lateral_cyclic.angle_rad(pct.lateral_pct);
  return a;
}

}  // namespace rotorsim::rotor
