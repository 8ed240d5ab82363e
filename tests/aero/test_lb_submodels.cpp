// Validation: each Leishman-Beddoes dynamic-stall sub-model on the response it shapes, on the synthetic
// aerofoil of lb_synthetic.hpp (piecewise-linear f, C_Na = 2 pi, alpha0 = 0), at M = 0 and without the
// shed-wake lag so that each sub-model is seen alone. Expectations come from the equations of
// leishman_beddoes.md (section 1: each lag is the first-order system T dy/ds = x - y; section 2d/2e)
// in closed form or integrated as ODEs with RK4 at 1/1000 semichord: nothing of lb_step is reused.
//
// At M = 0 the impulsive alpha part is instantaneous (T_alpha = 0.75 k_alpha c/a -> 0) and equals
// (4 T_alpha/M) alpha_dot = 3 k_alpha (c/V) alpha_dot = 6 dalpha/ds (k_alpha = 1, section 2c), so a ramp
// of r rad per semichord carries C_N^P = 2 pi alpha + 6 r: the separation angle alpha_f = C'_N / C_Na
// leads alpha by (3/pi) r and the pressure lag takes T_p r off it.
#include "lb_synthetic.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <functional>

namespace rotorsim::aero {
namespace {

using math::deg_to_rad;
using math::rad_to_deg;
using test::Knot;
using test::SynParams;

constexpr double kImpulsiveAdvance = 3.0 / math::kPi;  // semichords: 6 r / C_Na over r

// C'_N(s) = C_N^P - D_p for the ramp alpha = r s from rest (M = 0): C_N^P = a s + b with a = 2 pi r and
// b = 6 r. The step makes the jump b over its first step (its input is linear within a step), so on
// [0, h] the slope is m1 = a + b/h and after it a. The deficiency D of T dC'/ds = C_N^P - C' obeys
// dD/ds = dC_N^P/ds - D/T: D(h) = T m1 (1 - e^{-h/T}), D(s) = T a + (D(h) - T a) e^{-(s - h)/T}.
double ramp_cn_prime(double s, double r, double Tp, double h) {
  const double a = math::kTwoPi * r, b = 6.0 * r, m1 = a + b / h;
  const double Dh = Tp * m1 * (1.0 - std::exp(-h / Tp));
  const double D = Tp * a + (Dh - Tp * a) * std::exp(-(s - h) / Tp);
  return a * s + b - D;
}

// sigma1 by the rules of leishman_beddoes.md section 2e (OpenFAST baseline, order as there):
// separating: 2 toward alpha0, 1 without LESF, 2 (f'' <= 0.7) or 1.75 with it; reattaching: 0.5 without
// LESF, 0.25 while the vortex is on the chord, 0.75 moving away from alpha0 (the later rule wins).
double sigma1_rule(bool separating, bool away, bool lesf, bool vortex_on_chord, double fpp) {
  if (separating) {
    if (!away) return 2.0;
    if (!lesf) return 1.0;
    return fpp <= 0.7 ? 2.0 : 1.75;
  }
  double s = 1.0;
  if (!lesf) s = 0.5;
  if (vortex_on_chord) s = 0.25;
  if (away) s = 0.75;
  return s;
}

// Plain RK4 of the pressure and boundary-layer lags from a converged state (C'_N = C_N^P, f'' = f'),
// for a given alpha(s), its slope and "vortex on the chord": T_p dC'/ds = C_N^P - C',
// (T_f/sigma1) df''/ds = f'(C'/C_Na) - f'', C_N^P = C_Na alpha + 6 dalpha/ds (M = 0).
struct LagRef {
  double cn_prime, fpp;
};
std::vector<LagRef> lag_reference(const std::function<double(double)>& alpha, double dalpha_ds, double s0,
                                  double s1, double h_out, const SynParams& sp, bool vortex_on_chord) {
  const double h = 1e-3;
  auto rhs = [&](double s, const LagRef& y) {
    const double a = alpha(s);
    const double cnp = test::kSynCnAlpha * a + 6.0 * dalpha_ds;
    const double fp = test::syn_f(y.cn_prime / test::kSynCnAlpha);
    const bool separating = fp < y.fpp;  // TESF: f'' decreasing (section 2e)
    const bool away = dalpha_ds * a > 0.0;
    const bool lesf = y.cn_prime > sp.cn1;
    const double sg = sigma1_rule(separating, away, lesf, vortex_on_chord, y.fpp);
    return LagRef{(cnp - y.cn_prime) / sp.Tp, sg * (fp - y.fpp) / sp.Tf};
  };
  LagRef y{test::kSynCnAlpha * alpha(s0), test::syn_f(alpha(s0))};
  std::vector<LagRef> out{y};
  const long n_out = std::lround((s1 - s0) / h_out), sub = std::lround(h_out / h);
  double s = s0;
  for (long i = 0; i < n_out; ++i) {
    for (long j = 0; j < sub; ++j) {
      const LagRef k1 = rhs(s, y);
      const LagRef k2 = rhs(s + 0.5 * h, {y.cn_prime + 0.5 * h * k1.cn_prime, y.fpp + 0.5 * h * k1.fpp});
      const LagRef k3 = rhs(s + 0.5 * h, {y.cn_prime + 0.5 * h * k2.cn_prime, y.fpp + 0.5 * h * k2.fpp});
      const LagRef k4 = rhs(s + h, {y.cn_prime + h * k3.cn_prime, y.fpp + h * k3.fpp});
      y.cn_prime += h / 6.0 * (k1.cn_prime + 2 * k2.cn_prime + 2 * k3.cn_prime + k4.cn_prime);
      y.fpp += h / 6.0 * (k1.fpp + 2 * k2.fpp + 2 * k3.fpp + k4.fpp);
      s = s0 + (static_cast<double>(i) * sub + j + 1) * h;
    }
    out.push_back(y);
  }
  return out;
}

double cn_prime_of(const LbState& s) { return s.cn_p - s.d_p; }

TEST(LbSubmodel, PressureLagTpDelaysTheSeparationAngleAndTheOnsetOnARamp) {
  // Ramp 0.1 deg per semichord at M = 0 through C_N1 = 0.8 while still attached (f = 1 below 10 deg).
  SynParams sp;
  sp.cn1 = 0.8;
  const LbModel m = test::synthetic_model(sp);
  const double ds = 0.05, r = deg_to_rad(0.1);
  const test::SynRun run = test::run_synthetic(m, {{0.0, 0.0}, {90.0, 9.0}}, ds);
  double worst = 0.0, s_on_code = -1.0;
  for (std::size_t i = 0; i < run.s.size(); ++i) {
    worst = std::max(worst, std::abs(cn_prime_of(run.state[i]) - ramp_cn_prime(run.s[i], r, sp.Tp, ds)));
    if (s_on_code < 0.0 && run.state[i].tau_v > 0.0) s_on_code = run.s[i] - run.state[i].tau_v;
  }
  // Onset where the closed-form C'_N reaches C_N1 (bisection; C'_N increases).
  double lo = 0.0, hi = 90.0;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (ramp_cn_prime(mid, r, sp.Tp, ds) < sp.cn1 ? lo : hi) = mid;
  }
  const double s_on = 0.5 * (lo + hi);
  // Delay of C'_N behind C_N^P at the end (90 semichords = 53 T_p: transient e^-53): (C_N^P - C'_N)/(dC_N^P/ds).
  const LbState& e = run.state.back();
  const double delay = (e.cn_p - cn_prime_of(e)) / (math::kTwoPi * r);
  // Without the lag the onset would be where C_N^P = 2 pi r s + 6 r reaches C_N1.
  const double s_on_unlagged = (sp.cn1 - 6.0 * r) / (math::kTwoPi * r);
  std::printf("T_p: C'_N vs closed-form first-order lag of the ramp, max |diff| %.2e (tol 1e-9); delay of C'_N "
              "behind C_N^P %.6f semichords vs T_p %.2f (tol 1e-6)\n", worst, delay, sp.Tp);
  std::printf("     onset (C'_N = C_N1 = %.2f) at s = %.4f vs closed form %.4f (tol 1e-3; %.4f without the lag)\n",
              sp.cn1, s_on_code, s_on, s_on_unlagged);
  EXPECT_LT(worst, 1e-9);
  EXPECT_NEAR(delay, sp.Tp, 1e-6);
  EXPECT_NEAR(s_on_code, s_on, 1e-3);
}

TEST(LbSubmodel, BoundaryLayerLagTfDelaysTheSeparationPointBehindTheStaticCurveOnASlowRamp) {
  // 0.1 deg per semichord through the linear segment of f (10..25 deg) without leading-edge separation:
  // separating and moving away from alpha0, sigma1 = 1 (section 2e), T_f = 3 semichords.
  const SynParams sp;
  const LbModel m = test::synthetic_model(sp);
  const double ds = 0.05, r_deg = 0.1, r = deg_to_rad(r_deg);
  const test::SynRun run = test::run_synthetic(m, {{0.0, 0.0}, {220.0, 22.0}}, ds);
  // alpha_f = C'_N / C_Na (exact closed form above); f' = f(alpha_f) is linear in s once alpha_f > 10 deg:
  // slope m_s = -0.06 r_deg per semichord, from s_a where alpha_f = 10 deg (the T_p transient, e^{-s_a/T_p}
  // with s_a ~ 100, is gone). The lag T_f df''/ds = f' - f'' of that ramp from f'' = f' = 1 at s_a:
  //   f''(s) = f'(s) - T_f m_s (1 - e^{-(s - s_a)/T_f}).
  const double m_s = -test::kSynSlopePerDeg * r_deg;
  double lo = 0.0, hi = 220.0;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (ramp_cn_prime(mid, r, sp.Tp, ds) / test::kSynCnAlpha < deg_to_rad(10.0) ? lo : hi) = mid;
  }
  const double s_a = 0.5 * (lo + hi);
  double worst_fp = 0.0, worst_fpp = 0.0, worst_cn = 0.0;
  for (std::size_t i = 0; i < run.s.size(); ++i) {
    const double s = run.s[i], a = run.alpha[i];
    const double fp = test::syn_f(ramp_cn_prime(s, r, sp.Tp, ds) / test::kSynCnAlpha);
    const double fpp = s <= s_a ? 1.0 : fp - sp.Tf * m_s * (1.0 - std::exp(-(s - s_a) / sp.Tf));
    const LbState& st = run.state[i];
    const LbOutput& o = run.out[i];
    worst_fp = std::max(worst_fp, std::abs(st.f_prime - fp));
    worst_fpp = std::max(worst_fpp, std::abs(st.f_pp - fpp));
    // Kirchhoff normal force of the lagged point (no shed wake: C_N^C = C_Na alpha) plus the impulsive
    // part and the vortex lift (fed by C_V before onset; not this test's subject, taken from the state).
    const double cn_expected = test::kSynCnAlpha * a * test::kirchhoff_factor(fpp) + o.cn_impulsive + st.cn_v;
    worst_cn = std::max(worst_cn, std::abs(o.cn - cn_expected));
  }
  // Delays at the end (alpha = 22 deg, 40 T_f after s_a): behind f' in semichords, and behind the static
  // curve f(alpha(s)) (hand: T_f + T_p - 3/pi = 3 + 1.7 - 0.955 = 3.745 semichords).
  const LbState& e = run.state.back();
  const double delay_fp = (e.f_pp - e.f_prime) / m_s * -1.0;
  const double alpha_static_deg = test::kSynAlphaAttachedDeg + (1.0 - e.f_pp) / test::kSynSlopePerDeg;
  const double delay_static = run.s.back() - alpha_static_deg / r_deg;
  const double expect_static = sp.Tf + sp.Tp - kImpulsiveAdvance;
  // Tolerances: f'' and f' are exact for input linear within a step, except in the one step holding
  // the kink of f' at s_a, which the recursion takes as its chord: at most |m_s| ds / 4 = 7.5e-5 there.
  const double tol_fpp = std::abs(m_s) * ds / 4.0 + 1e-9;
  std::printf("T_f: f' vs f(C'_N/C_Na) max |diff| %.1e (tol 1e-9); f'' vs the closed-form lag max |diff| %.2e "
              "(tol %.1e)\n", worst_fp, worst_fpp, tol_fpp);
  std::printf("     delay of f'' behind f' %.4f semichords vs T_f %.1f; behind static f(alpha) %.4f vs "
              "T_f + T_p - 3/pi = %.4f (tol 0.02)\n", delay_fp, sp.Tf, delay_static, expect_static);
  std::printf("     cn vs C_Na alpha K(f'') + C_N^I + C_N^v max |diff| %.2e (tol 2e-4: the f'' tolerance through K)\n",
              worst_cn);
  EXPECT_LT(worst_fp, 1e-9);
  EXPECT_LT(worst_fpp, tol_fpp);
  EXPECT_NEAR(delay_fp, sp.Tf, 0.02);  // 1e-4 / |m_s| = 0.017 semichords from the f'' tolerance
  EXPECT_NEAR(delay_static, expect_static, 0.02);
  EXPECT_LT(worst_cn, 2e-4);
}

TEST(LbSubmodel, ChordForceIsTheLeadingEdgeSuctionOfTheLaggedSeparationPoint) {
  // L-B 1989 (leishman_beddoes.md section 2d): C_C = eta C_Na alpha_E^2 sqrt(f''). Static values (held,
  // f'' = f), by hand with eta = 0.95, C_Na = 2 pi: 5 deg (f = 1) 0.0454567; 15 deg (f = 0.7) 0.342286;
  // 20 deg (f = 0.4) 0.459990.
  const SynParams sp;
  const LbModel m = test::synthetic_model(sp);
  const double held_deg[] = {5.0, 15.0, 20.0}, held_cc[] = {0.0454567, 0.342286, 0.459990};
  double worst_static = 0.0;
  for (int k = 0; k < 3; ++k) {
    const test::SynRun h = test::run_synthetic(m, {{0.0, 0.0}, {10.0, held_deg[k]}, {200.0, held_deg[k]}}, 0.05);
    worst_static = std::max(worst_static, std::abs(h.out.back().cc - held_cc[k]));
  }
  // Dynamic: the slow ramp of the T_f test; the chord force follows the lagged f'' (closed form there),
  // not the static curve at alpha: the dynamic term eta C_Na alpha^2 (sqrt(f'') - sqrt(f(alpha))).
  const double ds = 0.05, r_deg = 0.1, r = deg_to_rad(r_deg), m_s = -test::kSynSlopePerDeg * r_deg;
  const test::SynRun run = test::run_synthetic(m, {{0.0, 0.0}, {220.0, 22.0}}, ds);
  double lo = 0.0, hi = 220.0;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (ramp_cn_prime(mid, r, sp.Tp, ds) / test::kSynCnAlpha < deg_to_rad(10.0) ? lo : hi) = mid;
  }
  const double s_a = 0.5 * (lo + hi);
  double worst_dyn = 0.0, dyn_max = 0.0;
  for (std::size_t i = 0; i < run.s.size(); ++i) {
    const double s = run.s[i], a = run.alpha[i];
    const double fp = test::syn_f(ramp_cn_prime(s, r, sp.Tp, ds) / test::kSynCnAlpha);
    const double fpp = s <= s_a ? 1.0 : fp - sp.Tf * m_s * (1.0 - std::exp(-(s - s_a) / sp.Tf));
    const double cc_static = sp.eta * test::kSynCnAlpha * a * a * std::sqrt(test::syn_f(a));
    const double dyn_expected = sp.eta * test::kSynCnAlpha * a * a * (std::sqrt(fpp) - std::sqrt(test::syn_f(a)));
    worst_dyn = std::max(worst_dyn, std::abs((run.out[i].cc - cc_static) - dyn_expected));
    dyn_max = std::max(dyn_max, std::abs(dyn_expected));
  }
  // With the shed wake and a pitch rate (M = 0.3, 12 + 10 sin deg, k = 0.1 on a 1 m chord): alpha_E is
  // no longer alpha; it is C_N^C / C_Na. The same form must hold step by step, with f'' from the state.
  const LbModel mw = test::synthetic_model(sp, {LbMode::Full, true});
  const double V = 0.3 * 340.0, c = 1.0, dt = 1e-4, omega = 2.0 * 0.1 * V / c;
  LbInput in{deg_to_rad(12.0), deg_to_rad(10.0) * omega, 0.3, V, c, dt};
  LbState st = lb_steady_state(mw, in);
  double worst_form = 0.0, fpp_min = 1.0;
  for (int i = 1; i <= static_cast<int>(3 * math::kTwoPi / omega / dt); ++i) {
    in.alpha_rad = deg_to_rad(12.0 + 10.0 * std::sin(omega * i * dt));
    in.pitch_rate_rad_s = deg_to_rad(10.0) * omega * std::cos(omega * i * dt);
    const LbOutput o = lb_step(mw, st, in);
    const double a_e = o.cn_circulatory / test::kSynCnAlpha;
    worst_form = std::max(worst_form, std::abs(o.cc - sp.eta * o.cn_circulatory * a_e * std::sqrt(st.f_pp)));
    fpp_min = std::min(fpp_min, st.f_pp);
  }
  std::printf("chord force: held 5/15/20 deg vs eta C_Na alpha^2 sqrt(f) by hand max |diff| %.1e (tol 1e-6)\n",
              worst_static);
  std::printf("             slow ramp: dynamic term cc - cc_static(alpha) vs eta C_Na alpha^2 (sqrt f'' - sqrt f) "
              "max |diff| %.2e (tol 1e-4; the term reaches %.4f)\n", worst_dyn, dyn_max);
  std::printf("             shed wake + pitch, M = 0.3 (f'' down to %.2f): cc vs eta C_N^C alpha_E sqrt(f'') max |diff| "
              "%.2e (tol 1e-5: table interpolation)\n", fpp_min, worst_form);
  EXPECT_LT(worst_static, 1e-6);  // the hand values are rounded to 6 digits
  // The f'' tolerance of the T_f test (|m_s| ds/4) through eta C_Na alpha^2 / (2 sqrt f''): < 1e-4.
  EXPECT_LT(worst_dyn, 1e-4);
  EXPECT_GT(dyn_max, 5e-3);  // the dynamic term is there and far above the tolerance
  EXPECT_LT(fpp_min, 0.5);
  EXPECT_LT(worst_form, 1e-5);
}

// Up at 0.1 deg per semichord to 24 deg, held 150 semichords (every lag converged), down at 0.1 deg per
// semichord to 10.5 deg: the downstroke reattaches (f' rising) while moving toward alpha0.
struct ReattachCase {
  const char* name;
  SynParams sp;
  bool vortex_on_chord;  // during the downstroke
  double sigma1;         // section 2e on the downstroke
  bool trajectory;       // compare with the RK4 reference (the rules' readings agree over the whole downstroke)
};

TEST(LbSubmodel, Sigma1SlowsReattachmentTwofoldAndFourfoldWhileTheVortexIsOnTheChord) {
  const double ds = 0.05, r_deg = 0.1;
  const double s_up = 240.0, s_down = 390.0, s_end = s_down + (24.0 - 10.5) / r_deg;
  const std::vector<Knot> knots = {{0.0, 0.0}, {s_up, 24.0}, {s_down, 24.0}, {s_end, 10.5}};
  SynParams none;  // C_N1 = 10: no leading-edge separation, no vortex
  SynParams on_chord;  // onset near alpha_f = 9.1 deg on the upstroke, T_VL = 600: still on the chord
  on_chord.cn1 = 1.0;
  on_chord.Tvl = 600.0;
  SynParams passed;  // onset above alpha_f = 20 deg, T_VL = 5: passed long before the downstroke; LESF
  passed.cn1 = test::kSynCnAlpha * deg_to_rad(20.0);  // ends at alpha_f = 20 deg (the readings differ above)
  passed.Tvl = 5.0;
  const ReattachCase cases[] = {{"no vortex", none, false, 0.5, true},
                                {"vortex on the chord", on_chord, true, 0.25, true},
                                {"vortex passed", passed, false, 0.5, false}};
  for (const ReattachCase& c : cases) {
    const LbModel m = test::synthetic_model(c.sp);
    const test::SynRun run = test::run_synthetic(m, knots, ds);
    const std::size_t i_down = static_cast<std::size_t>(std::lround(s_down / ds)) - 1;
    const LbState& at_down = run.state[i_down];
    // Downstroke slope of f' (after the T_p transient): +0.06 r_deg per semichord; the asymptotic delay
    // of f'' behind f' is T_f / sigma1 (hand: 6 and 12 semichords).
    const double m_s = test::kSynSlopePerDeg * r_deg;
    const LbState& e = run.state.back();
    const double delay = (e.f_prime - e.f_pp) / m_s;
    const double expect = c.sp.Tf / c.sigma1;
    double worst = 0.0;
    if (c.trajectory) {
      auto alpha = [&](double s) { return test::knot_alpha_rad(knots, s); };
      const std::vector<LagRef> ref =
          lag_reference(alpha, -deg_to_rad(r_deg), s_down, s_end, ds, c.sp, c.vortex_on_chord);
      for (std::size_t k = 1; k < ref.size(); ++k)
        worst = std::max(worst, std::abs(run.state[i_down + k].f_pp - ref[k].fpp));
    }
    std::printf("sigma1, %s: at the downstroke start |f'' - f'| %.1e, tau_v %.1f (T_VL %.0f); at the end tau_v "
                "%.1f, delay of f'' behind f' %.3f semichords vs T_f/sigma1 = %.1f/%.2f = %.1f (tol 0.05)",
                c.name, std::abs(at_down.f_pp - at_down.f_prime), at_down.tau_v, c.sp.Tvl, e.tau_v, delay,
                c.sp.Tf, c.sigma1, expect);
    // Tolerance of the trajectory: the step spreads the impulsive jump -6 r at the downstroke start over
    // its first step (input linear within a step), which the reference takes as a jump: up to
    // 6 r ds / (2 T_p) = 1.5e-4 in C'_N, times df/dC'_N = 0.06 (180/pi)/(2 pi) = 0.55 in f', decaying.
    if (c.trajectory) std::printf("; f'' vs RK4 reference max |diff| %.2e (tol 2e-4)", worst);
    std::printf("\n");
    EXPECT_LT(std::abs(at_down.f_pp - at_down.f_prime), 1e-9) << c.name;  // the case starts converged
    EXPECT_EQ(e.tau_v > 0.0 && e.tau_v <= c.sp.Tvl, c.vortex_on_chord) << c.name;
    EXPECT_NEAR(delay, expect, 0.05) << c.name;
    if (c.trajectory) {
      EXPECT_LT(worst, 2e-4) << c.name;
    }
  }
}

TEST(LbSubmodel, VortexLiftBuildsWhileOnTheChordAndDecaysFasterAfterItPassesAtTvl) {
  // Fast ramp (2 deg per semichord) to 24 deg, held: onset at C'_N = C_N1 = 1 (alpha_f = 9.1 deg, still
  // attached), then separation feeds the vortex. Short T_p = 0.5 and T_f = 0.25 so that the feed C_V is
  // constant within ~10 semichords of the hold (f'' reattaches there, sigma1 = 0.25 with the vortex on
  // the chord: T_f/sigma1 = 1); T_V = 6, T_VL = 30. Section 2e, as the step documents it:
  //   on the chord (0 <= tau_v <= T_VL): dC_N^v/ds = -C_N^v/T_V + dC_V/ds;
  //   after the passage at tau_v = T_VL: dC_N^v/ds = -2 C_N^v/T_V (T_V halved, not confirmed);
  //   C_M^v = -x_cp (1 - cos(pi tau_v/T_VL)) C_N^v, x_cp = 0.2.
  // The feed C_V = C_N^C (1 - K(f'')) is taken from the run (C_N^C output, f'' state; the feed itself is
  // checked by LbDynamicStall.VortexFeedIsTheKirchhoffDeficitOfTheLaggedSeparationPoint and f'' above);
  // the onset is the closed-form C'_N of the ramp reaching C_N1. The vortex ODE is integrated with RK4
  // (20 sub-steps per step, C_V linear within a step as the step assumes).
  SynParams sp;
  sp.Tp = 0.5, sp.Tf = 0.25, sp.Tv = 6.0, sp.Tvl = 30.0, sp.cn1 = 1.0;
  const LbModel m = test::synthetic_model(sp);
  const double ds = 0.02, r = deg_to_rad(2.0), x_cp = 0.2;
  const test::SynRun run = test::run_synthetic(m, {{0.0, 0.0}, {12.0, 24.0}, {80.0, 24.0}}, ds);
  double lo = 0.0, hi = 12.0;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (ramp_cn_prime(mid, r, sp.Tp, ds) < sp.cn1 ? lo : hi) = mid;
  }
  const double s_on = 0.5 * (lo + hi), s_pass = s_on + sp.Tvl;
  double n_ref = 0.0, cv_prev = 0.0, s_prev = 0.0;
  double worst_cn = 0.0, worst_cm = 0.0, cnv_max = 0.0, cn_max = 0.0;
  std::vector<double> cnv_code;
  for (std::size_t i = 0; i < run.s.size(); ++i) {
    const LbOutput& o = run.out[i];
    const double fpp = run.state[i].f_pp, s = run.s[i];
    const double cv = o.cn_circulatory * (1.0 - test::kirchhoff_factor(fpp));
    const double dcv_ds = (cv - cv_prev) / ds;
    const int sub = 20;
    for (int j = 0; j < sub; ++j) {
      const double a = s_prev + ds * j / sub, b = s_prev + ds * (j + 1) / sub;
      // Split a sub-step at the passage so that each piece has one right-hand side.
      const double pieces[3] = {a, std::clamp(s_pass, a, b), b};
      for (int p = 0; p < 2; ++p) {
        const double h = pieces[p + 1] - pieces[p];
        if (h <= 0.0) continue;
        const bool on = pieces[p] < s_pass;
        auto f = [&](double y) { return on ? -y / sp.Tv + dcv_ds : -2.0 * y / sp.Tv; };
        const double k1 = f(n_ref), k2 = f(n_ref + 0.5 * h * k1), k3 = f(n_ref + 0.5 * h * k2), k4 = f(n_ref + h * k3);
        n_ref += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
      }
    }
    cv_prev = cv;
    s_prev = s;
    // The run's vortex lift: total minus the Kirchhoff normal force of f'' and the impulsive part; its
    // moment: total minus the impulsive alpha moment -C_N^I/4 (no pitch rate, K0 = K1 = K2 = 0).
    const double cnv = o.cn - o.cn_impulsive - o.cn_circulatory * test::kirchhoff_factor(fpp);
    const double cmv = o.cm + 0.25 * o.cn_impulsive;
    const double travel = s > s_on ? std::min((s - s_on) / sp.Tvl, 1.0) : 0.0;
    worst_cn = std::max(worst_cn, std::abs(cnv - n_ref));
    worst_cm = std::max(worst_cm, std::abs(cmv - (-x_cp * (1.0 - std::cos(math::kPi * travel)) * n_ref)));
    cnv_max = std::max(cnv_max, cnv);
    cn_max = std::max(cn_max, o.cn);
    cnv_code.push_back(cnv);
  }
  // Decay rates of the run's vortex lift, hand values: 1/T_V on the chord once the feed is constant
  // (s = 24..33, before s_pass = 34.1), 2/T_V after the passage (s = 37..70).
  auto rate = [&](double s0, double s1) {
    const std::size_t i0 = static_cast<std::size_t>(std::lround(s0 / ds)) - 1, i1 = static_cast<std::size_t>(std::lround(s1 / ds)) - 1;
    return -std::log(cnv_code[i1] / cnv_code[i0]) / (s1 - s0);
  };
  const double rate_on = rate(24.0, 33.0), rate_off = rate(37.0, 70.0);
  const double cn_static = test::kSynCnAlpha * deg_to_rad(24.0) * test::kirchhoff_factor(test::syn_f(deg_to_rad(24.0)));
  std::printf("vortex: onset s = %.4f (closed form), passage s = %.4f; C_N^v peak %.3f, cn peak %.3f vs static %.3f at "
              "24 deg\n", s_on, s_pass, cnv_max, cn_max, cn_static);
  std::printf("        C_N^v vs RK4 of the vortex ODE max |diff| %.2e (tol 1e-5); C_M^v vs -x_cp (1 - cos(pi tau/T_VL)) "
              "C_N^v max |diff| %.2e (tol 1e-5)\n", worst_cn, worst_cm);
  std::printf("        decay rate on the chord %.5f vs 1/T_V = %.5f, after the passage %.5f vs 2/T_V = %.5f per semichord "
              "(tol 1e-3)\n", rate_on, 1.0 / sp.Tv, rate_off, 2.0 / sp.Tv);
  EXPECT_GT(cnv_max, 0.3);  // the vortex lift is there: about 0.8 of the feed C_V ~ 1.3
  // Tolerance: the step's C_N^f and feed use the table at alpha_E, interpolated linearly between nodes
  // 0.05 deg apart, where this test takes the Kirchhoff curve itself: h^2/8 max|d2cn/dalpha2| =
  // (8.7e-4)^2/8 x 43 = 4e-6 on the ramp (nodes are hit exactly in the hold).
  EXPECT_LT(worst_cn, 1e-5);
  EXPECT_LT(worst_cm, 1e-5);
  // The feed still settling in the first window (its change there is below 1e-4 of C_V): below 1e-3.
  EXPECT_NEAR(rate_on, 1.0 / sp.Tv, 1e-3);
  EXPECT_NEAR(rate_off, 2.0 / sp.Tv, 1e-3);
}

}  // namespace
}  // namespace rotorsim::aero
