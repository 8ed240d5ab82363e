// RotorOptions::tension_from_loads (rotor/tension_stiffening.hpp) against its formula evaluated independently: the
// Coriolis force of a lag rate is radial, its tension acts on the flap and lag modes through their slopes,
//   Q_k = - integral_eR^R dT(r) w'(r) phi_k'(r) dr,   dT(r) = integral_r^R -2 m Omega v_dot(s) ds,
// with the modes re-solved from the blade description and sampled on a 4000-point midpoint rule (the step uses its
// 20 elements and 4 root points). The Bo105 elastic blade in near-vacuum (no aerodynamic load), no pitch, flap mode 1
// at q = 0.1 m, lag mode 1 at q = 0.05 m with the rate +-0.5 m/s: half the difference of the two signs is the lag
// rate's part (the foreshortening of the deflections, even in the rate, cancels), and the step's part is its
// generalised forces with the option on less those with it off. Tolerance 3 % of the largest (the step's midpoint
// rule on 24 points against the fine one; a sign or a factor of 2 misses by 100 %). The static deflection alone (rate
// 0): the centrifugal force at the foreshortened radius r - u(r) lowers the tension by Omega^2 integral_r^R m u; u of
// the step's geometry (eq 60's rod at eq 61's equivalent angles: L (1 - cos beta cos zeta), smaller than the arc
// length's 1/2 integral (w'^2 + v'^2) by 5-10 % for these shapes); its term against the same integral, tolerance 3 %.
#include "rotor_test_support.hpp"
#include "rotorsim/blade/modal_analysis.hpp"
#include "rotorsim/rotor/rotor_model.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rotorsim::rotor {
namespace {

double linear(const std::vector<double>& x, const std::vector<double>& y, double at) {
  if (at <= x.front()) return y.front();
  if (at >= x.back()) return y.back();
  const auto i = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), at) - x.begin()) - 1;
  return y[i] + (y[i + 1] - y[i]) * (at - x[i]) / (x[i + 1] - x[i]);
}

TEST(RotorTensionFromLoads, LagRateCoriolisTensionOnTheFlapAndLagModesMatchesItsIntegral) {
  RotorOptions o = test::bo105_elastic_options();
  o.modes_per_dof = {3, 3, 0};
  o.density_kg_m3 = 1e-9;
  const double qF = 0.1, qL = 0.05, qL_dot = 0.5;
  auto generalised_forces = [&](bool tension, double rate) {
    RotorOptions opt = o;
    opt.tension_from_loads = tension;
    const RotorModel m(opt);
    RotorState st = make_rotor_state(m);
    RotorWorkspace ws(m);
    for (int i = 0; i < opt.n_blades; ++i) {
      st.modal.q(m.modal.first[0], i) = qF;
      st.modal.q(m.modal.first[1], i) = qL;
      st.modal.q_dot(m.modal.first[1], i) = rate;
    }
    RotorInputs in;
    rotor_step(m, in, opt.dt_s, st, ws);
    return Eigen::VectorXd(ws.Q.col(0));
  };
  const Eigen::VectorXd step = 0.5 * ((generalised_forces(true, qL_dot) - generalised_forces(false, qL_dot)) -
                                      (generalised_forces(true, -qL_dot) - generalised_forces(false, -qL_dot)));
  const Eigen::VectorXd static_part = generalised_forces(true, 0.0) - generalised_forces(false, 0.0);

  // The same from the blade description: modes re-solved, a fine midpoint rule from the tip inwards.
  const blade::BladeDescription& d = *o.blade_description;
  const blade::BladeModes modes = blade::ModalAnalysis(d, 20).solve(o.omega_rad_s, 3);
  const int n = 4000;
  const double e = d.root_offset_m, h = (d.radius_m - e) / n;
  // The foreshortening of the static deflection in the step's geometry (eq 60 with the equivalent angles of eq 61: the
  // rod from the root, x = L cos beta cos zeta, sin beta = w / L, sin zeta = v / L, L = r - eR): u = L - x.
  std::vector<double> u(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) {
    const double r = e + (j + 0.5) * h, L = r - e;
    const double sb = modes[blade::Dof::Flap].sample(0, r).value * qF / L, sz = modes[blade::Dof::Lag].sample(0, r).value * qL / L;
    u[static_cast<std::size_t>(j)] = L - L * std::sqrt(1.0 - sb * sb) * std::sqrt(1.0 - sz * sz);
  }
  Eigen::VectorXd want = Eigen::VectorXd::Zero(6), want_static = want;
  double T = 0.0, T_static = 0.0;
  for (int j = n - 1; j >= 0; --j) {
    const double r = e + (j + 0.5) * h;
    const double mass = linear(d.stations.r_m, d.stations.mass_kg_per_m, r);
    const double v_dot = modes[blade::Dof::Lag].sample(0, r).value * qL_dot;  // lag along -y: its Coriolis force is -2 m Omega v' radially
    const double f = -2.0 * mass * o.omega_rad_s * v_dot;
    // The centrifugal force at the foreshortened radius r - u: m Omega^2 (r - u) outwards, less the nominal m Omega^2 r.
    const double f_static = -mass * o.omega_rad_s * o.omega_rad_s * u[static_cast<std::size_t>(j)];
    const double dT = T + 0.5 * f * h, dT_static = T_static + 0.5 * f_static * h;
    T += f * h;
    T_static += f_static * h;
    const double w_slope = modes[blade::Dof::Flap].sample(0, r).slope_per_m * qF, v_slope = modes[blade::Dof::Lag].sample(0, r).slope_per_m * qL;
    for (int k = 0; k < 3; ++k) {
      const double pf = modes[blade::Dof::Flap].sample(k, r).slope_per_m, pl = modes[blade::Dof::Lag].sample(k, r).slope_per_m;
      want(k) -= dT * w_slope * pf * h;
      want(3 + k) -= dT * v_slope * pl * h;
      want_static(k) -= dT_static * w_slope * pf * h;
      want_static(3 + k) -= dT_static * v_slope * pl * h;
    }
  }
  const RotorModel m(o);
  Eigen::VectorXd got(6);
  for (int k = 0; k < 3; ++k) got(k) = step(m.modal.first[0] + k), got(3 + k) = step(m.modal.first[1] + k);
  Eigen::VectorXd got_static(6);
  for (int k = 0; k < 3; ++k)
    got_static(k) = static_part(m.modal.first[0] + k), got_static(3 + k) = static_part(m.modal.first[1] + k);
  const double scale = want.cwiseAbs().maxCoeff(), scale_static = want_static.cwiseAbs().maxCoeff();
  const double err = (got - want).cwiseAbs().maxCoeff(), err_static = (got_static - want_static).cwiseAbs().maxCoeff();
  for (int k = 0; k < 6; ++k)
    std::printf("%s mode %d: the lag rate's tension term %.5f (step) against %.5f (fine integral); the foreshortening's "
                "%.5f against %.5f\n", k < 3 ? "flap" : "lag", k % 3 + 1, got(k), want(k), got_static(k), want_static(k));
  std::printf("lag rate: largest difference %.2e of the largest term %.4f (tol 3 %%); foreshortening: %.2e of %.4f "
              "(tol 3 %%)\n", err, scale, err_static, scale_static);
  EXPECT_GT(scale, 1e-3);
  EXPECT_LT(err, 0.03 * scale);
  EXPECT_GT(scale_static, 1e-3);
  EXPECT_LT(err_static, 0.03 * scale_static);
}

}  // namespace
}  // namespace rotorsim::rotor
