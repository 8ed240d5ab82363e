// The branch-free atan2 of the angle of attack (rotor/flow_angle.hpp) against std::atan2 (glibc,
// correctly rounded to < 1 ulp) over every octant, the axes, the octant boundaries and the reduction
// points of the kernel.
#include "rotorsim/rotor/flow_angle.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

namespace rotorsim::rotor {
namespace {

TEST(RotorSectionFlowAngle, BranchFreeAtan2MatchesStdAtan2ToAFewUlpEverywhere) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> ang(-M_PI, M_PI), mag(-3.0, 3.0);
  double worst = 0.0, worst_y = 0.0, worst_x = 0.0;
  long n = 0;
  auto check = [&](double y, double x) {
    const double want = std::atan2(y, x), got = flow_atan2(y, x);
    const double e = std::abs(got - want);
    if (e > worst) {
      worst = e;
      worst_y = y;
      worst_x = x;
    }
    ++n;
    EXPECT_LE(e, 4.5e-16) << "y " << y << " x " << x;  // 1 ulp of pi is 4.4e-16
  };
  for (int i = 0; i < 200000; ++i) {  // random directions and magnitudes 1e-3 .. 1e3
    const double a = ang(rng), s = std::pow(10.0, mag(rng));
    check(s * std::sin(a), s * std::cos(a) + 0.0);
  }
  // Ratios at and around the octant boundary (t = 1) and the reduction points t = 7/16, 11/16.
  for (const double t : {7.0 / 16.0, 11.0 / 16.0, 1.0, 0.5, 1e-300, 1e-8})
    for (int k = -4; k <= 4; ++k) {
      const double tt = t * (1.0 + k * 2.2e-16);
      for (const double sx : {1.0, -1.0})
        for (const double sy : {1.0, -1.0}) {
          check(sy * tt * 80.0, sx * 80.0);
          check(sy * 80.0, sx * tt * 80.0);
        }
    }
  // The axes: exact values.
  EXPECT_EQ(flow_atan2(0.0, 5.0), 0.0);
  EXPECT_EQ(flow_atan2(0.0, -5.0), std::atan2(0.0, -5.0));
  EXPECT_EQ(flow_atan2(-0.0, -5.0), std::atan2(-0.0, -5.0));
  EXPECT_EQ(flow_atan2(5.0, 0.0), std::atan2(5.0, 0.0));
  EXPECT_EQ(flow_atan2(-5.0, 0.0), std::atan2(-5.0, 0.0));
  EXPECT_EQ(flow_atan2(0.0, 0.0), 0.0);
  EXPECT_TRUE(std::signbit(flow_atan2(-0.0, 0.0)));
  std::printf("flow_atan2 vs std::atan2 over %ld points: max |difference| %.2e rad at (y, x) = (%.6g, %.6g) "
              "(tol 4.5e-16, 1 ulp of pi)\n",
              n, worst, worst_y, worst_x);
}

}  // namespace
}  // namespace rotorsim::rotor
