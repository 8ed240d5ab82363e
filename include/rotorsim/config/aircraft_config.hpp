// Typed aircraft configuration (the whole of config/bo105.yaml), SI units, angles in radians.
// Loaded once at start-up by load_aircraft_config; the physics receives these values, never files.
#pragma once

#include "rotorsim/config/aero_config.hpp"
#include "rotorsim/config/blade_config.hpp"
#include "rotorsim/config/config_node.hpp"
#include "rotorsim/config/executive_config.hpp"
#include "rotorsim/config/fuselage_mesh_config.hpp"
#include "rotorsim/config/inflow_config.hpp"
#include "rotorsim/config/rotor_model_config.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace rotorsim::config {

struct EnvironmentConfig {
  double altitude_m;
  double isa_temperature_offset_K;
  double gravity_m_s2;
};

struct MassConfig {
  double mass_kg;
  double Ixx_kg_m2, Iyy_kg_m2, Izz_kg_m2, Ixz_kg_m2;  // body axes at the CG
  Eigen::Matrix3d inertia_kg_m2() const;
};

enum class RotationDirection { CounterClockwiseFromAbove, ClockwiseFromAbove };

struct MainRotorConfig {
  int n_blades;
  double radius_m;
  double chord_m;
  double omega_rad_s;
  double root_cutout_m;        // inboard end of the aerodynamic blade
  double linear_twist_rad;     // tip minus root geometric twist
  double precone_rad;
  double shaft_tilt_forward_rad;
  Eigen::Vector3d hub_position_m;  // body axes from the CG (x fwd, y stbd, z down)
  RotationDirection rotation;
  double lift_slope_per_rad;   // 2-D section lift slope used for the Lock number
};

struct TailRotorConfig {
  int n_blades;
  double radius_m;
  double chord_m;
  double omega_rad_s;
  double linear_twist_rad;
  double delta3_rad;
  double lift_slope_per_rad;
  double profile_drag_delta0;
  double profile_drag_delta2;
  Eigen::Vector3d hub_position_m;
  // Thrust direction in body axes: +y pushes the tail to starboard.
  Eigen::Vector3d thrust_axis_body;
};

struct SurfaceConfig {  // horizontal stabiliser or vertical fin
  double area_m2;
  double lift_slope_per_rad;
  double incidence_rad;
  Eigen::Vector3d position_m;
};

// Fuselage forces/moments at the reference speed as polynomials in angle (Padfield App. 4B form):
// F(a) = c0 + c1 a + c2 a^2 + c3 a^3 with a in rad; scaled by dynamic pressure at run time.
struct FuselagePolynomialsConfig {
  double reference_speed_m_s;
  std::vector<double> X_N_vs_alpha, Y_N_vs_beta, Z_N_vs_alpha, M_N_m_vs_alpha, N_N_m_vs_beta;
};

// The main-rotor wake on the fuselage (aircraft/fuselage_wake.hpp): points on the fuselage with their shares of its
// plan area. Absent from a file: off.
struct FuselageWakePointConfig {
  Eigen::Vector3d position_m;
  double weight;
};
struct FuselageWakeConfig {
  bool enabled = false;
  double edge_half_width_m = 0.25;
  std::vector<FuselageWakePointConfig> points;
};

// Linear map from pilot control (% of travel, 0..100) to the blade angle it commands.
struct ControlRangeConfig {
  double at_0_pct_rad;
  double at_100_pct_rad;
  double travel_m;  // stick/pedal travel for reference
  double to_rad(double percent) const { return at_0_pct_rad + (at_100_pct_rad - at_0_pct_rad) * percent / 100.0; }
};

struct ControlsConfig {
  ControlRangeConfig collective, longitudinal_cyclic, lateral_cyclic, pedal;
};

struct AircraftConfig {
  std::string name;
  std::string source_file;
  EnvironmentConfig environment;
  MassConfig mass;
  MainRotorConfig main_rotor;
  TailRotorConfig tail_rotor;
  SurfaceConfig horizontal_stabiliser;
  SurfaceConfig vertical_fin;
  FuselagePolynomialsConfig fuselage_polynomials;
  FuselageWakeConfig fuselage_wake;   // `fuselage_wake:` (optional: absent, off)
  ControlsConfig controls;
  // Module sections (each parsed by its module's config/<section>_config.cpp).
  BladeConfig blade;                  // `blade:`          (config/blade_config.hpp)
  AeroConfig aero;                    // `aero:`           (config/aero_config.hpp)
  InflowConfig inflow;                // `inflow:`         (config/inflow_config.hpp)
  FuselageMeshConfig fuselage_mesh;   // `fuselage_mesh:`  (config/fuselage_mesh_config.hpp)
  ExecutiveConfig executive;          // `executive:`      (config/executive_config.hpp)
  RotorModelConfig rotor_model;       // `rotor_model:`    (optional; config/rotor_model_config.hpp)
};

// Loads and validates an aircraft file; every error is an InputError "file:line:col: key: expected ...".
// `resolved` (optional) receives every value read, for `rotorsim config check`.
AircraftConfig load_aircraft_config(const std::string& path,
                                    std::vector<ConfigNode::Resolved>* resolved = nullptr);

// Parsers of the foundation's sections, reusable by stand-alone files.
EnvironmentConfig parse_environment(const ConfigNode& node);
MassConfig parse_mass(const ConfigNode& node);
// The `main_rotor:` section (also read by load_rotor_config, config/rotor_config.hpp).
MainRotorConfig parse_main_rotor(const ConfigNode& node);
Eigen::Vector3d parse_vector3(const ConfigNode& node, std::string_view key);

}  // namespace rotorsim::config
