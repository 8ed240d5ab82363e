// The shipped aerofoil data (config/airfoils/, written by tools/make_airfoil_table.py) against the
// sources they were built from: the NACA 23012 centre-of-pressure constants of
// ../shared/reference/naca23012_params.yaml, the Kirchhoff separation point of L-B 1989 without the
// friction drag, and the static-stall Mach trend of the NACA 0012 (issue 13).
#include "aero_test_util.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rotorsim::aero {
namespace {

using math::deg_to_rad;

// naca23012_params.yaml, beddoes_leishman_type_params_NACA23012A_low_mach (luizpancini/AeroBeams.jl
// "NACA23012A", fitted to Glasgow dynamic-stall data, M ~ 0.12): x_cp - 1/4 = K0 + K1 (1 - f) + K2 sin(pi f^2).
constexpr double kK0 = -0.005, kK1 = -0.17, kK2 = 0.015;

// Kirchhoff's law inverted by hand (L-B 1989: cn_p = C_Na (a - a0) ((1 + sqrt f)/2)^2), from the
// pressure normal force cn_p = cl cos a + (cd - cd0) sin a, clipped to [0, 1].
double kirchhoff_f(double cn_p, double lin) {
  const double r = cn_p / lin;
  if (r >= 1.0) return 1.0;
  if (r <= 0.25) return 0.0;
  const double u = 2.0 * std::sqrt(r) - 1.0;
  return u * u;
}

TEST(AirfoilData, Naca23012TableMomentIsTheSourcedCentreOfPressureLaw) {
  // At M = 0 the table row is the incompressible polar itself (no Prandtl-Glauert, no stall stretch,
  // no wave drag), so cm = cm0 + (K0 + K1 (1 - f) + K2 sin(pi f^2)) cn_p holds at every node of the
  // polar's range up to the 6-decimal rounding of the CSV: |d cm| <= 5e-7, plus arm |d cn| <= 0.2 x 7e-7
  // and |d arm/d f| |d f| cn <= 0.27 x 2u/sqrt(r) |d cn|/lin x cn <= 0.27 x 4e-6 x 0.35 near alpha0 + 2 deg:
  // below 1e-6 in all; tolerance 1e-5. The separation point is inverted here by hand and must be the
  // model's f_static at the nodes (same doubles, tolerance 1e-12); with cd0 left in the inversion the
  // two differ by cd0 sin a / lin, 1e-3 near stall.
  const LbModel m = test::load_model("naca23012_lb.yaml");
  const LbMachPoint p = m.parameters().at_mach(0.0);
  EXPECT_EQ(p.K0, kK0);
  EXPECT_EQ(p.K1, kK1);
  EXPECT_EQ(p.K2, kK2);
  // cm0: the table's cm at alpha0 less its attached arm K0 cn_p there (cn_p(alpha0) is the interpolation
  // between the two nodes around alpha0, 1e-4 rather than 0; f = 1 on both).
  const StaticCoefficients at0 = m.table().lookup(p.alpha0_rad, 0.0);
  const double cm0 = at0.cm - kK0 * at0.cl * std::cos(p.alpha0_rad);
  double worst_cm = 0.0, worst_f = 0.0, cm_at_20 = 0.0;
  int n = 0;
  for (double a_deg = -20.0; a_deg <= 20.0; a_deg += 0.25) {
    const double a = deg_to_rad(a_deg);
    if (std::abs(a - p.alpha0_rad) < deg_to_rad(2.0)) continue;  // cn -> 0: the arm is not observable
    const StaticCoefficients st = m.table().lookup(a, 0.0);
    const double cn_p = st.cl * std::cos(a) + (st.cd - at0.cd) * std::sin(a);
    const double f = kirchhoff_f(cn_p, p.cn_alpha_per_rad * (a - p.alpha0_rad));
    const double arm = kK0 + kK1 * (1.0 - f) + kK2 * std::sin(math::kPi * f * f);
    worst_cm = std::max(worst_cm, std::abs(st.cm - (cm0 + arm * cn_p)));
    worst_f = std::max(worst_f, std::abs(m.f_static(a, 0.0) - f));
    if (a_deg == 20.0) cm_at_20 = st.cm;
    ++n;
  }
  std::printf("NACA 23012, M 0, %d nodes in -20..20 deg: max |cm - (cm0 + x_cp(f) cn_p)| %.2e (tol 1e-5), "
              "max |f_static - hand inversion| %.2e (tol 1e-12); cm(20 deg) %.4f\n",
              n, worst_cm, worst_f, cm_at_20);
  EXPECT_LT(worst_cm, 1e-5);
  EXPECT_LT(worst_f, 1e-12);
  // The moment break: with K1 < 0 the centre of pressure moves aft as the flow separates (f(20 deg)
  // about 0.34 for this polar), cm(20 deg) ~ cm0 + (K0 + 0.66 K1) cn ~ -0.16; the polar's own cm there
  // was -0.002 (no break).
  EXPECT_LT(cm_at_20, -0.1);
}

TEST(AirfoilData, Naca23012DynamicStallHasANoseDownMomentBreak) {
  // The issue-5 dynamic-stall case (alpha = 10 + 10 sin wt deg, k = 0.1, M = 0.3, c = 0.27 m, 2 ms) on
  // the Bo105 section. Dynamic stall carries the moment beyond the static break: the vortex moment
  // -x_cp (1 - cos(pi tau_v/T_vl)) C_N^v is nose down and adds to the trailing-edge break, so the dynamic
  // cm_min lies below the static cm at the top of the cycle (20 deg). Asserted with no margin (a
  // sign): the NACA 0012 check (LbDynamicStall.MomentStallAndClockwiseLiftLoop) asks 0.05 below its
  // static minimum, and this section, whose static stall is gradual (NeuralFoil polar) and whose
  // vortex starts late (C_N1 1.72), has less overshoot; the margin is printed. This check alone does
  // not see the sign of K1 (the previous table, fitted K1 = +0.0087 and no static break, passes it with
  // cm_min -0.075 from the vortex moment alone against -0.003 static at 20 deg): the sourced law is
  // checked by Naca23012TableMomentIsTheSourcedCentreOfPressureLaw; this one reports what it does to
  // the loop (docs/validation/aero.md: torsion loads).
  constexpr double kChord = 0.27, kMach = 0.3, kSpeed = 0.3 * 340.29, kK = 0.1, kDt = 0.002;
  const LbModel m = test::load_model("naca23012_lb.yaml");
  const double mean = deg_to_rad(10.0), amp = deg_to_rad(10.0);
  const test::PitchRun r = test::run_pitch(m, mean, amp, kK, kMach, kSpeed, kChord, kDt, 4);
  const double omega = 2 * kK * kSpeed / kChord;
  const std::size_t per = static_cast<std::size_t>(std::lround(math::kTwoPi / omega / kDt));
  double cm_min = 1e9, a_cm_min = 0.0, cn_max = -1e9, loop_cm = 0.0;
  for (std::size_t i = r.t.size() - per; i < r.t.size(); ++i) {
    if (r.cm[i] < cm_min) cm_min = r.cm[i], a_cm_min = r.alpha[i];
    cn_max = std::max(cn_max, r.cn[i]);
    // Loop integral (trapezoid), < 0 for the anticlockwise cm loop of positive aerodynamic pitch damping.
    loop_cm += 0.5 * (r.cm[i] + r.cm[i - 1]) * (r.alpha[i] - r.alpha[i - 1]);
  }
  double st_cm_min = 1e9;
  for (double a_deg = 0.0; a_deg <= 20.0; a_deg += 0.25)
    st_cm_min = std::min(st_cm_min, m.table().lookup(deg_to_rad(a_deg), kMach).cm);
  const double st_cm_top = m.table().lookup(deg_to_rad(20.0), kMach).cm;
  std::printf("NACA 23012, 10 + 10 sin, k 0.1, M 0.3: cm_min dynamic %.3f at %.1f deg vs static cm at 20 deg %.3f "
              "(margin %.3f, need > 0); static min over 0..20 deg %.3f; cn_max %.3f; loop cm d(alpha) %+.4f (reported)\n",
              cm_min, a_cm_min * 180.0 / math::kPi, st_cm_top, st_cm_top - cm_min, st_cm_min, cn_max, loop_cm);
  EXPECT_LT(cm_min, st_cm_top);
}

TEST(AirfoilData, Naca0012StaticStallFallsWithMachAndHasNoLowMachPeak) {
  // Issue 13: the table's static cl_max at M 0.1 and 0.2 (1.78 at 18.5 deg, 1.89 at 19 deg) stood above
  // its own 1.41 at M 0 and 1.50 at M 0.3, because the section-4 columns below M 0.3 carry a dynamic
  // stall-onset angle as alpha1 (tools/make_airfoil_table.py). A fixed-chord section has no such peak in
  // any data cited (the Reynolds number falls with M, compressibility acts the other way); so: no row
  // below M 0.3 above the M 0.3 row, and cl_max falling from M 0.3 to 0.5 (L-B 1989 alpha1 15.25 ->
  // 10.5 deg; the compressibility loss of cl_max of every NACA 0012 data set). Measured for comparison
  // (reported, not asserted: one point, no scatter given): McAlister et al., NASA TM 84245, c = 0.61 m,
  // M ~ 0.3, cl_max 1.39 near 16 deg.
  const LbModel m = test::load_model("naca0012_lb.yaml");
  const AirfoilTable& t = m.table();
  auto cl_max = [&](double mach, double& at_deg) {
    double best = -1e9;
    for (double a_deg = 0.0; a_deg <= 30.0; a_deg += 0.25) {
      const double cl = t.lookup(deg_to_rad(a_deg), mach).cl;
      if (cl > best) best = cl, at_deg = a_deg;
    }
    return best;
  };
  double at[6], c[6];
  const double mach[6] = {0.0, 0.1, 0.2, 0.3, 0.4, 0.5};
  for (int i = 0; i < 6; ++i) {
    c[i] = cl_max(mach[i], at[i]);
    std::printf("NACA 0012 static cl_max at M %.1f: %.3f at %.2f deg\n", mach[i], c[i], at[i]);
  }
  std::printf("M 0.3 vs McAlister (TM 84245) 1.39 near 16 deg: %+.3f (%+.1f %%), reported\n", c[3] - 1.39,
              100.0 * (c[3] / 1.39 - 1.0));
  for (int i = 0; i < 3; ++i) EXPECT_LE(c[i], c[3]) << "M " << mach[i];
  EXPECT_LT(c[4], c[3]);
  EXPECT_LT(c[5], c[4]);
}

}  // namespace
}  // namespace rotorsim::aero
