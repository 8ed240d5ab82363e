// Fuselage flow model assembly from configuration (see fuselage_flow_build.hpp).
#include "rotorsim/config/fuselage_flow_build.hpp"

#include "rotorsim/config/build_limits.hpp"
#include "rotorsim/config/mesh_file.hpp"
#include "rotorsim/core/errors.hpp"

#include <fmt/format.h>

namespace rotorsim::config {

using namespace rotorsim::panel;

MeshTransform mesh_transform(const FuselageMeshConfig& c) {
  MeshTransform T;
  T.scale = c.scale;
  T.rotation_rad = c.rotation_rad;
  T.translation_m = c.translation_m;
  return T;
}

RotorPlaneCase rotor_plane_case(const RotorPlaneCaseConfig& rc, const FuselageMeshConfig& fm) {
  RotorPlaneCase c;
  c.free_stream_m_s = rc.free_stream_m_s;
  c.fuselage_incidence_rad = rc.fuselage_incidence_rad;
  c.tip_path_plane_incidence_rad = rc.tip_path_plane_incidence_rad;
  c.rotor_radius_m = rc.rotor_radius_m;
  c.hub_paper_m = rc.rotor_radius_m * rc.hub_position_over_R;
  c.root_m = rc.root_m;
  c.n_radial = fm.n_radial;
  c.n_azimuth = fm.n_azimuth;
  return c;
}

FuselageFlowModel build_fuselage_flow(const FuselageMeshConfig& c, const MainRotorConfig& rotor) {
  if (c.method == "off")
    throw InputError("fuselage_mesh.method: expected direct or neumann to build the fuselage-flow operator, got off (the "
                     "file flies without fuselage interaction; pass the method explicitly)");
  SurfaceMesh mesh = load_mesh(c.mesh_path, mesh_transform(c));
  FuselageFlowModel m;
  MeshCheckOptions opt;
  opt.warp_split_threshold = c.warp_split_threshold;
  std::vector<Panel> panels = build_panels(mesh, &m.mesh_report, opt);
  m.n_panels = panels.size();
  RotorDiscGrid g;
  g.radial_stations_m = fuselage_grid_radial_stations_m(c, rotor.radius_m, rotor.root_cutout_m);
  g.n_azimuth = c.n_azimuth;
  g.n_skew = c.n_skew;
  g.rotor_radius_m = rotor.radius_m;
  g.hub_position_m = rotor.hub_position_m;
  g.shaft_tilt_forward_rad = rotor.shaft_tilt_forward_rad;
  g.counterclockwise_from_above = rotor.rotation == RotationDirection::CounterClockwiseFromAbove;
  const SourceMethod method = parse_source_method(c.method);
  guarded_panel_build(fmt::format("fuselage_mesh '{}'", c.mesh_path),
                      estimate_panel_build(panels.size(), method == SourceMethod::Neumann,
                                           g.radial_stations_m.size() * static_cast<std::size_t>(g.n_azimuth), g.n_skew),
                      [&] {
                        const SourceBody body(std::move(panels), method);
                        m.setup_bytes = body.memory_bytes();
                        m.op = RotorPlaneOperator(body, g);
                      });
  return m;
}

}  // namespace rotorsim::config
