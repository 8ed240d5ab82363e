// ROBIN geometry against the check table computed from the corrected coefficients, and the generated
// mesh: closed, outward, mirror-symmetric, near the requested panel count, enclosing the body's volume.
#include "rotorsim/panel/robin.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

using namespace rotorsim::panel;

TEST(RobinGeometry, SectionsMatchTheCheckTableOfTheCorrectedCoefficients) {
  std::ifstream in(std::string(ROTORSIM_SOURCE_DIR) + "/tests/panel/data/robin_sections_computed.csv");
  ASSERT_TRUE(in.good());
  std::string line;
  std::getline(in, line);
  int rows = 0;
  double worst = 0.0;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string comp, cell;
    std::getline(ss, comp, ',');
    double v[8];
    for (double& d : v) {
      std::getline(ss, cell, ',');
      d = std::stod(cell);
    }
    const double x = v[0];
    RobinSection s{};
    if (comp == "fuselage") {
      s = robin_fuselage_section(x);
    } else {
      const auto p = robin_pylon_section(x);
      ASSERT_TRUE(p.has_value()) << x;
      s = *p;
    }
    const double got[8] = {x, s.H, s.W, s.Z0, s.N, s.Z0 + 0.5 * s.H, s.Z0 - 0.5 * s.H, 0.5 * s.W};
    for (int k = 1; k < 8; ++k) worst = std::max(worst, std::abs(got[k] - v[k]));
    ++rows;
  }
  std::printf("ROBIN sections: %d rows of robin_sections_computed.csv, worst |difference| %.2e (tol 6e-5, the "
              "table's 5 decimals)\n", rows, worst);
  EXPECT_EQ(rows, 55);
  EXPECT_LT(worst, 6e-5);
}

TEST(RobinMesh, ClosedOutwardSymmetricAndNearTheRequestedCount) {
  for (int target : {100, 400, 900, 1600, 2500}) {
    RobinMeshInfo info;
    SurfaceMesh m = make_robin_mesh(target, 1.0, &info);
    MeshReport rep;
    const auto panels = build_panels(m, &rep);
    std::printf("ROBIN %4d requested: %zu panels (%d x %d), volume %.5f, open edges %zu, reoriented %zu, "
                "max warp %.4f\n", target, panels.size(), info.n_axial, info.n_around, rep.enclosed_volume,
                rep.n_open_edges, rep.n_faces_reoriented + rep.n_components_inverted, rep.max_warp);
    EXPECT_EQ(rep.n_open_edges, 0u);
    EXPECT_EQ(rep.n_nonmanifold_edges, 0u);
    EXPECT_EQ(rep.n_faces_reoriented + rep.n_components_inverted, 0u);
    EXPECT_NEAR(static_cast<double>(panels.size()), target, 0.12 * target);
    // Mirror symmetry: every vertex has its image (y -> -y) exactly.
    for (const auto& v : m.vertices) {
      bool found = false;
      for (const auto& w : m.vertices)
        if (w.x() == v.x() && w.y() == -v.y() && w.z() == v.z()) found = true;
      ASSERT_TRUE(found);
    }
  }
}

TEST(RobinMesh, VolumeConvergesToTheAnalyticBody) {
  // Reference: the fuselage alone, integrating the superellipse section area H W Gamma(1+1/N)^2/Gamma(1+2/N).
  double v_fus = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double x = 2.0 * (i + 0.5) / n;
    const RobinSection s = robin_fuselage_section(x);
    v_fus += s.H * s.W * std::pow(std::tgamma(1 + 1 / s.N), 2) / std::tgamma(1 + 2 / s.N) * (2.0 / n);
  }
  // An inscribed polyhedron: the volume grows towards the body's as the mesh is refined.
  double prev = 0.0;
  for (int target : {400, 900, 2500}) {
    SurfaceMesh m = make_robin_mesh(target, 1.0);
    MeshReport rep;
    build_panels(m, &rep);
    std::printf("ROBIN volume: fuselage alone %.5f, mesh (fuselage + pylon) %.5f at %d panels\n", v_fus,
                rep.enclosed_volume, target);
    EXPECT_GT(rep.enclosed_volume, prev);
    EXPECT_GT(rep.enclosed_volume, 0.97 * v_fus);
    EXPECT_LT(rep.enclosed_volume, 1.15 * v_fus);  // the pylon adds about 10 %
    prev = rep.enclosed_volume;
  }
}
