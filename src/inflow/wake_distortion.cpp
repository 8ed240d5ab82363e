// Wake-curvature increment of paper eq. 16 and the K_Re schedule (structure of eqs 16–19).
#include "rotorsim/inflow/wake_distortion.hpp"

#include <cmath>

namespace rotorsim::inflow {

double WakeDistortionParams::curvature_gain(double airspeed_m_s) const {
  if (curvature_gain_constant) return *curvature_gain_constant;
  if (curvature_gain_schedule) return (*curvature_gain_schedule)(airspeed_m_s);
  return 0.0;
}

Eigen::Matrix3d curvature_increment(double k_re, double kappa_c, double kappa_s, double skew_x) {
  // J-GenHel 3-state increments (rows lambda_0, lambda_1c, lambda_1s; columns C_T, C_Mc, C_Ms):
  //   hover (C):        L(1c,T) = L(T,1c) += K kappa_c / 2,  L(1s,T) = L(T,1s) += K kappa_s / 2;
  //   forward (part of D): L(1s,T) += 0.75 K kappa_s X^2,  L(1c,T) -= 0.75 K kappa_c X^2.
  // The J-GenHel terms of D that couple moments to moments (its "dL3", with mu) are not used: their
  // sign conventions relative to our harmonics cannot be fixed from the public source.
  // Sign: a nose-up TPP rate (kappa_c > 0) packs the tip vortices under the rear (psi = 0) and spreads
  // them under the front, so more inflow at psi = 0: lambda_1c grows with kappa_c for K_Re > 0.
  const double x2 = skew_x * skew_x;
  const double pp_1c_t = k_re * kappa_c * (0.5 - 0.75 * x2);
  const double pp_1s_t = k_re * kappa_s * (0.5 + 0.75 * x2);
  const double pp_t_1c = k_re * kappa_c * 0.5;
  const double pp_t_1s = k_re * kappa_s * 0.5;
  // 3-state map: s = (sqrt3, sqrt7.5, sqrt7.5) on rows, t = (sqrt3/2, sqrt7.5, sqrt7.5) on columns.
  const double s0 = std::sqrt(3.0), s1 = std::sqrt(7.5);
  const double t0 = std::sqrt(3.0) / 2.0, t1 = std::sqrt(7.5);
  Eigen::Matrix3d d = Eigen::Matrix3d::Zero();
  d(1, 0) = 2.0 * pp_1c_t / (s1 * t0);
  d(2, 0) = 2.0 * pp_1s_t / (s1 * t0);
  d(0, 1) = 2.0 * pp_t_1c / (s0 * t1);
  d(0, 2) = 2.0 * pp_t_1s / (s0 * t1);
  return d;
}

}  // namespace rotorsim::inflow
