// The tail rotor (issue 15 item 2): rigid blades, centre-hinged (teetering: no coning), pitch-flap coupling
// delta3, linear blade-element aerodynamics (lift slope a, profile drag delta = delta0 + delta2 C_T^2, the
// Helisim form of Padfield's Appendix 4B), uniform induced inflow with first-order dynamics, speed geared to
// the main rotor. Thrust and torque follow in closed form from the blade-element integrals over the blade
// (x = r/R from the root cut-out x0 to 1) and the azimuth (derived with sympy: tools/derive_tail_rotor.py).
//
// Disc frame: z_T = the thrust axis (config, body axes); the flow "down through the disc" is along -z_T. With
// the air velocity relative to the hub V (body axes), mu = |V - (V.z_T) z_T| / (Omega R) and the free-stream
// ratio lambda_c = -(V.z_T) / (Omega R); lambda = lambda_c + lambda_0 (lambda_0 the induced state). Azimuth
// psi from the in-plane wind's downstream direction, in the direction of rotation.
//
// Per unit span, small angles (non-dimensional with Omega R): U_T = x + mu sin psi, U_P = lambda + x beta' +
// mu beta cos psi, theta = theta0 + theta_tw (x - 3/4) - K beta with K = tan(delta3) (flap up, pitch down),
// lift ~ a (U_T^2 theta - U_P U_T), drag ~ delta U_T^2.
//  Flapping (teetering, no spring: nu = 1): beta = beta1c cos psi + beta1s sin psi, quasi-steady (the flap
//  mode's time constant, 16 / (gamma Omega), is a few ms at 233 rad/s): the 1P harmonics of the flap moment
//  int x (U_T^2 theta - U_P U_T) dx vanish. With e_k = 1 - x0^k:
//    M_1c = -(mu^2 e2 + 2 e4) (K beta1c + beta1s) / 8 = 0                    =>  beta1s = -K beta1c
//    M_1s = (2 e4 - mu^2 e2) beta1c / 8 - K (3 mu^2 e2 + 2 e4) beta1s / 8 + C = 0,
//    C = mu (2 theta0 e3 / 3 + theta_tw x0^3 (1 - x0) / 2 - lambda e2 / 2)
//    =>  beta1c = -8 C / (2 e4 (1 + K^2) + mu^2 e2 (3 K^2 - 1))
//  (K = 0, x0 = 0: beta1c = -(8/3 mu theta0 - 2 mu lambda) / (1 - mu^2 / 2), the classical result.)
//  Thrust C_T = (sigma a / 2) t with
//    t = theta0 (e3 / 3 + mu^2 e1 / 2) + theta_tw (x0^3 (1 - x0) / 4 - mu^2 (1 - x0)(1 - 2 x0) / 8)
//        - lambda e2 / 2 - K mu e2 beta1s / 2
//  Torque C_Q = (sigma / 2) [ a q_i + delta (e4 + mu^2 e2) / 4 ] with the induced-and-flap part
//    q_i = lambda theta0 e3 / 3 + lambda theta_tw x0^3 (1 - x0) / 4 - lambda^2 e2 / 2
//          - (3 mu^2 e2 + 2 e4) beta1c^2 / 16 - (mu^2 e2 + 2 e4) beta1s^2 / 16
//          - lambda mu e2 beta1c / 2 - K mu^2 e2 beta1c beta1s / 8 - K lambda mu e2 beta1s / 4.
//  Induced inflow (the Pitt-Peters mean mode): (128 / (75 pi)) d lambda_0 / d psi = C_T - 2 V_T lambda_0,
//  V_T = sqrt(mu^2 + lambda^2) (floored), advanced by one exponential-Euler step per frame with the exact
//  slope of the right side (stable at any step; steady state = momentum theory with the blade element).
// Left out (documented): the in-plane H and Y forces (order mu C_T, a few per cent of the thrust), stall and
// compressibility (tip Mach 0.65 at 233 rad/s), non-uniform inflow, the main-rotor wake on the tail rotor.
#pragma once

#include "rotorsim/aircraft/rigid_body.hpp"

#include <Eigen/Core>

namespace rotorsim::aircraft {

struct TailRotorOptions {
  int n_blades = 2;
  double radius_m = 0.95;
  double chord_m = 0.18;
  double root_cutout_ratio = 0.0;     // x0 = r_0 / R, in [0, 0.5)
  double gear_ratio = 5.25;           // Omega_tail / Omega_main
  double linear_twist_rad = 0.0;      // theta_tw, zero at 0.75 R
  double delta3_rad = 0.0;            // pitch-flap coupling, K = tan(delta3), in [0, 75 deg]
  double lift_slope_per_rad = 5.7;
  double profile_drag_delta0 = 0.008;
  double profile_drag_delta2 = 0.0;
  Eigen::Vector3d hub_position_body_m = Eigen::Vector3d::Zero();  // from the CG
  Eigen::Vector3d thrust_axis_body = Eigen::Vector3d::UnitY();    // unit (normalised at set-up)
  // The rotation axis is +thrust_axis (true) or -thrust_axis (false): the torque reaction on the body is
  // -Q about the rotation axis.
  bool rotates_about_thrust_axis = true;
  double inflow_floor = 1e-4;  // V_T floor of the inflow equation (hover at zero thrust)
};

struct TailRotorModel {
  TailRotorOptions options;
  double solidity = 0.0, K = 0.0, e1 = 0, e2 = 0, e3 = 0, e4 = 0, x0 = 0;
};
// Throws InputError naming the option.
TailRotorModel make_tail_rotor_model(const TailRotorOptions& options);

struct TailRotorState {
  double lambda0 = 0.0;  // induced inflow ratio, along -thrust axis, over Omega_tail R
};

struct TailRotorInputs {
  double collective_rad = 0.0;
  double main_rotor_omega_rad_s = 44.4;
  double density_kg_m3 = 1.225;
  Eigen::Vector3d air_velocity_at_hub_body_m_s = Eigen::Vector3d::Zero();  // air relative to the hub, body axes
};

struct TailRotorOutputs {
  double thrust_N = 0.0, torque_N_m = 0.0, power_W = 0.0;
  double thrust_coefficient = 0.0, torque_coefficient = 0.0;
  double mu = 0.0, lambda_c = 0.0, lambda = 0.0;
  double beta1c_rad = 0.0, beta1s_rad = 0.0;  // relative to the in-plane wind direction
  BodyForces on_body;  // about the CG, body axes
};

// The loads at the state's inflow (no state change).
TailRotorOutputs tail_rotor_loads(const TailRotorModel& m, const TailRotorInputs& in, const TailRotorState& st);
// Loads at t_n, then the inflow advanced over dt_s. Allocates nothing.
TailRotorOutputs tail_rotor_step(const TailRotorModel& m, const TailRotorInputs& in, double dt_s, TailRotorState& st);

}  // namespace rotorsim::aircraft
