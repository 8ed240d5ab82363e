// INTERIM, until src/analysis (the isolated-rotor march and trim, helper "trim") reaches main: the same names
// and signatures as include/rotorsim/analysis/{wind_tunnel,rotor_march}.hpp, so that cmd_rotor.cpp compiles
// against the real ones unchanged (it includes this file only when those headers are absent). A plain march:
// whole revolutions from the no-circulation start until the multi-blade flap and lag coordinates at the start
// of consecutive revolutions differ by less than the tolerance (after min_revolutions), then averages over
// averaging_revolutions more. No trim here (trim_rotor is not provided). Delete this file when analysis lands.
#pragma once

#include "rotorsim/math/units.hpp"
#include "rotorsim/rotor/rotor_model.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>

namespace rotorsim::analysis {

struct RotorControls {
  double theta0_rad = 0, theta1c_rad = 0, theta1s_rad = 0;
};
struct WindTunnelCondition {
  double speed_m_s = 0;
  double shaft_alpha_rad = 0;
};

// BRIEF_S3: wind_body = V (-cos alpha_s, 0, -sin alpha_s), body at rest, hub at the body origin, no tilt.
inline rotor::RotorInputs wind_tunnel_inputs(const WindTunnelCondition& c, const RotorControls& u) {
  rotor::RotorInputs in;
  in.theta0_rad = u.theta0_rad;
  in.theta1c_rad = u.theta1c_rad;
  in.theta1s_rad = u.theta1s_rad;
  in.wind_body_m_s = c.speed_m_s * Eigen::Vector3d(-std::cos(c.shaft_alpha_rad), 0.0, -std::sin(c.shaft_alpha_rad));
  return in;
}
inline double advance_ratio(const rotor::RotorModel& m, const WindTunnelCondition& c) {
  return c.speed_m_s * std::cos(c.shaft_alpha_rad) / (m.options().omega_rad_s * m.options().radius_m);
}
inline WindTunnelCondition condition_for_advance_ratio(const rotor::RotorModel& m, double mu, double shaft_alpha_rad) {
  return {mu * m.options().omega_rad_s * m.options().radius_m / std::cos(shaft_alpha_rad), shaft_alpha_rad};
}

struct MarchOptions {
  int min_revolutions = 4;
  int max_revolutions = 80;
  double periodicity_tolerance_rad = 1e-4;
  int averaging_revolutions = 2;
};
struct RevolutionAverages {
  Eigen::Vector3d force_on_hub_O_N = Eigen::Vector3d::Zero(), moment_on_hub_O_N_m = Eigen::Vector3d::Zero();
  double thrust_N = 0, torque_N_m = 0, power_W = 0;
  double thrust_coefficient = 0, roll_moment_coefficient = 0, pitch_moment_coefficient = 0;
  rotor::MultiBlade flap{}, lag{};
  double lambda_mean = 0;
};
struct MarchResult {
  RevolutionAverages averages;
  int revolutions = 0;
  double periodicity_error_rad = 0;
  bool periodic = false;
};
class FrameObserver {
 public:
  virtual ~FrameObserver() = default;
  virtual void frame(double t_s, const rotor::RotorState&, const rotor::RotorWorkspace&, const rotor::RotorOutputs&) = 0;
};

// The frame hook of the interim march (the real march has none: there the rotor step does its own fuselage
// lookup): called before every rotor_step to fill ws.fuselage_induced_body_m_s.
struct PreStep {
  virtual ~PreStep() = default;
  virtual void before(const rotor::RotorModel&, const rotor::RotorInputs&, const rotor::RotorState&, rotor::RotorWorkspace&) = 0;
};
inline PreStep*& interim_pre_step() {
  static PreStep* p = nullptr;
  return p;
}

inline MarchResult march_to_periodic(const rotor::RotorModel& m, const rotor::RotorInputs& in, const MarchOptions& o,
                                     rotor::RotorState& st, rotor::RotorWorkspace& ws, FrameObserver* observer = nullptr) {
  const double W = m.options().omega_rad_s, dt = m.options().dt_s, R = m.options().radius_m;
  const int per_rev = std::max(1, static_cast<int>(std::lround(math::kTwoPi / (W * dt))));
  auto coords = [](const rotor::RotorOutputs& out) {
    return Eigen::Matrix<double, 8, 1>(out.flap.collective, out.flap.cos1, out.flap.sin1, out.flap.differential,
                                       out.lag.collective, out.lag.cos1, out.lag.sin1, out.lag.differential);
  };
  MarchResult r;
  double t = 0.0;
  Eigen::Matrix<double, 8, 1> previous = Eigen::Matrix<double, 8, 1>::Constant(1e30);
  auto step = [&]() {
    if (PreStep* p = interim_pre_step()) p->before(m, in, st, ws);
    const rotor::RotorOutputs out = rotor::rotor_step(m, in, dt, st, ws);
    t += dt;
    if (observer) observer->frame(t, st, ws, out);
    return out;
  };
  int rev = 0;
  for (; rev < o.max_revolutions; ++rev) {
    const rotor::RotorOutputs first = step();
    for (int n = 1; n < per_rev; ++n) step();
    const Eigen::Matrix<double, 8, 1> c = coords(first);
    r.periodicity_error_rad = (c - previous).cwiseAbs().maxCoeff();
    previous = c;
    if (rev + 1 >= o.min_revolutions && r.periodicity_error_rad < o.periodicity_tolerance_rad) {
      r.periodic = true;
      ++rev;
      break;
    }
  }
  RevolutionAverages& a = r.averages;
  const int n_avg = std::max(1, o.averaging_revolutions) * per_rev;
  double flap[4] = {0, 0, 0, 0}, lag[4] = {0, 0, 0, 0};
  for (int n = 0; n < n_avg; ++n) {
    const rotor::RotorOutputs out = step();
    a.force_on_hub_O_N += out.force_on_hub_O_N / n_avg;
    a.moment_on_hub_O_N_m += out.moment_on_hub_O_N_m / n_avg;
    a.thrust_N += out.performance.thrust_N / n_avg;
    a.torque_N_m += out.performance.torque_N_m / n_avg;
    a.power_W += out.performance.power_W / n_avg;
    a.lambda_mean += out.lambda_mean / n_avg;
    const double f[4] = {out.flap.collective, out.flap.cos1, out.flap.sin1, out.flap.differential};
    const double l[4] = {out.lag.collective, out.lag.cos1, out.lag.sin1, out.lag.differential};
    for (int k = 0; k < 4; ++k) {
      flap[k] += f[k] / n_avg;
      lag[k] += l[k] / n_avg;
    }
  }
  a.flap = {flap[0], flap[1], flap[2], flap[3]};
  a.lag = {lag[0], lag[1], lag[2], lag[3]};
  const double rho = m.options().density_kg_m3, area = math::kPi * R * R, tip2 = W * W * R * R;
  a.thrust_coefficient = a.thrust_N / (rho * area * tip2);
  a.roll_moment_coefficient = a.moment_on_hub_O_N_m.x() / (rho * area * tip2 * R);
  a.pitch_moment_coefficient = a.moment_on_hub_O_N_m.y() / (rho * area * tip2 * R);
  r.revolutions = rev + std::max(1, o.averaging_revolutions);
  return r;
}

}  // namespace rotorsim::analysis
