// Frame rotations, Euler 3-2-1 attitude and the rotor frame sequences of the paper (Appendix A).
//
// Convention (one for the whole engine): PASSIVE (frame) rotations. Rx(a) returns the matrix that
// takes the components of a vector in frame F to its components in frame F', where F' is F turned
// by +a about F's x axis (right-hand rule). So v_Fp = Rx(a) * v_F, and Rx(a)^T = Rx(-a) goes back.
// Names follow Drake: R_B_from_A maps components in A to components in B.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>  // determinant() in tests and callers

#include <cmath>

namespace rotorsim::math {

inline Eigen::Matrix3d Rx(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d R;
  R << 1, 0, 0,
       0, c, s,
       0, -s, c;
  return R;
}

inline Eigen::Matrix3d Ry(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d R;
  R << c, 0, -s,
       0, 1, 0,
       s, 0, c;
  return R;
}

inline Eigen::Matrix3d Rz(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d R;
  R << c, s, 0,
       -s, c, 0,
       0, 0, 1;
  return R;
}

// --- Euler 3-2-1 (yaw psi, pitch theta, roll phi) attitude of the body in the earth frame ------------
// Earth axes: x north, y east, z down. Body axes: x forward, y starboard, z down.
inline Eigen::Matrix3d R_body_from_earth(double phi_rad, double theta_rad, double psi_rad) {
  return Rx(phi_rad) * Ry(theta_rad) * Rz(psi_rad);
}
inline Eigen::Matrix3d R_earth_from_body(double phi_rad, double theta_rad, double psi_rad) {
  return R_body_from_earth(phi_rad, theta_rad, psi_rad).transpose();
}

// Euler-angle rates from body rates, paper eqs 45–47:
//   phi_dot   = p + q sin(phi) tan(theta) + r cos(phi) tan(theta)         (45)
//   theta_dot = q cos(phi) - r sin(phi)                                    (46)
//   psi_dot   = q sin(phi) sec(theta) + r cos(phi) sec(theta)              (47)
// Singular at theta = ±90 deg (callers keep |theta| < 90 deg).
inline Eigen::Vector3d euler_rates_321(double phi_rad, double theta_rad, const Eigen::Vector3d& pqr_rad_s) {
  const double sp = std::sin(phi_rad), cp = std::cos(phi_rad);
  const double tt = std::tan(theta_rad), sec = 1.0 / std::cos(theta_rad);
  const double p = pqr_rad_s.x(), q = pqr_rad_s.y(), r = pqr_rad_s.z();
  return {p + q * sp * tt + r * cp * tt,  // (45)
          q * cp - r * sp,                // (46)
          q * sp * sec + r * cp * sec};   // (47)
}

// --- Rotor frames (paper Appendix A, Figs 19–20), for a rotor turning anticlockwise seen from above --
// Hub axes: body axes turned by the forward shaft tilt gamma_s (shaft top forward = pitch by -gamma_s).
// Hub-wind axes: hub axes turned about z_hub by the rotor sideslip psi_w.
// Non-rotating O: x_O = -x_hw (aft), y_O = y_hw, z_O = -z_hw (up along the shaft).
//
// Paper eq 56: Gamma = diag(-1, 1, -1) * Rz(psi_w) * [[c,0,s],[0,1,0],[-s,0,c]](gamma_s);
// the last factor is Ry(-gamma_s) in the passive convention above.
inline Eigen::Matrix3d R_O_from_body(double psi_w_rad, double gamma_s_rad) {
  const Eigen::Matrix3d flip = Eigen::Vector3d(-1.0, 1.0, -1.0).asDiagonal();
  return flip * Rz(psi_w_rad) * Ry(-gamma_s_rad);  // (56)
}

// Paper eq 57: A_i = Theta_0 B_pre Z_pre Psi_i maps O components to the rotating blade-root frame A_i
// (x_A along the undeformed blade, outward; y_A towards the leading edge = direction of rotation;
// z_A up). Signs: azimuth psi_i from x_O (aft) towards y_O; precone raises the blade (B = Ry(-beta));
// presweep positive swept back, against the rotation (Z = Rz(-zeta)); collective nose-up about x_A.
inline Eigen::Matrix3d R_A_from_O(double theta0_rad, double precone_rad, double presweep_rad, double psi_rad) {
  return Rx(theta0_rad) * Ry(-precone_rad) * Rz(-presweep_rad) * Rz(psi_rad);  // (57)
}

// Paper eq 74: T_i^b = theta_c beta zeta theta_r theta_m lambda A_i, the non-permutable sequence from O
// to the blade-element frame b: sweep lambda (back positive), pretwist theta_m, elastic torsion theta_r
// (nose-up positive), lag zeta (back positive), flap beta (up positive), cyclic pitch theta_c (nose-up).
inline Eigen::Matrix3d R_b_from_O(double theta_c_rad, double beta_rad, double zeta_rad, double theta_r_rad,
                                  double theta_m_rad, double sweep_rad, const Eigen::Matrix3d& R_A_from_O_i) {
  return Rx(theta_c_rad) * Ry(-beta_rad) * Rz(-zeta_rad) * Rx(theta_r_rad) * Rx(theta_m_rad) *
         Rz(-sweep_rad) * R_A_from_O_i;  // (74)
}

}  // namespace rotorsim::math
