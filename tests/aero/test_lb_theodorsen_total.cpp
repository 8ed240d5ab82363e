// Validation: the whole attached-flow response (circulatory + impulsive) of the flat plate pitching about
// the quarter chord at M -> 0, against Theodorsen (exact C(k) from Bessel functions), and against the
// closed-form frequency response of the L-B equations themselves (leishman_beddoes.md section 2b/2c at
// M = 0). This pins a known difference rather than an agreement: the impulsive terms of L-B are
// piston theory with an indicial decay (Lomax), and at M -> 0 they do not become thin-aerofoil apparent
// mass. With alpha = A e^{i w t}, k = w c/(2V), q = theta_dot c/V = 2 i k A, about c/4 (Theodorsen a = -1/2):
//
//   Theodorsen  C_L/A = 2 pi C(k)(1 + i k) + pi (i k - k^2/2),      C_M/A = -(pi/2) i k + (3 pi/16) k^2
//   L-B, M = 0  C_N/A = 2 pi C_LB(k)(1 + i k) + 6 i k - 3 k^2,
//               C_M/A = -(pi/4) i k b5/(b5 + i k) - (3/2) i k + (7/12)(49/225) 4 k^2
//
// (L-B: C_N^I,a = (4 T_a/M) alpha_dot -> 3 (c/V) alpha_dot as M -> 0 with k_a -> 1; C_N^I,q = (T_q/M) q_dot
// -> 0.75 (c/V) q_dot; C_M^I,a = -C_N^I,a/4; C_M^I,q -> -(7/12) k_mq^2 (c/V) q_dot, k_mq -> 7/15;
// C_M^C,q = -(C_Na/16)(q - K'''_q). C_LB = 1 - sum A_i i k/(i k + b_i).) So at M = 0:
//   * the impulsive lift is 6/pi = 1.91 times Theodorsen's non-circulatory lift, at every k;
//   * the pitch damping (the part of C_M in phase with q) is -[(pi/8) b5^2/(b5^2 + k^2) + 3/4] per unit q
//     against Theodorsen's -pi/4: 1.4549 times it at k = 0.05, 1.4541 at k = 0.2.
#include "aero_test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>

namespace rotorsim::aero {
namespace {

using cplx = std::complex<double>;
constexpr cplx kI(0.0, 1.0);

// Theodorsen's function C(k) = H1(2)(k) / (H1(2)(k) + i H0(2)(k)), H_n(2) = J_n - i Y_n.
cplx theodorsen(double k) {
  const cplx h0(std::cyl_bessel_j(0.0, k), -std::cyl_neumann(0.0, k));
  const cplx h1(std::cyl_bessel_j(1.0, k), -std::cyl_neumann(1.0, k));
  return h1 / (h1 + kI * h0);
}

// Complex amplitude (relative to A sin wt) of the cn and cm of a run, fitted over its last 2 of 8 cycles.
struct Response {
  cplx cn, cm, cn_impulsive;
};
Response pitch_response(const LbModel& m, double k, double mach) {
  const double V = 100.0, c = 1.0, A = math::deg_to_rad(0.5), omega = 2.0 * k * V / c;
  const int per = 4000;
  const double dt = math::kTwoPi / omega / per;
  LbInput in{0.0, A * omega, mach, V, c, dt};
  LbState s = lb_steady_state(m, in);
  cplx cn(0.0), cm(0.0), ci(0.0);
  for (int i = 1; i <= 8 * per; ++i) {
    const double t = i * dt;
    in.alpha_rad = A * std::sin(omega * t);
    in.pitch_rate_rad_s = A * omega * std::cos(omega * t);
    const LbOutput o = lb_step(m, s, in);
    if (i > 6 * per) {  // x = Im(X e^{i w t}) = |X| sin(wt + arg X): project on e^{-i w t}
      const cplx w = std::exp(-kI * (omega * t)) * (kI * 2.0 / (2.0 * per));
      cn += o.cn * w;
      cm += o.cm * w;
      ci += o.cn_impulsive * w;
    }
  }
  return {cn / A, cm / A, ci / A};
}

cplx lb_lift(double k, double A1, double b1, double A2, double b2) {
  const cplx ik = kI * k;
  const cplx c_lb = 1.0 - A1 * ik / (ik + b1) - A2 * ik / (ik + b2);
  return math::kTwoPi * c_lb * (1.0 + ik) + 6.0 * ik - 3.0 * k * k;
}
cplx lb_moment(double k, double b5) {
  const cplx ik = kI * k;
  return -(math::kPi / 4.0) * ik * b5 / (b5 + ik) - 1.5 * ik + (7.0 / 12.0) * (49.0 / 225.0) * 4.0 * k * k;
}
cplx theodorsen_lift(double k) {
  const cplx ik = kI * k;
  return math::kTwoPi * theodorsen(k) * (1.0 + ik) + math::kPi * (ik - 0.5 * k * k);
}
cplx theodorsen_moment(double k) { return -(math::kPi / 2.0) * kI * k + (3.0 * math::kPi / 16.0) * k * k; }

TEST(LbTheodorsenTotal, TheodorsenFunctionFromBesselFunctionsMatchesTheNoteTable) {
  // Section 5b [computed]: exact F, G at k = 0.05, 0.1, 0.2, 0.5, 1 (4 decimals).
  const double ks[] = {0.05, 0.1, 0.2, 0.5, 1.0};
  const double F[] = {0.9090, 0.8319, 0.7276, 0.5979, 0.5394}, G[] = {-0.1306, -0.1723, -0.1886, -0.1507, -0.1003};
  double worst = 0.0;
  for (int i = 0; i < 5; ++i) {
    const cplx c = theodorsen(ks[i]);
    worst = std::max({worst, std::abs(c.real() - F[i]), std::abs(c.imag() - G[i])});
  }
  std::printf("C(k) from H0(2), H1(2) vs the note's table at 5 k: max |diff| %.1e (tol 6e-5: 4 decimals)\n", worst);
  EXPECT_LT(worst, 6e-5);
}

TEST(LbTheodorsenTotal, AtMachZeroPitchDampingIs1point455TimesTheodorsenAndImpulsiveLift6OverPi) {
  // Jones constants, so that the circulatory part is Theodorsen's within 2 % (LbTheodorsen) and what
  // remains is the impulsive part; the moment about c/4 has no circulatory part, so its ratio is the
  // same with the L-B constants (printed as well).
  const LbModel jones = test::flat_plate_model(IndicialForm::IncompressibleWagner, LbMode::AttachedOnly);
  const LbModel lbc = test::flat_plate_model(IndicialForm::Compressible, LbMode::AttachedOnly);
  const LbParameters& P = jones.parameters();
  for (const double k : {0.05, 0.1, 0.2}) {
    const Response r = pitch_response(jones, k, 0.0);
    const Response rc = pitch_response(lbc, k, 0.0);
    const cplx lift_lb = lb_lift(k, P.A1, P.b1, P.A2, P.b2), mom_lb = lb_moment(k, P.b5);
    const cplx lift_th = theodorsen_lift(k), mom_th = theodorsen_moment(k);
    // The run against the closed form of its own equations (second method): the impulsive rates are
    // backward differences over a step, half a step late: w dt/2 = pi/4000 = 8e-4 of phase.
    const double e_lift = std::abs(r.cn - lift_lb) / std::abs(lift_lb), e_mom = std::abs(r.cm - mom_lb) / std::abs(mom_lb);
    // Pitch damping: the part of C_M in phase with q = 2 i k A, per unit q.
    const double damp = r.cm.imag() / (2.0 * k), damp_c = rc.cm.imag() / (2.0 * k);
    const double damp_lb = mom_lb.imag() / (2.0 * k), damp_th = mom_th.imag() / (2.0 * k);
    const cplx nc_ratio = r.cn_impulsive / (math::kPi * (kI * k - 0.5 * k * k));
    std::printf("k = %.2f, M = 0: C_M damping per q %.4f (L-B constants %.4f) vs L-B closed form %.4f and Theodorsen %.4f: "
                "%.4f x Theodorsen (closed form %.4f; band 1.44..1.47)\n",
                k, damp, damp_c, damp_lb, damp_th, damp / damp_th, damp_lb / damp_th);
    std::printf("   C_M in phase with alpha %.5f vs Theodorsen %.5f; |C_N| %.4f at %.2f deg vs Theodorsen %.4f at %.2f deg "
                "(x %.4f); impulsive C_N / Theodorsen's non-circulatory %.4f %+.4fi (6/pi = %.4f)\n",
                r.cm.real(), mom_th.real(), std::abs(r.cn), math::rad_to_deg(std::arg(r.cn)), std::abs(lift_th),
                math::rad_to_deg(std::arg(lift_th)), std::abs(r.cn) / std::abs(lift_th), nc_ratio.real(),
                nc_ratio.imag(), 6.0 / math::kPi);
    std::printf("   run vs L-B closed form: lift %.1e, moment %.1e (relative, tol 2e-3)\n", e_lift, e_mom);
    EXPECT_LT(e_lift, 2e-3);
    EXPECT_LT(e_mom, 2e-3);
    // The pinned difference. Closed form 1.4541..1.4549 over k = 0.05..0.2; the band is +-1 % about it,
    // so a change of 2 % in the impulsive alpha moment (2/3 of the damping) leaves it.
    EXPECT_GT(damp / damp_th, 1.44);
    EXPECT_LT(damp / damp_th, 1.47);
    EXPECT_NEAR(damp_c / damp, 1.0, 1e-3);  // independent of the indicial constants
    EXPECT_NEAR(std::abs(nc_ratio - 6.0 / math::kPi), 0.0, 6e-3);  // 6/pi within the half-step lag (3e-3 rel)
  }
}

TEST(LbTheodorsenTotal, PitchingMomentAtMachAboveZeroFollowsTheCompressibleClosedForm) {
  // M -> 0 is a limit of the compressible terms, not a special case: the same closed form with the
  // M-dependent constants of section 2c (C_Na = 2 pi in k_a, k_mq; the plate's C_Na = 2 pi/beta in the
  // circulatory moment; lag factors 1/(1 + i w T), w T_a = 1.5 k k_a M, w T_mq = 2 k k_mq^2 M):
  //   C_M/A = -(C_Na/16) 2ik b5 beta^2/(b5 beta^2 + ik) - 0.75 k_a 2ik/(1 + i w T_a)
  //           + (7/3) k_mq^2 k^2/(1 + i w T_mq).
  // The damping grows with M through k_a = 1/[(1 - M) + ...] already to first order (1.3 % at M = 0.02);
  // M = 0.3 and 0.5 are printed for the rotor (no Theodorsen counterpart there: compressible).
  const LbModel m = test::flat_plate_model(IndicialForm::Compressible, LbMode::AttachedOnly);
  const LbParameters& P = m.parameters();
  const double AB = P.A1 * P.b1 + P.A2 * P.b2, k = 0.1;
  const double d0 = pitch_response(m, k, 0.0).cm.imag() / (2 * k);
  for (const double M : {0.02, 0.3, 0.5}) {
    const double beta = std::sqrt(1 - M * M), cna = math::kTwoPi / beta;
    const double k_a = 1.0 / ((1 - M) + math::kPi * beta * M * M * AB);
    const double k_mq = 7.0 / (15.0 * (1 - M) + 3.0 * math::kPi * P.A5 * P.b5 * beta * M * M);
    const cplx ik = kI * k;
    const double b5b2 = P.b5 * beta * beta;
    const cplx expect = -(cna / 16.0) * 2.0 * ik * b5b2 / (b5b2 + ik) - 0.75 * k_a * 2.0 * ik / (1.0 + kI * (1.5 * k * k_a * M)) +
                        (7.0 / 3.0) * k_mq * k_mq * k * k / (1.0 + kI * (2.0 * k * k_mq * k_mq * M));
    const cplx got = pitch_response(m, k, M).cm;
    const double d = got.imag() / (2 * k), e = std::abs(got - expect) / std::abs(expect);
    std::printf("k = %.1f, M = %.2f: C_M damping per q %.4f vs closed form %.4f (M = 0: %.4f, x %.4f; Theodorsen "
                "incompressible -pi/4 = %.4f); |C_M - closed form| %.1e relative (tol 2e-3)\n",
                k, M, d, expect.imag() / (2 * k), d0, d / d0, -math::kPi / 4.0, e);
    EXPECT_LT(e, 2e-3) << "M = " << M;
  }
}

}  // namespace
}  // namespace rotorsim::aero
