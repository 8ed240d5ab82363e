// Validation: the steady limit (held >= 100 semichords, every deficiency decays, the outputs are the
// static table) for attached and separated flow and beyond the cut-out, and NACA 0012 symmetry.
#include "aero_test_util.hpp"

#include <gtest/gtest.h>

namespace rotorsim::aero {
namespace {

using math::deg_to_rad;

TEST(LbSteady, HeldAlphaReturnsTheStaticTableToOneInAThousand) {
  struct Case {
    const char* file;
    double mach;
  };
  for (const Case cs : {Case{"naca0012_lb.yaml", 0.3}, Case{"naca23012_lb.yaml", 0.45}, Case{"naca23012_lb.yaml", 0.12}}) {
    const LbModel m = test::load_model(cs.file);
    const double c = 0.27, V = cs.mach * 340.0, dt = 0.002;
    const double dS = 2 * V * dt / c;
    double worst = 0.0;
    for (double a_deg : {-25.0, -12.0, 0.0, 5.0, 11.0, 14.0, 16.0, 18.0, 22.0, 43.0, 70.0, 150.0, -170.0}) {
      // Start attached at 0, ramp to alpha within 20 steps, then hold for >= 200 semichords.
      LbInput in{0.0, 0.0, cs.mach, V, c, dt};
      LbState s = lb_steady_state(m, in);
      const int ramp = 20, hold = static_cast<int>(std::ceil(200.0 / dS));
      const double rate = deg_to_rad(a_deg) / (ramp * dt);
      LbOutput o{};
      for (int i = 1; i <= ramp + hold; ++i) {
        in.alpha_rad = deg_to_rad(a_deg) * std::min(1.0, static_cast<double>(i) / ramp);
        in.pitch_rate_rad_s = i <= ramp ? rate : 0.0;
        o = lb_step(m, s, in);
      }
      const StaticCoefficients st = m.table().lookup(in.alpha_rad, cs.mach);
      const double e = std::max({std::abs(o.cl - st.cl), std::abs(o.cd - st.cd), std::abs(o.cm - st.cm)});
      worst = std::max(worst, e);
      EXPECT_LT(e, 1e-3) << cs.file << " alpha " << a_deg;
    }
    std::printf("%s, M = %.2f, %.0f semichords held: max |cl, cd, cm - static| over 13 angles = %.2e (tol 1e-3)\n",
                cs.file, cs.mach, 200.0, worst);
  }
}

TEST(LbSymmetry, Naca0012AtMinusAlphaGivesMinusClSameCdMinusCm) {
  const LbModel m = test::load_model("naca0012_lb.yaml");
  double st_err = 0.0;
  for (double a = 0.0; a <= 180.0; a += 0.37) {
    const auto p = m.table().lookup(deg_to_rad(a), 0.3), n = m.table().lookup(deg_to_rad(-a), 0.3);
    st_err = std::max({st_err, std::abs(p.cl + n.cl), std::abs(p.cd - n.cd), std::abs(p.cm + n.cm)});
  }
  const double mean = deg_to_rad(10.0), amp = deg_to_rad(10.0);
  const test::PitchRun up = test::run_pitch(m, mean, amp, 0.1, 0.3, 102.0, 0.27, 0.002, 3);
  const test::PitchRun dn = test::run_pitch(m, -mean, -amp, 0.1, 0.3, 102.0, 0.27, 0.002, 3);
  double dy_err = 0.0;
  for (std::size_t i = 0; i < up.t.size(); ++i)
    dy_err = std::max({dy_err, std::abs(up.cl[i] + dn.cl[i]), std::abs(up.cd[i] - dn.cd[i]),
                       std::abs(up.cm[i] + dn.cm[i]), std::abs(up.cn[i] + dn.cn[i])});
  std::printf("NACA 0012 symmetry: static max |cl(a)+cl(-a)|, |cd-cd|, |cm+cm| = %.1e; dynamic stall loop %.1e (tol 1e-9)\n",
              st_err, dy_err);
  EXPECT_LT(st_err, 1e-9);
  EXPECT_LT(dy_err, 1e-9);
}

}  // namespace
}  // namespace rotorsim::aero
