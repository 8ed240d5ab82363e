// Wall-clock checks of the Leishman-Beddoes step (label timing, run serially), as ratios with headroom:
// - the batched step against the one-element step over the same history (its reason to exist), and
// - the cost of stepping a Bo105's 4 x 20 elements against the 2 ms frame it must fit in.
// Absolute times are printed for the record, not asserted (they depend on the machine).
#include "aero_test_util.hpp"

#include "rotorsim/aero/lb_batch.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

namespace rotorsim::aero {
namespace {

constexpr int kElements = 80;  // 4 blades x 20 elements
constexpr int kSteps = 71;     // the bench's history: a little over one revolution at 2 ms
constexpr double kDt = 0.002;

// bench_aero.cpp's dynamic-stall history: every element stalls once per cycle.
LbInput history_input(int k, int e) {
  const double psi = 0.0889 * k + 0.01 * e;
  return {0.17 + 0.17 * std::sin(psi), 0.17 * 44.4 * std::cos(psi), 0.2 + 0.006 * e, 60.0 + 2.5 * e, 0.27, kDt};
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

TEST(LbTiming, BatchedStepIsFasterThanOneElementAtATimeAndFitsTheFrame) {
  const LbModel m = test::load_model("naca23012_lb.yaml", {LbMode::Full, true});
  std::vector<double> soa(static_cast<std::size_t>(5 * kElements * kSteps));  // field j of step k at [(5k + j) n]
  for (int k = 0; k < kSteps; ++k)
    for (int e = 0; e < kElements; ++e) {
      const LbInput x = history_input(k, e);
      const double f[5] = {x.alpha_rad, x.pitch_rate_rad_s, x.mach, x.speed_m_s, x.chord_m};
      for (int j = 0; j < 5; ++j) soa[static_cast<std::size_t>((5 * k + j) * kElements + e)] = f[j];
    }
  std::vector<LbState> s(kElements);
  LbBatch b(m, kElements);
  for (int e = 0; e < kElements; ++e) {
    s[static_cast<std::size_t>(e)] = lb_steady_state(m, history_input(0, e));
    b.set_steady(static_cast<std::size_t>(e), history_input(0, e));
  }
  std::vector<double> out(7 * kElements);
  const auto col = [&](int j) { return &out[static_cast<std::size_t>(j * kElements)]; };
  const LbBatchOutput o{col(0), col(1), col(2), col(3), col(4), col(5), col(6)};
  constexpr int kRevs = 4, kRepeats = 9;
  double scalar_best = 1e30, batch_best = 1e30, sink = 0.0;
  for (int r = 0; r < kRepeats; ++r) {  // alternated, best of each: the least disturbed run
    auto t0 = std::chrono::steady_clock::now();
    for (int rev = 0; rev < kRevs; ++rev)
      for (int k = 0; k < kSteps; ++k) {
        const double* row = &soa[static_cast<std::size_t>(5 * k * kElements)];
        for (int e = 0; e < kElements; ++e)
          sink += lb_step(m, s[static_cast<std::size_t>(e)],
                          {row[e], row[kElements + e], row[2 * kElements + e], row[3 * kElements + e],
                           row[4 * kElements + e], kDt}).cn;
      }
    scalar_best = std::min(scalar_best, seconds_since(t0));
    t0 = std::chrono::steady_clock::now();
    for (int rev = 0; rev < kRevs; ++rev)
      for (int k = 0; k < kSteps; ++k) {
        const double* row = &soa[static_cast<std::size_t>(5 * k * kElements)];
        b.step({row, row + kElements, row + 2 * kElements, row + 3 * kElements, row + 4 * kElements}, kDt, o);
        sink += out[0];
      }
    batch_best = std::min(batch_best, seconds_since(t0));
  }
  const double per_step = 1.0 / (kRevs * kSteps);
  const double scalar_ns = scalar_best * per_step / kElements * 1e9, batch_ns = batch_best * per_step / kElements * 1e9;
  const double ratio = batch_best / scalar_best;
  const double frame_ratio = batch_best * per_step / kDt;  // wall time of one step of all 80 / simulated 2 ms
  std::printf("L-B full, NACA 23012, %d elements, dynamic-stall history, best of %d: lb_step %.0f ns/element, "
              "LbBatch (%s) %.0f ns/element (not asserted)\n",
              kElements, kRepeats, scalar_ns, b.path() == LbBatchPath::Avx2 ? "avx2" : "portable", batch_ns);
  std::printf("batch / one-at-a-time: %.2f (threshold 0.75; measured 0.40 with AVX2, 0.61 SSE2 on the project "
              "machine)\n", ratio);
  std::printf("one step of all %d elements / 2 ms frame: %.4f (threshold 0.05: the aerodynamics keep under 5 %% "
              "of the frame)\n", kElements, frame_ratio);
  EXPECT_TRUE(std::isfinite(sink));
  EXPECT_LT(ratio, 0.75);
  EXPECT_LT(frame_ratio, 0.05);
}

}  // namespace
}  // namespace rotorsim::aero
