// What armFromUrdf() reads, and what it refuses by name.
#include <gtest/gtest.h>

#include "common/arms/UrdfLoader.h"
#include "common/arms/Ur5Arm.h"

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

}  // namespace
}  // namespace rmpd
