// What armFromUrdf() reads, what it refuses by name, and how an arm's meshes travel with its scene.
#include <gtest/gtest.h>

#include "common/arms/SceneArm.h"
#include "common/arms/Ur5Arm.h"
#include "common/arms/UrdfLoader.h"
#include "common/geometry/BoxMesh.h"

namespace rmpd {
namespace {

std::string twoLinks(const std::string& jointType, const std::string& extra, const std::string& geometry) {
  return "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"><collision><geometry>" + geometry +
         "</geometry></collision></link><joint name=\"j\" type=\"" + jointType +
         "\"><parent link=\"a\"/><child link=\"b\"/><axis xyz=\"0 0 2\"/>" + extra + "</joint></robot>";
}

std::string refusal(const std::string& xml) {
  try {
    armFromUrdf(xml, ".", "'test.urdf'");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(UrdfLoaderTest, ReadsJointsLimitsAndShapes) {
  const ArmModel arm = armFromUrdf(ur5Urdf(), ".", "ur5");
  EXPECT_EQ(arm.name(), "ur5");
  ASSERT_EQ(arm.links().size(), 8u);  // base, six moving links, the fixed tool
  EXPECT_EQ(arm.joints()[2].name, "elbow_joint");
  EXPECT_NEAR(arm.joints()[2].upper, M_PI, 1e-6);
  EXPECT_EQ(arm.links().back().joint, -1) << "ee_link is fixed to wrist_3_link";
  for (const auto& link : arm.links()) EXPECT_EQ(link.shapes.size(), 1u) << link.name;

  const ArmModel continuous = armFromUrdf(twoLinks("continuous", "", "<sphere radius=\"0.1\"/>"), ".", "c");
  ASSERT_EQ(continuous.dimension(), 1u);
  EXPECT_EQ(continuous.joints()[0].type, ArmJointType::CONTINUOUS);
  EXPECT_NEAR(continuous.joints()[0].axis.norm(), 1.0, 1e-12) << "the axis is normalised";
  const ArmModel prismatic = armFromUrdf(
      twoLinks("prismatic", "<limit lower=\"0\" upper=\"0.5\" effort=\"1\" velocity=\"1\"/>", "<box size=\"1 1 1\"/>"), ".", "p");
  EXPECT_EQ(prismatic.joints()[0].type, ArmJointType::PRISMATIC);
  EXPECT_EQ(prismatic.joints()[0].upper, 0.5);
}

TEST(UrdfLoaderTest, RefusesWhatItCannotPlanForByName) {
  EXPECT_NE(refusal("<robot name=\"r\"><link").find("could not be parsed"), std::string::npos);
  EXPECT_NE(refusal(twoLinks("floating", "", "<sphere radius=\"0.1\"/>")).find("joint 'j' is floating or planar"),
            std::string::npos);
  EXPECT_NE(refusal(twoLinks("continuous", "", "<mesh filename=\"package://ur/meshes/b.dae\"/>")).find("package://"),
            std::string::npos);
  EXPECT_NE(refusal(twoLinks("continuous", "", "<mesh filename=\"missing.stl\"/>")).find("link 'b'"), std::string::npos);
  EXPECT_NE(refusal(twoLinks("continuous", "", "<sphere radius=\"0\"/>")).find("radius <= 0"), std::string::npos);
}

TEST(UrdfLoaderTest, MeshesTravelWithTheSceneInUrdfMeshFilesOrder) {
  const std::string xml = R"(<robot name="m">
      <link name="base"/>
      <link name="wrist"><collision><geometry><mesh filename="meshes/w.obj" scale="2 2 2"/></geometry></collision></link>
      <link name="elbow">
        <collision><geometry><mesh filename="meshes/e.obj"/></geometry></collision>
        <collision><geometry><mesh filename="meshes/w.obj"/></geometry></collision>
      </link>
      <joint name="j1" type="revolute"><parent link="base"/><child link="elbow"/><axis xyz="0 0 1"/>
        <limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
      <joint name="j2" type="fixed"><parent link="elbow"/><child link="wrist"/></joint>
    </robot>)";
  // Links by name (elbow before wrist), each file once.
  EXPECT_EQ(urdfMeshFiles(xml, "m"), (std::vector<std::string>{"meshes/e.obj", "meshes/w.obj"}));

  SceneDescription scene;
  scene.name = "m";
  scene.space = SpaceKind::JOINTS;
  scene.armUrdf = xml;
  scene.robot = {makeBox({0, 0, 0}, {1, 1, 1}), makeBox({0, 0, 0}, {0.1, 0.1, 0.1})};
  const ArmModel arm = sceneArm(scene, "m");  // reads no file: there is none
  ASSERT_EQ(arm.links().size(), 3u);
  const int wrist = arm.linkIndex("wrist");
  ASSERT_GE(wrist, 0);
  ASSERT_EQ(arm.links()[static_cast<std::size_t>(wrist)].shapes.size(), 1u);
  const auto& shape = *arm.links()[static_cast<std::size_t>(wrist)].shapes[0].geometry;
  EXPECT_NEAR(shape.aabb_local.max_.x(), 0.2, 1e-9) << "the carried 0.1 m box at the URDF's scale 2";

  scene.robot.pop_back();
  try {
    sceneArm(scene, "m");
    ADD_FAILURE() << "a scene carrying one mesh of two was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("names 2 mesh file(s), and the scene carries 1"), std::string::npos) << e.what();
  }
  try {
    armFromUrdf(xml, "", "m", {{"meshes/e.obj", makeBox({0, 0, 0}, {1, 1, 1})}});
    ADD_FAILURE() << "a mesh that did not come was read from somewhere";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'meshes/w.obj', which did not come with the scene"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rmpd
