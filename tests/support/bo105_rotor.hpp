// The Bo105 rotor of the rotor-step tests and benchmark (tests/rotor/test_rotor_step.cpp "Bo105BladesInHover",
// bench/bench_rotor_step.cpp), written once for the tests that need the whole rotor: the elastic blade of
// config/blades/bo105.yaml (an estimate, docs/validation/blade.md) at its own radius, root offset and rotor
// speed, cut-out 0.2 R, 4 blades x 20 elements, Peters-He inflow with the named state preset, NACA 0012 through
// full Leishman-Beddoes (shed-wake lag off: Peters-He carries the shed wake, docs/rotor.md).
#pragma once

#include "rotorsim/config/blade_config.hpp"
#include "rotorsim/config/lb_parameters_file.hpp"
#include "rotorsim/math/units.hpp"
#include "rotorsim/rotor/rotor_model.hpp"

#include <array>
#include <string>

namespace rotorsim::test {

// A file of the source tree. Not inlined: gcc 12 at -O3 reports a false -Warray-bounds in the inlined
// std::string(literal) + literal of libstdc++ (gcc bug 105651) when this header is inlined into some test files.
[[gnu::noinline]] inline std::string bo105_source_file(const char* relative) {
  return std::string(ROTORSIM_SOURCE_DIR) + relative;
}

// The Bo105-like elastic blade of config/blades/bo105.yaml on a rotor: its description (solved at set-up), radius,
// root offset and rotor speed, the aerodynamic blade from 0.2 R.
inline void use_bo105_blade(rotor::RotorOptions& o) {
  o.blade_description =
      config::load_blade_file(bo105_source_file("/config/blades/bo105.yaml")).description;
  o.radius_m = o.blade_description->radius_m;
  o.root_offset_m = o.blade_description->root_offset_m;
  o.root_cutout_m = 0.2 * o.radius_m;
  o.omega_rad_s = o.blade_description->omega_rad_s;
}

// Peters-He with the highest harmonic M and radial power P (inflow/state_set.hpp: (4, 8) is the paper's 33-state
// reference, (2, 3) has 6 states, (1, 2) 3), or M < 0 for the prescribed uniform inflow (ratio 0). modes: per DOF
// (flap, lag, torsion).
inline rotor::RotorOptions bo105_rotor_options(int max_harmonic, int max_power, std::array<int, 3> modes = {6, 6, 6}) {
  rotor::RotorOptions o;
  use_bo105_blade(o);
  o.n_blades = 4;
  o.n_elements = 20;
  o.chord_m = 0.27;
  o.modes_per_dof = modes;
  o.airfoil = config::load_airfoil(bo105_source_file("/config/airfoils/naca0012_lb.yaml"));
  o.lb = {aero::LbMode::Full, false};
  if (max_harmonic >= 0) {
    o.inflow = rotor::InflowChoice::PetersHe;
    o.peters_he.max_harmonic = max_harmonic;
    o.peters_he.max_power = max_power;
  } else {
    o.inflow = rotor::InflowChoice::PrescribedUniform;
  }
  return o;
}

// Collective and longitudinal cyclic (deg) with the wind and a body in motion (body axes; m/s, rad/s): the frame-path
// tests' inputs.
inline rotor::RotorInputs moving_body_inputs(double theta0_deg, double theta1s_deg, const Eigen::Vector3d& wind_body_m_s,
                                      const Eigen::Vector3d& uvw_body_m_s, const Eigen::Vector3d& pqr_body_rad_s) {
  rotor::RotorInputs in;
  in.theta0_rad = math::deg_to_rad(theta0_deg);
  in.theta1s_rad = math::deg_to_rad(theta1s_deg);
  in.wind_body_m_s = wind_body_m_s;
  in.body.uvw_body_m_s = uvw_body_m_s;
  in.body.pqr_body_rad_s = pqr_body_rad_s;
  return in;
}

}  // namespace rotorsim::test
