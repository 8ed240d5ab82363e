// The mesh->body transform and the panel-building checks (see mesh.hpp); files are read and written
// by config/mesh_file.hpp.
#include "rotorsim/panel/mesh.hpp"

#include <Eigen/Geometry>
#include <fmt/format.h>

#include <cmath>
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
