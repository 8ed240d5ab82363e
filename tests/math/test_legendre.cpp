// Tests of include/rotorsim/math/legendre.hpp: closed forms of the Peters–He shape functions
// (peters_he_inflow.md §2), agreement with std::assoc_legendre, and bi-orthogonality by quadrature.
#include "rotorsim/math/gauss_legendre.hpp"
#include "rotorsim/math/legendre.hpp"

#include "alloc_counter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace {

using namespace rotorsim::math;

TEST(Legendre, ShapeFunctionsMatchTheirClosedFormsAndTabulatedValues) {
  // phi closed forms of peters_he_inflow.md §2 (same numbers as AeroDyn's hard-coded xphi).
  struct Case {
    int r, j;
    double (*closed)(double);
    double at_half;
  };
  const Case cases[] = {
      {0, 1, [](double) { return std::sqrt(3.0); }, 1.7320508076},
      {0, 3, [](double x) { return std::sqrt(7.0) * (1.0 - 2.5 * x * x); }, 0.9921567416},
      {1, 2, [](double x) { return std::sqrt(7.5) * x; }, 1.3693063938},
      {1, 4, [](double x) { return std::sqrt(5.0) * (3.0 * x - 5.25 * x * x * x); }, 1.8866823560},
      {2, 3, [](double x) { return std::sqrt(210.0) / 4.0 * x * x; }, 0.9057110466},
      {3, 4, [](double x) { return 0.75 * std::sqrt(35.0) * x * x * x; }, 0.5546324797},
  };
  double worst_closed = 0.0, worst_table = 0.0;
  for (const Case& c : cases) {
    for (double x = 0.0; x <= 1.0; x += 0.125)
      worst_closed = std::fmax(worst_closed, std::abs(radial_shape(c.r, c.j, x) - c.closed(x)));
    worst_table = std::fmax(worst_table, std::abs(radial_shape(c.r, c.j, 0.5) - c.at_half));
  }
  std::printf("phi_j^r vs closed forms (6 functions, 9 stations): max |err| = %.2e (tol 1e-13)\n",
              worst_closed);
  std::printf("phi_j^r(0.5) vs tabulated 10-digit values: max |err| = %.2e (tol 1e-10)\n", worst_table);
  EXPECT_LT(worst_closed, 1e-13);
  EXPECT_LT(worst_table, 1e-10);
}

TEST(Legendre, ShapeFunctionIsPbarOverNuAndAgreesWithStdAssocLegendreAndThePolynomialForm) {
  // Independent implementation: libstdc++'s std::assoc_legendre (no Condon–Shortley phase).
  double worst_std = 0.0, worst_phi = 0.0, worst_poly = 0.0;
  for (int m = 0; m <= 12; ++m) {
    for (int n = m; n <= 21; ++n) {
      for (double x = 0.05; x < 1.0; x += 0.1) {
        const double ref = std::assoc_legendre(n, m, x);
        const double mine = assoc_legendre_no_phase(n, m, x);
        worst_std = std::fmax(worst_std, std::abs(mine - ref) / std::fmax(1.0, std::abs(ref)));
      }
      if ((n + m) % 2 == 1) {
        for (double rb = 0.0; rb < 0.99; rb += 0.07) {
          const double a = radial_shape(m, n, rb);
          const double b = radial_shape_from_legendre(m, n, rb);
          worst_phi = std::fmax(worst_phi, std::abs(a - b) / std::fmax(1.0, std::abs(b)));
          if (n <= 13) {
            const double c = radial_shape_polynomial(m, n, rb);
            worst_poly = std::fmax(worst_poly, std::abs(a - c) / std::fmax(1.0, std::abs(c)));
          }
        }
      }
    }
  }
  std::printf("P_n^m vs std::assoc_legendre (m<=12, n<=21): max rel err = %.2e (tol 1e-12)\n", worst_std);
  std::printf("phi_j^r (recurrence) vs Pbar_j^r(nu)/nu (r<=12, j<=21): max rel err = %.2e (tol 1e-12)\n",
              worst_phi);
  std::printf("phi_j^r (recurrence) vs closed polynomial (j<=13): max rel err = %.2e (tol 1e-11)\n",
              worst_poly);
  EXPECT_LT(worst_std, 1e-12);
  EXPECT_LT(worst_phi, 1e-12);
  // The polynomial's alternating terms reach ~1e5 at j = 13, so ~1e-11 is its own rounding level.
  EXPECT_LT(worst_poly, 1e-11);
}

TEST(Legendre, ShapeFunctionsAreBiOrthogonalUnderNuWeight) {
  // int_0^1 phi_j^r phi_n^r nu rbar drbar = delta_jn. In nu: rbar drbar = -nu dnu, so this is
  // int_0^1 Pbar_j^r(nu) Pbar_n^r(nu) dnu: a polynomial integrand in nu, exact with 40 Gauss points.
  const GaussLegendreRule g = gauss_legendre(40, 0.0, 1.0);
  double worst = 0.0;
  int pairs = 0;
  for (int r = 0; r <= 12; ++r) {
    for (int j = r + 1; j <= 21; j += 2) {
      for (int n = r + 1; n <= 21; n += 2) {
        const double v = g.integrate([&](double nu) {
          const double rb = std::sqrt(1.0 - nu * nu);
          return radial_shape(r, j, rb) * radial_shape(r, n, rb) * nu * nu;
        });
        worst = std::fmax(worst, std::abs(v - (j == n ? 1.0 : 0.0)));
        ++pairs;
      }
    }
  }
  std::printf("bi-orthogonality of phi_j^r (%d pairs, r<=12, j,n<=21, 40-pt Gauss): max |err| = %.2e (tol 1e-10)\n",
              pairs, worst);
  EXPECT_LT(worst, 1e-10);
}

TEST(Legendre, HValuesMatchTheApparentMassTable) {
  // H_n^m of peters_he_inflow.md §4.1: H = 1, 4/9, 2/3, 16/45, 8/15, 16/35, 64/225.
  const double got[] = {legendre_h(1, 0), legendre_h(3, 0), legendre_h(2, 1), legendre_h(4, 1),
                        legendre_h(3, 2), legendre_h(4, 3), legendre_h(5, 0)};
  const double want[] = {1.0, 4.0 / 9.0, 2.0 / 3.0, 16.0 / 45.0, 8.0 / 15.0, 16.0 / 35.0, 64.0 / 225.0};
  double worst = 0.0;
  for (int i = 0; i < 7; ++i) worst = std::fmax(worst, std::abs(got[i] - want[i]));
  std::printf("H_n^m vs exact fractions (7 values): max |err| = %.2e (tol 1e-15)\n", worst);
  EXPECT_LT(worst, 1e-15);
}

TEST(Legendre, EvaluationAllocatesNothing) {
  rotorsim::test::AllocationCounter c;
  double s = 0.0;
  for (int j = 1; j <= 21; j += 2) s += radial_shape(0, j, 0.3) + normalized_assoc_legendre(j, 0, 0.4);
  EXPECT_EQ(c.count(), 0u);
  EXPECT_TRUE(std::isfinite(s));
}

}  // namespace
