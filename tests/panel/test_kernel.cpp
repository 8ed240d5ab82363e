// Single-panel source kernel: the OpenFAST five-point oracle, grad(phi) = v, the near/far switch, and
// Gauss quadrature of the defining integrals (panel_method.md §2, §3, §6).
#include "rotorsim/panel/source_kernel.hpp"

#include "rotorsim/math/gauss_legendre.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using rotorsim::panel::KernelOptions;
using rotorsim::panel::make_panel;
using rotorsim::panel::Panel;
using Eigen::Vector3d;

namespace {

Panel diamond() {
  // OpenFAST's diamond, given here counter-clockwise from +z so the normal is +z (the oracle's w = +sigma/2
  // at the centre is the + side).
  const Vector3d c[4] = {{-1, 0, 0}, {0, -1, 0}, {1, 0, 0}, {0, 1, 0}};
  return make_panel(c, 4);
}

Panel skewed_quad() {
  const Vector3d c[4] = {{0.1, -0.2, 0.3}, {1.2, 0.1, 0.25}, {1.0, 0.9, 0.5}, {-0.1, 0.7, 0.45}};
  return make_panel(c, 4);
}

// Brute-force tensor Gauss quadrature of phi and v over a quad (bilinear map of the projected corners).
void quadrature(const Panel& p, const Vector3d& P, int n, Vector3d* v, double* phi) {
  const auto g = rotorsim::math::gauss_legendre(n, 0.0, 1.0);
  *v = Vector3d::Zero();
  *phi = 0.0;
  auto corner = [&](int k) { return Vector3d(p.centroid + p.xy[k].x() * p.e1 + p.xy[k].y() * p.e2); };
  const int nv = p.n_vertices;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double s = g.nodes(i), t = g.nodes(j);
      Vector3d Q, dQs, dQt;
      if (nv == 4) {
        Q = (1 - s) * (1 - t) * corner(0) + s * (1 - t) * corner(1) + s * t * corner(2) + (1 - s) * t * corner(3);
        dQs = (1 - t) * (corner(1) - corner(0)) + t * (corner(2) - corner(3));
        dQt = (1 - s) * (corner(3) - corner(0)) + s * (corner(2) - corner(1));
      } else {  // collapsed square onto the triangle
        Q = (1 - s) * corner(0) + s * (1 - t) * corner(1) + s * t * corner(2);
        dQs = -corner(0) + (1 - t) * corner(1) + t * corner(2);
        dQt = s * (corner(2) - corner(1));
      }
      const double J = dQs.cross(dQt).norm();
      const Vector3d d = P - Q;
      const double r = d.norm();
      const double w = g.weights(i) * g.weights(j) * J / (4.0 * M_PI);
      *phi -= w / r;
      *v += w * d / (r * r * r);
    }
}

}  // namespace

TEST(PanelKernel, ReproducesTheOpenFastFivePointOracle) {
  const Panel p = diamond();
  const double sigma = 2.0;
  struct Case {
    Vector3d P, v;
  } cases[] = {{{0, 0, 0}, {0, 0, 1.0}},
               {{-1, 1, 1}, {-0.05676174596, 0.05676174596, 0.06672740817}},
               {{1, -1, 1}, {0.05676174596, -0.05676174596, 0.06672740817}},
               {{2, 2, 2}, {0.01508218772, 0.01508218772, 0.01571922941}},
               {{0, 0, 1}, {0, 0, 0.2163468959}}};
  for (const auto& c : cases) {
    const Vector3d v = sigma * rotorsim::panel::source_velocity(p, c.P, KernelOptions::exact());
    const double err = (v - c.v).cwiseAbs().maxCoeff();
    std::printf("oracle P=(%g,%g,%g): v=(%.10f, %.10f, %.10f) ref=(%.10f, %.10f, %.10f) max err %.2e (tol 1e-8)\n",
                c.P.x(), c.P.y(), c.P.z(), v.x(), v.y(), v.z(), c.v.x(), c.v.y(), c.v.z(), err);
    EXPECT_LT(err, 1e-8);
  }
}

TEST(PanelKernel, VelocityIsTheGradientOfThePotential) {
  const Panel p = skewed_quad();
  const Vector3d pts[] = {{0.5, 0.4, 0.9}, {1.5, -0.5, 0.2}, {0.3, 0.3, 0.37}, {-0.8, 1.1, -0.4}, {2.0, 2.0, 2.0}};
  const double h = 1e-5;
  for (const auto& P : pts) {
    Vector3d fd;
    for (int i = 0; i < 3; ++i) {
      Vector3d dp = Vector3d::Zero();
      dp(i) = h;
      fd(i) = (rotorsim::panel::source_potential(p, P + dp, KernelOptions::exact()) -
               rotorsim::panel::source_potential(p, P - dp, KernelOptions::exact())) / (2 * h);
    }
    const Vector3d v = rotorsim::panel::source_velocity(p, P, KernelOptions::exact());
    const double err = (fd - v).norm() / v.norm();
    std::printf("grad phi vs v at (%g,%g,%g): relative difference %.2e (tol 1e-6)\n", P.x(), P.y(), P.z(), err);
    EXPECT_LT(err, 1e-6);
  }
}

TEST(PanelKernel, ExactFormsMatchGaussQuadrature) {
  for (const Panel& p : {skewed_quad(), diamond(), [] {
         const Vector3d c[3] = {{0, 0, 0}, {1, 0.2, 0.1}, {0.3, 0.8, -0.1}};
         return make_panel(c, 3);
       }()}) {
    const double D = p.diameter;
    const Vector3d n = p.normal;
    const Vector3d pts[] = {p.centroid + 0.5 * D * n, p.centroid + 0.3 * D * p.e1 - 0.4 * D * n,
                            p.centroid + 1.1 * D * p.e1 + 0.2 * D * p.e2 + 0.15 * D * n,
                            p.centroid + 2.0 * D * (p.e1 + p.e2 + n)};
    for (const auto& P : pts) {
      Vector3d vq;
      double phiq;
      quadrature(p, P, 64, &vq, &phiq);
      Vector3d v;
      double phi;
      rotorsim::panel::source_exact(p, P, &v, &phi);
      const double ev = (v - vq).norm() / vq.norm(), ep = std::abs(phi - phiq) / std::abs(phiq);
      std::printf("quadrature (%d corners): |dv|/|v| = %.2e, |dphi|/|phi| = %.2e (tol 1e-7)\n", p.n_vertices, ev, ep);
      EXPECT_LT(ev, 1e-7);
      EXPECT_LT(ep, 1e-7);
    }
  }
}

TEST(PanelKernel, NormalVelocityLimitsOnThePanel) {
  const Panel p = skewed_quad();
  const Vector3d c = p.centroid, n = p.normal;
  const auto w = [&](const Vector3d& P) { return n.dot(rotorsim::panel::source_velocity(p, P, KernelOptions::exact())); };
  EXPECT_DOUBLE_EQ(w(c), 0.5);                         // self-influence, + side
  EXPECT_NEAR(w(c + 1e-9 * n), 0.5, 1e-8);             // just above
  EXPECT_NEAR(w(c - 1e-9 * n), -0.5, 1e-8);            // just below
  const Vector3d outside = c + 3.0 * p.diameter * p.e1;
  EXPECT_NEAR(w(outside), 0.0, 1e-15);                 // in plane, outside
  // Mid-edge: solid angle pi from the + side.
  const Vector3d mid = p.centroid + 0.5 * ((p.xy[0] + p.xy[1]).x() * p.e1 + (p.xy[0] + p.xy[1]).y() * p.e2);
  EXPECT_NEAR(w(mid + 1e-10 * n), 0.25, 1e-6);
  EXPECT_DOUBLE_EQ(w(mid), 0.25);
  std::printf("normal velocity: centroid %.3f, +/-1e-9 n: %.9f / %.9f, mid-edge %.6f\n", w(c), w(c + 1e-9 * n),
              w(c - 1e-9 * n), w(mid + 1e-10 * n));
}

TEST(PanelKernel, FarFieldSwitchIsContinuous) {
  const Panel p = skewed_quad();
  const double R = rotorsim::panel::kDefaultFarFieldFactor * p.diameter;
  double worst = 0.0;
  for (int k = 0; k < 50; ++k) {
    const double th = 0.37 * k, ph = 0.11 * k;
    const Vector3d d(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
    const Vector3d P = p.centroid + R * d;
    Vector3d ve, vf;
    double pe, pf;
    rotorsim::panel::source_exact(p, P, &ve, &pe);
    rotorsim::panel::source_far_field(p, P, &vf, &pf);
    worst = std::max({worst, (ve - vf).norm() / ve.norm(), std::abs(pe - pf) / std::abs(pe)});
  }
  std::printf("near/far switch at %.1f diameters: worst relative jump %.2e (tol 1e-4)\n",
              rotorsim::panel::kDefaultFarFieldFactor, worst);
  EXPECT_LT(worst, 1e-4);
  // The expansion converges: monopole+quadrupole error falls at least as (D/rho)^3.
  Vector3d ve, vf;
  double e1, e2, pe, pf;
  rotorsim::panel::source_exact(p, p.centroid + 2.0 * R * Vector3d(0.3, 0.5, 0.8).normalized(), &ve, &pe);
  rotorsim::panel::source_far_field(p, p.centroid + 2.0 * R * Vector3d(0.3, 0.5, 0.8).normalized(), &vf, &pf);
  e2 = (ve - vf).norm() / ve.norm();
  rotorsim::panel::source_exact(p, p.centroid + R * Vector3d(0.3, 0.5, 0.8).normalized(), &ve, &pe);
  rotorsim::panel::source_far_field(p, p.centroid + R * Vector3d(0.3, 0.5, 0.8).normalized(), &vf, &pf);
  e1 = (ve - vf).norm() / ve.norm();
  std::printf("far-field error at 5 D: %.2e, at 10 D: %.2e (ratio %.1f, >= 8 expected)\n", e1, e2, e1 / e2);
  EXPECT_GT(e1 / e2, 8.0);
}

TEST(PanelKernel, VelocityDoesNotDependOnCornerOrderOffThePanel) {
  const Vector3d c[4] = {{0.1, -0.2, 0.3}, {1.2, 0.1, 0.25}, {1.0, 0.9, 0.5}, {-0.1, 0.7, 0.45}};
  const Vector3d r[4] = {c[3], c[2], c[1], c[0]};
  const Panel a = make_panel(c, 4), b = make_panel(r, 4);
  EXPECT_NEAR(a.normal.dot(b.normal), -1.0, 1e-14);
  const Vector3d P(0.4, 0.5, 1.0);
  EXPECT_LT((rotorsim::panel::source_velocity(a, P) - rotorsim::panel::source_velocity(b, P)).norm(), 1e-14);
}

TEST(PanelKernel, QuadWithARepeatedCornerIsATriangle) {
  const Vector3d q[4] = {{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const Panel p = make_panel(q, 4);
  EXPECT_EQ(p.n_vertices, 3);
  EXPECT_NEAR(p.area, 0.5, 1e-15);
  EXPECT_NEAR(p.centroid.x(), 1.0 / 3.0, 1e-15);
  // Second moments of the right triangle about its centroid: Ixx = Iyy = 1/36, Ixy = -1/72.
  EXPECT_NEAR(p.Ixx + p.Iyy, 2.0 / 36.0, 1e-15);
}
