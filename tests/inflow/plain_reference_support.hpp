// Shared pieces of the plain-reference tests: error bookkeeping against a per-value tolerance, the
// library model's rotor in the plain implementation's terms, a 0P/1P/2P loading and index maps.
#pragma once

#include "inflow_test_support.hpp"
#include "plain_peters_he.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace rotorsim::inflow::test {

namespace plain = rotorsim::inflow::plain;
using plain::Real;

// Worst error of a comparison relative to its own tolerance.
struct Worst {
  double err = 0.0, tol = 0.0, ratio = 0.0;
  int count = 0;
  void add(double e, double t) {
    ++count;
    const double q = std::abs(e) / t;
    if (q >= ratio) {
      ratio = q;
      err = std::abs(e);
      tol = t;
    }
  }
  void print(const char* what) const {
    std::printf("  %-44s %4d values: worst |err| = %.2e at tol %.2e (err/tol = %.3f)\n", what, count, err, tol, ratio);
  }
};

inline plain::Rotor rotor_of(const PetersHeModel& m) {
  plain::Rotor r;
  r.blades = m.n_blades;
  r.radius_m = m.radius_m;
  r.omega_rad_s = kOmega;
  r.density_kg_m3 = kRho;
  for (int k = 0; k < m.n_elements; ++k) {
    r.rbar.push_back(m.element_rbar(k));
    r.width_rbar.push_back(m.element_width_rbar(k));
  }
  return r;
}

// Stations NOT at Gauss points: 18 equal elements over 0.1 R .. R (a blade-element layout).
inline PetersHeOptions equal_element_options(int max_harmonic, int max_power, int blades) {
  PetersHeOptions o;
  o.max_harmonic = max_harmonic;
  o.max_power = max_power;
  o.n_blades = blades;
  o.radius_m = kRadius;
  for (int k = 0; k < 18; ++k) {
    o.element_rbar.push_back(0.1 + 0.05 * (k + 0.5));
    o.element_width_rbar.push_back(0.05);
  }
  return o;
}

// Pressure-like loading with 0P, 1P and 2P content, all four first/second harmonic components.
inline double rich_loading(double r, double psi) {
  return 1100.0 * r * (0.4 + r) *
         (1.0 + 0.35 * std::sin(psi) - 0.25 * std::cos(psi) + 0.2 * std::cos(2 * psi) + 0.15 * std::sin(2 * psi));
}

// Plain index of the library's cosine state i / sine state s.
inline int plain_cos(const PetersHeModel& m, const std::vector<plain::Mode>& set, int i) {
  return plain::find(set, m.set.cosine[i].r, m.set.cosine[i].j, false);
}
inline int plain_sin(const PetersHeModel& m, const std::vector<plain::Mode>& set, int s) {
  return plain::find(set, m.set.sine[s].r, m.set.sine[s].j, true);
}

inline int max_j(const std::vector<plain::Mode>& set) {
  int j = 0;
  for (const plain::Mode& md : set) j = std::max(j, md.j);
  return j;
}

inline plain::Condition plain_condition(double mu, double lambda_f) {
  plain::Condition c;
  c.mu = mu;
  c.lambda_f = lambda_f;
  return c;
}

// Accuracy of the library's lambda_m: the Newton loop stops once its step is below 1e-15 (1 + lambda_m)
// (peters_he_steady.cpp), and C_T = (2/sqrt3) tau_1 carries the forcing round-off, which moves lambda_m by
// (V_T/V) times its relative size (d(lambda_m V_T)/d lambda_m = V).
inline double lambda_m_accuracy(const plain::Forcing& f, const plain::Steady& s) {
  const double lm = static_cast<double>(s.flow.lambda_m);
  return 1e-15 * (1.0 + lm) + plain::gamma_n(f.depth + 20) * lm * std::fmax(1.0, double(s.flow.v_t / s.flow.v));
}


// lambda(rbar, psi_w) of the plain steady solution `ps` and the tolerance of the library's value there:
// gamma_N (N = forcing depth + V, X, X powers, Gamma, L y, eq. 13 sum) times the magnitude, plus the
// sensitivity d lambda / d lambda_m (central difference of the plain chain) times the library's lambda_m accuracy.
struct PlainInflow {
  double value = 0, tol = 0;
};
inline PlainInflow plain_steady_inflow(const std::vector<plain::Mode>& set, const plain::Forcing& f,
                                       const plain::Condition& c, const plain::Steady& ps, double rbar, double psi_w) {
  int max_r = 0;
  for (const plain::Mode& md : set) max_r = std::max(max_r, md.r);
  const int n = static_cast<int>(set.size());
  const int depth = f.depth + n + 2 * max_r + 40 + n + 3 * max_j(set) + 10;
  const Real h = ps.flow.lambda_m * 1e-6L;
  const plain::Steady up = plain::steady_for_lambda_m(set, f, c, ps.flow.lambda_m + h);
  const plain::Steady dn = plain::steady_for_lambda_m(set, f, c, ps.flow.lambda_m - h);
  const Real d = (plain::inflow(set, up.alpha, rbar, psi_w) - plain::inflow(set, dn.alpha, rbar, psi_w)) / (2 * h);
  PlainInflow out;
  out.value = double(plain::inflow(set, ps.alpha, rbar, psi_w));
  out.tol = plain::gamma_n(depth) * double(plain::inflow_magnitude(set, ps.magnitude, rbar)) +
            std::abs(double(d)) * lambda_m_accuracy(f, ps);
  return out;
}

}  // namespace rotorsim::inflow::test
