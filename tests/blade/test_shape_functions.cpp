// Unit: the assumed functions meet their root conditions, their derivatives are consistent (finite
// differences), the uniform-stiffness family is the integrated Legendre polynomials, and the
// flexibility weighting makes S·w'' polynomial across stiffness steps.
#include "alloc_counter.hpp"
#include "rotorsim/blade/shape_functions.hpp"

#include "rotorsim/math/gauss_legendre.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

namespace rotorsim::blade {
namespace {

constexpr int kN = 24;
using Values = std::array<double, kMaxAssumedFunctions>;

struct Eval {
  Values v{}, d1{}, d2{};
};
// Uniform stiffness on a unit span unless a table is given.
const std::vector<double> kUniformR{0.0, 1.0}, kUniformS{1.0, 1.0};
// A stepped, kinked table on r ∈ [0.4, 2.4]: S drops 15× over 1 mm at r = 1.0, then varies linearly.
const std::vector<double> kStepR{0.4, 1.0, 1.001, 2.4}, kStepS{4.0e4, 4.0e4, 6.0e5, 3.0e5};

Eval eval(BasisKind kind, double xi, const std::vector<double>& r = kUniformR, const std::vector<double>& S = kUniformS) {
  const AssumedFunctions f(kind, kN, r, S);
  Eval e;
  f.evaluate(xi, e.v.data(), e.d1.data(), e.d2.data());
  return e;
}

TEST(BladeShapeFunctions, RootConditionsHoldExactly) {
  const Eval c = eval(BasisKind::BendingClamped, 0.0);
  const Eval h = eval(BasisKind::BendingHinged, 0.0);
  const Eval t = eval(BasisKind::TorsionFixed, 0.0);
  for (int k = 0; k < kN; ++k) {
    EXPECT_EQ(c.v[k], 0.0);
    EXPECT_EQ(c.d1[k], 0.0);
    EXPECT_EQ(h.v[k], 0.0);
    EXPECT_EQ(t.v[k], 0.0);
  }
  EXPECT_EQ(h.d1[0], 1.0);  // the rigid hinge rotation keeps its slope
  const Eval f = eval(BasisKind::TorsionFree, 0.0);
  EXPECT_EQ(f.v[0], 1.0);   // the rigid pitch rotation on the control spring
}

TEST(BladeShapeFunctions, DerivativesAgreeWithFiniteDifferences) {
  const double h = 1e-5;
  for (int table = 0; table < 2; ++table)
    for (BasisKind kind : {BasisKind::BendingClamped, BasisKind::BendingHinged, BasisKind::TorsionFixed,
                           BasisKind::TorsionFree}) {
      const std::vector<double>& r = table ? kStepR : kUniformR;
      const std::vector<double>& S = table ? kStepS : kUniformS;
      // Points inside the pieces (away from the kinks at ξ = 0.3 and 0.3005 of the stepped table).
      for (double xi : {0.13, 0.5, 0.77, 0.97}) {
        const Eval mid = eval(kind, xi, r, S), lo = eval(kind, xi - h, r, S), hi = eval(kind, xi + h, r, S);
        for (int k = 0; k < kN; ++k) {
          const double fd1 = (hi.v[k] - lo.v[k]) / (2 * h), fd2 = (hi.d1[k] - lo.d1[k]) / (2 * h);
          EXPECT_NEAR(mid.d1[k], fd1, 1e-6 * (1.0 + std::abs(fd1))) << "k=" << k << " xi=" << xi;
          EXPECT_NEAR(mid.d2[k], fd2, 1e-5 * (1.0 + std::abs(fd2))) << "k=" << k << " xi=" << xi;
        }
      }
    }
}

TEST(BladeShapeFunctions, StiffnessTimesCurvatureIsPolynomialAcrossASteppedTable) {
  // S(ξ) w_k''(ξ) = S₀ P_k(2ξ−1) everywhere, and w, w' are continuous through the 15× stiffness step.
  const AssumedFunctions f(BasisKind::BendingClamped, kN, kStepR, kStepS);
  const double L = kStepR.back() - kStepR.front();
  for (double r : {0.5, 0.9999, 1.0005, 1.7, 2.4}) {
    const double xi = (r - kStepR.front()) / L;
    Eval e;
    f.evaluate(xi, e.v.data(), e.d1.data(), e.d2.data());
    std::size_t i = 0;
    while (i + 2 < kStepR.size() && r > kStepR[i + 1]) ++i;
    const double S = kStepS[i] + (kStepS[i + 1] - kStepS[i]) * (r - kStepR[i]) / (kStepR[i + 1] - kStepR[i]);
    const double t = 2 * xi - 1;
    EXPECT_NEAR(S * e.d2[2] / kStepS.front(), 0.5 * (3 * t * t - 1), 1e-12) << "r=" << r;
  }
  const double xk = (1.0 - kStepR.front()) / L;
  const Eval a = eval(BasisKind::BendingClamped, xk - 1e-12, kStepR, kStepS);
  const Eval b = eval(BasisKind::BendingClamped, xk + 1e-12, kStepR, kStepS);
  for (int k = 0; k < kN; ++k) {
    EXPECT_NEAR(a.v[k], b.v[k], 1e-11);
    EXPECT_NEAR(a.d1[k], b.d1[k], 1e-11);
  }
}

TEST(BladeShapeFunctions, EvaluationAllocatesNothing) {
  const AssumedFunctions f(BasisKind::BendingHinged, kN, kStepR, kStepS);
  Values v{}, d1{}, d2{};
  rotorsim::test::AllocationCounter c;
  for (int i = 0; i <= 100; ++i) f.evaluate(i / 100.0, v.data(), d1.data(), d2.data());
  EXPECT_EQ(c.count(), 0u);
}

TEST(BladeShapeFunctions, CurvatureIsTheLegendrePolynomial) {
  // w_k'' = P_k(2ξ − 1): P_2(t) = (3t² − 1)/2, P_3(t) = (5t³ − 3t)/2; w_0 = ξ², w_1 = (2ξ³ − 3ξ²)/3 by integration.
  const double xi = 0.3, t = 2 * xi - 1;
  const Eval c = eval(BasisKind::BendingClamped, xi);
  EXPECT_NEAR(c.d2[2], 0.5 * (3 * t * t - 1), 1e-14);
  EXPECT_NEAR(c.d2[3], 0.5 * (5 * t * t * t - 3 * t), 1e-14);
  EXPECT_NEAR(c.v[0], 0.5 * xi * xi, 1e-15);
  EXPECT_NEAR(c.v[1], (2 * xi * xi * xi - 3 * xi * xi) / 6.0, 1e-15);
}

TEST(BladeShapeFunctions, CurvaturesAreOrthogonalOnTheSpan) {
  // ∫₀¹ P_j P_k dξ = δ_jk/(2k+1); 30 Gauss points are exact for these degree <= 46 products.
  const math::GaussLegendreRule g = math::gauss_legendre(30, 0.0, 1.0);
  double worst = 0.0;
  for (int j = 0; j < kN; ++j)
    for (int k = 0; k < kN; ++k) {
      const double s = g.integrate([&](double xi) {
        const Eval c = eval(BasisKind::BendingClamped, xi);
        return c.d2[j] * c.d2[k];
      });
      worst = std::max(worst, std::abs(s - (j == k ? 1.0 / (2 * k + 1) : 0.0)));
    }
  EXPECT_LT(worst, 1e-13);
}

}  // namespace
}  // namespace rotorsim::blade
