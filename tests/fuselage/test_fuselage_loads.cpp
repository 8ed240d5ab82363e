// Fuselage aerodynamic loads (fuselage/fuselage_loads.hpp) against hand-evaluated Helisim polynomials, their
// dynamic-pressure scaling, continuity through the blend into the large-angle tables, the tables' limits at 90 deg,
// and pure sideways flight.
#include "alloc_counter.hpp"

#include "rotorsim/core/errors.hpp"
#include "rotorsim/fuselage/fuselage_loads.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace rotorsim::fuselage {
namespace {

constexpr double kDeg = M_PI / 180.0;

FuselageLoadsOptions bo105() {  // config/bo105.yaml fuselage_polynomials [H] (Padfield eqs 4B.6-4B.8)
  FuselageLoadsOptions o;
  o.polynomials.reference_speed_m_s = 30.48;
  o.polynomials.X_N_vs_alpha = {-580.6, -454.0, 6.2, 4648.9};
  o.polynomials.Y_N_vs_beta = {-6.9, -2399.0, -1.7, 12.7};
  o.polynomials.Z_N_vs_alpha = {-51.1, -1202.0, 1515.7, -604.2};
  o.polynomials.M_N_m_vs_alpha = {-1191.8, 12752.0, 8201.3, -5796.7};
  o.polynomials.N_N_m_vs_beta = {0.0, -10028.0};
  return o;
}

Eigen::Vector3d velocity(double V, double alpha, double beta) {  // u = V cos b cos a, v = V sin b, w = V cos b sin a
  return {V * std::cos(beta) * std::cos(alpha), V * std::sin(beta), V * std::cos(beta) * std::sin(alpha)};
}

// At the reference speed and density, alpha 5 deg, beta 0: the polynomials by hand (rad): X = -580.6 - 454 a + 6.2 a^2
// + 4648.9 a^3 etc. At 60.96 m/s (twice), every load four times. Round-off: 1e-9 relative.
TEST(FuselageLoads, SmallAnglesAreTheHelisimPolynomialsScaledWithDynamicPressure) {
  const FuselageLoadsModel m = make_fuselage_loads_model(bo105());
  const double a = 5.0 * kDeg;
  const FuselageLoads l = fuselage_loads(m, velocity(30.48, a, 0.0), 1.225);
  const double X = -580.6 - 454.0 * a + 6.2 * a * a + 4648.9 * a * a * a;
  const double Z = -51.1 - 1202.0 * a + 1515.7 * a * a - 604.2 * a * a * a;
  const double M = -1191.8 + 12752.0 * a + 8201.3 * a * a - 5796.7 * a * a * a;
  std::printf("fuselage at 30.48 m/s, alpha 5 deg: X %.3f (%.3f) N, Z %.3f (%.3f) N, M %.3f (%.3f) N m, Y %.3f (-6.9) N\n",
              l.force_N.x(), X, l.force_N.z(), Z, l.moment_N_m.y(), M, l.force_N.y());
  EXPECT_NEAR(l.force_N.x(), X, 1e-9 * std::abs(X));
  EXPECT_NEAR(l.force_N.z(), Z, 1e-9 * std::abs(Z));
  EXPECT_NEAR(l.moment_N_m.y(), M, 1e-9 * std::abs(M));
  EXPECT_NEAR(l.force_N.y(), -6.9, 1e-9);
  EXPECT_EQ(l.moment_N_m.x(), 0.0);
  const double b = -8.0 * kDeg;
  const FuselageLoads s = fuselage_loads(m, velocity(60.96, 0.0, b), 1.225);
  const double Y = -6.9 - 2399.0 * b - 1.7 * b * b + 12.7 * b * b * b, N = -10028.0 * b;
  EXPECT_NEAR(s.force_N.y(), 4.0 * Y, 1e-9 * std::abs(Y));
  EXPECT_NEAR(s.moment_N_m.z(), 4.0 * N, 1e-9 * std::abs(N));
}

// Continuity: no jump across the blend's ends (20 and 30 deg, both signs) in any component: the change over
// 2e-7 rad stays below 1e-3 of the load (a slope of at most ~5000 x the load per rad).
TEST(FuselageLoads, LoadsAreContinuousThroughTheBlend) {
  const FuselageLoadsModel m = make_fuselage_loads_model(bo105());
  double worst = 0.0;
  for (const double edge : {20.0, 30.0, -20.0, -30.0}) {
    const double e = edge * kDeg, h = 1e-7;
    const FuselageLoads lo = fuselage_loads(m, velocity(40.0, e - h, 0.0), 1.225),
                        hi = fuselage_loads(m, velocity(40.0, e + h, 0.0), 1.225);
    const FuselageLoads slo = fuselage_loads(m, velocity(40.0, 0.0, e - h), 1.225),
                        shi = fuselage_loads(m, velocity(40.0, 0.0, e + h), 1.225);
    const double scale = lo.force_N.norm() + lo.moment_N_m.norm() + slo.force_N.norm() + slo.moment_N_m.norm();
    const double jump = (hi.force_N - lo.force_N).norm() + (hi.moment_N_m - lo.moment_N_m).norm() +
                        (shi.force_N - slo.force_N).norm() + (shi.moment_N_m - slo.moment_N_m).norm();
    worst = std::max(worst, jump / scale);
  }
  std::printf("fuselage loads across the blend edges: largest relative change over 2e-7 rad %.2e (tol 1e-3)\n", worst);
  EXPECT_LT(worst, 1e-3);
}

// Large angles: vertical descent (alpha = 90 deg, the air from below) pushes the fuselage up (Z < 0) with no axial
// force (C_xf(90) = 0), climb (alpha = -90 deg) pushes it down; pure sideways flight to starboard gives a side
// force to port and no X, Z, M (no flow in the plane of symmetry); at beta = 90 deg the Munk moment vanishes.
TEST(FuselageLoads, LargeAngleLimits) {
  const FuselageLoadsModel m = make_fuselage_loads_model(bo105());
  const FuselageLoads down = fuselage_loads(m, velocity(10.0, 90.0 * kDeg, 0.0), 1.225);
  const FuselageLoads up = fuselage_loads(m, velocity(10.0, -90.0 * kDeg, 0.0), 1.225);
  const FuselageLoads side = fuselage_loads(m, Eigen::Vector3d(0.0, 10.0, 0.0), 1.225);
  std::printf("descent 10 m/s: X %.2f Z %.2f N; climb: Z %.2f N; sideways 10 m/s: Y %.2f N, N %.2e N m\n",
              down.force_N.x(), down.force_N.z(), up.force_N.z(), side.force_N.y(), side.moment_N_m.z());
  EXPECT_NEAR(down.force_N.x(), 0.0, 1e-9);
  EXPECT_LT(down.force_N.z(), 0.0);
  EXPECT_GT(up.force_N.z(), 0.0);
  EXPECT_LT(side.force_N.y(), 0.0);
  EXPECT_EQ(side.force_N.x(), 0.0);
  EXPECT_EQ(side.force_N.z(), 0.0);
  EXPECT_EQ(side.moment_N_m.y(), 0.0);
  EXPECT_NEAR(side.moment_N_m.z(), 0.0, 1e-9);
}

TEST(FuselageLoads, BadOptionsAreRefusedAndTheLoadsAllocateNothing) {
  FuselageLoadsOptions o = bo105();
  o.polynomials.X_N_vs_alpha.clear();
  EXPECT_THROW(make_fuselage_loads_model(o), InputError);
  o = bo105();
  o.polynomials.Z_N_vs_alpha = {0.0, 1202.0};  // lift the wrong way: contradicts the table at the blend
  EXPECT_THROW(make_fuselage_loads_model(o), InputError);
  o = bo105();
  o.blend_end_rad = 0.1;
  EXPECT_THROW(make_fuselage_loads_model(o), InputError);
  const FuselageLoadsModel m = make_fuselage_loads_model(bo105());
  std::size_t allocations = 0;
  {
    test::AllocationCounter c;
    for (int n = 0; n < 100; ++n) fuselage_loads(m, velocity(30.0 + n, 0.01 * n, 0.005 * n), 1.2);
    allocations = c.count();
  }
  EXPECT_EQ(allocations, 0u);
}

}  // namespace
}  // namespace rotorsim::fuselage
