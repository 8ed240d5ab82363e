// Validation: NACA 0012, alpha = 10 + 10 sin(wt) deg, k = 0.1, M = 0.3 — step-size convergence of the
// cn and cm loops between 2 ms and 0.125 ms, and the dynamic-stall character (lift overshoot, moment
// stall, loop direction).
#include "aero_test_util.hpp"

#include <gtest/gtest.h>

namespace rotorsim::aero {
namespace {

using math::deg_to_rad;

constexpr double kChord = 0.27, kMach = 0.3, kSpeed = 0.3 * 340.29, kK = 0.1;
constexpr int kCycles = 4;

// Last cycle of a run, sampled every `every` steps so that runs of different steps share sample times.
struct Cycle {
  std::vector<double> alpha, cn, cm;
};
Cycle last_cycle(const test::PitchRun& r, std::size_t per_cycle, std::size_t every) {
  Cycle c;
  // Sample n (0-based) ends at t = (n + 1) dt: take the samples ending on a multiple of `every` steps.
  for (std::size_t i = r.t.size() - per_cycle + every - 1; i < r.t.size(); i += every) {
    c.alpha.push_back(r.alpha[i]);
    c.cn.push_back(r.cn[i]);
    c.cm.push_back(r.cm[i]);
  }
  return c;
}

double range(const std::vector<double>& v) {
  return *std::max_element(v.begin(), v.end()) - *std::min_element(v.begin(), v.end());
}

TEST(LbDynamicStall, LoopsConvergeWithStepSize) {
  const LbModel m = test::load_model("naca0012_lb.yaml");
  // Choose the period as a whole number of 2 ms steps so that all runs sample the same instants.
  const double omega0 = 2 * kK * kSpeed / kChord;
  const int n2 = static_cast<int>(std::lround(math::kTwoPi / omega0 / 0.002));
  const double k = math::kTwoPi / (n2 * 0.002) * kChord / (2 * kSpeed);
  std::vector<Cycle> cycles;
  for (int f : {1, 4, 16}) {
    const double dt = 0.002 / f;
    const test::PitchRun r = test::run_pitch(m, deg_to_rad(10.0), deg_to_rad(10.0), k, kMach, kSpeed, kChord, dt, kCycles);
    cycles.push_back(last_cycle(r, static_cast<std::size_t>(n2 * f), static_cast<std::size_t>(f)));
  }
  const Cycle& ref = cycles[2];
  const double rn = range(ref.cn), rm = range(ref.cm);
  for (int j = 0; j < 2; ++j) {
    double en = 0, em = 0, rms_n = 0, rms_m = 0;
    for (std::size_t i = 0; i < ref.cn.size(); ++i) {
      en = std::max(en, std::abs(cycles[j].cn[i] - ref.cn[i]));
      em = std::max(em, std::abs(cycles[j].cm[i] - ref.cm[i]));
      rms_n += std::pow(cycles[j].cn[i] - ref.cn[i], 2);
      rms_m += std::pow(cycles[j].cm[i] - ref.cm[i], 2);
    }
    rms_n = std::sqrt(rms_n / ref.cn.size());
    rms_m = std::sqrt(rms_m / ref.cm.size());
    std::printf("%s ms vs 0.125 ms (k = %.4f, %d steps/cycle at 2 ms): max |dcn| %.4f = %.2f %% of range %.3f, "
                "max |dcm| %.4f = %.2f %% of range %.3f; rms %.2f %% / %.2f %% (tol 5 %% max)\n",
                j == 0 ? "2" : "0.5", k, n2, en, 100 * en / rn, rn, em, 100 * em / rm, rm, 100 * rms_n / rn,
                100 * rms_m / rm);
    if (j == 0) {
      EXPECT_LT(en / rn, 0.05);
      EXPECT_LT(em / rm, 0.05);
    }
  }
}

TEST(LbDynamicStall, VortexFeedIsTheKirchhoffDeficitOfTheLaggedSeparationPoint) {
  // L-B 1989: C_N^f = C_N^C K_N and the vortex feed C_V = C_N^C (1 - K_N), K_N = ((1 + sqrt f'')/2)^2
  // in the lagged separation point f''. The NACA 0012 table is itself a Kirchhoff curve in its pressure
  // normal force cl cos a + (cd - cd0) sin a (tools/make_airfoil_table.py adds the friction drag
  // cd0 = 0.005 at M 0.3 outside it, and src/aero inverts f from the same quantity). The step's C_N^f is
  // written about the table's total normal force at alpha_x = alpha_E + alpha0, which also carries the
  // friction part cd0 sin alpha_x (<= 1.7e-3 in this loop); L-B's C_V has none, so the reference below
  // takes it off (a documented departure of the step, docs/validation/aero.md). What is left is the
  // interpolation of the table; a feed taken from a blend linear in f'' (C_N^C f'' + cn_fs (1 - f''),
  // OpenFAST UAMod 1) departs from it by up to 0.055 in this loop.
  constexpr double kCd0 = 0.005;  // leishman_beddoes.md section 4, M = 0.3 (the builder's cd0)
  const LbModel m = test::load_model("naca0012_lb.yaml");
  const double cna = m.parameters().at_mach(kMach).cn_alpha_per_rad;  // alpha0 = 0 (symmetric section)
  const double omega = 2 * kK * kSpeed / kChord, dt = 0.002;
  const long n = std::lround(kCycles * math::kTwoPi / omega / dt);
  LbInput in{deg_to_rad(10.0), deg_to_rad(10.0) * omega, kMach, kSpeed, kChord, dt};
  LbState s = lb_steady_state(m, in);
  double worst = 0.0, fpp_min = 1.0, cv_max = 0.0;
  for (long i = 1; i <= n; ++i) {
    const double t = static_cast<double>(i) * dt;
    in.alpha_rad = deg_to_rad(10.0) + deg_to_rad(10.0) * std::sin(omega * t);
    in.pitch_rate_rad_s = deg_to_rad(10.0) * omega * std::cos(omega * t);
    const LbOutput o = lb_step(m, s, in);
    const double r = 1.0 + std::sqrt(s.f_pp);
    const double alpha_x = o.cn_circulatory / cna;  // alpha_E + alpha0, the static point of the step
    const double c_v = o.cn_circulatory * (1.0 - 0.25 * r * r) - kCd0 * std::sin(alpha_x);
    worst = std::max(worst, std::abs(s.c_v - c_v));
    fpp_min = std::min(fpp_min, s.f_pp);
    cv_max = std::max(cv_max, s.c_v);
  }
  std::printf("vortex feed vs C_N^C (1 - ((1 + sqrt f'')/2)^2) - cd0 sin alpha_x over %ld steps (f'' down to %.3f, C_V up to %.3f): "
              "max |diff| %.2e (tol 2e-3)\n", n, fpp_min, cv_max, worst);
  EXPECT_LT(fpp_min, 0.3);  // the loop reaches deep separation, where blend and Kirchhoff differ most
  EXPECT_LT(worst, 2e-3);
}

TEST(LbDynamicStall, MomentStallAndClockwiseLiftLoop) {
  const test::StallLoop l = test::naca0012_stall_loop();
  std::printf("cm_min dynamic %.3f at %.1f deg (%s) vs static min over 0..20 deg %.3f (moment stall: need < static - 0.05)\n",
              l.cm_min, math::rad_to_deg(l.alpha_at_cm_min), l.cm_min_on_downstroke ? "downstroke" : "upstroke",
              l.st_cm_min);
  std::printf("loop integrals: cn d(alpha) %+.4f (clockwise > 0), cm d(alpha) %+.4f (aerodynamic damping %s)\n",
              l.loop_cn, l.loop_cm, l.loop_cm > 0 ? "negative: clockwise cm loop" : "positive: anticlockwise cm loop");
  // The lift overshoot is a reported figure (the >= 1.30 criterion of issue 5 was withdrawn by the rotor issue:
  // not a sourced figure); the whole loop is pinned as a regression in test_lb_regression.cpp.
  std::printf("cn_max dynamic %.3f at %.1f deg vs static %.3f: overshoot ratio %.3f (reported, L-B 1989 parameters)\n",
              l.cn_max, math::rad_to_deg(l.alpha_at_cn_max), l.st_cn_max, l.cn_max / l.st_cn_max);
  EXPECT_LT(l.cm_min, l.st_cm_min - 0.05);
  EXPECT_GT(l.loop_cn, 0.0);
  // Lift overshoot peaks near the top of the cycle; the moment break follows it, after the vortex has moved aft.
  EXPECT_GT(math::rad_to_deg(l.alpha_at_cn_max), 15.0);
}

}  // namespace
}  // namespace rotorsim::aero
