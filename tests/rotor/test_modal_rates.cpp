// Elastic rates two ways (include/rotorsim/rotor/elastic_rates.hpp; issue 14): the modal rates (q_dot of the
// exact propagator, q_ddot from the modal equation) against the corrected stencils of eqs 75–76, both against
// the closed-form rates of a forced vibration, at 2 ms and at 20 deg of azimuth. The numbers printed here are
// the ones quoted in elastic_rates.hpp for the choice of the default.
#include "modal_test_support.hpp"
#include "rotorsim/rotor/elastic_rates.hpp"
#include "rotorsim/rotor/modal_response.hpp"

#include <Eigen/Core>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace rotorsim::rotor;
using namespace rotorsim::rotor::test;

namespace {

// The forced vibration: a mode at 1.12P (first flap-like), 2 % damping, M = 7.3 kg, driven from rest by
// Q = F1 cos(Omega t) + F4 cos(4 Omega t + 0.3). Exact q, q', q'' are the sums of the two responses from
// rest (test support; q'' differentiated by hand, not taken from the equation of motion).
constexpr double kW = 1.12 * kOmegaRotor, kZeta = 0.02, kMass = 7.3, kF1 = 40.0, kF4 = 25.0;
double force(double t) { return kF1 * std::cos(kOmegaRotor * t) + kF4 * std::cos(4.0 * kOmegaRotor * t + 0.3); }
struct Exact {
  double q, v, a;
};
Exact exact(double t) {
  const QV a = harmonic_from_rest(kW, kZeta, kF1 / kMass, kOmegaRotor, 0.0, t);
  const QV b = harmonic_from_rest(kW, kZeta, kF4 / kMass, 4.0 * kOmegaRotor, 0.3, t);
  const double acc = harmonic_from_rest_acceleration(kW, kZeta, kF1 / kMass, kOmegaRotor, 0.0, t) +
                     harmonic_from_rest_acceleration(kW, kZeta, kF4 / kMass, 4.0 * kOmegaRotor, 0.3, t);
  return {a.q + b.q, a.v + b.v, acc};
}

struct RateErrors {
  double modal_v = 0, modal_a = 0;      // modal rates at t_n
  double stencil_v = 0, stencil_a = 0;  // eqs 75-76 at their own instant t_n - h
  double late_v = 0, late_a = 0;        // eqs 75-76 used at t_n (one frame late)
  double bound_v = 0, bound_a = 0;      // rigorous bounds of the modal-rate errors
  // max over steps of (|dq''| - (2 sigma |dq'| + w^2 |dq|)) / max|q''|: how much of the modal acceleration
  // error the state error does not explain (round-off only, if q'' is the modal equation at t_n)
  double unexplained_a = 0;
};

// Runs 10 s at step h; errors over the last 9 s relative to max|exact| of each rate there.
RateErrors compare_rates(double h) {
  ModalParameters p;
  p.omega_rad_s = kW;
  p.damping_ratio = kZeta;
  p.generalised_mass = kMass;
  const ModalResponseModel model = make_modal_response_model({p}, 1, h);
  ModalState s = make_modal_state(model);
  StencilHistory hist = make_stencil_history(model);
  push_sample(hist, s.q);
  Eigen::MatrixXd Q0(1, 1), Q1(1, 1), qdd(1, 1), sv(1, 1), sa(1, 1);
  const int n = static_cast<int>(std::lround(10.0 / h));
  const int from = static_cast<int>(std::lround(1.0 / h));
  RateErrors e;
  double vmax = 0, amax = 0;
  for (int i = 0; i < n; ++i) {
    const double t1 = (i + 1) * h;
    Q0(0, 0) = force(i * h);
    Q1(0, 0) = force(t1);
    advance_modes(model, Q0, Q1, s);
    push_sample(hist, s.q);
    modal_acceleration(model, Q1, s, qdd);
    const bool have = stencil_rates(hist, h, sv, sa);
    if (i < from || !have) continue;
    const Exact x1 = exact(t1), x0 = exact(t1 - h);
    vmax = std::max(vmax, std::abs(x1.v));
    amax = std::max(amax, std::abs(x1.a));
    e.modal_v = std::max(e.modal_v, std::abs(s.q_dot(0, 0) - x1.v));
    e.modal_a = std::max(e.modal_a, std::abs(qdd(0, 0) - x1.a));
    const double explained = 2.0 * kZeta * kW * std::abs(s.q_dot(0, 0) - x1.v) + kW * kW * std::abs(s.q(0, 0) - x1.q);
    e.unexplained_a = std::max(e.unexplained_a, std::abs(qdd(0, 0) - x1.a) - explained);
    e.stencil_v = std::max(e.stencil_v, std::abs(sv(0, 0) - x0.v));
    e.stencil_a = std::max(e.stencil_a, std::abs(sa(0, 0) - x0.a));
    e.late_v = std::max(e.late_v, std::abs(sv(0, 0) - x1.v));
    e.late_a = std::max(e.late_a, std::abs(sa(0, 0) - x1.a));
  }
  // Modal-rate bounds: the state error is the response to the FOH interpolation error |e| <= sum F nu^2 h^2/8
  // (over M), so |dq| <= |e|/(sigma w_d) and |dq'| <= |e| int|g'| <= |e| (1 + sigma/w_d)/sigma; Q is exact at
  // t_n, so |dq''| <= 2 sigma |dq'| + w^2 |dq|.
  const double sigma = kZeta * kW, wd = kW * std::sqrt(1.0 - kZeta * kZeta);
  const double emax = (kF1 * std::pow(kOmegaRotor * h, 2) + kF4 * std::pow(4.0 * kOmegaRotor * h, 2)) / 8.0 / kMass;
  const double dq = emax / (sigma * wd), dv = emax * (1.0 + sigma / wd) / sigma;
  e.bound_v = dv / vmax;
  e.bound_a = (2.0 * sigma * dv + kW * kW * dq) / amax;
  e.modal_v /= vmax;
  e.modal_a /= amax;
  e.unexplained_a /= amax;
  e.stencil_v /= vmax;
  e.stencil_a /= amax;
  e.late_v /= vmax;
  e.late_a /= amax;
  return e;
}

}  // namespace

// The comparison the issue asks for, and the choice of the default (modal rates).
TEST(ElasticRates, ModalRatesAtTheStateInstantBeatTheEq75And76StencilsAt2msAndAt20Deg) {
  std::printf("  forced vibration w = 1.12P, zeta = 0.02, Q = 1P + 4P from rest; max error over 1..10 s / max|exact|\n");
  std::printf("  %-10s %-12s %-12s | %-12s %-12s | %-12s %-12s\n", "step", "modal q'", "modal q''", "eq75 t-h",
              "eq76 t-h", "eq75 at t", "eq76 at t");
  for (const double h : {kStep2ms, kStep20deg}) {
    const RateErrors e = compare_rates(h);
    std::printf("  %-10.3g %-12.2e %-12.2e | %-12.2e %-12.2e | %-12.2e %-12.2e\n", h * 1e3, e.modal_v, e.modal_a,
                e.stencil_v, e.stencil_a, e.late_v, e.late_a);
    char what[160];
    std::snprintf(what, sizeof what, "h = %.2f ms: modal q' error vs interpolation bound", h * 1e3);
    EXPECT_TRUE(report(what, e.modal_v, e.bound_v));
    std::snprintf(what, sizeof what, "h = %.2f ms: modal q'' error vs interpolation bound", h * 1e3);
    EXPECT_TRUE(report(what, e.modal_a, e.bound_a));
    // q'' at t_n is the modal equation there: its error is that of the state (q, q') it is evaluated on,
    // |dq''| <= 2 sigma |dq'| + w^2 |dq| (Q(t_n) exact), up to round-off of terms of size w^2 max|q| ~ max|q''|.
    std::snprintf(what, sizeof what, "h = %.2f ms: modal q'' error not explained by the state error / max|q''|", h * 1e3);
    EXPECT_TRUE(report(what, e.unexplained_a, 1e-12));
    // The default's reason. The kinematics at t_n need the rates at t_n: there the stencils are one frame
    // late, and the modal rates must beat them (tolerance: the stencil error itself, the claim is modal <
    // stencil).
    std::snprintf(what, sizeof what, "h = %.2f ms: modal q' error at t_n, below eq 75's used at t_n", h * 1e3);
    EXPECT_TRUE(report(what, e.modal_v, e.late_v));
    std::snprintf(what, sizeof what, "h = %.2f ms: modal q'' error at t_n, below eq 76's used at t_n", h * 1e3);
    EXPECT_TRUE(report(what, e.modal_a, e.late_a));
    // Even at the stencils' own instant t_n - h, eq 76 is the less accurate.
    std::snprintf(what, sizeof what, "h = %.2f ms: modal q'' error at t_n, below eq 76's at its own t_n - h", h * 1e3);
    EXPECT_TRUE(report(what, e.modal_a, e.stencil_a));
    // Eq 75 at its own instant is comparable (reported, not asserted): its truncation error, +(nu h)^2/12 of
    // the rate (coefficient moments 0, 8, 0, -4), nearly cancels the FOH's amplitude loss -(nu h)^2/12 in the
    // propagated q it differentiates.
    std::printf("  h = %.2f ms: eq 75 at its own instant t_n - h / modal q' at t_n: %.2f\n", h * 1e3,
                e.stencil_v / e.modal_v);
  }
  EXPECT_EQ(kDefaultElasticRates, ElasticRates::Modal);
}

// What time the stencil estimate refers to: fed with exact samples q(t_k) (no propagation error), eqs 75–76
// converge at second order to the rates at t_n - h (newest sample t_n), and only at first order to those at
// t_n. Observed orders from h = 1 ms and 0.5 ms (steps where the 4P forcing is resolved, nu h <= 0.18).
TEST(ElasticRates, StencilRatesReferToOneStepBeforeTheNewestSampleAndAreSecondOrderThere) {
  ModalParameters p;
  p.omega_rad_s = kW;
  p.damping_ratio = kZeta;
  p.generalised_mass = kMass;
  double err[2][4] = {};  // [step][v at t-h, a at t-h, v at t, a at t]
  const double steps[2] = {1e-3, 0.5e-3};
  for (int k = 0; k < 2; ++k) {
    const double h = steps[k];
    const ModalResponseModel model = make_modal_response_model({p}, 1, h);
    StencilHistory hist = make_stencil_history(model);
    Eigen::MatrixXd q(1, 1), sv(1, 1), sa(1, 1);
    const int n = static_cast<int>(std::lround(2.0 / h));
    for (int i = 0; i <= n; ++i) {
      const double t = i * h;
      q(0, 0) = exact(t).q;
      push_sample(hist, q);
      if (t < 1.0 || !stencil_rates(hist, h, sv, sa)) continue;
      const Exact x0 = exact(t - h), x1 = exact(t);
      err[k][0] = std::max(err[k][0], std::abs(sv(0, 0) - x0.v));
      err[k][1] = std::max(err[k][1], std::abs(sa(0, 0) - x0.a));
      err[k][2] = std::max(err[k][2], std::abs(sv(0, 0) - x1.v));
      err[k][3] = std::max(err[k][3], std::abs(sa(0, 0) - x1.a));
    }
  }
  const char* names[4] = {"eq 75 vs q'(t_n - h)", "eq 76 vs q''(t_n - h)", "eq 75 vs q'(t_n)", "eq 76 vs q''(t_n)"};
  const double expected[4] = {2.0, 2.0, 1.0, 1.0};
  for (int c = 0; c < 4; ++c) {
    const double order = std::log2(err[0][c] / err[1][c]);
    char what[160];
    std::snprintf(what, sizeof what, "%s: observed order %.3f (abs. err 1 ms %.2e, 0.5 ms %.2e), expected %.0f", names[c], order,
                  err[0][c], err[1][c], expected[c]);
    // Asymptotic orders at nu h <= 0.18: the next term changes the observed order by O((nu h)^2) ~ 0.1.
    EXPECT_TRUE(report(what, std::abs(order - expected[c]), 0.15));
  }
}
