// Flat source panel geometry from its corners (see panel_geometry.hpp).
#include "rotorsim/panel/panel_geometry.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <stdexcept>

namespace rotorsim::panel {

namespace {

double max_corner_distance(const Eigen::Vector3d* c, int n) {
  double d = 0.0;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) d = std::max(d, (c[i] - c[j]).norm());
  return d;
}

Eigen::Vector3d raw_normal(const Eigen::Vector3d* c, int n) {
  if (n == 4) return (c[2] - c[0]).cross(c[3] - c[1]);
  return (c[1] - c[0]).cross(c[2] - c[0]);
}

}  // namespace

double quad_warp(const Eigen::Vector3d* corners, int n_corners) {
  if (n_corners != 4) return 0.0;
  const Eigen::Vector3d nn = raw_normal(corners, 4);
  const double diam = max_corner_distance(corners, 4);
  if (nn.norm() == 0.0 || diam == 0.0) return 0.0;
  const Eigen::Vector3d n = nn.normalized();
  const Eigen::Vector3d mean = 0.25 * (corners[0] + corners[1] + corners[2] + corners[3]);
  double w = 0.0;
  for (int k = 0; k < 4; ++k) w = std::max(w, std::abs(n.dot(corners[k] - mean)));
  return w / diam;
}

Panel make_panel(const Eigen::Vector3d* corners_in, int n_corners) {
  if (n_corners < 3 || n_corners > 4)
    throw std::invalid_argument("make_panel: a panel has 3 or 4 corners, got " + std::to_string(n_corners));
  const double diam0 = max_corner_distance(corners_in, n_corners);
  // Merge repeated corners (a quad collapsed at a pole is a triangle).
  std::array<Eigen::Vector3d, 4> c;
  int n = 0;
  for (int k = 0; k < n_corners; ++k) {
    const Eigen::Vector3d& p = corners_in[k];
    if (n > 0 && (p - c[n - 1]).norm() <= 1e-12 * diam0) continue;
    c[n++] = p;
  }
  if (n > 1 && (c[n - 1] - c[0]).norm() <= 1e-12 * diam0) --n;
  if (n < 3) throw std::invalid_argument("make_panel: fewer than three distinct corners");

  Panel pn;
  pn.n_vertices = n;
  const Eigen::Vector3d nn = raw_normal(c.data(), n);
  if (!(nn.norm() > 1e-14 * diam0 * diam0)) throw std::invalid_argument("make_panel: zero area");
  pn.normal = nn.normalized();
  pn.warp = quad_warp(c.data(), n);

  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int k = 0; k < n; ++k) mean += c[k];
  mean /= n;
  // In-plane axes: e1 along the first edge (projected), e2 = n x e1.
  Eigen::Vector3d e1 = c[1] - c[0];
  e1 -= pn.normal.dot(e1) * pn.normal;
  pn.e1 = e1.normalized();
  pn.e2 = pn.normal.cross(pn.e1);

  std::array<Eigen::Vector2d, 4> q;
  for (int k = 0; k < n; ++k) q[k] = {pn.e1.dot(c[k] - mean), pn.e2.dot(c[k] - mean)};
  // Area and centroid of the projected polygon (shoelace); the order is counter-clockwise about the
  // normal by construction, so the signed area is positive.
  double A2 = 0.0;
  Eigen::Vector2d cen = Eigen::Vector2d::Zero();
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector2d& a = q[k];
    const Eigen::Vector2d& b = q[(k + 1) % n];
    const double cr = a.x() * b.y() - b.x() * a.y();
    A2 += cr;
    cen += cr * (a + b);
  }
  if (!(A2 > 0.0)) throw std::invalid_argument("make_panel: non-positive projected area (corners not convex?)");
  pn.area = 0.5 * A2;
  cen /= (3.0 * A2);
  pn.centroid = mean + cen.x() * pn.e1 + cen.y() * pn.e2;
  for (int k = 0; k < n; ++k) pn.xy[k] = q[k] - cen;
  for (int k = n; k < 4; ++k) pn.xy[k] = pn.xy[0];

  pn.diameter = 0.0;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) pn.diameter = std::max(pn.diameter, (pn.xy[i] - pn.xy[j]).norm());
  double Ixx = 0, Iyy = 0, Ixy = 0;
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector2d& a = pn.xy[k];
    const Eigen::Vector2d& b = pn.xy[(k + 1) % n];
    const double ck = a.x() * b.y() - b.x() * a.y();
    Ixx += ck * (a.x() * a.x() + a.x() * b.x() + b.x() * b.x());
    Iyy += ck * (a.y() * a.y() + a.y() * b.y() + b.y() * b.y());
    Ixy += ck * (a.x() * b.y() + 2.0 * a.x() * a.y() + 2.0 * b.x() * b.y() + b.x() * a.y());
    const Eigen::Vector2d e = b - a;
    const double d = e.norm();
    pn.edge_length[k] = d;
    pn.edge_cos[k] = d > 0 ? e.x() / d : 0.0;
    pn.edge_sin[k] = d > 0 ? e.y() / d : 0.0;
  }
  for (int k = n; k < 4; ++k) pn.edge_length[k] = pn.edge_cos[k] = pn.edge_sin[k] = 0.0;
  pn.Ixx = Ixx / 12.0;
  pn.Iyy = Iyy / 12.0;
  pn.Ixy = Ixy / 24.0;
  return pn;
}

}  // namespace rotorsim::panel
