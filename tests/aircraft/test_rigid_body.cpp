// The rigid-body fuselage (aircraft/rigid_body.hpp, paper eqs 39-47) against independent truth: the printed
// coefficients of eqs 31-38, Euler's equations solved in full (a 3x3 solve with the inertia tensor), the
// conservation of angular momentum and energy of a torque-free body, closed-form gravity and attitude
// kinematics, and a rotation-matrix integration of the attitude.
#include "alloc_counter.hpp"

#include "rotorsim/aircraft/rigid_body.hpp"
#include "rotorsim/core/errors.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace rotorsim::aircraft {
namespace {

MassProperties bo105() { return {2200.0, 1433.0, 4973.0, 4099.0, 660.0}; }  // config/bo105.yaml [H]

// Eqs 31-38 exactly as printed (I_xz != 0): the D form of the code must give the same numbers.
TEST(RigidBody, CoefficientsEqualThePrintedEqs31To38) {
  const MassProperties m = bo105();
  const double Ixx = m.Ixx_kg_m2, Iyy = m.Iyy_kg_m2, Izz = m.Izz_kg_m2, Ixz = m.Ixz_kg_m2;
  const double k1 = (Ixx - Iyy + Ixz * Ixz / Ixx) / (Izz - Ixz * Ixz / Ixx);  // eq 31
  const double k2 = ((Iyy - Izz) / Ixx - 1.0) / (Izz / Ixz - Ixz / Ixx);      // eq 32
  const double k3 = Ixx / (Ixx * Izz - Ixz * Ixz);                            // eq 33
  const double k4 = Ixz / (Ixx * Izz - Ixz * Ixz);                            // eq 34
  const double f1 = Ixz * (1.0 + k1) / Ixx, f2 = (Iyy - Izz + Ixz * k2) / Ixx;  // eqs 35-36
  const double f3 = Ixz * k3 / Ixx, f4 = (1.0 + Ixz * k4) / Ixx;                // eqs 37-38
  const RigidBodyModel b = make_rigid_body_model(m);
  const double printed[] = {f1, f2, f3, f4, k1, k2, k3, k4}, ours[] = {b.f1, b.f2, b.f3, b.f4, b.k1, b.k2, b.k3, b.k4};
  for (int i = 0; i < 8; ++i) {
    std::printf("coefficient %d: printed %.12e, D form %.12e\n", i, printed[i], ours[i]);
    EXPECT_NEAR(ours[i], printed[i], 1e-12 * std::abs(printed[i]));
  }
}

// Euler's equations I omega_dot = M - omega x (I omega) with the full tensor (product of inertia
// I_xz = int x z dm enters as -I_xz off the diagonal), solved by LU: the second method for eqs 42-44, with
// I_xz = 660 and with I_xz = 0 (where eq 32 as printed divides by zero). Round-off: 1e-12 relative.
TEST(RigidBody, AngularAccelerationsSolveEulersEquationsInFull) {
  for (const double Ixz : {660.0, 0.0, -300.0}) {
    MassProperties m = bo105();
    m.Ixz_kg_m2 = Ixz;
    const RigidBodyModel b = make_rigid_body_model(m);
    Eigen::Matrix3d I;
    I << m.Ixx_kg_m2, 0.0, -Ixz, 0.0, m.Iyy_kg_m2, 0.0, -Ixz, 0.0, m.Izz_kg_m2;
    RigidBodyState s;
    s.pqr_rad_s = {0.7, -0.4, 0.9};
    s.uvw_m_s = {40.0, 3.0, -2.0};
    BodyForces f;
    f.moment_N_m = {1500.0, -2500.0, 800.0};
    const RigidBodyRates d = rigid_body_rates(b, s, f);
    const Eigen::Vector3d w = s.pqr_rad_s;
    const Eigen::Vector3d expected = I.lu().solve(f.moment_N_m - w.cross(I * w));
    const double err = (d.pqr_dot_rad_s2 - expected).norm() / expected.norm();
    std::printf("Ixz %.0f kg m^2: p_dot q_dot r_dot (%.6f %.6f %.6f) vs full solve (%.6f %.6f %.6f) rad/s^2: rel err %.1e "
                "(tol 1e-12)\n", Ixz, d.pqr_dot_rad_s2.x(), d.pqr_dot_rad_s2.y(), d.pqr_dot_rad_s2.z(), expected.x(),
                expected.y(), expected.z(), err);
    EXPECT_LT(err, 1e-12);
  }
}

// A torque-free body in free fall with no forces but gravity: RK4 at 2 ms over 20 s keeps the angular momentum
// (in earth axes, a constant vector) and the rotational energy to the method's error (RK4, h^4: measured ~1e-10;
// tolerance 1e-8 relative). The momentum is carried to earth axes by the Euler angles: this also checks eqs 45-47.
TEST(RigidBody, TorqueFreeBodyKeepsItsAngularMomentumAndEnergy) {
  const MassProperties m = bo105();
  const RigidBodyModel b = make_rigid_body_model(m);
  Eigen::Matrix3d I;
  I << m.Ixx_kg_m2, 0.0, -m.Ixz_kg_m2, 0.0, m.Iyy_kg_m2, 0.0, -m.Ixz_kg_m2, 0.0, m.Izz_kg_m2;
  RigidBodyState s;
  s.pqr_rad_s = {0.3, 0.05, 0.2};  // a slow tumble that keeps |Theta| away from 90 deg over the run
  const auto momentum_earth = [&](const RigidBodyState& x) {
    return Eigen::Vector3d(body_from_earth(x.euler_rad).transpose() * (I * x.pqr_rad_s));
  };
  const auto energy = [&](const RigidBodyState& x) { return 0.5 * x.pqr_rad_s.dot(I * x.pqr_rad_s); };
  const Eigen::Vector3d H0 = momentum_earth(s);
  const double E0 = energy(s);
  double worst_H = 0.0, worst_E = 0.0, worst_theta = 0.0;
  for (int n = 0; n < 10000; ++n) {
    rigid_body_rk4_step(b, BodyForces{}, 0.002, s);
    worst_H = std::max(worst_H, (momentum_earth(s) - H0).norm() / H0.norm());
    worst_E = std::max(worst_E, std::abs(energy(s) - E0) / E0);
    worst_theta = std::max(worst_theta, std::abs(s.euler_rad.y()));
  }
  std::printf("torque-free tumble, RK4 2 ms, 20 s: angular momentum (earth axes) rel drift %.2e, energy %.2e (tol 1e-8); "
              "largest |Theta| %.1f deg\n", worst_H, worst_E, worst_theta * 180.0 / M_PI);
  EXPECT_LT(worst_H, 1e-8);
  EXPECT_LT(worst_E, 1e-8);
}

// Gravity and kinematics in closed form: from rest at Theta = 20 deg, Phi = 10 deg, no loads, the CG falls
// straight down in earth axes, z = g t^2 / 2 (RK4 is exact for a quadratic); the body velocity is the earth
// velocity g t (0, 0, 1) in body axes: u = -g t sin Theta, v = g t cos Theta sin Phi, w = g t cos Theta cos Phi
// (eqs 39-41's gravity terms). Then level flight at u = 50 m/s heading east (Psi = 90 deg) moves east.
TEST(RigidBody, GravityAndPositionInClosedForm) {
  const RigidBodyModel b = make_rigid_body_model(bo105());
  RigidBodyState s;
  const double th = 20.0 * M_PI / 180.0, ph = 10.0 * M_PI / 180.0, g = b.gravity_m_s2, T = 3.0;
  s.euler_rad = {ph, th, 0.3};
  for (int n = 0; n < 1500; ++n) rigid_body_rk4_step(b, BodyForces{}, 0.002, s);
  const Eigen::Vector3d uvw_expected(-g * T * std::sin(th), g * T * std::cos(th) * std::sin(ph),
                                     g * T * std::cos(th) * std::cos(ph));
  const double e_pos = (s.position_ned_m - Eigen::Vector3d(0.0, 0.0, 0.5 * g * T * T)).norm();
  const double e_vel = (s.uvw_m_s - uvw_expected).norm();
  std::printf("free fall 3 s from rest at Theta 20, Phi 10 deg: position error %.1e m, body velocity error %.1e m/s "
              "(tol 1e-9)\n", e_pos, e_vel);
  EXPECT_LT(e_pos, 1e-9);
  EXPECT_LT(e_vel, 1e-9);
  RigidBodyState level;
  level.uvw_m_s = {50.0, 0.0, 0.0};
  level.euler_rad = {0.0, 0.0, M_PI / 2};
  const RigidBodyRates d = rigid_body_rates(b, level, BodyForces{{0.0, 0.0, -b.mass.mass_kg * b.gravity_m_s2}, {}});
  EXPECT_NEAR(d.position_dot_ned_m_s.x(), 0.0, 1e-12);
  EXPECT_NEAR(d.position_dot_ned_m_s.y(), 50.0, 1e-12);
  EXPECT_NEAR(d.uvw_dot_m_s2.norm(), 0.0, 1e-12);  // lift equal to the weight: no acceleration
}

// Attitude kinematics, a second method: the rotation matrix integrated directly, dR/dt = -[omega]x R for
// R = R_body_from_earth, under a time-varying body rate; the Euler angles of eqs 45-47 rebuilt into a matrix must
// agree. Both by RK4 at 1 ms over 5 s; tolerance 1e-8 (both methods' h^4 errors, measured ~1e-11).
TEST(RigidBody, EulerRatesAgreeWithARotationMatrixIntegration) {
  const auto rate = [](double t) { return Eigen::Vector3d(0.4 * std::sin(1.3 * t), 0.3 * std::cos(0.7 * t), 0.25); };
  const auto skew = [](const Eigen::Vector3d& w) {
    Eigen::Matrix3d S;
    S << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
    return S;
  };
  const RigidBodyModel b = make_rigid_body_model(bo105());
  Eigen::Vector3d e(0.1, -0.2, 0.5);
  Eigen::Matrix3d R = body_from_earth(e);
  const double h = 0.001;
  const auto edot = [&](const Eigen::Vector3d& x, double t) {
    RigidBodyState s;
    s.euler_rad = x;
    s.pqr_rad_s = rate(t);
    return Eigen::Vector3d(rigid_body_rates(b, s, BodyForces{}).euler_dot_rad_s);
  };
  const auto rdot = [&](const Eigen::Matrix3d& X, double t) { return Eigen::Matrix3d(-skew(rate(t)) * X); };
  for (int n = 0; n < 5000; ++n) {
    const double t = n * h;
    const Eigen::Vector3d a1 = edot(e, t), a2 = edot(e + 0.5 * h * a1, t + 0.5 * h), a3 = edot(e + 0.5 * h * a2, t + 0.5 * h),
                          a4 = edot(e + h * a3, t + h);
    e += h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
    const Eigen::Matrix3d b1 = rdot(R, t), b2 = rdot(R + 0.5 * h * b1, t + 0.5 * h), b3 = rdot(R + 0.5 * h * b2, t + 0.5 * h),
                          b4 = rdot(R + h * b3, t + h);
    R += h / 6.0 * (b1 + 2.0 * b2 + 2.0 * b3 + b4);
  }
  const double err = (body_from_earth(e) - R).norm();
  std::printf("Euler-angle kinematics (eqs 45-47) vs rotation-matrix integration, 5 s: |R(euler) - R| = %.1e (tol 1e-8)\n", err);
  EXPECT_LT(err, 1e-8);
}

TEST(RigidBody, BadMassPropertiesAreRefusedAndTheStepAllocatesNothing) {
  MassProperties m = bo105();
  m.mass_kg = 0.0;
  EXPECT_THROW(make_rigid_body_model(m), InputError);
  m = bo105();
  m.Ixz_kg_m2 = 3000.0;  // Ixx Izz - Ixz^2 < 0
  EXPECT_THROW(make_rigid_body_model(m), InputError);
  m = bo105();
  m.Iyy_kg_m2 = 1e5;  // violates the triangle inequality
  EXPECT_THROW(make_rigid_body_model(m), InputError);
  m = bo105();
  m.Izz_kg_m2 = std::nan("");
  EXPECT_THROW(make_rigid_body_model(m), InputError);
  const RigidBodyModel b = make_rigid_body_model(bo105());
  RigidBodyState s;
  s.euler_rad.y() = M_PI / 2;
  EXPECT_THROW(rigid_body_rates(b, s, BodyForces{}), DivergenceError);
  s = RigidBodyState{};
  s.uvw_m_s = {30.0, 1.0, 2.0};
  std::size_t allocations = 0;
  {
    test::AllocationCounter c;
    for (int n = 0; n < 100; ++n) rigid_body_rk4_step(b, BodyForces{{100.0, 0.0, -2e4}, {10.0, 20.0, 30.0}}, 0.002, s);
    allocations = c.count();
  }
  EXPECT_EQ(allocations, 0u);
}

}  // namespace
}  // namespace rotorsim::aircraft
