// The isolated rotor in a wind tunnel (issue 14 item 2; conventions of BRIEF_S3): the hub at the body
// origin, no shaft tilt, the body at rest, and the tunnel's air in body axes (x forward, y starboard,
// z down) at the speed V and shaft angle alpha_s:
//   wind_body_m_s = V (-cos alpha_s, 0, -sin alpha_s).
// alpha_s is positive nose-up (the shaft tilted aft against the wind); a NEGATIVE alpha_s (the propulsive
// attitude, shaft tilted forward) gives the air a +z (down) component, i.e. a free-stream ratio
// lambda_f = -V sin(alpha_s) / (Omega R) > 0 down through the disc, and mu = V cos(alpha_s) / (Omega R).
#pragma once

#include "rotorsim/rotor/rotor_model.hpp"

namespace rotorsim::analysis {

// Root pitch controls theta(psi) = theta0 + theta1c cos psi + theta1s sin psi (rotor_model.hpp), rad.
struct RotorControls {
  double theta0_rad = 0, theta1c_rad = 0, theta1s_rad = 0;
};

struct WindTunnelCondition {
  double speed_m_s = 0;        // tunnel speed V >= 0
  double shaft_alpha_rad = 0;  // alpha_s, |alpha_s| < 90 deg, positive nose-up (see above)
};

// Throws InputError naming the field and value for a non-finite or out-of-range condition.
void check_condition(const WindTunnelCondition& c);

// The rotor inputs of the tunnel: body at rest (BodyMotion zero), the wind above in body axes, the controls.
// Throws InputError for a bad condition or non-finite controls.
rotor::RotorInputs wind_tunnel_inputs(const WindTunnelCondition& c, const RotorControls& controls);

// mu = V cos(alpha_s) / (Omega R).
double advance_ratio(const rotor::RotorModel& model, const WindTunnelCondition& c);

// The speed V = mu Omega R / cos(alpha_s) of advance ratio mu >= 0 at the shaft angle.
WindTunnelCondition condition_for_advance_ratio(const rotor::RotorModel& model, double mu, double shaft_alpha_rad);

// The free-stream inflow ratio through the disc, positive down: lambda_f = -V sin(alpha_s) / (Omega R).
double freestream_inflow_ratio(const rotor::RotorModel& model, const WindTunnelCondition& c);

// A copy of rotor options set up as the tunnel's rotor: hub at the body origin, no shaft tilt, no rotor
// sideslip (the rest unchanged). trim_rotor requires these (it checks them).
rotor::RotorOptions wind_tunnel_options(rotor::RotorOptions options);

// Controls from and into RotorInputs.
RotorControls controls_of(const rotor::RotorInputs& in);

}  // namespace rotorsim::analysis
