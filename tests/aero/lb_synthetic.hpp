// A synthetic aerofoil for the Leishman-Beddoes sub-model tests, built in the test so that the
// expectations follow from the equations and not from a shipped table that may change.
//
// Its static curves are the L-B 1989 static forms in a separation point f(alpha) chosen piecewise
// linear (so that the lags of a ramp have closed forms and the table interpolation is exact):
//   f = 1 for |alpha| <= 10 deg, 1 - 0.06 (|alpha| - 10 deg)/deg down to 0.1 at 25 deg, 0.1 beyond;
//   cn = C_Na alpha ((1 + sqrt f)/2)^2     (Kirchhoff, leishman_beddoes.md section 2d)
//   cc = eta C_Na alpha^2 sqrt f           (L-B 1989 chord force, section 2d)
//   cm = (K0 + K1 (1 - f) + K2 sin(pi f^2)) cn   (section 2d, the code's moment arm with m = 2)
// for |alpha| <= 60 deg (the tests stay below 30 deg), with alpha0 = 0 and C_Na = 2 pi per rad at every
// Mach. Nodes every 0.05 deg within +-60 deg (the kinks of f at 10 and 25 deg are nodes), 1 deg outside.
// With these curves the step's "static point plus Kirchhoff change" forms reduce to the published forms:
// C_N^f = C_N^C K(f''), C_C = eta C_N^C alpha_E sqrt(f''), C_M^f = (arm(f'')) C_N^f.
#pragma once

#include "rotorsim/aero/leishman_beddoes.hpp"
#include "rotorsim/math/units.hpp"

#include <cmath>
#include <vector>

namespace rotorsim::aero::test {

constexpr double kSynCnAlpha = math::kTwoPi;  // per rad
constexpr double kSynAlphaAttachedDeg = 10.0, kSynAlphaFloorDeg = 25.0, kSynFloor = 0.1;
constexpr double kSynSlopePerDeg = 0.06;  // -df/dalpha on the linear segment

// f(alpha) of the synthetic aerofoil (symmetric).
inline double syn_f(double alpha_rad) {
  const double a = std::abs(math::rad_to_deg(alpha_rad));
  if (a <= kSynAlphaAttachedDeg) return 1.0;
  if (a >= kSynAlphaFloorDeg) return kSynFloor;
  return 1.0 - kSynSlopePerDeg * (a - kSynAlphaAttachedDeg);
}
// Kirchhoff factor K(f) = ((1 + sqrt f)/2)^2.
inline double kirchhoff_factor(double f) {
  const double r = 1.0 + std::sqrt(f);
  return 0.25 * r * r;
}

struct SynParams {
  double Tp = 1.7, Tf = 3.0, Tv = 6.0, Tvl = 7.0;  // semichords (leishman_beddoes.md section 4, M = 0.3)
  double cn1 = 10.0;                              // 10: no leading-edge separation
  double eta = 0.95;
  double K0 = 0.0, K1 = 0.0, K2 = 0.0;
};

inline LbModel synthetic_model(const SynParams& sp, LbOptions opt = {LbMode::Full, false}) {
  std::vector<double> deg;
  for (int d = -180; d < -60; ++d) deg.push_back(d);
  for (int k = -1200; k <= 1200; ++k) deg.push_back(k / 20.0);  // exact multiples of 0.05 deg
  for (int d = 61; d <= 180; ++d) deg.push_back(d);
  std::vector<double> alpha, cl, cd, cm;
  for (double d : deg) alpha.push_back(d == -180.0 ? -math::kPi : d == 180.0 ? math::kPi : math::deg_to_rad(d));
  const std::vector<double> mach = {0.0, 0.95};
  for (std::size_t j = 0; j < mach.size(); ++j) {
    for (double a : alpha) {
      double cn, cc, cmv;
      if (std::abs(a) <= math::deg_to_rad(60.0)) {
        const double f = syn_f(a);
        cn = kSynCnAlpha * a * kirchhoff_factor(f);
        cc = sp.eta * kSynCnAlpha * a * a * std::sqrt(f);
        cmv = (sp.K0 + sp.K1 * (1.0 - f) + sp.K2 * std::sin(math::kPi * f * f)) * cn;
      } else {  // not reached by the tests: a finite curve to 0 at +-180 deg
        const double cn60 = kSynCnAlpha * math::deg_to_rad(60.0) * kirchhoff_factor(kSynFloor);
        cn = cn60 * std::sin(std::abs(a)) / std::sin(math::deg_to_rad(60.0)) * (a > 0 ? 1.0 : -1.0);
        cc = 0.0;
        cmv = 0.0;
      }
      cl.push_back(cn * std::cos(a) + cc * std::sin(a));
      cd.push_back(cn * std::sin(a) - cc * std::cos(a));
      cm.push_back(cmv);
    }
  }
  AirfoilTable table("synthetic (test)", alpha, mach, cl, cd, cm);
  LbParameters p;
  p.airfoil = "synthetic (test)";
  p.table_file = "";
  p.form = IndicialForm::Compressible;
  p.A1 = 0.3, p.A2 = 0.7, p.b1 = 0.14, p.b2 = 0.53;  // section 3
  p.A5 = 1.0, p.b5 = 5.0;
  p.strouhal_shedding = 0.19;
  p.cp_travel_chord = 0.2;
  p.cutout_rad = math::deg_to_rad(45.0);
  p.min_speed_m_s = 1.0;
  p.by_mach = {{0.0, kSynCnAlpha, 0.0, sp.cn1, -sp.cn1, sp.Tp, sp.Tf, sp.Tv, sp.Tvl, sp.eta, sp.K0, sp.K1, sp.K2}};
  return LbModel(std::move(table), std::move(p), opt);
}

// A run of the synthetic aerofoil in semichords: alpha(s) piecewise linear through knots (s, alpha),
// zero pitch-rate input (alpha changes as in plunge: q = 0, so the moment has no pitch-rate terms),
// chord 1 m, speed 50 m/s, Mach given (0: incompressible, impulsive lags instantaneous).
struct SynRun {
  std::vector<double> s, alpha;
  std::vector<LbOutput> out;
  std::vector<LbState> state;
};
struct Knot {
  double s, alpha_deg;
};
inline double knot_alpha_rad(const std::vector<Knot>& k, double s) {
  if (s <= k.front().s) return math::deg_to_rad(k.front().alpha_deg);
  for (std::size_t i = 1; i < k.size(); ++i)
    if (s <= k[i].s) {
      const double t = (s - k[i - 1].s) / (k[i].s - k[i - 1].s);
      return math::deg_to_rad(k[i - 1].alpha_deg + t * (k[i].alpha_deg - k[i - 1].alpha_deg));
    }
  return math::deg_to_rad(k.back().alpha_deg);
}
inline SynRun run_synthetic(const LbModel& m, const std::vector<Knot>& knots, double ds, double mach = 0.0) {
  const double chord = 1.0, speed = 50.0, dt = ds * chord / (2.0 * speed);
  LbInput in{knot_alpha_rad(knots, 0.0), 0.0, mach, speed, chord, dt};
  LbState st = lb_steady_state(m, in);
  SynRun r;
  const long n = std::lround(knots.back().s / ds);
  for (long i = 1; i <= n; ++i) {
    const double s = static_cast<double>(i) * ds;
    in.alpha_rad = knot_alpha_rad(knots, s);
    r.out.push_back(lb_step(m, st, in));
    r.s.push_back(s);
    r.alpha.push_back(in.alpha_rad);
    r.state.push_back(st);
  }
  return r;
}

}  // namespace rotorsim::aero::test
