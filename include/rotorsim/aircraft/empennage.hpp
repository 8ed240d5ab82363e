// Empennage (issue 15 item 3): the horizontal stabiliser and the fin as lifting surfaces with lift and drag
// against their local incidence, the local flow including the body rates and, where the skewed main-rotor
// wake reaches them, the wake's downwash.
//
// A surface has a normal n in body axes (the horizontal stabiliser z, the fin y) and works in the plane of x
// and n (the spanwise flow is left out: independence principle). With u the surface's velocity relative to the
// air (body axes: uvw + omega x r - wind - wake), alpha = atan2(u.n, u.x) (the tailplane moving down, the fin
// moving to starboard: alpha > 0), the effective incidence alpha_e = alpha + incidence (a positive incidence turns
// the leading edge towards -n: up for the tailplane, to port for the fin), the dynamic pressure q = rho |u_xn|^2 / 2
// and, with e_u = cos(alpha) x + sin(alpha) n along u and e_L = sin(alpha) x - cos(alpha) n normal to it,
//   F = q S (C_L(alpha_e) e_L - C_D(alpha_e) e_u),   M = r x F   (about the CG).
// Coefficients [E] (no Bo105 tail-surface tables are public; the lift slopes are Helisim's [H]):
//   |alpha_e| <= alpha_stall:  C_L = a alpha_e;  beyond:  C_L = a alpha_stall sin(2 alpha_e) / sin(2 alpha_stall)
//   (continuous at the stall angle, zero at 90 deg, the flat plate's shape);
//   C_D = cd0 + cd_90 sin^2(alpha_e) (the flat plate's cross-flow drag at 90 deg, cd0 at zero incidence).
// Main-rotor wake [E]: a surface is inside the wake when the skewed wake column of the disc (panel module's
// wake_covers_point, the same model as the fuselage's wake onset) contains its reference point; it then sees
// the extra downwash k_w w along the shaft, w the rotor's mean induced velocity (lambda_m Omega R), with k_w = 2 by
// default (the far wake of momentum theory; the surfaces lie about one radius below and behind the disc, where
// the contraction is mostly complete). At high speed the skew carries the column clear of the tail and only the
// free stream remains; near hover the tailplane sits in the wake. The column's edge is not a step: the downwash is
// scaled by a smoothstep 3s^2 - 2s^3 of s = (d + h) / 2h across a shear layer of half width h = 0.25 m [E] (about
// 0.05 R: of the order of the tip vortices' cores and the shear layer's spread a radius downstream), d the point's
// inset from the edge (panel::wake_edge_inset_m). A step made the trim's residual jump where a surface crossed the
// edge (docs/trim_cli.md: at mu = 0.24 the tailplane load flipped from +230 N to -165 N for 0.25 deg of pitch).
#pragma once

#include "rotorsim/aircraft/rigid_body.hpp"
#include "rotorsim/panel/rotor_plane_operator.hpp"

#include <Eigen/Core>

namespace rotorsim::aircraft {

struct LiftingSurfaceOptions {
  double area_m2 = 0.8;
  double lift_slope_per_rad = 3.262;
  double incidence_rad = 0.0;
  Eigen::Vector3d position_body_m = Eigen::Vector3d::Zero();  // reference point (quarter chord), from the CG
  Eigen::Vector3d normal_body = Eigen::Vector3d::UnitZ();     // z: horizontal stabiliser, y: fin (normalised)
  double stall_angle_rad = 0.26;   // [E] 15 deg
  double cd0 = 0.01;               // [E] a smooth symmetric section
  double cd_90 = 1.2;              // [E] flat plate normal to the flow (Hoerner)
  double wake_factor = 2.0;        // [E] k_w, see the top of the file
  double wake_edge_half_width_m = 0.25;  // [E] the column's edge as a shear layer of this half width (see the top)
};

struct LiftingSurfaceModel {
  LiftingSurfaceOptions options;
  Eigen::Vector3d x_body = Eigen::Vector3d::UnitX();  // chordwise reference, orthogonal to the normal
};
LiftingSurfaceModel make_lifting_surface(const LiftingSurfaceOptions& options);  // InputError naming the option

// The main rotor's wake as the empennage sees it this frame.
struct RotorWakeAtTail {
  const panel::RotorDiscGrid* disc = nullptr;  // the main-rotor disc (hub, shaft tilt, radius); null: no wake
  double mean_induced_m_s = 0.0;               // w = lambda_m Omega R, down the shaft
  double skew_rad = 0.0;                       // chi of the wake column
};

struct SurfaceLoads {
  BodyForces on_body;
  double alpha_effective_rad = 0.0;
  double dynamic_pressure_Pa = 0.0;
  bool in_wake = false;        // any part of the wake's downwash acts (wake_fraction > 0)
  double wake_fraction = 0.0;  // 0 outside the column, 1 inside it, a smooth step across its edge
};

// The share of the wake's downwash at a point inset_m inside the column's edge (negative outside): the smoothstep
// 3s^2 - 2s^3 of s = (inset + h) / 2h across the shear layer of half width h (see the top); 0 outside, 1 inside.
double wake_edge_fraction(double inset_m, double half_width_m);

SurfaceLoads lifting_surface_loads(const LiftingSurfaceModel& m, const RigidBodyState& body,
                                   const Eigen::Vector3d& wind_body_m_s, const RotorWakeAtTail& wake,
                                   double density_kg_m3);

}  // namespace rotorsim::aircraft
