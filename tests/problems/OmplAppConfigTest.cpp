#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "common/geometry/MeshLoader.h"
#include "common/problems/OmplAppConfig.h"
#include "common/problems/ProblemBuilder.h"
#include "common/problems/SceneLoader.h"

namespace fs = std::filesystem;

namespace {

// A unit cube as OBJ text, offset by (x, y, z).
std::string cubeObj(double x, double y, double z, double size = 1.0) {
  std::ostringstream out;
  for (int k = 0; k < 8; ++k)
    out << "v " << x + ((k & 1) ? size : 0) << ' ' << y + ((k & 2) ? size : 0) << ' '
        << z + ((k & 4) ? size : 0) << '\n';
  out << "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
  return out.str();
}

class OmplAppConfigTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("rmpd_cfg_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(dir_ / "meshes");
    write("meshes/env.obj", cubeObj(4, -5, -5, 2.0));  // a block x in [4, 6]
    write("meshes/robot.obj", cubeObj(10, 10, 10));    // centroid (10.5, 10.5, 10.5)
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) {
    const fs::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return path.string();
  }

  template <typename E>
  static std::string errorOf(const std::string& path) {
    try {
      rmpd::loadOmplAppConfig(path);
    } catch (const E& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
};

constexpr const char* kSe3 = R"(# a comment
[problem]
name = cubes
robot = meshes/robot.obj
world = meshes/env.obj
start.x = 0.0
start.y = 0
start.z = 0
start.theta = 0
start.axis.x = 1
start.axis.y = 0
start.axis.z = 0
goal.x = 9.5
goal.y = 1.0
goal.z = -0.5
goal.theta = 1.5707963267948966
goal.axis.x = 0
goal.axis.y = 0
goal.axis.z = 2

[benchmark]
time_limit=20.0
)";

TEST_F(OmplAppConfigTest, ReadsAnSe3ProblemWithMeshesRelativeToTheFile) {
  const auto scene = rmpd::loadOmplAppConfig(write("cubes.cfg", kSe3));
  EXPECT_EQ(scene.name, "cubes");
  EXPECT_EQ(scene.space, rmpd::SpaceKind::SE3);
  ASSERT_EQ(scene.robot.size(), 1u);
  // The robot frame's origin is the robot's vertex centroid, as in OMPL.app.
  EXPECT_LT(rmpd::vertexCentroid(scene.robot[0]).norm(), 1e-9);
  EXPECT_NEAR(scene.robot[0].boundsMin().x(), -0.5, 1e-9);
  ASSERT_TRUE(scene.defaultQuery);
  const auto& g = scene.defaultQuery->goal;
  ASSERT_EQ(g.size(), 7u);
  EXPECT_DOUBLE_EQ(g[0], 9.5);
  EXPECT_DOUBLE_EQ(g[2], -0.5);
  // pi/2 about z (the axis is normalised): x y z w = 0 0 sin(pi/4) cos(pi/4).
  EXPECT_NEAR(g[3], 0.0, 1e-12);
  EXPECT_NEAR(g[4], 0.0, 1e-12);
  EXPECT_NEAR(g[5], std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(g[6], std::sqrt(0.5), 1e-12);
  const auto& s = scene.defaultQuery->start;
  EXPECT_EQ(s, (std::vector<double>{0, 0, 0, 0, 0, 0, 1}));
  EXPECT_TRUE(scene.lowerBounds.empty()) << "no volume.*: bounds are left to buildProblem()";
}

TEST_F(OmplAppConfigTest, BoundsAreInferredFromTheEnvironmentAndTheQuery) {
  const auto problem = rmpd::buildProblem(rmpd::loadOmplAppConfig(write("cubes.cfg", kSe3)));
  // The block is x in [4, 6], y and z in [-5, -3]; the start (0, 0, 0) and the goal (9.5, 1, -0.5)
  // widen it, as OMPL.app's InferProblemDefinitionBounds does.
  EXPECT_EQ(problem->lowerBounds(), (std::vector<double>{0.0, -5.0, -5.0}));
  EXPECT_EQ(problem->upperBounds(), (std::vector<double>{9.5, 1.0, 0.0}));
  EXPECT_DOUBLE_EQ(problem->resolution(), 0.01);
}

TEST_F(OmplAppConfigTest, VolumeGivesTheBounds) {
  const std::string cfg = std::string(kSe3) +
                          "\n[problem]\nvolume.min.x = -20\nvolume.min.y = -21\nvolume.min.z = -22\n"
                          "volume.max.x = 20\nvolume.max.y = 21\nvolume.max.z = 22\n";
  const auto scene = rmpd::loadOmplAppConfig(write("volume.cfg", cfg));
  EXPECT_EQ(scene.lowerBounds, (std::vector<double>{-20, -21, -22}));
  EXPECT_EQ(scene.upperBounds, (std::vector<double>{20, 21, 22}));
}

TEST_F(OmplAppConfigTest, ReadsAnSe2Problem) {
  const std::string cfg =
      "[problem]\nrobot = meshes/robot.obj\nworld = meshes/env.obj\nstart.x = 1\nstart.y = 2\nstart.theta = "
      "0.5\n"
      "goal.x = 8\ngoal.y = -1\ngoal.theta = -3\nvolume.min.x = -10\nvolume.min.y = -10\nvolume.max.x = 10\n"
      "volume.max.y = 10\n";
  const auto scene = rmpd::loadOmplAppConfig(write("planar.cfg", cfg));
  EXPECT_EQ(scene.space, rmpd::SpaceKind::SE2);
  EXPECT_EQ(scene.name, "planar");  // no name: the file's stem
  ASSERT_TRUE(scene.defaultQuery);
  EXPECT_EQ(scene.defaultQuery->start, (std::vector<double>{1, 2, 0.5}));
  EXPECT_EQ(scene.defaultQuery->goal, (std::vector<double>{8, -1, -3}));
  EXPECT_EQ(scene.lowerBounds, (std::vector<double>{-10, -10}));
  // SE2: the centroid is taken off in x and y only, the robot keeps its height.
  const Eigen::Vector3d c = rmpd::vertexCentroid(scene.robot[0]);
  EXPECT_NEAR(c.head<2>().norm(), 0.0, 1e-9);
  EXPECT_NEAR(c.z(), 10.5, 1e-9);
}

TEST_F(OmplAppConfigTest, MalformedContentNamesFileAndKey) {
  const std::string noRobot =
      write("norobot.cfg", "[problem]\nworld = meshes/env.obj\nstart.x=0\nstart.y=0\n");
  std::string message = errorOf<std::invalid_argument>(noRobot);
  EXPECT_NE(message.find(noRobot), std::string::npos) << message;
  EXPECT_NE(message.find("'robot'"), std::string::npos) << message;

  std::string bad = kSe3;
  bad.replace(bad.find("goal.x = 9.5"), 12, "goal.x = nine");
  const std::string badNumber = write("badnumber.cfg", bad);
  message = errorOf<std::invalid_argument>(badNumber);
  EXPECT_NE(message.find("goal.x"), std::string::npos) << message;
  EXPECT_NE(message.find(badNumber), std::string::npos) << message;

  const std::string partial = write("partial.cfg", std::string(kSe3) + "[problem]\nvolume.min.x = 0\n");
  message = errorOf<std::invalid_argument>(partial);
  EXPECT_NE(message.find("volume"), std::string::npos) << message;

  std::string noAxis = kSe3;
  noAxis.replace(noAxis.find("goal.axis.z = 2"), 15, "goal.axis.z = 0");
  message = errorOf<std::invalid_argument>(write("noaxis.cfg", noAxis));
  EXPECT_NE(message.find("axis"), std::string::npos) << message;

  message = errorOf<std::invalid_argument>(write("garbage.cfg", "[problem]\nthis line has no equals sign\n"));
  EXPECT_NE(message.find("line 2"), std::string::npos) << message;
}

TEST_F(OmplAppConfigTest, MissingOrCorruptFilesAreNamed) {
  const std::string missingCfg = (dir_ / "nope.cfg").string();
  std::string message = errorOf<std::runtime_error>(missingCfg);
  EXPECT_NE(message.find(missingCfg), std::string::npos) << message;

  std::string missingMesh = kSe3;
  missingMesh.replace(missingMesh.find("meshes/env.obj"), 14, "meshes/gone.dae");
  message = errorOf<std::runtime_error>(write("missingmesh.cfg", missingMesh));
  EXPECT_NE(message.find((dir_ / "meshes" / "gone.dae").string()), std::string::npos) << message;

  write("meshes/broken.dae", "<COLLADA><library_geometries");
  std::string corrupt = kSe3;
  corrupt.replace(corrupt.find("meshes/robot.obj"), 16, "meshes/broken.dae");
  message = errorOf<std::runtime_error>(write("corrupt.cfg", corrupt));
  EXPECT_NE(message.find((dir_ / "meshes" / "broken.dae").string()), std::string::npos) << message;
}

// Every shared OMPL.app problem: it loads, its bounds are the file's volume and hold the query,
// start and goal are valid, and so is every state of OMPL.app's own reference solution (which
// checks the robot-frame convention: the robot's centroid is the frame's origin).
class SharedConfig : public ::testing::TestWithParam<std::string> {};

TEST_P(SharedConfig, LoadsWithValidQueryAndReferencePath) {
  const fs::path dir = fs::path(RMPD_SHARED_DIR) / "omplapp" / "3D";
  const fs::path cfg = dir / (GetParam() + ".cfg");
  if (!fs::exists(cfg)) GTEST_SKIP() << "shared OMPL.app problem not found at " << cfg;
  const auto scene = rmpd::loadScene(cfg.string());
  EXPECT_EQ(scene.space, rmpd::SpaceKind::SE3);
  ASSERT_EQ(scene.lowerBounds.size(), 3u);
  ASSERT_TRUE(scene.defaultQuery);
  const auto problem = rmpd::buildProblem(scene);
  const auto si = problem->makeSpaceInformation(1);
  for (const auto* q : {&scene.defaultQuery->start, &scene.defaultQuery->goal}) {
    for (int a = 0; a < 3; ++a) {
      EXPECT_GE((*q)[a], problem->lowerBounds()[a]);
      EXPECT_LE((*q)[a], problem->upperBounds()[a]);
    }
  }
  // Sensible bounds: the environment's box and the bounds overlap on every axis, and are of a size.
  const auto envLo = scene.environment.boundsMin(), envHi = scene.environment.boundsMax();
  for (int a = 0; a < 3; ++a) {
    EXPECT_LT(problem->lowerBounds()[a], envHi[a]);
    EXPECT_GT(problem->upperBounds()[a], envLo[a]);
    EXPECT_GT(problem->upperBounds()[a] - problem->lowerBounds()[a], 0.1 * (envHi[a] - envLo[a]));
  }
  const auto pdef = problem->makeProblemDefinition(si, *scene.defaultQuery);
  EXPECT_TRUE(si->isValid(pdef->getStartState(0))) << "start in collision or out of bounds";
  EXPECT_TRUE(si->isValid(problem->toState(si, scene.defaultQuery->goal).get()))
      << "goal in collision or out of bounds";

  std::ifstream path(dir / (GetParam() + ".path"));
  std::string line;
  int states = 0, invalid = 0;
  while (std::getline(path, line)) {
    std::istringstream in(line);
    std::vector<double> v(7);
    if (!(in >> v[0] >> v[1] >> v[2] >> v[3] >> v[4] >> v[5] >> v[6])) continue;
    ++states;
    if (!si->isValid(problem->toState(si, v).get())) ++invalid;
  }
  EXPECT_GT(states, 10);
  EXPECT_EQ(invalid, 0) << "of " << states << " reference states";
}

INSTANTIATE_TEST_SUITE_P(OmplApp, SharedConfig,
                         ::testing::Values("Apartment", "Easy", "Twistycool", "Twistycooler"));

}  // namespace
