// Exact potential flows for the panel-method validation (panel_method.md §5): the sphere's dipole and
// Lamb's ellipsoid solution for a stream along a principal axis.
#pragma once

#include "rotorsim/math/gauss_legendre.hpp"

#include <Eigen/Core>

#include <cmath>

namespace rotorsim::panel::test {

// Perturbation velocity of a sphere (radius a, centre 0) in the stream V: (a^3/2)[V/r^3 - 3 (V.P) P / r^5].
inline Eigen::Vector3d sphere_perturbation(const Eigen::Vector3d& P, const Eigen::Vector3d& V, double a) {
  const double r = P.norm();
  return 0.5 * a * a * a * (V / std::pow(r, 3) - 3.0 * V.dot(P) * P / std::pow(r, 5));
}

// Ellipsoid with semi-axes (a, b, c) along (x, y, z).
class Ellipsoid {
 public:
  Ellipsoid(double a, double b, double c) : ax_(a, b, c), rule_(rotorsim::math::gauss_legendre(64, 0.0, 1.0)) {}

  // alpha_j = abc int_0^inf ds / ((a_j^2 + s) Delta(s)); alpha_x + alpha_y + alpha_z = 2.
  double alpha(int j) const { return abc() * I(j, 0.0); }
  // Exact single-layer density factor: sigma = -K_j n.V for a stream along axis j.
  double K(int j) const { return 2.0 / (2.0 - alpha(j)); }

  // Perturbation velocity at an exterior point P for the stream U along axis j (Lamb):
  // grad phi', phi' = U x_j [abc/(2 - alpha_j)] I_j(lambda(P)).
  Eigen::Vector3d perturbation(const Eigen::Vector3d& P, int j, double U) const {
    const double lam = lambda(P);
    const double C = abc() * U / (2.0 - alpha(j));
    const Eigen::Vector3d a2 = ax_.cwiseProduct(ax_);
    double den = 0.0;
    for (int i = 0; i < 3; ++i) den += P(i) * P(i) / std::pow(a2(i) + lam, 2);
    Eigen::Vector3d grad_lam;
    for (int i = 0; i < 3; ++i) grad_lam(i) = 2.0 * P(i) / (a2(i) + lam) / den;
    const double dI = -1.0 / ((a2(j) + lam) * Delta(lam));
    Eigen::Vector3d g = P(j) * dI * grad_lam;
    g(j) += I(j, lam);
    return C * g;
  }

 private:
  double abc() const { return ax_.prod(); }
  double Delta(double s) const {
    return std::sqrt((ax_(0) * ax_(0) + s) * (ax_(1) * ax_(1) + s) * (ax_(2) * ax_(2) + s));
  }
  // I_j(lambda) = int_lambda^inf ds / ((a_j^2 + s) Delta(s)), with s = lambda + K (1 - v^2)/v^2.
  double I(int j, double lam) const {
    const double Kj = ax_(j) * ax_(j) + lam;
    return rule_.integrate([&](double v) {
      const double s = lam + Kj * (1.0 - v * v) / (v * v);
      const double ds = 2.0 * Kj / (v * v * v);
      return ds / ((ax_(j) * ax_(j) + s) * Delta(s));
    });
  }
  // Largest root of sum x_i^2 / (a_i^2 + lambda) = 1 (0 on and inside the surface).
  double lambda(const Eigen::Vector3d& P) const {
    auto f = [&](double l) {
      double s = 0.0;
      for (int i = 0; i < 3; ++i) s += P(i) * P(i) / (ax_(i) * ax_(i) + l);
      return s - 1.0;
    };
    if (f(0.0) <= 0.0) return 0.0;
    double lo = 0.0, hi = P.squaredNorm();
    for (int it = 0; it < 200; ++it) {
      const double mid = 0.5 * (lo + hi);
      (f(mid) > 0.0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }
  Eigen::Vector3d ax_;
  rotorsim::math::GaussLegendreRule rule_;
};

}  // namespace rotorsim::panel::test
