// Peters–He model construction, workspace, mass-flow parameters (§4.2), skew (§4.3) and the refreshed
// factorisation of the gain matrix L + K_Re C of paper eq. 16 (Woodbury update for the curvature block).
#include "rotorsim/inflow/peters_he.hpp"
#include "rotorsim/math/gauss_legendre.hpp"

#include "rotorsim/core/errors.hpp"
#include "rotorsim/inflow/gain_matrices.hpp"
#include "dense_kernels.hpp"
#include "rotorsim/math/legendre.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace rotorsim::inflow {
namespace {

[[noreturn]] void bad(const std::string& what, const std::string& got) {
  throw InputError("inflow model: expected " + what + ", got " + got);
}

}  // namespace

PetersHeOptions gauss_station_options(int max_harmonic, int max_power, int n_blades, int elements,
                                      double radius_m) {
  const math::GaussLegendreRule g = math::gauss_legendre(elements, 0.0, 1.0);
  PetersHeOptions o;
  o.max_harmonic = max_harmonic;
  o.max_power = max_power;
  o.n_blades = n_blades;
  o.radius_m = radius_m;
  o.element_rbar.assign(g.nodes.data(), g.nodes.data() + elements);
  o.element_width_rbar.assign(g.weights.data(), g.weights.data() + elements);
  return o;
}

PetersHeModel make_peters_he_model(const PetersHeOptions& o) {
  PetersHeModel m;
  m.set = make_state_set(o.max_harmonic, o.max_power);
  if (o.n_blades < 1 || o.n_blades > 16) bad("a blade count in 1..16", std::to_string(o.n_blades));
  if (!(o.radius_m > 0.0) || !std::isfinite(o.radius_m)) bad("a positive finite rotor radius in m", std::to_string(o.radius_m));
  if (o.element_rbar.empty() || o.element_rbar.size() != o.element_width_rbar.size())
    bad("as many element widths as element stations (at least one)",
        std::to_string(o.element_rbar.size()) + " stations and " + std::to_string(o.element_width_rbar.size()) + " widths");
  for (std::size_t k = 0; k < o.element_rbar.size(); ++k) {
    if (!(o.element_rbar[k] > 0.0 && o.element_rbar[k] <= 1.0))
      bad("element station r/R in (0, 1]", std::to_string(o.element_rbar[k]) + " at element " + std::to_string(k));
    if (!(o.element_width_rbar[k] > 0.0 && o.element_width_rbar[k] <= 1.0))
      bad("element width dr/R in (0, 1]", std::to_string(o.element_width_rbar[k]) + " at element " + std::to_string(k));
  }
  if (!(o.skew_refresh_tolerance >= 0.0 && o.skew_refresh_tolerance < 1.0))
    bad("a skew refresh tolerance in [0, 1)", std::to_string(o.skew_refresh_tolerance));
  if (!(o.min_mass_flow > 0.0 && o.min_mass_flow < 1.0)) bad("a mass-flow floor in (0, 1)", std::to_string(o.min_mass_flow));
  if (o.distortion.enabled) {
    const WakeDistortionParams& d = o.distortion;
    if (!(d.tau_x_coefficient > 0.0 && d.tau_s_coefficient > 0.0 && d.tau_r_coefficient > 0.0))
      bad("positive wake-distortion time-constant coefficients", "tau_X, tau_S, tau_R coefficients " +
              std::to_string(d.tau_x_coefficient) + ", " + std::to_string(d.tau_s_coefficient) + ", " +
              std::to_string(d.tau_r_coefficient));
    if (!(d.curvature_denominator_min > 0.0)) bad("a positive curvature denominator floor", std::to_string(d.curvature_denominator_min));
  }

  m.n_blades = o.n_blades;
  m.n_elements = static_cast<int>(o.element_rbar.size());
  m.radius_m = o.radius_m;
  m.element_rbar = Eigen::Map<const Eigen::VectorXd>(o.element_rbar.data(), m.n_elements);
  m.element_width_rbar = Eigen::Map<const Eigen::VectorXd>(o.element_width_rbar.data(), m.n_elements);
  const int nc = m.n_cos(), ns = m.n_sin();
  m.phi_elements.resize(m.n_elements, nc);
  for (int k = 0; k < m.n_elements; ++k)
    for (int i = 0; i < nc; ++i)
      m.phi_elements(k, i) = math::radial_shape(m.set.cosine[i].r, m.set.cosine[i].j, m.element_rbar(k));
  m.phi_weighted_t = (m.phi_elements.array().colwise() * m.element_width_rbar.array()).matrix().transpose();
  m.inv_mass_c.resize(nc);
  m.harmonic_c.resize(nc);
  for (int i = 0; i < nc; ++i) {
    m.inv_mass_c(i) = 1.0 / apparent_mass(m.set.cosine[i].r, m.set.cosine[i].j);
    m.harmonic_c(i) = m.set.cosine[i].r;
  }
  m.inv_mass_s.resize(ns);
  m.harmonic_s.resize(ns);
  for (int i = 0; i < ns; ++i) {
    m.inv_mass_s(i) = 1.0 / apparent_mass(m.set.sine[i].r, m.set.sine[i].j);
    m.harmonic_s(i) = m.set.sine[i].r;
  }
  m.gamma_c = gamma_matrix(m.set.cosine);
  m.gamma_s = gamma_matrix(m.set.sine);
  m.index_1c = m.set.n_mean;
  m.distortion = o.distortion;
  m.skew_refresh_tolerance = o.skew_refresh_tolerance;
  m.min_mass_flow = o.min_mass_flow;

  // Stiffness table for the sub-step rule (set-up only).
  const int n_grid = 21;
  m.stiffness_grid.resize(n_grid);
  Eigen::MatrixXd lc(nc, nc), ls(ns, ns);
  Eigen::VectorXd xp(2 * m.set.max_harmonic + 1);
  for (int g = 0; g < n_grid; ++g) {
    fill_gain_matrices(m.set, m.gamma_c, m.gamma_s, g / double(n_grid - 1), xp, lc, ls);
    double rho = 0.0;
    const Eigen::MatrixXd ac = m.inv_mass_c.asDiagonal() * lc.inverse();
    rho = std::max(rho, Eigen::EigenSolver<Eigen::MatrixXd>(ac, false).eigenvalues().cwiseAbs().maxCoeff());
    if (ns > 0) {
      const Eigen::MatrixXd as = m.inv_mass_s.asDiagonal() * ls.inverse();
      rho = std::max(rho, Eigen::EigenSolver<Eigen::MatrixXd>(as, false).eigenvalues().cwiseAbs().maxCoeff());
    }
    m.stiffness_grid(g) = rho;
  }
  return m;
}

PetersHeState make_state(const PetersHeModel& model) {
  PetersHeState s;
  s.alpha = Eigen::VectorXd::Zero(model.n_cos());
  s.beta = Eigen::VectorXd::Zero(model.n_sin());
  return s;
}

PetersHeWorkspace::PetersHeWorkspace(const PetersHeModel& m)
    : lc(m.n_cos(), m.n_cos()),
      ls(m.n_sin(), m.n_sin()),
      inv_c(m.n_cos(), m.n_cos()),
      inv_s(m.n_sin(), m.n_sin()),
      pivot(m.n_cos()),
      column(m.n_cos()),
      z_c(Eigen::MatrixXd::Zero(m.n_cos(), 2)),
      z_s(Eigen::VectorXd::Zero(m.n_sin())),
      g(Eigen::Matrix3d::Zero()),
      x_powers(2 * m.set.max_harmonic + 1),
      tau_c(Eigen::VectorXd::Zero(m.n_cos())),
      tau_s(Eigen::VectorXd::Zero(m.n_sin())),
      coeff(m.n_cos()),
      cos_m(m.set.max_harmonic + 1),
      sin_m(m.set.max_harmonic + 1),
      blade_cos(m.set.max_harmonic + 1, m.n_blades),
      blade_sin(m.set.max_harmonic + 1, m.n_blades),
      blade_azimuth_rad(Eigen::VectorXd::Constant(m.n_blades, std::numeric_limits<double>::quiet_NaN())),
      lift_slope(Eigen::MatrixXd::Zero(m.n_elements, m.n_blades)),
      lift_azimuth_rad(Eigen::VectorXd::Zero(m.n_blades)),
      a0(Eigen::VectorXd::Zero(m.n_cos())),
      b0(Eigen::VectorXd::Zero(m.n_sin())),
      delta(Eigen::VectorXd::Zero(m.n_cos() + m.n_sin())),
      rhs(Eigen::VectorXd::Zero(m.n_cos() + m.n_sin())),
      row_p(Eigen::VectorXd::Zero(m.n_cos() + m.n_sin())),
      row_s0(Eigen::VectorXd::Zero(m.n_cos() + m.n_sin())),
      row_s1(Eigen::VectorXd::Zero(m.n_cos() + m.n_sin())),
      trig_p(Eigen::VectorXd::Zero(m.n_cos() + m.n_sin())),
      trig_0(Eigen::VectorXd::Zero(m.n_cos() + m.n_sin())),
      trig_1(Eigen::VectorXd::Zero(m.n_cos() + m.n_sin())),
      harm_c(Eigen::VectorXd::Zero(m.set.max_harmonic + 1)),
      harm_s(Eigen::VectorXd::Zero(m.set.max_harmonic + 1)),
      implicit_k(Eigen::MatrixXd::Identity(m.n_cos() + m.n_sin(), m.n_cos() + m.n_sin())),
      implicit_lu(m.n_cos() + m.n_sin()) {
  const int nc = m.n_cos(), ns = m.n_sin();
  for (Eigen::VectorXd* v : {&a, &a_stage, &ta, &ya}) v->setZero(nc);
  for (Eigen::VectorXd* v : {&b, &b_stage, &tb, &yb}) v->setZero(ns);
  for (int i = 0; i < 4; ++i) {
    ka[i].setZero(nc);
    kb[i].setZero(ns);
  }
}

MassFlow mass_flow(const PetersHeModel& model, double mu, double lambda_f, double lambda_m) {
  MassFlow f;
  const double mu_abs = std::abs(mu);
  const double lambda = lambda_f + lambda_m;
  f.v_t = std::sqrt(mu_abs * mu_abs + lambda * lambda);
  f.v = (mu_abs * mu_abs + lambda * (lambda + lambda_m)) / std::max(f.v_t, model.min_mass_flow);
  if (f.v_t < model.min_mass_flow) {
    f.v_t = model.min_mass_flow;
    f.floored = true;
  }
  if (f.v < model.min_mass_flow) {  // V <= 0 only inside the vortex-ring region, where the model does not hold
    f.v = model.min_mass_flow;
    f.floored = true;
  }
  // chi = atan2(mu, lambda) (§4.3); lambda < 0 gives chi > 90 deg, i.e. X > 1: clamp and report.
  const double chi = std::atan2(mu_abs, lambda);
  f.skew_x = std::tan(0.5 * chi);
  if (!(f.skew_x <= 1.0)) {
    f.skew_x = 1.0;
    f.clamped = true;
  }
  return f;
}

void refresh_gain(const PetersHeModel& model, double skew_x, PetersHeWorkspace& ws) {
  fill_gain_matrices(model.set, model.gamma_c, model.gamma_s, skew_x, ws.x_powers, ws.lc, ws.ls);
  // L^c(X), L^s(X) are non-singular for every X in [0, 1] (item 9 of the validation: all modes decay);
  // an exactly zero pivot would mean a corrupted model, reported rather than propagated as inf/NaN.
  ws.inv_c = ws.lc;
  bool ok = invert_in_place(ws.inv_c, ws.pivot, ws.column);
  if (model.n_sin() > 0) {
    ws.inv_s = ws.ls;
    ok = invert_in_place(ws.inv_s, ws.pivot, ws.column) && ok;
  }
  if (!ok) throw std::runtime_error("inflow gain refresh: L(X) is singular at X = " + std::to_string(skew_x));
  // Columns of L^-1 at the curvature-coupled states (0,1)c, (1,2)c, (1,2)s for the Woodbury update.
  if (model.set.max_harmonic >= 1) {
    ws.z_c.col(0) = ws.inv_c.col(0);
    ws.z_c.col(1) = ws.inv_c.col(model.index_1c);
    ws.z_s = ws.inv_s.col(0);
    ws.g.setZero();
    ws.g(0, 0) = ws.z_c(0, 0);
    ws.g(0, 1) = ws.z_c(0, 1);
    ws.g(1, 0) = ws.z_c(model.index_1c, 0);
    ws.g(1, 1) = ws.z_c(model.index_1c, 1);
    ws.g(2, 2) = ws.z_s(0);
  }
  ws.cached_skew = skew_x;
  ws.cached = true;
  ++ws.refresh_count;
}

void solve_gain(const PetersHeModel& model, const Eigen::Matrix3d& curvature, const Eigen::VectorXd& a,
                const Eigen::VectorXd& b, Eigen::VectorXd& ya, Eigen::VectorXd& yb, PetersHeWorkspace& ws) {
  ya.noalias() = ws.inv_c * a;
  if (model.n_sin() > 0) yb.noalias() = ws.inv_s * b;
  // kappa = 0 (or K_Re = 0) skips the update entirely, so the plain model is reproduced bit for bit.
  if (model.set.max_harmonic < 1 || curvature.isZero(0.0)) return;
  // (L0 + P D P^T)^-1 a = y0 - Z (I + D G)^-1 D P^T y0,  Z = L0^-1 P, G = P^T Z.
  const Eigen::Vector3d p(ya(0), ya(model.index_1c), yb(0));
  const Eigen::Vector3d w = curvature * p;
  const Eigen::Vector3d u = (Eigen::Matrix3d::Identity() + curvature * ws.g).partialPivLu().solve(w);
  ya.noalias() -= ws.z_c * u.head<2>();
  yb.noalias() -= ws.z_s * u(2);
}

}  // namespace rotorsim::inflow
