// The isolated-fuselage rotor-plane case of paper §3.1 (Figs 1-8): disc placement on the body, the
// free stream, and the normalised perturbations of eqs 51-53 in the paper's frame (X aft from the
// nose, Y starboard, Z up; ROBIN axes in metres). The computation itself runs in body axes
// (x forward, y starboard, z down): x = -X, y = Y, z = -Z.
#pragma once

#include "rotorsim/panel/rotor_plane_operator.hpp"

#include <Eigen/Core>

#include <vector>

namespace rotorsim::panel {

struct RotorPlaneCase {
  double free_stream_m_s = 28.65;
  double fuselage_incidence_rad = 0.0;        // alpha_f, nose up positive, against the free stream
  double tip_path_plane_incidence_rad = 0.0;  // alpha_s, nose up positive, against the free stream
  double rotor_radius_m = 1.0;
  Eigen::Vector3d hub_paper_m = Eigen::Vector3d::Zero();  // paper frame (X aft, Y starboard, Z up)
  double root_m = 0.0;                        // innermost grid annulus starts here
  int n_radial = 20, n_azimuth = 72;
};

// Disc tilt relative to the fuselage: alpha_s - alpha_f (the disc's normal leans forward when negative).
double disc_tilt_on_body_rad(const RotorPlaneCase& c);
// The operator grid of the case (stations at the midpoints of n_radial annuli from root_m to R).
RotorDiscGrid case_disc_grid(const RotorPlaneCase& c);
// Air velocity relative to the body, body axes: |V| (cos alpha_f, 0, sin alpha_f) in the paper frame.
Eigen::Vector3d case_v_air_body(const RotorPlaneCase& c);

struct NormalisedPerturbation {
  double X_m, Y_m, Z_m;     // paper frame
  double ubar, vbar, wbar;  // eqs 51-53
};
// Eqs 51-53 with u, w the paper-frame perturbation (X aft, Z up) and the disc tilt alpha_s - alpha_f on the
// body (eqs 51-53 are written with alpha_s against the wind axes; rotating u, w by alpha_f into them is the
// same as using alpha_s - alpha_f in the fuselage frame):
//   ubar = (u cos a - w sin a)/|V|,  vbar = v/|V|,  wbar = (w cos a + u sin a)/|V|.
NormalisedPerturbation normalise(const RotorPlaneCase& c, const Eigen::Vector3d& p_body_m,
                                 const Eigen::Vector3d& v_body_m_s);

// Points of a reference line on the tilted disc: along X at Y = at_m ('x'), or along Y at X = at_m ('y'),
// n points across the disc (body axes).
std::vector<Eigen::Vector3d> case_line_points(const RotorPlaneCase& c, char along, double at_m, int n);

}  // namespace rotorsim::panel
