// Boundary code (config layer): fuselage mesh files read with assimp into panel::SurfaceMesh, and OBJ
// writing (see mesh_file.hpp).
#include "rotorsim/config/mesh_file.hpp"

#include "rotorsim/core/errors.hpp"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <tuple>

namespace rotorsim::config {

using panel::MeshTransform;
using panel::SurfaceMesh;

namespace {

void collect(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent, const std::string& path,
             const MeshTransform& T, std::map<std::tuple<double, double, double>, int>& weld,
             SurfaceMesh& out, int* n_split) {
  const aiMatrix4x4 M = parent * node->mTransformation;
  const Eigen::Matrix3d R = T.rotation_matrix();
  for (unsigned im = 0; im < node->mNumMeshes; ++im) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[im]];
    std::vector<int> index(mesh->mNumVertices);
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D a = M * mesh->mVertices[v];
      const Eigen::Vector3d p(a.x, a.y, a.z);
      if (!p.allFinite())
        throw InputError(fmt::format("{}: vertex {} of mesh '{}': expected finite coordinates, got ({}, {}, {})",
                                     path, v + 1, mesh->mName.C_Str(), a.x, a.y, a.z));
      const Eigen::Vector3d b = T.translation_m + R * (T.scale * p);
      const auto key = std::make_tuple(b.x(), b.y(), b.z());
      auto it = weld.find(key);
      if (it == weld.end()) {
        it = weld.emplace(key, static_cast<int>(out.vertices.size())).first;
        out.vertices.push_back(b);
      }
      index[v] = it->second;
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices < 3) {  // FindDegenerates turns collapsed faces into lines and points
        ++out.n_degenerate_faces_read;
        continue;
      }
      if (face.mNumIndices <= 4) {
        std::array<int, 4> q{-1, -1, -1, -1};
        for (unsigned k = 0; k < face.mNumIndices; ++k) q[k] = index[face.mIndices[k]];
        out.faces.push_back(q);
      } else {  // n-gon: fan of triangles from its first corner
        for (unsigned k = 1; k + 1 < face.mNumIndices; ++k)
          out.faces.push_back({index[face.mIndices[0]], index[face.mIndices[k]], index[face.mIndices[k + 1]], -1});
        if (n_split) ++*n_split;
      }
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) collect(scene, node->mChildren[c], M, path, T, weld, out, n_split);
}

// assimp 5.2.5 reads a PLY file whose header never ends (a `format` line, no `end_header`) forever (found by
// tests/fuzz, regression tests/fuzz/mesh/regress_ply_header_without_end.ply). A PLY file (by name or by its
// `ply` magic, which assimp also sniffs) must therefore show `end_header` within its first 64 kB.
void check_ply_header(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::string head(64 * 1024, '\0');
  f.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(f.gcount()));
  const std::string ext = std::filesystem::path(path).extension().string();
  const bool ply = head.rfind("ply", 0) == 0 || ext == ".ply" || ext == ".PLY";
  if (ply && head.find("end_header") == std::string::npos)
    throw InputError(fmt::format("{}: expected a PLY header ending in an 'end_header' line within the first 64 kB, "
                                 "got none (a truncated or damaged PLY file)", path));
}

}  // namespace

SurfaceMesh load_mesh(const std::string& path, const MeshTransform& transform, int* n_polygons_split) {
  if (!std::filesystem::exists(path)) throw InputError(fmt::format("{}: mesh file not found", path));
  if (!std::filesystem::is_regular_file(path)) throw InputError(fmt::format("{}: not a regular file", path));
  if (!(transform.scale > 0.0) || !std::isfinite(transform.scale))
    throw InputError(fmt::format("{}: expected a positive finite mesh scale, got {}", path, transform.scale));
  check_ply_header(path);
  Assimp::Importer importer;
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
  SurfaceMesh out;
  std::map<std::tuple<double, double, double>, int> weld;
  int split = 0;
  collect(scene, scene->mRootNode, aiMatrix4x4(), path, transform, weld, out, &split);
  if (n_polygons_split) *n_polygons_split = split;
  if (out.faces.empty())
    throw InputError(fmt::format("{}: expected a surface mesh with faces, got {} vertices and no faces", path,
                                 out.vertices.size()));
  return out;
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
