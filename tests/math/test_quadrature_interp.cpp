// Gauss–Legendre rules (exact to degree 2n-1), table interpolation (1-D, 2-D, out-of-range policy,
// periodic azimuth), units and the ISA atmosphere against published table values.
#include "rotorsim/math/atmosphere.hpp"
#include "rotorsim/math/gauss_legendre.hpp"
#include "rotorsim/math/interpolation.hpp"
#include "rotorsim/math/units.hpp"

#include "alloc_counter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace rotorsim::math;

TEST(GaussLegendre, ExactOnPolynomialsOfDegree2nMinus1) {
  double worst = 0.0;
  int worst_n = 0;
  for (int n : {1, 2, 3, 5, 8, 13, 20, 32, 48, 64}) {
    const auto rule = gauss_legendre(n, 0.5, 2.0);
    // Integrate x^k for k = 0..2n-1 on [0.5, 2]; exact (2^{k+1} - 0.5^{k+1})/(k+1). Relative error.
    for (int k = 0; k <= 2 * n - 1; ++k) {
      const double exact = (std::pow(2.0, k + 1) - std::pow(0.5, k + 1)) / (k + 1);
      const double got = rule.integrate([k](double x) { return std::pow(x, k); });
      const double rel = std::abs(got - exact) / std::abs(exact);
      if (rel > worst) { worst = rel; worst_n = n; }
    }
  }
  std::printf("Gauss-Legendre n<=64 on x^k, k<=2n-1 over [0.5,2]: worst relative error %.2e at n=%d (tol 1e-12)\n",
              worst, worst_n);
  EXPECT_LT(worst, 1e-12);
  // Degree 2n is no longer exact (guards against a rule that is secretly of higher order or wrong size).
  const auto r3 = gauss_legendre(3);
  const double e6 = std::abs(r3.integrate([](double x) { return std::pow(x, 6); }) - 2.0 / 7.0);
  std::printf("n=3 on x^6: error %.3e (must be > 1e-3: the rule is exact only to degree 5)\n", e6);
  EXPECT_GT(e6, 1e-3);
  EXPECT_THROW(gauss_legendre(0), std::invalid_argument);
  EXPECT_THROW(gauss_legendre(65), std::invalid_argument);
}

TEST(GaussLegendre, KnownNodesAndWeights) {
  const auto r = gauss_legendre(3);
  const double e = std::max({std::abs(r.nodes(2) - std::sqrt(0.6)), std::abs(r.nodes(1)),
                             std::abs(r.weights(0) - 5.0 / 9.0), std::abs(r.weights(1) - 8.0 / 9.0)});
  std::printf("n=3 nodes/weights vs +-sqrt(3/5), 0; 5/9, 8/9: max err %.2e (tol 1e-15)\n", e);
  EXPECT_LT(e, 1e-15);
}

TEST(Interpolation, Table1DLinearExactAndPolicy) {
  const Table1D t({0.0, 1.0, 3.0}, {1.0, 3.0, -1.0});
  const double e = std::max({std::abs(t(0.5) - 2.0), std::abs(t(2.0) - 1.0), std::abs(t(3.0) + 1.0)});
  std::printf("Table1D interior values err %.1e; clamp below %.1f, above %.1f\n", e, t(-5.0), t(7.0));
  EXPECT_LT(e, 1e-15);
  EXPECT_EQ(t(-5.0), 1.0);
  EXPECT_EQ(t(7.0), -1.0);
  const Table1D strict({0.0, 1.0}, {0.0, 1.0}, OutOfRange::Error);
  EXPECT_THROW(strict(1.5), std::out_of_range);
  EXPECT_THROW(strict(std::nan("")), std::out_of_range);
  EXPECT_THROW(Table1D({0.0, 0.0}, {1.0, 2.0}), std::invalid_argument);
}

TEST(Interpolation, Table2DReproducesBilinearFunctionExactly) {
  // f(x, y) = 1 + 2x - y + 0.5xy is bilinear: bilinear interpolation must reproduce it everywhere.
  std::vector<double> x{-1.0, 0.0, 2.5, 4.0}, y{0.0, 0.3, 0.9};
  std::vector<double> v;
  auto f = [](double a, double b) { return 1 + 2 * a - b + 0.5 * a * b; };
  for (double a : x) for (double b : y) v.push_back(f(a, b));
  const Table2D t(x, y, v);
  double worst = 0.0;
  for (double a = -1.0; a <= 4.0; a += 0.37)
    for (double b = 0.0; b <= 0.9; b += 0.11) worst = std::max(worst, std::abs(t(a, b) - f(a, b)));
  std::printf("Table2D on a bilinear function: max err %.2e (tol 1e-13)\n", worst);
  EXPECT_LT(worst, 1e-13);
  rotorsim::test::AllocationCounter c;
  double s = 0.0;
  for (int i = 0; i < 1000; ++i) s += t(0.001 * i, 0.5);
  EXPECT_EQ(c.count(), 0u) << s;
}

TEST(Interpolation, PeriodicInAzimuthWrapsAndIsExactOnGrid) {
  constexpr std::size_t n = 72;
  double y[n];
  for (std::size_t k = 0; k < n; ++k) y[k] = std::cos(kTwoPi * k / n);
  const double on_grid = std::abs(interp_periodic(y, n, kTwoPi * 5 / n) - y[5]);
  const double wrapped = std::abs(interp_periodic(y, n, kTwoPi * 5 / n + 3 * kTwoPi) - y[5]);
  const double negative = std::abs(interp_periodic(y, n, -kTwoPi / n) - y[n - 1]);
  // Between the last sample and 2 pi the interpolation runs back to y[0].
  const double seam = std::abs(interp_periodic(y, n, kTwoPi * (n - 0.5) / n) - 0.5 * (y[n - 1] + y[0]));
  // Linear interpolation error of cos on a 5-degree grid is bounded by h^2/8 max|f''| = (2pi/72)^2/8.
  double worst = 0.0;
  for (double p = 0.0; p < kTwoPi; p += 0.013) worst = std::max(worst, std::abs(interp_periodic(y, n, p) - std::cos(p)));
  const double bound = std::pow(kTwoPi / n, 2) / 8.0;
  std::printf("periodic: grid %.1e, wrap %.1e, negative %.1e, seam %.1e; max err vs cos %.3e (bound %.3e)\n",
              on_grid, wrapped, negative, seam, worst, bound);
  EXPECT_LT(std::max({on_grid, wrapped, negative, seam}), 1e-12);
  EXPECT_LE(worst, bound);
}

TEST(Units, ConversionsAgainstDefinitions) {
  EXPECT_DOUBLE_EQ(deg_to_rad(180.0), kPi);
  EXPECT_DOUBLE_EQ(rad_to_deg(deg_to_rad(37.5)), 37.5);
  EXPECT_NEAR(kt_to_m_s(100.0), 51.444444444444, 1e-9);  // 1 kt = 1852/3600 m/s exactly
  EXPECT_DOUBLE_EQ(ft_to_m(1000.0), 304.8);
  EXPECT_NEAR(m_to_ft(914.4), 3000.0, 1e-9);
  EXPECT_NEAR(rpm_to_rad_s(424.0), 44.401, 1e-3);
  EXPECT_DOUBLE_EQ(percent_to_value(50.0, -10.0, 10.0), 0.0);
  EXPECT_DOUBLE_EQ(value_to_percent(percent_to_value(37.0, 2.0, 22.0), 2.0, 22.0), 37.0);
  std::printf("100 kt = %.6f m/s, 424 rpm = %.4f rad/s, 3000 ft = %.1f m\n", kt_to_m_s(100), rpm_to_rad_s(424),
              ft_to_m(3000));
}

TEST(Atmosphere, IsaTableValues) {
  // ICAO standard atmosphere table (ISO 2533): altitude m -> T K, p Pa, rho kg/m^3, a m/s.
  struct Row { double h, T, p, rho, a; };
  const Row rows[] = {{0.0, 288.15, 101325.0, 1.2250, 340.294},
                      {914.4, 282.206, 90812.0, 1.1210, 336.77},   // 3000 ft
                      {3000.0, 268.65, 70108.5, 0.90913, 328.58},
                      {11000.0, 216.65, 22632.1, 0.36392, 295.07},
                      {15000.0, 216.65, 12044.6, 0.19367, 295.07}};
  for (const Row& r : rows) {
    const IsaState s = isa_atmosphere(r.h);
    const double eT = std::abs(s.temperature_K - r.T), ep = std::abs(s.pressure_Pa - r.p) / r.p,
                 erho = std::abs(s.density_kg_m3 - r.rho) / r.rho, ea = std::abs(s.speed_of_sound_m_s - r.a) / r.a;
    std::printf("ISA %7.1f m: T %.3f (err %.1e K) p %.1f (rel %.1e) rho %.5f (rel %.1e) a %.3f (rel %.1e); tol 1e-3 rel\n",
                r.h, s.temperature_K, eT, s.pressure_Pa, ep, s.density_kg_m3, erho, s.speed_of_sound_m_s, ea);
    EXPECT_LT(eT, 0.01);
    EXPECT_LT(ep, 1e-3);
    EXPECT_LT(erho, 1e-3);
    EXPECT_LT(ea, 1e-3);
  }
  // Hot day: same pressure, density down by T0/(T0+dT).
  const IsaState hot = isa_atmosphere(0.0, 20.0);
  EXPECT_NEAR(hot.density_kg_m3, 1.225 * 288.15 / 308.15, 1e-4);
}
