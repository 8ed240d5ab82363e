// The aircraft configuration -> aircraft::AircraftOptions (see aircraft_options.hpp).
#include "rotorsim/config/aircraft_options.hpp"

#include "rotorsim/config/fuselage_flow_build.hpp"
#include "rotorsim/config/mesh_file.hpp"
#include "rotorsim/config/rotor_config.hpp"
#include "rotorsim/core/errors.hpp"
#include "rotorsim/inflow/state_set.hpp"
#include "rotorsim/math/atmosphere.hpp"

#include <fmt/format.h>

#include <filesystem>

namespace rotorsim::config {

std::string parse_fuselage_switch(const std::string& value, const std::string& option) {
  if (value == "off" || value == "direct" || value == "neumann") return value;
  throw InputError(fmt::format("{}: expected off, direct or neumann, got '{}'", option, value));
}

namespace {

rotor::ControlRange range_of(const ControlRangeConfig& c) { return {c.at_0_pct_rad, c.at_100_pct_rad}; }

// The rotor sections of the aircraft file in the form load_rotor_config gives them (rotor_model: the switches).
RotorConfig rotor_config_of(const AircraftConfig& c, const AircraftSwitches& s) {
  RotorConfig r{
      .name = c.name,
      .source_file = c.source_file,
      .environment = c.environment,
      .main_rotor = c.main_rotor,
      .blade = c.blade,
      .aero = c.aero,
      .inflow = c.inflow,
      .fuselage_mesh = c.fuselage_mesh,
      .fuselage_mesh_location = c.source_file + ": fuselage_mesh",
      .rotor_model = c.rotor_model,  // the file's `rotor_model:` (defaults without it), then the switches
  };
  if (s.wake_distortion) r.inflow.wake_distortion = *s.wake_distortion;
  if (s.n_elements != 0) {
    if (s.n_elements < 4 || s.n_elements > 100)
      throw InputError(fmt::format("--elements: expected 4 to 100 blade elements per blade, got {}", s.n_elements));
    r.rotor_model.n_elements = s.n_elements;
  }
  if (s.modes_per_dof) {
    for (int k = 0; k < 3; ++k) {
      const int m = (*s.modes_per_dof)[static_cast<std::size_t>(k)];
      if (m < 0 || m > 10)
        throw InputError(fmt::format("--modes: expected 0 to 10 modes per degree of freedom (flap, lag, torsion), "
                                     "got {} for the {}", m, k == 0 ? "flap" : k == 1 ? "lag" : "torsion"));
    }
    r.rotor_model.modes_per_dof = *s.modes_per_dof;
  }
  return r;
}

void check_state_count(int states) {
  if (states == 0) return;
  try {
    inflow::preset_for_state_count(states);
  } catch (const InputError& e) {
    throw InputError(fmt::format("--states: {}", e.what()));
  }
}

void check_mesh_file(const std::string& path) {
  if (!path.empty() && !std::filesystem::is_regular_file(path))
    throw InputError(fmt::format("--mesh: expected a mesh file (.obj, .stl, ...), got '{}' (no such file)", path));
}

}  // namespace

RotorConfig wind_tunnel_rotor_config(const AircraftConfig& c, const AircraftSwitches& s) {
  check_state_count(s.inflow_states);
  RotorConfig r = rotor_config_of(c, s);
  check_mesh_file(s.mesh_path);
  if (!s.mesh_path.empty() && r.fuselage_mesh) r.fuselage_mesh->mesh_path = s.mesh_path;
  return r;
}

AircraftBuild build_aircraft_options(const AircraftConfig& c, const AircraftSwitches& s) {
  AircraftBuild b;
  b.fuselage_method = s.fuselage.empty() ? c.fuselage_mesh.method : parse_fuselage_switch(s.fuselage);
  check_state_count(s.inflow_states);
  aircraft::AircraftOptions& o = b.options;

  // Main rotor: the wind-tunnel mapping of the same sections (one mapping), then put on the aircraft's hub and
  // shaft (the tunnel's rotor sits at the body origin with the shaft along body z).
  const RotorConfig rc = rotor_config_of(c, s);
  o.main_rotor = wind_tunnel_rotor_options(rc, s.inflow_states);
  o.main_rotor.hub.hub_position_body_m = c.main_rotor.hub_position_m;
  o.main_rotor.hub.shaft_tilt_forward_rad = c.main_rotor.shaft_tilt_forward_rad;
  b.inflow_states = inflow::state_count(o.main_rotor.peters_he.max_harmonic, o.main_rotor.peters_he.max_power);

  // Tail rotor (config tail_rotor: [H][C]). Its speed is geared to the main rotor's.
  const TailRotorConfig& t = c.tail_rotor;
  o.tail_rotor.n_blades = t.n_blades;
  o.tail_rotor.radius_m = t.radius_m;
  o.tail_rotor.chord_m = t.chord_m;
  o.tail_rotor.gear_ratio = t.omega_rad_s / c.main_rotor.omega_rad_s;
  o.tail_rotor.linear_twist_rad = t.linear_twist_rad;
  o.tail_rotor.delta3_rad = t.delta3_rad;
  o.tail_rotor.lift_slope_per_rad = t.lift_slope_per_rad;
  o.tail_rotor.profile_drag_delta0 = t.profile_drag_delta0;
  o.tail_rotor.profile_drag_delta2 = t.profile_drag_delta2;
  o.tail_rotor.hub_position_body_m = t.hub_position_m;
  o.tail_rotor.thrust_axis_body = t.thrust_axis_body;

  // Empennage: the stabiliser lifts along body z, the fin along body y (their normals).
  const auto surface = [](const SurfaceConfig& sc, const Eigen::Vector3d& normal) {
    aircraft::LiftingSurfaceOptions l;
    l.area_m2 = sc.area_m2;
    l.lift_slope_per_rad = sc.lift_slope_per_rad;
    l.incidence_rad = sc.incidence_rad;
    l.position_body_m = sc.position_m;
    l.normal_body = normal;
    return l;
  };
  o.horizontal_stabiliser = surface(c.horizontal_stabiliser, Eigen::Vector3d::UnitZ());
  o.vertical_fin = surface(c.vertical_fin, Eigen::Vector3d::UnitY());

  // Fuselage loads: the Helisim polynomials at their reference speed, made at sea-level ISA density [H].
  const FuselagePolynomialsConfig& fp = c.fuselage_polynomials;
  o.fuselage.polynomials = {fp.reference_speed_m_s, fp.X_N_vs_alpha, fp.Y_N_vs_beta, fp.Z_N_vs_alpha,
                            fp.M_N_m_vs_alpha, fp.N_N_m_vs_beta};
  o.fuselage.density_reference_kg_m3 = math::isa_atmosphere(0.0).density_kg_m3;
  o.fuselage_wake.enabled = c.fuselage_wake.enabled;
  o.fuselage_wake.edge_half_width_m = c.fuselage_wake.edge_half_width_m;
  for (const FuselageWakePointConfig& p : c.fuselage_wake.points) o.fuselage_wake.points.push_back({p.position_m, p.weight});

  o.mass = {c.mass.mass_kg, c.mass.Ixx_kg_m2, c.mass.Iyy_kg_m2, c.mass.Izz_kg_m2, c.mass.Ixz_kg_m2};
  o.gravity_m_s2 = c.environment.gravity_m_s2;
  o.main_rigging = {range_of(c.controls.collective), range_of(c.controls.longitudinal_cyclic),
                    range_of(c.controls.lateral_cyclic)};
  o.pedal = range_of(c.controls.pedal);

  // The fuselage flow at the blades: the file's mesh in body axes (its own transform), on the rotor's grid.
  if (b.fuselage_method != "off") {
    FuselageMeshConfig fm = c.fuselage_mesh;
    if (!s.mesh_path.empty()) {
      check_mesh_file(s.mesh_path);
      fm.mesh_path = s.mesh_path;
    }
    panel::SurfaceMesh mesh = load_mesh(fm.mesh_path, mesh_transform(fm));
    RotorFuselageFlow flow = build_rotor_fuselage(std::move(mesh), fm, o.main_rotor, b.fuselage_method,
                                                  fmt::format("{}: fuselage_mesh: '{}'", c.source_file, fm.mesh_path));
    o.main_rotor.fuselage = flow.op;
    b.fuselage_panels = flow.n_panels;
    b.mesh_report = flow.mesh_report;
  }
  return b;
}

}  // namespace rotorsim::config
