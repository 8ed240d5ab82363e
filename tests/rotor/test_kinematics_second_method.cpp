// Validation of the blade-element kinematics (paper eqs 54-74) by a second method: the element's
// position and its section frame are built in an inertial frame from a prescribed flight (closed-form
// attitude and CG histories), a hub offset, shaft tilt and sideslip, blade azimuth Omega t + 1/2
// dOmega/dt t^2, precone, presweep, collective and cyclic pitch, and flap, lag and torsion histories,
// composed with active rotations written here (Eigen::AngleAxis, not math/rotations.hpp). The position
// is differentiated numerically (8th-order central differences) and compared, in the section frame b,
// with the module's velocity and acceleration; the frame's numerical derivative with the module's
// angular velocity and acceleration. Every term of eqs 54-71 is active. Both rotation directions.
#include "rotorsim/rotor/element_kinematics.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <type_traits>

namespace rotorsim::rotor {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

const Vector3d ex = Vector3d::UnitX(), ey = Vector3d::UnitY(), ez = Vector3d::UnitZ();

// Active rotation by a about a fixed unit axis: its columns are the turned axes.
Matrix3d turn(double a, const Vector3d& axis) { return Eigen::AngleAxisd(a, axis).toRotationMatrix(); }

Vector3d vee_of_skew_part(const Matrix3d& S) {
  const Matrix3d A = 0.5 * (S - S.transpose());
  return {A(2, 1), A(0, 2), A(1, 0)};
}

// c0 + c1 t + sum a_k sin(nu_k t + phi_k), with its first two derivatives in closed form.
struct History {
  double c0 = 0.0, c1 = 0.0;
  std::array<double, 2> a{}, nu{}, phi{};
  double at(double t) const {
    double s = c0 + c1 * t;
    for (int k = 0; k < 2; ++k) s += a[k] * std::sin(nu[k] * t + phi[k]);
    return s;
  }
  double d1(double t) const {
    double s = c1;
    for (int k = 0; k < 2; ++k) s += a[k] * nu[k] * std::cos(nu[k] * t + phi[k]);
    return s;
  }
  double d2(double t) const {
    double s = 0.0;
    for (int k = 0; k < 2; ++k) s -= a[k] * nu[k] * nu[k] * std::sin(nu[k] * t + phi[k]);
    return s;
  }
  History scaled(double f) const {
    History h = *this;
    h.c0 *= f, h.c1 *= f;
    for (double& x : h.a) x *= f;
    return h;
  }
};

struct Station {
  double r_m, sweep_rad, pretwist_rad;
};

// The flight and the rotor, everything prescribed as a function of time.
struct Case {
  Rotation rotation = Rotation::CounterClockwiseFromAbove;
  double t0 = 0.3;
  // Body: 3-2-1 Euler angles (roll, pitch, yaw) and CG position in the inertial frame (x N, y E, z down).
  History roll{0.1, 0.0, {0.3, 0.1}, {2.0, 5.0}, {0.2, 1.0}};
  History pitch{-0.05, 0.0, {0.2, 0.05}, {1.5, 4.0}, {1.0, -0.3}};
  History yaw{0.4, 0.6, {0.3, 0.0}, {2.5, 0.0}, {0.0, 0.0}};
  History x_cg{0.0, 40.0, {3.0, 0.5}, {1.1, 3.0}, {0.0, 0.4}};
  History y_cg{1.0, 8.0, {2.0, 0.0}, {1.7, 0.0}, {0.5, 0.0}};
  History z_cg{-2.0, -5.0, {1.5, 0.3}, {2.3, 4.5}, {1.0, 0.0}};
  // Hub and rotor.
  Vector3d hub_body_m{-0.1, 0.08, -1.5};
  double gamma_s = 0.0524, psi_w = 0.2;
  double eR = 0.3, precone = 0.0436, presweep = 0.0175;
  double Omega0 = 44.4, Omega_dot = 2.0;  // rad/s, rad/s^2 at t0
  double psi0 = 0.37;                      // blade 0 azimuth at t0
  int n_blades = 4;
  double theta0 = 0.2, theta1c = 0.04, theta1s = -0.07;  // theta_c = theta1c cos psi + theta1s sin psi
  // Deflection histories per unit distance from the root (scaled by r - eR at each station).
  History wF_per_m{0.06, 0.0, {0.03, 0.015}, {44.4, 93.0}, {0.7, 0.1}};
  History wL_per_m{0.01, 0.0, {0.008, 0.004}, {44.4, 70.0}, {-0.4, 2.0}};
  History torsion{0.02, 0.0, {0.03, 0.01}, {88.8, 44.4}, {0.3, 1.2}};
  std::array<Station, 3> stations{{{1.2, 0.0, 0.035}, {3.0, 0.02, 0.0}, {4.8, 0.1, -0.05}}};

  double psi(int i, double t) const {
    const double dt = t - t0;
    return psi0 + 2.0 * M_PI * i / n_blades + Omega0 * dt + 0.5 * Omega_dot * dt * dt;
  }
  double theta_c(double psi_rad) const { return theta1c * std::cos(psi_rad) + theta1s * std::sin(psi_rad); }
  Matrix3d R_I_from_B(double t) const { return turn(yaw.at(t), ez) * turn(pitch.at(t), ey) * turn(roll.at(t), ex); }
  Vector3d cg(double t) const { return {x_cg.at(t), y_cg.at(t), z_cg.at(t)}; }
  // O axes in body: hub axes = body turned by -gamma_s about y (shaft top forward), hub-wind = hub turned
  // by psi_w about z_h, O = (-x_hw, y_hw, -z_hw). A clockwise rotor is built as the anticlockwise one
  // mirrored in the x_O-z_O plane (rotor_frames.hpp), so the blade below is built in the mirrored O.
  Matrix3d R_B_from_O() const {
    return turn(-gamma_s, ey) * turn(psi_w, ez) * Vector3d(-1.0, 1.0, -1.0).asDiagonal();
  }
  Matrix3d mirror() const {
    return rotation == Rotation::ClockwiseFromAbove ? Matrix3d(Vector3d(1.0, -1.0, 1.0).asDiagonal())
                                                    : Matrix3d::Identity();
  }
};

struct Pose {
  Vector3d p_I;        // element position, inertial
  Matrix3d R_I_b;      // section axes in inertial components
  Vector3d hub_I;      // hub centre
  Matrix3d R_I_Ocomp;  // computational O axes in inertial components
  Matrix3d R_Ocomp_b;  // section axes in computational O components
};

Pose pose(const Case& c, int blade, const Station& s, double t) {
  const double psi = c.psi(blade, t);
  // Root frame C = O turned by the azimuth, presweep (back), precone (up), collective + cyclic (nose up).
  const Matrix3d R_O_C = turn(psi, ez) * turn(-c.presweep, ez) * turn(-c.precone, ey) *
                         turn(c.theta0 + c.theta_c(psi), ex);
  const double L = s.r_m - c.eR;
  const double wF = c.wF_per_m.scaled(L).at(t), wL = c.wL_per_m.scaled(L).at(t);
  // Eq 60 written with square roots: x = L cos(beta) cos(zeta), y = -w_L, z = w_F.
  const Vector3d r_C(std::sqrt(L * L - wF * wF) * std::sqrt(L * L - wL * wL) / L, -wL, wF);
  const double beta = std::asin(wF / L), zeta = std::asin(wL / L);
  // Section: sweep (back), pretwist + torsion (nose up), lag (back), flap (up), about the turned axes.
  const Matrix3d R_C_b = turn(-s.sweep_rad, ez) * turn(s.pretwist_rad + c.torsion.at(t), ex) * turn(-zeta, ez) *
                         turn(-beta, ey);
  const Vector3d root_O = c.eR * Vector3d(std::cos(psi), std::sin(psi), 0.0);
  Pose p;
  const Matrix3d R_I_B = c.R_I_from_B(t);
  p.R_I_Ocomp = R_I_B * c.R_B_from_O() * c.mirror();
  p.hub_I = c.cg(t) + R_I_B * c.hub_body_m;
  p.p_I = p.hub_I + p.R_I_Ocomp * (root_O + R_O_C * r_C);
  p.R_Ocomp_b = R_O_C * R_C_b;
  p.R_I_b = p.R_I_Ocomp * p.R_Ocomp_b;
  return p;
}

// 8th-order central differences (9 points) of a vector or matrix valued function of time.
constexpr std::array<double, 5> kD1{0.0, 4.0 / 5.0, -1.0 / 5.0, 4.0 / 105.0, -1.0 / 280.0};
constexpr std::array<double, 5> kD2{-205.0 / 72.0, 8.0 / 5.0, -1.0 / 5.0, 8.0 / 315.0, -1.0 / 560.0};
template <class F>
std::invoke_result_t<F, double> d1(F f, double t, double h) {
  using T = std::invoke_result_t<F, double>;
  T s = (f(t + h) - f(t - h)) * kD1[1];
  for (int k = 2; k <= 4; ++k) s += (f(t + k * h) - f(t - k * h)) * kD1[k];
  return T(s / h);
}
template <class F>
std::invoke_result_t<F, double> d2(F f, double t, double h) {
  using T = std::invoke_result_t<F, double>;
  T s = f(t) * kD2[0];
  for (int k = 1; k <= 4; ++k) s += (f(t + k * h) + f(t - k * h)) * kD2[k];
  return T(s / (h * h));
}

// The module's inputs at t, from the same closed-form histories.
BodyMotion body_motion(const Case& c, double t) {
  // Angular velocity of the 3-2-1 sequence in inertial components: yaw rate about z, pitch rate about the
  // once-turned y, roll rate about the twice-turned x; its derivative by the product rule.
  const Matrix3d Rz = turn(c.yaw.at(t), ez), Rzy = Rz * turn(c.pitch.at(t), ey);
  const Vector3d y1 = Rz * ey, x2 = Rzy * ex;
  const Vector3d w_yaw = c.yaw.d1(t) * ez, w_zy = w_yaw + c.pitch.d1(t) * y1;
  const Vector3d w_I = w_zy + c.roll.d1(t) * x2;
  const Vector3d w_dot_I = c.yaw.d2(t) * ez + c.pitch.d2(t) * y1 + c.pitch.d1(t) * w_yaw.cross(y1) +
                           c.roll.d2(t) * x2 + c.roll.d1(t) * w_zy.cross(x2);
  const Matrix3d R_B_I = c.R_I_from_B(t).transpose();
  BodyMotion b;
  b.pqr_body_rad_s = R_B_I * w_I;
  b.pqr_dot_body_rad_s2 = R_B_I * w_dot_I;  // body components of dw/dt (w x w = 0: either frame's derivative)
  const Vector3d v_I(c.x_cg.d1(t), c.y_cg.d1(t), c.z_cg.d1(t));
  const Vector3d a_I(c.x_cg.d2(t), c.y_cg.d2(t), c.z_cg.d2(t));
  b.uvw_body_m_s = R_B_I * v_I;
  // d/dt (R_B_I v_I) = R_B_I a_I - w x (R_B_I v_I): the derivative of the body components.
  b.uvw_dot_body_m_s2 = R_B_I * a_I - b.pqr_body_rad_s.cross(b.uvw_body_m_s);
  return b;
}

struct Errors {
  double v = 0, a = 0, w = 0, alpha = 0, pos = 0, R = 0;
  double v_scale = 0, a_scale = 0, w_scale = 0, alpha_scale = 0;
  double v_2h = 0, a_2h = 0, w_2h = 0, alpha_2h = 0;  // |D(h) - D(2h)| / 255: the truncation error at h
};

// Steps: round-off of a first derivative ~ eps |p| sum|c| / h (|p| ~ 15 m: 1e-11 m/s at h = 5e-4 s),
// truncation ~ |p^(9)| h^8 / 630 (fastest content ~140 rad/s at ~0.1 m: 1e-11 m/s); second
// derivative: round-off ~ eps |p| 8.3 / h^2 (3e-8 m/s^2 at h = 1e-3 s), truncation |p^(10)| h^8 / 3150
// (~5e-8 m/s^2). The frame (entries of order 1) the same with |p| -> 1.
constexpr double kStepVelocity_s = 5e-4;
constexpr double kStepAcceleration_s = 1e-3;

Errors compare(const Case& c) {
  const HubModel hub = make_hub_model({c.hub_body_m, c.gamma_s, c.psi_w, c.rotation});
  const double t = c.t0;
  const HubMotion hm = hub_motion(hub, body_motion(c, t));
  Errors e;
  for (int i = 0; i < c.n_blades; ++i) {
    BladeRootState rs;
    rs.psi_rad = c.psi(i, t);
    rs.omega_rad_s = c.Omega0;
    rs.omega_dot_rad_s2 = c.Omega_dot;
    rs.theta0_rad = c.theta0;
    const double psi = rs.psi_rad, psid = c.Omega0, psidd = c.Omega_dot;
    const double dth_dpsi = -c.theta1c * std::sin(psi) + c.theta1s * std::cos(psi);
    rs.theta_c_rad = c.theta_c(psi);
    rs.theta_c_dot_rad_s = dth_dpsi * psid;
    rs.theta_c_ddot_rad_s2 = -c.theta_c(psi) * psid * psid + dth_dpsi * psidd;
    const BladeFrame bf = blade_frame(hm, make_blade_root_model({c.eR, c.precone, c.presweep}), rs);
    for (const Station& s : c.stations) {
      const double L = s.r_m - c.eR;
      const History wF = c.wF_per_m.scaled(L), wL = c.wL_per_m.scaled(L);
      ElementDeflection d;
      d.w_flap_m = wF.at(t), d.w_flap_dot_m_s = wF.d1(t), d.w_flap_ddot_m_s2 = wF.d2(t);
      d.w_lag_m = wL.at(t), d.w_lag_dot_m_s = wL.d1(t), d.w_lag_ddot_m_s2 = wL.d2(t);
      d.theta_torsion_rad = c.torsion.at(t), d.theta_torsion_dot_rad_s = c.torsion.d1(t);
      d.theta_torsion_ddot_rad_s2 = c.torsion.d2(t);
      ElementKinematics k;
      element_kinematics(bf, make_element_station(s.r_m, c.eR, s.sweep_rad, s.pretwist_rad), d, k);

      auto pos = [&](double tt) -> Vector3d { return pose(c, i, s, tt).p_I; };
      auto frame = [&](double tt) -> Matrix3d { return pose(c, i, s, tt).R_I_b; };
      const Pose p0 = pose(c, i, s, t);
      const Matrix3d R_b_I = p0.R_I_b.transpose();  // orthogonal (det -1 for the clockwise rotor's b)
      auto velocity = [&](double h) -> Vector3d { return R_b_I * d1(pos, t, h); };
      auto acceleration = [&](double h) -> Vector3d { return R_b_I * d2(pos, t, h); };
      auto omega = [&](double h) -> Vector3d { return vee_of_skew_part(R_b_I * d1(frame, t, h)); };
      // R^T R'' = [alpha]x + [w]x^2, and [w]x^2 is symmetric.
      auto alpha = [&](double h) -> Vector3d { return vee_of_skew_part(R_b_I * d2(frame, t, h)); };
      const double hv = kStepVelocity_s, ha = kStepAcceleration_s;
      const Vector3d v = velocity(hv), a = acceleration(ha), w = omega(hv), al = alpha(ha);
      e.v = std::max(e.v, (v - k.v_p_b_m_s).cwiseAbs().maxCoeff());
      e.a = std::max(e.a, (a - k.a_p_b_m_s2).cwiseAbs().maxCoeff());
      e.w = std::max(e.w, (w - k.omega_b_b_rad_s).cwiseAbs().maxCoeff());
      e.alpha = std::max(e.alpha, (al - k.alpha_b_b_rad_s2).cwiseAbs().maxCoeff());
      // An 8th-order stencil's truncation error at 2h is 256 times the one at h.
      e.v_2h = std::max(e.v_2h, (v - velocity(2 * hv)).cwiseAbs().maxCoeff() / 255.0);
      e.a_2h = std::max(e.a_2h, (a - acceleration(2 * ha)).cwiseAbs().maxCoeff() / 255.0);
      e.w_2h = std::max(e.w_2h, (w - omega(2 * hv)).cwiseAbs().maxCoeff() / 255.0);
      e.alpha_2h = std::max(e.alpha_2h, (al - alpha(2 * ha)).cwiseAbs().maxCoeff() / 255.0);
      e.v_scale = std::max(e.v_scale, v.norm());
      e.a_scale = std::max(e.a_scale, a.norm());
      e.w_scale = std::max(e.w_scale, w.norm());
      e.alpha_scale = std::max(e.alpha_scale, al.norm());
      // Position from the hub and the section orientation, in computational O components.
      const Vector3d r_p_O = p0.R_I_Ocomp.transpose() * (p0.p_I - p0.hub_I);
      e.pos = std::max(e.pos, (r_p_O - r_p_O_m(bf, k)).cwiseAbs().maxCoeff());
      e.R = std::max(e.R, (p0.R_Ocomp_b.transpose() - R_b_from_O(bf, k)).cwiseAbs().maxCoeff());
    }
  }
  return e;
}

void check(const char* name, const Errors& e) {
  // Tolerances: 25-100 x the numerical-differentiation error estimated above (velocity ~1e-11 m/s,
  // acceleration ~5e-8 m/s^2, section rate ~1e-12 rad/s, its derivative ~1e-8 rad/s^2); the measured
  // truncation part, |D(h) - D(2h)|/255, is printed beside it. Position and frame: round-off.
  const double tol_v = 1e-9, tol_a = 2e-6, tol_w = 1e-10, tol_alpha = 2e-7, tol_pos = 1e-13, tol_R = 1e-14;
  std::printf("%s, 4 blades x 3 stations, steps %.0e s (first) / %.0e s (second derivatives):\n", name,
              kStepVelocity_s, kStepAcceleration_s);
  std::printf("  velocity     max |num - module| %.2e m/s     (|v| up to %.1f, truncation %.0e, tol %.0e)\n", e.v,
              e.v_scale, e.v_2h, tol_v);
  std::printf("  acceleration max |num - module| %.2e m/s^2   (|a| up to %.0f, truncation %.0e, tol %.0e)\n", e.a,
              e.a_scale, e.a_2h, tol_a);
  std::printf("  section angular velocity      %.2e rad/s   (|w| up to %.1f, truncation %.0e, tol %.0e)\n", e.w,
              e.w_scale, e.w_2h, tol_w);
  std::printf("  section angular acceleration  %.2e rad/s^2 (|alpha| up to %.0f, truncation %.0e, tol %.0e)\n",
              e.alpha, e.alpha_scale, e.alpha_2h, tol_alpha);
  std::printf("  position from the hub (O) %.2e m (tol %.0e), R_b_from_O %.2e (tol %.0e)\n", e.pos, tol_pos, e.R,
              tol_R);
  EXPECT_LT(e.v, tol_v);
  EXPECT_LT(e.a, tol_a);
  EXPECT_LT(e.w, tol_w);
  EXPECT_LT(e.alpha, tol_alpha);
  EXPECT_LT(e.pos, tol_pos);
  EXPECT_LT(e.R, tol_R);
}

TEST(KinematicsSecondMethod, TheCaseInputsAreTheDerivativesOfTheHistoriesTheyComeFrom) {
  // The fixture's own closed forms (body rates from the attitude history, du/dt of the body components,
  // the cyclic-pitch rates) against numerical derivatives, so a mistake in the test cannot pass as one
  // in the module.
  const Case c;
  const double t = c.t0, h = kStepVelocity_s;
  const BodyMotion b = body_motion(c, t);
  auto R = [&](double tt) -> Matrix3d { return c.R_I_from_B(tt); };
  const Vector3d w_num = vee_of_skew_part(c.R_I_from_B(t).transpose() * d1(R, t, h));
  auto w_of = [&](double tt) -> Vector3d { return body_motion(c, tt).pqr_body_rad_s; };
  auto u_of = [&](double tt) -> Vector3d { return body_motion(c, tt).uvw_body_m_s; };
  const double ew = (w_num - b.pqr_body_rad_s).cwiseAbs().maxCoeff();
  const double ewd = (d1(w_of, t, h) - b.pqr_dot_body_rad_s2).cwiseAbs().maxCoeff();
  const double eud = (d1(u_of, t, h) - b.uvw_dot_body_m_s2).cwiseAbs().maxCoeff();
  auto th = [&](double tt) -> Eigen::Matrix<double, 1, 1> {
    return Eigen::Matrix<double, 1, 1>(c.theta_c(c.psi(1, tt)));
  };
  const double psi = c.psi(1, t), dth = -c.theta1c * std::sin(psi) + c.theta1s * std::cos(psi);
  const double eth = std::abs(d1(th, t, h)(0) - dth * c.Omega0);
  const double ethd = std::abs(d2(th, t, kStepAcceleration_s)(0) - (-c.theta_c(psi) * c.Omega0 * c.Omega0 + dth * c.Omega_dot));
  std::printf("fixture: |p,q,r| %.2f rad/s, |dw/dt| %.2f rad/s^2, |u| %.1f m/s, |du/dt| %.1f m/s^2\n",
              b.pqr_body_rad_s.norm(), b.pqr_dot_body_rad_s2.norm(), b.uvw_body_m_s.norm(),
              b.uvw_dot_body_m_s2.norm());
  std::printf("fixture: pqr %.1e, dpqr/dt %.1e, du/dt %.1e, theta_c' %.1e, theta_c'' %.1e (tol 1e-9, 1e-9, 1e-8, 1e-9, 1e-6)\n",
              ew, ewd, eud, eth, ethd);
  EXPECT_LT(ew, 1e-9);
  EXPECT_LT(ewd, 1e-9);
  EXPECT_LT(eud, 1e-8);
  EXPECT_LT(eth, 1e-9);
  EXPECT_LT(ethd, 1e-6);
}

TEST(KinematicsSecondMethod, AnticlockwiseRotorMatchesTheDifferentiatedInertialPosition) {
  Case c;
  c.rotation = Rotation::CounterClockwiseFromAbove;
  check("anticlockwise rotor", compare(c));
}

TEST(KinematicsSecondMethod, ClockwiseRotorMatchesTheDifferentiatedInertialPosition) {
  Case c;
  c.rotation = Rotation::ClockwiseFromAbove;
  check("clockwise rotor", compare(c));
}

TEST(KinematicsSecondMethod, HubFixedFrameWithoutSideslipAndSteadyRotorSpeed) {
  // psi_w = 0 (the recommended O fixed to the hub), dOmega/dt = 0, no presweep: the common flight case.
  Case c;
  c.psi_w = 0.0;
  c.Omega_dot = 0.0;
  c.presweep = 0.0;
  check("psi_w = 0, steady rotor speed", compare(c));
}

}  // namespace
}  // namespace rotorsim::rotor
