// Boundary code (config layer): reading a fuselage mesh file with quads kept as quads into panel::SurfaceMesh, and
// writing OBJ. PLY is read by the strict reader of ply_file.hpp; any other format assimp knows by its extension
// (OBJ, STL, ...) by assimp. Throws located InputErrors.
#pragma once

#include "rotorsim/panel/mesh.hpp"

#include <string>
#include <vector>

namespace rotorsim::config {

// Reads a mesh file with assimp (RemoveComponent + JoinIdenticalVertices + ValidateDataStructure +
// FindDegenerates, never Triangulate), merges all its meshes and node transforms, welds coincident
// corners and applies `transform`. Polygons with more than four corners are fanned into triangles
// (counted in `*n_polygons_split`). Throws InputError naming the file for a missing or unreadable
// file, an unsupported format, a mesh without faces, or a non-finite coordinate.
panel::SurfaceMesh load_mesh(const std::string& path, const panel::MeshTransform& transform = {},
                      int* n_polygons_split = nullptr);

// Writes OBJ (vertices and 1-based faces) with optional comment lines at the top.
void write_obj(const panel::SurfaceMesh& mesh, const std::string& path, const std::vector<std::string>& comments = {});

}  // namespace rotorsim::config
