// Validation on the sphere (panel_method.md §4-§5): Neumann surface speed, off-body field and its
// convergence, Cp_min, zero net source flux; the direct method's exact 2/3 ratio.
#include "analytic_flows.hpp"

#include "rotorsim/panel/shapes.hpp"
#include "rotorsim/panel/source_body.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace rotorsim::panel;
using rotorsim::panel::test::sphere_perturbation;
using Eigen::Vector3d;

namespace {

// Field points on shells r/a = 1.2, 1.5, 2, 3 (a spiral of 60 directions on each).
std::vector<Vector3d> shell_points(double r) {
  std::vector<Vector3d> p;
  const int n = 60;
  for (int k = 0; k < n; ++k) {
    const double z = 1.0 - 2.0 * (k + 0.5) / n, rho = std::sqrt(1 - z * z), ph = 2.399963 * k;
    p.emplace_back(r * Vector3d(rho * std::cos(ph), rho * std::sin(ph), z));
  }
  return p;
}

// || v - v_exact || / || v_exact || over the points (2-norms over the whole set).
double field_error(const SourceBody& body, const Eigen::VectorXd& sigma, const std::vector<Vector3d>& pts,
                   const Vector3d& V, double scale_exact) {
  double num = 0, den = 0;
  for (const auto& P : pts) {
    const Vector3d ve = scale_exact * sphere_perturbation(P, V, 1.0);
    num += (body.induced_velocity(P, sigma) - ve).squaredNorm();
    den += ve.squaredNorm();
  }
  return std::sqrt(num / den);
}

struct Solved {
  int n_panels;
  double h, surf_max, cp_min, flux, field[4];
};

}  // namespace

TEST(SphereNeumann, SurfaceSpeedFieldConvergenceAndCpMin) {
  const Vector3d V(1.0, 0.0, 0.0);
  const double shells[4] = {1.2, 1.5, 2.0, 3.0};
  std::vector<Solved> results;
  for (int n : {8, 12, 16, 20}) {
    SurfaceMesh mesh = make_cube_sphere(n, 1.0);
    MeshReport rep;
    auto panels = build_panels(mesh, &rep);
    ASSERT_EQ(rep.n_open_edges, 0u);
    SourceBody body(panels, SourceMethod::Neumann);
    const Eigen::VectorXd sigma = body.strengths(body.onset_normal(V));
    const auto vs = body.surface_induced_velocity(sigma);
    Solved s{static_cast<int>(body.size()), 0, 0, 1e9, 0, {}};
    double area = 0, abs_flux = 0;
    for (std::size_t i = 0; i < body.size(); ++i) {
      const Panel& p = body.panels()[i];
      const Vector3d vt = V + vs[i];
      const double sin_th = std::sqrt(std::max(0.0, 1.0 - std::pow(p.centroid.normalized().x(), 2)));
      s.surf_max = std::max(s.surf_max, std::abs(vt.norm() - 1.5 * sin_th));
      s.cp_min = std::min(s.cp_min, 1.0 - vt.squaredNorm());
      s.flux += sigma(static_cast<Eigen::Index>(i)) * p.area;
      abs_flux += std::abs(sigma(static_cast<Eigen::Index>(i))) * p.area;
      area += p.area;
    }
    s.flux /= abs_flux;
    s.h = std::sqrt(area / body.size());
    for (int k = 0; k < 4; ++k) s.field[k] = field_error(body, sigma, shell_points(shells[k]), V, 1.0);
    std::printf("sphere neumann %4d panels h=%.4f: surface speed max err %.4f U, Cp_min %.4f, net flux %.1e, "
                "field err r/a=1.2 %.2f%% 1.5 %.2f%% 2 %.2f%% 3 %.2f%%\n",
                s.n_panels, s.h, s.surf_max, s.cp_min, s.flux, 100 * s.field[0], 100 * s.field[1],
                100 * s.field[2], 100 * s.field[3]);
    results.push_back(s);
  }
  for (const auto& s : results) {
    if (s.n_panels >= 1000) {
      EXPECT_LT(s.surf_max, 0.005) << "surface speed within 0.5 % of 1.5 U sin(theta) at >= 1000 panels";
      EXPECT_NEAR(s.cp_min, -1.25, 0.02) << "Cp_min -> -1.25";
    }
    EXPECT_LT(std::abs(s.flux), 1e-3) << "closed body: net source flux ~ 0";
  }
  const Solved& f = results.back();
  for (int k = 0; k < 4; ++k) {
    EXPECT_LT(f.field[k], 0.025) << "field within 2.5 % at >= 2000 panels, r/a = " << shells[k];
    // First order in h: err/h tends to a finite limit. On these meshes err = c1 h + c2 h^2 with c2 < 0
    // (pre-asymptotic), so the local order climbs towards 1 (0.75 -> 0.85) while err/h rises with
    // increments that shrink at each refinement; panel_method.md §4 reports the same O(h) behaviour.
    std::printf("field r/a = %.1f: err/h =", shells[k]);
    std::vector<double> eh, inc;
    for (const auto& s : results) eh.push_back(s.field[k] / s.h), std::printf(" %.2f", eh.back());
    for (std::size_t i = 1; i < eh.size(); ++i) inc.push_back(eh[i] - eh[i - 1]);
    const Solved& c = results[results.size() - 2];
    const double order = std::log(c.field[k] / f.field[k]) / std::log(c.h / f.h);
    std::printf("; increments shrink %.4f -> %.4f; local order on the two finest meshes %.2f (>= 0.8)\n",
                inc.front(), inc.back(), order);
    for (std::size_t i = 1; i < inc.size(); ++i) EXPECT_LT(inc[i], inc[i - 1]);
    EXPECT_LT(inc.back(), 0.5 * inc.front());
    EXPECT_GE(order, 0.8);
  }
}

TEST(SphereDirect, InducedVelocityIsTwoThirdsOfExact) {
  const Vector3d V(0.3, -0.5, 0.8);
  SurfaceMesh mesh = make_cube_sphere(14, 1.0);
  MeshReport rep;
  SourceBody body(build_panels(mesh, &rep), SourceMethod::Direct);
  const Eigen::VectorXd sigma = body.strengths(body.onset_normal(V));
  double flux = 0, abs_flux = 0;
  for (std::size_t i = 0; i < body.size(); ++i) {
    flux += sigma(static_cast<Eigen::Index>(i)) * body.panels()[i].area;
    abs_flux += std::abs(sigma(static_cast<Eigen::Index>(i))) * body.panels()[i].area;
  }
  std::printf("sphere direct %zu panels: net source flux / sum|sigma A| = %.2e (round-off, tol 1e-13)\n", body.size(),
              flux / abs_flux);
  EXPECT_LT(std::abs(flux / abs_flux), 1e-13);
  for (double r : {1.2, 1.5, 2.0, 3.0}) {
    const double e = field_error(body, sigma, shell_points(r), V, 2.0 / 3.0);
    std::printf("sphere direct r/a = %.1f: error against 2/3 x exact %.3f%% (tol 2%%)\n", r, 100 * e);
    EXPECT_LT(e, 0.02);
  }
}
