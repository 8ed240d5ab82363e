// Empennage surfaces (aircraft/empennage.hpp) against hand-worked cases: the tailplane's lift and drag at its
// incidence, pitch damping from the pitch rate, the fin's weathercock force in sideslip, the post-stall shape,
// the wake's download on the tailplane in hover and its absence at high skew.
#include "alloc_counter.hpp"

#include "rotorsim/aircraft/empennage.hpp"
#include "rotorsim/core/errors.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace rotorsim::aircraft {
namespace {

constexpr double kDeg = M_PI / 180.0;

LiftingSurfaceOptions tailplane() {  // config/bo105.yaml horizontal_stabiliser [H]
  LiftingSurfaceOptions o;
  o.area_m2 = 0.803;
  o.lift_slope_per_rad = 3.262;
  o.incidence_rad = 4.0 * kDeg;
  o.position_body_m = {-4.5763, 0.0, -0.5};
  o.normal_body = {0.0, 0.0, 1.0};
  return o;
}

LiftingSurfaceOptions fin() {  // config/bo105.yaml vertical_fin [H]
  LiftingSurfaceOptions o;
  o.area_m2 = 0.805;
  o.lift_slope_per_rad = 2.704;
  o.incidence_rad = -4.65 * kDeg;
  o.position_body_m = {-5.4323, 0.0, -1.0};
  o.normal_body = {0.0, 1.0, 0.0};
  return o;
}

// Level flight at 40 m/s: alpha = 0, alpha_e = the incidence; by hand L = q S a i up (-z), D = q S (cd0 + cd90 sin^2 i)
// aft (-x); M = r x F.
TEST(Empennage, TailplaneLiftAndDragAtItsIncidence) {
  const LiftingSurfaceModel m = make_lifting_surface(tailplane());
  RigidBodyState s;
  s.uvw_m_s = {40.0, 0.0, 0.0};
  const SurfaceLoads l = lifting_surface_loads(m, s, Eigen::Vector3d::Zero(), {}, 1.225);
  const double q = 0.5 * 1.225 * 1600.0, i = 4.0 * kDeg;
  const Eigen::Vector3d F(-q * 0.803 * (0.01 + 1.2 * std::sin(i) * std::sin(i)), 0.0, -q * 0.803 * 3.262 * i);
  std::printf("tailplane at 40 m/s: F (%.3f, %.3f, %.3f) N, by hand (%.3f, %.3f, %.3f)\n", l.on_body.force_N.x(),
              l.on_body.force_N.y(), l.on_body.force_N.z(), F.x(), F.y(), F.z());
  EXPECT_NEAR((l.on_body.force_N - F).norm(), 0.0, 1e-9);
  EXPECT_NEAR((l.on_body.moment_N_m - tailplane().position_body_m.cross(F)).norm(), 0.0, 1e-9);
  EXPECT_FALSE(l.in_wake);
}

// A nose-up pitch rate moves the tail down (w = -x q): the tail's lift rises and the moment opposes the rate (pitch
// damping). Small q against the linearisation written by hand: the tail's velocity (V + q z, 0, -q x), so
// d alpha = -x q / V and d q_dyn / q_dyn = 2 q z / V; at alpha = 0, with F0 = q_dyn S (-C_D, 0, -C_L),
// dF = q_dyn S d alpha (C_L - cd90 sin 2i, 0, -(a + C_D)) + F0 2 q z / V (e_L turns towards x, e_u towards n),
// dM_y = z dF_x - x dF_z.
// Relative 1e-3: the second-order terms of d alpha = 1.1e-3 rad.
TEST(Empennage, PitchRateGivesTailDamping) {
  const LiftingSurfaceModel m = make_lifting_surface(tailplane());
  RigidBodyState s, r;
  s.uvw_m_s = r.uvw_m_s = {40.0, 0.0, 0.0};
  r.pqr_rad_s = {0.0, 0.01, 0.0};
  const double dM = lifting_surface_loads(m, r, Eigen::Vector3d::Zero(), {}, 1.225).on_body.moment_N_m.y() -
                    lifting_surface_loads(m, s, Eigen::Vector3d::Zero(), {}, 1.225).on_body.moment_N_m.y();
  const double x = -4.5763, z = -0.5, q = 0.5 * 1.225 * 1600.0, S = 0.803, a = 3.262, i = 4.0 * kDeg;
  const double cl = a * i, cd = 0.01 + 1.2 * std::sin(i) * std::sin(i), dalpha = -x * 0.01 / 40.0;
  const double dq = 2.0 * 0.01 * z / 40.0;
  const double dFx = q * S * dalpha * (cl - 1.2 * std::sin(2.0 * i)) - q * S * cd * dq;
  const double dFz = -q * S * dalpha * (a + cd) - q * S * cl * dq;
  const double expected = z * dFx - x * dFz;
  std::printf("tail pitch damping: dM %.5f N m for q = 0.01 rad/s, linearisation %.5f (tol 1e-3 relative)\n", dM, expected);
  EXPECT_LT(dM, 0.0);
  EXPECT_NEAR(dM, expected, 1e-3 * std::abs(expected));
}

// Sideslip to starboard (v > 0): the fin is pushed to port and turns the nose into the wind (N > 0): weathercock
// stability. At zero sideslip its negative incidence (leading edge to starboard) pushes the tail to starboard.
TEST(Empennage, FinGivesWeathercockStabilityAndAnAntiTorqueForce) {
  const LiftingSurfaceModel m = make_lifting_surface(fin());
  RigidBodyState s;
  s.uvw_m_s = {40.0, 0.0, 0.0};
  const SurfaceLoads straight = lifting_surface_loads(m, s, Eigen::Vector3d::Zero(), {}, 1.225);
  s.uvw_m_s = {40.0, 4.0, 0.0};
  const SurfaceLoads slip = lifting_surface_loads(m, s, Eigen::Vector3d::Zero(), {}, 1.225);
  std::printf("fin: Y %.2f N, N %.2f N m at zero sideslip; dY %.2f N, dN %.2f N m for v = 4 m/s\n",
              straight.on_body.force_N.y(), straight.on_body.moment_N_m.z(),
              slip.on_body.force_N.y() - straight.on_body.force_N.y(),
              slip.on_body.moment_N_m.z() - straight.on_body.moment_N_m.z());
  EXPECT_GT(straight.on_body.force_N.y(), 0.0);
  EXPECT_LT(slip.on_body.force_N.y() - straight.on_body.force_N.y(), 0.0);
  EXPECT_GT(slip.on_body.moment_N_m.z() - straight.on_body.moment_N_m.z(), 0.0);
}

// Post stall: lift continuous at the stall angle, zero at 90 deg; the drag there cd0 + cd90.
TEST(Empennage, PostStallLiftIsContinuousAndVanishesAt90Deg) {
  LiftingSurfaceOptions o = tailplane();
  o.incidence_rad = 0.0;
  const LiftingSurfaceModel m = make_lifting_surface(o);
  const auto force_at = [&](double alpha) {
    RigidBodyState s;
    s.uvw_m_s = {10.0 * std::cos(alpha), 0.0, 10.0 * std::sin(alpha)};
    return lifting_surface_loads(m, s, Eigen::Vector3d::Zero(), {}, 1.225);
  };
  const double q = 0.5 * 1.225 * 100.0, S = 0.803, as = o.stall_angle_rad;
  const SurfaceLoads below = force_at(as - 1e-9), above = force_at(as + 1e-9), ninety = force_at(M_PI / 2);
  EXPECT_NEAR((below.on_body.force_N - above.on_body.force_N).norm(), 0.0, 1e-6);
  // At 90 deg the surface moves down along n: e_u = n, e_L = -x; lift zero, drag along -n (up).
  EXPECT_NEAR(ninety.on_body.force_N.x(), 0.0, 1e-9);
  EXPECT_NEAR(ninety.on_body.force_N.z(), -q * S * (0.01 + 1.2), 1e-9);
}

// Hover with the wake column straight down (chi = 0): the tailplane (x = -4.58 m, inside R = 4.91 m) sits in the
// wake and sees 2 w down, a download q S C_D with q = rho (2w)^2 / 2, alpha_e = -90 deg + i (by hand: e_u = -n,
// e_L = -x). At chi = 85 deg the column misses it.
TEST(Empennage, TailplaneInTheRotorWakeInHoverFeelsADownload) {
  const LiftingSurfaceModel m = make_lifting_surface(tailplane());
  panel::RotorDiscGrid disc;
  disc.rotor_radius_m = 4.91;
  disc.hub_position_m = {-0.0163, 0.0, -1.48};
  disc.shaft_tilt_forward_rad = 0.0;
  const double w = 10.0;
  const SurfaceLoads l = lifting_surface_loads(m, RigidBodyState{}, Eigen::Vector3d::Zero(), {&disc, w, 0.0}, 1.225);
  const double q = 0.5 * 1.225 * 400.0, ae = -M_PI / 2 + 4.0 * kDeg;
  const double cd = 0.01 + 1.2 * std::sin(ae) * std::sin(ae);
  const double cl = 3.262 * 0.26 * std::sin(2.0 * ae) / std::sin(2.0 * 0.26);
  std::printf("tailplane in the hover wake (w = 10 m/s): F_z %.2f N (by hand %.2f), F_x %.2f N (%.2f), in wake %d\n",
              l.on_body.force_N.z(), q * 0.803 * cd, l.on_body.force_N.x(), -q * 0.803 * cl, l.in_wake);
  EXPECT_TRUE(l.in_wake);
  EXPECT_NEAR(l.on_body.force_N.z(), q * 0.803 * cd, 1e-9);
  EXPECT_NEAR(l.on_body.force_N.x(), -q * 0.803 * cl, 1e-9);
  RigidBodyState fast;
  fast.uvw_m_s = {60.0, 0.0, 0.0};
  EXPECT_FALSE(lifting_surface_loads(m, fast, Eigen::Vector3d::Zero(), {&disc, w, 85.0 * kDeg}, 1.225).in_wake);
}

// The wake column's edge as a smooth step (empennage.hpp): the tailplane moved out radially across the edge of the
// hover column (chi = 0) in 1 cm steps sees the full downwash 0.25 m inside the edge, half of it on the edge
// (smoothstep(1/2) = 1/2, by hand), none 0.25 m outside; the vertical load changes smoothly (no step larger than the
// smoothstep's steepest slope 1.5 / (2 h) per metre times 1 cm allows on the downwash, here < 4 % of it per step).
TEST(Empennage, TheWakeColumnsEdgeIsASmoothStepAcrossAShearLayer) {
  panel::RotorDiscGrid disc;
  disc.rotor_radius_m = 4.91;
  disc.hub_position_m = {0.0, 0.0, -1.48};
  const double w = 10.0, h = 0.25;
  const auto at = [&](double x) {
    LiftingSurfaceOptions o = tailplane();
    o.position_body_m = {-x, 0.0, -0.5};  // distance x from the shaft (chi = 0: the column straight down)
    return lifting_surface_loads(make_lifting_surface(o), RigidBodyState{}, Eigen::Vector3d::Zero(), {&disc, w, 0.0}, 1.225);
  };
  const SurfaceLoads inside = at(4.91 - h), edge = at(4.91), outside = at(4.91 + h);
  std::printf("wake fraction 0.25 m inside the edge %.6f (1), on it %.6f (0.5), 0.25 m outside %.6f (0)\n",
              inside.wake_fraction, edge.wake_fraction, outside.wake_fraction);
  EXPECT_NEAR(inside.wake_fraction, 1.0, 1e-12);
  EXPECT_NEAR(edge.wake_fraction, 0.5, 1e-12);
  EXPECT_EQ(outside.wake_fraction, 0.0);
  EXPECT_FALSE(outside.in_wake);
  double worst = 0.0;
  const double full = std::abs(inside.on_body.force_N.z());
  for (double x = 4.91 - 2 * h; x < 4.91 + 2 * h; x += 0.01)
    worst = std::max(worst, std::abs(at(x + 0.01).on_body.force_N.z() - at(x).on_body.force_N.z()) / full);
  std::printf("largest change of the tailplane's vertical load per 1 cm across the edge: %.2f %% of the load inside "
              "(bound 6 %%)\n", 100.0 * worst);
  EXPECT_LT(worst, 0.06);
}

TEST(Empennage, BadOptionsAreRefusedAndTheLoadsAllocateNothing) {
  LiftingSurfaceOptions o = tailplane();
  o.area_m2 = -1.0;
  EXPECT_THROW(make_lifting_surface(o), InputError);
  o = tailplane();
  o.normal_body = {1.0, 0.0, 0.0};
  EXPECT_THROW(make_lifting_surface(o), InputError);
  const LiftingSurfaceModel m = make_lifting_surface(tailplane());
  panel::RotorDiscGrid disc;
  disc.rotor_radius_m = 4.91;
  RigidBodyState s;
  s.uvw_m_s = {20.0, 1.0, 2.0};
  std::size_t allocations = 0;
  {
    test::AllocationCounter c;
    for (int n = 0; n < 100; ++n) lifting_surface_loads(m, s, Eigen::Vector3d::Zero(), {&disc, 8.0, 0.3}, 1.225);
    allocations = c.count();
  }
  EXPECT_EQ(allocations, 0u);
}

}  // namespace
}  // namespace rotorsim::aircraft
