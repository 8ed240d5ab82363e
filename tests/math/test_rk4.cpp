// Fixed-step RK4: observed fourth order on a linear ODE with a known solution; no allocation per step.
#include "rotorsim/math/rk4.hpp"

#include "alloc_counter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using rotorsim::math::Rk4;

namespace {
// Damped oscillator x'' + 2 z w x' + w^2 x = 0 as a first-order system; exact solution in closed form.
constexpr double kW = 3.0, kZ = 0.1;
struct Oscillator {
  template <class V>
  void operator()(double, const V& x, V& xdot) const {
    xdot(0) = x(1);
    xdot(1) = -kW * kW * x(0) - 2 * kZ * kW * x(1);
  }
};
double exact_x(double t) {  // x(0) = 1, x'(0) = 0
  const double wd = kW * std::sqrt(1 - kZ * kZ);
  return std::exp(-kZ * kW * t) * (std::cos(wd * t) + kZ * kW / wd * std::sin(wd * t));
}
// Largest |x - x_exact| over the trajectory (a single end point could sit near a zero of the error).
template <class V>
double error_at_T(double h, double T) {
  Rk4<V> rk(2);
  V x(2);
  x << 1.0, 0.0;
  const int n = static_cast<int>(std::lround(T / h));
  double worst = 0.0;
  for (int i = 0; i < n; ++i) {
    rk.step(Oscillator{}, i * h, h, x);
    worst = std::max(worst, std::abs(x(0) - exact_x((i + 1) * h)));
  }
  return worst;
}
}  // namespace

TEST(Rk4, ObservedFourthOrderOnDampedOscillator) {
  const double T = 2.0;
  const double e1 = error_at_T<Eigen::VectorXd>(0.02, T);
  const double e2 = error_at_T<Eigen::VectorXd>(0.01, T);
  const double e3 = error_at_T<Eigen::VectorXd>(0.005, T);
  const double p1 = std::log2(e1 / e2), p2 = std::log2(e2 / e3);
  std::printf("RK4 damped oscillator, max error over [0,2]: %.3e, %.3e, %.3e; observed order %.3f, %.3f (expected 4 +- 0.15)\n",
              e1, e2, e3, p1, p2);
  EXPECT_NEAR(p1, 4.0, 0.15);
  EXPECT_NEAR(p2, 4.0, 0.15);
}

TEST(Rk4, FixedSizeAndDynamicGiveIdenticalBits) {
  const double a = error_at_T<Eigen::VectorXd>(0.01, 1.0);
  const double b = error_at_T<Eigen::Vector2d>(0.01, 1.0);
  std::printf("RK4 VectorXd vs Vector2d error: %.17g vs %.17g\n", a, b);
  EXPECT_EQ(a, b);
}

TEST(Rk4, StepAllocatesNothing) {
  Rk4<Eigen::VectorXd> rk(2);
  Eigen::VectorXd x(2);
  x << 1.0, 0.0;
  rotorsim::test::AllocationCounter counter;
  for (int i = 0; i < 1000; ++i) rk.step(Oscillator{}, i * 0.002, 0.002, x);
  std::printf("allocations in 1000 RK4 steps on VectorXd: %zu (expected 0)\n", counter.count());
  EXPECT_EQ(counter.count(), 0u);
}
