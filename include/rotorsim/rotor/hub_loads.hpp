// Hub loads of the main rotor and multi-blade coordinates (paper eqs 48-50, 79, 81-82).
//
// Frames as in rotor_frames.hpp. Loads are those the blades exert ON the hub. The non-rotating O frame
// is the true one (x_O aft, z_O up the shaft); for a clockwise rotor the caller mirrors back first.
#pragma once

#include <Eigen/Core>

#include <span>

namespace rotorsim::rotor {

// Blade-root moment from the root curvatures, paper eq 79, in A_i (x_A outward, y_A towards the leading
// edge, z_A up; flap w_F along z_A, lag w_L along -y_A = lag back, torsion nose-up about x_A):
//   M^A = ( GJ theta_T'(eR),  -EI_F w_F''(eR),  -EI_L w_L''(eR) ).
// The printed eq 79 shows theta and w where their span derivatives are meant (a moment is stiffness x
// curvature). Signs from the cantilever: an upward tip load F at arm L bends the root by EI w'' = F L and
// its moment about the root, passed to the hub, is r x F = (0, -F L, 0).
// The elastic part only: the blade's structural damping passes a moment to the hub as well, which the complete
// eq 79 of blade_moments.hpp (blade_moments_from_curvature) adds.
Eigen::Vector3d root_moment_from_stiffness_A(double GJ_N_m2, double dtheta_dr_per_m, double EI_flap_N_m2,
                                             double d2w_flap_dr2_per_m, double EI_lag_N_m2,
                                             double d2w_lag_dr2_per_m);

// Rotor loads on the body about the CG, paper eqs 81-82: F_body = Gamma^-1 F_O and
// M_cg = Gamma^-1 M_hub_O + p_hub x F_body, with Gamma = R_O_from_body (eq 56) and p_hub the hub position
// from the CG in body axes (the paper's [-x_cg, 0, -h_r]: x_cg > 0 for a CG forward of the hub, h_r > 0 hub
// above the fuselage reference line; any position is allowed here).
struct BodyLoads {
  Eigen::Vector3d force_N;
  Eigen::Vector3d moment_about_cg_N_m;
};
BodyLoads rotor_loads_on_body(const Eigen::Matrix3d& R_O_from_body, const Eigen::Vector3d& p_hub_from_cg_body_m,
                              const Eigen::Vector3d& force_on_hub_O_N,
                              const Eigen::Vector3d& moment_on_hub_about_hub_O_N_m);

// Thrust along the shaft (up), the shaft torque the engine must supply (positive when the rotor absorbs
// power) and that power, from the loads on the hub in O. `turns_about_plus_z_O` is true for an
// anticlockwise rotor (seen from above), whose rotation is +z_O; false for a clockwise one.
struct RotorPerformance {
  double thrust_N;
  double torque_N_m;
  double power_W;
};
RotorPerformance rotor_performance(const Eigen::Vector3d& force_on_hub_O_N,
                                   const Eigen::Vector3d& moment_on_hub_about_hub_O_N_m, double omega_rad_s,
                                   bool turns_about_plus_z_O);

// Multi-blade coordinates of a per-blade quantity x_i at azimuths psi_i, paper eqs 48-50 and the
// differential (reactionless) coordinate of an even blade count:
//   x0 = (1/N) sum x_i,  x1c = (2/N) sum x_i cos psi_i,  x1s = (2/N) sum x_i sin psi_i,
//   xd = (1/N) sum x_i (-1)^i (0 for an odd N). Blade i = 0..N-1. Allocates nothing.
struct MultiBlade {
  double collective, cos1, sin1, differential;
};
MultiBlade multiblade(std::span<const double> per_blade, std::span<const double> azimuth_rad);

}  // namespace rotorsim::rotor
