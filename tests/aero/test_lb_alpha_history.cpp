// LbBatch::shift_alpha_history (lb_batch.hpp): adding an angle change to the stored angle of the last step takes
// that change out of the next step's alpha rate, so the impulsive (non-circulatory) alpha load does not see it,
// while the circulatory load sees the whole angle. Independent truth (L-B 1989's attached model, flat plate):
// from a steady state at alpha_0, a step to alpha_1 whose change is shifted into the history has K_a = 0, so the
// impulsive alpha part stays at its steady value 0 (at constant alpha it decays to 0); without the shift the
// impulsive part of the same step is not zero; the circulatory part is the unshifted batch's.
#include "aero_test_util.hpp"

#include "rotorsim/aero/lb_batch.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

namespace rotorsim::aero {
namespace {

TEST(LbAlphaHistory, ShiftedChangeLeavesTheImpulsiveLoadOutAndTheCirculatoryLoadWhole) {
  const LbModel model = test::flat_plate_model(IndicialForm::Compressible, LbMode::AttachedOnly);
  constexpr std::size_t n = 3;
  const double alpha0 = 0.02, dt = 0.002;
  const std::vector<double> mach(n, 0.4), speed(n, 136.0), chord(n, 0.27), rate(n, 0.0);
  const std::vector<double> alpha_start(n, alpha0), alpha_end = {0.03, 0.05, 0.01};
  std::vector<double> shift(n);
  for (std::size_t i = 0; i < n; ++i) shift[i] = alpha_end[i] - alpha0;
  std::vector<double> o(7 * n);
  const LbBatchOutput out{o.data(), o.data() + n, o.data() + 2 * n, o.data() + 3 * n, o.data() + 4 * n,
                          o.data() + 5 * n, o.data() + 6 * n};
  auto settle = [&](LbBatch& b) {  // 400 steps at alpha_0: every lag at its steady value
    for (int k = 0; k < 400; ++k) b.step({alpha_start.data(), rate.data(), mach.data(), speed.data(), chord.data()}, dt, out);
  };
  LbBatch shifted(model, n), plain(model, n);
  settle(shifted);
  settle(plain);
  shifted.shift_alpha_history(shift.data());
  shifted.step({alpha_end.data(), rate.data(), mach.data(), speed.data(), chord.data()}, dt, out);
  const std::vector<double> cn_imp_shifted(o.begin() + 6 * n, o.end()), cn_circ_shifted(o.begin() + 5 * n, o.begin() + 6 * n);
  plain.step({alpha_end.data(), rate.data(), mach.data(), speed.data(), chord.data()}, dt, out);
  const std::vector<double> cn_imp_plain(o.begin() + 6 * n, o.end()), cn_circ_plain(o.begin() + 5 * n, o.begin() + 6 * n);
  for (std::size_t i = 0; i < n; ++i) {
    // The circulatory part (with this model's shed-wake lags, formed from the three-quarter-chord angle's own
    // history, which the shift leaves alone) is the same bit for bit: it sees the whole change.
    std::printf("element %zu: impulsive cn shifted %.3e (expected 0, tolerance 1e-12), plain %.3e; circulatory "
                "shifted %.9f plain %.9f (expected equal)\n",
                i, cn_imp_shifted[i], cn_imp_plain[i], cn_circ_shifted[i], cn_circ_plain[i]);
    EXPECT_NEAR(cn_imp_shifted[i], 0.0, 1e-12);
    EXPECT_EQ(cn_circ_shifted[i], cn_circ_plain[i]);
    EXPECT_GT(std::abs(cn_imp_plain[i]), 1e-3);  // the step's rate (up to 10 rad/s) does drive it unshifted
  }
}

}  // namespace
}  // namespace rotorsim::aero
