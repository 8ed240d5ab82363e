// Wake curvature (paper eqs 16-18, note §8) against hand-derived and plain-reference answers: the
// three-state steady solution multiplied out by hand for both signs of the skew (wind from ahead, behind
// and the side) and of the curvature, the same at 62 states against the plain dense solve, and the mean
// inflow lambda_m that a step reports against its definition (2/sqrt3)[(L + K_Re C)^-1 alpha]_(0,1).
#include "plain_reference_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace {

using namespace rotorsim::inflow;
using namespace rotorsim::inflow::test;
using rotorsim::math::kPi;

// C_T, C_Mc, C_Ms summed directly from the loads (note §4.4: C_Mc = sum L r cos psi dr / (rho pi R^2 (Omega R)^2 R)).
struct Coefficients {
  double ct = 0, cmc = 0, cms = 0;
};
Coefficients coefficients(const PetersHeModel& m, const Eigen::MatrixXd& lift, const Eigen::VectorXd& az) {
  Coefficients c;
  const double tip = kOmega * m.radius_m, area = kPi * m.radius_m * m.radius_m;
  for (int q = 0; q < m.n_blades; ++q)
    for (int k = 0; k < m.n_elements; ++k) {
      const double force = lift(k, q) * m.radius_m * m.element_width_rbar(k);
      c.ct += force;
      c.cmc += force * m.element_rbar(k) * std::cos(az(q));
      c.cms += force * m.element_rbar(k) * std::sin(az(q));
    }
  const double q0 = kRho * area * tip * tip;
  c.ct /= q0;
  c.cmc /= q0;
  c.cms /= q0;
  return c;
}

// lambda_m from momentum, 2 lambda_m sqrt(mu^2 + (lambda_f + lambda_m)^2) = C_T, by bisection.
double momentum_lambda_m(double ct, double mu, double lambda_f) {
  double lo = 1e-9, hi = 1.0;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (2.0 * mid * std::hypot(mu, lambda_f + mid) < ct ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

struct Curvature {
  double beta_w, q, p, b1c, b1s;  // wind azimuth (rad), pitch/roll/flap rates in rad/s
};

TEST(InflowCurvatureReference, ThreeStateCurvatureAndSkewMatchTheHandSolutionForBothSignsOfXAndKappa) {
  // (M, P) = (1, 1): states (0,1), (1,2)c, (1,2)s; lambda_0 = sqrt3 alpha_1^0, lambda_1c = sqrt(15/2)
  // alpha_2^1, lambda_1s = sqrt(15/2) beta_2^1 (phi_1^0 = sqrt3, phi_2^1 = sqrt(15/2) rbar). In wind axes the
  // steady solution alpha = (L + K_Re C) y, y = V^-1 tau/2, with
  //   L^c = [[Gamma^00_11, X Gamma^01_12], [2X Gamma^10_21, (1 - X^2) Gamma^11_22]], L^s = (1 + X^2) Gamma^11_22,
  //   Gamma^00_11 = 3/4, Gamma^10_21 = -Gamma^01_12 = (pi/2)/sqrt10, Gamma^11_22 = 5/8   (§4.5),
  //   tau_1^0 = (sqrt3/2) C_T, tau_2^1c,s = sqrt(15/2) C_Mc,s   (§4.4), y_1 = (sqrt3/2) lambda_m (momentum),
  //   K_Re C = 2 dL_PP(i,k)/(s_i t_k) with dL_PP(1c,T) = K kc (1/2 - 3/4 X^2), dL_PP(1s,T) = K ks (1/2 + 3/4 X^2),
  //   dL_PP(T,1c) = K kc/2, dL_PP(T,1s) = K ks/2   (§8; s = (sqrt3, sqrt7.5, sqrt7.5), t = (sqrt3/2, sqrt7.5, sqrt7.5)).
  // Multiplying out (wind axes, subscript w):
  //   lambda_0   = (9/8) lambda_m + [-(3 pi/8) X + K kc_w/2] C_Mc,w / V + (K ks_w/2) C_Ms,w / V
  //   lambda_1c,w = [(3 pi/4) X + K kc_w (1 - 1.5 X^2)] lambda_m + (75/32)(1 - X^2) C_Mc,w / V
  //   lambda_1s,w = K ks_w (1 + 1.5 X^2) lambda_m + (75/32)(1 + X^2) C_Ms,w / V
  // with kc = (q - beta1c')/(lambda_f + lambda_m), ks = (p - beta1s')/(lambda_f + lambda_m) (eqs 17-18), and a
  // first-harmonic pair (kc, ks), (C_Mc, C_Ms) rotated into wind axes by the wind azimuth beta_w, the inflow
  // pair rotated back. beta_w = pi puts the shaft-frame skew at -X: the X-odd terms flip, the X^2 terms do
  // not; beta_w = pi/2 (side wind) puts the (1 + 1.5 X^2) factor on the shaft's lambda_1c. Pitch and roll
  // rates of both signs and a case with flap rates.
  const double k_re = 1.5, mu = 0.15, lambda_f = 0.01;
  PetersHeOptions o = gauss_options(1, 1, 4, 12);
  o.distortion.enabled = true;
  o.distortion.curvature_gain_constant = k_re;
  o.distortion.tau_x_coefficient = o.distortion.tau_s_coefficient = o.distortion.tau_r_coefficient = 32.0 / (15.0 * kPi);
  o.skew_refresh_tolerance = 0.0;  // the stepped run refactors L at its exact X
  const PetersHeModel m = make_peters_he_model(o);
  ASSERT_EQ(m.set.total(), 3);
  PetersHeWorkspace ws(m);
  const Eigen::VectorXd az = blade_azimuths(4, 0.3);
  const Eigen::MatrixXd lift = loads_from_pressure(
      m, az, [](double r, double p) { return 1000.0 * r * (1.0 + 0.3 * std::cos(p) - 0.4 * std::sin(p)); });
  const Coefficients cf = coefficients(m, lift, az);
  const double lm = momentum_lambda_m(cf.ct, mu, lambda_f);
  const double lambda = lambda_f + lm, v_t = std::hypot(mu, lambda), v = (mu * mu + lambda * (lambda + lm)) / v_t;
  const double x = std::tan(0.5 * std::atan2(mu, lambda));
  std::printf("3 states, mu = %.2f: C_T = %.5f, C_Mc = %+.2e, C_Ms = %+.2e, lambda_m = %.5f, X = %.4f (X^2 = %.3f), V = %.5f\n",
              mu, cf.ct, cf.cmc, cf.cms, lm, x, x * x, v);
  const Curvature cases[] = {{0.0, 0.2, 0.0, 0.0, 0.0},      {0.0, -0.2, 0.0, 0.0, 0.0},       {0.0, 0.0, 0.15, 0.0, 0.0},
                             {0.0, 0.0, -0.15, 0.0, 0.0},    {kPi, 0.2, 0.0, 0.0, 0.0},        {kPi, 0.0, -0.15, 0.0, 0.0},
                             {kPi / 2, 0.2, 0.0, 0.0, 0.0},  {kPi / 2, 0.0, 0.15, 0.0, 0.0},   {0.0, 0.1, -0.05, 0.03, -0.02},
                             {kPi, 0.0, 0.0, 0.0, 0.0}};
  Worst w_steady, w_stepped;
  for (const Curvature& c : cases) {
    const double cb = std::cos(c.beta_w), sb = std::sin(c.beta_w);
    const double kc = (c.q - c.b1c) / kOmega / lambda, ks = (c.p - c.b1s) / kOmega / lambda;
    const double kcw = kc * cb + ks * sb, ksw = -kc * sb + ks * cb;
    const double cmcw = cf.cmc * cb + cf.cms * sb, cmsw = -cf.cmc * sb + cf.cms * cb;
    const double terms0[] = {9.0 / 8.0 * lm, -(3 * kPi / 8) * x * cmcw / v, k_re * kcw / 2 * cmcw / v, k_re * ksw / 2 * cmsw / v};
    const double terms1c[] = {(3 * kPi / 4) * x * lm, k_re * kcw * (1 - 1.5 * x * x) * lm, 75.0 / 32.0 * (1 - x * x) * cmcw / v};
    const double terms1s[] = {k_re * ksw * (1 + 1.5 * x * x) * lm, 75.0 / 32.0 * (1 + x * x) * cmsw / v};
    auto total = [](const double* t, int n, double& magnitude) {
      double s = 0;
      for (int i = 0; i < n; ++i) {
        s += t[i];
        magnitude += std::abs(t[i]);
      }
      return s;
    };
    double mag = 0.0;
    const double l0 = total(terms0, 4, mag), l1cw = total(terms1c, 3, mag), l1sw = total(terms1s, 2, mag);
    const double l1c = l1cw * cb - l1sw * sb, l1s = l1cw * sb + l1sw * cb;  // back to the shaft frame
    // Round-off: forcing (4 blades x 12 elements) and the short chains of V, X, L, C (~100 operations) on
    // the magnitude of the terms; lambda_m to its accuracy relative to itself (every term is <= linear in it).
    const double tol = (plain::gamma_n(200) + 2 * (1e-15 * (1 + lm) / lm + plain::gamma_n(80))) * mag;
    InflowInputs in = condition(mu, lambda_f);
    in.wind_azimuth_rad = c.beta_w;
    in.pitch_rate_bar = c.q / kOmega;
    in.roll_rate_bar = c.p / kOmega;
    in.beta1c_rate_bar = c.b1c / kOmega;
    in.beta1s_rate_bar = c.b1s / kOmega;
    // The loads stay fixed in the shaft frame; only the wind direction changes.
    generalized_forcing(m, lift, az, kOmega, kRho, ws);
    PetersHeState s = make_state(m);
    solve_steady(m, in, s, ws);
    const double got[] = {std::sqrt(3.0) * s.alpha(0), std::sqrt(7.5) * s.alpha(1), std::sqrt(7.5) * s.beta(0)};
    const double want[] = {l0, l1c, l1s};
    for (int i = 0; i < 3; ++i) w_steady.add(got[i] - want[i], tol);
    // Time-stepped to rest (L, C and the Woodbury update of the step; lags of X and kappa), from zero states.
    PetersHeState d = make_state(m);
    d.lambda_m = 0.03;
    const int frames = 3000;  // 6 s; slowest time constant printed below
    for (int n = 0; n < frames; ++n) advance(m, in, 0.002, d, ws);
    const double got_d[] = {std::sqrt(3.0) * d.alpha(0), std::sqrt(7.5) * d.alpha(1), std::sqrt(7.5) * d.beta(0)};
    // The stepped rest state is the fixed point of the step, which applies (L + K_Re C)^-1 through the
    // explicit L^-1 (Gauss–Jordan) and the Woodbury update: forward error ~ n u kappa_inf(L + K_Re C).
    const std::vector<plain::Mode> set = plain::modes(1, 1);
    const plain::Matrix gain = plain::gain_matrix(set, x) + plain::curvature_matrix(set, k_re, kcw, ksw, x);
    const double kappa = double(plain::norm_inf(gain) * plain::norm_inf(plain::inverse(gain)));
    const double tol_step = tol + plain::gamma_n(4 * 3 + 60) * kappa * mag;
    for (int i = 0; i < 3; ++i) w_stepped.add(got_d[i] - want[i], tol_step);
    std::printf("  beta_w = %5.1f deg, q = %+.2f, p = %+.2f, b1c' = %+.2f, b1s' = %+.2f rad/s: kappa_w = (%+.4f, %+.4f); "
                "lambda_0/1c/1s hand %+.6e %+.6e %+.6e, steady err %.1e %.1e %.1e, stepped err %.1e %.1e %.1e\n",
                c.beta_w * 180 / kPi, c.q, c.p, c.b1c, c.b1s, kcw, ksw, l0, l1c, l1s, got[0] - l0, got[1] - l1c,
                got[2] - l1s, got_d[0] - l0, got_d[1] - l1c, got_d[2] - l1s);
  }
  // Time constants (1/Omega): lags c/V_T and c/V; inflow modes K Gamma / V <= (2/pi)(3/4)/V_T.
  const double t_slow = std::fmax(32.0 / (15.0 * kPi) / std::fmin(v, v_t), 1.5 / (kPi * v_t));
  std::printf("  slowest time constant %.2f/Omega; 6 s = %.0f of them: the stepped residual is e^-%.0f of the start, "
              "the stepped tolerance adds n u kappa(L + K_Re C) for the explicit inverse\n",
              t_slow, kOmega * 6.0 / t_slow, kOmega * 6.0 / t_slow);
  w_steady.print("solve_steady vs hand solution");
  w_stepped.print("stepped 6 s vs hand solution");
  EXPECT_LE(w_steady.ratio, 1.0);
  EXPECT_LE(w_stepped.ratio, 1.0);
}

TEST(InflowCurvatureReference, CurvatureAtSixtyTwoStatesMatchesThePlainSolveWithBothSkewSigns) {
  // 62 states, mu = 0.15, pitch and roll rates, wind from ahead and behind (beta_w = 0, pi) and the side:
  // the library's steady solve and its time-stepped rest state (Woodbury update of (L + K_Re C)^-1 in the
  // step) against the plain dense solve with the curvature increment, as lambda(r, psi) over the disc.
  const double k_re = 1.5;
  PetersHeOptions o = gauss_options(8, 10, 16, 20);
  o.distortion.enabled = true;
  o.distortion.curvature_gain_constant = k_re;
  o.distortion.tau_x_coefficient = o.distortion.tau_s_coefficient = o.distortion.tau_r_coefficient = 32.0 / (15.0 * kPi);
  o.skew_refresh_tolerance = 0.0;
  const PetersHeModel m = make_peters_he_model(o);
  PetersHeWorkspace ws(m);
  const Eigen::VectorXd az = blade_azimuths(16, 0.0);
  const Eigen::MatrixXd lift = loads_from_pressure(m, az, rich_loading);
  const std::vector<plain::Mode> set = plain::modes(8, 10);
  const int n = static_cast<int>(set.size());
  for (const double beta_w : {0.0, kPi, kPi / 2}) {
    for (const double sign : {1.0, -1.0}) {
      plain::Condition c = plain_condition(0.15, 0.01);
      c.wind_azimuth_rad = beta_w;
      c.k_re = k_re;
      c.pitch_rate_bar = sign * 0.2 / kOmega;
      c.roll_rate_bar = -sign * 0.1 / kOmega;
      const plain::Forcing f = plain::forcing(set, rotor_of(m), lift, az, beta_w);
      const plain::Steady ps = plain::steady(set, f, c);
      plain::Condition c0 = c;
      c0.k_re = 0;
      const plain::Steady ps0 = plain::steady(set, f, c0);
      InflowInputs in = condition(0.15, 0.01);
      in.wind_azimuth_rad = beta_w;
      in.pitch_rate_bar = double(c.pitch_rate_bar);
      in.roll_rate_bar = double(c.roll_rate_bar);
      generalized_forcing(m, lift, az, kOmega, kRho, ws);
      PetersHeState s = make_state(m);
      solve_steady(m, in, s, ws);
      PetersHeState d = make_state(m);
      d.lambda_m = 0.03;
      for (int k = 0; k < 3000; ++k) advance(m, in, 0.002, d, ws);
      const int depth = f.depth + n + 2 * 8 + 40 + n + 3 * max_j(set) + 10;
      const double dlm = lambda_m_accuracy(f, ps);
      // The stepped rest state applies (L + K_Re C)^-1 through the explicit L^-1 and the Woodbury update.
      const double kappa = double(plain::norm_inf(ps.gain) * plain::norm_inf(plain::inverse(ps.gain)));
      Worst w_s, w_d;
      double effect = 0.0;
      for (int ir = 0; ir < 10; ++ir)
        for (int ip = 0; ip < 24; ++ip) {
          const double rbar = 0.05 + 0.1 * ir, psi = ip * kPi / 12.0;
          const double want = double(plain::inflow(set, ps.alpha, rbar, psi - beta_w));
          effect = std::fmax(effect, std::abs(want - double(plain::inflow(set, ps0.alpha, rbar, psi - beta_w))));
          // lambda is at most linear in lambda_m through V^-1 and kappa: relative accuracy of lambda_m.
          const double tol = (plain::gamma_n(depth) + 2 * dlm / double(ps.flow.lambda_m)) *
                             double(plain::inflow_magnitude(set, ps.magnitude, rbar));
          w_s.add(inflow_at(m, s, rbar, psi) - want, tol);
          w_d.add(inflow_at(m, d, rbar, psi) - want, tol + plain::gamma_n(4 * n + 60) * kappa *
                                                               double(plain::inflow_magnitude(set, ps.magnitude, rbar)));
        }
      std::printf("62 states, beta_w = %5.1f deg, q = %+.2f, p = %+.2f rad/s: X = %.4f, kappa_w = (%+.4f, %+.4f), "
                  "largest curvature effect on lambda %.3e\n",
                  beta_w * 180 / kPi, sign * 0.2, -sign * 0.1, double(ps.flow.x), double(ps.kappa_c_wind),
                  double(ps.kappa_s_wind), effect);
      w_s.print("solve_steady vs plain, 10 x 24 points");
      w_d.print("stepped 6 s vs plain (+ n u kappa(L + K_Re C))");
      EXPECT_LE(w_s.ratio, 1.0);
      EXPECT_LE(w_d.ratio, 1.0);
    }
  }
}

TEST(InflowCurvatureReference, SteppedLambdaMIsItsDefinitionWithLateralCurvature) {
  // Note §4.2: lambda_m = (2/sqrt3) (y)_(0,1), y = (L + K_Re C)^-1 alpha, with L at the factored skew and
  // C from the state's own curvature. After every frame of a run with pitch and roll rates, the lambda_m
  // the step reports (and feeds into the next frame's V, X and eqs 17-18) against the plain dense solve.
  const double k_re = 1.5;
  PetersHeOptions o = gauss_options(8, 10, 4, 20);
  o.distortion.enabled = true;
  o.distortion.curvature_gain_constant = k_re;
  o.distortion.tau_x_coefficient = o.distortion.tau_s_coefficient = o.distortion.tau_r_coefficient = 32.0 / (15.0 * kPi);
  const PetersHeModel m = make_peters_he_model(o);
  PetersHeWorkspace ws(m);
  const std::vector<plain::Mode> set = plain::modes(8, 10);
  const int n = static_cast<int>(set.size());
  PetersHeState s = make_state(m);
  s.lambda_m = 0.05;
  InflowInputs in = condition(0.1, 0.01);
  in.pitch_rate_bar = 0.15 / kOmega;
  in.roll_rate_bar = -0.25 / kOmega;
  Worst w;
  double largest_lateral = 0.0;
  for (int frame = 0; frame < 200; ++frame) {
    const Eigen::VectorXd az = blade_azimuths(4, kOmega * 0.002 * frame);
    const Eigen::MatrixXd lift = loads_from_pressure(m, az, rich_loading);
    step(m, in, lift, az, 0.002, s, ws);
    plain::Vector alpha(n);
    for (int i = 0; i < m.n_cos(); ++i) alpha(plain_cos(m, set, i)) = s.alpha(i);
    for (int q = 0; q < m.n_sin(); ++q) alpha(plain_sin(m, set, q)) = s.beta(q);
    const Real x = s.skew_factored;
    const plain::Matrix gain = plain::gain_matrix(set, x) +
                               plain::curvature_matrix(set, k_re, s.distortion.kappa_c, s.distortion.kappa_s, x);
    const plain::Vector y = plain::solve(gain, alpha);
    const double want = double(2 / std::sqrt(3.0L) * y(plain::find(set, 0, 1, false)));
    // The step forms y through the explicit L^-1 and the Woodbury update: forward error ~ n u kappa ||y||.
    const double kappa = double(plain::norm_inf(gain) * plain::norm_inf(plain::inverse(gain)));
    w.add(s.lambda_m - want, plain::gamma_n(4 * n + 60) * kappa * double(y.cwiseAbs().maxCoeff()));
    largest_lateral = std::fmax(largest_lateral, std::abs(s.distortion.kappa_s));
  }
  std::printf("62 states, mu = 0.1, q = 0.15, p = -0.25 rad/s, 200 frames: lambda_m = %.6f, |kappa_s| up to %.4f\n",
              s.lambda_m, largest_lateral);
  w.print("reported lambda_m vs (2/sqrt3)[(L+K C)^-1 a]_1");
  EXPECT_LE(w.ratio, 1.0);
}

}  // namespace
