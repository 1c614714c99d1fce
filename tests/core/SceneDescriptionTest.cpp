#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

#include "common/core/SceneDescription.h"

namespace {

rmpd::SceneDescription oneTriangleScene() {
  rmpd::TriangleMesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.triangles = {{0, 1, 2}};
  rmpd::SceneDescription scene;
  scene.name = "tri";
  scene.space = rmpd::SpaceKind::SE3;
  scene.environment = mesh;
  scene.robot = {mesh};
  return scene;
}

std::string validationMessage(const rmpd::SceneDescription& scene) {
  try {
    scene.validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(SceneDescription, AcceptsAWellFormedScene) { EXPECT_EQ(validationMessage(oneTriangleScene()), ""); }

TEST(SceneDescription, NamesAnIndexOutOfRange) {
  auto scene = oneTriangleScene();
  scene.environment.triangles[0][2] = 7;
  EXPECT_NE(validationMessage(scene).find("out of range"), std::string::npos);
}

TEST(SceneDescription, RejectsAnEmptyMeshAndAnEmptyRobot) {
  auto scene = oneTriangleScene();
  scene.environment = {};
  EXPECT_NE(validationMessage(scene).find("no triangles"), std::string::npos);
  scene = oneTriangleScene();
  scene.robot.clear();
  EXPECT_NE(validationMessage(scene).find("robot"), std::string::npos);
}

TEST(SceneDescription, RejectsBadBoundsAndQueries) {
  auto scene = oneTriangleScene();
  scene.lowerBounds = {0, 0, 0};
  scene.upperBounds = {1, -1, 1};
  EXPECT_NE(validationMessage(scene).find("not below"), std::string::npos);
  scene = oneTriangleScene();
  scene.defaultQuery = rmpd::Query{{0, 0, 0, 0, 0, 0, 1}, {0, 0, std::numeric_limits<double>::quiet_NaN(), 0, 0, 0, 1}};
  EXPECT_NE(validationMessage(scene).find("not finite"), std::string::npos);
  scene.defaultQuery = rmpd::Query{{0, 0, 0}, {0, 0, 0, 0, 0, 0, 1}};
  EXPECT_NE(validationMessage(scene).find("needs 7"), std::string::npos);
}

TEST(SceneDescription, RejectsAMalformedBitmap) {
  rmpd::SceneDescription scene;
  scene.name = "grid";
  scene.space = rmpd::SpaceKind::R2;
  scene.bitmap.width = 4;
  scene.bitmap.height = 4;
  scene.bitmap.occupied.assign(15, 0);
  EXPECT_NE(validationMessage(scene).find("expected 16"), std::string::npos);
}

}  // namespace
