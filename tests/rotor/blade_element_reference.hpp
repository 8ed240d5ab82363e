// The blade-element picture of a hover element, written from the theory, not from the rotor code: the
// reference of the hover thrust and torque tests (section-loads stage and the assembled step).
#pragma once

#include <cmath>

namespace rotorsim::rotor::reference {

// Per unit span, a blade element at x = r/R in hover with uniform inflow ratio lambda (air moving down
// through the disc at lambda Omega R) and pitch theta: U_T = Omega r, U_P = lambda Omega R,
// phi = atan(U_P / U_T), alpha = theta - phi, lift L = q c 2 pi sin(alpha) normal to the air (the flat
// plate, cd = 0). Its vertical part L cos(phi) is the thrust per span; its in-plane part L sin(phi) (the
// induced drag, against the rotation) gives the torque r dD.
struct ElementHoverLoads {
  double thrust_N_per_m;
  double drag_N_per_m;
};
inline ElementHoverLoads hover_element_loads(double x, double theta_rad, double lambda, double rho_kg_m3,
                                             double chord_m, double omega_R_m_s) {
  const double ut = x * omega_R_m_s, up = lambda * omega_R_m_s;
  const double phi = std::atan2(up, ut);
  const double q = 0.5 * rho_kg_m3 * (ut * ut + up * up);
  const double lift = q * chord_m * 2.0 * M_PI * std::sin(theta_rad - phi);
  return {lift * std::cos(phi), lift * std::sin(phi)};
}

}  // namespace rotorsim::rotor::reference
