#include "common/files/SceneStoreFile.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/problems/SceneLoader.h"

namespace rmpd {
namespace {

namespace fs = std::filesystem;

void expectSameScene(const VersionedScene& a, const VersionedScene& b) {
  const SceneDescription& x = a.description;
  const SceneDescription& y = b.description;
  EXPECT_EQ(a.version, b.version);
  EXPECT_EQ(x.name, y.name);
  EXPECT_EQ(x.space, y.space);
  EXPECT_EQ(x.bitmap.width, y.bitmap.width);
  EXPECT_EQ(x.bitmap.height, y.bitmap.height);
  EXPECT_EQ(x.bitmap.cellSize, y.bitmap.cellSize);
  EXPECT_EQ(x.bitmap.originX, y.bitmap.originX);
  EXPECT_EQ(x.bitmap.occupied, y.bitmap.occupied);
  EXPECT_EQ(x.environment.vertices, y.environment.vertices);
  EXPECT_EQ(x.environment.triangles, y.environment.triangles);
  ASSERT_EQ(x.robot.size(), y.robot.size());
  for (std::size_t i = 0; i < x.robot.size(); ++i) {
    EXPECT_EQ(x.robot[i].vertices, y.robot[i].vertices);
    EXPECT_EQ(x.robot[i].triangles, y.robot[i].triangles);
  }
  EXPECT_EQ(x.lowerBounds, y.lowerBounds);
  EXPECT_EQ(x.upperBounds, y.upperBounds);
  ASSERT_EQ(x.defaultQuery.has_value(), y.defaultQuery.has_value());
  if (x.defaultQuery) {
    EXPECT_EQ(x.defaultQuery->start, y.defaultQuery->start);
    EXPECT_EQ(x.defaultQuery->goal, y.defaultQuery->goal);
    ASSERT_EQ(x.defaultQuery->goalPose.has_value(), y.defaultQuery->goalPose.has_value());
    if (const auto& pose = x.defaultQuery->goalPose) {
      // Stored as a quaternion: the rotation comes back to rounding.
      EXPECT_TRUE(pose->pose.isApprox(y.defaultQuery->goalPose->pose, 1e-12));
      EXPECT_EQ(pose->positionTolerance, y.defaultQuery->goalPose->positionTolerance);
      EXPECT_EQ(pose->angleTolerance, y.defaultQuery->goalPose->angleTolerance);
      EXPECT_EQ(pose->approachRollFree, y.defaultQuery->goalPose->approachRollFree);
      EXPECT_EQ(pose->approachAxis, y.defaultQuery->goalPose->approachAxis);
    }
  }
  EXPECT_EQ(x.armUrdf, y.armUrdf);
  EXPECT_EQ(x.toolLink, y.toolLink);
}

TEST(SceneStoreFileTest, EncodesAndDecodesEveryBuiltinSceneExactly) {
  for (const auto& name : builtinSceneNames()) {
    SCOPED_TRACE(name);
    const VersionedScene scene{builtinScene(name), 42};
    expectSameScene(decodeStoredScene(encodeStoredScene(scene), name), scene);
  }
}

TEST(SceneStoreFileTest, KeepsAbsentBoundsAndQueryAbsent) {
  VersionedScene scene{builtinScene("wallhole"), 1};
  scene.description.lowerBounds.clear();
  scene.description.upperBounds.clear();
  scene.description.defaultQuery.reset();
  expectSameScene(decodeStoredScene(encodeStoredScene(scene), "x"), scene);
}

TEST(SceneStoreFileTest, SavesAtomicallyAndLoadsBack) {
  const fs::path dir = fs::temp_directory_path() / "rmpd-scene-store-file-test";
  fs::remove_all(dir);
  const VersionedScene first{builtinScene("corridor"), 1};
  VersionedScene second{builtinScene("corridor"), 2};
  saveStoredScene(dir, first);
  saveStoredScene(dir, second);  // replaces the first
  std::vector<std::string> errors;
  const auto loaded = loadStoredScenes(dir, [&](const fs::path& f, const std::string& why) {
    errors.push_back(f.string() + ": " + why);
  });
  EXPECT_TRUE(errors.empty());
  ASSERT_EQ(loaded.size(), 1u);
  expectSameScene(loaded[0], second);
  fs::remove_all(dir);
}

TEST(SceneStoreFileTest, ReportsCorruptFilesByName) {
  const fs::path dir = fs::temp_directory_path() / "rmpd-scene-store-corrupt-test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "broken.scene.pb") << "\x01\x02garbage";
  std::ofstream(dir / "ignored.txt") << "not a scene file";
  std::vector<std::string> errors;
  const auto loaded = loadStoredScenes(dir, [&](const fs::path& f, const std::string&) { errors.push_back(f.filename()); });
  EXPECT_TRUE(loaded.empty());
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0], "broken.scene.pb");
  EXPECT_THROW(decodeStoredScene("\x01\x02garbage", "broken"), std::runtime_error);
  fs::remove_all(dir);
}

TEST(SceneStoreFileTest, EscapesSceneNamesIntoOneDirectory) {
  const fs::path dir = "/state";
  EXPECT_EQ(storedScenePath(dir, "wallhole"), fs::path("/state/wallhole.scene.pb"));
  EXPECT_EQ(storedScenePath(dir, "../etc/x"), fs::path("/state/%2E%2E%2Fetc%2Fx.scene.pb"));
  EXPECT_NE(storedScenePath(dir, "a b"), storedScenePath(dir, "a_b"));
}

}  // namespace
}  // namespace rmpd
