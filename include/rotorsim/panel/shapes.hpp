// Analytic test bodies meshed in code (no files): a cube-sphere and a latitude-longitude ellipsoid,
// both closed, outward-oriented quad meshes (triangles at the ellipsoid's poles).
#pragma once

#include "rotorsim/panel/mesh.hpp"

namespace rotorsim::panel {

// Sphere of radius `radius_m` centred at the origin: each cube face split into n x n equal-angle quads
// (6 n^2 panels), vertices on the sphere.
SurfaceMesh make_cube_sphere(int n, double radius_m);

// Ellipsoid x^2/a^2 + y^2/b^2 + z^2/c^2 = 1 with its axis along x: n_axial intervals in the polar
// angle (cosine-spaced in x, i.e. uniform in the angle) and n_around (even) around; triangles at the poles.
SurfaceMesh make_ellipsoid(int n_axial, int n_around, double a_m, double b_m, double c_m);

}  // namespace rotorsim::panel
