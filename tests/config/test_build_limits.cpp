// The panel-build guard (config/build_limits.hpp): the estimate against hand counts and the build the issue
// measured, the refusal above the limit, the explicit allowance, and std::bad_alloc turned into a located error.
#include "rotorsim/config/build_limits.hpp"
#include "rotorsim/core/errors.hpp"

#include "input_error_of.hpp"

#include <Eigen/LU>
#include <gtest/gtest.h>

#include <chrono>

#include <cstdio>
#include <new>
#include <string>

using namespace rotorsim::config;

TEST(BuildLimits, NeumannEstimateMatchesTheMeasured19800PanelBuild) {
  // Hand count: the N x N influence matrix and the LU's copy, 2 x 8 N^2 bytes, plus 256 bytes per panel:
  // N = 19 800 -> 6.2726e9 + 5.07e6 = 6.2777e9 B. Issue 18 measured 6.2 GB resident for that build.
  const PanelBuildSize s = estimate_panel_build(19800, true, 0, 0);
  const double hand = 16.0 * 19800.0 * 19800.0 + 256.0 * 19800.0;
  std::printf("neumann 19 800 panels: estimate %.4g B, hand count %.4g B, measured 6.2e9 B\n", s.bytes, hand);
  EXPECT_DOUBLE_EQ(s.bytes, hand);
  EXPECT_NEAR(s.bytes, 6.2e9, 0.1e9);  // the measurement is given to 2 digits
  EXPECT_DOUBLE_EQ(s.lu_flop, 2.0 / 3.0 * 19800.0 * 19800.0 * 19800.0);
}

TEST(BuildLimits, OperatorEstimateCountsTheKeptTables) {
  // 200 x 3600 nodes, 181 skews, 1 000 direct panels: kept 8 (18 + 3 x 181) B per node = 3.231e9 B, onset and
  // strengths 2 x 8 x 1000 x 187 = 2.99e6 B, thread rows 64 x 24 x 1000 = 1.54e6 B, panels 2.56e5 B.
  const PanelBuildSize s = estimate_panel_build(1000, false, 720000, 181);
  const double hand = 8.0 * 720000.0 * (18.0 + 3.0 * 181.0) + 2.0 * 8.0 * 1000.0 * 187.0 + 64.0 * 24.0 * 1000.0 + 256.0 * 1000.0;
  std::printf("operator 720 000 nodes x 181 skews: estimate %.4g B, hand count %.4g B\n", s.bytes, hand);
  EXPECT_DOUBLE_EQ(s.bytes, hand);
}

TEST(BuildLimits, RefusesAboveTheLimitUnlessAllowedAndNamesAnOutOfMemory) {
  set_allow_large_builds(false);
  const PanelBuildSize big = estimate_panel_build(19800, true, 0, 0);
  bool ran = false;
  const std::string refused = rotorsim::test::input_error_message([&] { guarded_panel_build("mesh.obj", big, [&] { ran = true; }); });
  EXPECT_FALSE(ran);
  EXPECT_NE(refused.find("mesh.obj: expected a panel build of at most 2 GB"), std::string::npos) << refused;
  EXPECT_NE(refused.find("got 19800 panels, neumann needing about 6.28 GB"), std::string::npos) << refused;
  // Allowed: it runs; a bad_alloc inside becomes an InputError with what and how big.
  set_allow_large_builds(true);
  const std::string oom = rotorsim::test::input_error_message(
      [&] { guarded_panel_build("mesh.obj", big, [&] { throw std::bad_alloc(); }); });
  EXPECT_EQ(oom, "mesh.obj: out of memory while building 19800 panels, neumann (estimated 6.28 GB); use a coarser mesh "
                 "or evaluation grid, or method direct");
  set_allow_large_builds(false);
  // A small build runs without a word.
  ran = false;
  guarded_panel_build("small", estimate_panel_build(900, true, 0, 0), [&] { ran = true; });
  EXPECT_TRUE(ran);
}

// Issue 18: a long build says how long before it starts. The LU (one Eigen call, no progress of its own) is
// estimated from a small LU timed at that moment; checked against a larger LU timed here (a second measurement
// of the same machine at the same time: within a factor of 8 either way, the spread cache effects and load give).
TEST(BuildLimits, ALargeNeumannBuildEstimatesItsLuTimeBeforeItStarts) {
  const double rate = measured_lu_flop_rate();
  const int n = 1024;
  Eigen::MatrixXd A = Eigen::MatrixXd::Random(n, n);
  A.diagonal().array() += n;
  const auto t0 = std::chrono::steady_clock::now();
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(A);
  const double measured_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double predicted_s = 2.0 / 3.0 * n * n * n / rate;
  std::printf("small-LU rate %.2f GFLOP/s; a %d x %d LU: predicted %.3f s, measured %.3f s (ratio %.2f, tolerance 1/8..8)\n",
              rate / 1e9, n, n, predicted_s, measured_s, predicted_s / measured_s);
  EXPECT_GT(lu.matrixLU()(0, 0), 0.0);
  EXPECT_GT(predicted_s / measured_s, 1.0 / 8.0);
  EXPECT_LT(predicted_s / measured_s, 8.0);

  testing::internal::CaptureStderr();
  bool ran = false;
  guarded_panel_build("big.obj", estimate_panel_build(3000, true, 0, 0), [&] { ran = true; });
  const std::string said = testing::internal::GetCapturedStderr();
  std::printf("%s", said.c_str());
  EXPECT_TRUE(ran);
  EXPECT_NE(said.find("big.obj: building 3000 panels, neumann: about 0.14 GB"), std::string::npos) << said;
  EXPECT_NE(said.find(", LU 1.8e+10 flop: about "), std::string::npos) << said;
  EXPECT_NE(said.find(" s at the "), std::string::npos) << said;
  EXPECT_NE(said.find("big.obj: built in "), std::string::npos) << said;
}
