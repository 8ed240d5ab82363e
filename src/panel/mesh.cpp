// Mesh reading (assimp), mesh->body transform, OBJ writing and the panel-building checks (see mesh.hpp).
#include "rotorsim/panel/mesh.hpp"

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
#include <map>
#include <queue>
#include <stdexcept>
#include <tuple>
#include <unordered_map>

namespace rotorsim::panel {

Eigen::Matrix3d MeshTransform::rotation_matrix() const {
  return (Eigen::AngleAxisd(rotation_rad.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rotation_rad.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rotation_rad.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d MeshTransform::apply(const Eigen::Vector3d& p) const {
  return translation_m + rotation_matrix() * (scale * p);
}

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

}  // namespace

SurfaceMesh load_mesh(const std::string& path, const MeshTransform& transform, int* n_polygons_split) {
  if (!std::filesystem::exists(path)) throw InputError(fmt::format("{}: mesh file not found", path));
  if (!std::filesystem::is_regular_file(path)) throw InputError(fmt::format("{}: not a regular file", path));
  if (!(transform.scale > 0.0) || !std::isfinite(transform.scale))
    throw InputError(fmt::format("{}: expected a positive finite mesh scale, got {}", path, transform.scale));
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

std::vector<std::string> MeshReport::messages() const {
  std::vector<std::string> m;
  m.push_back(fmt::format("mesh: {} faces read, {} panels built, {} connected component(s), enclosed volume {:.6g} m^3",
                          n_faces_in, n_panels, n_components, enclosed_volume));
  if (n_degenerate_dropped) m.push_back(fmt::format("warning: {} degenerate face(s) dropped", n_degenerate_dropped));
  m.push_back(fmt::format("mesh: largest quad warp {:.3g} of the panel diameter{}", max_warp,
                          n_warped_split ? fmt::format(", {} quad(s) over the threshold split in two triangles",
                                                       n_warped_split)
                                         : std::string()));
  if (n_open_edges)
    m.push_back(fmt::format("warning: {} open edge(s): the method assumes a closed body", n_open_edges));
  if (n_nonmanifold_edges)
    m.push_back(fmt::format("warning: {} edge(s) shared by more than two faces", n_nonmanifold_edges));
  if (n_faces_reoriented)
    m.push_back(fmt::format("warning: {} face(s) reoriented to agree with their neighbours", n_faces_reoriented));
  if (n_components_inverted)
    m.push_back(fmt::format("warning: {} component(s) had inward normals and were turned outward (signed volume)",
                            n_components_inverted));
  return m;
}

namespace {

double face_area(const SurfaceMesh& m, const std::array<int, 4>& q, int n) {
  const auto& v = m.vertices;
  if (n == 4) return 0.5 * (v[q[2]] - v[q[0]]).cross(v[q[3]] - v[q[1]]).norm();
  return 0.5 * (v[q[1]] - v[q[0]]).cross(v[q[2]] - v[q[0]]).norm();
}

int size_of(const std::array<int, 4>& q) { return q[3] < 0 ? 3 : 4; }

void reverse_face(std::array<int, 4>& q) {
  if (q[3] < 0)
    std::swap(q[1], q[2]);
  else
    std::swap(q[1], q[3]);
}

}  // namespace

std::vector<Panel> build_panels(SurfaceMesh& mesh, MeshReport* report_out, const MeshCheckOptions& opt) {
  MeshReport rep;
  rep.n_faces_in = mesh.faces.size() + mesh.n_degenerate_faces_read;
  rep.n_degenerate_dropped = mesh.n_degenerate_faces_read;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = Eigen::Vector3d::Constant(-INFINITY);
  for (const auto& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const double diag2 = (hi - lo).squaredNorm();

  // 1. Degenerate faces (repeated corners, zero area) and warped quads.
  std::vector<std::array<int, 4>> faces;
  faces.reserve(mesh.faces.size());
  for (const auto& f0 : mesh.faces) {
    std::array<int, 4> q{-1, -1, -1, -1};
    int n = 0;
    const int n0 = size_of(f0);
    for (int k = 0; k < n0; ++k)
      if (n == 0 || f0[k] != q[n - 1]) q[n++] = f0[k];
    if (n > 1 && q[n - 1] == q[0]) q[--n] = -1;
    if (n < 3 || face_area(mesh, q, n) <= opt.degenerate_area_fraction * diag2) {
      ++rep.n_degenerate_dropped;
      continue;
    }
    if (n == 4) {
      const Eigen::Vector3d c[4] = {mesh.vertices[q[0]], mesh.vertices[q[1]], mesh.vertices[q[2]], mesh.vertices[q[3]]};
      const double w = quad_warp(c, 4);
      rep.max_warp = std::max(rep.max_warp, w);
      if (w > opt.warp_split_threshold) {
        ++rep.n_warped_split;
        if ((c[2] - c[0]).norm() <= (c[3] - c[1]).norm()) {
          faces.push_back({q[0], q[1], q[2], -1});
          faces.push_back({q[0], q[2], q[3], -1});
        } else {
          faces.push_back({q[0], q[1], q[3], -1});
          faces.push_back({q[1], q[2], q[3], -1});
        }
        continue;
      }
    }
    faces.push_back(q);
  }

  // 2. Edges: (min, max) -> faces using it.
  std::unordered_map<long long, std::vector<int>> edges;
  const auto key = [](int a, int b) { return (static_cast<long long>(std::min(a, b)) << 32) | std::max(a, b); };
  for (int f = 0; f < static_cast<int>(faces.size()); ++f) {
    const int n = size_of(faces[f]);
    for (int k = 0; k < n; ++k) edges[key(faces[f][k], faces[f][(k + 1) % n])].push_back(f);
  }
  for (const auto& [k, fs] : edges) {
    if (fs.size() == 1) ++rep.n_open_edges;
    if (fs.size() > 2) ++rep.n_nonmanifold_edges;
  }
  const auto runs = [&](int f, int a, int b) {  // does face f traverse a -> b?
    const int n = size_of(faces[f]);
    for (int k = 0; k < n; ++k)
      if (faces[f][k] == a && faces[f][(k + 1) % n] == b) return true;
    return false;
  };

  // 3. Consistent orientation by flood fill over manifold edges, then outward by signed volume.
  std::vector<int> component(faces.size(), -1);
  std::vector<char> flipped(faces.size(), 0);
  for (int seed = 0; seed < static_cast<int>(faces.size()); ++seed) {
    if (component[seed] >= 0) continue;
    const int cid = static_cast<int>(rep.n_components++);
    std::vector<int> members{seed};
    component[seed] = cid;
    std::queue<int> frontier;
    frontier.push(seed);
    while (!frontier.empty()) {
      const int f = frontier.front();
      frontier.pop();
      const int n = size_of(faces[f]);
      for (int k = 0; k < n; ++k) {
        const int a = faces[f][k], b = faces[f][(k + 1) % n];
        const auto& fs = edges[key(a, b)];
        if (fs.size() != 2) continue;
        const int g = fs[0] == f ? fs[1] : fs[0];
        if (component[g] >= 0) continue;
        if (runs(g, a, b)) {  // same direction as f: g is the other way round
          reverse_face(faces[g]);
          flipped[g] = !flipped[g];
        }
        component[g] = cid;
        members.push_back(g);
        frontier.push(g);
      }
    }
    double vol = 0.0;
    for (int f : members) {
      const auto& q = faces[f];
      const int n = size_of(q);
      for (int k = 1; k + 1 < n; ++k)
        vol += mesh.vertices[q[0]].dot(mesh.vertices[q[k]].cross(mesh.vertices[q[k + 1]])) / 6.0;
    }
    if (vol < 0.0) {
      for (int f : members) {
        reverse_face(faces[f]);
        flipped[f] = !flipped[f];
      }
      vol = -vol;
    }
    rep.enclosed_volume += vol;
    std::size_t n_flipped = 0;
    for (int f : members) n_flipped += flipped[f] ? 1 : 0;
    if (n_flipped == members.size())
      ++rep.n_components_inverted;
    else
      rep.n_faces_reoriented += n_flipped;
  }

  // 4. Panels.
  std::vector<Panel> panels;
  panels.reserve(faces.size());
  std::vector<std::array<int, 4>> kept;
  kept.reserve(faces.size());
  for (const auto& q : faces) {
    const int n = size_of(q);
    Eigen::Vector3d c[4];
    for (int k = 0; k < n; ++k) c[k] = mesh.vertices[q[k]];
    try {
      panels.push_back(make_panel(c, n));
      kept.push_back(q);
    } catch (const std::invalid_argument&) {
      ++rep.n_degenerate_dropped;
    }
  }
  mesh.faces = std::move(kept);
  mesh.n_degenerate_faces_read = 0;
  rep.n_panels = panels.size();
  if (report_out) *report_out = rep;
  return panels;
}

}  // namespace rotorsim::panel
