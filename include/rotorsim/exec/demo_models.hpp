// Demonstration models of the executive (its own tests fly them; `rotorsim run` flies the aircraft): a 6-DOF
// rigid body under gravity with control moments, and a damped spring-mass. Both have closed-form or conserved answers.
#pragma once

#include "rotorsim/config/aircraft_config.hpp"
#include "rotorsim/config/executive_config.hpp"
#include "rotorsim/exec/frame_model.hpp"
#include "rotorsim/math/rk4.hpp"

#include <Eigen/Dense>  // cross products, inverse

#include <memory>

namespace rotorsim::exec {

// --- Rigid body: constant model, value state, RK4 workspace --------------------------------------
struct RigidBodyDemoModel {
  double mass_kg;
  Eigen::Matrix3d inertia_kg_m2;
  Eigen::Matrix3d inverse_inertia;
  double gravity_m_s2;
  double thrust_N_per_pct;
  double roll_moment_N_m_per_pct, pitch_moment_N_m_per_pct, yaw_moment_N_m_per_pct;
  double hover_collective_pct() const { return mass_kg * gravity_m_s2 / thrust_N_per_pct; }
};
// x = [position NED (m), velocity body (m/s), euler phi theta psi (rad), rates p q r (rad/s)]
using RigidBodyDemoState = Eigen::Matrix<double, 12, 1>;

// dx/dt of the rigid body: Newton in body axes (v_dot = F/m - w x v), Euler's equations with the full
// inertia (w_dot = I^-1 (M - w x I w)), Euler 3-2-1 kinematics (paper eqs 45-47, math/rotations.hpp).
void rigid_body_derivative(const RigidBodyDemoModel& m, const ControlInputs& u, const RigidBodyDemoState& x,
                           RigidBodyDemoState& xdot);

class RigidBodyDemo final : public FrameModel {
 public:
  RigidBodyDemo(const RigidBodyDemoModel& model, const RigidBodyDemoState& initial);
  std::string_view name() const override { return "demo_rigid_body"; }
  ControlInputs initial_controls() const override;  // hover collective, centred stick and pedal
  void reset() override { x_ = initial_; }
  void step(const ControlInputs& u, double t_s, double dt_s) override;
  void outputs(VehicleOutputs& y) const override;
  const RigidBodyDemoState& state() const { return x_; }
  void set_state(const RigidBodyDemoState& x) { x_ = x; }
  const RigidBodyDemoModel& model() const { return model_; }

 private:
  // State value: the 12 rigid-body states, then the last applied controls (4, % of travel; outputs
  // report the thrust and moments they give).
  std::size_t do_state_size() const override { return 16; }
  void do_save_state(std::span<double> x) const override;
  void do_restore_state(std::span<const double> x) override;

  RigidBodyDemoModel model_;
  RigidBodyDemoState initial_;
  RigidBodyDemoState x_;
  math::Rk4<RigidBodyDemoState> rk4_;
  ControlInputs last_u_;
};

// --- Damped spring-mass: x'' + 2 zeta w x' + w^2 x = a (collective - 50 %) --------------------------
struct SpringMassDemoModel {
  double omega_rad_s;
  double damping_ratio;
  double acceleration_m_s2_per_pct;
};
using SpringMassDemoState = Eigen::Vector2d;  // [x (m), x_dot (m/s)]

class SpringMassDemo final : public FrameModel {
 public:
  SpringMassDemo(const SpringMassDemoModel& model, const SpringMassDemoState& initial);
  std::string_view name() const override { return "demo_spring_mass"; }
  ControlInputs initial_controls() const override { return {}; }  // 50 % everywhere: no force
  void reset() override { x_ = initial_; }
  void step(const ControlInputs& u, double t_s, double dt_s) override;
  // x goes out as position_earth_m[2] (down) and x_dot as velocity_body_m_s[2].
  void outputs(VehicleOutputs& y) const override;
  const SpringMassDemoState& state() const { return x_; }

 private:
  // State value: [x (m), x_dot (m/s)].
  std::size_t do_state_size() const override { return 2; }
  void do_save_state(std::span<double> x) const override { x[0] = x_(0), x[1] = x_(1); }
  void do_restore_state(std::span<const double> x) override { x_ << x[0], x[1]; }

  SpringMassDemoModel model_;
  SpringMassDemoState initial_;
  SpringMassDemoState x_;
  math::Rk4<SpringMassDemoState> rk4_;
};

// Exact response of the spring-mass from rest at x = 0 to a step of acceleration a applied at tau = 0:
// x(tau) = a/w^2 [1 - e^{-zeta w tau} (cos(wd tau) + zeta/sqrt(1-zeta^2) sin(wd tau))], wd = w sqrt(1-zeta^2).
double spring_mass_step_response_m(const SpringMassDemoModel& m, double step_acceleration_m_s2, double tau_s);

// The demonstration model `executive.model` names, built from the aircraft file (rigid body: its mass section).
// InputError for executive.model: bo105 (the aircraft is built by src/flight, RunOptions::aircraft_factory).
std::unique_ptr<FrameModel> make_configured_model(const config::AircraftConfig& aircraft);

}  // namespace rotorsim::exec
