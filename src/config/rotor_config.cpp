// Rotor-only configuration, its mapping onto rotor::RotorOptions and the wind-tunnel fuselage operator
// (see rotor_config.hpp).
#include "rotorsim/config/rotor_config.hpp"
#include "rotorsim/config/build_limits.hpp"

#include "rotorsim/config/mesh_file.hpp"
#include "rotorsim/core/errors.hpp"
#include "rotorsim/inflow/state_set.hpp"
#include "rotorsim/math/atmosphere.hpp"
#include "rotorsim/math/units.hpp"
#include "rotorsim/panel/source_body.hpp"
#include "rotorsim/rotor/span_quadrature.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace rotorsim::config {

RotorModelConfig parse_rotor_model(const ConfigNode& n) {
  n.expect_keys({"n_elements", "element_spacing", "modes_per_dof", "damping_ratio", "dt_s", "steps_per_frame",
                  "quasi_static_beyond_nyquist", "root_inertia_points", "implicit_wake_coupling", "long_step_threshold_deg",
                  "tension_from_loads", "inflow_forcing_extrapolated",
                  "inflow_forcing_extrapolated_max_radial_index"});
  RotorModelConfig c;
  if (n.has("n_elements")) c.n_elements = n.integer("n_elements", 1, 200);
  if (n.has("element_spacing"))
    c.spacing = n.choice("element_spacing", {"equal_annuli", "equal_width"}) == "equal_width"
                    ? rotor::ElementSpacing::EqualWidth
                    : rotor::ElementSpacing::EqualAnnuli;
  static constexpr std::array<std::string_view, 3> kDof = {"flap", "lag", "torsion"};
  if (n.has("modes_per_dof")) {
    const ConfigNode m = n.child("modes_per_dof");
    m.expect_keys({"flap", "lag", "torsion"});
    for (std::size_t d = 0; d < 3; ++d)
      if (m.has(kDof[d])) c.modes_per_dof[d] = m.integer(kDof[d], 0, 20);
  }
  if (n.has("damping_ratio")) {
    const ConfigNode m = n.child("damping_ratio");
    m.expect_keys({"flap", "lag", "torsion"});
    for (std::size_t d = 0; d < 3; ++d)
      if (m.has(kDof[d])) c.damping_ratio[d] = m.number(kDof[d], Range::closed(0.0, 1.0));
  }
  if (n.has("dt_s")) c.dt_s = n.number("dt_s", Range::open_closed(0.0, 0.02));
  if (n.has("steps_per_frame")) c.steps_per_frame = n.integer("steps_per_frame", 1, 16);
  if (n.has("quasi_static_beyond_nyquist")) c.quasi_static_beyond_nyquist = n.boolean("quasi_static_beyond_nyquist");
  if (n.has("root_inertia_points")) c.root_inertia_points = n.integer("root_inertia_points", 0, 50);
  if (n.has("implicit_wake_coupling")) c.implicit_wake_coupling = n.boolean("implicit_wake_coupling");
  if (n.has("tension_from_loads")) c.tension_from_loads = n.boolean("tension_from_loads");
  if (n.has("inflow_forcing_extrapolated")) c.inflow_forcing_extrapolated = n.boolean("inflow_forcing_extrapolated");
  if (n.has("inflow_forcing_extrapolated_max_radial_index"))
    c.inflow_forcing_extrapolated_max_radial_index = n.integer("inflow_forcing_extrapolated_max_radial_index", 1, 99);
  if (n.has("long_step_threshold_deg")) c.long_step_threshold_deg = n.number("long_step_threshold_deg", Range::closed(1.0, 180.0));
  return c;
}

int rotor_steps_needed_for_wake(int /*max_harmonic*/, int max_power) {
  // Measured on config/bo105.yaml (docs/rotor.md, "96 states: the rotor's own step"): (8, 13) and (8, 14) diverge at
  // 2 ms for mu 0.05-0.36, (8, 12) and below stay bounded; at 1 ms (8, 14) is bounded. P >= 13 errs on the safe side
  // ((4, 14) was bounded at 2 ms too).
  return max_power >= 13 ? 2 : 1;
}

RotorConfig load_rotor_config(const std::string& path, std::vector<ConfigNode::Resolved>* resolved) {
  const ConfigNode root = ConfigNode::load_file(path);
  // The rotor sections, plus the aircraft-only ones an aircraft file has (allowed, not read here).
  root.expect_keys({"schema_version", "name", "environment", "main_rotor", "blade", "aero", "inflow",
                    "fuselage_mesh", "rotor_model", "mass", "tail_rotor", "horizontal_stabiliser", "vertical_fin",
                    "fuselage_polynomials", "fuselage_wake", "controls", "executive"});
  root.integer("schema_version", 1, 1);
  const MainRotorConfig main_rotor = parse_main_rotor(root.child("main_rotor"));
  const ConfigNode blade = root.child("blade");
  // Designated initialisers run in member order, so sections are read (and fail) top to bottom.
  RotorConfig c{
      .name = root.string("name"),
      .source_file = path,
      .environment = parse_environment(root.child("environment")),
      .main_rotor = main_rotor,
      .blade = parse_blade_section(blade, main_rotor.radius_m, main_rotor.omega_rad_s),
      .aero = parse_aero(root.child("aero")),
      .inflow = parse_inflow(root.child("inflow")),
      .fuselage_mesh = std::nullopt,
      .fuselage_mesh_location = {},
      .rotor_model = {},
  };
  if (c.blade.description.root_offset_m > c.main_rotor.root_cutout_m)
    blade.fail_at("root_offset_m",
                  fmt::format("a root offset not beyond main_rotor.root_cutout_m = {:g} m (the aerodynamic blade "
                              "starts on the flexible blade)",
                              c.main_rotor.root_cutout_m),
                  fmt::format("{:g} m", c.blade.description.root_offset_m));
  if (const auto f = root.optional_child("fuselage_mesh")) {
    c.fuselage_mesh = parse_fuselage_mesh(*f);
    c.fuselage_mesh_location = f->location();
  }
  if (const auto m = root.optional_child("rotor_model")) c.rotor_model = parse_rotor_model(*m);
  if (resolved) *resolved = root.resolved();
  return c;
}

inflow::PetersHeOptions peters_he_options(const InflowConfig& c) {
  inflow::PetersHeOptions po;
  po.max_harmonic = c.max_harmonic;
  po.max_power = c.max_power;
  po.distortion.enabled = c.wake_distortion;
  if (c.curvature_gain_constant) po.distortion.curvature_gain_constant = *c.curvature_gain_constant;
  else po.distortion.curvature_gain_schedule.emplace(c.curvature_gain_airspeed_m_s, c.curvature_gain_values);
  po.distortion.tau_x_coefficient = c.tau_x_coefficient;
  po.distortion.tau_s_coefficient = c.tau_s_coefficient;
  po.distortion.tau_r_coefficient = c.tau_r_coefficient;
  po.distortion.curvature_denominator_min = c.curvature_denominator_min;
  po.skew_refresh_tolerance = c.skew_refresh_tolerance;
  po.min_mass_flow = c.mass_flow_floor;
  return po;
}

AirConfig air_of(const EnvironmentConfig& e) {
  // ISO 2533 ISA at the geopotential altitude with the temperature offset (parse_environment keeps the
  // altitude in [-500, 20000] m, the range math::isa_atmosphere covers).
  const math::IsaState s = math::isa_atmosphere(e.altitude_m, e.isa_temperature_offset_K);
  return {s.density_kg_m3, s.speed_of_sound_m_s};
}

rotor::RotorOptions wind_tunnel_rotor_options(const RotorConfig& c, int peters_he_states, double omega_rad_s) {
  const MainRotorConfig& m = c.main_rotor;
  rotor::RotorOptions o;
  o.n_blades = m.n_blades;
  o.radius_m = m.radius_m;
  o.root_offset_m = c.blade.description.root_offset_m;
  o.root_cutout_m = m.root_cutout_m;
  o.chord_m = m.chord_m;
  o.linear_twist_rad = m.linear_twist_rad;  // the blade table's pretwist takes precedence (rotor_setup.cpp)
  o.omega_rad_s = omega_rad_s > 0.0 ? omega_rad_s : m.omega_rad_s;
  o.hub.hub_position_body_m = Eigen::Vector3d::Zero();  // the tunnel's body origin is the hub (see the header)
  o.hub.shaft_tilt_forward_rad = 0.0;                   // and its axes are the shaft's
  o.hub.rotation = m.rotation == RotationDirection::ClockwiseFromAbove ? rotor::Rotation::ClockwiseFromAbove
                                                                       : rotor::Rotation::CounterClockwiseFromAbove;
  o.precone_rad = m.precone_rad;
  o.n_elements = c.rotor_model.n_elements;
  o.spacing = c.rotor_model.spacing;
  o.blade_description = c.blade.description;
  o.modes_per_dof = c.rotor_model.modes_per_dof;
  o.damping_ratio = c.rotor_model.damping_ratio;
  o.airfoil = c.aero.blade_airfoil;
  o.lb = c.aero.options;
  o.inflow = rotor::InflowChoice::PetersHe;
  o.peters_he = peters_he_options(c.inflow);
  if (peters_he_states != 0) {
    const inflow::StatePreset p = inflow::preset_for_state_count(peters_he_states);
    o.peters_he.max_harmonic = p.max_harmonic;
    o.peters_he.max_power = p.max_power;
  }
  const AirConfig air = air_of(c.environment);
  o.density_kg_m3 = air.density_kg_m3;
  o.speed_of_sound_m_s = air.speed_of_sound_m_s;
  o.dt_s = c.rotor_model.dt_s;
  o.quasi_static_beyond_nyquist = c.rotor_model.quasi_static_beyond_nyquist;
  o.root_inertia_points = c.rotor_model.root_inertia_points;
  o.implicit_wake_coupling = c.rotor_model.implicit_wake_coupling;
  o.long_step_threshold_rad = math::deg_to_rad(c.rotor_model.long_step_threshold_deg);
  o.tension_from_loads = c.rotor_model.tension_from_loads;
  o.inflow_forcing_extrapolated = c.rotor_model.inflow_forcing_extrapolated;
  o.inflow_forcing_extrapolated_max_radial_index = c.rotor_model.inflow_forcing_extrapolated_max_radial_index;
  o.steps_per_frame = c.rotor_model.steps_per_frame > 0
                          ? c.rotor_model.steps_per_frame
                          : rotor_steps_needed_for_wake(o.peters_he.max_harmonic, o.peters_he.max_power);
  return o;
}

std::vector<double> element_centres_m(const rotor::RotorOptions& o) {
  // The edges of rotor::ElementSpacing (rotor_model.hpp): equal annuli r_k^2 = r_0^2 + k (R^2 - r_0^2)/n,
  // or equal widths, from the root cut-out to the tip; the centres are the edges' midpoints.
  const int n = o.n_elements;
  const double r0 = o.root_cutout_m, R = o.radius_m;
  std::vector<double> edges(static_cast<std::size_t>(n) + 1);
  for (int k = 0; k <= n; ++k) {
    const double f = static_cast<double>(k) / n;
    edges[static_cast<std::size_t>(k)] =
        o.spacing == rotor::ElementSpacing::EqualAnnuli ? std::sqrt(r0 * r0 + f * (R * R - r0 * r0)) : r0 + f * (R - r0);
  }
  edges.back() = R;
  return rotor::midpoint_quadrature(edges).r_m;
}

panel::SurfaceMesh wind_tunnel_mesh(const RotorConfig& c) {
  if (!c.fuselage_mesh) throw InputError(c.source_file + ": expected a `fuselage_mesh:` section for a fuselage, got none");
  panel::MeshTransform T;
  T.scale = c.fuselage_mesh->scale;
  T.rotation_rad = c.fuselage_mesh->rotation_rad;
  T.translation_m = c.fuselage_mesh->translation_m;
  panel::SurfaceMesh mesh = load_mesh(c.fuselage_mesh->mesh_path, T);
  // The tunnel's body axes: origin at the hub, z down the shaft. The shaft tilted forward by gamma on the
  // body is the body turned nose-up by gamma about the hub in shaft axes: an active rotation about +y
  // (x forward -> (cos gamma, 0, -sin gamma), z down).
  const Eigen::Matrix3d Ry =
      Eigen::AngleAxisd(c.main_rotor.shaft_tilt_forward_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Vector3d& hub = c.main_rotor.hub_position_m;
  for (Eigen::Vector3d& v : mesh.vertices) v = Ry * (v - hub);
  return mesh;
}

void check_mesh_clear_of_disc(const panel::SurfaceMesh& mesh, const rotor::RotorOptions& o, const std::string& where) {
  // The disc: the plane through the hub normal to the shaft (body z here: the tunnel's shaft axes; a tilted
  // shaft of an aircraft's options is taken into account as well), the annulus root_offset_m <= r <= R.
  const double g = o.hub.shaft_tilt_forward_rad;
  const Eigen::Vector3d n(-std::sin(g), 0.0, std::cos(g));  // shaft, downwards
  const Eigen::Vector3d& hub = o.hub.hub_position_body_m;
  const double r_in = o.root_offset_m, R = o.radius_m;
  auto radial = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d d = p - hub;
    return (d - d.dot(n) * n).norm();
  };
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const int nc = mesh.face_size(f);
    // The face's trace in the disc plane: the points where its edges meet the plane (a convex face gives
    // a segment), then whether that segment reaches the annulus (the distance to the axis along a segment
    // is convex: it covers [min over the segment, max at an end]).
    std::vector<Eigen::Vector3d> trace;
    for (int k = 0; k < nc; ++k) {
      const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(mesh.faces[f][static_cast<std::size_t>(k)])];
      const Eigen::Vector3d& b =
          mesh.vertices[static_cast<std::size_t>(mesh.faces[f][static_cast<std::size_t>((k + 1) % nc)])];
      const double da = (a - hub).dot(n), db = (b - hub).dot(n);
      if (da == 0.0) trace.push_back(a);
      if ((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0)) trace.push_back(a + (da / (da - db)) * (b - a));
    }
    if (trace.empty()) continue;
    double r_max = 0.0, r_min = std::numeric_limits<double>::infinity();
    Eigen::Vector3d at = trace.front();
    for (std::size_t i = 0; i < trace.size(); ++i) {
      const double ri = radial(trace[i]);
      if (ri > r_max) r_max = ri;
      if (ri < r_min) { r_min = ri; at = trace[i]; }
      for (std::size_t j = i + 1; j < trace.size(); ++j) {  // closest point of each chord to the axis
        const Eigen::Vector3d u = trace[j] - trace[i];
        const Eigen::Vector3d d = trace[i] - hub;
        const Eigen::Vector3d u_in = u - u.dot(n) * n, d_in = d - d.dot(n) * n;
        const double uu = u_in.squaredNorm();
        const double t = uu > 0.0 ? std::clamp(-d_in.dot(u_in) / uu, 0.0, 1.0) : 0.0;
        const double rt = (d_in + t * u_in).norm();
        if (rt < r_min) { r_min = rt; at = trace[i] + t * u; }
      }
    }
    if (r_min <= R && r_max >= r_in) {
      const Eigen::Vector3d d = at - hub;
      throw InputError(fmt::format(
          "{}: expected a body mesh clear of the rotor disc (the hub plane normal to the shaft, {:g} m <= r <= {:g} m), "
          "got face {} crossing it at r = {:.4g} m (body point {:.4g}, {:.4g}, {:.4g} m, {:.4g} m from the hub); move "
          "the hub (main_rotor.hub_position_m) or the mesh (fuselage_mesh.translation_m)",
          where, r_in, R, f, std::max(r_min, r_in), at.x(), at.y(), at.z(), d.norm()));
    }
  }
}

RotorFuselageFlow build_rotor_fuselage(panel::SurfaceMesh mesh, const FuselageMeshConfig& fm,
                                       const rotor::RotorOptions& o, const std::string& method,
                                       const std::string& where, const std::vector<double>& extra_radii_m) {
  // The method first: a bad switch is refused before any set-up work.
  panel::SourceMethod sm;
  try {
    const std::string m = method.empty() ? fm.method : method;
    if (m == "off")
      throw InputError("fuselage method: expected direct or neumann for the fuselage-flow operator, got off (fuselage_mesh.method)");
    sm = panel::parse_source_method(m);
  } catch (const std::invalid_argument&) {
    throw InputError(fmt::format("fuselage method: expected direct or neumann, got '{}'", method));
  }
  check_mesh_clear_of_disc(mesh, o, where);
  RotorFuselageFlow out;
  panel::MeshCheckOptions opt;
  opt.warp_split_threshold = fm.warp_split_threshold;
  std::vector<panel::Panel> panels = panel::build_panels(mesh, &out.mesh_report, opt);
  out.n_panels = panels.size();
  panel::RotorDiscGrid g;
  g.radial_stations_m = element_centres_m(o);  // the rotor's own stations: lookups at the nodes
  g.n_azimuth = fm.n_azimuth;
  g.n_skew = fm.n_skew;
  g.rotor_radius_m = o.radius_m;
  g.hub_position_m = o.hub.hub_position_body_m;
  g.shaft_tilt_forward_rad = o.hub.shaft_tilt_forward_rad;
  g.counterclockwise_from_above = o.hub.rotation == rotor::Rotation::CounterClockwiseFromAbove;
  const std::size_t nodes = (g.radial_stations_m.size() + extra_radii_m.size()) * static_cast<std::size_t>(g.n_azimuth);
  guarded_panel_build(where, estimate_panel_build(panels.size(), sm == panel::SourceMethod::Neumann, nodes, g.n_skew),
                      [&] {
                        const panel::SourceBody body(std::move(panels), sm);
                        out.op = std::make_shared<const panel::RotorPlaneOperator>(body, g);
                        if (!extra_radii_m.empty()) {
                          g.radial_stations_m = extra_radii_m;
                          out.points_op = std::make_shared<const panel::RotorPlaneOperator>(body, g);
                        }
                      });
  return out;
}

RotorFuselageFlow build_wind_tunnel_fuselage(const RotorConfig& c, const rotor::RotorOptions& o,
                                             const std::string& method, const std::vector<double>& extra_radii_m) {
  panel::SurfaceMesh mesh = wind_tunnel_mesh(c);
  const FuselageMeshConfig& fm = *c.fuselage_mesh;
  return build_rotor_fuselage(std::move(mesh), fm, o, method,
                              fmt::format("{}: fuselage_mesh: '{}'", c.fuselage_mesh_location, fm.mesh_path),
                              extra_radii_m);
}

}  // namespace rotorsim::config
