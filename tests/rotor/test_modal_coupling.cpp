// The propagator is exact for a prescribed Q; in the rotor Q depends on the state (aerodynamic damping), and
// the explicit frame must supply Q at the step end before that state exists (modal_response.hpp,
// "Causality"). This test measures what the two end-value choices do to a flap mode with aerodynamic
// damping, against the exact coupled mode: Q = -c q' with c/M = gamma Omega / 8 (the flap damping of
// blade-element theory, Lock number gamma = 5, of the order of the Bo105's), so the exact coupled mode has
// zeta_total = zeta_s + c/(2 M w) and frequency w.
//   ZOH end value:         Q(t_n + h) := Q(t_n) = -c q'_n
//   extrapolated end value Q(t_n + h) := 2 Q(t_n) - Q(t_n - h)
// The discrete loop is linear: state (q_n, q'_n, Q_{n-1}); its eigenvalues give the effective damping and
// frequency (s = ln(lambda)/h) and, for the extrapolation, a parasitic root that must stay inside |lambda| < 1.
#include "modal_test_support.hpp"
#include "rotorsim/rotor/modal_response.hpp"

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>

using namespace rotorsim::rotor;
using namespace rotorsim::rotor::test;

namespace {

struct LoopRoots {
  std::complex<double> s;  // ln(lambda)/h of the oscillatory pair (upper half plane)
  double zeta, omega;      // -Re s/|s|, |s|
  double parasitic;    // |lambda| of the extra root (0 for ZOH)
  double spectral_radius;
};

// One step of the loop as a 3x3 map of (q_n, q'_n, Q_{n-1}) built from the model's transition.
LoopRoots loop_roots(double w, double zeta_s, double mass, double c, double h, bool extrapolate) {
  ModalParameters p;
  p.omega_rad_s = w;
  p.damping_ratio = zeta_s;
  p.generalised_mass = mass;
  const ModeTransition t = exact_transition(p, h);
  // Q_n = -c v_n; end value e = Q_n (ZOH) or 2 Q_n - Q_{n-1}.
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  const double e_v = extrapolate ? -2.0 * c : -c, e_Qm1 = extrapolate ? -1.0 : 0.0;
  A(0, 0) = t.q_from_q;
  A(0, 1) = t.q_from_qdot + t.q_from_Q0 * (-c) + t.q_from_Q1 * e_v;
  A(0, 2) = t.q_from_Q1 * e_Qm1;
  A(1, 0) = t.qdot_from_q;
  A(1, 1) = t.qdot_from_qdot + t.qdot_from_Q0 * (-c) + t.qdot_from_Q1 * e_v;
  A(1, 2) = t.qdot_from_Q1 * e_Qm1;
  A(2, 1) = -c;  // Q_n becomes the next step's Q_{n-1}
  const Eigen::EigenSolver<Eigen::Matrix3d> es(A);
  LoopRoots r{{0.0, 0.0}, 0, 0, 0, 0};
  int real_index = -1;
  for (int i = 0; i < 3; ++i) {
    const std::complex<double> l = es.eigenvalues()(i);
    r.spectral_radius = std::max(r.spectral_radius, std::abs(l));
    if (l.imag() > 0.0) {
      r.s = std::log(l) / h;
      r.omega = std::abs(r.s);
      r.zeta = -r.s.real() / std::abs(r.s);
    } else if (l.imag() == 0.0) {
      real_index = i;
    }
  }
  if (real_index >= 0) r.parasitic = std::abs(es.eigenvalues()(real_index));
  return r;
}

}  // namespace

TEST(ModalCoupling, AeroDampingFedBackExplicitlyStaysStableAt20DegAndTheExtrapolatedEndValueIsSecondOrder) {
  const double mass = 7.3, zeta_s = 0.01, gamma = 5.0;
  const double c = gamma * kOmegaRotor / 8.0 * mass;  // N s/m: c/M = gamma Omega/8
  for (const double w_per_rev : {1.12, 2.8}) {
    const double w = w_per_rev * kOmegaRotor;
    const double zeta_total = zeta_s + c / (2.0 * mass * w);
    const std::complex<double> s_exact(-zeta_total * w, w * std::sqrt(1.0 - zeta_total * zeta_total));
    std::printf("  mode %.2fP: exact coupled zeta = %.4f, omega = %.3f rad/s\n", w_per_rev, zeta_total, w);
    for (const bool extrapolate : {false, true}) {
      double err_s[3] = {};
      const double steps[3] = {1e-3, kStep2ms, kStep20deg};
      for (int k = 0; k < 3; ++k) {
        const LoopRoots r = loop_roots(w, zeta_s, mass, c, steps[k], extrapolate);
        err_s[k] = std::abs(r.s - s_exact) / w;
        std::printf("    %-12s h = %.2f ms: zeta %.4f (error %+.2e), |s|/w - 1 = %+.2e, |s - s_exact|/w = %.2e, "
                    "parasitic |lambda| %.3f, spectral radius %.4f\n",
                    extrapolate ? "extrapolated" : "ZOH", steps[k] * 1e3, r.zeta, r.zeta - zeta_total, r.omega / w - 1.0,
                    err_s[k], r.parasitic, r.spectral_radius);
        char what[160];
        std::snprintf(what, sizeof what, "%.2fP %s h = %.2f ms: spectral radius of the loop - 1 (must be <= -1e-6)", w_per_rev,
                      extrapolate ? "extrapolated" : "ZOH", steps[k] * 1e3);
        EXPECT_TRUE(report(what, r.spectral_radius - 1.0, -1e-6));
      }
      // Order of the root error |s - s_exact| between 2 ms and 1 ms: ZOH lags the damping force by h/2 (first
      // order), the extrapolated end value is second order. Tolerance 0.3 on the order: at w h <= 0.25 the next
      // term of the error expansion shifts the observed order by O(w h).
      const double order = std::log2(err_s[1] / err_s[0]);
      char what[160];
      std::snprintf(what, sizeof what, "%.2fP %s: observed order of the root error (2 ms vs 1 ms) %.2f, expected %d",
                    w_per_rev, extrapolate ? "extrapolated" : "ZOH", order, extrapolate ? 2 : 1);
      EXPECT_TRUE(report(what, std::abs(order - (extrapolate ? 2.0 : 1.0)), 0.3));
    }
  }
}
