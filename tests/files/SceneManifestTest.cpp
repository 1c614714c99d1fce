#include "common/files/SceneManifest.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace rmpd {
namespace {

namespace fs = std::filesystem;

/** A temporary directory with a box mesh (OBJ, written by the test) and manifests beside it. */
class SceneManifestTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() /
          ("rmpd-manifest-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir);
    fs::create_directories(dir / "meshes");
    writeBox(dir / "meshes" / "box.obj", 0.0, 10.0);
    writeBox(dir / "meshes" / "robot.obj", 1.0, 3.0);
  }
  void TearDown() override { fs::remove_all(dir); }

  static void writeBox(const fs::path& file, double lo, double hi) {
    std::ofstream out(file);
    for (int i = 0; i < 8; ++i)
      out << "v " << (i & 1 ? hi : lo) << ' ' << (i & 2 ? hi : lo) << ' ' << (i & 4 ? hi : lo) << '\n';
    const int faces[12][3] = {{1, 2, 4}, {1, 4, 3}, {5, 7, 8}, {5, 8, 6}, {1, 5, 6}, {1, 6, 2},
                              {3, 4, 8}, {3, 8, 7}, {1, 3, 7}, {1, 7, 5}, {2, 6, 8}, {2, 8, 4}};
    for (const auto& f : faces) out << "f " << f[0] << ' ' << f[1] << ' ' << f[2] << '\n';
  }

  std::string write(const std::string& name, const std::string& text) const {
    const fs::path file = dir / name;
    std::ofstream(file) << text;
    return file.string();
  }

  template <class Failure>
  void expectFailure(const std::string& text, const std::string& fragment) const {
    const std::string file = write("bad.pbtxt", text);
    try {
      loadSceneManifest(file);
      FAIL() << "expected a failure mentioning '" << fragment << "'";
    } catch (const Failure& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  }

  fs::path dir;
};

TEST_F(SceneManifestTest, LoadsMeshesRelativeToTheManifest) {
  const std::string file = write("room.pbtxt", R"(
      environment: "meshes/box.obj"
      robot: "meshes/robot.obj"
      bounds { lower: [-5, -5, -5] upper: [15, 15, 15] }
      default_query { start: [-2, -2, -2, 0, 0, 0, 1] goal: [12, 12, 12, 0, 0, 0, 1] }
  )");
  const SceneDescription scene = loadSceneManifest(file);
  EXPECT_EQ(scene.name, "room");  // the file stem
  EXPECT_EQ(scene.space, SpaceKind::SE3);
  EXPECT_EQ(scene.environment.triangles.size(), 12u);
  ASSERT_EQ(scene.robot.size(), 1u);
  EXPECT_EQ(scene.robot[0].boundsMin().x(), 1.0);  // robot_origin "file": the mesh's own frame
  EXPECT_EQ(scene.upperBounds, (std::vector<double>{15, 15, 15}));
  ASSERT_TRUE(scene.defaultQuery);
  EXPECT_EQ(scene.defaultQuery->goal[0], 12.0);
}

TEST_F(SceneManifestTest, LoadsAnArmItsEnvironmentAndAGoalPose) {
  write("two-links.urdf", R"(<robot name="two">
      <link name="base"/>
      <link name="tool"><collision><geometry><mesh filename="meshes/box.obj" scale="0.1 0.1 0.4"/></geometry></collision></link>
      <joint name="turn" type="revolute"><parent link="base"/><child link="tool"/><axis xyz="0 0 1"/>
        <limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
    </robot>)");
  const std::string file = write("arm.pbtxt", R"(
      space: "joints"
      arm_urdf: "two-links.urdf"
      tool_link: "tool"
      environment: "meshes/box.obj"
      default_query { start: [0.5] goal_pose { pose: [1, 0, 0, 0, 0, 0, 1] approach_axis: [0, 0, 1] } }
  )");
  const SceneDescription scene = loadSceneManifest(file);
  EXPECT_EQ(scene.space, SpaceKind::JOINTS);
  EXPECT_NE(scene.armUrdf.find("<robot name=\"two\">"), std::string::npos) << "the URDF's text";
  ASSERT_EQ(scene.robot.size(), 1u) << "the mesh the URDF names, read to travel with the scene";
  EXPECT_EQ(scene.robot[0].triangles.size(), 12u);
  EXPECT_EQ(scene.toolLink, "tool");
  ASSERT_TRUE(scene.defaultQuery && scene.defaultQuery->goalPose);
  EXPECT_TRUE(scene.defaultQuery->goal.empty());
  EXPECT_EQ(scene.defaultQuery->goalPose->pose.translation().x(), 1.0);
  EXPECT_TRUE(scene.defaultQuery->goalPose->approachRollFree);
  EXPECT_EQ(scene.defaultQuery->goalPose->positionTolerance, PoseTarget::kDefaultPositionTolerance);

  expectFailure<std::invalid_argument>("space: \"joints\" environment: \"meshes/box.obj\"", "needs the arm's URDF");
  expectFailure<std::invalid_argument>(
      "environment: \"meshes/box.obj\" robot: \"meshes/robot.obj\" "
      "default_query { start: [0, 0, 0, 0, 0, 0, 1] goal_pose { pose: [1, 0, 0, 0, 0, 0, 1] } }",
      "only an arm can reach");
  expectFailure<std::invalid_argument>(
      "space: \"joints\" arm_urdf: \"two-links.urdf\" tool_link: \"tool\" environment: \"meshes/box.obj\" "
      "default_query { start: [0] goal_pose { pose: [1, 0, 0] } }",
      "a pose needs 7");
}

TEST_F(SceneManifestTest, CentroidOriginAndExplicitNameAndSpace) {
  const std::string file = write("planar.pbtxt", R"(
      name: "flat"
      space: "SE2"
      environment: "meshes/box.obj"
      environment: "meshes/box.obj"
      robot: "meshes/robot.obj"
      robot_origin: "centroid"
  )");
  const SceneDescription scene = loadSceneManifest(file);
  EXPECT_EQ(scene.name, "flat");
  EXPECT_EQ(scene.space, SpaceKind::SE2);
  EXPECT_EQ(scene.environment.triangles.size(), 24u);  // both files, merged
  EXPECT_DOUBLE_EQ(scene.robot[0].boundsMin().x(), -1.0);
  EXPECT_DOUBLE_EQ(scene.robot[0].boundsMax().y(), 1.0);
  EXPECT_DOUBLE_EQ(scene.robot[0].boundsMin().z(), 1.0);  // SE2 keeps the robot's height
  EXPECT_TRUE(scene.lowerBounds.empty());
  EXPECT_FALSE(scene.defaultQuery);
}

TEST_F(SceneManifestTest, NamesTheProblemOfABadManifest) {
  expectFailure<std::invalid_argument>("environment: \"meshes/box.obj\"\nrobot: [oops\n", "line 2");
  expectFailure<std::invalid_argument>("space: \"SE4\"", "unknown space 'SE4'");
  expectFailure<std::invalid_argument>("environment: \"meshes/box.obj\"", "no robot mesh");
  expectFailure<std::invalid_argument>("robot: \"meshes/robot.obj\"", "no environment mesh");
  expectFailure<std::invalid_argument>("space: \"R2\"", "needs a bitmap");
  expectFailure<std::invalid_argument>(
      "environment: \"meshes/box.obj\" robot: \"meshes/robot.obj\" robot_origin: \"middle\"", "robot_origin");
  expectFailure<std::invalid_argument>(
      "environment: \"meshes/box.obj\" robot: \"meshes/robot.obj\" bounds { lower: [0, 0] upper: [1, 1] }", "bounds");
  expectFailure<std::invalid_argument>(
      "environment: \"meshes/box.obj\" robot: \"meshes/robot.obj\" default_query { start: [0, 0, 0] goal: [1, 1, 1] }",
      "default start");
  expectFailure<std::runtime_error>("environment: \"meshes/missing.dae\" robot: \"meshes/robot.obj\"", "missing.dae");
  EXPECT_THROW(loadSceneManifest((dir / "absent.pbtxt").string()), std::runtime_error);
}

TEST_F(SceneManifestTest, LoadsTheSharedApartment) {
  const fs::path shared = fs::path(RMPD_SHARED_DIR) / "omplapp" / "3D";
  if (!fs::exists(shared / "Apartment_env.dae")) GTEST_SKIP() << "no OMPL.app meshes under " << shared;
  const std::string file = write("apartment.pbtxt", "environment: \"" + (shared / "Apartment_env.dae").string() +
                                                        "\"\nrobot: \"" + (shared / "Apartment_robot.dae").string() +
                                                        "\"\nrobot_origin: \"centroid\"\n");
  const SceneDescription scene = loadSceneManifest(file);
  EXPECT_GT(scene.environment.triangles.size(), 30000u);
  EXPECT_NO_THROW(scene.validate());
}

}  // namespace
}  // namespace rmpd
