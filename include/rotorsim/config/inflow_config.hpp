// The `inflow:` section of the aircraft file: Peters–He truncation (preset or M, P), Zhao–Prasad wake
// distortion on/off, wake-curvature gain K_Re and its speed schedule, distortion time constants.
#pragma once

#include "rotorsim/config/config_node.hpp"

#include <optional>
#include <vector>

namespace rotorsim::config {

struct InflowConfig {
  int max_harmonic = 8;  // M
  int max_power = 10;    // P
  bool wake_distortion = true;
  std::optional<double> curvature_gain_constant;  // K_Re if constant
  std::vector<double> curvature_gain_airspeed_m_s;  // else K_Re linear in airspeed over this schedule
  std::vector<double> curvature_gain_values;
  double tau_x_coefficient = 0.0;  // tau_X = c / V, units of 1/Omega
  double tau_s_coefficient = 0.0;  // tau_S = c / V_T
  double tau_r_coefficient = 0.0;  // tau_R = c / V_T
  double curvature_denominator_min = 1e-3;
  double skew_refresh_tolerance = 1e-3;
  double mass_flow_floor = 1e-6;
};

// Parses an `inflow:` map; errors are located InputErrors.
InflowConfig parse_inflow(const ConfigNode& section);

}  // namespace rotorsim::config
