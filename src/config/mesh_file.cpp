// Boundary code (config layer): fuselage mesh files read with assimp into panel::SurfaceMesh, and OBJ
// writing (see mesh_file.hpp).
#include "rotorsim/config/mesh_file.hpp"

#include "rotorsim/config/ply_file.hpp"
#include "rotorsim/config/text_file.hpp"
#include "rotorsim/core/errors.hpp"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <array>
#include <map>
#include <tuple>

namespace rotorsim::config {

using panel::MeshTransform;
using panel::SurfaceMesh;

namespace {

// Mesh files above this size are refused (a 20 000-panel binary PLY or STL is about 1 MB; the panel method's
// dense operator stops well before 256 MiB of mesh).
constexpr std::size_t kMaxMeshFileBytes = std::size_t{256} << 20;

// Turns polygons of file coordinates into the SurfaceMesh: each vertex transformed and welded (equal coordinates
// after the transform become one vertex), each face's repeated corners dropped (a face left with fewer than three
// is counted as degenerate), quads kept, larger polygons fanned into triangles from their first corner.
class MeshBuilder {
 public:
  MeshBuilder(const std::string& path, const MeshTransform& T) : path_(path), T_(T), R_(T.rotation_matrix()) {}

  // `vertex` (1-based) and `mesh` (empty for PLY) only name it in a refusal, formatted then.
  int add_vertex(const Eigen::Vector3d& p, std::size_t vertex, const char* mesh = "") {
    if (!p.allFinite())
      throw InputError(fmt::format("{}: vertex {}{}{}{}: expected finite coordinates, got ({}, {}, {})", path_, vertex,
                                   *mesh ? " of mesh '" : "", mesh, *mesh ? "'" : "", p.x(), p.y(), p.z()));
    const Eigen::Vector3d b = T_.translation_m + R_ * (T_.scale * p);
    const auto key = std::make_tuple(b.x(), b.y(), b.z());
    auto it = weld_.find(key);
    if (it == weld_.end()) {
      it = weld_.emplace(key, static_cast<int>(out.vertices.size())).first;
      out.vertices.push_back(b);
    }
    return it->second;
  }

  void add_face(const int* corners, int n) {
    corners_.clear();
    for (int k = 0; k < n; ++k) {
      bool repeated = false;
      for (int c : corners_) repeated = repeated || c == corners[k];
      if (!repeated) corners_.push_back(corners[k]);
    }
    const int m = static_cast<int>(corners_.size());
    if (m < 3) {
      ++out.n_degenerate_faces_read;
      return;
    }
    if (m <= 4) {
      std::array<int, 4> q{-1, -1, -1, -1};
      for (int k = 0; k < m; ++k) q[k] = corners_[k];
      out.faces.push_back(q);
      return;
    }
    for (int k = 1; k + 1 < m; ++k) out.faces.push_back({corners_[0], corners_[k], corners_[k + 1], -1});
    ++n_split;
  }

  SurfaceMesh out;
  int n_split = 0;

 private:
  const std::string& path_;
  const MeshTransform& T_;
  Eigen::Matrix3d R_;
  std::map<std::tuple<double, double, double>, int> weld_;
  std::vector<int> corners_;
};

void collect(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent, MeshBuilder& b) {
  const aiMatrix4x4 M = parent * node->mTransformation;
  for (unsigned im = 0; im < node->mNumMeshes; ++im) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[im]];
    std::vector<int> index(mesh->mNumVertices);
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D a = M * mesh->mVertices[v];
      index[v] = b.add_vertex({a.x, a.y, a.z}, v + 1u, mesh->mName.C_Str());
    }
    std::vector<int> corners;
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];  // FindDegenerates turns collapsed faces into lines and points
      corners.clear();
      for (unsigned k = 0; k < face.mNumIndices; ++k) corners.push_back(index[face.mIndices[k]]);
      b.add_face(corners.data(), static_cast<int>(corners.size()));
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) collect(scene, node->mChildren[c], M, b);
}

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// assimp 5.2.5's PLY importer read a header without `end_header` forever and crashed (SEGV) on a damaged
// `property` line (both found by tests/fuzz, regress_ply_*); PLY is therefore read by parse_ply. A file is
// PLY by its name or by its `ply` magic line. assimp picks an importer by the extension first; for one it does
// not know it sniffs the content (its PLY importer claims any file with "ply" in its first 200 bytes), so an
// unknown extension is refused instead of handed to that guess.
void read_with_assimp(const std::string& path, MeshBuilder& b) {
  Assimp::Importer importer;
  const std::string ext = lower_extension(path);
  if (ext.empty() || !importer.IsExtensionSupported(ext))
    throw InputError(fmt::format("{}: expected a mesh file assimp can read, named by its format (.obj, .stl, .ply, "
                                 "...), got the extension '{}'", path, ext));
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS,
                              aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS | aiComponent_COLORS |
                                  aiComponent_TEXCOORDS | aiComponent_BONEWEIGHTS | aiComponent_ANIMATIONS |
                                  aiComponent_TEXTURES | aiComponent_LIGHTS | aiComponent_CAMERAS |
                                  aiComponent_MATERIALS);
  // Keep degenerate faces visible (as lines/points) so they are counted, and check areas ourselves.
  importer.SetPropertyBool(AI_CONFIG_PP_FD_REMOVE, false);
  importer.SetPropertyBool(AI_CONFIG_PP_FD_CHECKAREA, false);
  const aiScene* scene = importer.ReadFile(path, aiProcess_RemoveComponent | aiProcess_JoinIdenticalVertices |
                                                     aiProcess_ValidateDataStructure | aiProcess_FindDegenerates);
  if (!scene || !scene->mRootNode)
    throw InputError(fmt::format("{}: expected a mesh file assimp can read (OBJ, STL, PLY, ...), got: {}", path,
                                 importer.GetErrorString()));
  collect(scene, scene->mRootNode, aiMatrix4x4(), b);
}

// Vertices enter the mesh at their first use by a face, as assimp's OBJ importer makes them: an unused vertex
// makes no panel, and the same polygons give the same SurfaceMesh whichever reader had them.
void read_ply(const std::string& path, const std::string& bytes, MeshBuilder& b) {
  const PlyPolygons ply = parse_ply(bytes, path);
  std::vector<int> index(ply.vertices.size(), -1);
  std::vector<int> corners;
  for (int f = 0; f < ply.n_faces(); ++f) {
    corners.clear();
    for (int k = ply.offset[f]; k < ply.offset[f + 1]; ++k) {
      const int v = ply.corner[k];
      if (index[v] < 0) index[v] = b.add_vertex(ply.vertices[v], static_cast<std::size_t>(v) + 1);
      corners.push_back(index[v]);
    }
    b.add_face(corners.data(), static_cast<int>(corners.size()));
  }
}

}  // namespace

SurfaceMesh load_mesh(const std::string& path, const MeshTransform& transform, int* n_polygons_split) {
  if (!std::filesystem::exists(path)) throw InputError(fmt::format("{}: mesh file not found", path));
  if (!std::filesystem::is_regular_file(path)) throw InputError(fmt::format("{}: not a regular file", path));
  if (!(transform.scale > 0.0) || !std::isfinite(transform.scale))
    throw InputError(fmt::format("{}: expected a positive finite mesh scale, got {}", path, transform.scale));
  const std::string bytes = read_text_file(path, "mesh file", kMaxMeshFileBytes);
  MeshBuilder b(path, transform);
  if (lower_extension(path) == ".ply" || looks_like_ply(bytes))
    read_ply(path, bytes, b);
  else
    read_with_assimp(path, b);
  if (n_polygons_split) *n_polygons_split = b.n_split;
  if (b.out.faces.empty())
    throw InputError(fmt::format("{}: expected a surface mesh with faces, got {} vertices and no faces", path,
                                 b.out.vertices.size()));
  return std::move(b.out);
}

void write_obj(const SurfaceMesh& mesh, const std::string& path, const std::vector<std::string>& comments) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw InputError(fmt::format("{}: cannot open for writing", path));
  for (const auto& c : comments) std::fprintf(f, "# %s\n", c.c_str());
  for (const auto& v : mesh.vertices) std::fprintf(f, "v %.10g %.10g %.10g\n", v.x(), v.y(), v.z());
  for (std::size_t i = 0; i < mesh.faces.size(); ++i) {
    const auto& q = mesh.faces[i];
    if (q[3] < 0)
      std::fprintf(f, "f %d %d %d\n", q[0] + 1, q[1] + 1, q[2] + 1);
    else
      std::fprintf(f, "f %d %d %d %d\n", q[0] + 1, q[1] + 1, q[2] + 1, q[3] + 1);
  }
  if (std::fclose(f) != 0) throw InputError(fmt::format("{}: write failed", path));
}

}  // namespace rotorsim::config
