// The library's Peters–He inflow against a deliberately plain second implementation (plain_peters_he.hpp)
// and against hand-derived closed forms: forcing and steady solution state by state and over the disc in
// skewed flow, step responses of higher harmonics against their time constants and the matrix exponential,
// the skew lag, and the wake-curvature increments with both signs of the skew and of the curvature.
// Tolerances are round-off bounds (gamma_N times the magnitude of the same computation on absolute values,
// see plain_peters_he.hpp) plus, for transients, the RK4 truncation error computed exactly.
#include "plain_reference_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

namespace {

using namespace rotorsim::inflow;
using namespace rotorsim::inflow::test;
using rotorsim::math::kPi;

// ---- forcing -------------------------------------------------------------------------------------
TEST(InflowPlainReference, ForcingFromBladeLoadsMatchesThePlainDoubleSumStateByState) {
  for (const StatePreset p : {StatePreset{15, 4, 4}, StatePreset{62, 8, 10}}) {
    const PetersHeModel m = make_peters_he_model(equal_element_options(p.max_harmonic, p.max_power, 4));
    PetersHeWorkspace ws(m);
    const Eigen::VectorXd az = blade_azimuths(4, 0.37);
    const Eigen::MatrixXd lift = loads_from_pressure(m, az, rich_loading);
    generalized_forcing(m, lift, az, kOmega, kRho, ws);
    const std::vector<plain::Mode> set = plain::modes(p.max_harmonic, p.max_power);
    const plain::Forcing f = plain::forcing(set, rotor_of(m), lift, az, 0.0L);
    ASSERT_EQ(static_cast<int>(set.size()), m.set.total());
    Worst w0, w1;
    double largest_harmonic = 0.0;
    const double g = plain::gamma_n(f.depth);
    for (int i = 0; i < m.n_cos(); ++i) {
      const int a = plain_cos(m, set, i);
      (m.set.cosine[i].r == 0 ? w0 : w1).add(ws.tau_c(i) - double(f.tau(a)), g * double(f.magnitude(a)));
      if (m.set.cosine[i].r > 0) largest_harmonic = std::fmax(largest_harmonic, std::abs(double(f.tau(a))));
    }
    for (int s = 0; s < m.n_sin(); ++s) {
      const int a = plain_sin(m, set, s);
      w1.add(ws.tau_s(s) - double(f.tau(a)), g * double(f.magnitude(a)));
      largest_harmonic = std::fmax(largest_harmonic, std::abs(double(f.tau(a))));
    }
    std::printf("%d states, 4 blades x 18 elements, 0P+1P+2P loading: tau vs plain blade sum "
                "(tol gamma_%d x sum of |terms|); largest m>=1 tau %.3e, tau_(0,1) %.3e\n",
                p.states, f.depth, largest_harmonic, double(f.tau(0)));
    w0.print("m = 0 states");
    w1.print("m >= 1 cosine and sine states");
    EXPECT_LE(w0.ratio, 1.0);
    EXPECT_LE(w1.ratio, 1.0);
  }
}

// ---- steady solution in skewed flow --------------------------------------------------------------
TEST(InflowPlainReference, SteadySkewedFlowMatchesThePlainSolveStateByStateAndOverTheDisc) {
  struct Flight {
    double mu, lambda_f;
  };
  for (const StatePreset p : {StatePreset{15, 4, 4}, StatePreset{62, 8, 10}}) {
    const PetersHeModel m = make_peters_he_model(equal_element_options(p.max_harmonic, p.max_power, 4));
    PetersHeWorkspace ws(m);
    const Eigen::VectorXd az = blade_azimuths(4, 0.37);
    const Eigen::MatrixXd lift = loads_from_pressure(m, az, rich_loading);
    const std::vector<plain::Mode> set = plain::modes(p.max_harmonic, p.max_power);
    const plain::Forcing f = plain::forcing(set, rotor_of(m), lift, az, 0.0L);
    const int n = static_cast<int>(set.size());
    // lambda_f + lambda_m > 0 in each (X < 1: the library clamps X = 1 beyond, the plain model does not).
    for (const Flight fl : {Flight{0.2, 0.01}, Flight{0.35, -0.01}, Flight{0.0, 0.0}}) {
      generalized_forcing(m, lift, az, kOmega, kRho, ws);
      PetersHeState s = make_state(m);
      solve_steady(m, condition(fl.mu, fl.lambda_f), s, ws);
      const plain::Condition c = plain_condition(fl.mu, fl.lambda_f);
      const plain::Steady ps = plain::steady(set, f, c);
      // Sensitivity to lambda_m (central difference of the plain chain) times the library's lambda_m accuracy.
      const double dlm = lambda_m_accuracy(f, ps);
      const Real h = ps.flow.lambda_m * 1e-6L;
      const plain::Steady up = plain::steady_for_lambda_m(set, f, c, ps.flow.lambda_m + h);
      const plain::Steady dn = plain::steady_for_lambda_m(set, f, c, ps.flow.lambda_m - h);
      const int depth_alpha = f.depth + n + 2 * p.max_harmonic + 40;  // + V, X, X powers, Gamma, L y
      const int depth_lambda = depth_alpha + n + 3 * max_j(set) + 10;  // + the sum of eq. 13
      std::printf("%d states, mu = %.2f, lambda_f = %+.2f: X = %.4f, V_T = %.5f, V = %.5f, lambda_m = %.6f\n", p.states,
                  fl.mu, fl.lambda_f, double(ps.flow.x), double(ps.flow.v_t), double(ps.flow.v), double(ps.flow.lambda_m));
      Worst wl, wa, wd, we;
      wl.add(s.lambda_m - double(ps.flow.lambda_m), dlm);
      auto tol_state = [&](int a) {
        return plain::gamma_n(depth_alpha) * double(ps.magnitude(a)) +
               double(std::abs(up.alpha(a) - dn.alpha(a)) / (2 * h)) * dlm;
      };
      for (int i = 0; i < m.n_cos(); ++i) {
        const int a = plain_cos(m, set, i);
        wa.add(s.alpha(i) - double(ps.alpha(a)), tol_state(a));
      }
      for (int q = 0; q < m.n_sin(); ++q) {
        const int a = plain_sin(m, set, q);
        wa.add(s.beta(q) - double(ps.alpha(a)), tol_state(a));
      }
      auto tol_lambda = [&](double rbar, double psi) {
        const Real d = (plain::inflow(set, up.alpha, rbar, psi) - plain::inflow(set, dn.alpha, rbar, psi)) / (2 * h);
        return plain::gamma_n(depth_lambda) * double(plain::inflow_magnitude(set, ps.magnitude, rbar)) +
               std::abs(double(d)) * dlm;
      };
      for (int ir = 0; ir < 10; ++ir)
        for (int ip = 0; ip < 24; ++ip) {
          const double rbar = 0.05 + 0.1 * ir, psi = ip * kPi / 12.0;
          wd.add(inflow_at(m, s, rbar, psi) - double(plain::inflow(set, ps.alpha, rbar, psi)), tol_lambda(rbar, psi));
        }
      Eigen::MatrixXd at_elements(m.n_elements, 4);
      inflow_at_elements(m, s, az, at_elements, ws);
      for (int q = 0; q < 4; ++q)
        for (int k = 0; k < m.n_elements; ++k)
          we.add(at_elements(k, q) - double(plain::inflow(set, ps.alpha, m.element_rbar(k), az(q))),
                 tol_lambda(m.element_rbar(k), az(q)));
      wl.print("lambda_m");
      wa.print("alpha, beta state by state");
      wd.print("lambda(r, psi), 10 radii x 24 azimuths");
      we.print("lambda at the blade elements");
      EXPECT_LE(wl.ratio, 1.0);
      EXPECT_LE(wa.ratio, 1.0);
      EXPECT_LE(wd.ratio, 1.0);
      EXPECT_LE(we.ratio, 1.0);
    }
  }
}

// ---- transients ----------------------------------------------------------------------------------
// RK4 stability polynomial for y' = -y/T over a step z = h/T.
double rk4_factor(double z) { return 1.0 - z + z * z / 2.0 - z * z * z / 6.0 + z * z * z * z / 24.0; }

TEST(InflowPlainReference, DecoupledHigherHarmonicStepFollowsItsClosedFormTimeConstant) {
  // Hover (X = 0): L is block-diagonal in the harmonic, and with (M, P) = (4, 4) the harmonics r = 3 and
  // r = 4 hold one radial function each, (3,4) and (4,5). Their rows of eqs 14-15 are then scalar:
  //   K_j^r a' + V a / Gamma^rr_jj = tau/2,
  // Gamma^rr_jj from the even-case closed form with m = r, n = j: (-1)^(j-r) = -1 (j - r odd) and
  // 1/((n-j)^2 - 1) = -1, so Gamma^rr_jj = 2(2j+1) / [H_j^r 2j (2j+2)] = (2j+1) / [2 H_j^r j (j+1)],
  // and with K_j^r = (2/pi) H_j^r the time constant is T = K Gamma / V = (2j+1) / (pi j (j+1) V) in 1/Omega,
  // the steady value a_ss = Gamma tau / (2V). In hover V = [lambda (lambda + lambda_m)]/V_T = 2 lambda_m
  // (lambda = V_T = lambda_m), with lambda_m = sqrt(C_T/2) from momentum and C_T summed from the loads.
  // H_4^3 = 6!! 0!! / (7!! 1!!) = 48/105, H_5^4 = 8!! 0!! / (9!! 1!!) = 384/945.
  // For a step d tau from rest, RK4 with n_sub sub-steps per frame gives exactly
  // a_n - a_0 = d a_ss (1 - R(z)^(n n_sub)), z = h_sub/T, d a_ss = Gamma d tau/(2V): the library must match
  // that to round-off, and the continuous 1 - exp(-t/T) within RK4's a-priori truncation bound: per step
  // |R(z) - exp(-z)| <= z^5/120 (z < 1, alternating Taylor tail), so |R^N - exp(-Nz)| <= N z^5/120 as both
  // factors are below 1 in modulus. (a_0 is not zero: with 4
  // blades the axisymmetric load has a 4/rev blade-passage part, tau of harmonic 4.)
  const PetersHeModel m = make_peters_he_model(gauss_options(4, 4, 4, 12));
  PetersHeWorkspace ws(m);
  const Eigen::VectorXd az = blade_azimuths(4, 0.0);
  const Eigen::MatrixXd lift = loads_from_pressure(m, az, [](double r, double) { return 800.0 * r; });
  generalized_forcing(m, lift, az, kOmega, kRho, ws);
  PetersHeState s = make_state(m);
  const InflowInputs in = condition(0.0, 0.0);
  solve_steady(m, in, s, ws);
  const double lambda_m = std::sqrt(thrust_coefficient(m, lift) / 2.0);
  const double v = 2.0 * lambda_m;
  struct Harm {
    int r, j;
    double h;
    double dtau_c, dtau_s;
  };
  const Harm hs[] = {{3, 4, 48.0 / 105.0, 2.0e-4, -1.5e-4}, {4, 5, 384.0 / 945.0, -1.2e-4, 2.5e-4}};
  int ic[2] = {-1, -1}, is[2] = {-1, -1};
  for (int k = 0; k < 2; ++k) {
    for (int i = 0; i < m.n_cos(); ++i)
      if (m.set.cosine[i].r == hs[k].r && m.set.cosine[i].j == hs[k].j) ic[k] = i;
    for (int i = 0; i < m.n_sin(); ++i)
      if (m.set.sine[i].r == hs[k].r && m.set.sine[i].j == hs[k].j) is[k] = i;
    ws.tau_c(ic[k]) += hs[k].dtau_c;
    ws.tau_s(is[k]) += hs[k].dtau_s;
  }
  const PetersHeState rest = s;
  const double dt = 0.002, h = kOmega * dt;
  Worst wdisc, wcont;
  double worst_rk4 = 0.0;
  for (int n = 1; n <= 60; ++n) {
    const StepReport rep = advance(m, in, dt, s, ws);
    for (int k = 0; k < 2; ++k) {
      const int j = hs[k].j;
      const double gamma_jj = (2.0 * j + 1.0) / (2.0 * hs[k].h * j * (j + 1.0));
      const double t_const = (2.0 * j + 1.0) / (kPi * j * (j + 1.0) * v);
      const double z = h / rep.substeps / t_const;
      const int steps = n * rep.substeps;
      const double discrete = 1.0 - std::pow(rk4_factor(z), steps), continuous = 1.0 - std::exp(-n * h / t_const);
      worst_rk4 = std::fmax(worst_rk4, std::abs(discrete - continuous));
      for (int c = 0; c < 2; ++c) {
        const double ss = gamma_jj * (c == 0 ? hs[k].dtau_c : hs[k].dtau_s) / (2.0 * v);
        const double start = c == 0 ? rest.alpha(ic[k]) : rest.beta(is[k]);
        const double got = (c == 0 ? s.alpha(ic[k]) : s.beta(is[k])) - start;
        // Round-off: ~40 operations per sub-step on this state (of size |start| + |ss|), accumulated at
        // most linearly by a contracting recursion, plus lambda_m (hence V) to a few ulps.
        const double tol = plain::gamma_n(40 * steps + 40) * (std::abs(ss) + std::abs(start));
        wdisc.add(got - ss * discrete, tol);
        wcont.add(got - ss * continuous, std::abs(ss) * steps * std::pow(z, 5) / 120.0 + tol);
      }
      if (n == 60 && k == 0)
        std::printf("hover, lambda_m = %.5f, V = 2 lambda_m, %d RK4 sub-steps of %.4f/Omega per 2 ms frame\n", lambda_m,
                    rep.substeps, h / rep.substeps);
      if (n == 60)
        std::printf("  (%d,%d): T = (2j+1)/(pi j (j+1) V) = %.4f/Omega = %.2f ms; after 60 frames d alpha = %.6e, "
                    "d beta = %.6e, 1 - exp(-t/T) = %.6f\n",
                    hs[k].r, j, t_const, 1e3 * t_const / kOmega, s.alpha(ic[k]) - rest.alpha(ic[k]),
                    s.beta(is[k]) - rest.beta(is[k]), continuous);
    }
  }
  wdisc.print("vs the exact RK4 discrete response");
  wcont.print("vs 1 - exp(-t/T) (tol adds N z^5/120)");
  std::printf("  actual RK4 time-step error |R(z)^N - exp(-Nz)| at most %.2e over the run\n", worst_rk4);
  EXPECT_LE(wdisc.ratio, 1.0);
  EXPECT_LE(wcont.ratio, 1.0);
}

// Coupled step: a' = A a + b with A = -M^-1 V L^-1 frozen. The library after N RK4 sub-steps of h against
// the plain a_ss + P^N (a_0 - a_ss), P = P(hA) the RK4 propagator (round-off), and a_ss + E^N (a_0 - a_ss),
// E = exp(hA), within the time-step error bounded from the one-step error alone:
// P^N - E^N = sum_k P^k (P - E) E^(N-1-k), so ||P^N - E^N|| <= N max_k ||P^k|| max_k ||E^k|| ||P - E||.
void coupled_step(int blades, double mu, double lambda_f, const std::function<double(double, double)>& base,
                  const std::function<double(double, double)>& stepped, const char* what) {
  const PetersHeModel m = make_peters_he_model(gauss_options(8, 10, blades, 20));
  PetersHeWorkspace ws(m);
  const Eigen::VectorXd az = blade_azimuths(blades, 0.21);
  const Eigen::MatrixXd l0 = loads_from_pressure(m, az, base);
  const Eigen::MatrixXd l1 = loads_from_pressure(m, az, stepped);
  const std::vector<plain::Mode> set = plain::modes(8, 10);
  const int n = static_cast<int>(set.size());
  const plain::Rotor rotor = rotor_of(m);
  const plain::Forcing f0 = plain::forcing(set, rotor, l0, az, 0.0L), f1 = plain::forcing(set, rotor, l1, az, 0.0L);
  const plain::Condition c = plain_condition(mu, lambda_f);
  const plain::Steady s0 = plain::steady(set, f0, c);
  // The step leaves tau_(0,1) (hence lambda_m, V and X) unchanged: the new steady state at the same flow.
  const plain::Steady s1 = plain::steady_for_lambda_m(set, f1, c, s0.flow.lambda_m);
  const plain::Matrix a = plain::system_matrix(set, s0.gain, s0.flow);
  const plain::Vector d0 = s0.alpha - s1.alpha;

  InflowInputs in = condition(mu, lambda_f);
  PetersHeState s = make_state(m);
  generalized_forcing(m, l0, az, kOmega, kRho, ws);
  solve_steady(m, in, s, ws);
  generalized_forcing(m, l1, az, kOmega, kRho, ws);
  const double dt = 0.002, h = kOmega * dt;
  const double kappa = double(plain::norm_inf(s0.gain) * plain::norm_inf(plain::inverse(s0.gain)));
  const double scale = double(std::fmax(s0.alpha.cwiseAbs().maxCoeff(), s1.alpha.cwiseAbs().maxCoeff()));
  const double moved = double(d0.cwiseAbs().maxCoeff());
  Worst wdisc, wcont;
  double rk4_err = 0.0;
  int substeps = 0;
  double one_step = 0.0, max_pk = 1.0, max_ek = 1.0;
  plain::Matrix sub_p, sub_e, pk, ek;
  plain::Matrix frame_propagator, p_n = plain::Matrix::Identity(n, n);
  for (int frame = 1; frame <= 50; ++frame) {
    const StepReport rep = advance(m, in, dt, s, ws);
    if (frame == 1) {
      substeps = rep.substeps;
      const plain::Matrix sub = plain::rk4_propagator(a, h / substeps);
      frame_propagator = plain::Matrix::Identity(n, n);
      for (int k = 0; k < substeps; ++k) frame_propagator = sub * frame_propagator;
    }
    ASSERT_EQ(rep.substeps, substeps);
    if (frame == 1) {
      const plain::Matrix sub = plain::rk4_propagator(a, h / substeps), exact = plain::expm(a * Real(h / substeps));
      one_step = double(plain::norm_inf(sub - exact));
      sub_p = sub;
      sub_e = exact;
      pk = ek = plain::Matrix::Identity(n, n);
    }
    for (int k = 0; k < substeps; ++k) {  // running max of ||P^k||, ||E^k|| over the sub-steps so far
      pk = sub_p * pk;
      ek = sub_e * ek;
      max_pk = std::fmax(max_pk, double(plain::norm_inf(pk)));
      max_ek = std::fmax(max_ek, double(plain::norm_inf(ek)));
    }
    p_n = frame_propagator * p_n;
    if (frame % 5 != 0) continue;
    const plain::Vector discrete = s1.alpha + p_n * d0;
    const plain::Vector continuous = s1.alpha + plain::expm(a * static_cast<Real>(frame * h)) * d0;
    // Round-off: per sub-step four products with the explicit L^-1 (forward error ~ n u kappa(L)) and
    // ~30 vector operations, accumulated at most linearly over the sub-steps of a contracting recursion;
    // plus the initial steady state's own round-off (forcing depth, L y).
    const int depth = frame * substeps * (4 * n + 30) + f1.depth + 2 * n + 60;
    const double tol = plain::gamma_n(depth) * kappa * scale;
    const double rk4_tol = frame * substeps * max_pk * max_ek * one_step * moved;
    for (int i = 0; i < m.n_cos(); ++i) {
      const int k = plain_cos(m, set, i);
      const double e = double(continuous(k) - discrete(k));
      rk4_err = std::fmax(rk4_err, std::abs(e));
      wdisc.add(s.alpha(i) - double(discrete(k)), tol);
      wcont.add(s.alpha(i) - double(continuous(k)), rk4_tol + tol);
    }
    for (int q = 0; q < m.n_sin(); ++q) {
      const int k = plain_sin(m, set, q);
      const double e = double(continuous(k) - discrete(k));
      rk4_err = std::fmax(rk4_err, std::abs(e));
      wdisc.add(s.beta(q) - double(discrete(k)), tol);
      wcont.add(s.beta(q) - double(continuous(k)), rk4_tol + tol);
    }
  }
  std::printf("%s: 62 states, X = %.4f, lambda_m = %.5f, V = %.5f, %d sub-steps per 2 ms frame, kappa_inf(L) = %.1f\n",
              what, double(s0.flow.x), double(s0.flow.lambda_m), double(s0.flow.v), substeps, kappa);
  std::printf("  step moves the states by up to %.3e (largest state %.3e); plain RK4 vs exact exponential: %.2e; "
              "one-step ||P - E|| = %.2e, max ||P^k|| = %.3f, max ||E^k|| = %.3f\n",
              moved, scale, rk4_err, one_step, max_pk, max_ek);
  wdisc.print("vs plain RK4 propagator P(hA)^N");
  wcont.print("vs plain exp(tA) (tol adds the RK4 bound)");
  EXPECT_LE(wdisc.ratio, 1.0);
  EXPECT_LE(wcont.ratio, 1.0);
  EXPECT_GT(moved, 0.1 * scale);  // the step is not a round-off perturbation
}

TEST(InflowPlainReference, CoupledHigherHarmonicStepInHoverMatchesTheMatrixExponential) {
  // Hover: L block-diagonal in r, each harmonic block a full Gram matrix over j. A load step with 1P and 2P
  // content (4 blades: sum_q cos psi_q = 0, so tau_(0,1) and lambda_m do not move).
  coupled_step(
      4, 0.0, 0.0, [](double r, double) { return 900.0 * r; },
      [](double r, double p) {
        return 900.0 * r + 600.0 * r * r * std::cos(p) - 300.0 * r * std::sin(p) + 250.0 * r * std::cos(2 * p);
      },
      "hover, 1P/2P load step");
}

TEST(InflowPlainReference, CoupledSineStepInSkewedFlowMatchesTheMatrixExponential) {
  // mu = 0.2: L^s couples every harmonic (X^|m-r| -+ X^(m+r) terms). The step adds sine loads only and the
  // sine states never feed lambda_m = (2/sqrt3)(L^c^-1 alpha)_1, so V and X stay frozen and the response
  // is linear. 16 blades keep the blade sums free of cosine content up to m = 8 (aliases at 16 +- 1, 2).
  coupled_step(
      16, 0.2, 0.01, [](double r, double p) { return 1000.0 * r * (1.0 - 0.2 * std::cos(p)); },
      [](double r, double p) {
        return 1000.0 * r * (1.0 - 0.2 * std::cos(p)) + 500.0 * r * std::sin(p) - 350.0 * r * r * std::sin(2 * p);
      },
      "mu = 0.2, 1P/2P sine load step");
}

// ---- skew lag (eq. 19) ----------------------------------------------------------------------------
TEST(InflowPlainReference, SkewLagRelaxesWithTheMassFlowParameterV) {
  // Eq. 19: X' = (X_qs - X)/tau_X with tau_X = c_X/V, tau_S = c_S/V_T, tau_R = c_R/V_T (distinct c's).
  // With M = 0 the gain matrix is L^00, independent of X, so a wake skew started at 0 relaxes without
  // moving lambda_m: V, V_T and X_qs stay at their steady values and X(t) = X_qs (1 - exp(-t V / c_X))
  // exactly (the update is the exact exponential). Likewise kappa_s after a roll-rate step. mu = 0.03
  // and a heavy disc make V/V_T = 1.7, so tau_X with V_T in place of V is far off.
  PetersHeOptions o = gauss_options(0, 4, 4, 12);
  o.distortion.enabled = true;
  o.distortion.curvature_gain_constant = 1.5;
  o.distortion.tau_x_coefficient = 0.5;
  o.distortion.tau_s_coefficient = 0.9;
  o.distortion.tau_r_coefficient = 0.7;
  const PetersHeModel m = make_peters_he_model(o);
  PetersHeWorkspace ws(m);
  const Eigen::VectorXd az = blade_azimuths(4, 0.0);
  const Eigen::MatrixXd lift = loads_from_pressure(m, az, [](double r, double) { return 1400.0 * r; });
  generalized_forcing(m, lift, az, kOmega, kRho, ws);
  InflowInputs in = condition(0.03, 0.0);
  PetersHeState s = make_state(m);
  solve_steady(m, in, s, ws);
  const std::vector<plain::Mode> set = plain::modes(0, 4);
  const plain::Forcing f = plain::forcing(set, rotor_of(m), lift, az, 0.0L);
  const plain::Steady ps = plain::steady(set, f, plain_condition(0.03, 0.0));
  const double x_qs = double(ps.flow.x), v = double(ps.flow.v), v_t = double(ps.flow.v_t);
  const double lambda = double(ps.flow.lambda_m);
  in.roll_rate_bar = 0.1 / kOmega;
  const double ks_qs = in.roll_rate_bar / lambda;  // eq. 18, no flap rate, lambda_f = 0
  s.distortion.skew_x = 0.0;
  s.distortion.spacing_s = 0.0;
  Worst wx, wsp, wk;
  const double h = kOmega * 0.002;
  for (int n = 1; n <= 150; ++n) {
    advance(m, in, 0.002, s, ws);
    const double t = n * h;
    // Round-off: ~10 operations per update accumulated over n updates, plus X_qs, V from lambda_m (relative
    // accuracy of lambda_m enters X, V at most 1:1 here).
    const double rel = plain::gamma_n(10 * n + 30) + lambda_m_accuracy(f, ps) / lambda;
    wx.add(s.distortion.skew_x - x_qs * (1.0 - std::exp(-t * v / 0.5)), rel * x_qs);
    wsp.add(s.distortion.spacing_s - 2.0 * kPi * v_t * (1.0 - std::exp(-t * v_t / 0.9)), rel * 2.0 * kPi * v_t);
    wk.add(s.distortion.kappa_s - ks_qs * (1.0 - std::exp(-t * v_t / 0.7)), rel * ks_qs);
  }
  std::printf("M = 0, mu = 0.03: X_qs = %.5f, V = %.5f, V_T = %.5f (V/V_T = %.3f), lambda_m = %.5f (lib %.5f)\n", x_qs, v,
              v_t, v / v_t, lambda, s.lambda_m);
  wx.print("X(t) vs X_qs (1 - exp(-t V/c_X))");
  wsp.print("S(t) vs 2 pi V_T (1 - exp(-t V_T/c_S))");
  wk.print("kappa_s(t) vs kappa_qs (1 - exp(-t V_T/c_R))");
  EXPECT_LE(wx.ratio, 1.0);
  EXPECT_LE(wsp.ratio, 1.0);
  EXPECT_LE(wk.ratio, 1.0);
}

}  // namespace
