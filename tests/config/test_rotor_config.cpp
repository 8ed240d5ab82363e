// The rotor-only configuration (config/rotor_config.hpp): config/model_rotor_robin.yaml and the rotor
// sections of config/bo105.yaml map onto RotorOptions with the file's numbers and ISA air; bad values are
// located errors; the body mesh is checked against the rotor disc; the fuselage operator sits on the
// rotor's own grid.
#include "rotorsim/config/rotor_config.hpp"
#include "rotorsim/core/errors.hpp"
#include "rotorsim/math/units.hpp"
#include "rotorsim/rotor/rotor_model.hpp"

#include "input_error_of.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

namespace rotorsim::config {
namespace {

const std::string kSource = ROTORSIM_SOURCE_DIR;
const std::string kRobin = kSource + "/config/model_rotor_robin.yaml";

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A copy of the ROBIN rotor file with `from` replaced by `to`, written to the build directory (paths in it
// made absolute so they still resolve).
std::string robin_variant(const std::string& from, const std::string& to) {
  std::string t = read(kRobin);
  auto replace = [&t](const std::string& a, const std::string& b) {
    const auto at = t.find(a);
    EXPECT_NE(at, std::string::npos) << a;
    if (at != std::string::npos) t.replace(at, a.size(), b);
  };
  replace("mesh: ../meshes/robin_900.obj", "mesh: " + kSource + "/meshes/robin_900.obj");
  replace("blade_airfoil_file: airfoils/naca0012_lb.yaml", "blade_airfoil_file: " + kSource + "/config/airfoils/naca0012_lb.yaml");
  if (!from.empty()) replace(from, to);
  // One file per process: ctest runs the tests of this file in parallel processes.
  const std::string path = std::string(ROTORSIM_BINARY_DIR) + "/rotor_config_variant_" + std::to_string(::getpid()) + ".yaml";
  std::ofstream(path) << t;
  return path;
}

std::string error_of(const std::string& path) {
  const std::string m = test::input_error_message([&] { load_rotor_config(path); });
  return m.empty() ? "(no error)" : m;
}

TEST(RotorConfig, ModelRotorRobinMapsOntoRotorOptionsWithTheFilesNumbersAndIsaAir) {
  const RotorConfig c = load_rotor_config(kRobin);
  const rotor::RotorOptions o = wind_tunnel_rotor_options(c);
  std::printf("model rotor: N_b %d, R %.4f m, c %.3f m, Omega %.5f rad/s, root offset %.5f m, cut-out %.4f m, "
              "rho %.5f kg/m^3, a %.3f m/s, %d elements, modes %d/%d/%d, dt %.4f s, fuselage mesh %s\n",
              o.n_blades, o.radius_m, o.chord_m, o.omega_rad_s, o.root_offset_m, o.root_cutout_m, o.density_kg_m3,
              o.speed_of_sound_m_s, o.n_elements, o.modes_per_dof[0], o.modes_per_dof[1], o.modes_per_dof[2], o.dt_s,
              c.fuselage_mesh ? c.fuselage_mesh->mesh_path.c_str() : "none");
  EXPECT_EQ(o.n_blades, 4);
  EXPECT_EQ(o.radius_m, 0.8606);
  EXPECT_EQ(o.chord_m, 0.066);
  EXPECT_NEAR(o.omega_rad_s, 2113.0 * 2.0 * math::kPi / 60.0, 1e-5);  // 2113 rpm
  EXPECT_EQ(o.root_offset_m, 0.06485);
  EXPECT_EQ(o.root_cutout_m, 0.1893);
  EXPECT_NEAR(o.linear_twist_rad, math::deg_to_rad(-8.0), 1e-15);
  EXPECT_EQ(o.hub.shaft_tilt_forward_rad, 0.0);
  EXPECT_EQ(o.hub.rotation, rotor::Rotation::CounterClockwiseFromAbove);
  // ISA sea level (ISO 2533 table): rho 1.2250 kg/m^3, a 340.294 m/s.
  EXPECT_NEAR(o.density_kg_m3, 1.2250, 5e-5);
  EXPECT_NEAR(o.speed_of_sound_m_s, 340.294, 5e-3);
  EXPECT_EQ(o.n_elements, 20);
  EXPECT_EQ(o.spacing, rotor::ElementSpacing::EqualAnnuli);
  EXPECT_EQ(o.modes_per_dof, (std::array<int, 3>{6, 6, 6}));
  EXPECT_EQ(o.damping_ratio, (std::array<double, 3>{0.01, 0.01, 0.01}));
  EXPECT_EQ(o.dt_s, 0.0004);
  ASSERT_TRUE(o.blade_description);
  EXPECT_EQ(o.blade_description->stations.mass_kg_per_m[2], 0.2322);
  EXPECT_EQ(o.peters_he.max_harmonic, 8);  // states: 62
  EXPECT_EQ(o.peters_he.max_power, 10);
  EXPECT_TRUE(o.peters_he.distortion.enabled);
  ASSERT_TRUE(c.fuselage_mesh);
  EXPECT_EQ(c.fuselage_mesh->method, "direct");
  // Overrides: a state preset and a rotor speed.
  const rotor::RotorOptions p = wind_tunnel_rotor_options(c, 15, 200.0);
  EXPECT_EQ(p.peters_he.max_harmonic, 4);
  EXPECT_EQ(p.peters_he.max_power, 4);
  EXPECT_EQ(p.omega_rad_s, 200.0);
  EXPECT_THROW(wind_tunnel_rotor_options(c, 20), InputError);  // not a preset
}

TEST(RotorConfig, Bo105AircraftFileIsAcceptedAsARotorFile) {
  const RotorConfig c = load_rotor_config(kSource + "/config/bo105.yaml");
  const rotor::RotorOptions o = wind_tunnel_rotor_options(c);
  EXPECT_EQ(o.radius_m, 4.91);
  EXPECT_EQ(o.omega_rad_s, 44.4);
  EXPECT_EQ(o.root_offset_m, 0.37);
  EXPECT_NEAR(c.main_rotor.shaft_tilt_forward_rad, math::deg_to_rad(3.0), 1e-15);
  EXPECT_EQ(o.hub.shaft_tilt_forward_rad, 0.0);  // carried by the fuselage in the tunnel
  EXPECT_EQ(o.hub.hub_position_body_m, Eigen::Vector3d::Zero());  // the hub is the tunnel's body origin
  // The body moved with it: the Bo105 stand-in mesh's hub station (meshes/README.md) lands at the origin, so
  // the nose (the mesh's most forward point) is ahead of the hub by about the fuselage's nose-to-hub length.
  const panel::SurfaceMesh mesh = wind_tunnel_mesh(c);
  double x_max = -1e9;
  for (const auto& v : mesh.vertices) x_max = std::max(x_max, v.x());
  std::printf("Bo105 stand-in in the tunnel: nose %.3f m ahead of the hub\n", x_max);
  EXPECT_GT(x_max, 2.0);
  EXPECT_LT(x_max, 4.0);
  EXPECT_EQ(o.n_elements, 20);                   // no rotor_model section: the defaults
  EXPECT_EQ(o.dt_s, 0.002);
  // rotor_model.steps_per_frame absent: what the wake needs (rotor_steps_needed_for_wake): 1 for the file's 62
  // states and every preset up to 62, 2 for the 96-state (8, 14) wake.
  EXPECT_EQ(o.steps_per_frame, 1);
  for (const int states : {15, 33, 47, 62}) EXPECT_EQ(wind_tunnel_rotor_options(c, states).steps_per_frame, 1) << states;
  EXPECT_EQ(wind_tunnel_rotor_options(c, 96).steps_per_frame, 2);
  EXPECT_EQ(rotor_steps_needed_for_wake(8, 12), 1);
  EXPECT_EQ(rotor_steps_needed_for_wake(8, 13), 2);
  // Given in the file, it is kept whatever the wake.
  RotorConfig given = c;
  given.rotor_model.steps_per_frame = 3;
  EXPECT_EQ(wind_tunnel_rotor_options(given, 96).steps_per_frame, 3);
  EXPECT_EQ(wind_tunnel_rotor_options(given, 33).steps_per_frame, 3);
  EXPECT_FALSE(o.quasi_static_beyond_nyquist);  // the exact propagator for every mode unless the file asks
  given.rotor_model.quasi_static_beyond_nyquist = true;
  EXPECT_TRUE(wind_tunnel_rotor_options(given, 33).quasi_static_beyond_nyquist);
  // The long-step threshold: 5.5 deg unless the file gives one, carried in rad.
  EXPECT_DOUBLE_EQ(o.long_step_threshold_rad, math::deg_to_rad(5.5));
  given.rotor_model.long_step_threshold_deg = 12.0;
  EXPECT_DOUBLE_EQ(wind_tunnel_rotor_options(given, 33).long_step_threshold_rad, math::deg_to_rad(12.0));
}

// ISA at 5000 m geopotential (U.S. Standard Atmosphere 1976 = ISO 2533 table by geopotential altitude):
// T 255.650 K, p 5.4020e4 Pa, rho 0.73612 kg/m^3, a 320.529 m/s.
TEST(RotorConfig, IsaAirAtAltitude) {
  const AirConfig a = air_of({5000.0, 0.0, 9.80665});
  std::printf("ISA 5000 m: rho %.5f kg/m^3 (table 0.73612), a %.3f m/s (table 320.529)\n", a.density_kg_m3,
              a.speed_of_sound_m_s);
  EXPECT_NEAR(a.density_kg_m3, 0.73612, 5e-5);
  EXPECT_NEAR(a.speed_of_sound_m_s, 320.529, 5e-3);
}

// The fuselage grid's stations are computed in config; they must be the stations RotorModel builds.
TEST(RotorConfig, ElementCentresAreTheRotorModelsStations) {
  for (const auto spacing : {rotor::ElementSpacing::EqualAnnuli, rotor::ElementSpacing::EqualWidth}) {
    rotor::RotorOptions o;
    o.modes_per_dof = {0, 0, 0};
    o.inflow = rotor::InflowChoice::PrescribedUniform;
    o.n_elements = 13;
    o.spacing = spacing;
    const rotor::RotorModel m(o);
    const std::vector<double> r = element_centres_m(o);
    ASSERT_EQ(r.size(), m.r_m.size());
    for (std::size_t j = 0; j < r.size(); ++j) EXPECT_EQ(r[j], m.r_m[j]) << j;
  }
}

TEST(RotorConfig, BadValuesAreLocatedErrors) {
  struct Case {
    std::string from, to, expected;
  };
  const std::vector<Case> cases = {
      {"  n_elements: 20\n", "  n_elements: 0\n", "rotor_model.n_elements: expected an integer in [1, 200], got 0"},
      {"element_spacing: equal_annuli", "element_spacing: cosine",
       "rotor_model.element_spacing: expected one of equal_annuli | equal_width, got 'cosine'"},
      {"{flap: 6, lag: 6, torsion: 6}", "{flap: 6, lag: 6, torsion: 21}",
       "rotor_model.modes_per_dof.torsion: expected an integer in [0, 20], got 21"},
      {"{flap: 0.01, lag: 0.01, torsion: 0.01}", "{flap: 0.01, lag: .nan, torsion: 0.01}",
       "rotor_model.damping_ratio.lag: expected a number in [0, 1], got nan"},
      {"  dt_s: 0.0004 ", "  dt_s: 0.5 ", "rotor_model.dt_s: expected a number in (0, 0.02], got 0.5"},
      {"  dt_s: 0.0004 ", "  dt_s: 0.0004\n  steps_per_frame: 0\n ", "rotor_model.steps_per_frame: expected an integer in [1, 16], got 0"},
      {"  dt_s: 0.0004 ", "  dt_s: 0.0004\n  long_step_threshold_deg: 0.5\n ",
       "rotor_model.long_step_threshold_deg: expected a number in [1, 180], got 0.5"},
      {"  dt_s: 0.0004 ", "  dt_s: 0.0004\n  quasi_static_beyond_nyquist: maybe\n ",
       "rotor_model.quasi_static_beyond_nyquist: expected true or false, got 'maybe'"},
      {"  root_cutout_m: 0.1893 ", "  root_cutout_m: 0.05 ",
       "blade.root_offset_m: expected a root offset not beyond main_rotor.root_cutout_m = 0.05 m"},
      {"  radius_m: 0.8606                 # [R]", "  radius_m: 0.86                 # [R]",
       "blade.radius_m: expected main_rotor.radius_m = 0.86 m, got 0.8606 m"},
      {"rotor_model:", "rotor_modle:", "rotor_modle: unknown key"},
      {"tip speed 190.4", "x", ""},  // a comment edit: still valid
  };
  for (const Case& c : cases) {
    const std::string m = error_of(robin_variant(c.from, c.to));
    std::printf("%s -> %s\n", c.to.c_str(), m.c_str());
    if (c.expected.empty()) {
      EXPECT_EQ(m, "(no error)");
    } else {
      EXPECT_NE(m.find(c.expected), std::string::npos) << m;
      EXPECT_NE(m.find("rotor_config_variant_"), std::string::npos) << m;
    }
  }
}

// A square face of side 2 a centred at (x, y) in the plane z = z0 tilted... kept simple: a vertical square
// (in the x-z plane) centred at (x_c, 0, 0) spanning z in [-h, h]: it crosses the hub plane z = 0 along the
// segment x in [x_c - a, x_c + a], y = 0.
panel::SurfaceMesh vertical_square(double x_c, double a, double h) {
  panel::SurfaceMesh m;
  m.vertices = {{x_c - a, 0.0, -h}, {x_c + a, 0.0, -h}, {x_c + a, 0.0, h}, {x_c - a, 0.0, h}};
  m.faces = {{0, 1, 2, 3}};
  return m;
}

TEST(RotorConfig, BodyMeshCuttingTheDiscIsRefused) {
  rotor::RotorOptions o;  // R 4.91 m, root offset 0 by default: take 0.5 m
  o.root_offset_m = 0.5;
  auto cuts = [&](const panel::SurfaceMesh& m) {
    return !test::input_error_message([&] { check_mesh_clear_of_disc(m, o, "test mesh"); }).empty();
  };
  // Trace x in [2, 3] m: inside the annulus [0.5, 4.91].
  EXPECT_TRUE(cuts(vertical_square(2.5, 0.5, 0.1)));
  // Trace x in [-0.2, 0.2]: inside the hub (r < root offset): clear.
  EXPECT_FALSE(cuts(vertical_square(0.0, 0.2, 0.1)));
  // Trace x in [5, 6]: beyond the tip: clear.
  EXPECT_FALSE(cuts(vertical_square(5.5, 0.5, 0.1)));
  // Trace x in [-6, 6]: both ends outside, the chord passes through the annulus.
  EXPECT_TRUE(cuts(vertical_square(0.0, 6.0, 0.1)));
  // Entirely below the plane (z in [0.1, 0.3]): clear.
  panel::SurfaceMesh below = vertical_square(2.5, 0.5, 0.1);
  for (auto& v : below.vertices) v.z() += 0.2;
  EXPECT_FALSE(cuts(below));
  const std::string msg = test::input_error_message([&] { check_mesh_clear_of_disc(vertical_square(2.5, 0.5, 0.1), o, "test mesh"); });
  std::printf("%s\n", msg.c_str());
  EXPECT_NE(msg.find("test mesh: expected a body mesh clear of the rotor disc"), std::string::npos);
  EXPECT_NE(msg.find("r = 2 m"), std::string::npos);
}

TEST(RotorConfig, RobinBodyClearOfTheDiscAndTheHubMovedIntoThePylonRefused) {
  const RotorConfig c = load_rotor_config(kRobin);
  const rotor::RotorOptions o = wind_tunnel_rotor_options(c);
  EXPECT_NO_THROW(check_mesh_clear_of_disc(wind_tunnel_mesh(c), o, "robin"));
  // The body raised by 0.2 m (the hub plane 0.074 m below the pylon top): the disc cuts the pylon.
  const RotorConfig low = load_rotor_config(robin_variant("z: 0.326508}", "z: 0.126508}"));
  const std::string m = test::input_error_message([&] { build_wind_tunnel_fuselage(low, o); });
  std::printf("%s\n", m.c_str());
  EXPECT_NE(m.find("fuselage_mesh: '"), std::string::npos) << m;
  EXPECT_NE(m.find("expected a body mesh clear of the rotor disc"), std::string::npos) << m;
}

// The shaft tilt of an aircraft file is carried by the body in the tunnel: every mesh point turned about
// the hub nose-up by the tilt (its distance to the hub kept, its elevation angle in the x-z plane raised).
TEST(RotorConfig, ShaftTiltTurnsTheBodyAboutTheHub) {
  const RotorConfig c = load_rotor_config(kSource + "/config/bo105.yaml");
  const panel::SurfaceMesh tunnel = wind_tunnel_mesh(c);
  RotorConfig untilted = c;
  untilted.main_rotor.shaft_tilt_forward_rad = 0.0;
  const panel::SurfaceMesh body = wind_tunnel_mesh(untilted);
  ASSERT_EQ(tunnel.vertices.size(), body.vertices.size());
  const Eigen::Vector3d hub = Eigen::Vector3d::Zero();  // the tunnel's body origin is the hub
  double worst_len = 0.0, worst_angle = 0.0;
  for (std::size_t i = 0; i < body.vertices.size(); ++i) {
    const Eigen::Vector3d a = body.vertices[i] - hub, b = tunnel.vertices[i] - hub;
    worst_len = std::max(worst_len, std::abs(a.norm() - b.norm()));
    EXPECT_NEAR(a.y(), b.y(), 1e-12);
    if (std::hypot(a.x(), a.z()) < 0.1) continue;
    // Elevation nose-up: angle of (x, -z); the turn adds the tilt.
    double d = std::atan2(-b.z(), b.x()) - std::atan2(-a.z(), a.x());
    d = std::remainder(d, 2.0 * math::kPi);
    worst_angle = std::max(worst_angle, std::abs(d - math::deg_to_rad(3.0)));
  }
  std::printf("Bo105 body in shaft axes: |r| kept within %.1e m, elevation raised by 3 deg within %.1e rad\n", worst_len,
              worst_angle);
  EXPECT_LT(worst_len, 1e-12);
  EXPECT_LT(worst_angle, 1e-12);
}

// The operator for the model rotor: on the rotor's stations and hub; with the tunnel's wind alone (rotor
// wake off) the ROBIN body lifts the air ahead of it (upwash on the upstream disc, psi = 180 deg) and lets it
// down behind the pylon (psi = 0), the pattern of paper §3.1 (Figs 2-8).
TEST(RotorConfig, RobinOperatorOnTheRotorsGridShowsUpwashAheadAndDownwashBehind) {
  const RotorConfig c = load_rotor_config(kRobin);
  const rotor::RotorOptions o = wind_tunnel_rotor_options(c);
  const RotorFuselageFlow f = build_wind_tunnel_fuselage(c, o);
  ASSERT_TRUE(f.op);
  const std::vector<double> r = element_centres_m(o);
  ASSERT_EQ(f.op->grid().radial_stations_m, r);
  EXPECT_EQ(f.op->grid().hub_position_m, Eigen::Vector3d::Zero());
  EXPECT_TRUE(f.op->grid().counterclockwise_from_above);
  panel::FuselageOnset onset;
  onset.v_air_body = {-30.0, 0.0, 0.0};  // air relative to the body: from the nose aft, 30 m/s
  f.op->prepare(onset);
  const Eigen::Vector3d down = panel::shaft_down_body(f.op->grid());
  const double ahead = down.dot(f.op->induced_velocity_at(onset, 0.3 * o.radius_m, math::kPi));
  const double behind = down.dot(f.op->induced_velocity_at(onset, 0.6 * o.radius_m, 0.0));
  std::printf("ROBIN, %zu panels, 30 m/s: normal induced velocity (down +) at 0.3 R ahead %.3f m/s, 0.6 R behind %.3f m/s\n",
              f.n_panels, ahead, behind);
  EXPECT_LT(ahead, 0.0);
  EXPECT_GT(behind, 0.0);
}

}  // namespace
}  // namespace rotorsim::config
