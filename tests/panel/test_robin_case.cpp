// The paper's §3.1 ROBIN rotor-plane case (config/cases/robin.yaml, both methods): wbar symmetric about
// Y = 0 to round-off, upwash at the disc's leading edge and downwash at its trailing edge, the largest
// ubar over the rotor head (paper §3.1 on Figs 2 and 4); and the eqs 51-53 normalisation.
#include "rotorsim/config/fuselage_flow_build.hpp"
#include "rotorsim/config/fuselage_mesh_config.hpp"
#include "rotorsim/config/mesh_file.hpp"
#include "rotorsim/panel/mesh.hpp"
#include "rotorsim/panel/rotor_plane_case.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace rotorsim::panel;
using rotorsim::config::load_mesh;
using rotorsim::config::mesh_transform;
using rotorsim::config::rotor_plane_case;
using Eigen::Vector3d;

TEST(RotorPlaneCaseNormalisation, Eqs51To53SplitThePerturbationIntoDiscTangentAndNormal) {
  RotorPlaneCase c;
  c.free_stream_m_s = 20.0;
  c.fuselage_incidence_rad = -0.5 * M_PI / 180;
  c.tip_path_plane_incidence_rad = -3.0 * M_PI / 180;
  const double a = disc_tilt_on_body_rad(c);  // -2.5 deg: the disc normal leans forward (towards -X)
  // A perturbation along the disc normal (paper frame: (sin a, 0, cos a)) of 2 m/s, in body axes.
  const Vector3d n_paper(std::sin(a), 0.0, std::cos(a)), t_paper(std::cos(a), 0.0, -std::sin(a));
  const auto body = [](const Vector3d& p) { return Vector3d(-p.x(), p.y(), -p.z()); };
  NormalisedPerturbation q = normalise(c, Vector3d::Zero(), body(2.0 * n_paper));
  EXPECT_NEAR(q.wbar, 0.1, 1e-15);
  EXPECT_NEAR(q.ubar, 0.0, 1e-15);
  q = normalise(c, Vector3d::Zero(), body(3.0 * t_paper + Vector3d(0, 1.0, 0)));
  EXPECT_NEAR(q.ubar, 0.15, 1e-15);
  EXPECT_NEAR(q.vbar, 0.05, 1e-15);
  EXPECT_NEAR(q.wbar, 0.0, 1e-15);
  // The disc grid lies in the tilted plane through the hub: every point's offset is along t or Y.
  c.hub_paper_m = {0.7, 0.0, 0.33};
  c.rotor_radius_m = 1.0;
  const RotorDiscGrid g = case_disc_grid(c);
  for (double psi : {0.0, 1.0, 2.5}) {
    const Vector3d d = Vector3d(-1, 1, -1).asDiagonal() * disc_point_body(g, 0.8, psi) - c.hub_paper_m;
    EXPECT_NEAR(d.dot(n_paper), 0.0, 1e-15);
  }
  EXPECT_NEAR((Vector3d(-1, 1, -1).asDiagonal() * disc_point_body(g, 1.0, 0.0) - c.hub_paper_m - t_paper).norm(), 0.0, 1e-15);
}

TEST(RobinRotorPlaneCase, SymmetricWithUpwashAheadDownwashBehindAndUbarPeakOverTheHub) {
  const std::string file = std::string(ROTORSIM_SOURCE_DIR) + "/config/cases/robin.yaml";
  const auto root = rotorsim::config::ConfigNode::load_file(file);
  const auto fm = rotorsim::config::parse_fuselage_mesh(root.child("fuselage_mesh"));
  const auto rc = rotorsim::config::parse_rotor_plane_case(root.child("rotor_plane_case"));
  SurfaceMesh mesh = load_mesh(fm.mesh_path, mesh_transform(fm));
  MeshReport rep;
  const auto panels = build_panels(mesh, &rep);
  const RotorPlaneCase c = rotor_plane_case(rc, fm);
  const RotorDiscGrid grid = case_disc_grid(c);
  for (SourceMethod method : {SourceMethod::Direct, SourceMethod::Neumann}) {
    const SourceBody body(panels, method);
    const RotorPlaneOperator op(body, grid);
    FuselageOnset onset;
    onset.v_air_body = case_v_air_body(c);
    op.prepare(onset);
    // Mirror symmetry of the grid: psi and 2 pi - psi are mirror images across Y = 0.
    double asym = 0.0, wmax = 0.0;
    for (int i = 0; i < op.n_radial(); ++i)
      for (int k = 1; k < op.n_azimuth(); ++k) {
        const auto P = [&](int kk) { return disc_point_body(grid, grid.radial_stations_m[i], 2 * M_PI * kk / op.n_azimuth()); };
        const double wa = normalise(c, P(k), op.induced_velocity_at_node(onset, i, k)).wbar;
        const double wb = normalise(c, P(op.n_azimuth() - k), op.induced_velocity_at_node(onset, i, op.n_azimuth() - k)).wbar;
        asym = std::max(asym, std::abs(wa - wb));
        wmax = std::max(wmax, std::abs(wa));
      }
    const Eigen::VectorXd sigma = body.strengths(body.onset_normal(onset.v_air_body));
    std::vector<NormalisedPerturbation> y0;
    for (const auto& P : case_line_points(c, 'x', 0.0, 41)) y0.push_back(normalise(c, P, body.induced_velocity(P, sigma)));
    const auto peak = std::max_element(y0.begin(), y0.end(), [](auto& a, auto& b) { return a.ubar < b.ubar; });
    std::printf("ROBIN %s (%zu panels): max |wbar(psi) - wbar(-psi)| %.1e of max |wbar| %.4f (tol 1e-12); "
                "Y=0 line: wbar leading edge X=%.3f m %+.4f, trailing edge X=%.3f m %+.4f; ubar peak %+.4f at X=%.3f m "
                "(hub X=%.3f m)\n", to_string(method), panels.size(), asym, wmax, y0.front().X_m, y0.front().wbar,
                y0.back().X_m, y0.back().wbar, peak->ubar, peak->X_m, c.hub_paper_m.x());
    EXPECT_LT(asym, 1e-12);
    EXPECT_GT(y0.front().wbar, 0.0) << "upwash at the disc leading edge";
    EXPECT_LT(y0.back().wbar, 0.0) << "downwash at the disc trailing edge";
    EXPECT_NEAR(peak->X_m, c.hub_paper_m.x(), 0.15 * c.rotor_radius_m) << "ubar strongest over the rotor head";
  }
}
