// The fundamental's least squares of the forced oscillation (analysis/oscillation_derivatives.hpp) against closed
// forms: a sampled periodic signal with harmonics over whole cycles, a lagged sinusoid; its bad input.
#include "rotorsim/analysis/oscillation_derivatives.hpp"

#include "rotorsim/core/errors.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rotorsim::analysis {
namespace {

TEST(FundamentalFit, RecoversTheMeanAndTheFundamentalOfASampledPeriodicSignalToRoundOff) {
  const double w = 2.0, period = 2.0 * M_PI / w;
  const int per_cycle = 71, cycles = 3;
  Eigen::Matrix<double, 6, 1> mean, P, Q;
  mean << 1.0, -2.0, 0.5, 0.0, 3.0, -0.25;
  P << 0.3, 1.0, -0.7, 2.0, 0.0, 0.01;
  Q << -0.2, 0.0, 0.4, -1.5, 0.9, 0.0;
  FundamentalFit fit(w);
  for (int n = 0; n < per_cycle * cycles; ++n) {
    const double t = 5.0 + n * period / per_cycle;  // any start: the fit's basis is sin, cos of w t itself
    // Harmonics 2 and 4 (the nonlinear terms, an N_b/rev load) are orthogonal to 1, sin, cos over whole cycles.
    const Eigen::Matrix<double, 6, 1> y = mean + P * std::sin(w * t) + Q * std::cos(w * t) +
                                          Eigen::Matrix<double, 6, 1>::Constant(0.8 * std::sin(2 * w * t + 0.3) + 0.5 * std::cos(4 * w * t));
    fit.add(t, y);
  }
  const FundamentalFit::Result r = fit.result();
  const double err = std::max({(r.in_phase - P).cwiseAbs().maxCoeff(), (r.quadrature - Q).cwiseAbs().maxCoeff(),
                               (r.mean - mean).cwiseAbs().maxCoeff()});
  std::printf("fundamental fit, 3 cycles of 71 samples with harmonics 2 and 4: max error of mean, P, Q %.2e (tol 1e-12)\n", err);
  EXPECT_LT(err, 1e-12);
  EXPECT_EQ(fit.samples(), per_cycle * cycles);
}

TEST(FundamentalFit, ALoadLaggingTheMotionByTauHasInPhaseDCosWTauAndQuadratureMinusDSinWTau) {
  const double w = 4.0, tau = 0.04, D = -11.0, period = 2.0 * M_PI / w;
  FundamentalFit fit(w);
  for (int n = 0; n < 2 * 500; ++n) {
    const double t = n * period / 500;
    fit.add(t, Eigen::Matrix<double, 6, 1>::Constant(D * std::sin(w * (t - tau))));
  }
  const FundamentalFit::Result r = fit.result();
  const double e_p = std::abs(r.in_phase(0) - D * std::cos(w * tau)), e_q = std::abs(r.quadrature(0) + D * std::sin(w * tau));
  std::printf("lagged load D sin(w (t - tau)), D %.1f, w %.1f rad/s, tau %.3f s: in phase %.6f (closed form %.6f), "
              "quadrature %.6f (%.6f); errors %.1e, %.1e (tol 1e-12)\n",
              D, w, tau, r.in_phase(0), D * std::cos(w * tau), r.quadrature(0), -D * std::sin(w * tau), e_p, e_q);
  EXPECT_LT(e_p, 1e-12);
  EXPECT_LT(e_q, 1e-12);
}

TEST(FundamentalFit, FewerThanThreeSamplesAreRefused) {
  FundamentalFit fit(1.0);
  fit.add(0.0, Eigen::Matrix<double, 6, 1>::Zero());
  fit.add(0.1, Eigen::Matrix<double, 6, 1>::Zero());
  EXPECT_THROW(fit.result(), InputError);
}

}  // namespace
}  // namespace rotorsim::analysis
