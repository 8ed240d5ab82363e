// The aircraft configuration -> AircraftOptions (config/aircraft_options.hpp): config/bo105.yaml's numbers
// reach the physics' options field by field (checked against the file's values written here from the file, and
// against the hand-written options of the aircraft tests where both fix a field), the switches act, the
// fuselage operator sits on the main rotor's own grid (the rotor accepts it at set-up), and bad switches are
// refused by name.
#include "rotorsim/config/aircraft_options.hpp"
#include "rotorsim/config/fuselage_flow_build.hpp"
#include "rotorsim/core/errors.hpp"
#include "rotorsim/inflow/state_set.hpp"
#include "rotorsim/math/units.hpp"

#include "bo105_aircraft.hpp"
#include "input_error_of.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace rotorsim::config {
namespace {

const std::string kBo105 = std::string(ROTORSIM_SOURCE_DIR) + "/config/bo105.yaml";
using math::deg_to_rad;

// Switches with the fuselage choice set and the rest at the file's values (designated initialisers would have to
// name every member under -Wmissing-field-initializers).
AircraftSwitches with_fuselage(const std::string& fuselage) {
  AircraftSwitches s;
  s.fuselage = fuselage;
  return s;
}

TEST(AircraftOptions, Bo105FileMapsOntoTheAircraftOptionsWithTheFilesNumbers) {
  const AircraftConfig c = load_aircraft_config(kBo105);
  const AircraftBuild b = build_aircraft_options(c, with_fuselage("off"));
  const aircraft::AircraftOptions& o = b.options;
  const aircraft::AircraftOptions hand = test::bo105_aircraft_options();
  // Main rotor on the aircraft's hub and shaft (the tunnel mapping puts it at the origin).
  EXPECT_EQ(o.main_rotor.hub.hub_position_body_m, Eigen::Vector3d(-0.0163, 0.0, -1.48));
  EXPECT_EQ(o.main_rotor.hub.hub_position_body_m, hand.main_rotor.hub.hub_position_body_m);
  EXPECT_DOUBLE_EQ(o.main_rotor.hub.shaft_tilt_forward_rad, deg_to_rad(3.0));
  EXPECT_EQ(o.main_rotor.n_blades, 4);
  EXPECT_DOUBLE_EQ(o.main_rotor.radius_m, 4.91);
  EXPECT_DOUBLE_EQ(o.main_rotor.omega_rad_s, 44.4);
  EXPECT_EQ(o.main_rotor.n_elements, 20);
  EXPECT_EQ(b.inflow_states, 62);  // inflow.states: 62
  EXPECT_EQ(o.main_rotor.fuselage, nullptr);
  EXPECT_EQ(b.fuselage_method, "off");
  // Sea-level ISA air.
  EXPECT_NEAR(o.main_rotor.density_kg_m3, 1.225, 1e-3);
  // Tail rotor: geared 233.1 / 44.4, delta3 45 deg, the file's hub and thrust axis, its drag law.
  EXPECT_DOUBLE_EQ(o.tail_rotor.gear_ratio, 233.1 / 44.4);
  EXPECT_DOUBLE_EQ(o.tail_rotor.gear_ratio, hand.tail_rotor.gear_ratio);
  EXPECT_DOUBLE_EQ(o.tail_rotor.delta3_rad, deg_to_rad(45.0));
  EXPECT_EQ(o.tail_rotor.hub_position_body_m, hand.tail_rotor.hub_position_body_m);
  EXPECT_EQ(o.tail_rotor.thrust_axis_body, Eigen::Vector3d(0.0, 1.0, 0.0));
  EXPECT_DOUBLE_EQ(o.tail_rotor.profile_drag_delta2, 9.5);
  EXPECT_DOUBLE_EQ(o.tail_rotor.lift_slope_per_rad, 5.7);
  // Empennage: the stabiliser's normal is body z, the fin's body y.
  EXPECT_DOUBLE_EQ(o.horizontal_stabiliser.area_m2, 0.803);
  EXPECT_DOUBLE_EQ(o.horizontal_stabiliser.incidence_rad, deg_to_rad(4.0));
  EXPECT_EQ(o.horizontal_stabiliser.normal_body, Eigen::Vector3d::UnitZ());
  EXPECT_EQ(o.horizontal_stabiliser.position_body_m, hand.horizontal_stabiliser.position_body_m);
  EXPECT_DOUBLE_EQ(o.vertical_fin.incidence_rad, deg_to_rad(-4.65));
  EXPECT_EQ(o.vertical_fin.normal_body, Eigen::Vector3d::UnitY());
  EXPECT_EQ(o.vertical_fin.position_body_m, hand.vertical_fin.position_body_m);
  // Fuselage polynomials, mass, rigging.
  EXPECT_EQ(o.fuselage.polynomials.M_N_m_vs_alpha, hand.fuselage.polynomials.M_N_m_vs_alpha);
  EXPECT_EQ(o.fuselage.polynomials.X_N_vs_alpha, hand.fuselage.polynomials.X_N_vs_alpha);
  EXPECT_DOUBLE_EQ(o.mass.mass_kg, 2200.0);
  EXPECT_DOUBLE_EQ(o.mass.Ixz_kg_m2, 660.0);
  EXPECT_DOUBLE_EQ(o.main_rigging.longitudinal_cyclic.at_0_pct_rad, deg_to_rad(7.75));   // forward stick: theta1s < 0 (the paper's 15.5 deg span)
  EXPECT_DOUBLE_EQ(o.main_rigging.lateral_cyclic.at_100_pct_rad, deg_to_rad(-5.0));      // right stick: theta1c < 0 (10 deg span)
  EXPECT_DOUBLE_EQ(o.pedal.at_100_pct_rad, deg_to_rad(22.0));
  EXPECT_DOUBLE_EQ(o.main_rigging.collective.at_100_pct_rad, deg_to_rad(19.6));  // the paper's 19.6 deg span
}

TEST(AircraftOptions, SwitchesReplaceTheFilesChoices) {
  const AircraftConfig c = load_aircraft_config(kBo105);
  AircraftSwitches s = with_fuselage("off");
  s.wake_distortion = false;
  s.inflow_states = 15;
  s.n_elements = 12;
  s.modes_per_dof = std::array<int, 3>{3, 2, 1};
  const AircraftBuild b = build_aircraft_options(c, s);
  EXPECT_EQ(b.inflow_states, 15);
  EXPECT_EQ(inflow::state_count(b.options.main_rotor.peters_he.max_harmonic, b.options.main_rotor.peters_he.max_power), 15);
  EXPECT_FALSE(b.options.main_rotor.peters_he.distortion.enabled);
  EXPECT_EQ(b.options.main_rotor.n_elements, 12);
  EXPECT_EQ(b.options.main_rotor.modes_per_dof, (std::array<int, 3>{3, 2, 1}));
  const AircraftBuild d = build_aircraft_options(c, with_fuselage("off"));
  EXPECT_TRUE(d.options.main_rotor.peters_he.distortion.enabled);  // inflow.wake_distortion: on
}

TEST(AircraftOptions, FuselageOperatorSitsOnTheMainRotorsGridAndTheAircraftAcceptsIt) {
  const AircraftConfig c = load_aircraft_config(kBo105);
  AircraftSwitches s = with_fuselage("direct");
  s.inflow_states = 15;
  s.modes_per_dof = std::array<int, 3>{2, 1, 1};
  const AircraftBuild b = build_aircraft_options(c, s);
  ASSERT_NE(b.options.main_rotor.fuselage, nullptr);
  EXPECT_EQ(b.fuselage_method, "direct");
  EXPECT_GT(b.fuselage_panels, 100u);
  const panel::RotorDiscGrid& g = b.options.main_rotor.fuselage->grid();
  EXPECT_EQ(g.hub_position_m, Eigen::Vector3d(-0.0163, 0.0, -1.48));
  EXPECT_DOUBLE_EQ(g.shaft_tilt_forward_rad, deg_to_rad(3.0));
  EXPECT_TRUE(g.counterclockwise_from_above);
  EXPECT_EQ(g.radial_stations_m.size(), 20u);
  // The rotor checks the grid against its own hub, shaft, radius and stations at set-up.
  EXPECT_NO_THROW(aircraft::AircraftModel model(b.options));
}

// The file's own switch: fuselage_mesh.method off flies without the fuselage interaction (no operator built), and
// the operator builders refuse it by name.
TEST(AircraftOptions, TheFilesMethodOffMeansNoFuselageInteraction) {
  AircraftConfig c = load_aircraft_config(kBo105);
  c.fuselage_mesh.method = "off";
  const AircraftBuild b = build_aircraft_options(c, {});
  EXPECT_EQ(b.fuselage_method, "off");
  EXPECT_EQ(b.options.main_rotor.fuselage, nullptr);
  EXPECT_EQ(b.fuselage_panels, 0u);
  const AircraftBuild d = build_aircraft_options(c, with_fuselage("direct"));  // the CLI switch wins
  EXPECT_NE(d.options.main_rotor.fuselage, nullptr);
  const std::string m = test::input_error_message([&] { build_fuselage_flow(c.fuselage_mesh, c.main_rotor); });
  EXPECT_NE(m.find("fuselage_mesh.method"), std::string::npos) << m;
}

// The file's `rotor_model:` section sets the elements and modes; the CLI's switches override it.
TEST(AircraftOptions, TheFilesRotorModelSectionSetsElementsAndModesAndTheSwitchesOverrideIt) {
  AircraftConfig c = load_aircraft_config(kBo105);
  EXPECT_EQ(c.rotor_model.n_elements, 20);  // config/bo105.yaml rotor_model.n_elements
  c.rotor_model.n_elements = 12;
  c.rotor_model.modes_per_dof = {4, 3, 2};
  c.rotor_model.damping_ratio = {0.02, 0.03, 0.04};
  const AircraftBuild b = build_aircraft_options(c, with_fuselage("off"));
  EXPECT_EQ(b.options.main_rotor.n_elements, 12);
  EXPECT_EQ(b.options.main_rotor.modes_per_dof, (std::array<int, 3>{4, 3, 2}));
  EXPECT_EQ(b.options.main_rotor.damping_ratio, (std::array<double, 3>{0.02, 0.03, 0.04}));
  AircraftSwitches s = with_fuselage("off");
  s.n_elements = 16;
  s.modes_per_dof = std::array<int, 3>{6, 1, 1};
  const AircraftBuild d = build_aircraft_options(c, s);
  EXPECT_EQ(d.options.main_rotor.n_elements, 16);
  EXPECT_EQ(d.options.main_rotor.modes_per_dof, (std::array<int, 3>{6, 1, 1}));
}

TEST(AircraftOptions, BadSwitchesAreRefusedByName) {
  const AircraftConfig c = load_aircraft_config(kBo105);
  const auto msg = [&](const std::string& fuselage, auto edit) {
    AircraftSwitches s = with_fuselage(fuselage);
    edit(s);
    return test::input_error_message([&] { build_aircraft_options(c, s); });
  };
  EXPECT_NE(msg("panel", [](AircraftSwitches&) {}).find("--fuselage: expected off, direct or neumann, got 'panel'"),
            std::string::npos);
  EXPECT_NE(msg("off", [](AircraftSwitches& s) { s.inflow_states = 20; }).find("20"), std::string::npos);
  EXPECT_NE(msg("off", [](AircraftSwitches& s) { s.n_elements = 2; }).find("--elements"), std::string::npos);
  EXPECT_NE(msg("off", [](AircraftSwitches& s) { s.modes_per_dof = std::array<int, 3>{6, -1, 6}; }).find("lag"),
            std::string::npos);
  EXPECT_NE(msg("direct", [](AircraftSwitches& s) { s.mesh_path = "/nonexistent.obj"; }).find("--mesh"),
            std::string::npos);
}

}  // namespace
}  // namespace rotorsim::config
