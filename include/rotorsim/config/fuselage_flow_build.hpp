// Boundary code (config layer): start-up assembly of the fuselage flow model from an aircraft
// configuration: mesh (fuselage_mesh: section) -> checked panels -> source body (direct | neumann) ->
// rotor-plane operator on the main rotor's disc grid (main_rotor: radius, root cut-out, hub position,
// shaft tilt, rotation direction). The panel module itself takes only the plain values built here.
#pragma once

#include "rotorsim/config/aircraft_config.hpp"
#include "rotorsim/config/fuselage_mesh_config.hpp"
#include "rotorsim/panel/mesh.hpp"
#include "rotorsim/panel/rotor_plane_case.hpp"
#include "rotorsim/panel/rotor_plane_operator.hpp"

namespace rotorsim::config {

struct FuselageFlowModel {
  panel::RotorPlaneOperator op;     // the only part the run time needs
  panel::MeshReport mesh_report;
  std::size_t n_panels = 0;
  std::size_t setup_bytes = 0;  // peak held during the build (panels + LU for neumann), released after
};

// The mesh -> body transform of a `fuselage_mesh:` section.
panel::MeshTransform mesh_transform(const FuselageMeshConfig& mesh_config);

// The paper's §3.1 rotor-plane case of a case file (config/cases/*.yaml) on the section's disc grid.
panel::RotorPlaneCase rotor_plane_case(const RotorPlaneCaseConfig& case_config,
                                       const FuselageMeshConfig& mesh_config);

// Reads the mesh (InputError for bad files) and builds the operator.
FuselageFlowModel build_fuselage_flow(const FuselageMeshConfig& mesh_config, const MainRotorConfig& rotor);

}  // namespace rotorsim::config
