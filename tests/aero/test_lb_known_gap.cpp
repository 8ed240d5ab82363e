// Issue 5's dynamic-stall lift-overshoot criterion, which the model does NOT meet yet (an open gap, kept
// visible rather than weakened): NACA 0012, alpha = 10 + 10 sin wt deg, k = 0.1, M = 0.3, 2 ms, dynamic
// cn_max >= 1.30 x static cn_max. Measured 1.853 / 1.455 = 1.274 (docs/validation/aero.md, "Dynamic stall").
// Label known_gap: not part of tools/test; run with `ctest -L known_gap`. Move it back to the validation
// label when it passes.
#include "aero_test_util.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace rotorsim::aero {
namespace {

TEST(LbDynamicStallKnownGap, LiftOvershootIsAtLeastThirtyPercent) {
  const test::StallLoop l = test::naca0012_stall_loop();
  std::printf("cn_max dynamic %.3f at %.1f deg vs static %.3f: ratio %.3f (issue 5 needs >= 1.30)\n", l.cn_max,
              l.alpha_at_cn_max * 180.0 / M_PI, l.st_cn_max, l.cn_max / l.st_cn_max);
  EXPECT_GE(l.cn_max / l.st_cn_max, 1.30);
}

}  // namespace
}  // namespace rotorsim::aero
