// Kinematics of the elastic rotor (paper Appendix A, eqs 54-74): from the body's motion to the absolute
// velocity and acceleration of every blade element, expressed in its section frame b, with every
// nonlinear inertial term of large deflections and of the body's angular motion. Three stages, called
// in this order each frame: hub_motion (once, eqs 54-56), blade_frame (per blade, eqs 57-59 and the
// root pitch of eq 64), element_kinematics (per element, eqs 60-74). Nothing allocates.
//
// Frames (rotor_frames.hpp, math/rotations.hpp): body B (CG, x fwd, y stbd, z down); non-rotating O at
// the hub (x_O aft, z_O up the shaft, eq 56); blade-root frame A_i (eq 57: azimuth, presweep, precone,
// collective); C_i = A_i turned by the cyclic pitch about x_A (see "Cyclic pitch" below); section
// frame b (eq 74). For a clockwise rotor every O, A, C, b quantity is that of the computational
// (mirrored) frame of rotor_frames.hpp: y_O -> -y_O, so the formulas below are the anticlockwise ones.
// Polar vectors in b (velocity, acceleration) then are the true components along b = (out, towards
// the leading edge, up), which for a clockwise rotor is a left-handed triad; angular velocities and
// accelerations in b are vee(R_b^T dR_b/dt) of that triad, i.e. they keep the anticlockwise meaning
// (x_b component > 0 = section pitching nose up) for both directions. Going back to body axes:
// v_body = R_O_from_body^T R_b_from_O(blade, k)^T v_b; an axial vector takes the extra factor
// HubModel::axial_sign.
//
// Geometry (the paper's): the element lies on the elastic axis at eq 60's point, the end of a rod from
// the root turned by the equivalent flap and lag angles of eq 61 (arcsin of the deflection over the
// distance from the root), in C_i; the section frame b follows eq 74 with those same angles (not the
// local slopes) plus pretwist, elastic torsion and sweep. Velocities and accelerations are the exact
// time derivatives of that geometry, so no small-angle term is dropped.
//
// Where this departs from the printed equations (all exact kinematics of one stated geometry, checked
// against a numerically differentiated inertial position in tests/rotor):
//  - eqs 54-55 for accelerations: the paper applies "identical expressions" to du/dt, which drops
//    w x u and w x (w x r_hub); here the hub's absolute acceleration is (du/dt + w x u) + dw/dt x r_hub
//    + w x (w x r_hub).
//  - the angular acceleration of A_i (text before eq 58, garbled) includes the gyroscopic term
//    w_O x (Omega z_O) of the turning shaft, as well as dOmega/dt.
//  - eqs 64-66: w_rel x r is not the time derivative of the eq 60 position (eq 60 is not a rigid
//    rotation: |r| = (r - eR) sqrt(c_b^2 c_z^2 + s_b^2 + s_z^2)); the relative velocity and acceleration
//    are the exact derivatives of eq 60 (using eqs 62-63) plus the root-pitch rotation of eq 64 exactly.
//  - eq 67 transforms r (DESIGN.md errata); eqs 67-71 are evaluated in C_i components, the hub terms
//    brought to C_i once per blade, which gives the same vectors as the paper's O components.
//  - eq 74: the cyclic pitch is applied at the root (first, about x_A, with the collective), not last.
#pragma once

#include "rotorsim/rotor/element_arrays.hpp"
#include "rotorsim/rotor/rotor_frames.hpp"

#include <Eigen/Core>

#include <cassert>
#include <cmath>

namespace rotorsim::rotor {

// ---- Hub (eqs 54-56) ----------------------------------------------------------------------------------

// Set-up constants of the hub. psi_w (rotor sideslip of eq 56) is a constant: 0 is the natural choice
// for a rotor model (O fixed to the hub, x_O aft). Why: a psi_w that follows the edgewise hub velocity,
// as in the paper, turns O relative to the body at d(psi_w)/dt, a rate eqs 54-59 leave out (exact only
// at constant psi_w); it is undefined in hover (0/0) and would swing the azimuth origin of every blade
// state (modal, Leishman-Beddoes, multi-blade coordinates) when the wind direction changes. Only the
// wake model needs the wind azimuth (Peters-He is written in wind axes): the inflow takes psi_w as its
// own input and reads a blade at psi - psi_w. The multi-blade coordinates then refer to the hub.
struct HubGeometry {
  Eigen::Vector3d hub_position_body_m{0.0, 0.0, 0.0};  // hub centre from the CG, body axes (config)
  double shaft_tilt_forward_rad = 0.0;                  // gamma_s of eq 56, shaft top forward positive
  double psi_w_rad = 0.0;                               // rotor sideslip of eq 56 (constant)
  Rotation rotation = Rotation::CounterClockwiseFromAbove;
};

struct HubModel {
  Eigen::Matrix3d R_O_from_body;  // Gamma of eq 56, times mirror_O for a clockwise rotor
  double axial_sign;              // det(R_O_from_body): +1 anticlockwise, -1 clockwise (axial vectors)
  Eigen::Vector3d hub_position_body_m;
};
HubModel make_hub_model(const HubGeometry& g);

// Body states and their derivatives. uvw_dot is d/dt of the body components (u, v, w), as the
// rigid-body equations (eqs 39-41) give them; the CG's absolute acceleration is uvw_dot + pqr x uvw.
struct BodyMotion {
  Eigen::Vector3d uvw_body_m_s{0.0, 0.0, 0.0};
  Eigen::Vector3d uvw_dot_body_m_s2{0.0, 0.0, 0.0};
  Eigen::Vector3d pqr_body_rad_s{0.0, 0.0, 0.0};
  Eigen::Vector3d pqr_dot_body_rad_s2{0.0, 0.0, 0.0};
};

// Absolute motion of the hub centre and of the (body-fixed) O frame, in O components.
struct HubMotion {
  Eigen::Vector3d v_hub_O_m_s;            // u_O, eq 54
  Eigen::Vector3d a_hub_O_m_s2;           // du_O/dt (absolute acceleration)
  Eigen::Vector3d omega_O_rad_s;          // omega_O, eq 55
  Eigen::Vector3d omega_dot_O_rad_s2;     // its absolute time derivative
};
HubMotion hub_motion(const HubModel& hub, const BodyMotion& body);

// ---- Blade root (eqs 57-59, 64) ------------------------------------------------------------------------

struct BladeRootGeometry {
  double root_offset_m = 0.0;  // eR: root/hinge radius from the shaft (r_A/O = eR [cos psi, sin psi, 0])
  double precone_rad = 0.0;    // up positive
  double presweep_rad = 0.0;   // back (against the rotation) positive
};

// The constant part of A_i (eq 57): B_pre Z_pre, built once.
struct BladeRootModel {
  double root_offset_m;
  Eigen::Matrix3d R_cone_sweep;  // Ry(-precone) Rz(-presweep)
};
BladeRootModel make_blade_root_model(const BladeRootGeometry& g);

// Cyclic pitch: theta_c is the root pitch on top of the collective, about x_A (the pitch axis) and
// positive nose up; its rates enter eq 64. A change of collective is a rotation about the same axis:
// the caller may add d(theta0)/dt to theta_c_dot (A_i holds theta0 as a constant, as the paper does).
struct BladeRootState {
  double psi_rad = 0.0;             // azimuth from x_O (aft), in the direction of rotation
  double omega_rad_s = 0.0;         // rotor speed, >= 0 (the direction is HubGeometry::rotation)
  double omega_dot_rad_s2 = 0.0;
  double theta0_rad = 0.0;          // collective, in A_i (eq 57)
  double theta_c_rad = 0.0;
  double theta_c_dot_rad_s = 0.0;
  double theta_c_ddot_rad_s2 = 0.0;
};

// Everything the elements of one blade share, in C_i components (C_i = A_i pitched by theta_c).
struct BladeFrame {
  Eigen::Matrix3d R_C_from_O;         // Rx(theta_c) A_i: the frame of eq 60's deflections (and eq 79)
  Eigen::Vector3d r_root_O_m;         // r_A/O
  Eigen::Vector3d v_root_C_m_s;       // u_A, eq 58
  Eigen::Vector3d a_root_C_m_s2;      // a_A, eq 59
  Eigen::Vector3d omega_A_C_rad_s;    // absolute angular velocity of A_i: omega_O + Omega z_O
  Eigen::Vector3d omega_dot_A_C_rad_s2;  // its absolute derivative (with w_O x Omega z_O)
  Eigen::Matrix3d transport_C_per_s2;   // K: K r = dw_A/dt x r + w_A x (w_A x r) (eq 71's last two terms)
  double theta_c_dot_rad_s;           // eq 64, first component (relative to A_i, about x_A = x_C)
  double theta_c_ddot_rad_s2;
};
BladeFrame blade_frame(const HubMotion& hub, const BladeRootModel& root, const BladeRootState& s);
// The same with cos and sin of s.psi_rad given (the caller has them: the frame path computes them once).
BladeFrame blade_frame(const HubMotion& hub, const BladeRootModel& root, const BladeRootState& s, double cos_psi,
                       double sin_psi);

// ---- Blade element (eqs 60-74) ---------------------------------------------------------------------------

// Set-up constants of one element station (build once with make_element_station).
struct ElementStation {
  double r_m;                   // radial station from the rotor centre along the undeformed blade
  double span_from_root_m;      // r - eR (> 0)
  double inv_span_from_root_per_m;
  double sin_sweep, cos_sweep;  // sweep lambda of eq 74, back positive
  double pretwist_rad;          // theta_m of eq 74, nose up positive
};
ElementStation make_element_station(double r_m, double root_offset_m, double sweep_rad, double pretwist_rad);

// Elastic motion of the element (from the modal coordinates, or the eq 75-76 stencils). Flap along
// z_C (up), lag along -y_C (back, against the rotation), torsion about the section x axis (nose up).
struct ElementDeflection {
  double w_flap_m = 0.0, w_flap_dot_m_s = 0.0, w_flap_ddot_m_s2 = 0.0;
  double w_lag_m = 0.0, w_lag_dot_m_s = 0.0, w_lag_ddot_m_s2 = 0.0;
  double theta_torsion_rad = 0.0, theta_torsion_dot_rad_s = 0.0, theta_torsion_ddot_rad_s2 = 0.0;
};

struct ElementKinematics {
  Eigen::Vector3d v_p_b_m_s;          // u_p^b, eq 72: absolute velocity of the element
  Eigen::Vector3d a_p_b_m_s2;         // a_p^b, eq 73: absolute acceleration
  Eigen::Vector3d omega_b_b_rad_s;    // absolute angular velocity of the section frame
  Eigen::Vector3d alpha_b_b_rad_s2;   // its absolute derivative
  Eigen::Matrix3d R_b_from_C;         // eq 74 below the root pitch: T_i^b = R_b_from_C R_C_from_O
  Eigen::Vector3d r_p_C_m;            // eq 60: position of the element from the blade root, in C_i
};
void element_kinematics(const BladeFrame& blade, const ElementStation& station, const ElementDeflection& d,
                        ElementKinematics& out);

// All elements of one blade at once, as structure of arrays: the frame path of rotor_step. The elastic
// accelerations are zero there (rotor_model.hpp, stage 2), and only the x_b components of the section's
// angular velocity and acceleration are used (pitch rate and pitch acceleration). Every output is the same
// operation on the same operands as element_kinematics with zero deflection accelerations, element by
// element, so the results are bit for bit those of element_kinematics (tests/rotor); written over arrays
// the loop does two elements per SSE2 instruction, or four where the CPU has AVX2 (chosen at run time; no
// FMA, so the same bits), sin and cos of the section pitch too (both functions use aero's branch-free
// kernels, lane-wise here).
struct BladeDeflectionArrays {  // n elements each
  const double* w_flap_m;
  const double* w_flap_dot_m_s;
  const double* w_lag_m;
  const double* w_lag_dot_m_s;
  const double* theta_torsion_rad;
  const double* theta_torsion_dot_rad_s;
};
struct BladeKinematicsArrays {  // caller's storage, n elements each
  ElementVectorsOut v_p_b_m_s, a_p_b_m_s2, r_p_C_m;
  double* pitch_rate_rad_s;    // omega_b_b_rad_s.x()
  double* pitch_accel_rad_s2;  // alpha_b_b_rad_s2.x()
  double* R_b_from_C[9];       // entry (row r, column c) of ElementKinematics::R_b_from_C at [3 r + c]
};
void blade_element_kinematics(const BladeFrame& blade, const ElementStation* stations, int n,
                              const BladeDeflectionArrays& d, const BladeKinematicsArrays& out);

// T_i^b of eq 74 (O to b) and the element's position from the hub centre in O (r_A/O + eq 67, which
// transforms r). Not formed per element on the frame path: loads go from b to C_i per element and
// from C_i to O once per blade.
inline Eigen::Matrix3d R_b_from_O(const BladeFrame& blade, const ElementKinematics& k) {
  return k.R_b_from_C * blade.R_C_from_O;
}
inline Eigen::Vector3d r_p_O_m(const BladeFrame& blade, const ElementKinematics& k) {
  return blade.r_root_O_m + blade.R_C_from_O.transpose() * k.r_p_C_m;
}

// Equivalent flap or lag angle of eq 61, beta = arcsin(w / (r - eR)), with its rates (eqs 62-63), given
// 1/(r - eR). The angle enters only through sin = w/(r-eR) and cos = sqrt(1 - sin^2), so no inverse sine
// is evaluated on the frame path.
struct EquivalentAngle {
  double sin, cos;
  double rate_rad_s;       // eq 62
  double accel_rad_s2;     // eq 63
  double angle_rad() const { return std::atan2(sin, cos); }
};
inline EquivalentAngle equivalent_angle(double w_m, double w_dot_m_s, double w_ddot_m_s2, double inv_span_per_m) {
  EquivalentAngle a;
  a.sin = w_m * inv_span_per_m;  // eq 61
  assert(std::abs(a.sin) < 1.0 && "deflection beyond the element's distance from the root");
  a.cos = std::sqrt(1.0 - a.sin * a.sin);
  const double inv_root = inv_span_per_m / a.cos;  // 1 / sqrt((r - eR)^2 - w^2)
  a.rate_rad_s = w_dot_m_s * inv_root;             // eq 62
  // eq 63: w_ddot / root + w w_dot^2 / root^3 = (w_ddot + w rate^2) / root.
  a.accel_rad_s2 = (w_ddot_m_s2 + w_m * a.rate_rad_s * a.rate_rad_s) * inv_root;
  return a;
}

}  // namespace rotorsim::rotor
