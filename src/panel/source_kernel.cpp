// Constant-strength source panel influence: exact near field and multipole far field (see source_kernel.hpp).
#include "rotorsim/panel/source_kernel.hpp"

#include <Eigen/Geometry>

#include <cmath>

namespace rotorsim::panel {

namespace {
constexpr double kInvFourPi = 0.25 / M_PI;

// Solid angle of a triangle seen from P (Van Oosterom & Strackee 1983): a, b, c are the vectors from P to
// its corners and la, lb, lc their lengths. Positive when (a, b, c) is a right-handed triple, i.e. the
// corners run clockwise seen from P; the caller flips the sign for counter-clockwise panels.
inline double triangle_solid_angle(const Eigen::Vector3d& a, double la, const Eigen::Vector3d& b, double lb,
                                   const Eigen::Vector3d& c, double lc) {
  const double num = a.dot(b.cross(c));
  const double den = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
  return 2.0 * std::atan2(num, den);
}
}  // namespace

void source_exact(const Panel& pn, const Eigen::Vector3d& P, Eigen::Vector3d* velocity, double* potential) {
  const Eigen::Vector3d p = P - pn.centroid;
  const double x = pn.e1.dot(p), y = pn.e2.dot(p);
  double z = pn.normal.dot(p);
  const int n = pn.n_vertices;
  double r[4];
  for (int k = 0; k < n; ++k) {
    const double dx = x - pn.xy[k].x(), dy = y - pn.xy[k].y();
    r[k] = std::sqrt(dx * dx + dy * dy + z * z);
  }
  double u = 0.0, v = 0.0, rq = 0.0, min_R = std::numeric_limits<double>::infinity();
  for (int k = 0; k < n; ++k) {
    const int k1 = (k + 1) % n;
    const double d = pn.edge_length[k];
    const double s = r[k] + r[k1];
    const double den = s - d;
    // Signed distance of the projected point from the edge line, positive inside (CCW order).
    const double R = -(x - pn.xy[k].x()) * pn.edge_sin[k] + (y - pn.xy[k].y()) * pn.edge_cos[k];
    min_R = std::min(min_R, R);
    // On the edge segment itself the logarithm is singular: drop it (OpenFAST ui_quad_src_11 does the same).
    if (!(den > 1e-14 * s)) continue;
    const double Q = std::log((s + d) / den);
    u += pn.edge_sin[k] * Q;
    v -= pn.edge_cos[k] * Q;
    rq += R * Q;
  }
  double omega;  // solid angle, with the sign of z
  const double tol = 1e-12 * pn.diameter;
  if (std::abs(z) <= tol) {
    // In the panel plane: the limit from the + side.
    omega = (min_R > tol) ? 2.0 * M_PI : (min_R < -tol ? 0.0 : M_PI);
    z = 0.0;
  } else {
    const Eigen::Vector3d a(-x, -y, -z);
    const double la = a.norm();
    omega = 0.0;
    for (int k = 0; k < n; ++k) {
      const int k1 = (k + 1) % n;
      const Eigen::Vector3d b(pn.xy[k].x() - x, pn.xy[k].y() - y, -z);
      const Eigen::Vector3d c(pn.xy[k1].x() - x, pn.xy[k1].y() - y, -z);
      omega -= triangle_solid_angle(a, la, b, r[k], c, r[k1]);
    }
  }
  if (velocity) {
    *velocity = kInvFourPi * (u * pn.e1 + v * pn.e2 + omega * pn.normal);
  }
  if (potential) *potential = -kInvFourPi * (rq - std::abs(z) * std::abs(omega));
}

void source_far_field(const Panel& pn, const Eigen::Vector3d& P, Eigen::Vector3d* velocity, double* potential) {
  const Eigen::Vector3d p = P - pn.centroid;
  const double x = pn.e1.dot(p), y = pn.e2.dot(p), z = pn.normal.dot(p);
  const double rho2 = x * x + y * y + z * z;
  const double rho = std::sqrt(rho2);
  const double inv_r = 1.0 / rho, inv_r2 = inv_r * inv_r;
  const double inv_r3 = inv_r * inv_r2, inv_r5 = inv_r3 * inv_r2, inv_r7 = inv_r5 * inv_r2;
  const double trace = pn.Ixx + pn.Iyy;
  const double Q2 = 3.0 * (pn.Ixx * x * x + 2.0 * pn.Ixy * x * y + pn.Iyy * y * y) - trace * rho2;
  if (velocity) {
    const double gx = 6.0 * (pn.Ixx * x + pn.Ixy * y) - 2.0 * trace * x;
    const double gy = 6.0 * (pn.Ixy * x + pn.Iyy * y) - 2.0 * trace * y;
    const double gz = -2.0 * trace * z;
    const double mono = pn.area * inv_r3;
    const double c5 = 0.5 * inv_r5, c7 = 2.5 * Q2 * inv_r7;
    const double u = mono * x - (gx * c5 - c7 * x);
    const double v = mono * y - (gy * c5 - c7 * y);
    const double w = mono * z - (gz * c5 - c7 * z);
    *velocity = kInvFourPi * (u * pn.e1 + v * pn.e2 + w * pn.normal);
  }
  if (potential) *potential = -kInvFourPi * (pn.area * inv_r + 0.5 * Q2 * inv_r5);
}

Eigen::Vector3d source_velocity(const Panel& pn, const Eigen::Vector3d& P, const KernelOptions& o) {
  Eigen::Vector3d v;
  const double lim = o.far_field_factor * pn.diameter;
  if ((P - pn.centroid).squaredNorm() > lim * lim)
    source_far_field(pn, P, &v, nullptr);
  else
    source_exact(pn, P, &v, nullptr);
  return v;
}

double source_potential(const Panel& pn, const Eigen::Vector3d& P, const KernelOptions& o) {
  double phi;
  const double lim = o.far_field_factor * pn.diameter;
  if ((P - pn.centroid).squaredNorm() > lim * lim)
    source_far_field(pn, P, nullptr, &phi);
  else
    source_exact(pn, P, nullptr, &phi);
  return phi;
}

}  // namespace rotorsim::panel
