// Finite-difference stencils of paper eqs 75–76 (as corrected in DESIGN.md) and plain backward
// differences: exact on polynomials of their order, observed order of accuracy on sin t.
#include "rotorsim/math/stencils.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace rotorsim::math;

namespace {
// First derivative at t by eq 75, from samples of w.
template <class W>
double eq75_at(W&& w, double t, double dt) {
  return ddt_eq75(w(t + dt), w(t), w(t - dt), w(t - 2 * dt), w(t - 3 * dt), dt);
}
// Second derivative at t by eq 76 fed with midpoint first derivatives of w.
template <class W>
double eq76_at(W&& w, double t, double dt) {
  auto wd = [&](double tc) { return ddt_midpoint(w(tc + 0.5 * dt), w(tc - 0.5 * dt), dt); };
  return d2dt2_eq76(wd(t + 0.5 * dt), wd(t - 0.5 * dt), wd(t - 1.5 * dt), wd(t - 2.5 * dt), dt);
}
double observed_order(double e_coarse, double e_fine) { return std::log2(e_coarse / e_fine); }
}  // namespace

TEST(Stencils, Eq75IsExactOnQuadratics) {
  const double t = 0.37, dt = 0.01;
  auto w = [](double x) { return 2.0 - 3.0 * x + 5.0 * x * x; };
  const double exact = -3.0 + 10.0 * t;
  const double e = std::abs(eq75_at(w, t, dt) - exact);
  std::printf("eq 75 on 2-3t+5t^2 at t=%.2f: %.15f vs %.15f, err %.2e (tol 1e-10)\n", t, eq75_at(w, t, dt), exact, e);
  EXPECT_LT(e, 1e-10);
  EXPECT_DOUBLE_EQ(ddt_eq75(1, 1, 1, 1, 1, dt), 0.0);
}

TEST(Stencils, Eq75CoefficientsAreTheBdf2AverageDerivedByHand) {
  // The coefficients the code applies, read off one sample at a time (unit impulse x 8 dt), against the
  // stencil derived by hand from DESIGN.md's reading of eq 75: the weighted mean of second-order backward
  // differences, BDF2(t_k) = (3 w_k - 4 w_{k-1} + w_{k-2}) / (2 dt), at t + dt, t and t - dt:
  //   1/4 BDF2(t+dt) + 1/2 BDF2(t) + 1/4 BDF2(t-dt)
  //   = [3/8, -4/8 + 6/8, 1/8 - 8/8 + 3/8, 2/8 - 4/8, 1/8] on [w+1, w0, w-1, w-2, w-3]
  //   = [3, 2, -4, -2, 1] / 8.
  // The paper as printed (OCR) ends in -w(t-3dt): its last coefficient -1/8 would fail here.
  const double dt = 0.004;
  const double hand[5] = {3.0 / 8, 2.0 / 8, -4.0 / 8, -2.0 / 8, 1.0 / 8};
  double worst = 0.0;
  for (int k = 0; k < 5; ++k) {
    double w[5] = {0, 0, 0, 0, 0};
    w[k] = 1.0;
    const double coefficient = ddt_eq75(w[0], w[1], w[2], w[3], w[4], dt) * dt;
    std::printf("eq 75 coefficient of w(t%+ddt): %+.6f (hand %+.6f)\n", 1 - k, coefficient, hand[k]);
    worst = std::max(worst, std::abs(coefficient - hand[k]));
  }
  std::printf("eq 75 coefficients against the hand BDF2 average: worst %.1e (round-off, tol 1e-15)\n", worst);
  EXPECT_LT(worst, 1e-15);
}

TEST(Stencils, Eq76IsExactOnCubics) {
  const double t = 0.5, dt = 0.02;
  auto w = [](double x) { return 1.0 + x - 2.0 * x * x + 0.5 * x * x * x; };
  const double exact = -4.0 + 3.0 * t;
  // Midpoint first derivatives are exact at the half-step for quadratics, O(dt^2) for cubics; eq 76 on
  // exact half-step derivatives of a cubic is exact (its moments 0, 4, 0 reproduce quadratics in wd).
  auto wd_exact = [](double x) { return 1.0 - 4.0 * x + 1.5 * x * x; };
  const double d2 = d2dt2_eq76(wd_exact(t + 0.5 * dt), wd_exact(t - 0.5 * dt), wd_exact(t - 1.5 * dt),
                               wd_exact(t - 2.5 * dt), dt);
  const double e = std::abs(d2 - exact);
  std::printf("eq 76 on exact wd of a cubic: %.12f vs %.12f, err %.2e (tol 1e-9)\n", d2, exact, e);
  EXPECT_LT(e, 1e-9);
  // Midpoint derivatives of a cubic carry a constant O(dt^2) offset, which eq 76 (coefficients sum 0) cancels.
  const double em = std::abs(eq76_at(w, t, dt) - exact);
  std::printf("eq 76 + midpoint on the cubic: err %.2e (tol 1e-8)\n", em);
  EXPECT_LT(em, 1e-8);
  // Quadratic w through midpoint derivatives: exact.
  auto q = [](double x) { return 3.0 * x * x - x; };
  const double eq = std::abs(eq76_at(q, t, dt) - 6.0);
  std::printf("eq 76 + midpoint on 3t^2-t: err %.2e (tol 1e-8)\n", eq);
  EXPECT_LT(eq, 1e-8);
}

TEST(Stencils, BackwardDifferencesExactOnTheirOrder) {
  const double t = 1.2, dt = 0.05;
  auto lin = [](double x) { return 4.0 - 2.5 * x; };
  auto quad = [](double x) { return 1.0 + 2.0 * x + 3.0 * x * x; };
  auto cub = [](double x) { return x * x * x - x; };
  const double e1 = std::abs(ddt_backward1(lin(t), lin(t - dt), dt) + 2.5);
  const double e2 = std::abs(ddt_backward2(quad(t), quad(t - dt), quad(t - 2 * dt), dt) - (2.0 + 6.0 * t));
  const double e3 = std::abs(d2dt2_backward1(quad(t), quad(t - dt), quad(t - 2 * dt), dt) - 6.0);
  const double e4 = std::abs(d2dt2_backward2(cub(t), cub(t - dt), cub(t - 2 * dt), cub(t - 3 * dt), dt) - 6.0 * t);
  std::printf("backward: 1st-order d/dt on linear %.1e, BDF2 on quadratic %.1e, d2 1st-order on quadratic %.1e, "
              "d2 2nd-order on cubic %.1e (tol 1e-9)\n", e1, e2, e3, e4);
  EXPECT_LT(std::max({e1, e2, e3, e4}), 1e-9);
}

TEST(Stencils, ObservedOrderOfAccuracyOnSine) {
  struct Case { const char* name; double expected_order; double (*err)(double); };
  auto err75 = [](double dt) { return std::abs(eq75_at([](double x) { return std::sin(x); }, 0.8, dt) - std::cos(0.8)); };
  auto err76 = [](double dt) { return std::abs(eq76_at([](double x) { return std::sin(x); }, 0.8, dt) + std::sin(0.8)); };
  auto errb1 = [](double dt) { return std::abs(ddt_backward1(std::sin(0.8), std::sin(0.8 - dt), dt) - std::cos(0.8)); };
  auto errb2 = [](double dt) {
    return std::abs(ddt_backward2(std::sin(0.8), std::sin(0.8 - dt), std::sin(0.8 - 2 * dt), dt) - std::cos(0.8));
  };
  auto errd2 = [](double dt) {
    return std::abs(d2dt2_backward2(std::sin(0.8), std::sin(0.8 - dt), std::sin(0.8 - 2 * dt), std::sin(0.8 - 3 * dt), dt) +
                    std::sin(0.8));
  };
  const Case cases[] = {{"eq 75", 2, err75}, {"eq 76", 2, err76}, {"backward1", 1, errb1},
                        {"BDF2", 2, errb2}, {"d2 backward2", 2, errd2}};
  for (const auto& c : cases) {
    const double e1 = c.err(0.02), e2 = c.err(0.01);
    const double p = observed_order(e1, e2);
    std::printf("%-13s on sin t: err(0.02)=%.3e err(0.01)=%.3e observed order %.3f (expected %.0f +- 0.1)\n", c.name,
                e1, e2, p, c.expected_order);
    EXPECT_NEAR(p, c.expected_order, 0.1) << c.name;
  }
}
