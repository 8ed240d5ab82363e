// The demonstration models flown through the executive against independent truth: free fall
// (closed form), spring-mass step response (closed form, latched at the exact frame; RK4 order),
// torque-free rigid body (energy and angular momentum conserved), control-moment signs.
#include "rotorsim/exec/demo_models.hpp"
#include "rotorsim/exec/executive.hpp"
#include "rotorsim/math/rotations.hpp"

#include "exec_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace rotorsim::exec;

namespace {
RunResult fly(FrameModel& m, InputLatch& latch, std::int64_t frames, std::int64_t period_ns = 2'000'000) {
  FakeClock clock;
  ExecutiveSettings s;
  s.pacing.mode = PacingMode::Fast;
  s.pacing.frame_period_ns = period_ns;
  Executive e(m, clock, latch, s);
  return e.run(frames);
}
}  // namespace

TEST(DemoRigidBody, FreeFallMatchesHalfGTSquared) {
  const RigidBodyDemoModel p = test::rigid_body_model();
  RigidBodyDemoState x0 = RigidBodyDemoState::Zero();
  x0(3) = 12.0;   // u, m/s forward
  x0(5) = -3.0;   // w, m/s (climbing)
  RigidBodyDemo m(p, x0);
  InputLatch latch;
  ControlInputs u = m.initial_controls();
  u.collective_pct = 0.0;  // no thrust: gravity only
  latch.set_initial(u);
  fly(m, latch, 1500);  // 3 s
  const double t = 1500 * 0.002;
  const double down = -3.0 * t + 0.5 * p.gravity_m_s2 * t * t;
  const double err_down = std::abs(m.state()(2) - down), err_north = std::abs(m.state()(0) - 12.0 * t);
  // Position is quadratic in t: RK4 integrates it exactly, up to round-off over 1500 steps.
  std::printf("free fall 3 s: down %.12f m vs closed form %.12f m, error %.2e m (tol 1e-9 m); north error %.2e m\n",
              m.state()(2), down, err_down, err_north);
  EXPECT_LT(err_down, 1e-9);
  EXPECT_LT(err_north, 1e-9);
}

TEST(DemoRigidBody, HoverCollectiveBalancesWeight) {
  RigidBodyDemo m(test::rigid_body_model(), RigidBodyDemoState::Zero());
  InputLatch latch;
  latch.set_initial(m.initial_controls());
  fly(m, latch, 2500);
  std::printf("hover 5 s at %.4f %% collective: drift %.2e m, w %.2e m/s (tol 1e-9)\n", m.initial_controls().collective_pct,
              m.state()(2), m.state()(5));
  EXPECT_LT(std::abs(m.state()(2)), 1e-9);
}

TEST(DemoRigidBody, TorqueFreeTumbleConservesEnergyAndEarthAngularMomentum) {
  const RigidBodyDemoModel p = test::rigid_body_model();
  RigidBodyDemoState x0 = RigidBodyDemoState::Zero();
  x0(9) = 0.6;
  x0(10) = 0.3;  // about the intermediate axis too: a genuinely 3-D tumble, Ixz coupling included
  x0(11) = -0.4;
  RigidBodyDemo m(p, x0);
  InputLatch latch;
  latch.set_initial(m.initial_controls());  // centred stick and pedal: no control moment
  auto invariants = [&](const RigidBodyDemoState& x, double& energy, Eigen::Vector3d& h_earth) {
    const Eigen::Vector3d w = x.segment<3>(9);
    energy = 0.5 * w.dot(p.inertia_kg_m2 * w);
    h_earth = rotorsim::math::R_earth_from_body(x(6), x(7), x(8)) * (p.inertia_kg_m2 * w);
  };
  double e0, e1;
  Eigen::Vector3d h0, h1;
  invariants(x0, e0, h0);
  fly(m, latch, 2000);  // 4 s, |theta| stays below 90 deg for this case
  invariants(m.state(), e1, h1);
  const double rel_e = std::abs(e1 - e0) / e0, rel_h = (h1 - h0).norm() / h0.norm();
  std::printf("torque-free tumble 4 s: relative energy drift %.2e, earth angular-momentum drift %.2e (tol 1e-8 each, "
              "RK4 at 2 ms); pitch %.3f rad\n", rel_e, rel_h, m.state()(7));
  EXPECT_LT(rel_e, 1e-8);
  EXPECT_LT(rel_h, 1e-8);
}

TEST(DemoRigidBody, RightStickRollsRightForwardStickPitchesDownRightPedalYawsRight) {
  const RigidBodyDemoModel p = test::rigid_body_model();
  for (int axis = 0; axis < 3; ++axis) {
    RigidBodyDemo m(p, RigidBodyDemoState::Zero());
    ControlInputs u = m.initial_controls();
    if (axis == 0) u.lateral_pct = 60.0;
    if (axis == 1) u.longitudinal_pct = 60.0;
    if (axis == 2) u.pedal_pct = 60.0;
    m.step(u, 0.0, 0.002);
    // From rest, w(t) = a t - I^-1 (a x I a) t^3 / 3 + O(t^5) with a = I^-1 M (the gyroscopic term
    // is quadratic in w; with Ixz != 0 it couples roll and yaw into pitch).
    const Eigen::Vector3d M(p.roll_moment_N_m_per_pct * (u.lateral_pct - 50.0),
                            -p.pitch_moment_N_m_per_pct * (u.longitudinal_pct - 50.0),
                            p.yaw_moment_N_m_per_pct * (u.pedal_pct - 50.0));
    const Eigen::Vector3d a = p.inverse_inertia * M;
    const double h = 0.002;
    const Eigen::Vector3d expected = a * h - p.inverse_inertia * a.cross(p.inertia_kg_m2 * a) * (h * h * h / 3.0);
    const Eigen::Vector3d got = m.state().segment<3>(9);
    std::printf("axis %d: rates after one frame (%.6e, %.6e, %.6e) rad/s vs a dt - I^-1 (a x I a) dt^3/3, error %.1e (tol 1e-15)\n", axis,
                got(0), got(1), got(2), (got - expected).norm());
    EXPECT_LT((got - expected).norm(), 1e-15);
    EXPECT_GT(got(axis) * (axis == 1 ? -1.0 : 1.0), 0.0);
  }
}

TEST(DemoSpringMass, StepResponseLatchedAtItsFrameMatchesTheClosedForm) {
  const SpringMassDemoModel p = test::spring_mass_model();
  SpringMassDemo m(p, SpringMassDemoState::Zero());
  InputLatch latch;
  latch.set_initial(m.initial_controls());
  ControlCommand step;
  step.values.collective_pct = 70.0;  // a = 0.1 * 20 = 2 m/s^2 from t = 0.5 s
  step.apply_frame = 250;
  step.source_id = kSourceScenario;
  latch.set_schedule({step});
  double worst = 0.0;
  const double a = p.acceleration_m_s2_per_pct * 20.0;
  // Check along the way: 0.5 s to 6 s.
  for (int segment = 1; segment <= 11; ++segment) {
    SpringMassDemo fresh(p, SpringMassDemoState::Zero());
    InputLatch l2;
    l2.set_initial(fresh.initial_controls());
    l2.set_schedule({step});
    const std::int64_t frames = 250 + 250 * segment;
    fly(fresh, l2, frames);
    const double exact = spring_mass_step_response_m(p, a, frames * 0.002 - 0.5);
    worst = std::max(worst, std::abs(fresh.state()(0) - exact));
  }
  const double static_m = a / (p.omega_rad_s * p.omega_rad_s);
  // RK4 global error ~ (w h)^4 x static deflection: (2 pi 0.002)^4 ~ 2.5e-8; one frame late would be
  // ~ x_dot h ~ 1e-3 m.
  std::printf("spring-mass step at frame 250: worst |x - closed form| over 0.5-6 s = %.2e m (static %.3f m, tol 1e-8 m)\n",
              worst, static_m);
  EXPECT_LT(worst, 1e-8);
}

TEST(DemoSpringMass, Rk4ErrorFallsSixteenfoldWhenTheFrameHalves) {
  const SpringMassDemoModel p = test::spring_mass_model();
  const double a = p.acceleration_m_s2_per_pct * 20.0;
  double err[2];
  const std::int64_t periods[2] = {8'000'000, 4'000'000};  // large steps so round-off does not hide the O(h^4) term
  for (int i = 0; i < 2; ++i) {
    SpringMassDemo m(p, SpringMassDemoState::Zero());
    InputLatch l;
    ControlInputs u = m.initial_controls();
    u.collective_pct = 70.0;
    l.set_initial(u);
    const std::int64_t frames = 2'000'000'000 / periods[i];  // 2 s
    fly(m, l, frames, periods[i]);
    err[i] = std::abs(m.state()(0) - spring_mass_step_response_m(p, a, 2.0));
  }
  const double ratio = err[0] / err[1];
  std::printf("RK4 order: error %.3e m at 8 ms, %.3e m at 4 ms, ratio %.2f (fourth order: 16, tol 12..20)\n", err[0],
              err[1], ratio);
  EXPECT_GT(ratio, 12.0);
  EXPECT_LT(ratio, 20.0);
}
