// Demonstration models for the executive (rigid body under gravity with control moments, damped
// spring-mass). Rigid-body kinematics use paper eqs 45-47 through math/rotations.hpp.
#include "rotorsim/exec/demo_models.hpp"

#include "rotorsim/core/errors.hpp"
#include "rotorsim/math/rotations.hpp"
#include "rotorsim/math/units.hpp"

#include <cmath>

namespace rotorsim::exec {

void rigid_body_derivative(const RigidBodyDemoModel& m, const ControlInputs& u, const RigidBodyDemoState& x,
                           RigidBodyDemoState& xdot) {
  const Eigen::Vector3d v = x.segment<3>(3);
  const double phi = x(6), theta = x(7), psi = x(8);
  const Eigen::Vector3d w = x.segment<3>(9);
  const Eigen::Matrix3d R_body_from_earth = math::R_body_from_earth(phi, theta, psi);
  const Eigen::Vector3d gravity_body = R_body_from_earth * Eigen::Vector3d(0.0, 0.0, m.mass_kg * m.gravity_m_s2);
  const Eigen::Vector3d thrust_body(0.0, 0.0, -m.thrust_N_per_pct * u.collective_pct);
  // Right stick rolls right (+p), forward stick pitches nose down (-q), right pedal yaws right (+r).
  const Eigen::Vector3d moment_body(m.roll_moment_N_m_per_pct * (u.lateral_pct - 50.0),
                                    -m.pitch_moment_N_m_per_pct * (u.longitudinal_pct - 50.0),
                                    m.yaw_moment_N_m_per_pct * (u.pedal_pct - 50.0));
  xdot.segment<3>(0) = R_body_from_earth.transpose() * v;
  xdot.segment<3>(3) = (gravity_body + thrust_body) / m.mass_kg - w.cross(v);
  xdot.segment<3>(6) = math::euler_rates_321(phi, theta, w);  // paper eqs 45-47
  xdot.segment<3>(9) = m.inverse_inertia * (moment_body - w.cross(m.inertia_kg_m2 * w));
}

RigidBodyDemo::RigidBodyDemo(const RigidBodyDemoModel& model, const RigidBodyDemoState& initial)
    : model_(model), initial_(initial), x_(initial) {
  last_u_ = initial_controls();
}

ControlInputs RigidBodyDemo::initial_controls() const {
  ControlInputs u;
  u.collective_pct = model_.hover_collective_pct();
  return u;
}

void RigidBodyDemo::step(const ControlInputs& u, double t_s, double dt_s) {
  last_u_ = u;
  rk4_.step([&](double, const RigidBodyDemoState& x, RigidBodyDemoState& xdot) {
    rigid_body_derivative(model_, u, x, xdot);
  }, t_s, dt_s, x_);
}

void RigidBodyDemo::outputs(VehicleOutputs& y) const {
  y = VehicleOutputs{};
  for (int i = 0; i < 3; ++i) {
    y.position_earth_m[i] = x_(i);
    y.velocity_body_m_s[i] = x_(3 + i);
    y.euler_rad[i] = x_(6 + i);
    y.rates_body_rad_s[i] = x_(9 + i);
  }
  y.main_rotor_thrust_N = model_.thrust_N_per_pct * last_u_.collective_pct;
  y.hub_force_body_N = {0.0, 0.0, -y.main_rotor_thrust_N};
  y.hub_moment_body_N_m = {model_.roll_moment_N_m_per_pct * (last_u_.lateral_pct - 50.0),
                           -model_.pitch_moment_N_m_per_pct * (last_u_.longitudinal_pct - 50.0),
                           model_.yaw_moment_N_m_per_pct * (last_u_.pedal_pct - 50.0)};
}

void RigidBodyDemo::do_save_state(std::span<double> x) const {
  for (int i = 0; i < 12; ++i) x[i] = x_(i);
  x[12] = last_u_.collective_pct, x[13] = last_u_.longitudinal_pct, x[14] = last_u_.lateral_pct, x[15] = last_u_.pedal_pct;
}

void RigidBodyDemo::do_restore_state(std::span<const double> x) {
  for (int i = 0; i < 12; ++i) x_(i) = x[i];
  last_u_ = {x[12], x[13], x[14], x[15]};
}

SpringMassDemo::SpringMassDemo(const SpringMassDemoModel& model, const SpringMassDemoState& initial)
    : model_(model), initial_(initial), x_(initial) {}

void SpringMassDemo::step(const ControlInputs& u, double t_s, double dt_s) {
  const double a = model_.acceleration_m_s2_per_pct * (u.collective_pct - 50.0);
  const double w = model_.omega_rad_s, z = model_.damping_ratio;
  rk4_.step([&](double, const SpringMassDemoState& x, SpringMassDemoState& xdot) {
    xdot(0) = x(1);
    xdot(1) = a - 2.0 * z * w * x(1) - w * w * x(0);
  }, t_s, dt_s, x_);
}

void SpringMassDemo::outputs(VehicleOutputs& y) const {
  y = VehicleOutputs{};
  y.position_earth_m[2] = x_(0);
  y.velocity_body_m_s[2] = x_(1);
}

double spring_mass_step_response_m(const SpringMassDemoModel& m, double a, double tau_s) {
  if (tau_s <= 0.0) return 0.0;
  const double w = m.omega_rad_s, z = m.damping_ratio;
  const double wd = w * std::sqrt(1.0 - z * z);
  return a / (w * w) * (1.0 - std::exp(-z * w * tau_s) * (std::cos(wd * tau_s) + z / std::sqrt(1.0 - z * z) * std::sin(wd * tau_s)));
}

std::unique_ptr<FrameModel> make_configured_model(const config::AircraftConfig& a) {
  const config::ExecutiveConfig& e = a.executive;
  if (e.model == config::RunModel::Bo105)
    throw InputError(a.source_file + ": executive.model: bo105 is the aircraft (src/flight builds and trims it: "
                     "rotorsim run); this builds only demo_rigid_body or demo_spring_mass");
  if (e.model == config::RunModel::DemoSpringMass) {
    const SpringMassDemoModel m{math::kTwoPi * e.spring_mass.natural_frequency_Hz, e.spring_mass.damping_ratio,
                                e.spring_mass.acceleration_m_s2_per_pct};
    return std::make_unique<SpringMassDemo>(m, SpringMassDemoState::Zero());
  }
  RigidBodyDemoModel m;
  m.mass_kg = a.mass.mass_kg;
  m.inertia_kg_m2 = a.mass.inertia_kg_m2();
  m.inverse_inertia = m.inertia_kg_m2.inverse();
  m.gravity_m_s2 = a.environment.gravity_m_s2;
  m.thrust_N_per_pct = e.rigid_body.thrust_N_per_pct;
  m.roll_moment_N_m_per_pct = e.rigid_body.roll_moment_N_m_per_pct;
  m.pitch_moment_N_m_per_pct = e.rigid_body.pitch_moment_N_m_per_pct;
  m.yaw_moment_N_m_per_pct = e.rigid_body.yaw_moment_N_m_per_pct;
  return std::make_unique<RigidBodyDemo>(m, RigidBodyDemoState::Zero());
}

}  // namespace rotorsim::exec
