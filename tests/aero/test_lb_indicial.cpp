// Validation: indicial (step) responses against closed forms — Jones' approximation of Wagner's
// function (exactly, with the discrete ramp of section 5a), the exact Wagner values of section 5a,
// the Leishman-Beddoes constants' limits, and piston theory for the impulsive parts.
#include "aero_test_util.hpp"

#include <gtest/gtest.h>

namespace rotorsim::aero {
namespace {

using math::deg_to_rad;

// Jones/Wagner-type indicial function 1 - sum A_i exp(-b_i s) for a step at s = 0, and its exact
// response to the same change spread linearly over the first step [0, dS] (Duhamel integral).
double phi_step(double s, double A1, double b1, double A2, double b2) {
  return 1.0 - A1 * std::exp(-b1 * s) - A2 * std::exp(-b2 * s);
}
double phi_ramp(double s, double dS, double A1, double b1, double A2, double b2) {
  auto term = [&](double A, double b) { return A * std::exp(-b * s) * std::expm1(b * dS) / (b * dS); };
  return 1.0 - term(A1, b1) - term(A2, b2);
}

struct StepResponse {
  std::vector<double> s, phi;  // semichords at step ends, C_N^C / (C_Na d_alpha)
};

StepResponse step_response(const LbModel& m, double mach, double dS, double s_end) {
  const double V = 100.0, c = 1.0, dt = dS * c / (2.0 * V);
  const double da = deg_to_rad(1.0);
  LbInput in{0.0, 0.0, mach, V, c, dt};
  LbState st = lb_steady_state(m, in);
  in.alpha_rad = da;
  const double cna = m.parameters().at_mach(mach).cn_alpha_per_rad;
  StepResponse r;
  for (long n = 1; n * dS <= s_end + 1e-9; ++n) {
    const LbOutput o = lb_step(m, st, in);
    r.s.push_back(n * dS);
    r.phi.push_back(o.cn_circulatory / (cna * da));
  }
  return r;
}

TEST(LbIndicial, JonesStepResponseMatchesTheClosedFormToOneInTenThousand) {
  const LbModel m = test::flat_plate_model(IndicialForm::IncompressibleWagner, LbMode::AttachedOnly);
  // (a) the discrete response against the exact response to the one-step ramp, coarse step.
  {
    const double dS = 0.5;
    const StepResponse r = step_response(m, 0.0, dS, 200.0);
    double err = 0.0;
    for (std::size_t i = 0; i < r.s.size(); ++i)
      err = std::max(err, std::abs(r.phi[i] - phi_ramp(r.s[i], dS, 0.165, 0.0455, 0.335, 0.3)));
    std::printf("Jones, dS = %.2f: max |discrete - exact one-step-ramp response| over s <= 200 = %.2e (tol 1e-4)\n",
                dS, err);
    EXPECT_LT(err, 1e-4);
  }
  // (b) fine step: the step form 1 - 0.165 e^-0.0455s - 0.335 e^-0.3s at the ramp's mid-time s - dS/2.
  {
    const double dS = 0.01;
    const StepResponse r = step_response(m, 0.0, dS, 100.0);
    double err = 0.0;
    for (std::size_t i = 0; i < r.s.size(); ++i)
      err = std::max(err, std::abs(r.phi[i] - phi_step(r.s[i] - 0.5 * dS, 0.165, 0.0455, 0.335, 0.3)));
    std::printf("Jones, dS = %.2f: max |discrete - (1 - 0.165e^-0.0455s - 0.335e^-0.3s)| at s - dS/2 = %.2e (tol 1e-4)\n",
                dS, err);
    EXPECT_LT(err, 1e-4);
  }
}

TEST(LbIndicial, JonesStepResponseIsWithinOneHundredthOfTheExactWagnerFunction) {
  const LbModel m = test::flat_plate_model(IndicialForm::IncompressibleWagner, LbMode::AttachedOnly);
  // Section 5a, numerical Fourier inversion of Theodorsen's function ([computed] in the note).
  const double s_ref[] = {0.5, 1, 2, 4, 6, 10, 15, 20, 40, 100};
  const double wagner[] = {0.5557, 0.6006, 0.6693, 0.7580, 0.8126, 0.8750, 0.9148, 0.9366, 0.9703, 0.9891};
  const double dS = 0.01;
  const StepResponse r = step_response(m, 0.0, dS, 101.0);
  double worst = 0.0;
  for (int k = 0; k < 10; ++k) {
    // The step sample whose ramp mid-time s - dS/2 is nearest s_ref (the response is smooth there).
    const std::size_t i = static_cast<std::size_t>(std::lround((s_ref[k] + 0.5 * dS) / dS)) - 1;
    const double e = std::abs(r.phi[i] - wagner[k]);
    worst = std::max(worst, e);
    std::printf("  s = %5.1f: model %.4f, Wagner %.4f, |diff| %.4f\n", s_ref[k], r.phi[i], wagner[k], e);
  }
  std::printf("Jones step vs exact Wagner: max |diff| = %.4f (tol 0.01)\n", worst);
  EXPECT_LT(worst, 0.01);
}

TEST(LbIndicial, StandardConstantsStartAtZeroAndReachOneWithTheirExponentialShape) {
  const LbModel m = test::flat_plate_model(IndicialForm::Compressible, LbMode::AttachedOnly);
  const double M = 0.3, b2 = 1 - M * M, dS = 0.05;
  const StepResponse r = step_response(m, M, dS, 100.0);
  double err = 0.0;
  for (std::size_t i = 0; i < r.s.size(); ++i)
    err = std::max(err, std::abs(r.phi[i] - phi_ramp(r.s[i], dS, 0.3, 0.14 * b2, 0.7, 0.53 * b2)));
  std::printf("L-B constants, M = 0.3: phi(dS) = %.4f (-> 0), phi(100) = %.6f (-> 1), max shape error %.2e (tol 1e-4)\n",
              r.phi.front(), r.phi.back(), err);
  EXPECT_LT(r.phi.front(), 0.03);
  EXPECT_NEAR(r.phi.back(), 1.0, 1e-4);
  EXPECT_LT(err, 1e-4);
}

TEST(LbIndicial, ImpulsivePartsStartAtThePistonTheoryValues) {
  // Section 5a: a step in alpha gives C_N(0+) = 4 d_alpha / M (piston theory), acting at mid-chord
  // (C_M = -C_N/4 about c/4); a step in q about c/4 gives C_N = q/M and C_M = -(7/12) q/M. The step is
  // taken over dt << T_I so that the discrete value is the initial one.
  const LbModel m = test::flat_plate_model(IndicialForm::Compressible, LbMode::AttachedOnly);
  const double M = 0.5, V = M * 340.0, c = 1.0, dt = 1e-8;
  {
    const double da = deg_to_rad(0.5);
    LbInput in{0.0, 0.0, M, V, c, dt};
    LbState s = lb_steady_state(m, in);
    in.alpha_rad = da;
    const LbOutput o = lb_step(m, s, in);
    const double expected = 4.0 * da / M;
    std::printf("alpha step: C_N^I %.5f vs 4 da/M %.5f (rel err %.1e, tol 1e-3); C_M %.5f vs -C_N/4 %.5f\n",
                o.cn_impulsive, expected, o.cn_impulsive / expected - 1, o.cm, -expected / 4);
    EXPECT_NEAR(o.cn_impulsive / expected, 1.0, 1e-3);
    EXPECT_NEAR(o.cm, -0.25 * o.cn_impulsive, 1e-3 * expected);
  }
  {
    const double dq = 0.01;  // non-dimensional q = theta_dot c / V
    LbInput in{0.0, 0.0, M, V, c, dt};
    LbState s = lb_steady_state(m, in);
    in.pitch_rate_rad_s = dq * V / c;
    const LbOutput o = lb_step(m, s, in);
    // The circulatory pitch-rate moment -(C_Na/16)(q - K'''_q) is still fully in deficiency at dS -> 0.
    std::printf("q step: C_N^I %.6f vs q/M %.6f; C_M %.6f vs -(7/12) q/M %.6f\n", o.cn_impulsive, dq / M, o.cm,
                -(7.0 / 12.0) * dq / M);
    EXPECT_NEAR(o.cn_impulsive / (dq / M), 1.0, 1e-3);
    EXPECT_NEAR(o.cm / (-(7.0 / 12.0) * dq / M), 1.0, 1e-3);
  }
}

TEST(LbIndicial, ImpulsivePartDecaysWithTheTimeConstantKalphaTimesChordOverSoundSpeed) {
  // Section 2c: after an alpha step C_N^I decays as exp(-t/T_a), T_a = 0.75 k_a c/a with
  // k_a = 1/[(1 - M) + (C_Na/2) M^2 beta (A1 b1 + A2 b2)] and C_Na = 2 pi, the note's (and Leishman's)
  // pi beta M^2 form; the flat plate's own slope 2 pi/beta would count Prandtl-Glauert in it twice.
  // A chord other than 1 m and a step much shorter than T_a: a slip in how c, V and M enter dt/T_a
  // shows as a wrong decay ratio.
  const LbModel m = test::flat_plate_model(IndicialForm::Compressible, LbMode::AttachedOnly);
  const double M = 0.5, a_snd = 340.0, V = M * a_snd, c = 0.27;
  const LbParameters& P = m.parameters();
  const double beta = std::sqrt(1 - M * M);
  const double k_a = 1.0 / ((1 - M) + math::kPi * M * M * beta * (P.A1 * P.b1 + P.A2 * P.b2));
  const double T_a = 0.75 * k_a * c / a_snd;
  const double dt = T_a / 200.0;
  LbInput in{0.0, 0.0, M, V, c, dt};
  LbState s = lb_steady_state(m, in);
  in.alpha_rad = deg_to_rad(0.5);
  double at_half = 0.0, at_one_and_half = 0.0;
  for (int i = 1; i <= 300; ++i) {
    const LbOutput o = lb_step(m, s, in);
    if (i == 100) at_half = o.cn_impulsive;
    if (i == 300) at_one_and_half = o.cn_impulsive;
  }
  const double ratio = at_one_and_half / at_half;
  std::printf("C_N^I(1.5 T_a) / C_N^I(0.5 T_a) = %.6f vs exp(-1) = %.6f (T_a = %.3e s, c = %.2f m, M = %.1f; tol 1e-6)\n",
              ratio, std::exp(-1.0), T_a, c, M);
  EXPECT_NEAR(ratio, std::exp(-1.0), 1e-6);
}

}  // namespace
}  // namespace rotorsim::aero
