// `rotorsim config check`: the Bo105 file is valid and printed with units; each malformed copy in
// tests/data/bad_config/ fails with exit code 2 and its precise located message.
#include "cli_runner.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include <unistd.h>

using rotorsim::test::run_cli;

TEST(ConfigCheck, Bo105IsValidAndPrintedWithUnits) {
  const auto r = run_cli("config check config/bo105.yaml");
  std::printf("exit %d; first line: %s\n", r.exit_code, r.out.substr(0, r.out.find('\n')).c_str());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("valid aircraft configuration 'bo105'"), std::string::npos);
  EXPECT_NE(r.out.find("main_rotor.radius_m"), std::string::npos);
  EXPECT_NE(r.out.find("= 4.91 m\n"), std::string::npos);
  EXPECT_NE(r.out.find("mass.Ixx_kg_m2                                   = 1433 kg m^2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("main_rotor.hub_position_m.z                      = -1.48 m"), std::string::npos);
}

TEST(ConfigCheck, MissingFileIsExitCode2) {
  const auto r = run_cli("config check config/does_not_exist.yaml");
  std::printf("exit %d: %s", r.exit_code, r.err.c_str());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "rotorsim: error: config/does_not_exist.yaml: YAML file: not found (does it exist?)\n");
}

struct BadCase {
  const char* file;
  const char* message;  // after "rotorsim: error: tests/data/bad_config/<file>.yaml:"
};

class BadConfig : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadConfig, FailsWithExitCode2AndThePreciseMessage) {
  const BadCase c = GetParam();
  const std::string path = std::string("tests/data/bad_config/") + c.file + ".yaml";
  const auto r = run_cli("config check " + path);
  const std::string expected = "rotorsim: error: " + path + ":" + c.message + "\n";
  std::printf("%s: exit %d\n  got      %s  expected %s", c.file, r.exit_code, r.err.c_str(), expected.c_str());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, expected);
  EXPECT_TRUE(r.out.empty()) << r.out;
}

INSTANTIATE_TEST_SUITE_P(
    Messages, BadConfig,
    ::testing::Values(
        BadCase{"bad_choice", "33:13: main_rotor.rotation: expected one of counterclockwise_from_above | clockwise_from_above, got 'sideways'"},
        BadCase{"cutout_beyond_radius", "28:18: main_rotor.root_cutout_m: expected a root cut-out smaller than radius_m = 4.91 m, got 5 m"},
        BadCase{"inertia_not_positive_definite", "21:14: mass.Ixz_kg_m2: expected an inertia matrix that is positive definite (Ixx*Izz - Ixz^2 > 0), got Ixx*Izz - Ixz^2 = -3.12613e+06 kg^2 m^4"},
        BadCase{"inertia_triangle_inequality", "17:3: mass: expected principal moments of inertia obeying the triangle inequality (I1 + I2 >= I3), got principal moments 1375.87, 4973, 9057.13 kg m^2"},
        BadCase{"fuselage_wake_zero_weight", "77:57: fuselage_wake.points[2].weight: expected a positive number, got 0"},
        BadCase{"infinite_value", "27:16: main_rotor.omega_rad_s: expected a positive number, got inf"},
        BadCase{"list_element_text", "63:30: fuselage_polynomials.X_N_vs_alpha_rad[1]: expected a finite number, got 'minus454'"},
        BadCase{"missing_key", "37:3: tail_rotor.radius_m: missing required key (expected 'radius_m' inside 'tail_rotor')"},
        BadCase{"missing_section", "8:1: controls: missing required key (expected 'controls' inside the top level)"},
        BadCase{"nan_value", "26:12: main_rotor.chord_m: expected a positive number, got nan"},
        BadCase{"negative_mass", "17:12: mass.mass_kg: expected a positive number, got -2200"},
        BadCase{"non_integer_blades", "24:13: main_rotor.n_blades: expected an integer in [2, 8], got '4.5'"},
        BadCase{"not_unit_vector", "47:21: tail_rotor.thrust_axis_body: expected a unit vector, got a vector of length 2"},
        BadCase{"supersonic_tip", "27:16: main_rotor.omega_rad_s: expected a tip speed omega_rad_s * radius_m below 340 m/s, got 392.8 m/s"},
        BadCase{"unknown_key", "25:3: main_rotor.radus_m: unknown key (expected one of: n_blades, radius_m, chord_m, omega_rad_s, root_cutout_m, linear_twist_deg, precone_deg, shaft_tilt_forward_deg, hub_position_m, rotation, lift_slope_per_rad)"},
        BadCase{"wrong_type", "24:13: main_rotor.n_blades: expected an integer in [2, 8], got 'four'"},
        BadCase{"yaml_syntax", "13:3: YAML syntax error: end of sequence flow not found"}),
    [](const ::testing::TestParamInfo<BadCase>& param_info) { return std::string(param_info.param.file); });
