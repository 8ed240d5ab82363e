// Validation: uniform cantilever in flap and lag against the classical closed forms and the published
// rotating-beam table quoted in the blade-modes issue.
#include "blade_test_util.hpp"
#include "rotorsim/blade/modal_analysis.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace rotorsim::blade {
namespace {

using test::report;
using test::uniform_blade;

constexpr double kL = 4.91, kMass = 6.0, kEI = 1.0e5;
const double kScale = std::sqrt(kEI / (kMass * std::pow(kL, 4)));  // ω unit √(EI/(m L⁴))

TEST(BladeUniformValidation, NonrotatingCantileverMatchesBetaLSquared) {
  // (βL)² from cos βL cosh βL = −1.
  const double expected[] = {3.5160, 22.0345, 61.6972};
  const ModalAnalysis analysis(uniform_blade(0.0, kL, kMass, kEI, 44.4), 20);
  const ModeSet flap = analysis.solve(Dof::Flap, 0.0, 3, 44.4);
  for (int k = 0; k < 3; ++k) {
    const double got = flap.mode(k).frequency_rad_s / kScale;
    EXPECT_LT(report("nonrotating flap mode " + std::to_string(k + 1) + " (betaL)^2", got, expected[k], 5e-4), 5e-4);
  }
}

TEST(BladeUniformValidation, RotatingCantileverMatchesPublishedTable) {
  // Ω√(mL⁴/EI) = 0, 2, 4, 6 → first-mode ω√(mL⁴/EI); no root offset.
  const double speed[] = {0.0, 2.0, 4.0, 6.0};
  const double first[] = {3.5160, 4.1373, 5.5850, 7.3604};
  const ModalAnalysis analysis(uniform_blade(0.0, kL, kMass, kEI, 44.4), 20);
  for (int i = 0; i < 4; ++i) {
    const ModeSet flap = analysis.solve(Dof::Flap, speed[i] * kScale, 2, 44.4);
    const double got = flap.mode(0).frequency_rad_s / kScale;
    EXPECT_LT(report("rotating flap mode 1 at speed " + std::to_string(static_cast<int>(speed[i])), got, first[i], 2e-3),
              2e-3);
    if (speed[i] == 4.0) {
      const double got2 = flap.mode(1).frequency_rad_s / kScale;
      EXPECT_LT(report("rotating flap mode 2 at speed 4", got2, 24.2733, 5e-3), 5e-3);
    }
  }
}

TEST(BladeUniformValidation, LagFrequencySquaredIsFlapMinusOmegaSquared) {
  // Same beam in lag: the in-plane centrifugal softening lowers every ω² by exactly Ω² (zero offset). The
  // eigen solver's rounding bounds the check: |δλ| <= c ε λ_max with λ_max the largest Ritz eigenvalue.
  const int n = 20;
  const ModalAnalysis analysis(uniform_blade(0.0, kL, kMass, kEI, 44.4), n);
  for (double speed : {2.0, 4.0, 6.0}) {
    const double omega = speed * kScale;
    const ModeSet flap = analysis.solve(Dof::Flap, omega, n, 44.4);
    const ModeSet lag = analysis.solve(Dof::Lag, omega, 6, 44.4);
    const double lambda_max = std::pow(flap.mode(n - 1).frequency_rad_s, 2);
    const double bound = 100.0 * 2.220446e-16 * lambda_max;
    double worst = 0.0;
    for (int k = 0; k < 6; ++k) {
      const double wf = flap.mode(k).frequency_rad_s, wl = lag.mode(k).frequency_rad_s;
      worst = std::max(worst, std::abs(wl * wl - (wf * wf - omega * omega)));
    }
    std::printf("  speed %.0f: max over 6 modes |w_lag^2 - (w_flap^2 - Omega^2)| = %.2e rad^2/s^2"
                " (Omega^2 = %.3g; tol 100 eps lambda_max = %.2e)\n", speed, worst, omega * omega, bound);
    EXPECT_LT(worst, bound);
    EXPECT_LT(bound, 1e-3 * omega * omega);  // the check still resolves the Ω² shift itself
  }
}

TEST(BladeUniformValidation, RootOffsetStiffensFlapAsTheTensionPredicts) {
  // With e > 0 the tension grows by Ω² e ∫m: frequencies must rise with e at fixed span (sign check of the
  // root-offset term), and the first rotating flap frequency of a uniform beam with e·R = 0.1 L exceeds
  // the e = 0 value.
  const double omega = 4.0 * kScale;
  const ModalAnalysis a0(uniform_blade(0.0, kL, kMass, kEI, 44.4), 20);
  const ModalAnalysis a1(uniform_blade(0.1 * kL, kL, kMass, kEI, 44.4), 20);
  const double w0 = a0.solve(Dof::Flap, omega, 1, 44.4).mode(0).frequency_rad_s / kScale;
  const double w1 = a1.solve(Dof::Flap, omega, 1, 44.4).mode(0).frequency_rad_s / kScale;
  std::printf("  first flap at speed 4: e = 0 -> %.5f, e = 0.1 L -> %.5f (must increase)\n", w0, w1);
  EXPECT_GT(w1, w0 * 1.01);
}

}  // namespace
}  // namespace rotorsim::blade
