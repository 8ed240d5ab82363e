// Fuselage surface meshes: the polygon mesh value, the mesh->body transform, and the checks that turn
// faces into panels (degenerate faces, warped quads, open edges, normal orientation). Files are read
// and written by config/mesh_file.hpp.
#pragma once

#include "rotorsim/panel/panel_geometry.hpp"

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace rotorsim::panel {

// Polygonal surface: corner positions and faces (3 or 4 corner indices; 4th = -1 for a triangle).
struct SurfaceMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 4>> faces;
  std::size_t n_degenerate_faces_read = 0;  // faces with fewer than three corners met while reading
  int face_size(std::size_t f) const { return faces[f][3] < 0 ? 3 : 4; }
};

// p_body = translation_m + R * (scale * p_mesh), R = Rz(rz) Ry(ry) Rx(rx) as ACTIVE rotations of the
// mesh about the body x, then y, then z axes (angles in radians). Body axes: x forward, y starboard, z down.
struct MeshTransform {
  double scale = 1.0;
  Eigen::Vector3d rotation_rad = Eigen::Vector3d::Zero();
  Eigen::Vector3d translation_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation_matrix() const;
  Eigen::Vector3d apply(const Eigen::Vector3d& p_mesh) const;
};

struct MeshCheckOptions {
  double warp_split_threshold = 0.02;  // quads warped more than this (warp / diameter) become two triangles
  double degenerate_area_fraction = 1e-10;  // faces with area below this x (bounding-box diagonal)^2 are dropped
};

// What the checks found and did; `messages()` gives the lines the CLI prints.
struct MeshReport {
  std::size_t n_faces_in = 0;
  std::size_t n_degenerate_dropped = 0;
  std::size_t n_warped_split = 0;       // quads split in two triangles
  double max_warp = 0.0;                 // before splitting
  std::size_t n_open_edges = 0;          // edges used by one face only (the body should be closed)
  std::size_t n_nonmanifold_edges = 0;   // edges used by more than two faces
  std::size_t n_faces_reoriented = 0;    // flipped to agree with their neighbours
  std::size_t n_components = 0;
  std::size_t n_components_inverted = 0; // whole components turned outward by the signed-volume test
  double enclosed_volume = 0.0;          // after orientation (divergence theorem, m^3)
  std::size_t n_panels = 0;
  std::vector<std::string> messages() const;
};

// Checks the mesh and builds the panels: drops degenerate faces, splits warped quads along the shorter
// diagonal, makes the orientation consistent across shared edges and outward by the signed volume of
// each connected component, and counts open and non-manifold edges. `mesh` is updated in place.
std::vector<Panel> build_panels(SurfaceMesh& mesh, MeshReport* report, const MeshCheckOptions& options = {});

}  // namespace rotorsim::panel
