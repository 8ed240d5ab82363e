// The main rotor's blades as a rigid part of the airframe, and the share of the rotor's hub loads that this rigid
// part's motion with the body makes.
//
// Why: the configuration's mass and inertias are those of the whole helicopter (Padfield's Helisim Bo105, [H]),
// blades included, so the rigid body (eqs 39-47) already carries the blades' mass and inertia. The rotor's hub
// loads (eq 80, integrated form) hold every element's D'Alembert load, -dm a, where a is the element's absolute
// acceleration, and so also the load of the blades riding rigidly with the body. Adding both counts the blades
// twice. Measured before this correction (docs/derivs_cli.md, 80 kt): a held yaw rate gave the main rotor a side
// force of -3597 N per rad/s, the blades' mass (87 kg of elements) times the turn's centripetal acceleration
// u r, and through the 1.48 m hub height L_r = -3.96 /s against the identified +0.41 to +0.99.
//
// The rigid part: the blades' mass as a point at their CG (on the shaft, above the hub by the precone), fixed to
// the body. Its D'Alembert load on the body, about the CG, body axes:
//   F = -m a_c,   a_c = du/dt + omega x u + domega/dt x c + omega x (omega x c)     (c: their CG from the aircraft CG)
//   M = c x F
// The aircraft subtracts it from the rotor's loads (aircraft_model.cpp, stage 2).
// Why not also the blades' own rotational inertia about their CG (J_shaft = N_b sum dm r^2, half of it about an
// in-plane axis, 470 kg m^2 for the Bo105 against I_xx = 1433): whether a published I_xx holds it is not stated
// [E], and the rotor does not react to a roll acceleration like a rigid disc (the flapping blades follow it only
// in part), so taking out J domega/dt would leave a large negative inertia in the rotor's loads. Measured: with it
// taken out too, the one-frame lag of the body accelerations the rotor sees (aircraft_model.hpp, stage 2) grew to
// 4 % of a hover roll response (the CVODE reference test, tests/aircraft/test_held_loads_cvode.cpp). So the config's
// inertias are read as the helicopter's with the blades' mass lumped at their CG; the blades' own inertia is the
// rotor model's.
//
// Geometry of the undeflected blades (the element quadrature of the rotor: centres r_m, widths, rho A): height
// (r - eR) sin(precone) above the hub. Only the elements the rotor integrates count: the blade inside the cut-out
// and the hub are left to the rigid body.
#pragma once

#include "rotorsim/aircraft/rigid_body.hpp"
#include "rotorsim/rotor/rotor_model.hpp"

#include <Eigen/Core>

namespace rotorsim::aircraft {

struct RotorRigidInertia {
  double mass_kg = 0.0;                                 // all blades' elements
  Eigen::Vector3d cg_body_m = Eigen::Vector3d::Zero();  // c: from the aircraft CG, body axes
};

// InputError for fewer than 2 blades (one blade's CG is off the shaft).
RotorRigidInertia rotor_rigid_inertia(const rotor::RotorModel& rotor);

// The D'Alembert load of the rigid part (above) on the body, about the CG, body axes. Allocates nothing.
BodyForces rigid_rotor_dalembert_load(const RotorRigidInertia& rigid, const Eigen::Vector3d& uvw_m_s,
                                      const Eigen::Vector3d& uvw_dot_m_s2, const Eigen::Vector3d& pqr_rad_s,
                                      const Eigen::Vector3d& pqr_dot_rad_s2);

}  // namespace rotorsim::aircraft
