// Start-up assembly of the fuselage flow model from an aircraft configuration: mesh (fuselage_mesh:
// section) -> checked panels -> source body (direct | neumann) -> rotor-plane operator on the main
// rotor's disc grid (main_rotor: radius, root cut-out, hub position, shaft tilt, rotation direction).
#pragma once

#include "rotorsim/config/aircraft_config.hpp"
#include "rotorsim/config/fuselage_mesh_config.hpp"
#include "rotorsim/panel/mesh.hpp"
#include "rotorsim/panel/rotor_plane_case.hpp"
#include "rotorsim/panel/rotor_plane_operator.hpp"

namespace rotorsim::panel {

struct FuselageFlowModel {
  RotorPlaneOperator op;     // the only part the run time needs
  MeshReport mesh_report;
  std::size_t n_panels = 0;
  std::size_t setup_bytes = 0;  // peak held during the build (panels + LU for neumann), released after
};

// The mesh -> body transform of a `fuselage_mesh:` section.
MeshTransform mesh_transform(const config::FuselageMeshConfig& mesh_config);

// The paper's §3.1 rotor-plane case of a case file (config/cases/*.yaml) on the section's disc grid.
RotorPlaneCase rotor_plane_case(const config::RotorPlaneCaseConfig& case_config,
                                const config::FuselageMeshConfig& mesh_config);

// Reads the mesh (InputError for bad files) and builds the operator.
FuselageFlowModel build_fuselage_flow(const config::FuselageMeshConfig& mesh_config,
                                      const config::MainRotorConfig& rotor);

}  // namespace rotorsim::panel
