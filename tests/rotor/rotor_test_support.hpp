// Shared set-ups of the assembled-rotor tests: the Bo105-like elastic rotor (config/blades/bo105.yaml, an
// estimate, docs/validation/blade.md) as tests/rotor/test_rotor_step.cpp builds it (4 blades, 20 equal-annuli
// elements from 0.2 R, 6 modes per DOF, flat-plate aerofoil under full L-B, Peters-He 33 states; but with the rotor's
// default L-B options, the shed-wake lags off, where test_rotor_step.cpp keeps them on), the wind-tunnel
// air of BRIEF_S3 and a revolution's frame count.
#pragma once

#include "bo105_rotor.hpp"

#include "rotorsim/aero/airfoil_library.hpp"
#include "rotorsim/config/blade_config.hpp"
#include "rotorsim/math/units.hpp"
#include "rotorsim/rotor/rotor_model.hpp"

#include <cmath>
#include <string>

namespace rotorsim::rotor::test {

// tests/support/bo105_rotor.hpp's rotor (33 Peters-He states, 6 modes per DOF) on the flat plate.
inline RotorOptions bo105_elastic_options() {
  RotorOptions o = rotorsim::test::bo105_rotor_options(4, 8);
  o.airfoil = aero::flat_plate_airfoil(aero::IndicialForm::Compressible);
  o.lb = RotorOptions{}.lb;  // the rotor's default: full L-B, shed-wake lags off (Peters-He carries the shed wake)
  o.speed_of_sound_m_s = 340.3;
  return o;
}

// The isolated rotor in a wind tunnel (BRIEF_S3): air in body axes V (-cos alpha_s, 0, -sin alpha_s) with
// V = mu Omega R / cos alpha_s, alpha_s < 0 tilted forward (the free stream then flows down through the disc).
inline Eigen::Vector3d tunnel_wind_body_m_s(const RotorOptions& o, double mu, double alpha_s_rad) {
  const double V = mu * o.omega_rad_s * o.radius_m / std::cos(alpha_s_rad);
  return V * Eigen::Vector3d(-std::cos(alpha_s_rad), 0.0, -std::sin(alpha_s_rad));
}

inline int frames_per_revolution(const RotorOptions& o) {
  return static_cast<int>(std::lround(2.0 * math::kPi / (o.omega_rad_s * o.dt_s)));
}

}  // namespace rotorsim::rotor::test
