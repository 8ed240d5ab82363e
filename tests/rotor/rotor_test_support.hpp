// Shared set-ups of the assembled-rotor tests: the Bo105-like elastic rotor (config/blades/bo105.yaml, an
// estimate, docs/validation/blade.md) as tests/rotor/test_rotor_step.cpp builds it (4 blades, 20 equal-annuli
// elements from 0.2 R, 6 modes per DOF, flat-plate aerofoil under full L-B, Peters-He 33 states; but with the rotor's
// default L-B options, the shed-wake lags off, where test_rotor_step.cpp keeps them on), the wind-tunnel
// air of BRIEF_S3 and a revolution's frame count.
#pragma once

#include "rotorsim/aero/airfoil_library.hpp"
#include "rotorsim/config/blade_config.hpp"
#include "rotorsim/math/units.hpp"
#include "rotorsim/rotor/rotor_model.hpp"

#include <cmath>
#include <string>

namespace rotorsim::rotor::test {

inline RotorOptions bo105_elastic_options() {
  RotorOptions o;
  o.n_blades = 4;
  o.blade_description = config::load_blade_file(std::string(ROTORSIM_SOURCE_DIR) + "/config/blades/bo105.yaml").description;
  o.radius_m = o.blade_description->radius_m;
  o.root_offset_m = o.blade_description->root_offset_m;
  o.root_cutout_m = 0.2 * o.radius_m;
  o.omega_rad_s = o.blade_description->omega_rad_s;
  o.chord_m = 0.27;
  o.n_elements = 20;
  o.modes_per_dof = {6, 6, 6};
  o.airfoil = aero::flat_plate_airfoil(aero::IndicialForm::Compressible);
  o.lb = RotorOptions{}.lb;  // the rotor's default: full L-B, shed-wake lags off (Peters-He carries the shed wake)
  o.inflow = InflowChoice::PetersHe;
  o.peters_he.max_harmonic = 4;  // 33 states (inflow/state_set.hpp presets)
  o.peters_he.max_power = 8;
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
