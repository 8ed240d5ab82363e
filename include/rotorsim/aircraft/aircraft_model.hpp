// The flying helicopter (issue 15 item 6, paper §2.5): the elastic main rotor, the tail rotor, the empennage and
// the fuselage's own loads on a rigid body, one frame per call. Model / State / Workspace (../shared/STYLE.md):
// AircraftModel is constant after set-up, AircraftState a plain copyable value (copy to save, assign to restore:
// the same continuation bit for bit), AircraftWorkspace the scratch, allocated once. aircraft_step allocates
// nothing and does no I/O.
//
// aircraft_step's stages, top to bottom, all at the state's instant t_n:
//  1. controls: % of travel -> theta0, theta1s, theta1c (rotor/rotor_controls.hpp) and the tail collective;
//  2. main rotor: one rotor_step (docs/rotor.md) with the body's motion at t_n. Its body accelerations at t_n are
//     not known yet (they need the loads at t_n): by default the rotor gets them extrapolated linearly from the
//     two frames before, 2 a_{n-1} - a_{n-2} (second order); with extrapolate_body_acceleration off, a_{n-1}
//     (first order: a one-frame lag, 2 ms).
//     With subtract_blade_rigid_share, the D'Alembert load of the blades riding rigidly with the body is taken
//     out of its loads (the mass properties are the whole helicopter's, blades included:
//     aircraft/rotor_rigid_inertia.hpp);
//  3. tail rotor, empennage (with the main-rotor wake of this frame: lambda_m Omega R, skew 2 atan X), fuselage
//     (with the same wake where it covers the fuselage: aircraft/fuselage_wake.hpp);
//  4. rigid body: the sum of the loads about the CG, one RK4 step (aircraft/rigid_body.hpp). ALL loads are held
//     over the four RK4 stages (the rotor is updated by its own discrete scheme once per frame, as issue 14's
//     budget asks; holding the small airframe loads too keeps one evaluation of each per frame);
//  5. outputs (the loads of t_n and the state at t_n + dt).
// Wind: constant over the frame, earth axes (north, east, down), turned into body axes with the attitude at t_n.
#pragma once

#include "rotorsim/aircraft/empennage.hpp"
#include "rotorsim/aircraft/fuselage_wake.hpp"
#include "rotorsim/aircraft/rigid_body.hpp"
#include "rotorsim/aircraft/rotor_rigid_inertia.hpp"
#include "rotorsim/aircraft/tail_rotor.hpp"
#include "rotorsim/fuselage/fuselage_loads.hpp"
#include "rotorsim/rotor/rotor_controls.hpp"
#include "rotorsim/rotor/rotor_model.hpp"

#include <Eigen/Core>

#include <memory>

namespace rotorsim::aircraft {

struct AircraftOptions {
  rotor::RotorOptions main_rotor;  // its hub, air (density, speed of sound) and dt_s are the aircraft's
  TailRotorOptions tail_rotor;
  LiftingSurfaceOptions horizontal_stabiliser, vertical_fin;
  fuselage::FuselageLoadsOptions fuselage;
  FuselageWakeOptions fuselage_wake;  // the main-rotor wake on the fuselage (off unless the config enables it)
  MassProperties mass;
  double gravity_m_s2 = 9.80665;
  rotor::MainRotorRigging main_rigging;
  rotor::ControlRange pedal;  // tail-rotor collective against pedal %
  // Take the blades' rigid D'Alembert share out of the rotor's loads (rotor_rigid_inertia.hpp): the mass
  // properties are the whole helicopter's, so without it the blades' mass is counted twice (L_r -3.96 -> +0.29 /s
  // at 80 kt). It was off while it showed a growing rotor-body whirl near 3.5 Hz in hover; that whirl was the
  // rotor's one-frame lag on the body accelerations (it is damped at 0.5 ms and with extrapolate_body_acceleration
  // at 2 ms: tests/aircraft/test_body_acceleration_feed.cpp), so it is on.
  bool subtract_blade_rigid_share = true;
  // The body accelerations the rotor sees (stage 2): 2 a_{n-1} - a_{n-2} (true) or a_{n-1} (false). The rotor's
  // loads depend on them at once (the blades' D'Alembert loads, the modes they drive), so a body-rotor mode
  // sees the one-frame lag as a phase lag in its loop: with the blades' rigid share taken out, the hover aircraft's
  // regressing-lag whirl near 3.5 Hz grew at 2 ms with the lag and is damped with the extrapolation, as it is at
  // 0.5 ms either way (tests/aircraft/test_body_acceleration_feed.cpp). Trims and the derivatives' marches set
  // the accelerations themselves (aircraft_loads_frame) and are not affected.
  bool extrapolate_body_acceleration = true;
};

class AircraftModel {
 public:
  explicit AircraftModel(const AircraftOptions& options);  // InputError naming a bad number
  AircraftModel(const AircraftModel&) = delete;
  AircraftModel& operator=(const AircraftModel&) = delete;
  const AircraftOptions& options() const noexcept { return options_; }
  double dt_s() const noexcept { return options_.main_rotor.dt_s; }

  AircraftOptions options_;
  std::unique_ptr<const rotor::RotorModel> rotor;
  TailRotorModel tail_rotor;
  LiftingSurfaceModel horizontal_stabiliser, vertical_fin;
  fuselage::FuselageLoadsModel fuselage;
  RigidBodyModel body;
  RotorRigidInertia rotor_rigid;  // the blades as a rigid part of the airframe (already in `body`)
  panel::RotorDiscGrid main_disc;  // the main rotor's disc for the wake on the empennage and the fuselage
  FuselageWakeModel fuselage_wake;
};

struct PilotControls {
  double collective_pct = 50.0, longitudinal_pct = 50.0, lateral_pct = 50.0, pedal_pct = 50.0;
};

struct AircraftState {
  RigidBodyState body;
  rotor::RotorState rotor;
  TailRotorState tail_rotor;
  RigidBodyRates last_rates{};  // rigid-body rates of the previous frame (the rotor's body accelerations)
  double time_s = 0.0;
  // The body accelerations of the frame before last_rates' (for the extrapolation of stage 2); absent after
  // make_aircraft_state and a trim, so their first frame feeds last_rates as they are.
  Eigen::Vector3d uvw_dot_before_m_s2 = Eigen::Vector3d::Zero(), pqr_dot_before_rad_s2 = Eigen::Vector3d::Zero();
  bool has_rates_before = false;
};
AircraftState make_aircraft_state(const AircraftModel& model, const RigidBodyState& body);

struct AircraftWorkspace {
  explicit AircraftWorkspace(const AircraftModel& model) : rotor(*model.rotor) {}
  rotor::RotorWorkspace rotor;
};

struct AircraftOutputs {
  BodyForces main_rotor, tail_rotor, horizontal_stabiliser, vertical_fin, fuselage, total;  // about the CG, body axes
  rotor::RotorOutputs rotor;
  TailRotorOutputs tail;
  FuselageWakeAir fuselage_wake;  // the downwash the fuselage's loads saw (zero when off or clear of the wake)
  double theta0_rad = 0, theta1s_rad = 0, theta1c_rad = 0, tail_collective_rad = 0;
  RigidBodyRates rates{};  // at t_n, with the loads of t_n
};

// Stages 1-3 and the rigid-body rates of the summed loads, without advancing the body: the rotor, its wake and the
// tail-rotor inflow advance one frame, the body state stays (for a trim that marches the rotor at a frozen flight
// condition; state.last_rates is left as it is, so the rotor sees the body accelerations the caller put there).
AircraftOutputs aircraft_loads_frame(const AircraftModel& model, const PilotControls& controls,
                                     const Eigen::Vector3d& wind_earth_m_s, double dt_s, AircraftState& state,
                                     AircraftWorkspace& ws);

// One frame (see the top). dt_s must equal the model's. Throws InputError for controls outside [0, 100] %,
// DivergenceError for a non-finite state.
AircraftOutputs aircraft_step(const AircraftModel& model, const PilotControls& controls,
                              const Eigen::Vector3d& wind_earth_m_s, double dt_s, AircraftState& state,
                              AircraftWorkspace& ws);

}  // namespace rotorsim::aircraft
