// Harmonic analysis of a revolution of samples (math/harmonics.hpp) against series built from known
// coefficients: recovered to round-off on the non-uniform azimuths of fixed-step frames; the vibratory part
// keeps exactly the k = m N_b harmonics.
#include "rotorsim/math/harmonics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

namespace {

constexpr double kPi = 3.14159265358979323846;

// x(psi) = 3 + sum_k A_k cos(k psi - phi_k) with A_k = 1/k, phi_k = 0.3 k - 1 (wrapped), k = 1..8.
double series(double psi, int k_max) {
  double x = 3.0;
  for (int k = 1; k <= k_max; ++k) x += (1.0 / k) * std::cos(k * psi - (0.3 * k - 1.0));
  return x;
}

TEST(Harmonics, KnownCoefficientsRecoveredFromOneRevolutionOfFrames) {
  // 70.75 frames per revolution (Bo105 at 2 ms): 71 samples from psi = 0.4 rad, not uniform over 2 pi.
  const double dpsi = 2.0 * kPi / 70.75;
  std::vector<double> psi, x;
  for (int n = 0; n < 71; ++n) {
    psi.push_back(0.4 + n * dpsi);
    x.push_back(series(psi.back(), 8));
  }
  const rotorsim::math::HarmonicFit f = rotorsim::math::fit_harmonics(psi, x, 8);
  double worst = std::abs(f.mean - 3.0);
  for (int k = 1; k <= 8; ++k) {
    worst = std::max(worst, std::abs(f.amplitude[k - 1] - 1.0 / k));
    const double dphi = std::remainder(f.phase_rad[k - 1] - (0.3 * k - 1.0), 2.0 * kPi);
    worst = std::max(worst, std::abs(dphi));
  }
  std::printf("8 harmonics + mean from 71 frames: worst error in mean, amplitudes and phases %.1e (tol 1e-11, round-off)\n", worst);
  EXPECT_LT(worst, 1e-11);
  // Vibratory part of a 4-bladed rotor: 4P and 8P only.
  for (const double p : {0.0, 0.7, 2.5}) {
    const double expected = 0.25 * std::cos(4 * p - 0.2) + 0.125 * std::cos(8 * p - 1.4);
    EXPECT_NEAR(f.vibratory(p, 4), expected, 1e-11);
    EXPECT_NEAR(f.value(p), series(p, 8), 1e-11);
  }
  EXPECT_THROW(rotorsim::math::fit_harmonics({0.0, 1.0}, {1.0, 2.0}, 8), std::invalid_argument);
}

}  // namespace
