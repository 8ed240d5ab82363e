// The ROBIN body (NASA generic helicopter fuselage) from its corrected analytic definition (Hillier,
// Stock & Gharakhani 2021, set corrected_2021 of shared/reference/robin_coefficients.csv): superelliptic
// cross-sections with axial functions H, W, Z0, N, and a closed quad mesh of the fuselage and pylon joined.
// ROBIN axes: x aft from the nose (0 .. 2 body half-lengths), y starboard, z up; lengths in units of R.
#pragma once

#include "rotorsim/panel/mesh.hpp"

#include <Eigen/Core>

#include <optional>

namespace rotorsim::panel {

struct RobinSection {
  double H, W, Z0, N;  // height (z), width (y), camber line z, superellipse exponent
  // Inside-outside function |2y/W|^N + |2(z - Z0)/H|^N (1 on the surface).
  double shape(double y, double z) const;
};

RobinSection robin_fuselage_section(double x);              // x in [0, 2]
std::optional<RobinSection> robin_pylon_section(double x);  // x in [0.4, 1.018], else none

// Estimated rotor hub of the ROBIN model in ROBIN axes (units of R): x = 0.696, z = 0.322 (the station used
// in the ROBIN CFD literature; paper Fig. 1 puts the hub at X ~ 0.7 m with R = 1.014 m). An ESTIMATE:
// shared/reference/robin_reference.yaml lists the hub position as not found.
inline const Eigen::Vector3d kRobinHubEstimate{0.696, 0.0, 0.322};

struct RobinMeshInfo {
  int n_axial = 0;    // intervals along x
  int n_around = 0;   // points per cross-section ring (even, mirror-symmetric about y = 0)
  std::size_t n_faces = 0;
};

// Closed, outward-oriented quad mesh of fuselage + pylon (the union's outline at every station, so the
// two are one surface), triangles at the nose and tail points; about `target_panels` faces (100..2500).
// Vertices in ROBIN axes times `scale` (metres per unit R). Exactly mirror-symmetric about y = 0.
SurfaceMesh make_robin_mesh(int target_panels, double scale, RobinMeshInfo* info = nullptr);

// The same mesh moved into body axes (x forward, y starboard, z down) with the ROBIN hub estimate
// placed at `hub_body_m` (used for the Bo105 stand-in, meshes/bo105_fuselage.obj).
SurfaceMesh robin_mesh_in_body_axes(const SurfaceMesh& robin_axes_mesh, double scale,
                                    const Eigen::Vector3d& hub_body_m);

}  // namespace rotorsim::panel
