// Closed-form solutions of one damped mode, q'' + 2 zeta w q' + w^2 q = f(t) (f = Q/M), written from the
// textbook cases (underdamped, critical, overdamped, undamped, w = 0) independently of the propagator's
// unified formulas in src/rotor/modal_response.cpp, a one-line comparison printer, and the Bo105-like
// blade's modes.
#pragma once

#include "rotorsim/blade/modal_analysis.hpp"
#include "rotorsim/config/blade_config.hpp"

#include <cmath>
#include <cstdio>
#include <string>

namespace rotorsim::rotor::test {

inline constexpr double kOmegaRotor = 44.4;                            // rad/s, Bo105-like
inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kStep2ms = 0.002;                              // s, the frame
inline constexpr double kStep20deg = (20.0 * kPi / 180.0) / kOmegaRotor;  // s, 20 deg of azimuth: 7.862 ms
inline constexpr double kEps = 2.220446049250313e-16;

struct QV {
  double q, v;
};

// Free response from q(0) = q0, q'(0) = v0.
inline QV free_response(double w, double zeta, double q0, double v0, double t) {
  if (w == 0.0) return {q0 + v0 * t, v0};
  const double s = zeta * w;
  if (zeta < 1.0) {
    // q = e^{-s t} (q0 cos wd t + (v0 + s q0)/wd sin wd t)
    const double wd = w * std::sqrt(1.0 - zeta * zeta);
    const double A = q0, B = (v0 + s * q0) / wd;
    const double E = std::exp(-s * t), c = std::cos(wd * t), sn = std::sin(wd * t);
    return {E * (A * c + B * sn), E * ((-s * A + wd * B) * c + (-s * B - wd * A) * sn)};
  }
  if (zeta == 1.0) {
    // q = e^{-w t} (q0 + (v0 + w q0) t)
    const double E = std::exp(-w * t), B = v0 + w * q0;
    return {E * (q0 + B * t), E * (B - w * (q0 + B * t))};
  }
  // q = c1 e^{r1 t} + c2 e^{r2 t}, r1,2 = -s +- w sqrt(zeta^2 - 1)
  const double k = w * std::sqrt(zeta * zeta - 1.0);
  const double r1 = -s + k, r2 = -s - k;
  const double c1 = (v0 - r2 * q0) / (r1 - r2), c2 = q0 - c1;
  return {c1 * std::exp(r1 * t) + c2 * std::exp(r2 * t), c1 * r1 * std::exp(r1 * t) + c2 * r2 * std::exp(r2 * t)};
}

// Acceleration of the underdamped free response, differentiated twice by hand (not from the equation of
// motion): q = E (A c + B s) with E = e^{-s t}, c = cos wd t, s = sin wd t maps to q' = E (A' c + B' s),
// A' = -s A + wd B, B' = -s B - wd A; applying the map again gives q''.
inline double free_acceleration_underdamped(double w, double zeta, double q0, double v0, double t) {
  const double s = zeta * w, wd = w * std::sqrt(1.0 - zeta * zeta);
  const double A = q0, B = (v0 + s * q0) / wd;
  const double A1 = -s * A + wd * B, B1 = -s * B - wd * A;
  const double A2 = -s * A1 + wd * B1, B2 = -s * B1 - wd * A1;
  return std::exp(-s * t) * (A2 * std::cos(wd * t) + B2 * std::sin(wd * t));
}

// Response to f(t) = f0 + k t (a step f0 and a ramp k) from q(0) = q0, q'(0) = v0.
inline QV linear_forcing_response(double w, double zeta, double f0, double k, double q0, double v0, double t) {
  if (w == 0.0) return {q0 + v0 * t + f0 * t * t / 2.0 + k * t * t * t / 6.0, v0 + f0 * t + k * t * t / 2.0};
  // Particular solution q_p = f0/w^2 + k t/w^2 - 2 zeta k/w^3 (check: 2 zeta w k/w^2 + w^2 q_p = f0 + k t).
  const double qp0 = f0 / (w * w) - 2.0 * zeta * k / (w * w * w);
  const double vp = k / (w * w);
  const QV h = free_response(w, zeta, q0 - qp0, v0 - vp, t);
  return {h.q + qp0 + vp * t, h.v + vp};
}

// Steady-state response to f = F cos(nu t + psi): X cos(nu t + psi - phi).
struct Harmonic {
  double amplitude, phase_lag_rad;
};
inline Harmonic steady_state(double w, double zeta, double F, double nu) {
  const double re = w * w - nu * nu, im = 2.0 * zeta * w * nu;
  return {F / std::hypot(re, im), std::atan2(im, re)};
}
inline QV harmonic_steady(double w, double zeta, double F, double nu, double psi, double t) {
  const Harmonic h = steady_state(w, zeta, F, nu);
  const double arg = nu * t + psi - h.phase_lag_rad;
  return {h.amplitude * std::cos(arg), -nu * h.amplitude * std::sin(arg)};
}
// Full response from rest to f = F cos(nu t + psi) switched on at t = 0.
inline QV harmonic_from_rest(double w, double zeta, double F, double nu, double psi, double t) {
  const QV s0 = harmonic_steady(w, zeta, F, nu, psi, 0.0);
  const QV ss = harmonic_steady(w, zeta, F, nu, psi, t);
  const QV tr = free_response(w, zeta, -s0.q, -s0.v, t);
  return {ss.q + tr.q, ss.v + tr.v};
}

// Acceleration of the response from rest to F cos(nu t + psi), underdamped: steady -nu^2 q_ss plus the
// transient's.
inline double harmonic_from_rest_acceleration(double w, double zeta, double F, double nu, double psi, double t) {
  const QV s0 = harmonic_steady(w, zeta, F, nu, psi, 0.0);
  return -nu * nu * harmonic_steady(w, zeta, F, nu, psi, t).q + free_acceleration_underdamped(w, zeta, -s0.q, -s0.v, t);
}

// Prints "what: got, expected, error (tolerance)" and returns whether error <= tolerance.
inline bool report(const std::string& what, double error, double tolerance) {
  std::printf("  %-64s error %.3e (tol %.3e)%s\n", what.c_str(), error, tolerance, error <= tolerance ? "" : "  FAIL");
  return error <= tolerance;
}

// The Bo105-like blade's modes (config/blades/bo105.yaml, 6 per DOF at the nominal speed), solved once.
inline const rotorsim::blade::BladeModes& bo105_modes() {
  static const rotorsim::blade::BladeModes m = [] {
    const auto desc =
        rotorsim::config::load_blade_file(std::string(ROTORSIM_SOURCE_DIR) + "/config/blades/bo105.yaml").description;
    return rotorsim::blade::ModalAnalysis(desc, 20).solve(kOmegaRotor, 6);
  }();
  return m;
}

}  // namespace rotorsim::rotor::test
