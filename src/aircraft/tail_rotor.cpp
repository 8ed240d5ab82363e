// Tail rotor in closed form (tail_rotor.hpp for the model, the frames and the formulas).
#include "rotorsim/aircraft/tail_rotor.hpp"

#include "rotorsim/core/errors.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <string>

namespace rotorsim::aircraft {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kApparentMass = 128.0 / (75.0 * kPi);  // Pitt-Peters mean mode, per unit psi

void require(bool ok, const std::string& what, double value) {
  if (!ok) throw InputError("tail rotor: " + what + " (got " + std::to_string(value) + ")");
}

struct Disc {
  double mu, lambda_c;
};

Disc disc_flow(const TailRotorModel& m, const Eigen::Vector3d& v_air_body, double omega_R) {
  const Eigen::Vector3d& z = m.options.thrust_axis_body;
  const double vn = v_air_body.dot(z);
  return {(v_air_body - vn * z).norm() / omega_R, -vn / omega_R};
}

struct BladeElementResult {
  double t, b1c, b1s, qi;  // thrust integral, flapping, induced-and-flap torque integral
};

// The closed forms of tail_rotor.hpp at total inflow lambda.
BladeElementResult blade_element(const TailRotorModel& m, double theta0, double mu, double lambda) {
  const double K = m.K, x0 = m.x0, e1 = m.e1, e2 = m.e2, e3 = m.e3, e4 = m.e4, tw = m.options.linear_twist_rad;
  const double tw_root = x0 * x0 * x0 * (1.0 - x0);
  const double C = mu * (2.0 * theta0 * e3 / 3.0 + tw * tw_root / 2.0 - lambda * e2 / 2.0);
  BladeElementResult r;
  r.b1c = -8.0 * C / (2.0 * e4 * (1.0 + K * K) + mu * mu * e2 * (3.0 * K * K - 1.0));
  r.b1s = -K * r.b1c;
  r.t = theta0 * (e3 / 3.0 + mu * mu * e1 / 2.0) + tw * (tw_root / 4.0 - mu * mu * (1.0 - x0) * (1.0 - 2.0 * x0) / 8.0) -
        lambda * e2 / 2.0 - K * mu * e2 * r.b1s / 2.0;
  r.qi = lambda * theta0 * e3 / 3.0 + lambda * tw * tw_root / 4.0 - lambda * lambda * e2 / 2.0 -
         (3.0 * mu * mu * e2 + 2.0 * e4) * r.b1c * r.b1c / 16.0 - (mu * mu * e2 + 2.0 * e4) * r.b1s * r.b1s / 16.0 -
         lambda * mu * e2 * r.b1c / 2.0 - K * mu * mu * e2 * r.b1c * r.b1s / 8.0 - K * lambda * mu * e2 * r.b1s / 4.0;
  return r;
}

}  // namespace

TailRotorModel make_tail_rotor_model(const TailRotorOptions& o) {
  require(o.n_blades >= 2 && o.n_blades <= 8, "n_blades must be 2..8", o.n_blades);
  require(std::isfinite(o.radius_m) && o.radius_m > 0.0 && o.radius_m < 5.0, "radius_m must be in (0, 5)", o.radius_m);
  require(std::isfinite(o.chord_m) && o.chord_m > 0.0 && o.chord_m < o.radius_m, "chord_m must be in (0, radius_m)",
          o.chord_m);
  require(std::isfinite(o.root_cutout_ratio) && o.root_cutout_ratio >= 0.0 && o.root_cutout_ratio < 0.5,
          "root_cutout_ratio must be in [0, 0.5)", o.root_cutout_ratio);
  require(std::isfinite(o.gear_ratio) && o.gear_ratio > 0.0 && o.gear_ratio < 20.0, "gear_ratio must be in (0, 20)",
          o.gear_ratio);
  require(std::isfinite(o.linear_twist_rad) && std::abs(o.linear_twist_rad) < 0.5, "linear_twist_rad must be |.| < 0.5",
          o.linear_twist_rad);
  require(std::isfinite(o.delta3_rad) && o.delta3_rad >= 0.0 && o.delta3_rad <= 75.0 * kPi / 180.0,
          "delta3_rad must be in [0, 75 deg]", o.delta3_rad);
  require(std::isfinite(o.lift_slope_per_rad) && o.lift_slope_per_rad > 0.0 && o.lift_slope_per_rad < 10.0,
          "lift_slope_per_rad must be in (0, 10)", o.lift_slope_per_rad);
  require(std::isfinite(o.profile_drag_delta0) && o.profile_drag_delta0 >= 0.0 && o.profile_drag_delta0 < 0.2,
          "profile_drag_delta0 must be in [0, 0.2)", o.profile_drag_delta0);
  require(std::isfinite(o.profile_drag_delta2) && o.profile_drag_delta2 >= 0.0 && o.profile_drag_delta2 < 1000.0,
          "profile_drag_delta2 must be in [0, 1000)", o.profile_drag_delta2);
  require(o.hub_position_body_m.allFinite(), "hub_position_body_m must be finite", o.hub_position_body_m.norm());
  require(o.thrust_axis_body.allFinite() && o.thrust_axis_body.norm() > 1e-9, "thrust_axis_body must be a finite non-zero vector",
          o.thrust_axis_body.norm());
  require(std::isfinite(o.inflow_floor) && o.inflow_floor > 0.0 && o.inflow_floor < 0.1, "inflow_floor must be in (0, 0.1)",
          o.inflow_floor);
  TailRotorModel m;
  m.options = o;
  m.options.thrust_axis_body.normalize();
  m.solidity = o.n_blades * o.chord_m / (kPi * o.radius_m);
  m.K = std::tan(o.delta3_rad);
  m.x0 = o.root_cutout_ratio;
  m.e1 = 1.0 - m.x0;
  m.e2 = 1.0 - m.x0 * m.x0;
  m.e3 = 1.0 - m.x0 * m.x0 * m.x0;
  m.e4 = 1.0 - m.x0 * m.x0 * m.x0 * m.x0;
  return m;
}

TailRotorOutputs tail_rotor_loads(const TailRotorModel& m, const TailRotorInputs& in, const TailRotorState& st) {
  const TailRotorOptions& o = m.options;
  const double omega = o.gear_ratio * in.main_rotor_omega_rad_s, omega_R = omega * o.radius_m;
  const Disc d = disc_flow(m, in.air_velocity_at_hub_body_m_s, omega_R);
  TailRotorOutputs out;
  out.mu = d.mu;
  out.lambda_c = d.lambda_c;
  out.lambda = d.lambda_c + st.lambda0;
  const BladeElementResult be = blade_element(m, in.collective_rad, d.mu, out.lambda);
  const double a = o.lift_slope_per_rad;
  out.thrust_coefficient = 0.5 * m.solidity * a * be.t;
  const double delta = o.profile_drag_delta0 + o.profile_drag_delta2 * out.thrust_coefficient * out.thrust_coefficient;
  out.torque_coefficient = 0.5 * m.solidity * (a * be.qi + delta * (m.e4 + d.mu * d.mu * m.e2) / 4.0);
  const double disc = in.density_kg_m3 * kPi * o.radius_m * o.radius_m * omega_R * omega_R;
  out.thrust_N = out.thrust_coefficient * disc;
  out.torque_N_m = out.torque_coefficient * disc * o.radius_m;
  out.power_W = out.torque_N_m * omega;
  out.beta1c_rad = be.b1c;
  out.beta1s_rad = be.b1s;
  const Eigen::Vector3d& z = o.thrust_axis_body;
  out.on_body.force_N = out.thrust_N * z;
  const double spin = o.rotates_about_thrust_axis ? 1.0 : -1.0;
  out.on_body.moment_N_m = o.hub_position_body_m.cross(out.on_body.force_N) - spin * out.torque_N_m * z;
  return out;
}

TailRotorOutputs tail_rotor_step(const TailRotorModel& m, const TailRotorInputs& in, double dt_s, TailRotorState& st) {
  if (!(std::isfinite(dt_s) && dt_s > 0.0)) throw InputError("tail rotor: dt_s must be finite and > 0");
  const TailRotorOutputs out = tail_rotor_loads(m, in, st);
  const TailRotorOptions& o = m.options;
  const double omega = o.gear_ratio * in.main_rotor_omega_rad_s;
  // f(lambda0) = (C_T - 2 V_T lambda0) / M per unit psi; its slope s = -df/dlambda0 > 0 (C_T falls with lambda:
  // dt/dlambda = -e2/2 - K mu e2 dbeta1s/dlambda / 2 with beta1s = -K beta1c; and V_T grows with it).
  const double lam = out.lambda, vt = std::max(std::hypot(out.mu, lam), o.inflow_floor);
  const double f = (out.thrust_coefficient - 2.0 * vt * st.lambda0) / kApparentMass;
  const double K = m.K, e2 = m.e2;
  const double db1c_dlam = -8.0 * out.mu * (-e2 / 2.0) / (2.0 * m.e4 * (1.0 + K * K) + out.mu * out.mu * e2 * (3.0 * K * K - 1.0));
  const double dT_dlam = 0.5 * m.solidity * o.lift_slope_per_rad * (-e2 / 2.0 + K * out.mu * e2 * K * db1c_dlam / 2.0);
  const double dvt_dlam = std::hypot(out.mu, lam) > o.inflow_floor ? lam / vt : 0.0;
  const double s = -(dT_dlam - 2.0 * vt - 2.0 * st.lambda0 * dvt_dlam) / kApparentMass;
  const double h = omega * dt_s;  // the step in psi
  st.lambda0 += (s * h > 1e-12 ? (1.0 - std::exp(-s * h)) / s : h) * f;
  if (!std::isfinite(st.lambda0)) throw DivergenceError("tail rotor: non-finite induced inflow");
  return out;
}

}  // namespace rotorsim::aircraft
