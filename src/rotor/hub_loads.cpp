// Hub loads and multi-blade coordinates (hub_loads.hpp; paper eqs 48-50, 79, 81-82).
#include "rotorsim/rotor/hub_loads.hpp"

#include <Eigen/Geometry>

#include <cassert>
#include <cmath>

namespace rotorsim::rotor {

Eigen::Vector3d root_moment_from_stiffness_A(double GJ_N_m2, double dtheta_dr_per_m, double EI_flap_N_m2,
                                             double d2w_flap_dr2_per_m, double EI_lag_N_m2,
                                             double d2w_lag_dr2_per_m) {
  return {GJ_N_m2 * dtheta_dr_per_m, -EI_flap_N_m2 * d2w_flap_dr2_per_m, -EI_lag_N_m2 * d2w_lag_dr2_per_m};  // (79)
}

BodyLoads rotor_loads_on_body(const Eigen::Matrix3d& R_O_from_body, const Eigen::Vector3d& p_hub_from_cg_body_m,
                              const Eigen::Vector3d& force_on_hub_O_N,
                              const Eigen::Vector3d& moment_on_hub_about_hub_O_N_m) {
  const Eigen::Matrix3d R_body_from_O = R_O_from_body.transpose();  // Gamma^-1 (orthonormal)
  BodyLoads b;
  b.force_N = R_body_from_O * force_on_hub_O_N;                                                    // (81)
  b.moment_about_cg_N_m = R_body_from_O * moment_on_hub_about_hub_O_N_m + p_hub_from_cg_body_m.cross(b.force_N);  // (82)
  return b;
}

RotorPerformance rotor_performance(const Eigen::Vector3d& force_on_hub_O_N,
                                   const Eigen::Vector3d& moment_on_hub_about_hub_O_N_m, double omega_rad_s,
                                   bool turns_about_plus_z_O) {
  // The blades' drag pulls the hub against the rotation: the hub moment about the rotation axis is
  // negative for a rotor that absorbs power, and the engine supplies the opposite torque.
  const double spin = turns_about_plus_z_O ? 1.0 : -1.0;
  const double torque = -spin * moment_on_hub_about_hub_O_N_m.z();
  return {force_on_hub_O_N.z(), torque, torque * omega_rad_s};
}

MultiBlade multiblade(std::span<const double> x, std::span<const double> psi) {
  assert(x.size() == psi.size() && !x.empty());
  const double n = static_cast<double>(x.size());
  MultiBlade m{0.0, 0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < x.size(); ++i) {
    m.collective += x[i];                       // (48)
    m.cos1 += x[i] * std::cos(psi[i]);          // (49)
    m.sin1 += x[i] * std::sin(psi[i]);          // (50)
    m.differential += (i % 2 == 0 ? 1.0 : -1.0) * x[i];
  }
  m.collective /= n;
  m.cos1 *= 2.0 / n;
  m.sin1 *= 2.0 / n;
  m.differential = x.size() % 2 == 0 ? m.differential / n : 0.0;
  return m;
}

}  // namespace rotorsim::rotor
