// Parser of the `fuselage_mesh:` section (see fuselage_mesh_config.hpp).
#include "rotorsim/config/fuselage_mesh_config.hpp"

#include "rotorsim/config/aircraft_config.hpp"
#include "rotorsim/math/units.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

namespace rotorsim::config {

FuselageMeshConfig parse_fuselage_mesh(const ConfigNode& n) {
  n.expect_keys({"mesh", "scale", "rotation_deg", "translation_m", "method", "warp_split_threshold",
                 "evaluation_grid"});
  FuselageMeshConfig c;
  const std::string mesh = n.string("mesh");
  std::filesystem::path p(mesh);
  if (p.is_relative()) p = std::filesystem::path(n.file()).parent_path() / p;
  c.mesh_path = p.lexically_normal().string();
  if (!std::filesystem::is_regular_file(c.mesh_path))
    n.fail_at("mesh", "an existing mesh file (paths are relative to the configuration file)",
              fmt::format("'{}' (resolved to '{}')", mesh, c.mesh_path));
  c.scale = n.number("scale", Range::positive());
  {
    const ConfigNode r = n.child("rotation_deg");
    r.expect_keys({"x", "y", "z"});
    c.rotation_rad = {math::deg_to_rad(r.number("x", Range::closed(-360.0, 360.0))),
                      math::deg_to_rad(r.number("y", Range::closed(-360.0, 360.0))),
                      math::deg_to_rad(r.number("z", Range::closed(-360.0, 360.0)))};
  }
  {
    const ConfigNode t = n.child("translation_m");
    t.expect_keys({"x", "y", "z"});
    c.translation_m = {t.number("x"), t.number("y"), t.number("z")};
  }
  c.method = n.choice("method", {"direct", "neumann", "off"});  // off: the aircraft without fuselage interaction
  c.warp_split_threshold = n.number("warp_split_threshold", Range::open_closed(0.0, 1.0));
  const ConfigNode g = n.child("evaluation_grid");
  g.expect_keys({"n_radial", "radial_stations_r_over_R", "n_azimuth", "n_skew"});
  if (g.has("radial_stations_r_over_R")) {
    if (g.has("n_radial")) g.fail("either n_radial or radial_stations_r_over_R, not both");
    c.radial_stations_r_over_R = g.numbers("radial_stations_r_over_R", Range::open_closed(0.0, 1.0), 1);
    for (std::size_t i = 1; i < c.radial_stations_r_over_R.size(); ++i)
      if (!(c.radial_stations_r_over_R[i] > c.radial_stations_r_over_R[i - 1]))
        g.fail_at("radial_stations_r_over_R", "strictly increasing stations",
                  fmt::format("{:g} after {:g}", c.radial_stations_r_over_R[i], c.radial_stations_r_over_R[i - 1]));
    c.n_radial = static_cast<int>(c.radial_stations_r_over_R.size());
  } else {
    c.n_radial = g.integer("n_radial", 1, 200);
  }
  c.n_azimuth = g.integer("n_azimuth", 4, 3600);
  c.n_skew = g.integer("n_skew", 2, 181);
  return c;
}

std::vector<double> fuselage_grid_radial_stations_m(const FuselageMeshConfig& c, double R, double root_cutout) {
  std::vector<double> r;
  if (!c.radial_stations_r_over_R.empty()) {
    for (double x : c.radial_stations_r_over_R) r.push_back(x * R);
    return r;
  }
  // Midpoints of equal annuli from the root cut-out to the tip (edges r_k^2 = r0^2 + k (R^2 - r0^2) / n), the
  // rotor's default element centres (rotor/rotor_model.hpp ElementSpacing::EqualAnnuli, span_quadrature.hpp), so the
  // rotor step looks the operator up at its nodes, without radial interpolation.
  const auto edge = [&](int k) { return std::sqrt(root_cutout * root_cutout + k * (R * R - root_cutout * root_cutout) / c.n_radial); };
  for (int i = 0; i < c.n_radial; ++i) r.push_back(0.5 * (edge(i) + (i + 1 == c.n_radial ? R : edge(i + 1))));
  return r;
}

}  // namespace rotorsim::config

namespace rotorsim::config {

RotorPlaneCaseConfig parse_rotor_plane_case(const ConfigNode& n) {
  n.expect_keys({"free_stream_m_s", "fuselage_incidence_deg", "tip_path_plane_incidence_deg", "rotor_radius_m",
                 "hub_position_over_R", "root_m", "methods", "line_points"});
  RotorPlaneCaseConfig c;
  c.free_stream_m_s = n.number("free_stream_m_s", Range::positive());
  c.fuselage_incidence_rad = math::deg_to_rad(n.number("fuselage_incidence_deg", Range::closed(-30.0, 30.0)));
  c.tip_path_plane_incidence_rad =
      math::deg_to_rad(n.number("tip_path_plane_incidence_deg", Range::closed(-30.0, 30.0)));
  c.rotor_radius_m = n.number("rotor_radius_m", Range::positive());
  const ConfigNode h = n.child("hub_position_over_R");
  h.expect_keys({"x", "y", "z"});
  c.hub_position_over_R = {h.number("x"), h.number("y"), h.number("z")};
  c.root_m = n.number("root_m", Range::non_negative());
  if (c.root_m >= c.rotor_radius_m) n.fail_at("root_m", "a value below rotor_radius_m");
  const ConfigNode m = n.child("methods");
  if (!m.is_sequence() || m.size() == 0) n.fail_at("methods", "a list of direct | neumann");
  for (std::size_t i = 0; i < m.size(); ++i) {
    const std::string s = m.at(i).as_string();
    if (s != "direct" && s != "neumann") m.at(i).fail("direct or neumann", s);
    c.methods.push_back(s);
  }
  c.line_points = n.integer("line_points", 2, 10000);
  return c;
}

}  // namespace rotorsim::config
