// Rotations and frames: orthonormality, composition, inverse = transpose, round trips, hand-worked cases,
// and the rotor frame sequences of paper eqs 56, 57, 74 and the Euler-rate kinematics of eqs 45–47.
#include "rotorsim/math/rotations.hpp"
#include "rotorsim/math/units.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

using namespace rotorsim::math;

namespace {
double max_abs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }
}

TEST(Rotations, ElementaryRotationsAreOrthonormalWithUnitDeterminant) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-4.0, 4.0);
  double worst = 0.0;
  for (int i = 0; i < 200; ++i) {
    const double a = u(rng);
    for (const Eigen::Matrix3d& R : {Rx(a), Ry(a), Rz(a)}) {
      worst = std::max(worst, max_abs(R * R.transpose() - Eigen::Matrix3d::Identity()));
      worst = std::max(worst, std::abs(R.determinant() - 1.0));
    }
  }
  std::printf("max |R R^T - I|, |det R - 1| over 600 rotations: %.3e (tol 1e-14)\n", worst);
  EXPECT_LT(worst, 1e-14);
}

TEST(Rotations, InverseIsTransposeAndNegativeAngle) {
  const double a = 0.7;
  const double e = std::max({max_abs(Rx(a).transpose() - Rx(-a)), max_abs(Ry(a).transpose() - Ry(-a)),
                             max_abs(Rz(a).transpose() - Rz(-a))});
  std::printf("max |R(a)^T - R(-a)| = %.3e (tol 1e-15)\n", e);
  EXPECT_LT(e, 1e-15);
}

TEST(Rotations, CompositionAboutOneAxisAddsAngles) {
  const double a = 0.3, b = -1.1;
  const double e = std::max({max_abs(Rx(a) * Rx(b) - Rx(a + b)), max_abs(Ry(a) * Ry(b) - Ry(a + b)),
                             max_abs(Rz(a) * Rz(b) - Rz(a + b))});
  std::printf("max |R(a)R(b) - R(a+b)| = %.3e (tol 1e-15)\n", e);
  EXPECT_LT(e, 1e-15);
}

TEST(Rotations, PassiveConventionWorkedByHandAt90Degrees) {
  // Frame turned +90 deg about z: the old x axis is seen along the new -y axis, old y along new +x.
  const Eigen::Matrix3d R = Rz(deg_to_rad(90.0));
  const Eigen::Vector3d x_in_new = R * Eigen::Vector3d::UnitX();
  const Eigen::Vector3d y_in_new = R * Eigen::Vector3d::UnitY();
  const double e = std::max((x_in_new - Eigen::Vector3d(0, -1, 0)).norm(), (y_in_new - Eigen::Vector3d(1, 0, 0)).norm());
  // Frame turned +90 deg about y: its x' axis is the old -z (rows of R are the new axes in old
  // coordinates: x' = (cos a, 0, -sin a)), so the old z axis is seen along -x'.
  const Eigen::Vector3d z_in_new = Ry(deg_to_rad(90.0)) * Eigen::Vector3d::UnitZ();
  const double e2 = (z_in_new - Eigen::Vector3d(-1, 0, 0)).norm();
  // About x: new y' = (0, cos a, sin a) = old z, so old z is seen along new +y.
  const Eigen::Vector3d z_in_new_x = Rx(deg_to_rad(90.0)) * Eigen::Vector3d::UnitZ();
  const double e3 = (z_in_new_x - Eigen::Vector3d(0, 1, 0)).norm();
  std::printf("90-deg hand cases: Rz err %.2e, Ry err %.2e, Rx err %.2e (tol 1e-15)\n", e, e2, e3);
  EXPECT_LT(std::max({e, e2, e3}), 1e-15);
}

TEST(Rotations, Euler321BodyFromEarthRoundTripAndHandCase) {
  const double phi = 0.2, theta = -0.4, psi = 2.5;
  const Eigen::Matrix3d Rbe = R_body_from_earth(phi, theta, psi);
  const Eigen::Vector3d v(3.0, -1.0, 2.0);
  const double rt = (R_earth_from_body(phi, theta, psi) * (Rbe * v) - v).norm();
  // Pure yaw of 90 deg: nose points east, so the earth east axis is the body x axis.
  const Eigen::Vector3d east_in_body = R_body_from_earth(0, 0, deg_to_rad(90.0)) * Eigen::Vector3d::UnitY();
  const double hand = (east_in_body - Eigen::Vector3d::UnitX()).norm();
  // Pure pitch up of 90 deg: the nose points up, earth "down" is along body -x.
  const Eigen::Vector3d down_in_body = R_body_from_earth(0, deg_to_rad(90.0), 0) * Eigen::Vector3d::UnitZ();
  const double hand2 = (down_in_body - Eigen::Vector3d(-1, 0, 0)).norm();
  std::printf("Euler 3-2-1 round trip %.2e; yaw-90 east->body x %.2e; pitch-90 down->body -x %.2e (tol 1e-14)\n",
              rt, hand, hand2);
  EXPECT_LT(std::max({rt, hand, hand2}), 1e-14);
}

TEST(Rotations, EulerRatesEq45to47MatchDerivativeOfTheAttitudeMatrix) {
  // Independent truth: for R = R_body_from_earth(Euler(t)), dR/dt = -[w]x R with w = (p,q,r) in body axes.
  // Integrate the Euler rates from eqs 45–47 over a small dt and compare the attitude change with
  // exp(-[w]x dt) applied to R (central difference on the matrix).
  const double phi = 0.35, theta = 0.25, psi = -0.8;
  const Eigen::Vector3d pqr(0.3, -0.2, 0.5);
  const Eigen::Vector3d rates = euler_rates_321(phi, theta, pqr);
  const double h = 1e-6;
  const Eigen::Matrix3d Rp = R_body_from_earth(phi + h * rates(0), theta + h * rates(1), psi + h * rates(2));
  const Eigen::Matrix3d Rm = R_body_from_earth(phi - h * rates(0), theta - h * rates(1), psi - h * rates(2));
  const Eigen::Matrix3d dR = (Rp - Rm) / (2 * h);
  Eigen::Matrix3d W;
  W << 0, -pqr.z(), pqr.y(), pqr.z(), 0, -pqr.x(), -pqr.y(), pqr.x(), 0;
  const Eigen::Matrix3d expected = -W * R_body_from_earth(phi, theta, psi);
  const double e = max_abs(dR - expected);
  std::printf("eqs 45-47: |dR/dt - (-[w]x R)| = %.3e (tol 1e-8)\n", e);
  EXPECT_LT(e, 1e-8);
  // A sign error in any of the three equations would show here: level attitude, pure rates.
  const Eigen::Vector3d level = euler_rates_321(0, 0, pqr);
  EXPECT_DOUBLE_EQ(level(0), pqr.x());
  EXPECT_DOUBLE_EQ(level(1), pqr.y());
  EXPECT_DOUBLE_EQ(level(2), pqr.z());
}

TEST(RotorFrames, Eq56BodyToNonRotatingOFrame) {
  // Shaft tilted forward by gamma_s: the shaft axis (up, z_O) leans forward, i.e. in body axes it is
  // (sin g, 0, -cos g). Rotor sideslip 0: x_O points aft, tilted with the shaft.
  const double g = deg_to_rad(3.0);
  const Eigen::Matrix3d R = R_O_from_body(0.0, g);
  const Eigen::Vector3d zO_in_body = R.transpose() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d xO_in_body = R.transpose() * Eigen::Vector3d::UnitX();
  const double e1 = (zO_in_body - Eigen::Vector3d(std::sin(g), 0, -std::cos(g))).norm();
  const double e2 = (xO_in_body - Eigen::Vector3d(-std::cos(g), 0, -std::sin(g))).norm();
  // Paper's explicit matrix (eq 56) multiplied out for psi_w = 0.
  Eigen::Matrix3d paper;
  paper << -std::cos(g), 0, -std::sin(g), 0, 1, 0, std::sin(g), 0, -std::cos(g);
  const double e3 = max_abs(R - paper);
  // With sideslip: x_hw along the edgewise hub velocity (u_h, v_h) = (cos psi_w, sin psi_w): so x_O = -that.
  const double pw = deg_to_rad(30.0);
  const Eigen::Vector3d xO = R_O_from_body(pw, 0.0).transpose() * Eigen::Vector3d::UnitX();
  const double e4 = (xO - Eigen::Vector3d(-std::cos(pw), -std::sin(pw), 0)).norm();
  std::printf("eq 56: shaft axis %.2e, x_O %.2e, explicit matrix %.2e, sideslip %.2e (tol 1e-15)\n", e1, e2, e3, e4);
  EXPECT_LT(std::max({e1, e2, e3, e4}), 1e-15);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-15);
}

TEST(RotorFrames, Eq57BladeRootFrameAtAzimuthPrecone) {
  // Blade at psi = 90 deg (anticlockwise rotor, psi from aft): points to starboard (y_O), the advancing side.
  const Eigen::Matrix3d A = R_A_from_O(0.0, 0.0, 0.0, deg_to_rad(90.0));
  const Eigen::Vector3d span_in_O = A.transpose() * Eigen::Vector3d::UnitX();
  const Eigen::Vector3d lead_in_O = A.transpose() * Eigen::Vector3d::UnitY();
  const double e1 = (span_in_O - Eigen::Vector3d(0, 1, 0)).norm();
  const double e2 = (lead_in_O - Eigen::Vector3d(-1, 0, 0)).norm();  // moving forward on the advancing side
  // Precone raises the blade: spanwise axis gets +z_O component sin(beta_p).
  const double bp = deg_to_rad(2.5);
  const Eigen::Vector3d span_cone = R_A_from_O(0.0, bp, 0.0, 0.0).transpose() * Eigen::Vector3d::UnitX();
  const double e3 = (span_cone - Eigen::Vector3d(std::cos(bp), 0, std::sin(bp))).norm();
  // Collective nose-up: the leading edge (y_A) rises.
  const double th = deg_to_rad(10.0);
  const Eigen::Vector3d lead_pitch = R_A_from_O(th, 0.0, 0.0, 0.0).transpose() * Eigen::Vector3d::UnitY();
  const double e4 = (lead_pitch - Eigen::Vector3d(0, std::cos(th), std::sin(th))).norm();
  // Presweep back: the blade tip moves against the rotation (towards -y_O at psi = 0).
  const double sw = deg_to_rad(5.0);
  const Eigen::Vector3d span_sw = R_A_from_O(0.0, 0.0, sw, 0.0).transpose() * Eigen::Vector3d::UnitX();
  const double e5 = (span_sw - Eigen::Vector3d(std::cos(sw), -std::sin(sw), 0)).norm();
  std::printf("eq 57: azimuth %.1e/%.1e, precone %.1e, collective %.1e, presweep %.1e (tol 1e-15)\n", e1, e2, e3, e4, e5);
  EXPECT_LT(std::max({e1, e2, e3, e4, e5}), 1e-15);
}

TEST(RotorFrames, Eq74BladeElementFrameOrderAndSigns) {
  // With all angles zero T_b = A_i.
  const Eigen::Matrix3d A = R_A_from_O(0.1, 0.04, 0.0, 1.3);
  EXPECT_LT(max_abs(R_b_from_O(0, 0, 0, 0, 0, 0, A) - A), 1e-15);
  // Flap up: the span axis rises (r_p/A of eq 60 has z = (r-eR) sin beta); lag back: y = -(r-eR) sin zeta.
  const double b = 0.1, z = 0.05;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  const Eigen::Vector3d span_flap = R_b_from_O(0, b, 0, 0, 0, 0, I).transpose() * Eigen::Vector3d::UnitX();
  const Eigen::Vector3d span_lag = R_b_from_O(0, 0, z, 0, 0, 0, I).transpose() * Eigen::Vector3d::UnitX();
  const double e1 = (span_flap - Eigen::Vector3d(std::cos(b), 0, std::sin(b))).norm();
  const double e2 = (span_lag - Eigen::Vector3d(std::cos(z), -std::sin(z), 0)).norm();
  // Order: the sequence is not permutable; flap applied after lag (eq 74 reads right to left on the vector).
  const Eigen::Matrix3d expected = Rx(0.02) * Ry(-b) * Rz(-z) * Rx(0.03) * Rx(0.04) * Rz(-0.01) * A;
  const double e3 = max_abs(R_b_from_O(0.02, b, z, 0.03, 0.04, 0.01, A) - expected);
  std::printf("eq 74: flap %.1e, lag %.1e, sequence %.1e (tol 1e-15)\n", e1, e2, e3);
  EXPECT_LT(std::max({e1, e2, e3}), 1e-15);
}

TEST(RotorFrames, Eq74LagsInTheDiscPlaneFirstThenFlapsOutOfIt) {
  // Eq 74 reads right to left on the vector: the lag rotation zeta acts first, the flap beta after it,
  // about the lagged blade's own chordwise axis. The span axis x_b in O components, worked by hand:
  //   lag back by zeta in the disc plane:  (cos z, -sin z, 0);
  //   then flap up by beta out of that plane: (cos b cos z, -cos b sin z, sin b),
  // so the span axis rises by sin(beta) whatever the lag, as the z row of eq 60, (r - eR) sin beta.
  // The other order (flap first, then lag about z_O) would give (cos b cos z, -sin z, sin b cos z).
  const double b = 0.35, z = 0.25;  // large enough that the second-order terms are ~1e-2
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  const Eigen::Vector3d span = R_b_from_O(0, b, z, 0, 0, 0, I).transpose() * Eigen::Vector3d::UnitX();
  const Eigen::Vector3d hand(std::cos(b) * std::cos(z), -std::cos(b) * std::sin(z), std::sin(b));
  const Eigen::Vector3d other_order(std::cos(b) * std::cos(z), -std::sin(z), std::sin(b) * std::cos(z));
  const double e = (span - hand).norm();
  std::printf("eq 74 span axis with flap %.2f and lag %.2f rad: (%.6f, %.6f, %.6f), hand (%.6f, %.6f, %.6f), "
              "err %.1e (tol 1e-15); the other order would be %.3f away\n", b, z, span.x(), span.y(), span.z(),
              hand.x(), hand.y(), hand.z(), e, (other_order - hand).norm());
  EXPECT_LT(e, 1e-15);
}
