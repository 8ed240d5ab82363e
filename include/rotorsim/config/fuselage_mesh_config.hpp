// The `fuselage_mesh:` section of an aircraft file: the fuselage surface mesh for the panel method
// (src/panel, paper §2.3), its mesh->body transform, the source-strength method and the rotor-disc
// evaluation grid of the precomputed operator. Also usable alone (config/cases/*.yaml).
#pragma once

#include "rotorsim/config/config_node.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace rotorsim::config {

struct FuselageMeshConfig {
  std::string mesh_path;                     // resolved: relative paths are relative to the config file
  double scale = 1.0;                        // metres per mesh unit
  Eigen::Vector3d rotation_rad = Eigen::Vector3d::Zero();   // active rotations about body x, y, z (in that order)
  Eigen::Vector3d translation_m = Eigen::Vector3d::Zero();  // body axes, after scale and rotation
  std::string method = "direct";             // direct (paper eq. 8) | neumann (full solve)
  double warp_split_threshold = 0.02;        // quads warped more than this fraction of their size are split
  int n_radial = 20;                         // blade-element stations (used when no explicit list is given)
  std::vector<double> radial_stations_r_over_R;  // optional explicit stations, increasing in (0, 1]
  int n_azimuth = 72;
  int n_skew = 19;                           // wake-skew table entries over [0, 90 deg]
};

// Parses and checks the section (the mesh file must exist). Errors are located InputErrors.
FuselageMeshConfig parse_fuselage_mesh(const ConfigNode& section);

// Radial stations in metres: the explicit list times R, else the midpoints of n_radial equal annuli
// between the root cut-out and the tip.
std::vector<double> fuselage_grid_radial_stations_m(const FuselageMeshConfig& c, double radius_m,
                                                    double root_cutout_m);

}  // namespace rotorsim::config

namespace rotorsim::config {

// The `rotor_plane_case:` section of a panel case file (config/cases/robin.yaml): paper §3.1 set-up.
struct RotorPlaneCaseConfig {
  double free_stream_m_s;
  double fuselage_incidence_rad;
  double tip_path_plane_incidence_rad;
  double rotor_radius_m;
  Eigen::Vector3d hub_position_over_R;  // paper frame (X aft, Y starboard, Z up) in units of R
  double root_m;
  std::vector<std::string> methods;     // each direct | neumann
  int line_points;
};
RotorPlaneCaseConfig parse_rotor_plane_case(const ConfigNode& section);

}  // namespace rotorsim::config
