// The load stage end to end on a rigid untwisted rotor in hover with uniform inflow: per element the air
// velocity formed by hand, section_aero_loads (quasi-steady flat plate, incompressible), rotate_b_to_A,
// blade_root_loads summed over the blades, against (1) a plain evaluation of the exact-geometry
// blade-element integrand at the same stations, (2) the same integrand by 64-point Gauss-Legendre and
// (3) the small-angle closed form C_T = (sigma a / 2) (theta/3 (1 - e^3) - lambda/2 (1 - e^2)).
#include "blade_element_reference.hpp"
#include "section_loads_test_support.hpp"

#include "rotorsim/math/rotations.hpp"
#include "rotorsim/math/units.hpp"
#include "rotorsim/rotor/root_loads.hpp"
#include "rotorsim/rotor/span_quadrature.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>

namespace rotorsim::rotor {
namespace {

using math::kPi;

double thrust_per_span(double x, double theta, double lambda, double rho, double chord, double omega_R) {
  return reference::hover_element_loads(x, theta, lambda, rho, chord, omega_R).thrust_N_per_m;
}

TEST(RotorSectionStageHover, ThrustOfARigidRotorMatchesTheBladeElementIntegralAndTheClosedForm) {
  const aero::LbModel m = test::flat_plate_model(aero::LbMode::QuasiSteady);
  constexpr std::size_t kBlades = 4, kElements = 40;
  const double R = 4.9, e = 0.2, chord = 0.27, omega = 44.4, rho = 1.225, a_sound = 1e9;  // M ~ 1e-7
  const double omega_R = omega * R, sigma = kBlades * chord / (kPi * R);
  const SpanQuadrature quad = uniform_midpoint_quadrature(e * R, R, static_cast<int>(kElements));
  for (const double theta_deg : {4.0, 6.0, 8.0}) {
    // An inflow ratio of the order of hover momentum theory's (its exact value does not matter here).
    const double theta = math::deg_to_rad(theta_deg), lambda = 0.5 * std::sqrt(sigma * 2.0 * kPi * theta / 12.0);
    test::OneStep s(m, {chord, 0.0, 0.0, 0.0, 0.0}, kBlades * kElements, {}, kBlades);
    std::vector<Eigen::Vector3d> u_b(kBlades * kElements);
    std::vector<Eigen::Matrix3d> R_b_from_A(kBlades * kElements, math::Rx(theta));
    ElementVectorStore r_A(kBlades * kElements), f_A(kBlades * kElements), m_A(kBlades * kElements);
    for (std::size_t i = 0; i < kBlades; ++i)
      for (std::size_t j = 0; j < kElements; ++j) {
        const std::size_t p = i * kElements + j;
        u_b[p] = math::Rx(theta) * Eigen::Vector3d(0.0, -omega * quad.r_m[j], -lambda * omega_R);  // air in A -> b
        r_A.x[p] = quad.r_m[j] - e * R;
      }
    s.run(u_b, rho, a_sound);
    rotate_b_to_A(kBlades * kElements, R_b_from_A.data(), s.ws.f_aero_b.in(), f_A.out());
    rotate_b_to_A(kBlades * kElements, R_b_from_A.data(), s.ws.m_aero_b.in(), m_A.out());
    std::array<BladeRootLoads, kBlades> root{};
    blade_root_loads(kBlades, kElements, quad.weight_m.data(), r_A.in(), f_A.in(), m_A.in(), root.data());
    double T = 0.0;
    for (const BladeRootLoads& b : root) T += b.force_N.z();

    double T_mid = 0.0;  // (1) the plain integrand at the stage's stations and weights
    for (std::size_t j = 0; j < kElements; ++j)
      T_mid += kBlades * quad.weight_m[j] * thrust_per_span(quad.r_m[j] / R, theta, lambda, rho, chord, omega_R);
    const SpanQuadrature g = gauss_quadrature(e * R, R, 64);  // (2) the integral
    double T_exact = 0.0;
    for (std::size_t j = 0; j < g.r_m.size(); ++j)
      T_exact += kBlades * g.weight_m[j] * thrust_per_span(g.r_m[j] / R, theta, lambda, rho, chord, omega_R);
    const double scale = rho * kPi * R * R * omega_R * omega_R;
    const double ct = T / scale, ct_exact = T_exact / scale;
    const double ct_closed = 0.5 * sigma * 2.0 * kPi * (theta / 3.0 * (1 - e * e * e) - lambda / 2.0 * (1 - e * e));
    const double e_mid = std::abs(T - T_mid) / T_mid, e_int = std::abs(ct - ct_exact) / ct_exact,
                 e_closed = std::abs(ct - ct_closed) / ct_closed;
    std::printf("theta %.0f deg, lambda %.4f: C_T stage %.7f; plain integrand at the stations: rel err %.1e (tol 3e-6, "
                "table); 64-point integral %.7f: rel err %.1e (tol 1e-3, 40-element midpoint rule); small-angle closed "
                "form %.7f: rel err %.2e (tol 1e-2, the issue's criterion)\n",
                theta_deg, lambda, ct, e_mid, ct_exact, e_int, ct_closed, e_closed);
    EXPECT_LT(e_mid, 3e-6);
    EXPECT_LT(e_int, 1e-3);
    EXPECT_LT(e_closed, 1e-2);
    for (const BladeRootLoads& b : root) EXPECT_NEAR(b.force_N.z(), T / kBlades, 1e-12 * T);
  }
}

}  // namespace
}  // namespace rotorsim::rotor
