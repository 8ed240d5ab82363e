// Validation of the exact FOH modal propagator (include/rotorsim/rotor/modal_response.hpp) against closed
// forms (free decay in every damping regime, step and ramp forcing, harmonic forcing near resonance, the
// w = 0 mode), against a second implementation of the same map (the matrix exponential of the augmented
// system, Eigen's Pade-based MatrixFunctions), against RK4 at a fine step, and at a 20 deg azimuth step
// over 10 s with the Bo105 modes.
#include "modal_test_support.hpp"
#include "rotorsim/blade/modal_analysis.hpp"
#include "rotorsim/config/blade_config.hpp"
#include "rotorsim/math/rk4.hpp"
#include "rotorsim/rotor/modal_response.hpp"

#include <Eigen/Core>
#include <unsupported/Eigen/MatrixFunctions>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace rotorsim::rotor;
using namespace rotorsim::rotor::test;

namespace {

ModalParameters mode(double w, double zeta, double mass, rotorsim::blade::Dof dof = rotorsim::blade::Dof::Flap) {
  ModalParameters m;
  m.dof = dof;
  m.omega_rad_s = w;
  m.damping_ratio = zeta;
  m.generalised_mass = mass;
  return m;
}

// Runs one mode (one blade) for n steps of h with the generalised force Q(t) sampled at the step ends,
// and calls check(t, q, q_dot) after every step.
template <class Force, class Check>
void run_mode(const ModalParameters& p, double h, int n, double q0, double v0, Force&& Q, Check&& check) {
  const ModalResponseModel model = make_modal_response_model({p}, 1, h);
  ModalState s = make_modal_state(model);
  s.q(0, 0) = q0;
  s.q_dot(0, 0) = v0;
  Eigen::MatrixXd Q0(1, 1), Q1(1, 1);
  for (int i = 0; i < n; ++i) {
    Q0(0, 0) = Q(i * h);
    Q1(0, 0) = Q((i + 1) * h);
    advance_modes(model, Q0, Q1, s);
    check((i + 1) * h, s.q(0, 0), s.q_dot(0, 0));
  }
}

struct Regime {
  const char* name;
  double w, zeta;
};
// Every regime at both steps; w = 400 rad/s puts w h above 1 (the closed-form branch) at 20 deg.
const Regime kRegimes[] = {
    {"underdamped w=50 zeta=0.05", 50.0, 0.05}, {"underdamped w=400 zeta=0.02", 400.0, 0.02},
    {"undamped w=50", 50.0, 0.0},              {"critical w=50", 50.0, 1.0},
    {"critical w=400", 400.0, 1.0},            {"overdamped w=50 zeta=2", 50.0, 2.0},
    {"overdamped w=400 zeta=2", 400.0, 2.0},   {"w=0", 0.0, 0.05},
};

}  // namespace

// The eight coefficients against exp(B) of the augmented system in time unit h: z = (q, q' h, f h^2, f' h^3)
// with f = Q/M linear in t, dz/dtau = B z, B = [0 1 0 0; -(w h)^2 -2 zeta w h 1 0; 0 0 0 1; 0 0 0 0]. With
// f' h^3 = (f1 - f0) h^2 the rows of E = exp(B) give the dimensionless coefficients: q from q = E00, from q' h
// = E01, from f0 h^2 = E02 - E03, from f1 h^2 = E03; q' h likewise from row 1. exp(B) by Eigen's
// MatrixFunctions (Pade with scaling and squaring) in long double, a method unrelated to the code's series and
// closed forms. Grid: w h from 0 to 20, zeta from 0 to 10 (both code branches, both sides of critical).
TEST(ModalPropagator, CoefficientsEqualTheMatrixExponentialOfTheAugmentedSystem) {
  using Matrix4ld = Eigen::Matrix<long double, 4, 4>;
  const double mass = 7.3;
  const double wh_grid[] = {0.0, 1e-4, 1e-2, 0.1, 0.5, 0.999, 1.001, 2.0, 5.0, 20.0};
  const double zeta_grid[] = {0.0, 0.02, 0.5, 0.999999, 1.0, 1.000001, 2.0, 10.0};
  double worst = 0.0;
  int cases = 0;
  for (const double h : {kStep2ms, kStep20deg})
    for (const double wh : wh_grid)
      for (const double zeta : zeta_grid) {
        const double w = wh / h;
        const ModeTransition t = exact_transition(mode(w, zeta, mass), h);
        const long double a = static_cast<long double>(w) * h;  // the w h the code sees
        Matrix4ld B = Matrix4ld::Zero();
        B(0, 1) = 1.0L;
        B(1, 0) = -a * a;
        B(1, 1) = -2.0L * zeta * a;
        B(1, 2) = 1.0L;
        B(2, 3) = 1.0L;
        const Matrix4ld E = B.exp();
        const double got[8] = {t.q_from_q,          t.q_from_qdot / h,         t.qdot_from_q * h,
                               t.qdot_from_qdot,    t.q_from_Q0 * mass / (h * h), t.q_from_Q1 * mass / (h * h),
                               t.qdot_from_Q0 * mass / h, t.qdot_from_Q1 * mass / h};
        const long double ref[8] = {E(0, 0), E(0, 1), E(1, 0), E(1, 1), E(0, 2) - E(0, 3), E(0, 3),
                                    E(1, 2) - E(1, 3), E(1, 3)};
        ++cases;
        for (int k = 0; k < 8; ++k) {
          const double r = static_cast<double>(ref[k]);
          const double err = std::abs(got[k] - r) / std::max(1.0, std::abs(r));
          worst = std::max(worst, err);
          if (err > 1e-13)
            std::printf("  w h = %g, zeta = %g, h = %g: coefficient %d got %.17g, expm %.17g\n", wh, zeta, h, k, got[k], r);
        }
      }
  // Round-off on both sides: the code's closed form cancels by at most 1 + 2 zeta w h/(w h)^2 (a few ulps on
  // this grid) and evaluates sin/cos of arguments up to 20 (an ulp of 20 is 3.6e-15); the long-double Pade
  // is ~1e-18 relative to its norm. 1e-13 leaves a factor ~20 above the worst of those.
  char what[128];
  std::snprintf(what, sizeof what, "max over %d (w h, zeta, h) cases x 8 coefficients vs expm, dimensionless", cases);
  EXPECT_TRUE(report(what, worst, 1e-13));
}

// Free decay from q0 = 0.1, v0 = -2 over 1 s against the closed form of each regime.
TEST(ModalPropagator, FreeDecayMatchesTheClosedFormInEveryDampingRegimeAtBothSteps) {
  const double q0 = 0.1, v0 = -2.0;
  for (const double h : {kStep2ms, kStep20deg}) {
    const int n = static_cast<int>(std::lround(1.0 / h));
    for (const Regime& r : kRegimes) {
      double eq = 0.0, ev = 0.0, qmax = 0.0, vmax = 0.0;
      run_mode(mode(r.w, r.zeta, 3.0), h, n, q0, v0, [](double) { return 0.0; }, [&](double t, double q, double v) {
        const QV x = free_response(r.w, r.zeta, q0, v0, t);
        eq = std::max(eq, std::abs(q - x.q));
        ev = std::max(ev, std::abs(v - x.v));
        qmax = std::max(qmax, std::abs(x.q));
        vmax = std::max(vmax, std::abs(x.v));
      });
      // Exact map: only round-off, which grows at most linearly, a few ulps per step.
      const double tol = 10.0 * n * kEps;
      char what[160];
      std::snprintf(what, sizeof what, "free decay %s, h = %.2f ms: max|dq|/max|q|", r.name, h * 1e3);
      EXPECT_TRUE(report(what, eq / qmax, tol));
      std::snprintf(what, sizeof what, "free decay %s, h = %.2f ms: max|dv|/max|v|", r.name, h * 1e3);
      EXPECT_TRUE(report(what, ev / vmax, tol));
    }
  }
}

// A step and a ramp of generalised force (Q = 120 N + 300 N/s t on M = 7.3 kg) from q0, v0: the FOH is
// exact for a piecewise-linear Q, so the propagated state equals the closed form to round-off.
TEST(ModalPropagator, StepAndRampForcingAreReproducedExactly) {
  const double mass = 7.3, Q0 = 120.0, Qdot = 300.0, q0 = 0.02, v0 = 0.5;
  for (const double h : {kStep2ms, kStep20deg}) {
    const int n = static_cast<int>(std::lround(2.0 / h));
    for (const Regime& r : kRegimes) {
      for (const bool ramp : {false, true}) {
        const double k = ramp ? Qdot : 0.0;
        double eq = 0.0, ev = 0.0, qmax = 0.0, vmax = 0.0;
        run_mode(mode(r.w, r.zeta, mass), h, n, q0, v0, [&](double t) { return Q0 + k * t; },
                 [&](double t, double q, double v) {
                   const QV x = linear_forcing_response(r.w, r.zeta, Q0 / mass, k / mass, q0, v0, t);
                   eq = std::max(eq, std::abs(q - x.q));
                   ev = std::max(ev, std::abs(v - x.v));
                   qmax = std::max(qmax, std::abs(x.q));
                   vmax = std::max(vmax, std::abs(x.v));
                 });
        const double tol = 10.0 * n * kEps;  // round-off only (exact map, exact forcing representation)
        char what[160];
        std::snprintf(what, sizeof what, "%s %s, h = %.2f ms: max|dq|/max|q|", ramp ? "step+ramp" : "step", r.name,
                      h * 1e3);
        EXPECT_TRUE(report(what, eq / qmax, tol));
        std::snprintf(what, sizeof what, "%s %s, h = %.2f ms: max|dv|/max|v|", ramp ? "step+ramp" : "step", r.name,
                      h * 1e3);
        EXPECT_TRUE(report(what, ev / vmax, tol));
      }
    }
  }
}

// A free (w = 0) mode, e.g. a rigid-body-like torsion mode: q'' = Q/I. With the damping ratio set it must
// still be undamped (2 zeta w = 0), a constant moment gives q0 + v0 t + Q t^2/(2I), a ramp adds k t^3/(6I).
TEST(ModalPropagator, ZeroFrequencyModeIsAFreeInertia) {
  const double inertia = 0.35, Qc = 4.0, k = -3.0, q0 = 0.01, v0 = 0.2;
  for (const double h : {kStep2ms, kStep20deg}) {
    const int n = static_cast<int>(std::lround(3.0 / h));
    double eq = 0.0, ev = 0.0, qmax = 0.0, vmax = 0.0;
    run_mode(mode(0.0, 0.3, inertia, rotorsim::blade::Dof::Torsion), h, n, q0, v0, [&](double t) { return Qc + k * t; },
             [&](double t, double q, double v) {
               const double xq = q0 + v0 * t + Qc * t * t / (2 * inertia) + k * t * t * t / (6 * inertia);
               const double xv = v0 + Qc * t / inertia + k * t * t / (2 * inertia);
               eq = std::max(eq, std::abs(q - xq));
               ev = std::max(ev, std::abs(v - xv));
               qmax = std::max(qmax, std::abs(xq));
               vmax = std::max(vmax, std::abs(xv));
             });
    const double tol = 10.0 * n * kEps;
    char what[160];
    std::snprintf(what, sizeof what, "w = 0, zeta = 0.3, h = %.2f ms: q vs q0 + v0 t + Q t^2/2I + k t^3/6I", h * 1e3);
    EXPECT_TRUE(report(what, eq / qmax, tol));
    std::snprintf(what, sizeof what, "w = 0, zeta = 0.3, h = %.2f ms: q' vs v0 + Q t/I + k t^2/2I", h * 1e3);
    EXPECT_TRUE(report(what, ev / vmax, tol));
  }
}

// Harmonic Q = F cos(nu t) at nu = w and 0.97 w (w = 1.12P = 49.7 rad/s, zeta = 0.02), started on the exact
// steady state and run 30 s (the transient of the discretisation error decays as e^{-zeta w t} < 1e-12):
// least-squares amplitude and phase over the last 5 s against F / |w^2 - nu^2 + 2i zeta w nu|.
// The only step-size error is the linear interpolation of Q. Bound (rigorous): the error e = f - f_lin
// satisfies |e| <= F nu^2 h^2/8, and drives the mode from zero, so |dq| <= |e|max int_0^inf |g| <= |e|max /
// (zeta w w_d); relative to the resonant amplitude F/(2 zeta w^2) this is (nu h)^2/4 w/w_d, which bounds
// the amplitude error and (in radians) the phase error. Estimate: the interpolant's fundamental is
// F sinc^2(nu h/2) with no phase shift (symmetric hat kernel), so amplitude error ~ 1 - sinc^2 and phase ~ 0.
TEST(ModalPropagator, HarmonicForcingNearResonanceHasTheSteadyAmplitudeAndPhase) {
  const double w = 1.12 * kOmegaRotor, zeta = 0.02, mass = 7.3, F = 50.0;
  const double wd = w * std::sqrt(1.0 - zeta * zeta);
  for (const double h : {kStep2ms, kStep20deg})
    for (const double ratio : {1.0, 0.97}) {
      const double nu = ratio * w;
      const Harmonic x = steady_state(w, zeta, F / mass, nu);
      const QV start = harmonic_steady(w, zeta, F / mass, nu, 0.0, 0.0);
      const int n = static_cast<int>(std::lround(30.0 / h));
      const int fit_from = static_cast<int>(std::lround(25.0 / h));
      Eigen::Matrix2d normal = Eigen::Matrix2d::Zero();
      Eigen::Vector2d rhs = Eigen::Vector2d::Zero();
      int i = 0;
      run_mode(mode(w, zeta, mass), h, n, start.q, start.v, [&](double t) { return F * std::cos(nu * t); },
               [&](double t, double q, double) {
                 if (++i < fit_from) return;
                 const Eigen::Vector2d basis(std::cos(nu * t), std::sin(nu * t));
                 normal += basis * basis.transpose();
                 rhs += basis * q;
               });
      const Eigen::Vector2d ab = normal.ldlt().solve(rhs);  // q ~ a cos + b sin = X cos(nu t - phi)
      const double amplitude = std::hypot(ab(0), ab(1));
      const double lag = std::atan2(ab(1), ab(0));
      const double bound = (nu * h) * (nu * h) / 4.0 * w / wd;
      const double s = std::sin(nu * h / 2) / (nu * h / 2);
      const double estimate = 1.0 - s * s;
      const double amp_err = std::abs(amplitude / x.amplitude - 1.0);
      const double phase_err = std::abs(lag - x.phase_lag_rad);
      std::printf("  nu = %.2f w, h = %.2f ms: amplitude %.6g m (exact %.6g), lag %.4f rad (exact %.4f); "
                  "1 - sinc^2(nu h/2) = %.3e\n",
                  ratio, h * 1e3, amplitude, x.amplitude, lag, x.phase_lag_rad, estimate);
      char what[160];
      std::snprintf(what, sizeof what, "nu = %.2f w, h = %.2f ms: |amplitude ratio - 1| vs rigorous bound", ratio, h * 1e3);
      EXPECT_TRUE(report(what, amp_err, bound));
      std::snprintf(what, sizeof what, "nu = %.2f w, h = %.2f ms: |phase error| (rad) vs rigorous bound", ratio, h * 1e3);
      EXPECT_TRUE(report(what, phase_err, bound));
      // The sinc^2 estimate leaves out the aliases at 2 pi k/h +- nu, whose resonant gain is smaller by
      // about 2 zeta (w h)^2/(2 pi k)^2 < 1e-3: the amplitude error is the estimate within 5 % of itself.
      std::snprintf(what, sizeof what, "nu = %.2f w, h = %.2f ms: |amplitude error - (1 - sinc^2)| / (1 - sinc^2)", ratio,
                    h * 1e3);
      EXPECT_TRUE(report(what, std::abs(amp_err - estimate) / estimate, 0.05));
    }
}

// Second method: RK4 (math/rk4.hpp) at h/50 and h/100 integrating the same modal equation with the same
// piecewise-linear forcing (the FOH interpolant of a 1P + 3P + ramp load), several modes at once. The two
// RK4 runs give an estimate of RK4's own error (fourth order: e(h/100) ~ |r50 - r100|/15); the propagator
// must agree with RK4 at h/100 within twice that, or within RK4's round-off floor (steps x a few ulps).
TEST(ModalPropagator, AgreesWithRk4AtAFineStepUnderTheSamePiecewiseLinearForcing) {
  const std::vector<ModalParameters> modes = {mode(1.12 * kOmegaRotor, 0.02, 7.3), mode(400.0, 0.02, 0.4),
                                              mode(30.0, 2.0, 2.0), mode(0.0, 0.0, 1.5), mode(50.0, 1.0, 5.0)};
  auto force = [](double t) {
    return 40.0 * std::cos(kOmegaRotor * t) + 15.0 * std::sin(3.0 * kOmegaRotor * t + 0.4) + 20.0 * t;
  };
  const double duration = 1.0;
  for (const double h : {kStep2ms, kStep20deg}) {
    const int n = static_cast<int>(std::lround(duration / h));
    for (const ModalParameters& p : modes) {
      double qp = 0.0, vp = 0.0;
      run_mode(p, h, n, 0.01, 0.0, force, [&](double, double q, double v) {
        qp = q;
        vp = v;
      });
      auto rk4_run = [&](int sub) {
        rotorsim::math::Rk4<Eigen::Vector2d> rk(2);
        Eigen::Vector2d x(0.01, 0.0);
        const double w = p.omega_rad_s, c = 2.0 * p.damping_ratio * p.omega_rad_s, hs = h / sub;
        for (int i = 0; i < n; ++i) {
          const double t0 = i * h, f0 = force(t0) / p.generalised_mass, f1 = force(t0 + h) / p.generalised_mass;
          auto rhs = [&](double t, const Eigen::Vector2d& y, Eigen::Vector2d& yd) {
            const double f = f0 + (f1 - f0) * (t - t0) / h;  // the FOH interpolant on this step
            yd(0) = y(1);
            yd(1) = f - c * y(1) - w * w * y(0);
          };
          for (int k = 0; k < sub; ++k) rk.step(rhs, t0 + k * hs, hs, x);
        }
        return x;
      };
      const Eigen::Vector2d r50 = rk4_run(50), r100 = rk4_run(100);
      const double qscale = std::max(std::abs(r100(0)), 1e-6), vscale = std::max(std::abs(r100(1)), 1e-6);
      const double floor = 10.0 * n * 100 * kEps;
      const double tol_q = std::max(2.0 * std::abs(r50(0) - r100(0)) / 15.0 / qscale, floor);
      const double tol_v = std::max(2.0 * std::abs(r50(1) - r100(1)) / 15.0 / vscale, floor);
      char what[160];
      std::snprintf(what, sizeof what, "w=%g zeta=%g h=%.2f ms: q(1 s) propagator vs RK4 h/100 (rel.)", p.omega_rad_s,
                    p.damping_ratio, h * 1e3);
      EXPECT_TRUE(report(what, std::abs(qp - r100(0)) / qscale, tol_q));
      std::snprintf(what, sizeof what, "w=%g zeta=%g h=%.2f ms: q'(1 s) propagator vs RK4 h/100 (rel.)", p.omega_rad_s,
                    p.damping_ratio, h * 1e3);
      EXPECT_TRUE(report(what, std::abs(vp - r100(1)) / vscale, tol_v));
    }
  }
}


// The paper's claim: stable at 20 deg of azimuth. The Bo105 blade, 6 modes per DOF (up to w h ~ 8 for the
// highest torsion mode), 4 blades, default 1 % damping, dt = 7.86 ms for 10 s (1272 steps).
// Free: every mode's energy (q'^2 + w^2 q^2)/2 never rises (its exact rate is -2 zeta w q'^2 <= 0) and q
// equals the closed form at every step (round-off). Forced: Q = 1P..4P harmonics switched on from the exact
// steady state; the deviation from the exact continuous response is driven by the interpolation error
// |e| <= sum_k F_k (nu_k h)^2/8 only, so |dq| <= |e|max/(zeta w w_d) at every step (rigorous, for 10 s and beyond).
TEST(ModalPropagator, TwentyDegreeAzimuthStepStaysBoundedFor10sWithTheBo105Modes) {
  ModalResponseOptions opt;
  opt.dt_s = kStep20deg;
  const ModalResponseModel model = make_modal_response_model(bo105_modes(), opt);
  ASSERT_EQ(model.n_modes(), 18);
  const double h = model.dt_s;
  const int n = static_cast<int>(std::lround(10.0 / h));
  double max_wh = 0.0;
  for (const ModalParameters& p : model.modes) max_wh = std::max(max_wh, p.omega_rad_s * h);
  std::printf("  18 modes, w h from %.3f to %.3f at h = %.3f ms\n", model.modes[0].omega_rad_s * h, max_wh, h * 1e3);

  // Free response from a different initial deflection on each blade.
  ModalState s = make_modal_state(model);
  for (int b = 0; b < model.n_blades; ++b)
    for (int j = 0; j < model.n_modes(); ++j) {
      s.q(j, b) = 0.01 * (1 + b) / (1 + j);
      s.q_dot(j, b) = -0.3 * (b - 1.5) / (1 + j);
    }
  const ModalState s0 = s;
  const Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(model.n_modes(), model.n_blades);
  auto energy = [&](int j, double q, double v) { return 0.5 * (v * v + std::pow(model.modes[j].omega_rad_s * q, 2)); };
  double worst_rise = 0.0, worst_dev = 0.0;
  Eigen::MatrixXd e_prev(model.n_modes(), model.n_blades);
  for (int b = 0; b < model.n_blades; ++b)
    for (int j = 0; j < model.n_modes(); ++j) e_prev(j, b) = energy(j, s.q(j, b), s.q_dot(j, b));
  for (int i = 1; i <= n; ++i) {
    advance_modes(model, zero, zero, s);
    for (int b = 0; b < model.n_blades; ++b)
      for (int j = 0; j < model.n_modes(); ++j) {
        const double e = energy(j, s.q(j, b), s.q_dot(j, b));
        worst_rise = std::max(worst_rise, (e - e_prev(j, b)) / energy(j, s0.q(j, b), s0.q_dot(j, b)));
        e_prev(j, b) = e;
        const ModalParameters& p = model.modes[j];
        const QV x = free_response(p.omega_rad_s, p.damping_ratio, s0.q(j, b), s0.q_dot(j, b), i * h);
        const double scale = std::hypot(s0.q(j, b), s0.q_dot(j, b) / p.omega_rad_s);  // free amplitude
        worst_dev = std::max(worst_dev, std::abs(s.q(j, b) - x.q) / scale);
      }
  }
  EXPECT_TRUE(report("20 deg, 10 s free: max per-step energy rise / initial energy", worst_rise, 1e-13));
  EXPECT_TRUE(report("20 deg, 10 s free: max|q - closed form| / amplitude over 72 modes", worst_dev, 10.0 * n * kEps));

  // Forced: four harmonics of the rotor speed, the same on every blade, phase-shifted by the blade azimuth.
  const double F[4] = {30.0, 12.0, 6.0, 3.0};  // N (flap, lag), N m (torsion): sizes of rotor loads, roughly
  auto Q_at = [&](int j, int b, double t) {
    double f = 0.0;
    for (int k = 1; k <= 4; ++k)
      f += F[k - 1] * std::cos(k * (kOmegaRotor * t + b * kPi / 2) + 0.1 * j);
    return f;
  };
  auto exact_qv = [&](int j, int b, double t) {
    const ModalParameters& p = model.modes[j];
    QV sum{0.0, 0.0};
    for (int k = 1; k <= 4; ++k) {
      const QV term = harmonic_steady(p.omega_rad_s, p.damping_ratio, F[k - 1] / p.generalised_mass,
                                      k * kOmegaRotor, k * b * kPi / 2 + 0.1 * j, t);
      sum.q += term.q;
      sum.v += term.v;
    }
    return sum;
  };
  auto exact = [&](int j, int b, double t) { return exact_qv(j, b, t).q; };
  auto exact_v = [&](int j, int b, double t) { return exact_qv(j, b, t).v; };
  for (int b = 0; b < model.n_blades; ++b)
    for (int j = 0; j < model.n_modes(); ++j) {
      s.q(j, b) = exact(j, b, 0.0);
      s.q_dot(j, b) = exact_v(j, b, 0.0);
    }
  Eigen::MatrixXd Q0(model.n_modes(), model.n_blades), Q1(model.n_modes(), model.n_blades);
  double worst_ratio = 0.0;  // max over steps and modes of |dq| / bound
  double worst_q = 0.0;
  for (int i = 0; i < n; ++i) {
    for (int b = 0; b < model.n_blades; ++b)
      for (int j = 0; j < model.n_modes(); ++j) {
        Q0(j, b) = Q_at(j, b, i * h);
        Q1(j, b) = Q_at(j, b, (i + 1) * h);
      }
    advance_modes(model, Q0, Q1, s);
    for (int b = 0; b < model.n_blades; ++b)
      for (int j = 0; j < model.n_modes(); ++j) {
        const ModalParameters& p = model.modes[j];
        double e_max = 0.0;
        for (int k = 1; k <= 4; ++k) e_max += F[k - 1] * std::pow(k * kOmegaRotor * h, 2) / 8.0;
        const double wd = p.omega_rad_s * std::sqrt(1.0 - p.damping_ratio * p.damping_ratio);
        const double bound = e_max / p.generalised_mass / (p.damping_ratio * p.omega_rad_s * wd);
        worst_ratio = std::max(worst_ratio, std::abs(s.q(j, b) - exact(j, b, (i + 1) * h)) / bound);
        worst_q = std::max(worst_q, std::abs(s.q(j, b)));
      }
  }
  std::printf("  forced: max |q| over 10 s = %.4g (m or rad)\n", worst_q);
  EXPECT_TRUE(report("20 deg, 10 s forced 1P-4P: max over steps and modes of |q - exact| / interpolation bound",
                     worst_ratio, 1.0));
}
