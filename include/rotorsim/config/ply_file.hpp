// Boundary code (config layer): the PLY reader of the fuselage mesh files. assimp 5.2.5's PLY importer crashed
// (SEGV inside libassimp) and read forever on damaged headers found by tests/fuzz, so PLY is read here, strictly:
// every header line is one of the format's own, every body value is where the header says, and every refusal is an
// InputError naming the file, the header line or body line (ASCII) or byte offset (binary), and what was expected.
// Supported: `format ascii 1.0`, `binary_little_endian 1.0`, `binary_big_endian 1.0`; an element `vertex` with
// float properties x, y, z and an element `face` with a list property `vertex_indices` (or `vertex_index`); any
// other element or property is read and skipped.
#pragma once

#include <Eigen/Core>

#include <string>
#include <string_view>
#include <vector>

namespace rotorsim::config {

// The polygons of a PLY file as written: face f has corners corner[offset[f] .. offset[f + 1]) (0-based vertex
// indices, each checked < vertices.size()). Coordinates in the file's own units (load_mesh scales them).
struct PlyPolygons {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<int> offset{0};
  std::vector<int> corner;
  int n_faces() const { return static_cast<int>(offset.size()) - 1; }
};

// True when `bytes` starts with the PLY magic line ("ply" then a line end), which is how assimp recognised one
// whatever its file name; load_mesh routes such files (and *.ply names) here.
bool looks_like_ply(std::string_view bytes);

// Parses a whole PLY file held in `bytes`; `path` only names it in messages. Throws InputError.
PlyPolygons parse_ply(std::string_view bytes, const std::string& path);

}  // namespace rotorsim::config
