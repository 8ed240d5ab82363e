// Steady Peters–He solution for given generalised forces (peters_he_inflow.md §5; eqs 14–16 with the
// time derivatives zero and the wake-distortion states of eq. 19 at their quasi-steady targets).
#include "rotorsim/inflow/peters_he.hpp"

#include "rotorsim/math/units.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rotorsim::inflow {

int solve_steady(const PetersHeModel& model, const InflowInputs& in, PetersHeState& state, PetersHeWorkspace& ws) {
  // Steady (0,1) row: V_T y_1 = tau_1/2 and lambda_m = (2/sqrt3) y_1, i.e. 2 lambda_m V_T(lambda_m) = C_T
  // with C_T = (2/sqrt3) tau_1 (the momentum identity). d/dlambda_m (lambda_m V_T) = V, so Newton is
  // lambda_m -= (2 lambda_m V_T - C_T) / (2 V).
  const double ct = (2.0 / std::sqrt(3.0)) * ws.tau_c(0);
  double lm = (ct >= 0.0 ? 1.0 : -1.0) * std::sqrt(0.5 * std::abs(ct));  // hover value as the first guess
  int it = 0;
  for (; it < 100; ++it) {
    const double lambda = in.lambda_f + lm;
    const double vt = std::sqrt(in.mu * in.mu + lambda * lambda);
    const double v = std::max((in.mu * in.mu + lambda * (lambda + lm)) / std::max(vt, model.min_mass_flow),
                              model.min_mass_flow);
    const double step = (2.0 * lm * vt - ct) / (2.0 * v);
    // Damped so the iterate never crosses into lambda_f + lambda_m < 0 from above in one jump.
    lm -= std::abs(step) > 0.5 * (std::abs(lm) + 1e-3) ? std::copysign(0.5 * (std::abs(lm) + 1e-3), step) : step;
    if (std::abs(step) <= 1e-15 * (1.0 + std::abs(lm))) break;
  }
  if (it == 100)
    throw std::runtime_error("inflow steady solve: momentum iteration did not converge (C_T = " + std::to_string(ct) +
                             ", mu = " + std::to_string(in.mu) + ", lambda_f = " + std::to_string(in.lambda_f) + ")");

  const MassFlow mf = mass_flow(model, in.mu, in.lambda_f, lm);
  state.mass_flow_floor_count += mf.floored ? 1 : 0;
  state.skew_clamp_count += mf.clamped ? 1 : 0;
  WakeDistortionState& wd = state.distortion;
  wd.skew_x = mf.skew_x;
  wd.spacing_s = math::kTwoPi * mf.v_t;
  wd.kappa_c = wd.kappa_s = 0.0;
  const WakeDistortionParams& dp = model.distortion;
  Eigen::Matrix3d curvature = Eigen::Matrix3d::Zero();
  double c1 = 1.0, s1 = 0.0;
  if (model.set.max_harmonic >= 1) {
    c1 = std::cos(in.wind_azimuth_rad);
    s1 = std::sin(in.wind_azimuth_rad);
  }
  if (dp.enabled) {
    double denom = in.lambda_f + lm;
    if (denom < dp.curvature_denominator_min) {
      denom = dp.curvature_denominator_min;
      ++state.curvature_floor_count;
    }
    wd.kappa_c = (in.pitch_rate_bar - in.beta1c_rate_bar) / denom;  // eq. 17
    wd.kappa_s = (in.roll_rate_bar - in.beta1s_rate_bar) / denom;   // eq. 18
    if (model.set.max_harmonic >= 1) {
      const double k_re = dp.curvature_gain(in.omega_rad_s * model.radius_m * std::hypot(in.mu, in.lambda_f));
      curvature = curvature_increment(k_re, wd.kappa_c * c1 + wd.kappa_s * s1, -wd.kappa_c * s1 + wd.kappa_s * c1,
                                      wd.skew_x);
    }
  }
  refresh_gain(model, wd.skew_x, ws);
  state.skew_factored = wd.skew_x;
  state.factored = true;

  // Wind-axis forces, y = V^-1 tau/2, a = (L + K_Re C) y (no inverse needed).
  const int n0 = model.set.n_mean;
  ws.ta.head(n0) = ws.tau_c.head(n0);
  for (int s = 0; s < model.n_sin(); ++s) {
    const int m = model.harmonic_s(s);
    const double c = std::cos(m * in.wind_azimuth_rad), sn = std::sin(m * in.wind_azimuth_rad);
    ws.ta(s + n0) = ws.tau_c(s + n0) * c + ws.tau_s(s) * sn;
    ws.tb(s) = -ws.tau_c(s + n0) * sn + ws.tau_s(s) * c;
  }
  ws.ya = ws.ta / (2.0 * mf.v);
  ws.ya(0) = ws.ta(0) / (2.0 * mf.v_t);
  ws.yb = ws.tb / (2.0 * mf.v);
  ws.a.noalias() = ws.lc * ws.ya;
  if (model.n_sin() > 0) ws.b.noalias() = ws.ls * ws.yb;
  if (model.set.max_harmonic >= 1 && !curvature.isZero(0.0)) {
    const Eigen::Vector3d p(ws.ya(0), ws.ya(model.index_1c), ws.yb(0));
    const Eigen::Vector3d d = curvature * p;
    ws.a(0) += d(0);
    ws.a(model.index_1c) += d(1);
    ws.b(0) += d(2);
  }
  state.lambda_m = (2.0 / std::sqrt(3.0)) * ws.ya(0);
  for (int i = 0; i < n0; ++i) state.alpha(i) = ws.a(i);
  for (int s = 0; s < model.n_sin(); ++s) {
    const int m = model.harmonic_s(s);
    const double c = std::cos(m * in.wind_azimuth_rad), sn = std::sin(m * in.wind_azimuth_rad);
    state.alpha(s + n0) = ws.a(s + n0) * c - ws.b(s) * sn;
    state.beta(s) = ws.a(s + n0) * sn + ws.b(s) * c;
  }
  return it + 1;
}

}  // namespace rotorsim::inflow
