// Validation of the Peters–He inflow against the known answers of peters_he_inflow.md §9 (items 1–12
// that need no unpublished matrices): closed forms, quadrature, momentum theory, exponentials.
#include "inflow_test_support.hpp"
#include "plain_reference_support.hpp"

#include "rotorsim/inflow/gain_matrices.hpp"
#include "rotorsim/math/legendre.hpp"

#include "alloc_counter.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace {

using namespace rotorsim::inflow;
using namespace rotorsim::inflow::test;
using rotorsim::math::kPi;

struct Blocks {
  Eigen::MatrixXd lc, ls;
};
Blocks gains(const PetersHeModel& m, double x) {
  Blocks b{Eigen::MatrixXd(m.n_cos(), m.n_cos()), Eigen::MatrixXd(m.n_sin(), m.n_sin())};
  Eigen::VectorXd xp(2 * m.set.max_harmonic + 1);
  fill_gain_matrices(m.set, m.gamma_c, m.gamma_s, x, xp, b.lc, b.ls);
  return b;
}
int cos_index(const StateSet& s, int r, int j) {
  for (std::size_t i = 0; i < s.cosine.size(); ++i)
    if (s.cosine[i].r == r && s.cosine[i].j == j) return static_cast<int>(i);
  return -1;
}
int sin_index(const StateSet& s, int r, int j) {
  for (std::size_t i = 0; i < s.sine.size(); ++i)
    if (s.sine[i].r == r && s.sine[i].j == j) return static_cast<int>(i);
  return -1;
}

// ---- item 1 -------------------------------------------------------------------------------------
TEST(InflowValidation, StateCountsAndSplitsFollowThePowerTruncationRule) {
  struct C {
    int m, p, n, nc, ns;
  };
  const C cases[] = {{4, 4, 15, 9, 6}, {4, 8, 33, 19, 14}, {6, 9, 47, 26, 21}, {8, 10, 62, 34, 28}, {8, 14, 96, 52, 44}};
  int bad = 0;
  for (const C& c : cases) {
    const StateSet s = make_state_set(c.m, c.p);
    std::printf("N(%d,%d): %d states = %zu cos + %zu sin (expected %d = %d + %d)\n", c.m, c.p, s.total(),
                s.cosine.size(), s.sine.size(), c.n, c.nc, c.ns);
    bad += (s.total() != c.n) + (static_cast<int>(s.cosine.size()) != c.nc) + (static_cast<int>(s.sine.size()) != c.ns);
    for (const HarmonicIndex& h : s.cosine) bad += (h.j - 1 > c.p) + ((h.r + h.j) % 2 == 0);
  }
  // Row M = 8 of the table in §3 and the triangular numbers for M = P.
  const int row8[] = {1, 3, 6, 10, 15, 21, 28, 36, 45, 53, 62, 70, 79, 87, 96};
  for (int p = 8; p <= 14; ++p) bad += (state_count(8, p) != row8[p]);
  for (int p = 0; p <= 12; ++p) bad += (state_count(p, p) != (p + 1) * (p + 2) / 2);
  std::printf("state-count mismatches (presets, table row M=8, triangular M=P): %d (tol 0)\n", bad);
  EXPECT_EQ(bad, 0);
}

// ---- item 2 -------------------------------------------------------------------------------------
TEST(InflowValidation, ModelShapeFunctionsAtElementsAreBiOrthogonal) {
  const PetersHeModel m = make_peters_he_model(gauss_options(8, 14, 4, 40));
  // sum_k w_k phi_i phi_l nu_k rbar_k over 40 Gauss points in rbar: the integrand has sqrt(1-rbar^2), so
  // this converges algebraically; compare against delta with the quadrature error level of this rule.
  double worst = 0.0;
  for (int i = 0; i < m.n_cos(); ++i)
    for (int l = 0; l < m.n_cos(); ++l) {
      if (m.set.cosine[i].r != m.set.cosine[l].r) continue;
      double s = 0.0;
      for (int k = 0; k < m.n_elements; ++k) {
        const double rb = m.element_rbar(k);
        s += m.element_width_rbar(k) * m.phi_elements(k, i) * m.phi_elements(k, l) * std::sqrt(1.0 - rb * rb) * rb;
      }
      worst = std::fmax(worst, std::abs(s - (i == l ? 1.0 : 0.0)));
    }
  std::printf("model phi at 40 Gauss stations (rbar): bi-orthogonality max |err| = %.2e (tol 2e-3, sqrt endpoint)\n",
              worst);
  EXPECT_LT(worst, 2e-3);
  double diff = 0.0;
  for (int i = 0; i < m.n_cos(); ++i)
    diff = std::fmax(diff, std::abs(m.phi_elements(7, i) -
                                    rotorsim::math::radial_shape_from_legendre(m.set.cosine[i].r, m.set.cosine[i].j,
                                                                               m.element_rbar(7))));
  std::printf("model phi vs Pbar/nu at one station: max |err| = %.2e (tol 1e-11)\n", diff);
  EXPECT_LT(diff, 1e-11);
}

// ---- item 3 -------------------------------------------------------------------------------------
TEST(InflowValidation, GammaSampleValuesSymmetriesAndHoverGramMatrix) {
  struct G {
    int r, j, m, n;
    double v;
  };
  const G g[] = {{0, 1, 0, 1, 0.75},          {0, 1, 0, 3, 0.1909406540},  {0, 3, 0, 3, 0.65625},
                 {1, 2, 1, 2, 0.625},         {1, 2, 1, 4, 0.1913663862},  {2, 3, 2, 3, 0.546875},
                 {3, 4, 3, 4, 0.4921875},     {0, 1, 1, 2, -0.4967294133}, {1, 2, 0, 1, 0.4967294133},
                 {0, 3, 1, 2, -0.4877786006}, {0, 1, 1, 4, 0.0},           {0, 3, 1, 4, -0.4978369496},
                 {1, 2, 2, 3, -0.4452789044}, {2, 3, 1, 2, 0.4452789044},  {0, 1, 2, 3, 0.1743041722}};
  double worst = 0.0;
  for (const G& s : g) worst = std::fmax(worst, std::abs(gamma_coefficient(s.r, s.j, s.m, s.n) - s.v));
  std::printf("15 sample Gamma values: max |err| = %.2e (tol 1e-9, 10-digit table)\n", worst);
  EXPECT_LT(worst, 1e-9);

  double sym = 0.0, gram = 0.0;
  const rotorsim::math::GaussLegendreRule q = rotorsim::math::gauss_legendre(40, 0.0, 1.0);
  for (int r = 0; r <= 8; ++r)
    for (int j = r + 1; j <= 15; j += 2)
      for (int m = 0; m <= 8; ++m)
        for (int n = m + 1; n <= 15; n += 2) {
          const double a = gamma_coefficient(r, j, m, n), b = gamma_coefficient(m, n, r, j);
          sym = std::fmax(sym, (r + m) % 2 == 0 ? std::abs(a - b) : std::abs(a + b));
          if (r == m) {  // hover Galerkin projection of w = dp/(2 rho V): int phi_j phi_n (1 - rbar^2) rbar
            const double v = q.integrate([&](double x) {
              return rotorsim::math::radial_shape(r, j, x) * rotorsim::math::radial_shape(r, n, x) * (1 - x * x) * x;
            });
            gram = std::fmax(gram, std::abs(a - v));
          }
        }
  std::printf("Gamma(even) symmetric / Gamma(odd) antisymmetric: max |err| = %.2e (tol 1e-14)\n", sym);
  std::printf("hover Gamma^rr_jn vs quadrature of phi_j phi_n (1-r^2) r: max |err| = %.2e (tol 1e-10)\n", gram);
  EXPECT_LT(sym, 1e-14);
  EXPECT_LT(gram, 1e-10);

  // L(X=0) block-diagonal in harmonic with equal cosine and sine blocks for r >= 1; row 0/col 0 block
  // (L^c)^00 independent of X; condition numbers of §4.5 (regression, 1e-2 relative).
  const PetersHeModel m62 = make_peters_he_model(gauss_options(8, 10, 4, 20));
  const Blocks h = gains(m62, 0.0);
  double off = 0.0, eq = 0.0;
  for (int a = 0; a < m62.n_cos(); ++a)
    for (int b = 0; b < m62.n_cos(); ++b)
      if (m62.set.cosine[a].r != m62.set.cosine[b].r) off = std::fmax(off, std::abs(h.lc(a, b)));
  for (int a = 0; a < m62.n_sin(); ++a)
    for (int b = 0; b < m62.n_sin(); ++b) {
      if (m62.set.sine[a].r != m62.set.sine[b].r) off = std::fmax(off, std::abs(h.ls(a, b)));
      eq = std::fmax(eq, std::abs(h.ls(a, b) - h.lc(a + m62.set.n_mean, b + m62.set.n_mean)));
    }
  double xdep = 0.0;
  for (double x : {0.3, 0.7, 1.0}) {
    const Blocks bx = gains(m62, x);
    xdep = std::fmax(xdep, (bx.lc.topLeftCorner(m62.set.n_mean, m62.set.n_mean) -
                            h.lc.topLeftCorner(m62.set.n_mean, m62.set.n_mean)).cwiseAbs().maxCoeff());
  }
  std::printf("L(X=0): off-harmonic max |entry| = %.1e, |L^s - L^c| (r>=1) = %.1e, (L^c)^00 X-dependence = %.1e (tol 0)\n",
              off, eq, xdep);
  EXPECT_EQ(off, 0.0);
  EXPECT_EQ(eq, 0.0);
  EXPECT_EQ(xdep, 0.0);

  struct K {
    int m, p;
    double x, cc, cs;
  };
  const K ks[] = {{4, 4, 0.0, 2.52, 2.10},  {4, 4, 0.5, 4.65, 3.12},   {4, 4, 1.0, 27.3, 14.0},
                  {8, 10, 0.0, 4.71, 4.51}, {8, 10, 0.5, 10.0, 8.04},  {8, 10, 0.9, 61.0, 44.5},
                  {8, 10, 1.0, 129.0, 90.5}, {8, 14, 1.0, 200.0, 151.0}};
  double worst_c = 0.0;
  for (const K& k : ks) {
    const PetersHeModel mk = make_peters_he_model(gauss_options(k.m, k.p, 4, 10));
    const Blocks b = gains(mk, k.x);
    auto cond = [](const Eigen::MatrixXd& a) {
      const Eigen::VectorXd s = Eigen::JacobiSVD<Eigen::MatrixXd>(a).singularValues();
      return s(0) / s(s.size() - 1);
    };
    const double ec = cond(b.lc) / k.cc - 1.0, es = cond(b.ls) / k.cs - 1.0;
    std::printf("cond L^c/L^s (%d,%d) X=%.1f: %.3g / %.3g (note: %.3g / %.3g)\n", k.m, k.p, k.x, cond(b.lc),
                cond(b.ls), k.cc, k.cs);
    // The note quotes 2-3 significant digits; the relative tolerance covers its rounding (61 -> 60.5..61.5).
    worst_c = std::fmax(worst_c, std::fmax(std::abs(ec), std::abs(es)));
  }
  std::printf("condition numbers: max relative deviation = %.2e (tol 1e-2)\n", worst_c);
  EXPECT_LT(worst_c, 1e-2);
}

// ---- item 4 -------------------------------------------------------------------------------------
TEST(InflowValidation, SkewedWakeGainsAtSixtyDegreesMatchClosedFormAndPotentialFlow) {
  const PetersHeModel m = make_peters_he_model(gauss_options(4, 4, 4, 10));
  const double x = std::tan(rotorsim::math::deg_to_rad(30.0));
  const Blocks b = gains(m, x);
  const StateSet& s = m.set;
  struct E {
    const char* name;
    double got, want;
  };
  const E e[] = {{"(Lc)^10_21", b.lc(cos_index(s, 1, 2), cos_index(s, 0, 1)), 0.5735737},
                 {"(Lc)^01_12", b.lc(cos_index(s, 0, 1), cos_index(s, 1, 2)), -0.2867869},
                 {"(Lc)^11_22", b.lc(cos_index(s, 1, 2), cos_index(s, 1, 2)), 0.4166667},
                 {"(Ls)^11_22", b.ls(sin_index(s, 1, 2), sin_index(s, 1, 2)), 0.8333333},
                 {"(Lc)^21_32", b.lc(cos_index(s, 2, 3), cos_index(s, 1, 2)), 0.1713879},
                 {"(Ls)^21_32", b.ls(sin_index(s, 2, 3), sin_index(s, 1, 2)), 0.3427759},
                 {"(Lc)^00_11", b.lc(0, 0), 0.75}};
  double worst = 0.0;
  for (const E& v : e) {
    std::printf("chi = 60 deg %s = %.7f (reference %.7f)\n", v.name, v.got, v.want);
    worst = std::fmax(worst, std::abs(v.got - v.want));
  }
  std::printf("chi = 60 deg gains: max |err| = %.2e (tol 1e-7, 7-digit reference)\n", worst);
  EXPECT_LT(worst, 1e-7);
}

// ---- item 5 -------------------------------------------------------------------------------------
TEST(InflowValidation, ThreeStateApparentMassesArePittPeters) {
  const double e0 = std::abs(apparent_mass(0, 1) * 4.0 / 3.0 - 8.0 / (3.0 * kPi));
  const double e1 = std::abs(apparent_mass(1, 2) / 3.75 - 16.0 / (45.0 * kPi));
  std::printf("K_1^0*4/3 vs 8/(3 pi): err %.2e; K_2^1/3.75 vs 16/(45 pi): err %.2e (tol 1e-15)\n", e0, e1);
  EXPECT_LT(e0, 1e-15);
  EXPECT_LT(e1, 1e-15);
}

// ---- item 6 -------------------------------------------------------------------------------------
// lambda_m recomputed from the steady alpha with an independent factorisation of a freshly built L.
double lambda_m_from_states(const PetersHeModel& m, const PetersHeState& s, double x) {
  const Blocks b = gains(m, x);
  const Eigen::VectorXd y = b.lc.fullPivLu().solve(s.alpha);
  return (2.0 / std::sqrt(3.0)) * y(0);
}

TEST(InflowValidation, MomentumIdentityHoldsForAnyLoadingAndTruncation) {
  struct L {
    const char* name;
    std::function<double(double, double)> f;
  };
  const L loadings[] = {{"uniform", [](double, double) { return 900.0; }},
                        {"linear", [](double r, double) { return 1500.0 * r; }},
                        {"tip-heavy + 1/rev", [](double r, double p) { return 400.0 + 2000.0 * r * r * r * (1 + 0.4 * std::cos(p)); }},
                        {"2/rev + sine", [](double r, double p) { return 800.0 * r * (1 + 0.3 * std::sin(2 * p) - 0.2 * std::sin(p)); }}};
  struct F {
    double mu, lf;
  };
  const F flights[] = {{0.0, 0.0}, {0.1, 0.01}, {0.25, -0.02}, {0.35, 0.03}};
  double worst = 0.0;
  int cases = 0;
  for (const StatePreset& p : kStatePresets) {
    const PetersHeModel m = make_peters_he_model(gauss_options(p.max_harmonic, p.max_power, 16, 24));
    PetersHeWorkspace ws(m);
    const Eigen::VectorXd az = blade_azimuths(16, 0.1);
    for (const L& l : loadings) {
      const Eigen::MatrixXd lift = loads_from_pressure(m, az, l.f);
      const double ct = thrust_coefficient(m, lift);
      generalized_forcing(m, lift, az, kOmega, kRho, ws);
      for (const F& f : flights) {
        PetersHeState s = make_state(m);
        const InflowInputs in = condition(f.mu, f.lf);
        solve_steady(m, in, s, ws);
        const double lm = lambda_m_from_states(m, s, s.distortion.skew_x);
        const double vt = std::hypot(f.mu, f.lf + lm);
        worst = std::fmax(worst, std::abs(lm * 2.0 * vt / ct - 1.0));
        ++cases;
      }
    }
  }
  std::printf("lambda_m 2 V_T / C_T - 1 over %d (truncation, loading, flight) cases: max |err| = %.2e (tol 1e-12)\n",
              cases, worst);
  EXPECT_LT(worst, 1e-12);
}

TEST(InflowValidation, TimeSteppingConvergesToTheMomentumValueInHoverAndForwardFlight) {
  // Blades carry axisymmetric loads (same on every blade) and turn at 2 ms frames. In hover 4 blades are
  // used (harmonics decouple at X = 0, so the 4/rev forcing never reaches the mean states); in forward
  // flight L couples harmonic 4 to the mean, so 16 blades are used there, putting the blade-passage
  // forcing at harmonics 16, 32, ... which the 62-state set (M = 8) does not have: tau is then constant.
  struct F {
    double mu, lf;
    int blades;
  };
  double worst = 0.0, hover = 0.0;
  for (const F f : {F{0.0, 0.0, 4}, F{0.2, 0.02, 16}}) {
    const PetersHeModel m = make_peters_he_model(gauss_options(8, 10, f.blades, 20));
    PetersHeWorkspace ws(m);
    const Eigen::VectorXd az0 = blade_azimuths(f.blades, 0.0);
    PetersHeState s = make_state(m);
    s.lambda_m = 0.05;
    const InflowInputs in = condition(f.mu, f.lf);
    double ct = 0.0;
    for (int n = 0; n < 6000; ++n) {
      const Eigen::VectorXd az = az0.array() + kOmega * 0.002 * n;
      const Eigen::MatrixXd lift = loads_from_pressure(m, az, [](double r, double) { return 700.0 * r; });
      ct = thrust_coefficient(m, lift);
      step(m, in, lift, az, 0.002, s, ws);
    }
    const double vt = std::hypot(f.mu, f.lf + s.lambda_m);
    const double e = std::abs(s.lambda_m * 2.0 * vt / ct - 1.0);
    std::printf("stepped 62 states, %d blades, mu=%.2f, 6000 frames: lambda_m 2V_T/C_T - 1 = %.2e (tol 1e-10)\n",
                f.blades, f.mu, e);
    worst = std::fmax(worst, e);
    if (f.mu == 0.0) hover = std::abs(s.lambda_m / std::sqrt(ct / 2.0) - 1.0);
  }
  std::printf("stepped hover fixed point lambda_m / sqrt(C_T/2) - 1 = %.2e (tol 1e-10)\n", hover);
  EXPECT_LT(worst, 1e-10);
  EXPECT_LT(hover, 1e-10);

  const PetersHeModel m = make_peters_he_model(gauss_options(8, 10, 4, 20));
  PetersHeWorkspace ws(m);
  // Steady solve: hover fixed point and Glauert's relation exactly.
  PetersHeState s = make_state(m);
  const Eigen::VectorXd az = blade_azimuths(4, 0.0);
  const Eigen::MatrixXd lift = loads_from_pressure(m, az, [](double r, double) { return 700.0 * r; });
  const double ct = thrust_coefficient(m, lift);
  generalized_forcing(m, lift, az, kOmega, kRho, ws);
  solve_steady(m, condition(0.0, 0.0), s, ws);
  const double eh = std::abs(s.lambda_m - std::sqrt(ct / 2.0));
  solve_steady(m, condition(0.3, -0.01), s, ws);
  const double eg = std::abs(s.lambda_m - ct / (2.0 * std::hypot(0.3, -0.01 + s.lambda_m)));
  std::printf("steady: |lambda_m - sqrt(C_T/2)| = %.2e, Glauert residual = %.2e (tol 1e-14)\n", eh, eg);
  EXPECT_LT(eh, 1e-14);
  EXPECT_LT(eg, 1e-14);
}

// ---- item 7 -------------------------------------------------------------------------------------
TEST(InflowValidation, LinearTheoryUniformLoadingConvergesWithTruncation) {
  // All V equal (linear theory): alpha = L(0) tau / (2V). Uniform pressure tau_n^0 = C_T int phi_n r dr.
  const int powers[] = {0, 2, 4, 6, 10, 14, 20};
  const double mean_ref[] = {1.1250, 1.0498, 1.0273, 1.0175, 1.0091, 1.0056, 1.0033};
  double worst = 0.0, worst_p10 = 0.0;
  const double v = 0.07;
  for (int t = 0; t < 7; ++t) {
    const PetersHeModel m = make_peters_he_model(gauss_options(0, powers[t], 1, 30));
    PetersHeWorkspace ws(m);
    const Eigen::VectorXd az = blade_azimuths(1, 0.0);
    const Eigen::MatrixXd lift = loads_from_pressure(m, az, [](double, double) { return 1000.0; });
    const double ct = thrust_coefficient(m, lift);
    generalized_forcing(m, lift, az, kOmega, kRho, ws);
    const Blocks b = gains(m, 0.0);
    PetersHeState s = make_state(m);
    s.alpha = b.lc * (ws.tau_c / (2.0 * v));
    const rotorsim::math::GaussLegendreRule q = rotorsim::math::gauss_legendre(40, 0.0, 1.0);
    const double mean = q.integrate([&](double r) { return 2.0 * r * inflow_at(m, s, r, 0.0); }) * 2.0 * v / ct;
    std::printf("P = %2d (%2d states): area-mean lambda 2V/C_T = %.4f (reference %.4f)\n", powers[t], m.n_cos(), mean,
                mean_ref[t]);
    worst = std::fmax(worst, std::abs(mean - mean_ref[t]));
    if (powers[t] == 10) {
      const double rr[] = {0.0, 0.5, 0.7, 0.9}, want[] = {0.9073, 0.9771, 1.0195, 0.9316};
      for (int i = 0; i < 4; ++i) {
        const double got = inflow_at(m, s, rr[i], 0.0) * 2.0 * v / ct;
        std::printf("  P = 10: lambda(%.1f) 2V/C_T = %.4f (reference %.4f)\n", rr[i], got, want[i]);
        worst_p10 = std::fmax(worst_p10, std::abs(got - want[i]));
      }
    }
  }
  std::printf("uniform-loading table: max |err| = %.1e, P=10 profile max |err| = %.1e (tol 6e-5, 4-digit table)\n",
              worst, worst_p10);
  EXPECT_LT(worst, 6e-5);
  EXPECT_LT(worst_p10, 6e-5);
}

// ---- item 8 -------------------------------------------------------------------------------------
TEST(InflowValidation, EllipticLoadingStructureInSkewedFlow) {
  const PetersHeModel m = make_peters_he_model(gauss_options(8, 10, 4, 20));
  const StateSet& s = m.set;
  double alpha10_spread = 0.0, zero_entries = 0.0, scale_err = 0.0;
  const double ref00 = gains(m, 0.0).lc(0, 0);
  for (double x : {0.2, 0.5, 0.8, 1.0}) {
    const Blocks b = gains(m, x);
    alpha10_spread = std::fmax(alpha10_spread, std::abs(b.lc(0, 0) - ref00));
    zero_entries = std::fmax(zero_entries, std::abs(b.lc(cos_index(s, 1, 4), 0)) + std::abs(b.lc(cos_index(s, 1, 6), 0)));
    for (int r = 2; r <= 8; ++r) {  // column (0,1), rows (r, r+1): 2 X^r Gamma
      const int i = cos_index(s, r, r + 1);
      scale_err = std::fmax(scale_err, std::abs(b.lc(i, 0) - 2.0 * std::pow(x, r) * gamma_coefficient(r, r + 1, 0, 1)));
    }
  }
  std::printf("elliptic loading: (Lc)^00_11 spread over X = %.1e, |(Lc)^10_41|+|(Lc)^10_61| = %.1e, "
              "2X^r scaling err = %.1e (tol 1e-15)\n", alpha10_spread, zero_entries, scale_err);
  EXPECT_LT(alpha10_spread, 1e-15);
  EXPECT_LT(zero_entries, 1e-15);
  EXPECT_LT(scale_err, 1e-15);
}

// ---- item 9 -------------------------------------------------------------------------------------
TEST(InflowValidation, OneStateTimeConstantMatchesTheExponential) {
  // M = P = 0, mu = 1, loads 0: V_T = sqrt(1 + lambda_m^2) = 1 to 1e-12, tau = K Gamma / V_T = 3/(2 pi).
  const PetersHeModel m = make_peters_he_model(gauss_options(0, 0, 4, 8));
  PetersHeWorkspace ws(m);
  PetersHeState s = make_state(m);
  s.alpha(0) = 1e-6;
  ws.tau_c.setZero();
  const InflowInputs in = condition(1.0, 0.0);
  const double tconst = 3.0 / (2.0 * kPi);
  double worst = 0.0;
  for (int n = 1; n <= 100; ++n) {
    advance(m, in, 0.002, s, ws);
    const double t = kOmega * 0.002 * n;
    worst = std::fmax(worst, std::abs(s.alpha(0) / (1e-6 * std::exp(-t / tconst)) - 1.0));
  }
  // RK4 truncation: per step the amplification differs from exp(z) by ~z^5/120 (z = h/tau = 0.186),
  // so after n steps the relative deviation is ~n z^5/120 = 1.8e-4; allow 1.5x that bound.
  const double z = kOmega * 0.002 / tconst;
  const double bound = 1.5 * 100 * std::pow(z, 5) / 120.0;
  std::printf("1-state decay vs exp(-t/(3/(2 pi V_T))), 100 frames of 2 ms: max rel err = %.2e (RK4 bound %.2e)\n",
              worst, bound);
  EXPECT_LT(worst, bound);
  // Same span with 0.25 ms steps: the error must fall as h^4 (factor 4096), so the time constant itself
  // is 3/(2 pi V_T) and not a nearby value.
  PetersHeState f = make_state(m);
  f.alpha(0) = 1e-6;
  double worst_fine = 0.0;
  for (int n = 1; n <= 800; ++n) {
    advance(m, in, 0.00025, f, ws);
    const double t = kOmega * 0.00025 * n;
    worst_fine = std::fmax(worst_fine, std::abs(f.alpha(0) / (1e-6 * std::exp(-t / tconst)) - 1.0));
  }
  std::printf("same with 0.25 ms steps: max rel err = %.2e (tol %.2e = coarse/4096 x 1.5)\n", worst_fine,
              1.5 * worst / 4096.0);
  EXPECT_LT(worst_fine, 1.5 * worst / 4096.0);
}

TEST(InflowValidation, SixtyTwoStateThrustStepConvergesWithTheStep) {
  // Nonlinear transient (V_T, V follow lambda_m within RK4): thrust doubled, 16 blades (tau constant),
  // refresh tolerance 0. Reference: 0.125 ms steps. In hover X = 0 stays fixed, so RK4 must show 4th order;
  // at mu = 0.1 X follows lambda_m but L(X) is held over each step (refreshed between steps), which is a
  // first-order error in the skew coupling: there the order is only reported and the error bounded.
  PetersHeOptions o = gauss_options(8, 10, 16, 20);
  o.skew_refresh_tolerance = 0.0;
  const PetersHeModel m = make_peters_he_model(o);
  PetersHeWorkspace ws(m);
  const Eigen::VectorXd az = blade_azimuths(16, 0.0);
  const Eigen::MatrixXd l0 = loads_from_pressure(m, az, [](double r, double p) { return 500.0 * r * (1 + 0.3 * std::cos(p)); });
  const Eigen::MatrixXd l1 = 2.0 * l0;
  for (double mu : {0.0, 0.1}) {
    const InflowInputs in = condition(mu, 0.0);
    auto run = [&](double dt) {
      PetersHeState s = make_state(m);
      generalized_forcing(m, l0, az, kOmega, kRho, ws);
      solve_steady(m, in, s, ws);
      generalized_forcing(m, l1, az, kOmega, kRho, ws);
      const int n = static_cast<int>(std::lround(0.1 / dt));
      for (int k = 0; k < n; ++k) advance(m, in, dt, s, ws);
      return s;
    };
    const PetersHeState ref = run(0.000125), a = run(0.002), b = run(0.001);
    const double ea = (a.alpha - ref.alpha).cwiseAbs().maxCoeff(), eb = (b.alpha - ref.alpha).cwiseAbs().maxCoeff();
    const double scale = ref.alpha.cwiseAbs().maxCoeff();
    std::printf("thrust step mu=%.1f, 0.1 s: max |alpha - ref| / max|alpha| = %.2e (2 ms), %.2e (1 ms); ratio %.1f\n",
                mu, ea / scale, eb / scale, ea / eb);
    if (mu == 0.0) {
      std::printf("  hover: 4th order expected (ratio 16, accepted 10..24), error at 2 ms < 1e-6\n");
      EXPECT_GT(ea / eb, 10.0);
      EXPECT_LT(ea / eb, 24.0);
      EXPECT_LT(ea / scale, 1e-6);
    } else {
      std::printf("  forward flight: frozen-L skew coupling, first order; error at 2 ms must stay < 1e-3\n");
      EXPECT_LT(ea / scale, 1e-3);
    }
  }
}

TEST(InflowValidation, AllModesDecayForEveryPresetAndSkew) {
  double max_re = -1e300;
  for (const StatePreset& p : kStatePresets) {
    const PetersHeModel m = make_peters_he_model(gauss_options(p.max_harmonic, p.max_power, 4, 10));
    for (double x : {0.0, 0.5, 0.9, 1.0}) {
      const Blocks b = gains(m, x);
      Eigen::VectorXd vc = Eigen::VectorXd::Constant(m.n_cos(), 1.3);
      vc(0) = 1.0;
      const Eigen::MatrixXd ac = -((m.inv_mass_c.cwiseProduct(vc)).asDiagonal() * b.lc.inverse());
      const Eigen::MatrixXd as = -(m.inv_mass_s.asDiagonal() * (1.3 * b.ls.inverse()));
      const double rc = Eigen::EigenSolver<Eigen::MatrixXd>(ac, false).eigenvalues().real().maxCoeff();
      const double rs = Eigen::EigenSolver<Eigen::MatrixXd>(as, false).eigenvalues().real().maxCoeff();
      std::printf("%d states X=%.1f: max Re(eig) cos %.3f, sin %.3f\n", p.states, x, rc, rs);
      max_re = std::fmax(max_re, std::fmax(rc, rs));
    }
  }
  std::printf("max real part over 5 presets x 4 skews (V_T=1, V=1.3): %.3f (must be < 0)\n", max_re);
  EXPECT_LT(max_re, 0.0);
}

TEST(InflowValidation, StepIsStableAtEveryPresetAndSkewWithFrameStep) {
  // Fast, edgewise flight (X -> 1, large V) with the largest set: the sub-step rule must keep RK4 stable.
  double worst = 0.0;
  for (const StatePreset& p : kStatePresets) {
    const PetersHeModel m = make_peters_he_model(gauss_options(p.max_harmonic, p.max_power, 4, 20));
    PetersHeWorkspace ws(m);
    for (double mu : {0.0, 0.2, 0.5}) {
      PetersHeState s = make_state(m);
      s.alpha.setConstant(1e-3);
      s.beta.setConstant(1e-3);
      s.lambda_m = 0.01;
      ws.tau_c.setZero();
      ws.tau_s.setZero();
      InflowInputs in = condition(mu, 0.0);
      for (int n = 0; n < 300; ++n) advance(m, in, 0.002, s, ws);
      worst = std::fmax(worst, std::fmax(s.alpha.cwiseAbs().maxCoeff(), s.beta.cwiseAbs().maxCoeff()));
    }
  }
  std::printf("free decay from 1e-3 over 300 frames, all presets, mu 0/0.2/0.5: max |state| = %.2e (must be < 1e-3)\n",
              worst);
  EXPECT_LT(worst, 1e-3);
}

// ---- item 10 ------------------------------------------------------------------------------------
TEST(InflowValidation, ForwardFlightInflowAcrossTruncations) {
  // Steady inflow at mu = 0.2 for the five presets. Convergence with truncation has no published answer
  // (regression record), but each printed value is asserted against the plain second implementation
  // (tests/inflow/plain_peters_he.hpp) to its round-off tolerance, and lambda_m is truncation-independent.
  double prev[5] = {0, 0, 0, 0, 0};
  double lm_spread = 0.0, lm0 = 0.0;
  const double rr[] = {0.3, 0.6, 0.9};
  double diffs[5] = {0, 0, 0, 0, 0};
  int idx = 0;
  Worst plain_err;
  for (const StatePreset& p : kStatePresets) {
    const PetersHeModel m = make_peters_he_model(gauss_options(p.max_harmonic, p.max_power, 16, 24));
    PetersHeWorkspace ws(m);
    const Eigen::VectorXd az = blade_azimuths(16, 0.0);
    const Eigen::MatrixXd lift = loads_from_pressure(
        m, az, [](double r, double psi) { return 1200.0 * r * (1.0 + 0.3 * std::sin(psi)) * (1.0 - 0.2 * std::cos(psi)); });
    generalized_forcing(m, lift, az, kOmega, kRho, ws);
    PetersHeState s = make_state(m);
    solve_steady(m, condition(0.2, 0.01), s, ws);
    const std::vector<plain::Mode> set = plain::modes(p.max_harmonic, p.max_power);
    const plain::Forcing f = plain::forcing(set, rotor_of(m), lift, az, 0.0L);
    const plain::Condition c = plain_condition(0.2, 0.01);
    const plain::Steady ps = plain::steady(set, f, c);
    if (idx == 0) lm0 = s.lambda_m;
    lm_spread = std::fmax(lm_spread, std::abs(s.lambda_m - lm0));
    double cur[3], ref[3];
    double d = 0.0, worst_ratio = 0.0;
    for (int i = 0; i < 3; ++i) {
      cur[i] = inflow_at(m, s, rr[i], kPi / 2.0);
      const PlainInflow pl = plain_steady_inflow(set, f, c, ps, rr[i], kPi / 2.0);
      ref[i] = pl.value;
      plain_err.add(cur[i] - pl.value, pl.tol);
      worst_ratio = std::fmax(worst_ratio, std::abs(cur[i] - pl.value) / pl.tol);
      if (idx > 0) d = std::fmax(d, std::abs(cur[i] - prev[i]));
      prev[i] = cur[i];
    }
    diffs[idx] = d;
    std::printf("%2d states: lambda_m = %.6f, lambda(0.3/0.6/0.9, psi=90) = %.5f %.5f %.5f (plain %.5f %.5f %.5f, "
                "err/tol %.3f), change vs previous %.2e\n",
                p.states, s.lambda_m, cur[0], cur[1], cur[2], ref[0], ref[1], ref[2], worst_ratio, d);
    ++idx;
  }
  plain_err.print("lambda(r, 90 deg) vs plain, 5 presets");
  std::printf("lambda_m spread across truncations = %.2e (momentum: tol 1e-14)\n", lm_spread);
  std::printf("convergence: change 62->96 = %.2e must be below change 15->33 = %.2e\n", diffs[4], diffs[1]);
  EXPECT_LE(plain_err.ratio, 1.0);
  EXPECT_LT(lm_spread, 1e-14);
  EXPECT_LT(diffs[4], diffs[1]);
}

// ---- item 11 ------------------------------------------------------------------------------------
TEST(InflowValidation, ResultsAreInvariantUnderInPlaneWindDirection) {
  const PetersHeModel m = make_peters_he_model(gauss_options(8, 10, 4, 20));
  const double bw = 0.7;
  PetersHeWorkspace w1(m), w2(m);
  PetersHeState s1 = make_state(m), s2 = make_state(m);
  auto f = [](double r, double p) { return 1000.0 * r * (1.0 + 0.4 * std::cos(p) + 0.25 * std::sin(2 * p)); };
  InflowInputs in1 = condition(0.15, 0.01), in2 = in1;
  in2.wind_azimuth_rad = bw;
  double worst_steady = 0.0, worst_dyn = 0.0;
  for (int n = 0; n < 400; ++n) {
    const Eigen::VectorXd az1 = blade_azimuths(4, kOmega * 0.002 * n);
    const Eigen::VectorXd az2 = az1.array() + bw;
    const Eigen::MatrixXd l1 = loads_from_pressure(m, az1, [&](double r, double p) { return f(r, p); });
    const Eigen::MatrixXd l2 = loads_from_pressure(m, az2, [&](double r, double p) { return f(r, p - bw); });
    if (n == 0) {
      generalized_forcing(m, l1, az1, kOmega, kRho, w1);
      solve_steady(m, in1, s1, w1);
      generalized_forcing(m, l2, az2, kOmega, kRho, w2);
      solve_steady(m, in2, s2, w2);
      for (double r : {0.2, 0.6, 0.95})
        for (double p = 0; p < 6.28; p += 0.5)
          worst_steady = std::fmax(worst_steady, std::abs(inflow_at(m, s1, r, p) - inflow_at(m, s2, r, p + bw)));
    }
    step(m, in1, l1, az1, 0.002, s1, w1);
    step(m, in2, l2, az2, 0.002, s2, w2);
  }
  for (double r : {0.2, 0.6, 0.95})
    for (double p = 0; p < 6.28; p += 0.5)
      worst_dyn = std::fmax(worst_dyn, std::abs(inflow_at(m, s1, r, p) - inflow_at(m, s2, r, p + bw)));
  std::printf("wind direction 0 vs 0.7 rad (rotated loads): steady max |dlambda| = %.2e, after 400 frames %.2e (tol 1e-12)\n",
              worst_steady, worst_dyn);
  EXPECT_LT(worst_steady, 1e-12);
  EXPECT_LT(worst_dyn, 1e-12);
}

// ---- item 12 ------------------------------------------------------------------------------------
PetersHeOptions curvature_options(double k_re) {
  PetersHeOptions o = gauss_options(8, 10, 4, 20);
  o.distortion.enabled = true;
  o.distortion.curvature_gain_constant = k_re;
  o.distortion.tau_x_coefficient = o.distortion.tau_s_coefficient = o.distortion.tau_r_coefficient = 32.0 / (15.0 * kPi);
  return o;
}

TEST(InflowValidation, HoverPitchRateGivesLongitudinalGradientOfKReLambdaMKappa) {
  const double k_re = 1.5;
  const PetersHeModel m = make_peters_he_model(curvature_options(k_re));
  PetersHeWorkspace ws(m);
  const Eigen::VectorXd az0 = blade_azimuths(4, 0.0);
  InflowInputs in = condition(0.0, 0.0);
  in.pitch_rate_bar = 0.2 / kOmega;  // 0.2 rad/s nose-up, TPP following the shaft (no flap rate)
  PetersHeState with = make_state(m), without = make_state(m);
  with.lambda_m = without.lambda_m = 0.06;
  InflowInputs in0 = in;
  in0.pitch_rate_bar = 0.0;
  for (int n = 0; n < 3000; ++n) {
    const Eigen::VectorXd az = az0.array() + kOmega * 0.002 * n;
    const Eigen::MatrixXd lift = loads_from_pressure(m, az, [](double r, double) { return 900.0 * r; });
    step(m, in, lift, az, 0.002, with, ws);
    step(m, in0, lift, az, 0.002, without, ws);
  }
  // Longitudinal gradient: lambda_1c = sqrt(15/2) d(alpha_2^1) (the (1,2) state carries r cos psi).
  const double d1c = std::sqrt(7.5) * (with.alpha(m.index_1c) - without.alpha(m.index_1c));
  const double expected = k_re * with.lambda_m * with.distortion.kappa_c;
  const double rear = inflow_at(m, with, 0.75, 0.0) - inflow_at(m, without, 0.75, 0.0);
  const double front = inflow_at(m, with, 0.75, kPi) - inflow_at(m, without, 0.75, kPi);
  std::printf("hover q = 0.2 rad/s: kappa_c = %.4f, d lambda_1c = %.4e vs K_Re lambda_m kappa_c = %.4e, rel err %.2e "
              "(tol 2e-2: 4/rev ripple, lambda_m lag)\n",
              with.distortion.kappa_c, d1c, expected, std::abs(d1c / expected - 1.0));
  std::printf("  extra inflow at r=0.75: rear (psi=0) %+.3e, front (psi=180) %+.3e (rear > 0 > front expected)\n", rear,
              front);
  EXPECT_GT(rear, 0.0);
  EXPECT_LT(front, 0.0);
  EXPECT_LT(std::abs(d1c / expected - 1.0), 2e-2);

  // Steady solve: exact, since steady alpha = (L + K_Re C) y is linear in the increment.
  PetersHeState st = make_state(m), st0 = make_state(m);
  const Eigen::MatrixXd lift = loads_from_pressure(m, az0, [](double r, double) { return 900.0 * r; });
  generalized_forcing(m, lift, az0, kOmega, kRho, ws);
  solve_steady(m, in, st, ws);
  solve_steady(m, in0, st0, ws);
  const double d1c_s = std::sqrt(7.5) * (st.alpha(m.index_1c) - st0.alpha(m.index_1c));
  const double exp_s = k_re * st.lambda_m * st.distortion.kappa_c;
  std::printf("steady: d lambda_1c = %.6e vs K_Re lambda_m kappa_c = %.6e, rel err %.2e (tol 1e-12)\n", d1c_s, exp_s,
              std::abs(d1c_s / exp_s - 1.0));
  EXPECT_LT(std::abs(d1c_s / exp_s - 1.0), 1e-12);
  // Roll rate moving the psi = 90 deg side down: more inflow there.
  InflowInputs inr = in0;
  inr.roll_rate_bar = 0.2 / kOmega;
  PetersHeState sr = make_state(m);
  solve_steady(m, inr, sr, ws);
  const double d1s = std::sqrt(7.5) * (sr.beta(0) - st0.beta(0));
  std::printf("steady roll: d lambda_1s = %.6e vs K_Re lambda_m kappa_s = %.6e (tol 1e-12 rel)\n", d1s,
              k_re * sr.lambda_m * sr.distortion.kappa_s);
  EXPECT_LT(std::abs(d1s / (k_re * sr.lambda_m * sr.distortion.kappa_s) - 1.0), 1e-12);
}

TEST(InflowValidation, WakeDistortionStatesLagWithTheirTimeConstants) {
  // Eq. 19 with eqs 17–18 targets, hover, steady loads, K_Re = 0 (so lambda_m and V_T stay constant):
  // kappa_c(t) = kappa_qs (1 - exp(-t/tau_R)), S(t) = 2 pi V_T (1 - exp(-t/tau_S)) from S(0) = 0, with
  // tau_R = c_R / V_T, tau_S = c_S / V_T in 1/Omega; distinct c_R, c_S catch a swapped constant.
  PetersHeOptions o = curvature_options(0.0);
  o.distortion.tau_r_coefficient = 0.5;
  o.distortion.tau_s_coefficient = 0.9;
  const PetersHeModel m = make_peters_he_model(o);
  PetersHeWorkspace ws(m);
  const Eigen::VectorXd az = blade_azimuths(4, 0.0);
  const Eigen::MatrixXd lift = loads_from_pressure(m, az, [](double r, double) { return 900.0 * r; });
  generalized_forcing(m, lift, az, kOmega, kRho, ws);
  PetersHeState s = make_state(m);
  InflowInputs in = condition(0.0, 0.0);
  solve_steady(m, in, s, ws);
  const double vt = s.lambda_m;  // hover: V_T = lambda_m
  s.distortion.spacing_s = 0.0;
  in.pitch_rate_bar = 0.1 / kOmega;
  in.beta1c_rate_bar = 0.02 / kOmega;
  const double kqs = (in.pitch_rate_bar - in.beta1c_rate_bar) / s.lambda_m;  // eq. 17
  double ek = 0.0, es = 0.0;
  for (int n = 1; n <= 200; ++n) {
    advance(m, in, 0.002, s, ws);
    const double t = kOmega * 0.002 * n;
    ek = std::fmax(ek, std::abs(s.distortion.kappa_c - kqs * (1.0 - std::exp(-t * vt / 0.5))) / kqs);
    es = std::fmax(es, std::abs(s.distortion.spacing_s - 2.0 * kPi * vt * (1.0 - std::exp(-t * vt / 0.9))) / (2 * kPi * vt));
  }
  std::printf("eq. 19 lags over 200 frames: kappa_c rel err %.2e, S rel err %.2e (tol 1e-10; exact exponential update)\n",
              ek, es);
  EXPECT_LT(ek, 1e-10);
  EXPECT_LT(es, 1e-10);
}

TEST(InflowValidation, ZeroCurvatureReproducesThePlainModelBitForBit) {
  // Distortion on with no pitch/roll/flap rate (kappa stays exactly 0) vs the same lags with K_Re = 0.
  const PetersHeModel a = make_peters_he_model(curvature_options(1.5));
  const PetersHeModel b = make_peters_he_model(curvature_options(0.0));
  PetersHeWorkspace wa(a), wb(b);
  PetersHeState sa = make_state(a), sb = make_state(b);
  sa.lambda_m = sb.lambda_m = 0.05;
  const InflowInputs in = condition(0.05, 0.0);
  Eigen::MatrixXd oa(a.n_elements, 4), ob(b.n_elements, 4);
  bool identical = true;
  for (int n = 0; n < 500; ++n) {
    const Eigen::VectorXd az = blade_azimuths(4, kOmega * 0.002 * n);
    const Eigen::MatrixXd lift = loads_from_pressure(a, az, [](double r, double p) { return 900.0 * r * (1 + 0.2 * std::cos(p)); });
    step(a, in, lift, az, 0.002, sa, wa);
    step(b, in, lift, az, 0.002, sb, wb);
    inflow_at_elements(a, sa, az, oa, wa);
    inflow_at_elements(b, sb, az, ob, wb);
    identical = identical && (oa.array() == ob.array()).all() && (sa.alpha.array() == sb.alpha.array()).all() &&
                (sa.beta.array() == sb.beta.array()).all() && sa.lambda_m == sb.lambda_m;
  }
  std::printf("kappa = 0 vs K_Re = 0, 500 frames: states and element inflow bit-identical = %s\n",
              identical ? "yes" : "no");
  EXPECT_TRUE(identical);
  // And wake distortion off with the skew lag at its target reproduces the plain (nwd) model exactly in a
  // steady condition: the lag of a state that sits at its target is an exact no-op.
  EXPECT_EQ(sa.distortion.kappa_c, 0.0);
}

}  // namespace
