// Unit tests of the blade-element kinematics (paper eqs 54-74): hand-worked cases (hover, a rigid
// blade, pure flap rate, the flap Coriolis term, the gyroscopic term of a pitching shaft, the sign of the
// cyclic pitch at psi = 0 and 90 deg, eq 54 in the paper's h_r / x_cg form, the hub acceleration in a
// turn), eqs 61-63 against numerical derivatives, the mirrored rotor, no allocation, bit-identical reruns.
#include "alloc_counter.hpp"
#include "rotorsim/core/errors.hpp"
#include "rotorsim/math/rotations.hpp"
#include "rotorsim/rotor/element_kinematics.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

namespace rotorsim::rotor {
namespace {

using Eigen::Vector3d;

double max_abs(const Vector3d& v) { return v.cwiseAbs().maxCoeff(); }

// One element of a rotor whose hub is at the CG, shaft vertical, no sideslip, body at rest unless set.
struct ElementCase {
  HubGeometry hub_geometry{};
  BodyMotion body{};
  BladeRootGeometry root{0.25, 0.0, 0.0};
  BladeRootState state{};
  double r_m = 4.0, sweep_rad = 0.0, pretwist_rad = 0.0;
  ElementDeflection d{};
  ElementKinematics run() const {
    const BladeFrame f = blade_frame(hub_motion(make_hub_model(hub_geometry), body), make_blade_root_model(root), state);
    ElementKinematics k;
    element_kinematics(f, make_element_station(r_m, root.root_offset_m, sweep_rad, pretwist_rad), d, k);
    return k;
  }
};

TEST(KinematicsHandCases, HoverRigidBladeMovesAtOmegaRTowardsTheLeadingEdgeWithCentripetalAcceleration) {
  // No deflection, no body motion: the element moves on a circle of radius r about the shaft, so
  // v_b = (0, Omega r, 0) and a_b = (-Omega^2 r, 0, 0) at every azimuth (zero pitch and precone).
  ElementCase s;
  s.state.omega_rad_s = 44.4;
  double ev = 0.0, ea = 0.0;
  for (double psi : {0.0, 1.0, 2.5, 4.0}) {
    s.state.psi_rad = psi;
    const ElementKinematics k = s.run();
    const double W = s.state.omega_rad_s, r = s.r_m;
    ev = std::max(ev, max_abs(k.v_p_b_m_s - Vector3d(0.0, W * r, 0.0)) / (W * r));
    ea = std::max(ea, max_abs(k.a_p_b_m_s2 - Vector3d(-W * W * r, 0.0, 0.0)) / (W * W * r));
  }
  // Collective theta nose up: the motion is seen at angle of attack theta, v_b = Omega r (0, cos, -sin).
  s.state.theta0_rad = 0.15;
  const ElementKinematics kp = s.run();
  const double W = s.state.omega_rad_s, r = s.r_m, th = s.state.theta0_rad;
  const double ep = max_abs(kp.v_p_b_m_s - W * r * Vector3d(0.0, std::cos(th), -std::sin(th))) / (W * r);
  // Precone beta_p: radius from the shaft rho = eR + (r - eR) cos beta_p; v = Omega rho along the lead,
  // a = Omega^2 rho towards the shaft: in the coned b frame (-cos beta_p, 0, +sin beta_p) Omega^2 rho.
  s.state.theta0_rad = 0.0;
  s.root.precone_rad = 0.05;
  const ElementKinematics kc = s.run();
  const double bp = s.root.precone_rad, rho = s.root.root_offset_m + (r - s.root.root_offset_m) * std::cos(bp);
  const double ec = std::max(max_abs(kc.v_p_b_m_s - Vector3d(0.0, W * rho, 0.0)) / (W * r),
                             max_abs(kc.a_p_b_m_s2 - W * W * rho * Vector3d(-std::cos(bp), 0.0, std::sin(bp))) /
                                 (W * W * r));
  std::printf("hover rigid blade: velocity %.1e, acceleration %.1e, with collective %.1e, with precone %.1e "
              "(relative, tol 1e-15)\n", ev, ea, ep, ec);
  EXPECT_LT(std::max({ev, ea, ep, ec}), 1e-15);
}

TEST(KinematicsHandCases, PureFlapRateMovesTheElementNormalToTheBladeOnACircleAboutTheRoot) {
  // Rotor stopped, body at rest. Undeflected: v_b = (0, 0, w_dot). Flapped up by w (beta = asin(w/L)):
  // the element turns about the root at beta_dot = w_dot / (L cos beta), so v_b = (0, 0, w_dot / cos beta),
  // still normal to the blade (no spanwise component).
  ElementCase s;
  s.state.theta0_rad = 0.1;  // the flap direction is normal to the pitched chord
  s.d.w_flap_dot_m_s = 3.0;
  const ElementKinematics k0 = s.run();
  const double e0 = max_abs(k0.v_p_b_m_s - Vector3d(0.0, 0.0, 3.0));
  s.d.w_flap_m = 0.4;
  const ElementKinematics k1 = s.run();
  const double L = s.r_m - s.root.root_offset_m, cb = std::sqrt(1.0 - 0.16 / (L * L));
  const double e1 = max_abs(k1.v_p_b_m_s - Vector3d(0.0, 0.0, 3.0 / cb));
  // The section turns about its lead axis at -beta_dot (flap up is a negative rotation about y).
  const double e2 = max_abs(k1.omega_b_b_rad_s - Vector3d(0.0, -3.0 / (L * cb), 0.0));
  std::printf("pure flap rate: undeflected %.1e m/s, flapped %.1e m/s, section rate %.1e rad/s (tol 1e-14)\n", e0,
              e1, e2);
  EXPECT_LT(std::max({e0, e1, e2}), 1e-14);
}

TEST(KinematicsHandCases, FlappingUpGivesTheCoriolisAccelerationTwoOmegaXDotAgainstTheRotation) {
  // Rotating, flapped by w and flapping at w_dot (w_ddot = 0), no lag: the element moves inwards at
  // x_dot = -w w_dot / sqrt(L^2 - w^2), and the in-plane (lead) acceleration is the Coriolis term alone,
  // 2 Omega x_dot (the kinematic side of the flap-lag Coriolis coupling). With the paper's eq 71 without
  // its factor 2 this would be Omega x_dot.
  ElementCase s;
  s.state.omega_rad_s = 40.0;
  s.d.w_flap_m = 0.3;
  s.d.w_flap_dot_m_s = 2.5;
  const ElementKinematics k = s.run();
  const double L = s.r_m - s.root.root_offset_m;
  const double x_dot = -0.3 * 2.5 / std::sqrt(L * L - 0.09);
  const double expected = 2.0 * 40.0 * x_dot;
  const double e = std::abs(k.a_p_b_m_s2.y() - expected);
  std::printf("flap Coriolis: a_lead %.6f vs 2 Omega x_dot %.6f m/s^2, error %.1e (tol 1e-12)\n",
              k.a_p_b_m_s2.y(), expected, e);
  EXPECT_LT(e, 1e-12);
}

TEST(KinematicsHandCases, PitchingShaftGivesTheGyroscopicAccelerationTwoQOmegaR) {
  // Body pitching at q (shaft vertical, hub at the CG), rigid blade at psi = 90 deg (to starboard, along
  // the pitch axis) with no root offset: in O the element is at (0, r, 0), w_A = (0, q, Omega) and
  // dw_A/dt = w_O x Omega z = (q Omega, 0, 0), so a = (0, -Omega^2 r, 2 q Omega r): in b
  // (-Omega^2 r, 0, 2 q Omega r). Half of the vertical term comes from the gyroscopic dw_A/dt.
  ElementCase s;
  s.root.root_offset_m = 0.0;
  s.state.omega_rad_s = 44.4;
  s.state.psi_rad = M_PI / 2.0;
  s.body.pqr_body_rad_s = {0.0, 0.3, 0.0};
  const ElementKinematics k = s.run();
  const double W = 44.4, r = s.r_m, q = 0.3;
  const Vector3d expected(-W * W * r, 0.0, 2.0 * q * W * r);
  const double e = max_abs(k.a_p_b_m_s2 - expected);
  std::printf("gyroscopic: a_b = (%.4f, %.2e, %.6f), expected (%.4f, 0, %.6f) m/s^2, error %.1e (tol 1e-10)\n",
              k.a_p_b_m_s2.x(), k.a_p_b_m_s2.y(), k.a_p_b_m_s2.z(), expected.x(), expected.z(), e);
  EXPECT_LT(e, 1e-10);
}

TEST(KinematicsHandCases, CyclicPitchAddsToThePitchAtNinetyDegreesAndItsRatePitchesTheSectionAtZero) {
  // theta_c(psi) = theta1s sin(psi) (the rotor step's convention is its own; here the input is theta_c).
  // psi = 90 deg: theta_c = theta1s, rate 0: the blade's motion is seen at angle of attack theta0 + theta1s.
  // psi = 0: theta_c = 0, rate Omega theta1s: the section pitches nose up at Omega theta1s (x_b), and an
  // element flapped up by w (above the pitch axis) is carried aft: v_lead = Omega rho - theta_c_dot w.
  ElementCase s;
  const double W = 44.4, th0 = 0.1, th1s = 0.05;
  s.state.omega_rad_s = W;
  s.state.theta0_rad = th0;
  s.state.psi_rad = M_PI / 2.0;
  s.state.theta_c_rad = th1s;
  const ElementKinematics k90 = s.run();
  const double aoa = std::atan2(-k90.v_p_b_m_s.z(), k90.v_p_b_m_s.y());
  const double e90 = std::abs(aoa - (th0 + th1s));
  s.state.psi_rad = 0.0;
  s.state.theta_c_rad = 0.0;
  s.state.theta_c_dot_rad_s = W * th1s;
  s.state.theta0_rad = 0.0;
  s.d.w_flap_m = 0.2;
  const ElementKinematics k0 = s.run();
  const double L = s.r_m - s.root.root_offset_m, cb = std::sqrt(1.0 - 0.04 / (L * L));
  const double rho = s.root.root_offset_m + L * cb;
  const double e0 = std::abs(k0.v_p_b_m_s.y() - (W * rho - W * th1s * 0.2));
  // The section pitch rate: x_b is the flapped span axis, (cos beta, 0, sin beta) in C, so it sees the
  // pitch rate theta_c_dot cos(beta) plus the rotor's Omega sin(beta).
  const double sb = 0.2 / L;
  const double e0w = std::abs(k0.omega_b_b_rad_s.x() - (W * th1s * cb + W * sb));
  std::printf("cyclic: psi 90 angle of attack %.6f vs theta0 + theta1s %.6f (err %.1e); psi 0 lead velocity err "
              "%.1e m/s, pitch rate err %.1e rad/s (tol 1e-13)\n", aoa, th0 + th1s, e90, e0, e0w);
  EXPECT_LT(std::max({e90, e0, e0w}), 1e-13);
  EXPECT_GT(k0.omega_b_b_rad_s.x(), 0.0);
}

TEST(KinematicsHandCases, HubVelocityIsEq54InThePapersHrXcgFormAndOmegaIsEq55) {
  // The paper: u_O = Gamma (u - q h_r, v + p h_r - r x_cg, w + q x_cg), omega_O = Gamma (p, q, r), with
  // h_r the hub height above the CG and x_cg the CG ahead of the hub: hub at (-x_cg, 0, -h_r).
  // Gamma as the three printed matrices of eq 56.
  const double h_r = 1.48, x_cg = 0.0163, g = 0.0524, pw = 0.1;
  const double cg = std::cos(g), sg = std::sin(g), cp = std::cos(pw), sp = std::sin(pw);
  Eigen::Matrix3d flip = Vector3d(-1.0, 1.0, -1.0).asDiagonal(), Rpw, Rg;
  Rpw << cp, sp, 0, -sp, cp, 0, 0, 0, 1;
  Rg << cg, 0, sg, 0, 1, 0, -sg, 0, cg;
  const Eigen::Matrix3d Gamma = flip * Rpw * Rg;  // eq 56 as printed
  BodyMotion b;
  b.uvw_body_m_s = {30.0, -2.0, 1.5};
  b.pqr_body_rad_s = {0.2, -0.1, 0.3};
  const double u = 30.0, v = -2.0, w = 1.5, p = 0.2, q = -0.1, r = 0.3;
  const HubMotion h = hub_motion(make_hub_model({Vector3d(-x_cg, 0.0, -h_r), g, pw, Rotation::CounterClockwiseFromAbove}), b);
  const double ev = max_abs(h.v_hub_O_m_s - Gamma * Vector3d(u - q * h_r, v + p * h_r - r * x_cg, w + q * x_cg));
  const double ew = max_abs(h.omega_O_rad_s - Gamma * Vector3d(p, q, r));
  std::printf("eq 54 hub velocity %.1e m/s, eq 55 %.1e rad/s (tol 1e-14)\n", ev, ew);
  EXPECT_LT(std::max(ev, ew), 1e-14);
}

TEST(KinematicsHandCases, HubAccelerationInASteadyTurnIsCentripetalNotDuDt) {
  // Level steady turn at yaw rate R and speed U: du/dt = 0, yet the CG accelerates at R U to starboard,
  // and a hub at (x_h, 0, z_h) adds -R^2 x_h along x (it circles too). The paper's "identical expressions"
  // applied to du/dt would give zero.
  const double U = 40.0, R = 0.25, xh = -0.5, zh = -1.5;
  BodyMotion b;
  b.uvw_body_m_s = {U, 0.0, 0.0};
  b.pqr_body_rad_s = {0.0, 0.0, R};
  const HubModel m = make_hub_model({Vector3d(xh, 0.0, zh), 0.05, 0.0, Rotation::CounterClockwiseFromAbove});
  const HubMotion h = hub_motion(m, b);
  const Vector3d a_body = m.R_O_from_body.transpose() * h.a_hub_O_m_s2;
  const double e = max_abs(a_body - Vector3d(-R * R * xh, R * U, 0.0));
  std::printf("turn: hub acceleration (%.4f, %.4f, %.1e) vs (%.4f, %.4f, 0) m/s^2, error %.1e (tol 1e-14)\n",
              a_body.x(), a_body.y(), a_body.z(), -R * R * xh, R * U, e);
  EXPECT_LT(e, 1e-14);
}

TEST(KinematicsHandCases, TheBladeRootFrameIsTheEq57SequenceAtTheTotalRootPitch) {
  // The per-blade frame (cone and sweep precomputed) against math::R_A_from_O at theta0 + theta_c, which
  // tests/math checks against the paper's frame definitions.
  const BladeRootGeometry g{0.3, 0.04, 0.02};
  BladeRootState s;
  s.psi_rad = 2.2;
  s.theta0_rad = 0.15;
  s.theta_c_rad = -0.06;
  const BladeFrame f = blade_frame(HubMotion{Vector3d::Zero(), Vector3d::Zero(), Vector3d::Zero(), Vector3d::Zero()},
                                   make_blade_root_model(g), s);
  const double e = (f.R_C_from_O - math::R_A_from_O(0.09, 0.04, 0.02, 2.2)).cwiseAbs().maxCoeff();
  const double er = max_abs(f.r_root_O_m - 0.3 * Vector3d(std::cos(2.2), std::sin(2.2), 0.0));
  std::printf("blade root frame vs eq 57 at theta0 + theta_c: %.1e; root position %.1e m (tol 1e-15)\n", e, er);
  EXPECT_LT(std::max(e, er), 1e-15);
}

TEST(KinematicsEquivalentAngles, Eqs62And63AreTheTimeDerivativesOfTheArcsinOfEq61) {
  // w(t) = 0.3 + 0.4 sin(40 t) + 0.1 cos(90 t) at L = 2: beta(t) = asin(w/L) differentiated with
  // 8th-order central differences (h = 1e-4 s: truncation ~ (90 h)^8 ~ 1e-15, round-off ~ eps |beta| 8.3 / h^2 ~ 6e-8 rad/s^2).
  const double L = 2.0, t0 = 0.21;
  auto w = [](double t) { return 0.3 + 0.4 * std::sin(40.0 * t) + 0.1 * std::cos(90.0 * t); };
  auto beta = [&](double t) { return std::asin(w(t) / L); };
  const double wd = 16.0 * std::cos(40.0 * t0) - 9.0 * std::sin(90.0 * t0);
  const double wdd = -640.0 * std::sin(40.0 * t0) - 810.0 * std::cos(90.0 * t0);
  const EquivalentAngle a = equivalent_angle(w(t0), wd, wdd, 1.0 / L);
  const double h = 1e-4;
  const double c1[5] = {0.0, 4.0 / 5.0, -1.0 / 5.0, 4.0 / 105.0, -1.0 / 280.0};
  const double c2[5] = {-205.0 / 72.0, 8.0 / 5.0, -1.0 / 5.0, 8.0 / 315.0, -1.0 / 560.0};
  double b1 = 0.0, b2 = c2[0] * beta(t0);
  for (int k = 1; k <= 4; ++k) {
    b1 += c1[k] * (beta(t0 + k * h) - beta(t0 - k * h));
    b2 += c2[k] * (beta(t0 + k * h) + beta(t0 - k * h));
  }
  b1 /= h;
  b2 /= h * h;
  const double e0 = std::abs(a.angle_rad() - beta(t0)), e1 = std::abs(a.rate_rad_s - b1), e2 = std::abs(a.accel_rad_s2 - b2);
  // What the second term of eq 63 is worth here (a test that cannot see it would be useless).
  const double second_term = w(t0) * wd * wd / std::pow(L * L - w(t0) * w(t0), 1.5);
  std::printf("eqs 61-63: angle %.1e, rate %.1e rad/s (tol 1e-10), acceleration %.1e rad/s^2 (tol 1e-6; eq 63 "
              "second term %.1f)\n", e0, e1, e2, second_term);
  EXPECT_LT(e0, 1e-15);
  EXPECT_LT(e1, 1e-10);
  EXPECT_LT(e2, 1e-6);
}

TEST(KinematicsEquivalentAngles, AnElementAtOrInsideTheRootIsRejected) {
  EXPECT_THROW(make_element_station(0.25, 0.25, 0.0, 0.0), InputError);
  EXPECT_THROW(make_element_station(0.1, 0.25, 0.0, 0.0), InputError);
  EXPECT_NO_THROW(make_element_station(0.26, 0.25, 0.0, 0.0));
}

// A general state: every input non-zero.
ElementCase general_setup(Rotation rot) {
  ElementCase s;
  s.hub_geometry = {Vector3d(-0.1, 0.08, -1.5), 0.05, 0.15, rot};
  s.body.uvw_body_m_s = {35.0, 4.0, -2.0};
  s.body.uvw_dot_body_m_s2 = {1.0, -0.6, 0.4};
  s.body.pqr_body_rad_s = {0.3, -0.2, 0.25};
  s.body.pqr_dot_body_rad_s2 = {-0.8, 0.5, 0.3};
  s.root = {0.3, 0.04, 0.01};
  s.state = {1.1, 44.4, 1.5, 0.18, -0.04, 1.2, -30.0};
  s.r_m = 3.7;
  s.sweep_rad = 0.03;
  s.pretwist_rad = -0.02;
  s.d = {0.2, 3.0, -150.0, 0.05, -0.8, 40.0, 0.03, 1.5, -90.0};
  return s;
}

// The same flight mirrored in the body's x-z plane: polar vectors (velocity, hub position) change the
// sign of y, axial ones (rates) the signs of x and z; the sideslip changes sign.
ElementCase mirrored(ElementCase s, Rotation rot) {
  auto polar = [](Vector3d v) { v.y() = -v.y(); return v; };
  auto axial = [](Vector3d v) { v.x() = -v.x(); v.z() = -v.z(); return v; };
  s.hub_geometry.hub_position_body_m = polar(s.hub_geometry.hub_position_body_m);
  s.hub_geometry.psi_w_rad = -s.hub_geometry.psi_w_rad;
  s.hub_geometry.rotation = rot;
  s.body.uvw_body_m_s = polar(s.body.uvw_body_m_s);
  s.body.uvw_dot_body_m_s2 = polar(s.body.uvw_dot_body_m_s2);
  s.body.pqr_body_rad_s = axial(s.body.pqr_body_rad_s);
  s.body.pqr_dot_body_rad_s2 = axial(s.body.pqr_dot_body_rad_s2);
  return s;
}

TEST(KinematicsMirror, TheMirroredRotorInTheMirroredFlightSeesTheSameSectionMotionBothWays) {
  // A clockwise rotor in the mirror image of a flight is the mirror image of the anticlockwise rotor in
  // that flight: every section-frame quantity is the same (b = out, lead, up for both).
  double worst = 0.0;
  for (const auto& [from, to] : {std::pair{Rotation::CounterClockwiseFromAbove, Rotation::ClockwiseFromAbove},
                                 std::pair{Rotation::ClockwiseFromAbove, Rotation::CounterClockwiseFromAbove}}) {
    const ElementKinematics a = general_setup(from).run();
    const ElementKinematics b = mirrored(general_setup(from), to).run();
    worst = std::max({worst, max_abs(a.v_p_b_m_s - b.v_p_b_m_s) / a.v_p_b_m_s.norm(),
                      max_abs(a.a_p_b_m_s2 - b.a_p_b_m_s2) / a.a_p_b_m_s2.norm(),
                      max_abs(a.omega_b_b_rad_s - b.omega_b_b_rad_s) / a.omega_b_b_rad_s.norm(),
                      max_abs(a.alpha_b_b_rad_s2 - b.alpha_b_b_rad_s2) / a.alpha_b_b_rad_s2.norm()});
  }
  // And the flight not mirrored gives a different answer (the test can see a direction error).
  const ElementKinematics ccw = general_setup(Rotation::CounterClockwiseFromAbove).run();
  const ElementKinematics cw = general_setup(Rotation::ClockwiseFromAbove).run();
  const double differ = max_abs(ccw.v_p_b_m_s - cw.v_p_b_m_s);
  std::printf("mirror: max relative difference %.1e (tol 1e-14); same flight, other direction differs by %.2f m/s\n",
              worst, differ);
  EXPECT_LT(worst, 1e-14);
  EXPECT_GT(differ, 1.0);
}

TEST(KinematicsMirror, InSidewardFlightTheAdvancingSideFollowsTheRotationDirection) {
  // Body moving to starboard at V, blade pointing forward (psi = 180 deg from aft): an anticlockwise
  // rotor's blade there moves to port (retreating: Omega r - V), a clockwise rotor's to starboard
  // (advancing: Omega r + V). At psi = 0 (pointing aft) the other way round.
  const double W = 44.4, V = 20.0;
  double e = 0.0;
  for (const auto& [rot, psi, sign] : {std::tuple{Rotation::CounterClockwiseFromAbove, M_PI, -1.0},
                                      std::tuple{Rotation::ClockwiseFromAbove, M_PI, 1.0},
                                      std::tuple{Rotation::CounterClockwiseFromAbove, 0.0, 1.0},
                                      std::tuple{Rotation::ClockwiseFromAbove, 0.0, -1.0}}) {
    ElementCase s;
    s.hub_geometry.rotation = rot;
    s.body.uvw_body_m_s = {0.0, V, 0.0};
    s.state.omega_rad_s = W;
    s.state.psi_rad = psi;
    const ElementKinematics k = s.run();
    e = std::max(e, max_abs(k.v_p_b_m_s - Vector3d(0.0, W * s.r_m + sign * V, 0.0)));
  }
  std::printf("sideward flight: advancing/retreating lead velocity error %.1e m/s (tol 1e-12)\n", e);
  EXPECT_LT(e, 1e-12);
}

// 4 blades x 20 elements, as the rotor step calls them.
struct Rotor {
  HubModel hub = make_hub_model({Vector3d(-0.1, 0.0, -1.5), 0.05, 0.0, Rotation::CounterClockwiseFromAbove});
  BladeRootModel root = make_blade_root_model({0.3, 0.04, 0.0});
  std::vector<ElementStation> stations;
  std::vector<ElementDeflection> deflections;
  std::vector<ElementKinematics> out;
  Rotor() : stations(20), deflections(80), out(80) {
    for (int j = 0; j < 20; ++j) stations[j] = make_element_station(0.4 + 0.23 * j, 0.3, 0.0, -0.001 * j);
    for (int i = 0; i < 80; ++i) deflections[i] = {0.01 * (i % 20), 0.5, -2.0, 0.002 * (i % 20), 0.1, 3.0, 0.01, 0.2, -5.0};
  }
  void step(const BodyMotion& body, double psi0) {
    const HubMotion h = hub_motion(hub, body);
    for (int i = 0; i < 4; ++i) {
      const double psi = psi0 + 0.5 * M_PI * i;
      const BladeFrame f = blade_frame(h, root, {psi, 44.4, 0.0, 0.15, 0.03 * std::cos(psi), 1.0, 2.0});
      for (int j = 0; j < 20; ++j) element_kinematics(f, stations[j], deflections[20 * i + j], out[20 * i + j]);
    }
  }
};

TEST(KinematicsRuntime, FourBladesOfTwentyElementsAllocateNothingAndRerunBitIdentically) {
  Rotor rotor;
  const BodyMotion body = general_setup(Rotation::CounterClockwiseFromAbove).body;
  rotorsim::test::AllocationCounter c;
  rotor.step(body, 0.3);
  const std::size_t allocations = c.count();
  const std::vector<ElementKinematics> first = rotor.out;
  rotor.step(body, 1.7);  // something else in between
  rotor.step(body, 0.3);
  const bool identical = std::memcmp(first.data(), rotor.out.data(), sizeof(ElementKinematics) * first.size()) == 0;
  std::printf("80 elements: %zu allocations (expected 0), rerun bit-identical: %s\n", allocations,
              identical ? "yes" : "no");
  EXPECT_EQ(allocations, 0u);
  EXPECT_TRUE(identical);
}

}  // namespace
}  // namespace rotorsim::rotor
