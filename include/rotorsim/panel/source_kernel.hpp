// Potential and velocity induced by a unit-strength (sigma = 1) constant source panel (Hess & Smith;
// Katz & Plotkin ch. 10; panel_method.md §2-§3), paper eqs 11-12:
//   phi(P) = -(1/4pi) int_S dS/|P-Q|,   v = grad phi = (1/4pi) int_S (P-Q)/|P-Q|^3 dS.
// Near field: exact closed form (edge logarithms for the in-plane components, the solid angle of the
// panel for the normal one, Van Oosterom-Strackee triangles from the centroid). Far field, for
// |P - centroid| > far_field_factor x diameter: monopole + quadrupole about the area centroid; at the
// default factor 5 the relative error of that expansion is below 2e-5 (panel_method.md §3 table), which
// is also the bound on the jump at the switch.
// Limits: in the panel plane (|z| <= 1e-12 diameter) the normal velocity is +1/2 inside the panel (the
// "+" side, i.e. the side the normal points to), 1/4 on an edge, 0 outside; an edge's logarithm is
// dropped on the edge itself, where it is singular (the in-plane velocity is then finite but not a limit).
#pragma once

#include "rotorsim/panel/panel_geometry.hpp"

#include <Eigen/Core>

#include <limits>

namespace rotorsim::panel {

inline constexpr double kDefaultFarFieldFactor = 5.0;

struct KernelOptions {
  double far_field_factor = kDefaultFarFieldFactor;  // +inf: always exact
  static KernelOptions exact() { return {std::numeric_limits<double>::infinity()}; }
};

// Velocity per unit source strength at P (global axes).
Eigen::Vector3d source_velocity(const Panel& panel, const Eigen::Vector3d& P,
                                const KernelOptions& options = {});
// Potential per unit source strength at P.
double source_potential(const Panel& panel, const Eigen::Vector3d& P, const KernelOptions& options = {});

// The exact and the far-field forms separately (tests, documentation of the switch).
void source_exact(const Panel& panel, const Eigen::Vector3d& P, Eigen::Vector3d* velocity, double* potential);
void source_far_field(const Panel& panel, const Eigen::Vector3d& P, Eigen::Vector3d* velocity,
                      double* potential);

}  // namespace rotorsim::panel
