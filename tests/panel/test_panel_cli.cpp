// `rotorsim panel`: the committed meshes are the generator's output, the --mesh mode writes the induced
// velocities, and bad input exits with code 2.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace {

const std::string kBin = std::string(ROTORSIM_BINARY_DIR) + "/bin/rotorsim";

int run(const std::string& args) {
  const int status = std::system((kBin + " " + args + " > /dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string body_of(const std::string& path) {  // the file without its comment lines
  std::ifstream in(path);
  std::stringstream out;
  std::string line;
  while (std::getline(in, line))
    if (line.empty() || line[0] != '#') out << line << '\n';
  return out.str();
}

}  // namespace

TEST(PanelCli, CommittedMeshesAreTheGeneratorsOutput) {
  const std::string dir = testing::TempDir();
  const std::string src = std::string(ROTORSIM_SOURCE_DIR) + "/meshes/";
  ASSERT_EQ(run("panel robin-mesh --panels 900 --out " + dir + "/robin_900.obj"), 0);
  EXPECT_EQ(body_of(dir + "/robin_900.obj"), body_of(src + "robin_900.obj"));
  ASSERT_EQ(run("panel robin-mesh --panels 1600 --scale 4.28 --hub-at=-0.0163,0,-1.48 --out " + dir + "/bo105.obj"), 0);
  EXPECT_EQ(body_of(dir + "/bo105.obj"), body_of(src + "bo105_fuselage.obj"));
}

TEST(PanelCli, MeshModeWritesVelocitiesAndBadInputExitsWithCode2) {
  const std::string dir = testing::TempDir();
  std::ofstream(dir + "/pts.csv") << "x,y,z\n0.5,0,0.5\n1.0,0.2,0.4\n";
  const std::string mesh = std::string(ROTORSIM_SOURCE_DIR) + "/meshes/robin_400.obj";
  ASSERT_EQ(run("panel --mesh " + mesh + " --vinf=-1,0,0 --method neumann --points " + dir + "/pts.csv --out " + dir +
                "/vel.csv --surface " + dir + "/surf.csv"), 0);
  std::ifstream vel(dir + "/vel.csv");
  std::string header, line;
  std::getline(vel, header);
  EXPECT_EQ(header, "x,y,z,u,v,w");
  int rows = 0;
  while (std::getline(vel, line)) ++rows;
  EXPECT_EQ(rows, 2);
  EXPECT_EQ(run("panel --mesh " + dir + "/none.obj --vinf 1,0,0"), 2);
  EXPECT_EQ(run("panel --mesh " + mesh + " --vinf 1,0"), 2);
  EXPECT_EQ(run("panel --mesh " + mesh + " --vinf nan,0,0"), 2);
  EXPECT_EQ(run("panel --mesh " + mesh + " --vinf 1,0,0 --method exact"), 2);
  EXPECT_EQ(run("panel"), 2);
}
