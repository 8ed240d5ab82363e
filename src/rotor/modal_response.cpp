// Exact first-order-hold propagator of the damped modal equations (include/rotorsim/rotor/modal_response.hpp).
//
// Everything follows from the impulse response g(t) of q'' + 2 sigma q' + w^2 q = f (sigma = zeta w):
// g(0) = 0, g'(0) = 1. With over one step h
//     gq = g(h), gv = g'(h), I0 = int_0^h g, I1 = int_0^h tau g(tau) dtau,
// the homogeneous map is q(h) = (gv + 2 sigma gq) q0 + gq v0, v(h) = -w^2 gq q0 + gv v0, and Duhamel's
// integral of the FOH forcing f(s) = f0 (1 - s/h) + f1 s/h (substituting tau = h - s) gives
//     q(h) += f0 I1/h + f1 (I0 - I1/h),    v(h) += f0 J1/h + f1 (J0 - J1/h),
// J0 = int_0^h g' = gq, J1 = int_0^h tau g'(tau) dtau = h gq - I0.
#include "rotorsim/rotor/modal_response.hpp"

#include "rotorsim/core/errors.hpp"

#include <cmath>
#include <string>
#include <utility>

namespace rotorsim::rotor {
namespace {

struct ImpulseIntegrals {
  double gq, gv, I0, I1;
};

// Taylor series of g about 0 (its coefficients c_k obey c_0 = 0, c_1 = 1, c_{k+2} = -2 sigma c_{k+1} - w^2 c_k),
// in the scaled form e_k = c_k h^k. Used for w h <= 1 and 2 sigma h <= 2, where |e_k| <= h 2.42^k: 30 terms
// leave a remainder below 1e-21 h, and no term exceeds 3 h, so nothing cancels.
ImpulseIntegrals series(double omega, double sigma, double h) {
  const double a2 = (omega * h) * (omega * h);
  const double b = 2.0 * sigma * h;
  double e_km1 = 0.0;  // e_{k-1}
  double e_k = 0.0;    // e_0 = 0
  double e_kp1 = h;    // e_1 = h
  double inv_fact = 1.0;  // 1/k!
  ImpulseIntegrals s{0.0, 0.0, 0.0, 0.0};
  for (int k = 0; k < 30; ++k) {
    s.gq += e_k * inv_fact;
    s.gv += e_kp1 * inv_fact;
    s.I0 += e_k * inv_fact / (k + 1);
    s.I1 += e_k * inv_fact / (k + 2);
    e_km1 = e_k;
    e_k = e_kp1;
    e_kp1 = -b * e_k - a2 * e_km1;  // e_{k+2} = -2 sigma h e_{k+1} - (w h)^2 e_k
    inv_fact /= (k + 1);
  }
  s.gv /= h;
  s.I0 *= h;
  s.I1 *= h * h;
  return s;
}

// Closed form, for w h > 1 or 2 sigma h > 2 (so w > 0). E = e^{-sigma h};
// underdamped: gq = E sin(w_d h)/w_d, g' = E cos(w_d h) - sigma gq, w_d = w sqrt(1 - zeta^2);
// overdamped: the roots l1 = -w^2/(sigma + k), l2 = -sigma - k, k = w sqrt(zeta^2 - 1).
// I0 and I1 from integrating the equation of g (times 1 and times tau) over the step:
//     gv - 1 + 2 sigma gq + w^2 I0 = 0,    h gv - gq + 2 sigma (h gq - I0) + w^2 I1 = 0.
// The cancellation in the numerators costs at most a factor 1 + 2 sigma h / (w h)^2 of round-off.
ImpulseIntegrals closed_form(double omega, double zeta, double sigma, double h) {
  double eC = 0.0, eS = 0.0;  // e^{-sigma h} cos(w_d h), e^{-sigma h} sin(w_d h) / w_d (cosh, sinh if overdamped)
  if (zeta < 1.0) {
    const double wd = omega * std::sqrt((1.0 - zeta) * (1.0 + zeta));
    const double E = std::exp(-sigma * h);
    eC = E * std::cos(wd * h);
    eS = E * std::sin(wd * h) / wd;
  } else if (zeta == 1.0) {
    const double E = std::exp(-sigma * h);
    eC = E;
    eS = E * h;
  } else {
    const double kappa = omega * std::sqrt((zeta - 1.0) * (zeta + 1.0));
    const double l1 = -omega * omega / (sigma + kappa);  // = -sigma + kappa without cancellation
    const double l2 = -sigma - kappa;
    eC = 0.5 * (std::exp(l1 * h) + std::exp(l2 * h));
    eS = kappa * h < 1.0 ? std::exp(-sigma * h) * std::sinh(kappa * h) / kappa
                         : (std::exp(l1 * h) - std::exp(l2 * h)) / (2.0 * kappa);
  }
  ImpulseIntegrals s;
  s.gq = eS;
  s.gv = eC - sigma * eS;
  const double w2 = omega * omega;
  s.I0 = (1.0 - s.gv - 2.0 * sigma * s.gq) / w2;
  s.I1 = (s.gq - h * s.gv - 2.0 * sigma * (h * s.gq - s.I0)) / w2;
  return s;
}

bool finite(double x) { return std::isfinite(x); }

void check_mode(const ModalParameters& m, const char* where) {
  const std::string id = std::string(where) + ": " + blade::to_string(m.dof) + " mode " + std::to_string(m.number);
  if (!finite(m.omega_rad_s) || m.omega_rad_s < 0.0)
    throw InputError(id + ": natural frequency must be finite and >= 0 rad/s, got " + std::to_string(m.omega_rad_s));
  if (!finite(m.damping_ratio) || m.damping_ratio < 0.0)
    throw InputError(id + ": structural damping ratio must be finite and >= 0, got " + std::to_string(m.damping_ratio));
  if (!finite(m.generalised_mass) || m.generalised_mass <= 0.0)
    throw InputError(id + ": generalised mass must be finite and > 0, got " + std::to_string(m.generalised_mass));
}

}  // namespace

ModeTransition exact_transition(const ModalParameters& mode, double dt_s) {
  check_mode(mode, "exact_transition");
  if (!finite(dt_s) || dt_s <= 0.0) throw InputError("exact_transition: step must be finite and > 0 s, got " + std::to_string(dt_s));
  const double h = dt_s;
  const double w = mode.omega_rad_s;
  const double zeta = mode.damping_ratio;
  const double sigma = zeta * w;
  const ImpulseIntegrals g = (w * h <= 1.0 && 2.0 * sigma * h <= 2.0) ? series(w, sigma, h) : closed_form(w, zeta, sigma, h);
  const double inv_m = 1.0 / mode.generalised_mass;
  const double J0 = g.gq;
  const double J1 = h * g.gq - g.I0;
  ModeTransition t;
  t.q_from_q = g.gv + 2.0 * sigma * g.gq;
  t.q_from_qdot = g.gq;
  t.qdot_from_q = -w * w * g.gq;
  t.qdot_from_qdot = g.gv;
  t.q_from_Q0 = inv_m * g.I1 / h;
  t.q_from_Q1 = inv_m * (g.I0 - g.I1 / h);
  t.qdot_from_Q0 = inv_m * J1 / h;
  t.qdot_from_Q1 = inv_m * (J0 - J1 / h);
  return t;
}

ModeTransition quasi_static_transition(const ModalParameters& mode, double dt_s) {
  check_mode(mode, "quasi_static_transition");
  if (!finite(dt_s) || dt_s <= 0.0)
    throw InputError("quasi_static_transition: step must be finite and > 0 s, got " + std::to_string(dt_s));
  const double k = mode.generalised_mass * mode.omega_rad_s * mode.omega_rad_s;
  if (!(k > 0.0)) throw InputError("quasi_static_transition: a mode without stiffness (w = 0) has no static response");
  ModeTransition t{};
  // q(t_n + h) = Q(t_n + h) / k; q' the rate of the static response over the step, (Q(t_n + h) - Q(t_n)) / (k h).
  t.q_from_Q1 = 1.0 / k;
  t.qdot_from_Q0 = -1.0 / (k * dt_s);
  t.qdot_from_Q1 = 1.0 / (k * dt_s);
  return t;
}

ModalResponseModel make_modal_response_model(std::vector<ModalParameters> modes, int n_blades, double dt_s,
                                             bool quasi_static_beyond_nyquist) {
  if (n_blades < 1) throw InputError("modal response: n_blades must be >= 1, got " + std::to_string(n_blades));
  if (!finite(dt_s) || dt_s <= 0.0) throw InputError("modal response: step must be finite and > 0 s, got " + std::to_string(dt_s));
  ModalResponseModel model;
  model.n_blades = n_blades;
  model.dt_s = dt_s;
  // Stable order flap, lag, torsion (the state layout); modes within a DOF keep their given order.
  for (int d = 0; d < 3; ++d) {
    model.first[static_cast<std::size_t>(d)] = static_cast<int>(model.modes.size());
    for (const ModalParameters& m : modes)
      if (static_cast<int>(m.dof) == d) model.modes.push_back(m);
    model.count[static_cast<std::size_t>(d)] =
        static_cast<int>(model.modes.size()) - model.first[static_cast<std::size_t>(d)];
  }
  model.transition.reserve(model.modes.size());
  model.quasi_static.reserve(model.modes.size());
  for (const ModalParameters& m : model.modes) {
    const bool qs = quasi_static_beyond_nyquist && m.omega_rad_s * dt_s > kQuasiStaticOmegaStep;
    model.quasi_static.push_back(qs ? 1 : 0);
    model.transition.push_back(qs ? quasi_static_transition(m, dt_s) : exact_transition(m, dt_s));
  }
  return model;
}

ModalResponseModel make_modal_response_model(const blade::BladeModes& blade_modes, const ModalResponseOptions& options) {
  std::vector<ModalParameters> modes;
  for (int d = 0; d < 3; ++d) {
    const auto dof = static_cast<blade::Dof>(d);
    const blade::ModeSet& set = blade_modes[dof];
    const int wanted = options.modes_per_dof[static_cast<std::size_t>(d)];
    if (wanted < 0 || wanted > set.size())
      throw InputError(std::string("modal response: ") + blade::to_string(dof) + ": " + std::to_string(wanted) +
                       " modes asked for, the modal analysis has " + std::to_string(set.size()));
    for (int i = 0; i < wanted; ++i) {
      const blade::Mode& bm = set.mode(i);
      modes.push_back({dof, bm.number, bm.frequency_rad_s, options.damping_ratio[static_cast<std::size_t>(d)],
                       bm.generalised_mass});
    }
  }
  return make_modal_response_model(std::move(modes), options.n_blades, options.dt_s, options.quasi_static_beyond_nyquist);
}

ModalState make_modal_state(const ModalResponseModel& model) {
  ModalState s;
  s.q = Eigen::MatrixXd::Zero(model.n_modes(), model.n_blades);
  s.q_dot = Eigen::MatrixXd::Zero(model.n_modes(), model.n_blades);
  return s;
}

void advance_modes(const ModalResponseModel& model, const Eigen::Ref<const Eigen::MatrixXd>& Q_start,
                   const Eigen::Ref<const Eigen::MatrixXd>& Q_end, ModalState& state) {
  const int n = model.n_modes();
  for (int b = 0; b < model.n_blades; ++b) {
    double* q = state.q.col(b).data();
    double* v = state.q_dot.col(b).data();
    const double* Q0 = Q_start.col(b).data();
    const double* Q1 = Q_end.col(b).data();
    for (int j = 0; j < n; ++j) {
      const ModeTransition& t = model.transition[static_cast<std::size_t>(j)];
      const double qj = q[j];
      const double vj = v[j];
      q[j] = t.q_from_q * qj + t.q_from_qdot * vj + t.q_from_Q0 * Q0[j] + t.q_from_Q1 * Q1[j];
      v[j] = t.qdot_from_q * qj + t.qdot_from_qdot * vj + t.qdot_from_Q0 * Q0[j] + t.qdot_from_Q1 * Q1[j];
    }
  }
}

}  // namespace rotorsim::rotor
