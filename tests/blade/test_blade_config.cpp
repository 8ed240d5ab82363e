// Unit: the blade-file schema is accepted exactly as the issue writes it, and every bad input gives a
// located InputError naming the key and what was expected.
#include "rotorsim/config/blade_config.hpp"
#include "rotorsim/core/errors.hpp"
#include "rotorsim/math/units.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace rotorsim::config {
namespace {

// Verbatim from the blade-modes issue.
const std::string kIssueSchema = R"(radius_m: 4.91            # rotor radius R
root_offset_m: 0.0        # e·R, where the flexible blade starts
omega_rad_s: 44.4         # nominal rotor speed (omega_ratio multiplies it)
root:                     # `clamped` (hingeless) or a hinge with a spring (0 = free hinge)
  flap: clamped           # or {hinge_spring_N_m_per_rad: 113330}
  lag: clamped            # or {hinge_spring_N_m_per_rad: 0}
  torsion_spring_N_m_per_rad: .inf   # pitch-control stiffness (.inf = rigid)
stations:                 # radial tables, linear between rows, r_m from root_offset_m to radius_m
  r_m: [0.0, 4.91]
  mass_kg_per_m: [6.0, 6.0]
  flap_EI_N_m2: [1.0e5, 1.0e5]
  lag_EI_N_m2: [1.0e6, 1.0e6]
  torsion_GJ_N_m2: [1.0e4, 1.0e4]
  polar_inertia_kg_m: [0.03, 0.03]   # mass polar moment per length about the elastic axis
  cg_offset_m: [0.0, 0.0]            # section c.g. ahead of the elastic axis
  pretwist_deg: [0.0, -8.0]
)";

BladeConfig parse(const std::string& text) { return parse_blade(ConfigNode::load_string(text, "blade.yaml")); }

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

// The error must carry file:line:col, the key path and the expectation.
void expect_error(const std::string& text, const std::string& key_path, const std::string& fragment) {
  try {
    parse(text);
    ADD_FAILURE() << "no error for " << key_path;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    std::printf("  %s\n", msg.c_str());
    EXPECT_NE(msg.find("blade.yaml:"), std::string::npos) << msg;
    EXPECT_NE(msg.find(key_path), std::string::npos) << msg;
    EXPECT_NE(msg.find(fragment), std::string::npos) << msg;
  }
}

TEST(BladeConfigParse, AcceptsTheIssueSchemaAsWritten) {
  const blade::BladeDescription b = parse(kIssueSchema).description;
  EXPECT_EQ(b.radius_m, 4.91);
  EXPECT_EQ(b.root_offset_m, 0.0);
  EXPECT_EQ(b.omega_rad_s, 44.4);
  EXPECT_TRUE(b.root.flap.clamped);
  EXPECT_TRUE(b.root.lag.clamped);
  EXPECT_TRUE(std::isinf(b.root.torsion_spring_N_m_per_rad));
  EXPECT_EQ(b.stations.lag_EI_N_m2[1], 1.0e6);
  EXPECT_DOUBLE_EQ(b.stations.pretwist_rad[1], math::deg_to_rad(-8.0));
  EXPECT_EQ(b.stations.thickness_inertia_kg_m, std::vector<double>({0.0, 0.0}));  // thin section when absent
}

TEST(BladeConfigParse, AcceptsHingeSprings) {
  std::string t = replaced(kIssueSchema, "flap: clamped", "flap: {hinge_spring_N_m_per_rad: 113330}");
  t = replaced(t, "lag: clamped", "lag: {hinge_spring_N_m_per_rad: 0}");
  t = replaced(t, "torsion_spring_N_m_per_rad: .inf", "torsion_spring_N_m_per_rad: 2.0e4");
  const blade::BladeDescription b = parse(t).description;
  EXPECT_FALSE(b.root.flap.clamped);
  EXPECT_EQ(b.root.flap.spring_N_m_per_rad, 113330.0);
  EXPECT_FALSE(b.root.lag.clamped);
  EXPECT_EQ(b.root.lag.spring_N_m_per_rad, 0.0);
  EXPECT_EQ(b.root.torsion_spring_N_m_per_rad, 2.0e4);
}

TEST(BladeConfigParse, RejectsRadiiNotIncreasing) {
  std::string t = replaced(kIssueSchema, "r_m: [0.0, 4.91]", "r_m: [0.0, 3.0, 2.0, 4.91]");
  for (const char* col : {"mass_kg_per_m: [6.0, 6.0]", "flap_EI_N_m2: [1.0e5, 1.0e5]", "lag_EI_N_m2: [1.0e6, 1.0e6]",
                          "torsion_GJ_N_m2: [1.0e4, 1.0e4]", "polar_inertia_kg_m: [0.03, 0.03]",
                          "cg_offset_m: [0.0, 0.0]", "pretwist_deg: [0.0, -8.0]"}) {
    const std::string c = col;
    const std::string key = c.substr(0, c.find(':'));
    const std::string v = c.substr(c.find('[') + 1, c.find(',') - c.find('[') - 1);
    t = replaced(t, c, key + ": [" + v + ", " + v + ", " + v + ", " + v + "]");
  }
  expect_error(t, "stations.r_m[2]", "strictly increasing");
}

TEST(BladeConfigParse, RejectsNonPositiveStiffnessAndMass) {
  expect_error(replaced(kIssueSchema, "flap_EI_N_m2: [1.0e5, 1.0e5]", "flap_EI_N_m2: [1.0e5, 0.0]"),
               "stations.flap_EI_N_m2[1]", "positive");
  expect_error(replaced(kIssueSchema, "mass_kg_per_m: [6.0, 6.0]", "mass_kg_per_m: [-6.0, 6.0]"),
               "stations.mass_kg_per_m[0]", "positive");
  expect_error(replaced(kIssueSchema, "torsion_GJ_N_m2: [1.0e4, 1.0e4]", "torsion_GJ_N_m2: [1.0e4, .nan]"),
               "stations.torsion_GJ_N_m2[1]", "positive");
}

TEST(BladeConfigParse, RejectsRootOffsetAtOrBeyondTheTip) {
  expect_error(replaced(kIssueSchema, "root_offset_m: 0.0 ", "root_offset_m: 4.91 "), "root_offset_m",
               "smaller than radius_m");
}

TEST(BladeConfigParse, RejectsStationsNotSpanningTheBlade) {
  expect_error(replaced(kIssueSchema, "r_m: [0.0, 4.91]", "r_m: [0.0, 4.5]"), "stations.r_m[1]",
               "last station at radius_m");
  expect_error(replaced(replaced(kIssueSchema, "root_offset_m: 0.0 ", "root_offset_m: 0.3 "), "r_m: [0.0, 4.91]",
                        "r_m: [0.0, 4.91]"),
               "stations.r_m[0]", "first station at root_offset_m");
}

TEST(BladeConfigParse, RejectsAMissingColumnAndAShortColumn) {
  expect_error(replaced(kIssueSchema, "  lag_EI_N_m2: [1.0e6, 1.0e6]\n", ""), "stations.lag_EI_N_m2", "");
  expect_error(replaced(kIssueSchema, "polar_inertia_kg_m: [0.03, 0.03]", "polar_inertia_kg_m: [0.03, 0.03, 0.03]"),
               "stations.polar_inertia_kg_m", "2 values, one per r_m row");
}

TEST(BladeConfigParse, RejectsBadRootConditionsAndUnknownKeys) {
  expect_error(replaced(kIssueSchema, "flap: clamped", "flap: hinged"), "root.flap", "`clamped` or");
  expect_error(replaced(kIssueSchema, "lag: clamped", "lag: {hinge_spring_N_m_per_rad: -1}"),
               "root.lag.hinge_spring_N_m_per_rad", "non-negative");
  expect_error(replaced(kIssueSchema, "torsion_spring_N_m_per_rad: .inf", "torsion_spring_N_m_per_rad: -.inf"),
               "root.torsion_spring_N_m_per_rad", "non-negative");
  expect_error(replaced(kIssueSchema, "  pretwist_deg:", "  pretwist_rad: [0, 0]\n  pretwist_deg:"),
               "stations", "pretwist_rad");
}

TEST(BladeConfigParse, ThicknessInertiaIsOptionalAndBounded) {
  const std::string with = replaced(kIssueSchema, "  cg_offset_m:", "  thickness_inertia_kg_m: [0.001, 0.002]\n  cg_offset_m:");
  EXPECT_EQ(parse(with).description.stations.thickness_inertia_kg_m, std::vector<double>({0.001, 0.002}));
  expect_error(replaced(with, "[0.001, 0.002]", "[0.001, 0.02]"), "stations.thickness_inertia_kg_m[1]",
               "at most half of polar_inertia_kg_m[1]");
}

TEST(BladeConfigParse, AircraftSectionMustMatchTheMainRotor) {
  const ConfigNode n = ConfigNode::load_string(kIssueSchema, "blade.yaml");
  EXPECT_NO_THROW(parse_blade_section(n, 4.91, 44.4));
  try {
    parse_blade_section(n, 5.0, 44.4);
    ADD_FAILURE() << "radius mismatch accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("main_rotor.radius_m"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_blade_section(n, 4.91, 40.0), InputError);
}

}  // namespace
}  // namespace rotorsim::config
