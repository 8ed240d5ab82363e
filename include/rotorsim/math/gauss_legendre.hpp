// Gauss–Legendre quadrature nodes and weights, n = 1..64, by Newton iteration on P_n (set-up use).
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <stdexcept>
#include <string>

namespace rotorsim::math {

struct GaussLegendreRule {
  Eigen::VectorXd nodes;    // ascending, in [a, b]
  Eigen::VectorXd weights;  // sum to b - a

  // Integral over [a, b] of f(x) (f: double -> double).
  template <class F>
  double integrate(F&& f) const {
    double s = 0.0;
    for (Eigen::Index i = 0; i < nodes.size(); ++i) s += weights(i) * f(nodes(i));
    return s;
  }
};

// Exact for polynomials of degree <= 2n - 1 on [a, b].
inline GaussLegendreRule gauss_legendre(int n, double a = -1.0, double b = 1.0) {
  if (n < 1 || n > 64) throw std::invalid_argument("gauss_legendre: n must be in 1..64, got " + std::to_string(n));
  GaussLegendreRule rule{Eigen::VectorXd(n), Eigen::VectorXd(n)};
  const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
  for (int i = 0; i < (n + 1) / 2; ++i) {
    // Tricomi's initial guess for the i-th root (descending), then Newton on the three-term recurrence.
    double x = std::cos(M_PI * (i + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      const double pn = (n == 1) ? x : p1;
      const double pn_1 = (n == 1) ? 1.0 : p0;
      dp = n * (x * pn - pn_1) / (x * x - 1.0);
      const double dx = pn / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    {  // refresh the derivative at the converged root for the weight
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = (n == 1) ? 1.0 : n * (x * p1 - p0) / (x * x - 1.0);
    }
    const double w = 2.0 / ((1.0 - x * x) * dp * dp);
    rule.nodes(i) = mid - half * x;
    rule.nodes(n - 1 - i) = mid + half * x;
    rule.weights(i) = rule.weights(n - 1 - i) = half * w;
  }
  if (n % 2 == 1) rule.nodes(n / 2) = mid;  // exact centre for odd n
  return rule;
}

}  // namespace rotorsim::math
