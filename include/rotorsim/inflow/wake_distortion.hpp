// Zhao–Prasad four-state wake distortion (paper eq. 19: skew X, spacing S, curvatures kappa_c, kappa_s),
// its quasi-steady targets (eqs 17–18) and the wake-curvature gain increment K_Re*C of eq. 16.
#pragma once

#include "rotorsim/math/interpolation.hpp"

#include <Eigen/Core>

#include <optional>

namespace rotorsim::inflow {

// Parameters. The paper's tau_X, tau_S, tau_R, K_Re and C/D are not public: the defaults (see
// config/bo105.yaml `inflow:`) follow the public J-GenHel implementation and are assumptions.
struct WakeDistortionParams {
  bool enabled = false;  // off = the paper's "(nwd)" runs: X quasi-steady, no curvature
  // K_Re: constant when set, else linear in free-stream speed (m/s) over the schedule, clamped.
  std::optional<double> curvature_gain_constant;
  std::optional<math::Table1D> curvature_gain_schedule;
  double tau_x_coefficient = 0.0;  // tau_X = coefficient / V   (units of 1/Omega)
  double tau_s_coefficient = 0.0;  // tau_S = coefficient / V_T
  double tau_r_coefficient = 0.0;  // tau_R = coefficient / V_T
  double curvature_denominator_min = 1e-3;  // floor of lambda_m + lambda_f in eqs 17–18

  double curvature_gain(double airspeed_m_s) const;
};

// The four states of eq. 19 (non-dimensional; S = 2 pi V_T is the vortex spacing per revolution).
struct WakeDistortionState {
  double skew_x = 0.0;
  double spacing_s = 0.0;
  double kappa_c = 0.0;  // longitudinal curvature: positive when the psi = 0 side of the TPP moves down
  double kappa_s = 0.0;  // lateral curvature: positive when the psi = 90 deg side of the TPP moves down
};

// First-order lag of eq. 19 over a step h (units of 1/Omega) with frozen target: exact exponential
// update, unconditionally stable for any h/tau.
inline double lag_toward(double x, double target, double h, double tau) {
  return x + (1.0 - std::exp(-h / tau)) * (target - x);
}

// Wake-curvature increment of the (0,1), (1,2)c, (1,2)s block of the gain matrix in wind axes,
// rows/columns in that order (eq. 16, K_Re*C in hover with the X^2 forward-flight terms of D).
// Generalised from the 3-state J-GenHel form (peters_he_inflow.md §8) through the 3-state map of §6:
// lambda_0 = sqrt(3) alpha_1^0, lambda_1c = sqrt(15/2) alpha_2^1, tau_1^0 = (sqrt3/2) C_T,
// tau_2^1 = sqrt(15/2) C_Mc, so an increment dL_PP(i,k) becomes 2 dL_PP(i,k)/(s_i t_k).
// With this, hover gives d(lambda_1c) = K_Re kappa_c lambda_m exactly in the steady state.
Eigen::Matrix3d curvature_increment(double k_re, double kappa_c, double kappa_s, double skew_x);

}  // namespace rotorsim::inflow
