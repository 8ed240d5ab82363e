// Elastic rates from the modal equation or from the corrected stencils of eqs 75–76
// (include/rotorsim/rotor/elastic_rates.hpp).
#include "rotorsim/rotor/elastic_rates.hpp"

#include "rotorsim/math/stencils.hpp"

namespace rotorsim::rotor {

void modal_acceleration(const ModalResponseModel& model, const Eigen::Ref<const Eigen::MatrixXd>& Q,
                        const ModalState& state, Eigen::Ref<Eigen::MatrixXd> q_ddot) {
  const int n = model.n_modes();
  for (int b = 0; b < model.n_blades; ++b) {
    for (int j = 0; j < n; ++j) {
      const ModalParameters& m = model.modes[static_cast<std::size_t>(j)];
      const double w = m.omega_rad_s;
      // The modal equation q'' + 2 zeta w q' + w^2 q = Q/M solved for q''; a quasi-static mode has none (its inertia
      // is what the quasi-static response leaves out).
      if (model.quasi_static.size() == model.modes.size() && model.quasi_static[static_cast<std::size_t>(j)]) {
        q_ddot(j, b) = 0.0;
        continue;
      }
      q_ddot(j, b) = Q(j, b) / m.generalised_mass - 2.0 * m.damping_ratio * w * state.q_dot(j, b) - w * w * state.q(j, b);
    }
  }
}

StencilHistory make_stencil_history(const ModalResponseModel& model) {
  StencilHistory h;
  for (Eigen::MatrixXd& m : h.q) m = Eigen::MatrixXd::Zero(model.n_modes(), model.n_blades);
  return h;
}

void push_sample(StencilHistory& history, const Eigen::Ref<const Eigen::MatrixXd>& q) {
  history.newest = (history.newest + 1) % 5;
  history.q[static_cast<std::size_t>(history.newest)] = q;  // same size: no allocation
  if (history.count < 5) ++history.count;
}

bool stencil_rates(const StencilHistory& history, double dt_s, Eigen::Ref<Eigen::MatrixXd> q_dot,
                   Eigen::Ref<Eigen::MatrixXd> q_ddot) {
  if (history.count < 5) return false;
  // Sample k steps before the newest: q(t_n - k dt). The stencils' time t is t_n - dt, so
  // w(t + dt) = s(0), w(t) = s(1), w(t - dt) = s(2), w(t - 2dt) = s(3), w(t - 3dt) = s(4).
  auto s = [&](int k) -> const Eigen::MatrixXd& {
    return history.q[static_cast<std::size_t>((history.newest - k + 5) % 5)];
  };
  const Eigen::MatrixXd& wp1 = s(0);
  const Eigen::MatrixXd& w0 = s(1);
  const Eigen::MatrixXd& wm1 = s(2);
  const Eigen::MatrixXd& wm2 = s(3);
  const Eigen::MatrixXd& wm3 = s(4);
  for (Eigen::Index b = 0; b < wp1.cols(); ++b) {
    for (Eigen::Index j = 0; j < wp1.rows(); ++j) {
      q_dot(j, b) = math::ddt_eq75(wp1(j, b), w0(j, b), wm1(j, b), wm2(j, b), wm3(j, b), dt_s);  // eq 75
      // Eq 76 on the midpoint rates at t + dt/2, t - dt/2, t - 3dt/2, t - 5dt/2.
      const double wd_p05 = math::ddt_midpoint(wp1(j, b), w0(j, b), dt_s);
      const double wd_m05 = math::ddt_midpoint(w0(j, b), wm1(j, b), dt_s);
      const double wd_m15 = math::ddt_midpoint(wm1(j, b), wm2(j, b), dt_s);
      const double wd_m25 = math::ddt_midpoint(wm2(j, b), wm3(j, b), dt_s);
      q_ddot(j, b) = math::d2dt2_eq76(wd_p05, wd_m05, wd_m15, wd_m25, dt_s);  // eq 76
    }
  }
  return true;
}

}  // namespace rotorsim::rotor
