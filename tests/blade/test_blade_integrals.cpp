// Validation: the rigid-blade integrals (blade mass, first moment, flapping inertia about the rotor
// centre and inertia about the blade root) and the Lock number against closed forms worked by hand.
#include "blade_test_util.hpp"
#include "rotorsim/blade/blade_integrals.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace rotorsim::blade {
namespace {

using test::report;
using test::uniform_blade;

}  // namespace

TEST(BladeIntegrals, MassAndMomentsOfATaperedTableMatchClosedForms) {
  // Two row intervals, mass linear on each: r = 0.3, 2.0, 4.9 m; m = 12, 8, 5 kg/m (a heavy root
  // tapering to the tip, slope changing at 2 m). On [a, b] with m(r) = m_a + s (r - a):
  //   int m r^n dr = (m_a - s a)(b^(n+1) - a^(n+1))/(n+1) + s (b^(n+2) - a^(n+2))/(n+2),
  // and int m (r - e)^2 dr = I2 - 2 e I1 + e^2 I0. Summed over both intervals (exact fractions):
  //   mass I0 = 717/20 = 35.85 kg, first moment I1 = 4891/60 = 81.516667 kg m,
  //   I_beta = I2 = 2969119/12000 = 247.426583 kg m^2, about the root 2420917/12000 = 201.743083 kg m^2.
  BladeDescription b = uniform_blade(0.3, 4.6, 1.0, 1.0e5, 44.4);
  b.stations.r_m = {0.3, 2.0, 4.9};
  b.stations.mass_kg_per_m = {12.0, 8.0, 5.0};
  const BladeIntegrals I = blade_integrals(b);
  // The integrands are polynomials of degree <= 3 on each interval: the result is exact up to round-off.
  const double tol = 1e-13;
  EXPECT_LT(report("mass, kg", I.mass_kg, 717.0 / 20.0, tol), tol);
  EXPECT_LT(report("first moment, kg m", I.first_moment_kg_m, 4891.0 / 60.0, tol), tol);
  EXPECT_LT(report("I_beta about the rotor centre, kg m^2", I.flap_inertia_kg_m2, 2969119.0 / 12000.0, tol), tol);
  EXPECT_LT(report("inertia about the blade root, kg m^2", I.hinge_inertia_kg_m2, 2420917.0 / 12000.0, tol), tol);
}

TEST(BladeIntegrals, UniformBladeAndLockNumberByHand) {
  // Uniform m = 6 kg/m from e = 0.3 m to R = 4.91 m: I_beta = m (R^3 - e^3)/3, about the root m L^3/3.
  const double m = 6.0, e = 0.3, R = 4.91, L = R - e;
  const BladeIntegrals I = blade_integrals(uniform_blade(e, L, m, 1.0e5, 44.4));
  const double tol = 1e-13;
  EXPECT_LT(report("uniform: I_beta, kg m^2", I.flap_inertia_kg_m2, m * (R * R * R - e * e * e) / 3.0, tol), tol);
  EXPECT_LT(report("uniform: inertia about the root, kg m^2", I.hinge_inertia_kg_m2, m * L * L * L / 3.0, tol), tol);
  // gamma = rho a c R^4 / I_beta: 1.225 x 5.7 x 0.27 x 4.91^4 / 231.7 = 1.885275 x 581.200486 / 231.7 = 4.729058.
  EXPECT_LT(report("Lock number (hand 4.729058)", lock_number(1.225, 5.7, 0.27, 4.91, 231.7), 4.729058029816, 1e-11),
            1e-11);
}

}  // namespace rotorsim::blade
