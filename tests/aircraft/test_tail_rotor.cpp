// The tail rotor's closed forms (aircraft/tail_rotor.hpp) against a numerical quadrature of the blade-element
// integrand over span and azimuth (a second method: the closed forms were derived with sympy and typed in), the
// classical centre-hinged results (Johnson, Helicopter Theory §5: thrust and longitudinal flapping for uniform
// inflow, no pitch-flap coupling), momentum theory for the settled inflow, and the loads on the body.
#include "alloc_counter.hpp"

#include "rotorsim/aircraft/tail_rotor.hpp"
#include "rotorsim/core/errors.hpp"
#include "rotorsim/math/gauss_legendre.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace rotorsim::aircraft {
namespace {

constexpr double kPi = 3.14159265358979323846;

TailRotorOptions bo105_tail() {  // config/bo105.yaml tail_rotor [H][C]
  TailRotorOptions o;
  o.n_blades = 2;
  o.radius_m = 0.95;
  o.chord_m = 0.18;
  o.gear_ratio = 233.1 / 44.4;
  o.delta3_rad = 45.0 * kPi / 180.0;
  o.lift_slope_per_rad = 5.7;
  o.profile_drag_delta0 = 0.008;
  o.profile_drag_delta2 = 9.5;
  o.hub_position_body_m = {-6.0163, -0.3175, -1.72};
  o.thrust_axis_body = {0.0, 1.0, 0.0};
  return o;
}

// The integrand of tail_rotor.hpp, integrated numerically: 8-point Gauss in x (exact: degree <= 5 in x) and 16
// azimuths (exact for harmonics below 16; the integrand has up to 4).
struct Quadrature {
  double t = 0, m1c = 0, m1s = 0, q = 0;
};
Quadrature integrate(double theta0, double tw, double K, double x0, double mu, double lam, double b1c, double b1s, double a,
                     double delta) {
  const math::GaussLegendreRule g = math::gauss_legendre(8, x0, 1.0);
  Quadrature out;
  const int n_psi = 16;
  for (int k = 0; k < n_psi; ++k) {
    const double psi = 2.0 * kPi * k / n_psi, c = std::cos(psi), s = std::sin(psi);
    const double beta = b1c * c + b1s * s, dbeta = -b1c * s + b1s * c;
    for (int i = 0; i < 8; ++i) {
      const double x = g.nodes(i), w = g.weights(i) / n_psi;
      const double ut = x + mu * s, up = lam + x * dbeta + mu * beta * c;
      const double theta = theta0 + tw * (x - 0.75) - K * beta;
      const double F = ut * ut * theta - up * ut;
      out.t += w * F;
      out.m1c += 2.0 * w * x * F * c;
      out.m1s += 2.0 * w * x * F * s;
      out.q += w * x * (a * (theta * up * ut - up * up) + delta * ut * ut);
    }
  }
  return out;
}

// Closed forms vs the quadrature over a spread of conditions (hover to mu 0.35, climb and descent through the disc,
// twist, delta3 0 and 45 deg, root cut-outs 0 and 0.2): the 1P flap moments vanish at the flapping the closed
// form gives, and C_T, C_Q agree. Round-off only: 1e-12.
TEST(TailRotor, ClosedFormsEqualTheBladeElementQuadrature) {
  double worst = 0.0;
  for (const double mu : {0.0, 0.12, 0.35})
    for (const double lc : {-0.02, 0.0, 0.05})
      for (const double K_deg : {0.0, 45.0})
        for (const double x0 : {0.0, 0.2}) {
          TailRotorOptions o = bo105_tail();
          o.delta3_rad = K_deg * kPi / 180.0;
          o.root_cutout_ratio = x0;
          o.linear_twist_rad = -0.1;
          const TailRotorModel m = make_tail_rotor_model(o);
          TailRotorState st;
          st.lambda0 = 0.04;
          TailRotorInputs in;
          in.collective_rad = 0.15;
          const double omega_R = o.gear_ratio * in.main_rotor_omega_rad_s * o.radius_m;
          // in-plane along body x, normal along the thrust axis y: lambda_c = -V_y / (Omega R)
          in.air_velocity_at_hub_body_m_s = {mu * omega_R, -lc * omega_R, 0.0};
          const TailRotorOutputs out = tail_rotor_loads(m, in, st);
          const double delta = o.profile_drag_delta0 + o.profile_drag_delta2 * out.thrust_coefficient * out.thrust_coefficient;
          const Quadrature qd = integrate(0.15, -0.1, m.K, x0, mu, lc + 0.04, out.beta1c_rad, out.beta1s_rad,
                                          o.lift_slope_per_rad, delta);
          const double ct = 0.5 * m.solidity * o.lift_slope_per_rad * qd.t, cq = 0.5 * m.solidity * qd.q;
          const double e = std::max({std::abs(qd.m1c), std::abs(qd.m1s), std::abs(ct - out.thrust_coefficient) / std::abs(ct),
                                     std::abs(cq - out.torque_coefficient) / std::abs(cq)});
          worst = std::max(worst, e);
          EXPECT_NEAR(out.mu, mu, 1e-14);
          EXPECT_NEAR(out.lambda_c, lc, 1e-14);
        }
  std::printf("tail rotor closed forms vs blade-element quadrature, 36 conditions: largest of |M_1c|, |M_1s| and the C_T, "
              "C_Q relative differences %.2e (tol 1e-12)\n", worst);
  EXPECT_LT(worst, 1e-12);
}

// Johnson's centre-hinged rotor, uniform inflow, no twist, no cut-out, no pitch-flap coupling:
// C_T = (sigma a / 2)(theta0 (1/3 + mu^2/2) - lambda/2), beta1c = -(8/3 mu theta0 - 2 mu lambda)/(1 - mu^2/2), beta1s = 0.
TEST(TailRotor, CentreHingedRotorMatchesTheClassicalThrustAndFlapping) {
  TailRotorOptions o = bo105_tail();
  o.delta3_rad = 0.0;
  const TailRotorModel m = make_tail_rotor_model(o);
  const double mu = 0.25, lam = 0.03, th = 0.12;
  TailRotorState st;
  st.lambda0 = lam;
  TailRotorInputs in;
  in.collective_rad = th;
  const double omega_R = o.gear_ratio * in.main_rotor_omega_rad_s * o.radius_m;
  in.air_velocity_at_hub_body_m_s = {-mu * omega_R, 0.0, 0.0};
  const TailRotorOutputs out = tail_rotor_loads(m, in, st);
  const double ct = 0.5 * m.solidity * 5.7 * (th * (1.0 / 3.0 + mu * mu / 2.0) - lam / 2.0);
  const double b1c = -(8.0 / 3.0 * mu * th - 2.0 * mu * lam) / (1.0 - mu * mu / 2.0);
  std::printf("centre-hinged, mu 0.25: C_T %.8f (Johnson %.8f), beta1c %.6f rad (%.6f), beta1s %.1e\n",
              out.thrust_coefficient, ct, out.beta1c_rad, b1c, out.beta1s_rad);
  EXPECT_NEAR(out.thrust_coefficient, ct, 1e-14);
  EXPECT_NEAR(out.beta1c_rad, b1c, 1e-14);
  EXPECT_EQ(out.beta1s_rad, 0.0);
}

// The induced inflow settles on momentum theory with the blade element: in hover 2 lambda^2 = C_T(lambda), i.e.
// lambda = [-(sigma a e2 / 8) + sqrt((sigma a e2 / 8)^2 + 4 (sigma a / 2) theta0 e3 / 3)] / 4 (x0 = 0: e = 1), and at
// mu = 0.2 the Glauert relation C_T = 2 lambda0 sqrt(mu^2 + lambda^2). Both at 2 ms and at 20 ms (the exponential
// step is stable at any step). Tolerance 1e-9 after 3 s (the lag's time constant is ~10 ms).
TEST(TailRotor, InducedInflowSettlesOnMomentumTheory) {
  const TailRotorModel m = make_tail_rotor_model(bo105_tail());
  const double th = 0.14, A = 0.5 * m.solidity * 5.7;
  const double lam_hover = (-(A / 2.0) + std::sqrt(A * A / 4.0 + 8.0 * A * th / 3.0)) / 4.0;  // 2 l^2 = A (th/3 - l/2)
  for (const double dt : {0.002, 0.02}) {
    TailRotorState st;
    TailRotorInputs in;
    in.collective_rad = th;
    TailRotorOutputs out;
    for (int n = 0; n < static_cast<int>(3.0 / dt); ++n) out = tail_rotor_step(m, in, dt, st);
    std::printf("tail rotor hover, dt %.3f s: lambda0 %.9f (momentum + blade element %.9f), C_T %.6f\n", dt, st.lambda0,
                lam_hover, out.thrust_coefficient);
    EXPECT_NEAR(st.lambda0, lam_hover, 1e-9);
    TailRotorState fw;
    const double omega_R = m.options.gear_ratio * in.main_rotor_omega_rad_s * m.options.radius_m;
    in.air_velocity_at_hub_body_m_s = {-0.2 * omega_R, 0.0, 0.0};
    for (int n = 0; n < static_cast<int>(3.0 / dt); ++n) out = tail_rotor_step(m, in, dt, fw);
    const double glauert = 2.0 * fw.lambda0 * std::hypot(0.2, out.lambda);
    std::printf("tail rotor mu 0.2, dt %.3f s: C_T %.9f, 2 lambda0 V_T %.9f\n", dt, out.thrust_coefficient, glauert);
    EXPECT_NEAR(out.thrust_coefficient, glauert, 1e-9);
  }
}

// Loads on the body: F = T z_T, M = r_hub x F - Q about the rotation axis, written out by hand for the Bo105 tail
// rotor's +y thrust at r_hub = (x, y, z): M = (-z T, -Q, x T). With x = -6.0 m the yaw moment x T < 0 turns the nose
// to port, against the main-rotor torque reaction of the anticlockwise main rotor (nose to starboard).
TEST(TailRotor, LoadsOnTheBodyAreTheThrustAtTheHubAndTheTorqueReaction) {
  TailRotorOptions o = bo105_tail();
  const TailRotorModel m = make_tail_rotor_model(o);
  TailRotorState st;
  st.lambda0 = 0.05;
  TailRotorInputs in;
  in.collective_rad = 0.15;
  const TailRotorOutputs out = tail_rotor_loads(m, in, st);
  const Eigen::Vector3d F(0.0, out.thrust_N, 0.0);
  const Eigen::Vector3d M(-o.hub_position_body_m.z() * out.thrust_N, -out.torque_N_m,
                          o.hub_position_body_m.x() * out.thrust_N);
  EXPECT_GT(out.thrust_N, 500.0);
  EXPECT_NEAR((out.on_body.force_N - F).norm(), 0.0, 1e-9);
  EXPECT_NEAR((out.on_body.moment_N_m - M).norm(), 0.0, 1e-9);
  EXPECT_NEAR(out.power_W, out.torque_N_m * o.gear_ratio * 44.4, 1e-9);
}

TEST(TailRotor, BadOptionsAreRefusedAndTheStepAllocatesNothing) {
  TailRotorOptions o = bo105_tail();
  o.delta3_rad = 2.0;
  EXPECT_THROW(make_tail_rotor_model(o), InputError);
  o = bo105_tail();
  o.thrust_axis_body = Eigen::Vector3d::Zero();
  EXPECT_THROW(make_tail_rotor_model(o), InputError);
  o = bo105_tail();
  o.chord_m = std::nan("");
  EXPECT_THROW(make_tail_rotor_model(o), InputError);
  const TailRotorModel m = make_tail_rotor_model(bo105_tail());
  TailRotorState st;
  TailRotorInputs in;
  in.collective_rad = 0.1;
  in.air_velocity_at_hub_body_m_s = {-30.0, 2.0, 1.0};
  std::size_t allocations = 0;
  {
    test::AllocationCounter c;
    for (int n = 0; n < 100; ++n) tail_rotor_step(m, in, 0.002, st);
    allocations = c.count();
  }
  EXPECT_EQ(allocations, 0u);
}

}  // namespace
}  // namespace rotorsim::aircraft
