// Boundary code (config layer): a rotor-only configuration file (e.g. config/model_rotor_robin.yaml) or
// the rotor sections of an aircraft file, mapped onto rotor::RotorOptions, and the fuselage-flow operator
// of the rotor's disc grid for the isolated rotor in a wind tunnel (`rotorsim rotor`, docs/rotor_cli.md).
//
// A rotor file has the sections main_rotor, blade, aero, inflow and environment of the aircraft schema
// (the same keys, the same parsers), an optional fuselage_mesh and an optional rotor_model (element
// count and spacing, modes per DOF, structural damping, time step; each key defaults as documented in
// RotorModelConfig). An aircraft file is accepted too: its aircraft-only sections (mass, tail_rotor,
// controls, ...) are allowed and not read, so `rotorsim rotor --config config/bo105.yaml` works.
#pragma once

#include "rotorsim/config/aero_config.hpp"
#include "rotorsim/config/aircraft_config.hpp"
#include "rotorsim/config/blade_config.hpp"
#include "rotorsim/config/config_node.hpp"
#include "rotorsim/config/fuselage_mesh_config.hpp"
#include "rotorsim/config/inflow_config.hpp"
#include "rotorsim/config/rotor_model_config.hpp"
#include "rotorsim/inflow/peters_he.hpp"
#include "rotorsim/panel/mesh.hpp"
#include "rotorsim/panel/rotor_plane_operator.hpp"
#include "rotorsim/rotor/rotor_model.hpp"

#include <Eigen/Core>

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rotorsim::config {

struct RotorConfig {
  std::string name;
  std::string source_file;
  EnvironmentConfig environment;
  MainRotorConfig main_rotor;
  BladeConfig blade;
  AeroConfig aero;
  InflowConfig inflow;
  std::optional<FuselageMeshConfig> fuselage_mesh;
  std::string fuselage_mesh_location;  // "file:line:col" of the section, for set-up messages
  RotorModelConfig rotor_model;
};

// Loads a rotor file or the rotor sections of an aircraft file; every error is a located InputError.
RotorConfig load_rotor_config(const std::string& path, std::vector<ConfigNode::Resolved>* resolved = nullptr);

// Peters-He options of an `inflow:` section (truncation, wake distortion, floors); the stations, blade
// count and radius are the rotor's own (RotorModel sets them).
inflow::PetersHeOptions peters_he_options(const InflowConfig& inflow);

// ISA air at the environment's altitude (math/atmosphere.hpp, ISO 2533).
struct AirConfig {
  double density_kg_m3, speed_of_sound_m_s;
};
AirConfig air_of(const EnvironmentConfig& environment);

// The isolated rotor in a wind tunnel (BRIEF_S3 conventions, analysis::wind_tunnel_options): RotorOptions of
// the configuration in the tunnel's body axes, origin at the hub and z down the shaft (hub at the body origin,
// hub.shaft_tilt_forward_rad = 0, so that analysis::wind_tunnel_inputs' body wind V (-cos alpha_s, 0,
// -sin alpha_s) is the tunnel's wind at shaft angle alpha_s), with the rotation, blade description, aerofoil,
// Peters-He, ISA air and discretisation of the file. The configuration's hub position and shaft tilt are
// carried by the fuselage instead (wind_tunnel_mesh moves the body so). peters_he_states != 0 replaces the file's truncation by that preset (15, 33, 47,
// 62, 96); omega_rad_s > 0 replaces the rotor speed (the modes are then solved at it).
rotor::RotorOptions wind_tunnel_rotor_options(const RotorConfig& config, int peters_he_states = 0,
                                              double omega_rad_s = 0.0);

// Element centres (m) of the options' blade elements: the rule of rotor::ElementSpacing (the same
// stations RotorModel builds; a config test pins the two together).
std::vector<double> element_centres_m(const rotor::RotorOptions& options);

// The body mesh of a `fuselage_mesh:` section in the tunnel's body axes: the file's mesh->body transform,
// then moved so that the hub (main_rotor.hub_position_m) is the origin and turned about it by the
// configuration's shaft tilt (the shaft becomes body z).
panel::SurfaceMesh wind_tunnel_mesh(const RotorConfig& config);

// Throws InputError when the mesh crosses the rotor disc: the hub plane normal to the shaft, over the
// annulus the blades sweep, root_offset_m <= r <= radius_m. `where` names the mesh in the message.
void check_mesh_clear_of_disc(const panel::SurfaceMesh& mesh_body, const rotor::RotorOptions& options,
                              const std::string& where);

struct RotorFuselageFlow {
  std::shared_ptr<const panel::RotorPlaneOperator> op;
  std::shared_ptr<const panel::RotorPlaneOperator> points_op;  // on extra_radii_m, when given
  panel::MeshReport mesh_report;
  std::size_t n_panels = 0;
};

// The fuselage-flow operator of a body mesh already in the options' body axes (the rotor's hub position, shaft
// tilt and rotation on the grid; the element centres as radial stations; the section's azimuth and skew counts;
// method "direct" | "neumann", empty = the section's). The mesh is checked against the disc first (`where` names
// it in the message). Shared by the wind tunnel (below) and the aircraft (aircraft_options.hpp).
RotorFuselageFlow build_rotor_fuselage(panel::SurfaceMesh mesh_body, const FuselageMeshConfig& mesh_config,
                                       const rotor::RotorOptions& options, const std::string& method,
                                       const std::string& where, const std::vector<double>& extra_radii_m = {});

// The fuselage-flow operator for `options` (from wind_tunnel_rotor_options): the tunnel mesh checked
// against the disc, panels, source body (method "direct" | "neumann"; empty = the file's), rotor-plane
// operator on the rotor's own grid: hub position, shaft (body z), rotation direction, the element centres
// as radial stations, the section's azimuth and skew counts. Throws InputError without a fuselage_mesh.
// extra_radii_m (increasing, > 0): a second operator of the same body on the same grid but these radial
// stations (e.g. the radii of `rotorsim rotor --points`, which may lie beyond the tip).
RotorFuselageFlow build_wind_tunnel_fuselage(const RotorConfig& config, const rotor::RotorOptions& options,
                                             const std::string& method = {},
                                             const std::vector<double>& extra_radii_m = {});

}  // namespace rotorsim::config
