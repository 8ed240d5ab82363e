// One flat constant-strength source panel (triangle or quadrilateral) in its own frame: centroid,
// outward normal, in-plane axes, projected corner coordinates, area and second moments (paper §2.3,
// eqs 10-11; panel_method.md §1, §3). Built once at set-up from the corner positions.
#pragma once

#include <Eigen/Core>

#include <array>

namespace rotorsim::panel {

struct Panel {
  int n_vertices = 0;                 // 3 or 4 after dropping zero-length edges
  Eigen::Vector3d centroid;           // area centroid of the projected polygon (collocation point)
  Eigen::Vector3d normal;             // unit, right-hand rule over the corner order (outward on a closed body)
  Eigen::Vector3d e1, e2;             // in-plane unit axes; (e1, e2, normal) is right-handed
  std::array<Eigen::Vector2d, 4> xy;  // corners in (e1, e2) about the centroid, counter-clockwise
  std::array<double, 4> edge_length;  // d_k, edge k from corner k to corner k+1
  std::array<double, 4> edge_cos;     // (x_{k+1} - x_k) / d_k
  std::array<double, 4> edge_sin;     // (y_{k+1} - y_k) / d_k
  double area = 0.0;
  double diameter = 0.0;              // largest corner-to-corner distance (far-field switching scale)
  double Ixx = 0.0, Ixy = 0.0, Iyy = 0.0;  // second moments of area about the centroid, panel axes
  double warp = 0.0;                  // largest corner distance from the panel plane / diameter
};

// Builds a panel from 3 or 4 corners in the order that makes the right-hand-rule normal outward.
// A quad's normal is the normalised cross product of its diagonals; its corners are projected on the
// plane through their mean with that normal (the warp records how far they were). Corners closer than
// 1e-12 x diameter to the previous one are merged, so a quad with a repeated corner becomes a triangle.
// Throws std::invalid_argument for fewer than three distinct corners or zero area.
Panel make_panel(const Eigen::Vector3d* corners, int n_corners);

// Warp of a quad (largest distance of a corner from the mean plane, divided by the diameter), 0 for a
// triangle. Used by the mesh checks before deciding to split.
double quad_warp(const Eigen::Vector3d* corners, int n_corners);

}  // namespace rotorsim::panel
