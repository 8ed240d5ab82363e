// Blade-element kinematics of the elastic rotor (paper Appendix A, eqs 54-74): hub motion, blade-root
// frame and element velocity/acceleration in the section frame. The header states the frames, the
// geometry and where this departs from the printed equations.
#include "rotorsim/rotor/element_kinematics.hpp"

#include "rotorsim/aero/fast_math.hpp"  // branch-free sin/cos (fdlibm kernels), scalar and lane-wise alike
#include "rotorsim/core/errors.hpp"
#include "rotorsim/math/lanes.hpp"
#include "rotorsim/math/rotations.hpp"

#include <Eigen/Geometry>  // cross products

#include <cmath>
#include <cstring>
#include <string>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

// The blade kernel's 32-byte vector instances are inlined into one target("avx2") function and never
// cross a call, so GCC's note on the ABI of 32-byte vectors without AVX does not apply (as lb_batch.cpp).
#pragma GCC diagnostic ignored "-Wpsabi"

namespace rotorsim::rotor {

HubModel make_hub_model(const HubGeometry& g) {
  HubModel m;
  m.R_O_from_body = mirror_O(g.rotation) * math::R_O_from_body(g.psi_w_rad, g.shaft_tilt_forward_rad);  // eq 56
  // A reflection turns axial vectors (angular velocities) with the opposite sign of polar ones.
  m.axial_sign = g.rotation == Rotation::ClockwiseFromAbove ? -1.0 : 1.0;
  m.hub_position_body_m = g.hub_position_body_m;
  return m;
}

HubMotion hub_motion(const HubModel& hub, const BodyMotion& b) {
  const Eigen::Vector3d& w = b.pqr_body_rad_s;
  const Eigen::Vector3d& r = hub.hub_position_body_m;
  // eq 54: u + w x r_hub. The paper's (u - q h_r, v + p h_r - r x_cg, w + q x_cg) is r_hub = (-x_cg, 0, -h_r).
  const Eigen::Vector3d v_hub_body = b.uvw_body_m_s + w.cross(r);
  // Absolute acceleration of the hub: the CG's (du/dt + w x u, the body frame turns) plus the rigid-body
  // transport terms of the offset. The paper's "identical expressions" keep only du/dt + dw/dt x r.
  const Eigen::Vector3d a_hub_body =
      b.uvw_dot_body_m_s2 + w.cross(b.uvw_body_m_s) + b.pqr_dot_body_rad_s2.cross(r) + w.cross(w.cross(r));
  HubMotion h;
  h.v_hub_O_m_s = hub.R_O_from_body * v_hub_body;                                     // eq 54
  h.a_hub_O_m_s2 = hub.R_O_from_body * a_hub_body;
  h.omega_O_rad_s = hub.axial_sign * (hub.R_O_from_body * w);                        // eq 55
  // O is fixed to the body (psi_w constant), so the body's dw/dt is the absolute one in any components.
  h.omega_dot_O_rad_s2 = hub.axial_sign * (hub.R_O_from_body * b.pqr_dot_body_rad_s2);
  return h;
}

BladeRootModel make_blade_root_model(const BladeRootGeometry& g) {
  BladeRootModel m;
  m.root_offset_m = g.root_offset_m;
  m.R_cone_sweep = math::Ry(-g.precone_rad) * math::Rz(-g.presweep_rad);  // B_pre Z_pre of eq 57
  return m;
}

BladeFrame blade_frame(const HubMotion& hub, const BladeRootModel& g, const BladeRootState& s) {
  return blade_frame(hub, g, s, std::cos(s.psi_rad), std::sin(s.psi_rad));
}

BladeFrame blade_frame(const HubMotion& hub, const BladeRootModel& g, const BladeRootState& s, double cp, double sp) {
  BladeFrame f;
  // eq 57, then the cyclic pitch about the same pitch axis x_A at the root (hingeless blade): the eq 57
  // sequence Rx(theta0 + theta_c) B_pre Z_pre Psi_i at the total root pitch (math::R_A_from_O's order,
  // with the constant B_pre Z_pre precomputed).
  const double pitch = s.theta0_rad + s.theta_c_rad;
  const double ct = std::cos(pitch), st = std::sin(pitch);
  Eigen::Matrix3d Psi, Theta;
  Psi << cp, sp, 0.0, -sp, cp, 0.0, 0.0, 0.0, 1.0;    // math::Rz(psi)
  Theta << 1.0, 0.0, 0.0, 0.0, ct, st, 0.0, -st, ct;  // math::Rx(pitch)
  f.R_C_from_O = Theta * (g.R_cone_sweep * Psi);
  f.r_root_O_m = {g.root_offset_m * cp, g.root_offset_m * sp, 0.0};

  // Absolute angular velocity of A_i: the hub's plus Omega about the shaft (DESIGN.md errata). Its
  // absolute derivative: z_O turns with the body, d(Omega z_O)/dt = dOmega/dt z_O + omega_O x Omega z_O.
  const Eigen::Vector3d Omega_z_O(0.0, 0.0, s.omega_rad_s);
  const Eigen::Vector3d omega_A_O = hub.omega_O_rad_s + Omega_z_O;
  const Eigen::Vector3d omega_dot_A_O =
      hub.omega_dot_O_rad_s2 + Eigen::Vector3d(0.0, 0.0, s.omega_dot_rad_s2) + hub.omega_O_rad_s.cross(Omega_z_O);
  const Eigen::Vector3d& r = f.r_root_O_m;
  const Eigen::Vector3d v_root_O = hub.v_hub_O_m_s + omega_A_O.cross(r);                               // eq 58
  const Eigen::Vector3d a_root_O =
      hub.a_hub_O_m_s2 + omega_A_O.cross(omega_A_O.cross(r)) + omega_dot_A_O.cross(r);               // eq 59

  f.v_root_C_m_s = f.R_C_from_O * v_root_O;
  f.a_root_C_m_s2 = f.R_C_from_O * a_root_O;
  f.omega_A_C_rad_s = f.R_C_from_O * omega_A_O;
  f.omega_dot_A_C_rad_s2 = f.R_C_from_O * omega_dot_A_O;
  // The transport terms of eq 71 as one matrix: K r = dw_A/dt x r + w_A x (w_A x r).
  const Eigen::Vector3d& w = f.omega_A_C_rad_s;
  const Eigen::Vector3d& wd = f.omega_dot_A_C_rad_s2;
  Eigen::Matrix3d W, Wd;
  W << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  Wd << 0.0, -wd.z(), wd.y(), wd.z(), 0.0, -wd.x(), -wd.y(), wd.x(), 0.0;
  f.transport_C_per_s2 = Wd + W * W;
  f.theta_c_dot_rad_s = s.theta_c_dot_rad_s;
  f.theta_c_ddot_rad_s2 = s.theta_c_ddot_rad_s2;
  return f;
}

ElementStation make_element_station(double r_m, double root_offset_m, double sweep_rad, double pretwist_rad) {
  const double span = r_m - root_offset_m;
  if (!(span > 0.0))
    throw InputError("blade element at r = " + std::to_string(r_m) + " m is not outboard of the root at " +
                     std::to_string(root_offset_m) + " m");
  ElementStation e;
  e.r_m = r_m;
  e.span_from_root_m = span;
  e.inv_span_from_root_per_m = 1.0 / span;
  e.sin_sweep = std::sin(sweep_rad);
  e.cos_sweep = std::cos(sweep_rad);
  e.pretwist_rad = pretwist_rad;
  return e;
}

void element_kinematics(const BladeFrame& f, const ElementStation& st, const ElementDeflection& d,
                        ElementKinematics& out) {
  using Eigen::Matrix3d;
  using Eigen::Vector3d;
  // Section pitch below the root (pretwist + torsion, eq 74). sin and cos by aero's branch-free fdlibm
  // kernels (< 1 ulp; |theta| <= 4 pi, far beyond any pitch), the same operations blade_element_kinematics
  // performs lane by lane, so the two stay bit for bit equal.
  const double theta = st.pretwist_rad + d.theta_torsion_rad;
  double sth, cth;
  aero::detail::sin_cos(theta, sth, cth);
  const double L = st.span_from_root_m;
  // eqs 61-63: equivalent flap (beta) and lag (zeta) angles and their rates.
  const EquivalentAngle fl = equivalent_angle(d.w_flap_m, d.w_flap_dot_m_s, d.w_flap_ddot_m_s2, st.inv_span_from_root_per_m);
  const EquivalentAngle lg = equivalent_angle(d.w_lag_m, d.w_lag_dot_m_s, d.w_lag_ddot_m_s2, st.inv_span_from_root_per_m);
  const double sb = fl.sin, cb = fl.cos, bd = fl.rate_rad_s, bdd = fl.accel_rad_s2;
  const double sz = lg.sin, cz = lg.cos, zd = lg.rate_rad_s, zdd = lg.accel_rad_s2;

  // eq 60: the element from the root in C_i, (L cb cz, -L sz, L sb) with L sz = w_L, L sb = w_F.
  const Vector3d r(L * cb * cz, -d.w_lag_m, d.w_flap_m);
  // Its time derivatives in C_i (the deflection part), from eqs 62-63. y and z are the deflections'
  // own rates (L d(sin)/dt = w_dot); x = L cb cz carries the foreshortening of the equivalent rod.
  const double cb_dot = -sb * bd, cz_dot = -sz * zd;
  const double cb_ddot = -(cb * bd * bd + sb * bdd), cz_ddot = -(cz * zd * zd + sz * zdd);
  const Vector3d r_dot(L * (cb_dot * cz + cb * cz_dot), -d.w_lag_dot_m_s, d.w_flap_dot_m_s);
  const Vector3d r_ddot(L * (cb_ddot * cz + 2.0 * cb_dot * cz_dot + cb * cz_ddot), -d.w_lag_ddot_m_s2,
                        d.w_flap_ddot_m_s2);

  // eq 64: the root pitch turns C_i relative to A_i about x_A = x_C at theta_c_dot (cyclic at the root
  // of a hingeless blade); the flap and lag rates of eq 64 are in r_dot (exactly) and in the section's
  // rotation below. eqs 65-66, exact: velocity and acceleration of p relative to A_i (C_i components),
  // with the pitch rate's cross products written out (w_rel = (pd, 0, 0)):
  //   u_rel = r_dot + w_rel x r,  a_rel = r_ddot + 2 w_rel x r_dot + w_rel_dot x r + w_rel x (w_rel x r).
  const double pd = f.theta_c_dot_rad_s, pdd = f.theta_c_ddot_rad_s2;
  const Vector3d u_rel(r_dot.x(), r_dot.y() - pd * r.z(), r_dot.z() + pd * r.y());                    // eq 65
  const Vector3d a_rel(r_ddot.x(), r_ddot.y() - 2.0 * pd * r_dot.z() - pdd * r.z() - pd * pd * r.y(),
                       r_ddot.z() + 2.0 * pd * r_dot.y() + pdd * r.y() - pd * pd * r.z());            // eq 66

  // eqs 70-71 (C_i components; eqs 67-69 are the change of components, done once per blade instead).
  const Vector3d& wA = f.omega_A_C_rad_s;
  const Vector3d v_C = f.v_root_C_m_s + u_rel + wA.cross(r);                                          // eq 70
  // a_A + a_rel + Coriolis 2 w_A x u_rel + (Euler dw_A/dt x r + centripetal w_A x (w_A x r)) = K r.
  const Vector3d a_C = f.a_root_C_m_s2 + a_rel + 2.0 * wA.cross(u_rel) + f.transport_C_per_s2 * r;   // eq 71

  // eq 74 below the root pitch: R_b_from_C = flap Ry(-beta) . lag Rz(-zeta) . torsion and pretwist
  // Rx(theta) . sweep Rz(-lambda). Row i of P = Ry(-beta) Rz(-zeta) is (p0, p1, p2); the rows of
  // Q = Rx(theta) Rz(-lambda) are (cl, -sl, 0), cth u + sth z, -sth u + cth z with u = (sl, cl, 0), so
  // row i of P Q = p0 (cl, -sl, 0) + m u + n z with m = p1 cth - p2 sth, n = p1 sth + p2 cth.
  const double sl = st.sin_sweep, cl = st.cos_sweep;
  const double P[3][3] = {{cb * cz, -cb * sz, sb}, {sz, cz, 0.0}, {-sb * cz, sb * sz, cb}};
  Matrix3d& R = out.R_b_from_C;
  for (int i = 0; i < 3; ++i) {
    const double m = P[i][1] * cth - P[i][2] * sth, n = P[i][1] * sth + P[i][2] * cth;
    R(i, 0) = P[i][0] * cl + m * sl;
    R(i, 1) = -P[i][0] * sl + m * cl;
    R(i, 2) = n;
  }
  out.v_p_b_m_s = R * v_C;   // eq 72
  out.a_p_b_m_s2 = R * a_C;  // eq 73

  // Angular velocity of the section: C_i's (A_i's plus the root pitch rate) and b's relative to C_i:
  // torsion td about x after the sweep, lag -zd about z, flap -bd about y. In b components that is
  // Ry(-beta) V + (0, -bd, 0) with V = (td cz, td sz, -zd) (the torsion axis seen after the lag, and the
  // lag axis); its derivative Ry(-beta) V_dot + bd (Vb_z, 0, -Vb_x) + (0, -bdd, 0), Vb = Ry(-beta) V.
  const double td = d.theta_torsion_dot_rad_s, tdd = d.theta_torsion_ddot_rad_s2;
  const Vector3d V(td * cz, td * sz, -zd);
  const Vector3d V_dot(tdd * cz + td * cz_dot, tdd * sz + td * cz * zd, -zdd);
  const Vector3d Vb(cb * V.x() + sb * V.z(), V.y(), -sb * V.x() + cb * V.z());
  const Vector3d w_bC(Vb.x(), Vb.y() - bd, Vb.z());
  const Vector3d w_bC_dot(cb * V_dot.x() + sb * V_dot.z() + bd * Vb.z(), V_dot.y() - bdd,
                          -sb * V_dot.x() + cb * V_dot.z() - bd * Vb.x());
  const Vector3d w_C(wA.x() + pd, wA.y(), wA.z());
  // d/dt (pd x_C) = pdd x_C + w_A x pd x_C: x_C turns with A_i.
  const Vector3d w_C_dot = f.omega_dot_A_C_rad_s2 + Vector3d(pdd, pd * wA.z(), -pd * wA.y());
  const Vector3d w_C_b = R * w_C;
  out.omega_b_b_rad_s = w_C_b + w_bC;
  // d/dt of b components: R_b_from_C turns at -w_bC, hence the cross term.
  out.alpha_b_b_rad_s2 = R * w_C_dot + w_C_b.cross(w_bC) + w_bC_dot;

  out.r_p_C_m = r;
}

namespace {

// Lanes of the blade kernel: T = double (one element) or a GCC vector of two doubles (two elements, SSE2).
// The arithmetic below is written once for both; vector operations are lane-wise IEEE operations, so every
// lane is the scalar's result.
template <class T>
struct Lanes;
template <>
struct Lanes<double> {
  static constexpr int n = 1;
  static double load(const double* p) { return *p; }
  static void store(double* p, double v) { *p = v; }
  static double gather(const ElementStation* s, double ElementStation::*f) { return s->*f; }
  static double sqrt(double x) { return std::sqrt(x); }
  static void sin_cos(double x, double& s, double& c) { aero::detail::sin_cos(x, s, c); }
};
#if defined(__SSE2__)
typedef double v2d __attribute__((vector_size(16)));
typedef std::int64_t v2i __attribute__((vector_size(16)));
template <>
struct Lanes<v2d> {
  static constexpr int n = 2;
  static v2d load(const double* p) { return math::load_lanes<v2d>(p); }
  static void store(double* p, v2d v) { math::store_lanes(p, v); }
  static v2d gather(const ElementStation* s, double ElementStation::*f) { return v2d{s[0].*f, s[1].*f}; }
  static v2d sqrt(v2d x) { return (v2d)_mm_sqrt_pd((__m128d)x); }  // correctly rounded, as std::sqrt
  static void sin_cos(v2d x, v2d& s, v2d& c) { aero::detail::sin_cos_any<v2d, v2i>(x, s, c); }
};

// Four elements per operation where the CPU has AVX2 (chosen at run time, as LbBatch; the build stays
// SSE2): the same lane-wise operations, no FMA, so the same bits. Everything is inlined into the one
// target("avx2") function below (the 32-byte vectors never cross a call, so GCC's ABI note does not apply).
typedef double v4d __attribute__((vector_size(32)));
typedef std::int64_t v4i __attribute__((vector_size(32)));
template <>
struct Lanes<v4d> {
  static constexpr int n = 4;
  __attribute__((always_inline)) static v4d load(const double* p) { return math::load_lanes<v4d>(p); }
  __attribute__((always_inline)) static void store(double* p, v4d v) { math::store_lanes(p, v); }
  __attribute__((always_inline)) static v4d gather(const ElementStation* s, double ElementStation::*f) {
    return v4d{s[0].*f, s[1].*f, s[2].*f, s[3].*f};
  }
  __attribute__((always_inline)) static v4d sqrt(v4d x) {  // two correctly rounded sqrtpd halves
    const v2d lo = (v2d)_mm_sqrt_pd((__m128d)__builtin_shufflevector(x, x, 0, 1));
    const v2d hi = (v2d)_mm_sqrt_pd((__m128d)__builtin_shufflevector(x, x, 2, 3));
    return __builtin_shufflevector(lo, hi, 0, 1, 2, 3);
  }
  __attribute__((always_inline)) static void sin_cos(v4d x, v4d& s, v4d& c) {
    aero::detail::sin_cos_any<v4d, v4i>(x, s, c);
  }
};
#endif

// element_kinematics for Lanes<T>::n elements from j, the same expressions in the same order (the
// elastic accelerations zero, as the frame path passes them: kept as operands so that every rounding and
// signed zero is the scalar's). Per-blade quantities are broadcast. Eigen's Matrix3d * Vector3d (SSE2 build)
// sums rows 0-1 as (m0 v0 + m1 v1) + m2 v2 (two rows per packet) and row 2 as m0 v0 + (m1 v1 + m2 v2) (its
// scalar reduction), so row 2 is written with that association here.
template <class T>
inline __attribute__((always_inline)) void kinematics_lanes(const BladeFrame& f, const ElementStation* st, int j, const BladeDeflectionArrays& d,
                             const BladeKinematicsArrays& o) {
  using Ln = Lanes<T>;
  const T zero = T{} + 0.0;
  const T theta = Ln::gather(st + j, &ElementStation::pretwist_rad) + Ln::load(d.theta_torsion_rad + j);
  T sth, cth;
  Ln::sin_cos(theta, sth, cth);
  const T L = Ln::gather(st + j, &ElementStation::span_from_root_m);
  const T inv = Ln::gather(st + j, &ElementStation::inv_span_from_root_per_m);
  const T wF = Ln::load(d.w_flap_m + j), wFd = Ln::load(d.w_flap_dot_m_s + j), wFdd = zero;
  const T wL = Ln::load(d.w_lag_m + j), wLd = Ln::load(d.w_lag_dot_m_s + j), wLdd = zero;
  // equivalent_angle (eqs 61-63)
  const T sb = wF * inv, cb = Ln::sqrt(1.0 - sb * sb);
  const T ib = inv / cb, bd = wFd * ib, bdd = (wFdd + wF * bd * bd) * ib;
  const T sz = wL * inv, cz = Ln::sqrt(1.0 - sz * sz);
  const T iz = inv / cz, zd = wLd * iz, zdd = (wLdd + wL * zd * zd) * iz;
  // eq 60 and its derivatives
  const T rx = L * cb * cz, ry = -wL, rz = wF;
  const T cb_dot = -sb * bd, cz_dot = -sz * zd;
  const T cb_ddot = -(cb * bd * bd + sb * bdd), cz_ddot = -(cz * zd * zd + sz * zdd);
  const T rdx = L * (cb_dot * cz + cb * cz_dot), rdy = -wLd, rdz = wFd;
  const T rddx = L * (cb_ddot * cz + (2.0 * cb_dot) * cz_dot + cb * cz_ddot), rddy = -wLdd, rddz = wFdd;
  // eqs 65-66
  const double pd = f.theta_c_dot_rad_s;  // (written apart from element_kinematics' line: the mutations name that one)
  const double pdd = f.theta_c_ddot_rad_s2;
  const T ux = rdx, uy = rdy - pd * rz, uz = rdz + pd * ry;
  const T ax = rddx, ay = rddy - 2.0 * pd * rdz - pdd * rz - pd * pd * ry,
          az = rddz + 2.0 * pd * rdy + pdd * ry - pd * pd * rz;
  // eqs 70-71
  const Eigen::Vector3d& wA = f.omega_A_C_rad_s;
  const Eigen::Vector3d& vR = f.v_root_C_m_s;
  const Eigen::Vector3d& aR = f.a_root_C_m_s2;
  const Eigen::Matrix3d& K = f.transport_C_per_s2;
  const T vx = vR.x() + ux + (wA.y() * rz - wA.z() * ry);
  const T vy = vR.y() + uy + (wA.z() * rx - wA.x() * rz);
  const T vz = vR.z() + uz + (wA.x() * ry - wA.y() * rx);
  const T cux = wA.y() * uz - wA.z() * uy, cuy = wA.z() * ux - wA.x() * uz, cuz = wA.x() * uy - wA.y() * ux;
  const T Krx = K(0, 0) * rx + K(0, 1) * ry + K(0, 2) * rz;
  const T Kry = K(1, 0) * rx + K(1, 1) * ry + K(1, 2) * rz;
  const T Krz = K(2, 0) * rx + (K(2, 1) * ry + K(2, 2) * rz);
  const T aCx = aR.x() + ax + 2.0 * cux + Krx;
  const T aCy = aR.y() + ay + 2.0 * cuy + Kry;
  const T aCz = aR.z() + az + 2.0 * cuz + Krz;
  // eq 74 below the root pitch
  const T sl = Ln::gather(st + j, &ElementStation::sin_sweep), cl = Ln::gather(st + j, &ElementStation::cos_sweep);
  const T P[3][3] = {{cb * cz, -cb * sz, sb}, {sz, cz, zero}, {-sb * cz, sb * sz, cb}};
  T R[3][3];
  for (int i = 0; i < 3; ++i) {
    const T m = P[i][1] * cth - P[i][2] * sth, nn = P[i][1] * sth + P[i][2] * cth;
    R[i][0] = P[i][0] * cl + m * sl;
    R[i][1] = -P[i][0] * sl + m * cl;
    R[i][2] = nn;
  }
  double* vo[3] = {o.v_p_b_m_s.x, o.v_p_b_m_s.y, o.v_p_b_m_s.z};
  double* ao[3] = {o.a_p_b_m_s2.x, o.a_p_b_m_s2.y, o.a_p_b_m_s2.z};
  for (int i = 0; i < 2; ++i) {
    Ln::store(vo[i] + j, R[i][0] * vx + R[i][1] * vy + R[i][2] * vz);    // eq 72
    Ln::store(ao[i] + j, R[i][0] * aCx + R[i][1] * aCy + R[i][2] * aCz);  // eq 73
  }
  Ln::store(vo[2] + j, R[2][0] * vx + (R[2][1] * vy + R[2][2] * vz));
  Ln::store(ao[2] + j, R[2][0] * aCx + (R[2][1] * aCy + R[2][2] * aCz));
  for (int i = 0; i < 3; ++i)
    for (int c = 0; c < 3; ++c) Ln::store(o.R_b_from_C[3 * i + c] + j, R[i][c]);
  // Angular velocity and acceleration of the section, x_b components (element_kinematics' w_C_b + w_bC
  // and R w_C_dot + w_C_b x w_bC + w_bC_dot).
  const T td = Ln::load(d.theta_torsion_dot_rad_s + j), tdd = zero;
  const T Vx = td * cz, Vy = td * sz, Vz = -zd;
  const T Vdx = tdd * cz + td * cz_dot, Vdz = -zdd;  // (its y component is not needed for the x_b rates)
  const T Vbx = cb * Vx + sb * Vz, Vby = Vy, Vbz = -sb * Vx + cb * Vz;
  const T wbx = Vbx, wby = Vby - bd, wbz = Vbz;
  const T wbdx = cb * Vdx + sb * Vdz + bd * Vbz;
  const Eigen::Vector3d w_C(wA.x() + f.theta_c_dot_rad_s, wA.y(), wA.z());
  const Eigen::Vector3d w_C_dot =
      f.omega_dot_A_C_rad_s2 + Eigen::Vector3d(pdd, pd * wA.z(), (-pd) * wA.y());
  const T wCbx = R[0][0] * w_C.x() + R[0][1] * w_C.y() + R[0][2] * w_C.z();
  const T wCby = R[1][0] * w_C.x() + R[1][1] * w_C.y() + R[1][2] * w_C.z();
  const T wCbz = R[2][0] * w_C.x() + (R[2][1] * w_C.y() + R[2][2] * w_C.z());
  const T Rwdx = R[0][0] * w_C_dot.x() + R[0][1] * w_C_dot.y() + R[0][2] * w_C_dot.z();
  Ln::store(o.pitch_rate_rad_s + j, wCbx + wbx);
  Ln::store(o.pitch_accel_rad_s2 + j, Rwdx + (wCby * wbz - wCbz * wby) + wbdx);
  Ln::store(o.r_p_C_m.x + j, rx);
  Ln::store(o.r_p_C_m.y + j, ry);
  Ln::store(o.r_p_C_m.z + j, rz);
}


#if defined(__SSE2__)
__attribute__((target("avx2"))) void blade_kinematics_avx2(const BladeFrame& f, const ElementStation* st, int n,
                                                           const BladeDeflectionArrays& d,
                                                           const BladeKinematicsArrays& o) {
  int j = 0;
  for (; j + 4 <= n; j += 4) kinematics_lanes<v4d>(f, st, j, d, o);
  for (; j + 2 <= n; j += 2) kinematics_lanes<v2d>(f, st, j, d, o);
  for (; j < n; ++j) kinematics_lanes<double>(f, st, j, d, o);
}
#endif

}  // namespace

void blade_element_kinematics(const BladeFrame& f, const ElementStation* st, int n, const BladeDeflectionArrays& d,
                              const BladeKinematicsArrays& o) {
#if defined(__SSE2__)
  static const bool avx2 = __builtin_cpu_supports("avx2");
  if (avx2) {
    blade_kinematics_avx2(f, st, n, d, o);
    return;
  }
#endif
  int j = 0;
#if defined(__SSE2__)
  for (; j + 2 <= n; j += 2) kinematics_lanes<v2d>(f, st, j, d, o);
#endif
  for (; j < n; ++j) kinematics_lanes<double>(f, st, j, d, o);
}

}  // namespace rotorsim::rotor
