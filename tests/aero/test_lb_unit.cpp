// Unit tests of the Leishman-Beddoes step: allocation-free, bit-identical reruns, value-type state,
// reversed flow and V -> 0 without NaN, attached-only steady closed form, modes.
#include "aero_test_util.hpp"

#include "alloc_counter.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <utility>
#include <type_traits>

namespace rotorsim::aero {
namespace {

using math::deg_to_rad;
using config::load_airfoil;

static_assert(std::is_trivially_copyable_v<LbState>, "the per-element state is a plain value");
static_assert(sizeof(LbState) <= 24 * sizeof(double), "the per-element state stays small");

bool finite(const LbOutput& o) {
  return std::isfinite(o.cn) && std::isfinite(o.cc) && std::isfinite(o.cm) && std::isfinite(o.cl) &&
         std::isfinite(o.cd);
}

TEST(LbStep, AllocatesNothingInAnyMode) {
  for (LbMode mode : {LbMode::Full, LbMode::AttachedOnly, LbMode::QuasiSteady}) {
    const LbModel m = test::load_model("naca0012_lb.yaml", {mode, true});
    LbInput in{0.1, 0.5, 0.4, 136.0, 0.27, 0.002};
    LbState s = lb_steady_state(m, in);
    double sum = 0.0;
    rotorsim::test::AllocationCounter c;
    for (int i = 0; i < 500; ++i) {
      in.alpha_rad = deg_to_rad(10.0 + 12.0 * std::sin(0.05 * i));
      sum += lb_step(m, s, in).cn;
    }
    EXPECT_EQ(c.count(), 0u);
    EXPECT_TRUE(std::isfinite(sum));
  }
}

TEST(LbStep, TwoRunsFromTheSameStateAreBitIdentical) {
  const LbModel m = test::load_model("naca23012_lb.yaml");
  LbInput in{0.2, 0.0, 0.5, 170.0, 0.27, 0.002};
  const LbState s0 = lb_steady_state(m, in);
  auto run = [&](LbState s) {
    std::vector<double> v;
    for (int i = 0; i < 400; ++i) {
      in.alpha_rad = deg_to_rad(8.0 + 12.0 * std::sin(0.07 * i));
      in.pitch_rate_rad_s = 3.0 * std::cos(0.07 * i);
      const LbOutput o = lb_step(m, s, in);
      v.insert(v.end(), {o.cn, o.cc, o.cm, o.cl, o.cd});
    }
    v.push_back(s.cn_v);
    v.push_back(s.tau_v);
    return v;
  };
  const auto a = run(s0), b = run(s0);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
}

TEST(LbStep, ReversedFlowAndVanishingSpeedGiveNoNaNAndNoJumps) {
  // Inboard retreating-blade element: speed falls through zero and alpha sweeps the whole circle,
  // crossing +-90 deg and +-180 deg, with large pitch rates.
  for (const char* f : {"naca0012_lb.yaml", "naca23012_lb.yaml"}) {
    const LbModel m = test::load_model(f);
    LbInput in{0.0, 0.0, 0.0, 0.0, 0.27, 0.002};
    LbState s = lb_steady_state(m, in);
    int bad = 0;
    double max_jump_cl = 0.0;
    double prev_cl = 0.0;
    for (int i = 0; i <= 20000; ++i) {
      const double t = i * 0.002;
      in.alpha_rad = 4.0 * std::sin(0.9 * t) + 0.3 * std::sin(13.0 * t);  // many laps of +-pi
      in.pitch_rate_rad_s = 4.0 * 0.9 * std::cos(0.9 * t) + 3.9 * std::cos(13.0 * t);
      in.speed_m_s = std::abs(60.0 * std::sin(0.37 * t));  // exactly zero at t = 0
      in.mach = in.speed_m_s / 340.0;
      const LbOutput o = lb_step(m, s, in);
      if (!finite(o)) ++bad;
      if (i > 0 && in.speed_m_s > 5.0 && std::abs(in.alpha_rad) > 0.9)  // static-table region: continuous
        max_jump_cl = std::max(max_jump_cl, std::abs(o.cl - prev_cl));
      prev_cl = o.cl;
    }
    std::printf("%s: non-finite outputs %d of 20001 steps; largest step change of cl beyond the cut-out %.3f\n", f,
                bad, max_jump_cl);
    EXPECT_EQ(bad, 0);
    EXPECT_LT(max_jump_cl, 0.3);
  }
}

// LbModel keeps its node data and parameters on one Mach grid, the union of the table's rows and the
// parameter points. Where they differ it must still give the table's own bilinear lookup and
// LbParameters::at_mach at every Mach, including between the added nodes and outside either grid (both
// held at their ends). Up to rounding: 1e-12. Cases: NACA 0012 (rows 0, 0.1, ..., parameters at 0.035,
// 0.072, ...), its M = 0.3 column alone (a one-point set), and a flat-plate table on 0.2..0.6 under
// parameters on 0..0.9.
void expect_one_mach_grid_reproduces(const LbModel& m, const char* label) {
  double worst_table = 0.0, worst_param = 0.0;
  int n = 0;
  for (int j = 0; j <= 400; ++j) {
    const double mach = -0.02 + 0.99 * j / 400.0;  // below, across and above both grids
    const LbMachPoint want = m.parameters().at_mach(mach), got = m.parameters_at(mach);
    for (const auto& [a, b] : {std::pair{want.cn_alpha_per_rad, got.cn_alpha_per_rad}, {want.alpha0_rad, got.alpha0_rad},
                               {want.cn1, got.cn1}, {want.cn2, got.cn2}, {want.Tp, got.Tp}, {want.Tf, got.Tf},
                               {want.Tv, got.Tv}, {want.Tvl, got.Tvl}, {want.eta, got.eta}, {want.K0, got.K0},
                               {want.K1, got.K1}, {want.K2, got.K2}})
      worst_param = std::max(worst_param, std::abs(a - b));
    for (int i = -40; i <= 40; ++i) {
      const double alpha = deg_to_rad(0.77 * i);
      const StaticCoefficients t = m.table().lookup(alpha, mach);
      const LbModel::Node nd = m.node_at(alpha, mach);
      worst_table = std::max({worst_table, std::abs(t.cl - nd.cl), std::abs(t.cd - nd.cd), std::abs(t.cm - nd.cm)});
      ++n;
    }
  }
  std::printf("%s: one Mach grid vs the table's lookup (%d points) max |diff| %.2e; vs at_mach %.2e (tol 1e-12)\n",
              label, n, worst_table, worst_param);
  EXPECT_LT(worst_table, 1e-12) << label;
  EXPECT_LT(worst_param, 1e-12) << label;
}

TEST(LbModel, OneMachGridForTableAndParametersReproducesBoth) {
  expect_one_mach_grid_reproduces(test::load_model("naca0012_lb.yaml"), "NACA 0012");

  AirfoilData d = load_airfoil(test::airfoil_path("naca0012_lb.yaml"));
  const auto at = std::find_if(d.params.by_mach.begin(), d.params.by_mach.end(),
                               [](const LbMachPoint& q) { return q.mach == 0.3; });
  ASSERT_NE(at, d.params.by_mach.end());
  d.params.by_mach = {*at};
  expect_one_mach_grid_reproduces(LbModel(std::move(d.table), std::move(d.params)), "NACA 0012, M = 0.3 column only");

  AirfoilData f = flat_plate_airfoil(IndicialForm::Compressible);
  f.table = AirfoilTable::flat_plate(0.01, {0.2, 0.35, 0.6}, math::kPi / 360.0);
  expect_one_mach_grid_reproduces(LbModel(std::move(f.table), std::move(f.params)),
                                  "flat plate rows 0.2..0.6, parameters 0..0.9");
}

TEST(LbStep, AttachedOnlySteadyNormalForceIsTheLinearClosedForm) {
  const LbModel m = test::load_model("naca23012_lb.yaml", {LbMode::AttachedOnly, true});
  const double M = 0.4, alpha = deg_to_rad(6.0);
  LbInput in{0.0, 0.0, M, M * 340.0, 0.27, 0.002};
  LbState s = lb_steady_state(m, in);
  in.alpha_rad = alpha;
  LbOutput o{};
  for (int i = 0; i < 200; ++i) o = lb_step(m, s, in);  // 200 x 2 V dt/c = 400 semichords
  const LbMachPoint p = m.parameters().at_mach(M);
  const double expected = p.cn_alpha_per_rad * (alpha - p.alpha0_rad);
  std::printf("attached-only steady C_N^C %.6f vs C_Na (alpha - alpha0) %.6f, error %.2e (tol 1e-6)\n",
              o.cn_circulatory, expected, o.cn_circulatory - expected);
  EXPECT_NEAR(o.cn_circulatory, expected, 1e-6);
  EXPECT_NEAR(o.cn_impulsive, 0.0, 1e-9);
}

TEST(LbStep, QuasiSteadyModeIsTheStaticTable) {
  const LbModel m = test::load_model("naca0012_lb.yaml", {LbMode::QuasiSteady, true});
  LbInput in{deg_to_rad(17.3), 2.0, 0.35, 119.0, 0.27, 0.002};
  LbState s = lb_steady_state(m, in);
  const LbOutput o = lb_step(m, s, in);
  const StaticCoefficients st = m.table().lookup(in.alpha_rad, in.mach);
  EXPECT_EQ(o.cl, st.cl);
  EXPECT_EQ(o.cd, st.cd);
  EXPECT_EQ(o.cm, st.cm);
}

TEST(LbStep, WithoutTheShedWakeLagTheCirculatoryLiftFollowsAlphaAtOnce) {
  const AirfoilData d = flat_plate_airfoil(IndicialForm::Compressible);
  const LbModel m(d.table, d.params, {LbMode::AttachedOnly, false});
  LbInput in{0.0, 0.0, 0.3, 102.0, 0.5, 0.002};
  LbState s = lb_steady_state(m, in);
  in.alpha_rad = deg_to_rad(3.0);
  const LbOutput o = lb_step(m, s, in);
  const double expected = math::kTwoPi / std::sqrt(1 - 0.09) * in.alpha_rad;
  EXPECT_NEAR(o.cn_circulatory, expected, 1e-12);
}

TEST(LbStep, SeparationPointFromTheTableIsOneWhenAttachedAndFallsThroughStall) {
  const LbModel m = test::load_model("naca0012_lb.yaml");
  // The NACA 0012 table was built (tools/make_airfoil_table.py) from the exponential f fit (alpha1 =
  // 15.25 deg, S1 = 3 deg at M = 0.3, f = 0.7 there) with cn = C_Na a ((1 + sqrt f)/2)^2 and the friction
  // drag cd0 = 0.005 added to cd outside it; the Kirchhoff inversion of cl cos a + (cd - cd0) sin a must
  // give f back at the nodes (10 and 15.25 deg are nodes of the 0.25 deg grid, M 0.3 a row).
  // Tolerance 5e-6: the CSV keeps 6 decimals, so |d cn| <= 5e-7 (|cos a| + |sin a|) <= 7e-7 and
  // |d f| = 2 sqrt(f) / sqrt(r) |d cn| / (C_Na a) <= 1.3e-6 at 10 deg (C_Na a = 1.130) and 8e-7 at
  // 15.25 deg; 5e-6 is four times the larger bound. (With cd0 left in the inversion, f was 0.94938 at
  // 10 deg: 1.5e-3 off.)
  const double f_exp = 1.0 - 0.3 * std::exp((10.0 - 15.25) / 3.0);
  const double f10 = m.f_static(deg_to_rad(10.0), 0.3), f1525 = m.f_static(deg_to_rad(15.25), 0.3);
  std::printf("f at 10 deg, M 0.3: inverted %.7f vs exponential fit %.7f (error %.1e); at alpha1 %.7f vs 0.7 "
              "(error %.1e) (tol 5e-6)\n",
              f10, f_exp, f10 - f_exp, f1525, f1525 - 0.7);
  EXPECT_NEAR(f10, f_exp, 5e-6);
  EXPECT_NEAR(f1525, 0.7, 5e-6);
  EXPECT_LT(m.f_static(deg_to_rad(25.0), 0.3), 0.1);
}

}  // namespace
}  // namespace rotorsim::aero

#include "rotorsim/aero/fast_math.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rotorsim::aero {
namespace {

TEST(AeroFastMath, BatchExpAndSinPiMatchTheLibraryToFewUlps) {
  double worst_exp = 0.0, worst_sin = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const double x[4] = {i * 1e-5, i * 3.7e-3, i * 0.0349, 1e-300 * i};
    double e[4];
    detail::exp_neg(x, e);
    for (int k = 0; k < 4; ++k) worst_exp = std::max(worst_exp, std::abs(e[k] / std::exp(-x[k]) - 1.0));
    const double u = i / 20000.0;
    worst_sin = std::max(worst_sin, std::abs(detail::sin_pi_unit(u) - std::sin(math::kPi * u)));
  }
  const double big[2] = {800.0, 1e300}, zero[2] = {0.0, 0.0};
  double out[2], one[2];
  detail::exp_neg(big, out);
  detail::exp_neg(zero, one);
  std::printf("exp(-x), x in [0, 700]: max relative error %.1e; sin(pi u): max abs error %.1e (tol 1e-14)\n", worst_exp,
              worst_sin);
  EXPECT_LT(worst_exp, 1e-14);
  EXPECT_LT(worst_sin, 1e-14);
  // x >= 700: e^{-700} (exp_neg's documented floor, 9.86e-305), not an overflowed reduction.
  const double floor700 = detail::exp_neg_clamped<double, std::int64_t, std::uint64_t>(700.0);
  EXPECT_EQ(out[0], floor700);
  EXPECT_EQ(out[1], out[0]);
  EXPECT_NEAR(out[0] / std::exp(-700.0), 1.0, 1e-14);
  EXPECT_EQ(one[0], 1.0);
}

TEST(AeroFastMath, SinCosMatchTheLibraryToFewUlps) {
  // detail::sin_cos against libm's correctly rounded-in-practice std::sin / std::cos: the error in
  // units of the last place of the library value (ulp of max(|ref|, 2^-1022)), over a dense grid of
  // [-pi, pi] (the step's wrapped alpha, both ends and the multiples of pi/2 included) and beyond it.
  auto ulp_err = [](double got, double ref) {
    const double ulp = std::nextafter(std::max(std::abs(ref), 2.2250738585072014e-308), INFINITY) -
                       std::max(std::abs(ref), 2.2250738585072014e-308);
    return std::abs(got - ref) / ulp;
  };
  double worst_in = 0.0, worst_out = 0.0;
  const int n = 400000;
  for (int i = -n; i <= n; ++i) {
    const double x = math::kPi * i / n;
    double s, c;
    detail::sin_cos(x, s, c);
    worst_in = std::max({worst_in, ulp_err(s, std::sin(x)), ulp_err(c, std::cos(x))});
    const double y = 4.0 * math::kPi * i / n + 1e-7;  // [-4 pi, 4 pi], off the grid above
    detail::sin_cos(y, s, c);
    worst_out = std::max({worst_out, ulp_err(s, std::sin(y)), ulp_err(c, std::cos(y))});
  }
  // The doubles nearest the zeros of sin and cos, where only an accurate reduction keeps the ulps.
  for (double z : {math::kPi / 2, -math::kPi / 2, math::kPi, -math::kPi, 1e-300, -0.0}) {
    double s, c;
    detail::sin_cos(z, s, c);
    worst_in = std::max({worst_in, ulp_err(s, std::sin(z)), ulp_err(c, std::cos(z))});
  }
  std::printf("sin, cos: max error %.2f ulp on [-pi, pi], %.2f ulp on [-4 pi, 4 pi] (tol 2 ulp)\n", worst_in,
              worst_out);
  EXPECT_LE(worst_in, 2.0);
  EXPECT_LE(worst_out, 2.0);
}

}  // namespace
}  // namespace rotorsim::aero

namespace rotorsim::aero {
namespace {

TEST(LbStep, MomentArmReproducesTheNaca0012StaticMomentFromTheInvertedSeparationPoint) {
  // The table builder (tools/make_airfoil_table.py, an independent implementation) wrote
  // cm = (K0 + K1 (1 - f) + K2 sin(pi f^2)) cn with the exponential f; the step uses lb_moment_arm with
  // f inverted from the table. A sign or coefficient slip in either shows here.
  const LbModel m = test::load_model("naca0012_lb.yaml");
  const LbMachPoint p = m.parameters().at_mach(0.3);
  double worst = 0.0;
  for (double a_deg = 2.0; a_deg <= 24.0; a_deg += 0.25) {
    const double a = deg_to_rad(a_deg);
    const StaticCoefficients st = m.table().lookup(a, 0.3);
    const double cn = st.cl * std::cos(a) + (st.cd - 0.005) * std::sin(a);  // the builder's cn has no cd0
    worst = std::max(worst, std::abs(st.cm - lb_moment_arm(p, m.f_static(a, 0.3)) * cn));
  }
  std::printf("NACA 0012, M 0.3, 2..24 deg: max |cm_table - x(f) cn| = %.2e (tol 2e-3)\n", worst);
  EXPECT_LT(worst, 2e-3);
}

}  // namespace
}  // namespace rotorsim::aero
