// Loads config/bo105.yaml-style aircraft files into AircraftConfig, with physical-validity checks.
#include "rotorsim/config/aircraft_config.hpp"

#include "rotorsim/core/errors.hpp"
#include "rotorsim/math/units.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>

#include <cmath>

namespace rotorsim::config {

using math::deg_to_rad;

Eigen::Matrix3d MassConfig::inertia_kg_m2() const {
  Eigen::Matrix3d I;
  // Body axes, x fwd, z down; the product of inertia enters with a minus sign (I_xz = ∫ x z dm).
  I << Ixx_kg_m2, 0.0, -Ixz_kg_m2,
       0.0, Iyy_kg_m2, 0.0,
       -Ixz_kg_m2, 0.0, Izz_kg_m2;
  return I;
}

Eigen::Vector3d parse_vector3(const ConfigNode& node, std::string_view key) {
  const ConfigNode v = node.child(key);
  v.expect_keys({"x", "y", "z"});
  return {v.number("x"), v.number("y"), v.number("z")};
}

EnvironmentConfig parse_environment(const ConfigNode& n) {
  n.expect_keys({"altitude_m", "isa_temperature_offset_K", "gravity_m_s2"});
  EnvironmentConfig e;
  // The ISA model implemented covers the troposphere and lower stratosphere (to 20 km).
  e.altitude_m = n.number("altitude_m", Range::closed(-500.0, 20000.0));
  e.isa_temperature_offset_K = n.number("isa_temperature_offset_K", Range::closed(-80.0, 80.0));
  e.gravity_m_s2 = n.number("gravity_m_s2", Range::open_closed(0.0, 30.0));
  return e;
}

MassConfig parse_mass(const ConfigNode& n) {
  n.expect_keys({"mass_kg", "Ixx_kg_m2", "Iyy_kg_m2", "Izz_kg_m2", "Ixz_kg_m2"});
  MassConfig m;
  m.mass_kg = n.number("mass_kg", Range::positive());
  m.Ixx_kg_m2 = n.number("Ixx_kg_m2", Range::positive());
  m.Iyy_kg_m2 = n.number("Iyy_kg_m2", Range::positive());
  m.Izz_kg_m2 = n.number("Izz_kg_m2", Range::positive());
  m.Ixz_kg_m2 = n.number("Ixz_kg_m2");
  // Positive definite (Sylvester on the x-z block) and the triangle inequalities every rigid body obeys.
  const double D = m.Ixx_kg_m2 * m.Izz_kg_m2 - m.Ixz_kg_m2 * m.Ixz_kg_m2;
  if (!(D > 0.0))
    n.fail_at("Ixz_kg_m2", "an inertia matrix that is positive definite (Ixx*Izz - Ixz^2 > 0)",
              fmt::format("Ixx*Izz - Ixz^2 = {:g} kg^2 m^4", D));
  const Eigen::Vector3d principal =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(m.inertia_kg_m2(), Eigen::EigenvaluesOnly).eigenvalues();
  if (principal(0) + principal(1) < principal(2) * (1.0 - 1e-12))
    n.fail("principal moments of inertia obeying the triangle inequality (I1 + I2 >= I3)",
           fmt::format("principal moments {:g}, {:g}, {:g} kg m^2", principal(0), principal(1), principal(2)));
  return m;
}

namespace {

RotationDirection parse_rotation(const ConfigNode& n, std::string_view key) {
  const std::string r = n.choice(key, {"counterclockwise_from_above", "clockwise_from_above"});
  return r == "clockwise_from_above" ? RotationDirection::ClockwiseFromAbove
                                     : RotationDirection::CounterClockwiseFromAbove;
}

TailRotorConfig parse_tail_rotor(const ConfigNode& n) {
  n.expect_keys({"n_blades", "radius_m", "chord_m", "omega_rad_s", "linear_twist_deg", "delta3_deg",
                 "lift_slope_per_rad", "profile_drag_delta0", "profile_drag_delta2", "hub_position_m",
                 "thrust_axis_body"});
  TailRotorConfig t;
  t.n_blades = n.integer("n_blades", 2, 8);
  t.radius_m = n.number("radius_m", Range::positive());
  t.chord_m = n.number("chord_m", Range::positive());
  if (t.chord_m >= t.radius_m) n.fail_at("chord_m", fmt::format("a chord smaller than radius_m = {:g} m", t.radius_m),
                                         fmt::format("{:g} m", t.chord_m));
  t.omega_rad_s = n.number("omega_rad_s", Range::positive());
  t.linear_twist_rad = deg_to_rad(n.number("linear_twist_deg", Range::closed(-45.0, 45.0)));
  t.delta3_rad = deg_to_rad(n.number("delta3_deg", Range::closed(-80.0, 80.0)));
  t.lift_slope_per_rad = n.number("lift_slope_per_rad", Range::open_closed(0.0, 2.0 * M_PI * 1.5));
  t.profile_drag_delta0 = n.number("profile_drag_delta0", Range::non_negative());
  t.profile_drag_delta2 = n.number("profile_drag_delta2", Range::non_negative());
  t.hub_position_m = parse_vector3(n, "hub_position_m");
  t.thrust_axis_body = parse_vector3(n, "thrust_axis_body");
  const double norm = t.thrust_axis_body.norm();
  if (std::abs(norm - 1.0) > 1e-6)
    n.fail_at("thrust_axis_body", "a unit vector", fmt::format("a vector of length {:g}", norm));
  return t;
}

SurfaceConfig parse_surface(const ConfigNode& n) {
  n.expect_keys({"area_m2", "lift_slope_per_rad", "incidence_deg", "position_m"});
  SurfaceConfig s;
  s.area_m2 = n.number("area_m2", Range::positive());
  s.lift_slope_per_rad = n.number("lift_slope_per_rad", Range::open_closed(0.0, 2.0 * M_PI * 1.5));
  s.incidence_rad = deg_to_rad(n.number("incidence_deg", Range::closed(-30.0, 30.0)));
  s.position_m = parse_vector3(n, "position_m");
  return s;
}

FuselagePolynomialsConfig parse_fuselage_polynomials(const ConfigNode& n) {
  n.expect_keys({"reference_speed_m_s", "X_N_vs_alpha_rad", "Y_N_vs_beta_rad", "Z_N_vs_alpha_rad",
                 "M_N_m_vs_alpha_rad", "N_N_m_vs_beta_rad"});
  FuselagePolynomialsConfig f;
  f.reference_speed_m_s = n.number("reference_speed_m_s", Range::positive());
  f.X_N_vs_alpha = n.numbers("X_N_vs_alpha_rad");
  f.Y_N_vs_beta = n.numbers("Y_N_vs_beta_rad");
  f.Z_N_vs_alpha = n.numbers("Z_N_vs_alpha_rad");
  f.M_N_m_vs_alpha = n.numbers("M_N_m_vs_alpha_rad");
  f.N_N_m_vs_beta = n.numbers("N_N_m_vs_beta_rad");
  return f;
}

FuselageWakeConfig parse_fuselage_wake(const ConfigNode& n) {
  n.expect_keys({"enabled", "edge_half_width_m", "points"});
  FuselageWakeConfig w;
  w.enabled = n.boolean("enabled");
  w.edge_half_width_m = n.number("edge_half_width_m", Range::open_closed(0.0, 2.0));
  const ConfigNode points = n.child("points");
  if (!points.is_sequence() || points.size() == 0)
    n.fail_at("points", "a list of at least one point {position_m: {x, y, z}, weight}");
  for (std::size_t i = 0; i < points.size(); ++i) {
    const ConfigNode p = points.at(i);
    p.expect_keys({"position_m", "weight"});
    w.points.push_back({parse_vector3(p, "position_m"), p.number("weight", Range::positive())});
  }
  return w;
}

ControlRangeConfig parse_control(const ConfigNode& n) {
  n.expect_keys({"at_0_pct_deg", "at_100_pct_deg", "travel_m"});
  ControlRangeConfig c;
  c.at_0_pct_rad = deg_to_rad(n.number("at_0_pct_deg", Range::closed(-45.0, 45.0)));
  c.at_100_pct_rad = deg_to_rad(n.number("at_100_pct_deg", Range::closed(-45.0, 45.0)));
  if (c.at_100_pct_rad == c.at_0_pct_rad)
    n.fail_at("at_100_pct_deg", "a blade angle different from at_0_pct_deg (the control must move something)");
  c.travel_m = n.number("travel_m", Range::positive());
  return c;
}

ControlsConfig parse_controls(const ConfigNode& n) {
  n.expect_keys({"collective", "longitudinal_cyclic", "lateral_cyclic", "pedal"});
  return {parse_control(n.child("collective")), parse_control(n.child("longitudinal_cyclic")),
          parse_control(n.child("lateral_cyclic")), parse_control(n.child("pedal"))};
}

}  // namespace

MainRotorConfig parse_main_rotor(const ConfigNode& n) {
  n.expect_keys({"n_blades", "radius_m", "chord_m", "omega_rad_s", "root_cutout_m", "linear_twist_deg",
                 "precone_deg", "shaft_tilt_forward_deg", "hub_position_m", "rotation", "lift_slope_per_rad"});
  MainRotorConfig r;
  r.n_blades = n.integer("n_blades", 2, 8);
  r.radius_m = n.number("radius_m", Range::positive());
  r.chord_m = n.number("chord_m", Range::positive());
  if (r.chord_m >= r.radius_m) n.fail_at("chord_m", fmt::format("a chord smaller than radius_m = {:g} m", r.radius_m),
                                         fmt::format("{:g} m", r.chord_m));
  r.omega_rad_s = n.number("omega_rad_s", Range::positive());
  r.root_cutout_m = n.number("root_cutout_m", Range::non_negative());
  if (r.root_cutout_m >= r.radius_m)
    n.fail_at("root_cutout_m", fmt::format("a root cut-out smaller than radius_m = {:g} m", r.radius_m),
              fmt::format("{:g} m", r.root_cutout_m));
  r.linear_twist_rad = deg_to_rad(n.number("linear_twist_deg", Range::closed(-45.0, 45.0)));
  r.precone_rad = deg_to_rad(n.number("precone_deg", Range::closed(-10.0, 10.0)));
  r.shaft_tilt_forward_rad = deg_to_rad(n.number("shaft_tilt_forward_deg", Range::closed(-20.0, 20.0)));
  r.hub_position_m = parse_vector3(n, "hub_position_m");
  r.rotation = parse_rotation(n, "rotation");
  r.lift_slope_per_rad = n.number("lift_slope_per_rad", Range::open_closed(0.0, 2.0 * M_PI * 1.5));
  // Tip speed beyond Mach 1 at sea level is no helicopter rotor.
  if (r.omega_rad_s * r.radius_m >= 340.0)
    n.fail_at("omega_rad_s", "a tip speed omega_rad_s * radius_m below 340 m/s",
              fmt::format("{:g} m/s", r.omega_rad_s * r.radius_m));
  return r;
}

AircraftConfig load_aircraft_config(const std::string& path, std::vector<ConfigNode::Resolved>* resolved) {
  const ConfigNode root = ConfigNode::load_file(path);
  // Top-level sections; a new module section adds its key here and its parse call below.
  root.expect_keys({"schema_version", "name", "environment", "mass", "main_rotor", "tail_rotor",
                    "horizontal_stabiliser", "vertical_fin", "fuselage_polynomials", "fuselage_wake",
                    "controls", "blade", "executive", "inflow", "fuselage_mesh", "aero", "rotor_model"});
  root.integer("schema_version", 1, 1);  // the only schema so far; a future change bumps it
  const MainRotorConfig main_rotor = parse_main_rotor(root.child("main_rotor"));
  // Designated initialisers run in member order, so sections are read (and fail) top to bottom.
  AircraftConfig a{
      .name = root.string("name"),
      .source_file = path,
      .environment = parse_environment(root.child("environment")),
      .mass = parse_mass(root.child("mass")),
      .main_rotor = main_rotor,
      .tail_rotor = parse_tail_rotor(root.child("tail_rotor")),
      .horizontal_stabiliser = parse_surface(root.child("horizontal_stabiliser")),
      .vertical_fin = parse_surface(root.child("vertical_fin")),
      .fuselage_polynomials = parse_fuselage_polynomials(root.child("fuselage_polynomials")),
      .fuselage_wake = root.has("fuselage_wake") ? parse_fuselage_wake(root.child("fuselage_wake"))
                                                 : FuselageWakeConfig{},
      .controls = parse_controls(root.child("controls")),
      .blade = parse_blade_section(root.child("blade"), main_rotor.radius_m, main_rotor.omega_rad_s),
      .aero = parse_aero(root.child("aero")),
      .inflow = parse_inflow(root.child("inflow")),
      .fuselage_mesh = parse_fuselage_mesh(root.child("fuselage_mesh")),
      .executive = parse_executive(root.child("executive")),
      .rotor_model = {},
  };
  if (const auto m = root.optional_child("rotor_model")) a.rotor_model = parse_rotor_model(*m);
  if (resolved) *resolved = root.resolved();
  return a;
}

}  // namespace rotorsim::config
