// Cube-sphere and latitude-longitude ellipsoid meshes for the analytic test cases (see shapes.hpp).
#include "rotorsim/panel/shapes.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <map>
#include <stdexcept>
#include <tuple>

namespace rotorsim::panel {

namespace {

// Shared-vertex builder: identical positions (to 1e-12 relative) get one index.
struct Welder {
  SurfaceMesh mesh;
  std::map<std::tuple<long long, long long, long long>, int> index;
  double quantum;
  explicit Welder(double size) : quantum(1e-11 * size) {}
  int add(const Eigen::Vector3d& p) {
    const auto k = std::make_tuple(std::llround(p.x() / quantum), std::llround(p.y() / quantum),
                                   std::llround(p.z() / quantum));
    auto it = index.find(k);
    if (it != index.end()) return it->second;
    mesh.vertices.push_back(p);
    index.emplace(k, static_cast<int>(mesh.vertices.size()) - 1);
    return static_cast<int>(mesh.vertices.size()) - 1;
  }
  // Adds a face with corners ordered so that its normal points away from the origin (convex bodies).
  void face(std::array<int, 4> q) {
    const int n = q[3] < 0 ? 3 : 4;
    const auto& v = mesh.vertices;
    const Eigen::Vector3d nn = n == 4 ? Eigen::Vector3d((v[q[2]] - v[q[0]]).cross(v[q[3]] - v[q[1]]))
                                      : Eigen::Vector3d((v[q[1]] - v[q[0]]).cross(v[q[2]] - v[q[0]]));
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int k = 0; k < n; ++k) c += v[q[k]];
    if (nn.dot(c) < 0.0) {
      if (n == 4)
        std::swap(q[1], q[3]);
      else
        std::swap(q[1], q[2]);
    }
    mesh.faces.push_back(q);
  }
};

}  // namespace

SurfaceMesh make_cube_sphere(int n, double radius_m) {
  if (n < 1) throw std::invalid_argument("make_cube_sphere: n must be >= 1");
  Welder w(radius_m);
  for (int axis = 0; axis < 3; ++axis)
    for (int sign = -1; sign <= 1; sign += 2) {
      auto point = [&](int i, int j) {
        const double u = std::tan(-M_PI / 4 + M_PI / 2 * i / n), v = std::tan(-M_PI / 4 + M_PI / 2 * j / n);
        Eigen::Vector3d p;
        p(axis) = sign;
        p((axis + 1) % 3) = u;
        p((axis + 2) % 3) = v;
        return w.add(radius_m * p.normalized());
      };
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) w.face({point(i, j), point(i + 1, j), point(i + 1, j + 1), point(i, j + 1)});
    }
  return w.mesh;
}

SurfaceMesh make_ellipsoid(int n_axial, int n_around, double a_m, double b_m, double c_m) {
  if (n_axial < 2 || n_around < 3) throw std::invalid_argument("make_ellipsoid: n_axial >= 2, n_around >= 3");
  Welder w(std::max({a_m, b_m, c_m}));
  auto point = [&](int i, int j) {
    const double th = M_PI * i / n_axial, ph = 2.0 * M_PI * (j % n_around) / n_around;
    if (i == 0) return w.add({a_m, 0.0, 0.0});
    if (i == n_axial) return w.add({-a_m, 0.0, 0.0});
    return w.add({a_m * std::cos(th), b_m * std::sin(th) * std::cos(ph), c_m * std::sin(th) * std::sin(ph)});
  };
  for (int i = 0; i < n_axial; ++i)
    for (int j = 0; j < n_around; ++j) {
      if (i == 0)
        w.face({point(0, 0), point(1, j), point(1, j + 1), -1});
      else if (i == n_axial - 1)
        w.face({point(i, j), point(i, j + 1), point(n_axial, 0), -1});
      else
        w.face({point(i, j), point(i + 1, j), point(i + 1, j + 1), point(i, j + 1)});
    }
  return w.mesh;
}

}  // namespace rotorsim::panel
