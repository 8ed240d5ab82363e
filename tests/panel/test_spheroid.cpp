// Validation on a prolate spheroid of fineness 4 (panel_method.md §4-§5): Neumann against Lamb's exact
// solution in axial and cross flow, and the direct method against exact x (2 - alpha)/2.
#include "analytic_flows.hpp"

#include "rotorsim/panel/shapes.hpp"
#include "rotorsim/panel/source_body.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace rotorsim::panel;
using rotorsim::panel::test::Ellipsoid;
using Eigen::Vector3d;

namespace {

constexpr double kA = 1.0, kB = 0.25;

// A plane one body radius above the top of the body (z = 2 b), x in [-1.2, 1.2] a, y in [-2, 2] b.
std::vector<Vector3d> plane_points() {
  std::vector<Vector3d> p;
  for (int i = 0; i <= 24; ++i)
    for (int j = 0; j <= 4; ++j) p.emplace_back(-1.2 + 0.1 * i, -0.5 + 0.25 * j, 2.0 * kB);
  return p;
}

double field_error(const SourceBody& body, const Eigen::VectorXd& sigma, const Ellipsoid& e, int axis,
                   double scale_exact) {
  double num = 0, den = 0;
  for (const auto& P : plane_points()) {
    const Vector3d ve = scale_exact * e.perturbation(P, axis, 1.0);
    num += (body.induced_velocity(P, sigma) - ve).squaredNorm();
    den += ve.squaredNorm();
  }
  return std::sqrt(num / den);
}

}  // namespace

TEST(SpheroidExact, LambCoefficientsMatchTheClosedForm) {
  const Ellipsoid e(kA, kB, kB);
  const double ecc = std::sqrt(1 - kB * kB / (kA * kA));
  const double alpha = 2 * (1 - ecc * ecc) / std::pow(ecc, 3) * (0.5 * std::log((1 + ecc) / (1 - ecc)) - ecc);
  std::printf("fineness 4: alpha_x quadrature %.6f closed form %.6f; alpha sum %.12f; K_axial %.4f K_cross %.4f\n",
              e.alpha(0), alpha, e.alpha(0) + e.alpha(1) + e.alpha(2), e.K(0), e.K(2));
  EXPECT_NEAR(e.alpha(0), alpha, 1e-10);
  EXPECT_NEAR(e.alpha(0) + e.alpha(1) + e.alpha(2), 2.0, 1e-10);
  EXPECT_NEAR(e.K(0), 1.082, 1e-3);  // panel_method.md §4 table
  EXPECT_NEAR(e.K(2), 1.860, 1e-3);
}

TEST(SpheroidNeumannAndDirect, AxialAndCrossFlowAgainstLamb) {
  const Ellipsoid e(kA, kB, kB);
  // Panels sized to the local curvature: 36 intervals along the axis, 64 around (the circumferential
  // curvature 1/b = 4 is 16 times the axial one at the equator; cross-flow error scales with it).
  SurfaceMesh mesh = make_ellipsoid(36, 64, kA, kB, kB);
  MeshReport rep;
  auto panels = build_panels(mesh, &rep);
  ASSERT_EQ(rep.n_open_edges, 0u);
  SourceBody neumann(panels, SourceMethod::Neumann), direct(panels, SourceMethod::Direct);
  for (int axis : {0, 2}) {
    Vector3d V = Vector3d::Zero();
    V(axis) = 1.0;
    const Eigen::VectorXd sn = neumann.strengths(neumann.onset_normal(V));
    const Eigen::VectorXd sd = direct.strengths(direct.onset_normal(V));
    const double en = field_error(neumann, sn, e, axis, 1.0);
    const double ratio = (2.0 - e.alpha(axis)) / 2.0;
    const double ed = field_error(direct, sd, e, axis, ratio);
    double flux = 0, abs_flux = 0;
    for (std::size_t i = 0; i < panels.size(); ++i) {
      flux += sn(static_cast<Eigen::Index>(i)) * panels[i].area;
      abs_flux += std::abs(sn(static_cast<Eigen::Index>(i))) * panels[i].area;
    }
    std::printf("spheroid 4:1 %s flow, %zu panels: neumann field err %.2f%% (tol 2.5%%); direct vs exact x "
                "(2-alpha)/2 = %.4f: err %.2f%% (tol 2%%); neumann net flux %.1e\n",
                axis == 0 ? "axial" : "cross", panels.size(), 100 * en, ratio, 100 * ed, flux / abs_flux);
    EXPECT_LT(en, 0.025);
    EXPECT_LT(ed, 0.02);
    EXPECT_LT(std::abs(flux / abs_flux), 1e-3);
  }
}
