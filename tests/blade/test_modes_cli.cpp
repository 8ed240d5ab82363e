// Unit: the `rotorsim modes` subcommand writes the documented CSV (columns, one row per speed, dof and
// mode, frequencies that match the closed form) and maps bad input to exit code 2.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

const std::string kSource = ROTORSIM_SOURCE_DIR;
const std::string kCli = std::string(ROTORSIM_BINARY_DIR) + "/bin/rotorsim";
const std::string kTmp = std::string(ROTORSIM_BINARY_DIR) + "/tests/blade";

int run(const std::string& args) {
  const std::string cmd = kCli + " " + args + " > " + kTmp + "/modes_cli.log 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(BladeModesCli, WritesTheDocumentedCsv) {
  const std::string csv = kTmp + "/modes_cli.csv";
  ASSERT_EQ(run("modes --blade " + kSource + "/config/blades/uniform_test.yaml --omega-ratio 0:1:0.5 --modes 3 --out " +
                csv),
            0);
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "omega_ratio,omega_rad_s,dof,mode,frequency_rad_s,frequency_per_rev");
  int rows = 0;
  double first_flap = -1.0;
  for (std::string line; std::getline(in, line); ++rows) {
    std::stringstream ss(line);
    std::vector<std::string> f;
    for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
    ASSERT_EQ(f.size(), 6u) << line;
    for (int i : {0, 1, 4, 5}) EXPECT_TRUE(std::isfinite(std::stod(f[static_cast<std::size_t>(i)]))) << line;
    if (f[0] == "0" && f[2] == "flap" && f[3] == "1") first_flap = std::stod(f[4]);
  }
  EXPECT_EQ(rows, 3 * 3 * 3);  // 3 speeds x 3 dofs x 3 modes
  // Uniform test blade (m 6 kg/m, EI 1e5 N m², L 4.91 m): ω₁ = 3.5160 √(EI/(m L⁴)) at rest.
  const double expected = 3.5160 * std::sqrt(1.0e5 / (6.0 * std::pow(4.91, 4)));
  std::printf("  CSV flap mode 1 at rest %.6f rad/s, closed form %.6f rad/s\n", first_flap, expected);
  EXPECT_NEAR(first_flap, expected, 5e-4 * expected);
}

TEST(BladeModesCli, BadInputExitsWithCode2) {
  const std::string bad = kTmp + "/modes_cli_missing_column.yaml";
  {
    std::ofstream os(bad);
    os << "radius_m: 4.91\nroot_offset_m: 0.0\nomega_rad_s: 44.4\n"
          "root: {flap: clamped, lag: clamped, torsion_spring_N_m_per_rad: .inf}\n"
          "stations:\n  r_m: [0.0, 4.91]\n  mass_kg_per_m: [6.0, 6.0]\n";
  }
  EXPECT_EQ(run("modes --blade " + bad), 2);
  const std::string blade = " --blade " + kSource + "/config/blades/uniform_test.yaml";
  EXPECT_EQ(run("modes" + blade + " --modes 8 --functions 6"), 2);
  EXPECT_EQ(run("modes" + blade + " --omega-ratio 1:0:0.1"), 2);
  EXPECT_EQ(run("modes" + blade + " --omega-ratio abc"), 2);
  EXPECT_EQ(run("modes" + blade + " --modes 9"), 2);
  EXPECT_EQ(run("modes"), 2);
}

}  // namespace
