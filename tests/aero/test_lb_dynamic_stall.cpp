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

TEST(LbDynamicStall, LiftOvershootMomentStallAndClockwiseLiftLoop) {
  const LbModel m = test::load_model("naca0012_lb.yaml");
  const test::PitchRun r =
      test::run_pitch(m, deg_to_rad(10.0), deg_to_rad(10.0), kK, kMach, kSpeed, kChord, 0.002, kCycles);
  const double omega = 2 * kK * kSpeed / kChord;
  const std::size_t per = static_cast<std::size_t>(std::lround(math::kTwoPi / omega / 0.002));
  double cn_max = -1e9, cm_min = 1e9, loop_cn = 0, loop_cm = 0, alpha_at_cn_max = 0, alpha_at_cm_min = 0;
  bool cm_min_on_downstroke = false;
  const std::size_t start = r.t.size() - per;
  for (std::size_t i = start; i < r.t.size(); ++i) {
    if (r.cn[i] > cn_max) cn_max = r.cn[i], alpha_at_cn_max = r.alpha[i];
    if (r.cm[i] < cm_min) {
      cm_min = r.cm[i], alpha_at_cm_min = r.alpha[i];
      cm_min_on_downstroke = r.alpha[i] < r.alpha[i - 1];
    }
    // Loop integrals (trapezoid): > 0 for a clockwise loop in the (alpha, coefficient) plane.
    const double da = r.alpha[i] - r.alpha[i - 1];
    loop_cn += 0.5 * (r.cn[i] + r.cn[i - 1]) * da;
    loop_cm += 0.5 * (r.cm[i] + r.cm[i - 1]) * da;
  }
  double st_cn_max = -1e9, st_cm_min = 1e9;
  for (double a = 0.0; a <= 20.0; a += 0.01) {
    const auto st = m.table().lookup(deg_to_rad(a), kMach);
    const double ar = deg_to_rad(a);
    st_cn_max = std::max(st_cn_max, st.cl * std::cos(ar) + st.cd * std::sin(ar));
    st_cm_min = std::min(st_cm_min, st.cm);
  }
  std::printf("cn_max dynamic %.3f at %.1f deg vs static %.3f: ratio %.2f (need >= 1.30)\n", cn_max,
              math::rad_to_deg(alpha_at_cn_max), st_cn_max, cn_max / st_cn_max);
  std::printf("cm_min dynamic %.3f at %.1f deg (%s) vs static min over 0..20 deg %.3f (moment stall: need < static - 0.05)\n",
              cm_min, math::rad_to_deg(alpha_at_cm_min), cm_min_on_downstroke ? "downstroke" : "upstroke", st_cm_min);
  std::printf("loop integrals: cn d(alpha) %+.4f (clockwise > 0), cm d(alpha) %+.4f (aerodynamic damping %s)\n", loop_cn,
              loop_cm, loop_cm > 0 ? "negative: clockwise cm loop" : "positive: anticlockwise cm loop");
  EXPECT_GE(cn_max / st_cn_max, 1.30);
  EXPECT_LT(cm_min, st_cm_min - 0.05);
  EXPECT_GT(loop_cn, 0.0);
  // Lift overshoot peaks near the top of the cycle; the moment break follows it, after the vortex has moved aft.
  EXPECT_GT(math::rad_to_deg(alpha_at_cn_max), 15.0);
}

}  // namespace
}  // namespace rotorsim::aero
