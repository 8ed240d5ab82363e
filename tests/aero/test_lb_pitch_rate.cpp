// Validation: the response to a pitch-rate step about the quarter chord (alpha held, q = theta_dot c/V
// from 0 to Q) of the thin flat plate (C_Na = 2 pi / beta, Prandtl-Glauert) at M = 0.3, 0.5, 0.7, against
// the closed forms of leishman_beddoes.md section 2c written with C_Na = 2 pi, the form the note ties to
// Leishman's (k_alpha = 1/[(1 - M) + pi beta M^2 (A1 b1 + A2 b2)]):
//   k_q  = 1/[(1 - M) + 2 pi beta M^2 (A1 b1 + A2 b2)],     T_q  = 0.75 k_q T_I,  T_I = c/a,
//   k_mq = 7/[15 (1 - M) + 3 pi A5 b5 beta M^2],             T_mq = k_mq^2 T_I,
//   C_N^I,q = (T_q/M) lag_Tq(dq/dt),  C_M^I,q = -(7/12)(k_mq^2 T_I/M) lag_Tmq(dq/dt),
//   C_M^C,q = -(C_Na/16)(q - K'''_q), K'''_q the deficiency of q with time constant 1/(b5 beta^2) semichords,
// so the steady moment is the thin-aerofoil -pi Q/(8 beta) and the initial one piston theory's -(7/12) Q/M.
// The input step is made over the first step (input linear within a step): the closed forms below are
// the exact responses of each first-order lag to that ramp (section 1), so the tolerance is round-off.
#include "aero_test_util.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace rotorsim::aero {
namespace {

// Lag of the rate of a ramp 0 -> Q over [0, h] (rate Q/h, then 0) with time constant T, at t >= h.
double lagged_rate(double t, double Q, double h, double T) { return Q / h * (1.0 - std::exp(-h / T)) * std::exp(-(t - h) / T); }
// Low-pass lag (T dy/dt = x - y) of that ramp, at t >= h: y = Q - Q (T/h)(e^{h/T} - 1) e^{-t/T}.
double lagged_ramp(double t, double Q, double h, double T) { return Q - Q * (T / h) * std::expm1(h / T) * std::exp(-t / T); }

TEST(LbPitchRate, ImpulsiveKqKmqAndCirculatoryPitchRateMomentFollowTheirClosedForms) {
  const LbModel m = test::flat_plate_model(IndicialForm::Compressible, LbMode::AttachedOnly);
  const LbParameters& P = m.parameters();
  const double AB = P.A1 * P.b1 + P.A2 * P.b2;
  const double a_snd = 340.0, c = 0.27, Q = 0.01;
  for (const double M : {0.3, 0.5, 0.7}) {
    const double V = M * a_snd, beta = std::sqrt(1.0 - M * M), T_I = c / a_snd;
    const double cna = math::kTwoPi / beta;
    const double k_q = 1.0 / ((1.0 - M) + math::kTwoPi * beta * M * M * AB);
    const double k_mq = 7.0 / (15.0 * (1.0 - M) + 3.0 * math::kPi * P.A5 * P.b5 * beta * M * M);
    const double T_q = 0.75 * k_q * T_I, T_mq = k_mq * k_mq * T_I;
    const double T3_s = 1.0 / (P.b5 * beta * beta);  // K'''_q, semichords
    const double dt = T_mq / 50.0, ds = 2.0 * V * dt / c;
    LbInput in{0.0, 0.0, M, V, c, dt};
    LbState s = lb_steady_state(m, in);
    in.pitch_rate_rad_s = Q * V / c;
    double worst_cn = 0.0, worst_cm = 0.0, cm_end = 0.0;
    double cn_a = 0.0, cn_b = 0.0, cmi_a = 0.0, cmi_b = 0.0;
    const int n = static_cast<int>(std::ceil(std::max(30.0 * T3_s / ds, 30.0 * T_q / dt)));
    const int i_a = static_cast<int>(std::lround(T_mq / dt)), i_b = 2 * i_a;  // t = T_mq and 2 T_mq
    for (int i = 1; i <= n; ++i) {
      const double t = i * dt, sc = i * ds;
      const LbOutput o = lb_step(m, s, in);
      const double cn_iq = (T_q / M) * lagged_rate(t, Q, dt, T_q);
      const double cm_cq = -(cna / 16.0) * lagged_ramp(sc, Q, ds, T3_s);
      const double cm_iq = -(7.0 / 12.0) * (T_mq / M) * lagged_rate(t, Q, dt, T_mq);
      worst_cn = std::max(worst_cn, std::abs(o.cn_impulsive - cn_iq));
      worst_cm = std::max(worst_cm, std::abs(o.cm - (cm_cq + cm_iq)));
      // The measured time constants: C_N^I alone (alpha held), and C_M less the circulatory closed form.
      if (i == i_a) cn_a = o.cn_impulsive, cmi_a = o.cm - cm_cq;
      if (i == i_b) cn_b = o.cn_impulsive, cmi_b = o.cm - cm_cq;
      cm_end = o.cm;
    }
    const double span = (i_b - i_a) * dt;
    const double Tq_fit = span / std::log(cn_a / cn_b), Tmq_fit = span / std::log(cmi_a / cmi_b);
    const double cm_steady = -math::kPi * Q / (8.0 * beta);
    std::printf("M = %.1f: k_q %.4f, k_mq %.4f (note, C_Na = 2 pi); measured T_q/T_I %.4f vs 0.75 k_q %.4f, T_mq/T_I %.4f "
                "vs k_mq^2 %.4f\n", M, k_q, k_mq, Tq_fit / T_I, 0.75 * k_q, Tmq_fit / T_I, k_mq * k_mq);
    std::printf("         C_N^I vs closed form max |diff| %.1e, C_M %.1e (tol 1e-9 of Q/M = %.4f); steady C_M %.6f vs "
                "thin aerofoil -pi Q/(8 beta) %.6f\n", worst_cn, worst_cm, Q / M, cm_end, cm_steady);
    EXPECT_LT(worst_cn, 1e-9 * Q / M) << "M = " << M;
    EXPECT_LT(worst_cm, 1e-9 * Q / M) << "M = " << M;
    EXPECT_NEAR(Tq_fit / (0.75 * k_q * T_I), 1.0, 1e-6) << "M = " << M;
    EXPECT_NEAR(Tmq_fit / (k_mq * k_mq * T_I), 1.0, 1e-6) << "M = " << M;
    EXPECT_NEAR(cm_end / cm_steady, 1.0, 1e-9) << "M = " << M;  // 30 lag times: e^-30
  }
}

}  // namespace
}  // namespace rotorsim::aero
