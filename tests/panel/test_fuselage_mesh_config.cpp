// The `fuselage_mesh:` configuration section: values, paths relative to the file, located errors.
#include "rotorsim/config/fuselage_mesh_config.hpp"
#include "rotorsim/core/errors.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

using rotorsim::config::ConfigNode;
using rotorsim::config::parse_fuselage_mesh;

namespace {
const char* kSection =
    "fuselage_mesh:\n"
    "  mesh: ../meshes/robin_900.obj\n"
    "  scale: 1.014\n"
    "  rotation_deg: {x: 0.0, y: 180.0, z: 0.0}\n"
    "  translation_m: {x: 0.0, y: 0.0, z: 0.0}\n"
    "  method: neumann\n"
    "  warp_split_threshold: 0.02\n"
    "  evaluation_grid:\n"
    "    n_radial: 10\n"
    "    n_azimuth: 36\n"
    "    n_skew: 10\n";
}

TEST(FuselageMeshConfig, ParsesTheSectionAndResolvesTheMeshPathRelativeToTheFile) {
  const std::string dir = std::string(ROTORSIM_SOURCE_DIR) + "/config";
  const ConfigNode root = ConfigNode::load_string(kSection, dir + "/case.yaml");
  const auto c = parse_fuselage_mesh(root.child("fuselage_mesh"));
  EXPECT_EQ(c.mesh_path, std::string(ROTORSIM_SOURCE_DIR) + "/meshes/robin_900.obj");
  EXPECT_DOUBLE_EQ(c.scale, 1.014);
  EXPECT_NEAR(c.rotation_rad.y(), M_PI, 1e-15);
  EXPECT_EQ(c.method, "neumann");
  EXPECT_EQ(c.n_radial, 10);
  const auto r = rotorsim::config::fuselage_grid_radial_stations_m(c, 2.0, 0.4);
  ASSERT_EQ(r.size(), 10u);
  // Midpoints of equal annuli, by hand: edges sqrt(0.16 + 0.384 k), k = 0..10 (R = 2, r0 = 0.4, 10 annuli).
  EXPECT_NEAR(r.front(), 0.5 * (0.4 + std::sqrt(0.544)), 1e-12);
  EXPECT_NEAR(r.back(), 0.5 * (std::sqrt(3.616) + 2.0), 1e-12);
}

TEST(FuselageMeshConfig, ErrorsAreLocated) {
  const std::string dir = std::string(ROTORSIM_SOURCE_DIR) + "/config";
  const auto expect_error = [&](const std::string& from, const std::string& to, const std::string& fragment) {
    std::string text = kSection;
    text.replace(text.find(from), from.size(), to);
    const ConfigNode root = ConfigNode::load_string(text, dir + "/case.yaml");
    try {
      parse_fuselage_mesh(root.child("fuselage_mesh"));
      ADD_FAILURE() << "no error for " << to;
    } catch (const rotorsim::InputError& e) {
      std::printf("%s\n", e.what());
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("case.yaml:"), std::string::npos);
    }
  };
  expect_error("robin_900.obj", "missing.obj", "fuselage_mesh.mesh");
  expect_error("method: neumann", "method: exact", "fuselage_mesh.method");
  expect_error("scale: 1.014", "scale: -1", "fuselage_mesh.scale");
  expect_error("n_skew: 10", "n_skew: 10\n    extra: 1", "extra");
}
