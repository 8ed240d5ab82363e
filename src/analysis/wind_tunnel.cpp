// The wind-tunnel rotor (analysis/wind_tunnel.hpp).
#include "rotorsim/analysis/wind_tunnel.hpp"

#include "rotorsim/core/errors.hpp"
#include "rotorsim/math/units.hpp"

#include <cmath>
#include <sstream>
#include <string>

namespace rotorsim::analysis {
namespace {

std::string number(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

void require(bool ok, const std::string& field, double value, const std::string& range) {
  if (!ok) throw InputError("wind tunnel: " + field + ": expected " + range + ", got " + number(value));
}

}  // namespace

void check_condition(const WindTunnelCondition& c) {
  require(std::isfinite(c.speed_m_s) && c.speed_m_s >= 0.0, "speed_m_s", c.speed_m_s, "a finite speed >= 0 m/s");
  require(std::isfinite(c.shaft_alpha_rad) && std::abs(c.shaft_alpha_rad) < 0.5 * math::kPi, "shaft_alpha_rad",
          c.shaft_alpha_rad, "a finite angle with |alpha_s| < 90 deg (rad)");
}

rotor::RotorInputs wind_tunnel_inputs(const WindTunnelCondition& c, const RotorControls& controls) {
  check_condition(c);
  require(std::isfinite(controls.theta0_rad), "theta0_rad", controls.theta0_rad, "a finite angle");
  require(std::isfinite(controls.theta1c_rad), "theta1c_rad", controls.theta1c_rad, "a finite angle");
  require(std::isfinite(controls.theta1s_rad), "theta1s_rad", controls.theta1s_rad, "a finite angle");
  rotor::RotorInputs in;  // BodyMotion zero: the body at rest
  in.theta0_rad = controls.theta0_rad;
  in.theta1c_rad = controls.theta1c_rad;
  in.theta1s_rad = controls.theta1s_rad;
  // The air moves aft past the body (-x) and, for alpha_s < 0, down (+z): BRIEF_S3's convention.
  in.wind_body_m_s = c.speed_m_s * Eigen::Vector3d(-std::cos(c.shaft_alpha_rad), 0.0, -std::sin(c.shaft_alpha_rad));
  return in;
}

double advance_ratio(const rotor::RotorModel& model, const WindTunnelCondition& c) {
  check_condition(c);
  return c.speed_m_s * std::cos(c.shaft_alpha_rad) / (model.options().omega_rad_s * model.options().radius_m);
}

double freestream_inflow_ratio(const rotor::RotorModel& model, const WindTunnelCondition& c) {
  check_condition(c);
  return -c.speed_m_s * std::sin(c.shaft_alpha_rad) / (model.options().omega_rad_s * model.options().radius_m);
}

WindTunnelCondition condition_for_advance_ratio(const rotor::RotorModel& model, double mu, double shaft_alpha_rad) {
  require(std::isfinite(mu) && mu >= 0.0, "advance ratio mu", mu, "a finite mu >= 0");
  WindTunnelCondition c;
  c.shaft_alpha_rad = shaft_alpha_rad;
  check_condition(c);
  c.speed_m_s = mu * model.options().omega_rad_s * model.options().radius_m / std::cos(shaft_alpha_rad);
  return c;
}

rotor::RotorOptions wind_tunnel_options(rotor::RotorOptions options) {
  options.hub.hub_position_body_m.setZero();
  options.hub.shaft_tilt_forward_rad = 0.0;
  options.hub.psi_w_rad = 0.0;
  return options;
}

RotorControls controls_of(const rotor::RotorInputs& in) {
  return {in.theta0_rad, in.theta1c_rad, in.theta1s_rad};
}

}  // namespace rotorsim::analysis
