// One frame of the Peters–He inflow: generalised forces from blade lift (eqs 14–15 RHS), the state update
// of eqs 14–16 with the wake-distortion lags of eqs 17–19, and the inflow of eq. 13 at the blade elements.
#include "rotorsim/inflow/peters_he.hpp"
#include "rotorsim/inflow/implicit_lift_coupling.hpp"

#include "rotorsim/core/errors.hpp"
#include "rotorsim/math/legendre.hpp"
#include "rotorsim/math/units.hpp"
#include "dense_kernels.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rotorsim::inflow {
namespace {

// cos(m x), sin(m x) for m = 0..M by the angle-addition recurrence (one sincos per call).
void harmonics(double x, Eigen::Index n, double* c, double* s) {
  const double c1 = std::cos(x), s1 = std::sin(x);
  c[0] = 1.0;
  s[0] = 0.0;
  for (Eigen::Index m = 1; m < n; ++m) {
    c[m] = c[m - 1] * c1 - s[m - 1] * s1;
    s[m] = s[m - 1] * c1 + c[m - 1] * s1;
  }
}
void harmonics(double x, Eigen::VectorXd& c, Eigen::VectorXd& s) { harmonics(x, c.size(), c.data(), s.data()); }

// Harmonic tables of blade q at azimuth x, kept in the workspace: the forcing and the element inflow of a
// frame are usually evaluated at the same azimuths, and the tables are a pure function of x.
void blade_harmonics(double x, int q, PetersHeWorkspace& ws) {
  if (ws.blade_azimuth_rad(q) == x) return;
  harmonics(x, ws.blade_cos.rows(), ws.blade_cos.col(q).data(), ws.blade_sin.col(q).data());
  ws.blade_azimuth_rad(q) = x;
}

// Shaft-frame pair (alpha, beta) of harmonic m -> wind-axis pair (a, b) with psi_w = psi - beta_w:
// a = alpha cos m beta_w + beta sin m beta_w, b = -alpha sin m beta_w + beta cos m beta_w (§4.3).
// `sign` = -1 applies the inverse rotation.
void rotate_pairs(const PetersHeModel& model, const Eigen::VectorXd& cm, const Eigen::VectorXd& sm, double sign,
                  const Eigen::VectorXd& alpha, const Eigen::VectorXd& beta, Eigen::VectorXd& a, Eigen::VectorXd& b) {
  const int n0 = model.set.n_mean;
  for (int i = 0; i < n0; ++i) a(i) = alpha(i);
  for (int s = 0; s < model.n_sin(); ++s) {
    const int m = model.harmonic_s(s);
    const double c = cm(m), sn = sign * sm(m);
    const double al = alpha(s + n0), be = beta(s);
    a(s + n0) = al * c + be * sn;
    b(s) = -al * sn + be * c;
  }
}

// The step's inputs come from the rotor's own computation (checked at the boundary before the run), so a
// non-finite one here means the coupled model diverged: never reported as bad input.
void require_finite(double v, const char* name) {
  if (!std::isfinite(v))
    throw DivergenceError(std::string("inflow step: non-finite ") + name + " (" + std::to_string(v) + ")");
}

}  // namespace

void generalized_forcing(const PetersHeModel& model, const Eigen::Ref<const Eigen::MatrixXd>& lift_N_m,
                         const Eigen::Ref<const Eigen::VectorXd>& azimuth_rad, double omega_rad_s,
                         double density_kg_m3, PetersHeWorkspace& ws) {
  if (lift_N_m.rows() != model.n_elements || lift_N_m.cols() != model.n_blades || azimuth_rad.size() != model.n_blades)
    throw std::invalid_argument("inflow forcing: expected " + std::to_string(model.n_elements) + " x " +
                     std::to_string(model.n_blades) + " element loads and " + std::to_string(model.n_blades) +
                     " azimuths, got " + std::to_string(lift_N_m.rows()) + " x " + std::to_string(lift_N_m.cols()) +
                     " and " + std::to_string(azimuth_rad.size()));
  // 1/(2 pi) for m = 0, 1/pi for m > 0, over rho Omega^2 R^3 (peters_he_inflow.md §4.4, AeroDyn scaling).
  const double r3 = model.radius_m * model.radius_m * model.radius_m;
  const double scale = 1.0 / (math::kPi * density_kg_m3 * omega_rad_s * omega_rad_s * r3);
  ws.tau_c.setZero();
  ws.tau_s.setZero();
  const int n0 = model.set.n_mean;
  for (int q = 0; q < model.n_blades; ++q) {
    // sum_k L_qk dr_k phi_n^m(r_k), one matrix-vector product per blade.
    matvec(model.phi_weighted_t, lift_N_m.col(q).data(), ws.coeff.data());
    blade_harmonics(azimuth_rad(q), q, ws);
    const double* cm = ws.blade_cos.col(q).data();
    const double* sm = ws.blade_sin.col(q).data();
    for (int i = 0; i < model.n_cos(); ++i) ws.tau_c(i) += ws.coeff(i) * cm[model.harmonic_c(i)];
    for (int s = 0; s < model.n_sin(); ++s) ws.tau_s(s) += ws.coeff(s + n0) * sm[model.harmonic_s(s)];
  }
  ws.tau_c *= scale;
  ws.tau_c.head(n0) *= 0.5;
  ws.tau_s *= scale;
  if (!std::isfinite(ws.tau_c.sum() + ws.tau_s.sum())) {
    for (Eigen::Index q = 0; q < lift_N_m.cols(); ++q)
      for (Eigen::Index k = 0; k < lift_N_m.rows(); ++k)
        if (!std::isfinite(lift_N_m(k, q)))
          throw DivergenceError("inflow forcing: non-finite blade lift per unit span " +
                                std::to_string(lift_N_m(k, q)) + " N/m at blade " + std::to_string(q) +
                                ", element " + std::to_string(k));
    throw DivergenceError("inflow forcing: non-finite forcing from blade azimuths, rotor speed or density: omega = " +
                          std::to_string(omega_rad_s) + " rad/s, density = " + std::to_string(density_kg_m3) +
                          " kg/m^3");
  }
}

StepReport advance(const PetersHeModel& model, const InflowInputs& in, double dt_s, PetersHeState& state,
                   PetersHeWorkspace& ws) {
  require_finite(in.omega_rad_s, "rotor speed omega_rad_s");
  require_finite(in.mu, "advance ratio mu");
  require_finite(in.lambda_f, "free-stream inflow ratio lambda_f");
  require_finite(in.wind_azimuth_rad, "wind azimuth in rad");
  require_finite(in.pitch_rate_bar + in.roll_rate_bar + in.beta1c_rate_bar + in.beta1s_rate_bar,
                 "pitch/roll/flap rate over Omega");
  require_finite(dt_s, "time step in s");
  StepReport rep;
  if (state.factored && (!ws.cached || ws.cached_skew != state.skew_factored)) refresh_gain(model, state.skew_factored, ws);

  const MassFlow mf = mass_flow(model, in.mu, in.lambda_f, state.lambda_m);
  state.mass_flow_floor_count += mf.floored ? 1 : 0;
  state.skew_clamp_count += mf.clamped ? 1 : 0;
  const double h = in.omega_rad_s * dt_s;  // step in units of 1/Omega

  // Wake distortion, eqs 17–19 (targets from the state at the start of the step).
  WakeDistortionState& wd = state.distortion;
  const WakeDistortionParams& dp = model.distortion;
  double denom = in.lambda_f + state.lambda_m;
  if (dp.enabled && denom < dp.curvature_denominator_min) {
    denom = dp.curvature_denominator_min;
    ++state.curvature_floor_count;
  }
  if (dp.enabled) {
    const double kc_qs = (in.pitch_rate_bar - in.beta1c_rate_bar) / denom;  // eq. 17
    const double ks_qs = (in.roll_rate_bar - in.beta1s_rate_bar) / denom;   // eq. 18
    const double tau_x = dp.tau_x_coefficient / mf.v, tau_s = dp.tau_s_coefficient / mf.v_t;
    const double tau_r = dp.tau_r_coefficient / mf.v_t;
    wd.skew_x = lag_toward(wd.skew_x, mf.skew_x, h, tau_x);  // eq. 19
    wd.spacing_s = lag_toward(wd.spacing_s, math::kTwoPi * mf.v_t, h, tau_s);
    wd.kappa_c = lag_toward(wd.kappa_c, kc_qs, h, tau_r);
    wd.kappa_s = lag_toward(wd.kappa_s, ks_qs, h, tau_r);
  } else {
    wd.skew_x = mf.skew_x;
    wd.spacing_s = math::kTwoPi * mf.v_t;
    wd.kappa_c = wd.kappa_s = 0.0;
  }

  // Refactor L only when X moved by more than the tolerance.
  if (!state.factored || std::abs(wd.skew_x - state.skew_factored) > model.skew_refresh_tolerance) {
    state.skew_factored = wd.skew_x;
    state.factored = true;
    refresh_gain(model, wd.skew_x, ws);
    rep.refreshed = true;
  }

  // Curvature in wind axes (a first-harmonic pair rotates like the states).
  harmonics(in.wind_azimuth_rad, ws.cos_m, ws.sin_m);
  Eigen::Matrix3d curvature = Eigen::Matrix3d::Zero();
  if (dp.enabled && model.set.max_harmonic >= 1) {
    const double airspeed_m_s = in.omega_rad_s * model.radius_m * std::hypot(in.mu, in.lambda_f);
    rep.k_re = dp.curvature_gain(airspeed_m_s);
    const double c1 = ws.cos_m(1), s1 = ws.sin_m(1);
    const double kwc = wd.kappa_c * c1 + wd.kappa_s * s1, kws = -wd.kappa_c * s1 + wd.kappa_s * c1;
    curvature = curvature_increment(rep.k_re, kwc, kws, state.skew_factored);
  }

  // Wind along the shaft reference (the usual case): the rotation of §4.3 is the identity (cos = 1,
  // sin = 0 exactly), so plain copies give the same numbers without the per-harmonic work.
  const bool rotated = in.wind_azimuth_rad != 0.0;
  if (rotated) {
    rotate_pairs(model, ws.cos_m, ws.sin_m, 1.0, state.alpha, state.beta, ws.a, ws.b);
    rotate_pairs(model, ws.cos_m, ws.sin_m, 1.0, ws.tau_c, ws.tau_s, ws.ta, ws.tb);
  } else {
    ws.a = state.alpha;
    ws.b = state.beta;
    ws.ta = ws.tau_c;
    ws.tb = ws.tau_s;
  }
  // (L + K_Re C)^-1 by the Woodbury identity: the 3x3 capacitance matrix I + K_Re C G is frozen over the
  // step, so it is factored once here instead of at every RK4 stage.
  const bool curved = model.set.max_harmonic >= 1 && !curvature.isZero(0.0);
  const Eigen::PartialPivLU<Eigen::Matrix3d> capacitance(Eigen::Matrix3d::Identity() + curvature * ws.g);

  // RK4 on M a' + V (L + K_Re C)^-1 a = tau/2 (eqs 14–16); L, C and tau frozen over the step.
  // Sub-steps keep h_sub * rho(M^-1 V L^-1) <= 2 with V at the step start (RK4's stability region reaches
  // 2.78 on the real axis and 2.83 on the imaginary one), 25 % margin for V_T != V and the curvature.
  const double xg = state.skew_factored * (model.stiffness_grid.size() - 1);
  const auto gi = std::min<Eigen::Index>(static_cast<Eigen::Index>(xg), model.stiffness_grid.size() - 2);
  const double rho = std::max(model.stiffness_grid(gi), model.stiffness_grid(gi + 1)) * std::max(mf.v, mf.v_t);
  // A mass flow that would need more than kMaxSubsteps sub-steps is not a flight condition but a diverged rotor
  // (the count grows with it without bound: the step would never return), so it stops here.
  constexpr double kMaxSubsteps = 10000.0;
  const double sub = std::ceil(std::abs(h) * rho * 1.25 / 2.0);
  if (!(sub <= kMaxSubsteps))
    throw DivergenceError("Peters-He step: mass flow " + std::to_string(std::max(mf.v, mf.v_t)) +
                          " (over Omega R) would need " + std::to_string(sub) +
                          " RK4 sub-steps in one step: the rotor has diverged");
  const int n_sub = std::max(1, static_cast<int>(sub));
  const double hs = h / n_sub;
  // V_T and V follow the stage's own lambda_m = (2/sqrt3) y_1 (§4.2), so RK4 keeps its order on the
  // nonlinear mass-flow coupling; floors as in mass_flow (counted once per step above).
  const double mu2 = in.mu * in.mu, v_floor = model.min_mass_flow;
  auto rhs = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b, Eigen::VectorXd& da, Eigen::VectorXd& db) {
    matvec(ws.inv_c, a.data(), ws.ya.data());
    if (model.n_sin() > 0) matvec(ws.inv_s, b.data(), ws.yb.data());
    if (curved) {  // kappa = 0 (or K_Re = 0) skips the update, so the plain model is reproduced bit for bit
      const Eigen::Vector3d p(ws.ya(0), ws.ya(model.index_1c), ws.yb(0));
      const Eigen::Vector3d u = capacitance.solve(Eigen::Vector3d(curvature * p));
      ws.ya.noalias() -= ws.z_c * u.head<2>();
      ws.yb.noalias() -= ws.z_s * u(2);
    }
    const double lm = (2.0 / std::sqrt(3.0)) * ws.ya(0), lambda = in.lambda_f + lm;
    const double vt_raw = std::sqrt(mu2 + lambda * lambda);
    const double v = std::max((mu2 + lambda * (lambda + lm)) / std::max(vt_raw, v_floor), v_floor);
    const double v_t = std::max(vt_raw, v_floor);
    da = model.inv_mass_c.cwiseProduct(0.5 * ws.ta - v * ws.ya);
    da(0) = model.inv_mass_c(0) * (0.5 * ws.ta(0) - v_t * ws.ya(0));  // V_T on the (0,1) state only
    db = model.inv_mass_s.cwiseProduct(0.5 * ws.tb - v * ws.yb);
  };
  if (ws.implicit_lift) ws.a0 = ws.a, ws.b0 = ws.b;
  for (int k = 0; k < n_sub; ++k) {
    rhs(ws.a, ws.b, ws.ka[0], ws.kb[0]);
    ws.a_stage = ws.a + (0.5 * hs) * ws.ka[0];
    ws.b_stage = ws.b + (0.5 * hs) * ws.kb[0];
    rhs(ws.a_stage, ws.b_stage, ws.ka[1], ws.kb[1]);
    ws.a_stage = ws.a + (0.5 * hs) * ws.ka[1];
    ws.b_stage = ws.b + (0.5 * hs) * ws.kb[1];
    rhs(ws.a_stage, ws.b_stage, ws.ka[2], ws.kb[2]);
    ws.a_stage = ws.a + hs * ws.ka[2];
    ws.b_stage = ws.b + hs * ws.kb[2];
    rhs(ws.a_stage, ws.b_stage, ws.ka[3], ws.kb[3]);
    ws.a += (hs / 6.0) * (ws.ka[0] + 2.0 * ws.ka[1] + 2.0 * ws.ka[2] + ws.ka[3]);
    ws.b += (hs / 6.0) * (ws.kb[0] + 2.0 * ws.kb[1] + 2.0 * ws.kb[2] + ws.kb[3]);
  }
  rep.substeps = n_sub;
  if (ws.implicit_lift) implicit_lift_correction(model, in, h, ws);  // the lift's response at the step's end

  // lambda_m = (2/sqrt3) (L^-1 a)_1 (§4.2): makes the steady state satisfy momentum exactly.
  // Only y_1 is needed: rows of L^-1 instead of the full product (and the 3 rows the curvature couples).
  double y0 = ws.inv_c.row(0).dot(ws.a);
  if (curved) {
    const Eigen::Vector3d p(y0, ws.inv_c.row(model.index_1c).dot(ws.a), ws.inv_s.row(0).dot(ws.b));
    const Eigen::Vector3d u = capacitance.solve(Eigen::Vector3d(curvature * p));
    // Woodbury: y -= [z_c, 0; 0, z_s] u. The third column (the (1,2)s sine state) has no cosine part, so
    // only z_c reaches the (0,1) entry; z_s(0) is the sine (1,2)s entry and must not be subtracted here.
    y0 -= ws.z_c.row(0).dot(u.head<2>());
  }
  state.lambda_m = (2.0 / std::sqrt(3.0)) * y0;
  if (rotated) {
    rotate_pairs(model, ws.cos_m, ws.sin_m, -1.0, ws.a, ws.b, state.alpha, state.beta);
  } else {
    state.alpha = ws.a;
    state.beta = ws.b;
  }
  return rep;
}

StepReport step(const PetersHeModel& model, const InflowInputs& in, const Eigen::Ref<const Eigen::MatrixXd>& lift_N_m,
                const Eigen::Ref<const Eigen::VectorXd>& azimuth_rad, double dt_s, PetersHeState& state,
                PetersHeWorkspace& ws) {
  generalized_forcing(model, lift_N_m, azimuth_rad, in.omega_rad_s, in.density_kg_m3, ws);
  return advance(model, in, dt_s, state, ws);
}

void inflow_at_elements(const PetersHeModel& model, const PetersHeState& state,
                        const Eigen::Ref<const Eigen::VectorXd>& azimuth_rad, Eigen::Ref<Eigen::MatrixXd> out,
                        PetersHeWorkspace& ws) {
  const int n0 = model.set.n_mean;
  for (int q = 0; q < model.n_blades; ++q) {
    blade_harmonics(azimuth_rad(q), q, ws);
    const double* cm = ws.blade_cos.col(q).data();
    const double* sm = ws.blade_sin.col(q).data();
    for (int i = 0; i < n0; ++i) ws.coeff(i) = state.alpha(i);
    for (int s = 0; s < model.n_sin(); ++s) {
      const int m = model.harmonic_s(s);
      ws.coeff(s + n0) = state.alpha(s + n0) * cm[m] + state.beta(s) * sm[m];
    }
    matvec(model.phi_elements, ws.coeff.data(), out.col(q).data());  // eq. 13
  }
}

double inflow_at(const PetersHeModel& model, const PetersHeState& state, double rbar, double psi_rad) {
  double lambda = 0.0;
  const int n0 = model.set.n_mean;
  for (int i = 0; i < model.n_cos(); ++i) {
    const HarmonicIndex& h = model.set.cosine[i];
    double c = state.alpha(i) * std::cos(h.r * psi_rad);
    if (i >= n0) c += state.beta(i - n0) * std::sin(h.r * psi_rad);
    lambda += math::radial_shape(h.r, h.j, rbar) * c;  // eq. 13
  }
  return lambda;
}

}  // namespace rotorsim::inflow
