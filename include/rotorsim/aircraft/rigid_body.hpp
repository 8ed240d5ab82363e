// The fuselage as a rigid body (paper §2.5.1, eqs 39-47): translational and rotational dynamics in body axes
// about the CG (x forward, y starboard, z down), Euler-angle kinematics (roll Phi, pitch Theta, yaw Psi; the
// 3-2-1 sequence) and the earth-axes position (north, east, down). Forces and moments are the sum of every
// component's loads about the CG in body axes (N, N m), applied externally.
//
// The roll-yaw coupling through I_xz (eqs 23 and 25 hold p_dot and r_dot implicitly) is solved in closed form,
// eqs 29-30 / 42, 44. The printed coefficients k_2 (eq 32) divides by I_xz, singular for a body with I_xz = 0;
// here every coefficient is written over D = I_xx I_zz - I_xz^2 (the same values, eqs 31-38 multiplied out):
//   p_dot = [ I_xz (I_xx - I_yy + I_zz) p q + (I_zz (I_yy - I_zz) - I_xz^2) q r + I_zz L + I_xz N ] / D
//   r_dot = [ (I_xx (I_xx - I_yy) + I_xz^2) p q + I_xz (I_yy - I_zz - I_xx) q r + I_xz L + I_xx N ] / D
// Eqs 45-47 are singular at Theta = +-90 deg: a step that reaches |cos Theta| < 1e-6 throws DivergenceError.
#pragma once

#include <Eigen/Core>

namespace rotorsim::aircraft {

struct MassProperties {
  double mass_kg = 0.0;
  double Ixx_kg_m2 = 0.0, Iyy_kg_m2 = 0.0, Izz_kg_m2 = 0.0, Ixz_kg_m2 = 0.0;  // body axes at the CG
};

// Constant data: the mass, the inertias and the coefficients of eqs 31-38 (over D, see above).
struct RigidBodyModel {
  MassProperties mass;
  double gravity_m_s2 = 9.80665;
  double f1 = 0, f2 = 0, f3 = 0, f4 = 0;  // p_dot = f1 p q + f2 q r + f3 N + f4 L   (eq 42)
  double k1 = 0, k2 = 0, k3 = 0, k4 = 0;  // r_dot = k1 p q + k2 q r + k3 N + k4 L   (eq 44)
};
// Throws InputError naming the number: mass and gravity finite > 0, inertias finite > 0, D > 0 and the
// triangle inequalities of a real body's principal moments.
RigidBodyModel make_rigid_body_model(const MassProperties& mass, double gravity_m_s2 = 9.80665);

struct RigidBodyState {
  Eigen::Vector3d uvw_m_s = Eigen::Vector3d::Zero();     // CG velocity, body axes
  Eigen::Vector3d pqr_rad_s = Eigen::Vector3d::Zero();   // angular velocity, body axes
  Eigen::Vector3d euler_rad = Eigen::Vector3d::Zero();   // Phi, Theta, Psi
  Eigen::Vector3d position_ned_m = Eigen::Vector3d::Zero();  // earth axes: north, east, down
};

// d/dt of every state (same layout). Zero by default (a value-initialised Eigen vector is not).
struct RigidBodyRates {
  Eigen::Vector3d uvw_dot_m_s2 = Eigen::Vector3d::Zero(), pqr_dot_rad_s2 = Eigen::Vector3d::Zero(),
                  euler_dot_rad_s = Eigen::Vector3d::Zero(), position_dot_ned_m_s = Eigen::Vector3d::Zero();
};

struct BodyForces {
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();     // X, Y, Z about the CG, body axes
  Eigen::Vector3d moment_N_m = Eigen::Vector3d::Zero();  // L, M, N
};

// The body axes' orientation: R_body_from_earth = Rx(Phi) Ry(Theta) Rz(Psi) (passive).
Eigen::Matrix3d body_from_earth(const Eigen::Vector3d& euler_rad);

// Eqs 39-47 and the earth-axes velocity R_body_from_earth^T uvw. Allocates nothing.
RigidBodyRates rigid_body_rates(const RigidBodyModel& model, const RigidBodyState& state, const BodyForces& loads);

// One classical RK4 step with the loads held over the step (the caller says where that holds). Allocates
// nothing; DivergenceError on a non-finite state or Theta at +-90 deg.
void rigid_body_rk4_step(const RigidBodyModel& model, const BodyForces& loads, double dt_s, RigidBodyState& state);

}  // namespace rotorsim::aircraft
