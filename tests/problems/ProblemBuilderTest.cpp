#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "common/geometry/BoxMesh.h"
#include "common/problems/ProblemBuilder.h"

namespace {

rmpd::SceneDescription boxes() {
  rmpd::SceneDescription scene;
  scene.name = "boxes";
  scene.space = rmpd::SpaceKind::SE3;
  scene.environment = rmpd::makeBox({0, 0, 0}, {4, 2, 1});
  scene.robot = {rmpd::makeBox({-0.1, -0.1, -0.1}, {0.1, 0.1, 0.1})};
  scene.defaultQuery = rmpd::Query{{-1, 1, 3, 0, 0, 0, 1}, {5, 1, 3, 0, 0, 0, 1}};
  return scene;
}

TEST(ProblemBuilderTest, MeshProblemInfersBoundsLikeOmplApp) {
  const auto problem = rmpd::buildProblem(boxes());
  EXPECT_EQ(problem->space(), rmpd::SpaceKind::SE3);
  // The environment's box, widened to hold start and goal.
  EXPECT_EQ(problem->lowerBounds(), (std::vector<double>{-1, 0, 0}));
  EXPECT_EQ(problem->upperBounds(), (std::vector<double>{5, 2, 3}));
  EXPECT_DOUBLE_EQ(problem->resolution(), 0.01);
  ASSERT_TRUE(problem->defaultQuery());
  const auto si = problem->makeSpaceInformation(1);
  EXPECT_FALSE(
      si->isValid(problem->toState(si, {2, 1, 1.0, 0, 0, 0, 1}).get()));  // through the box's top face
  EXPECT_TRUE(si->isValid(problem->toState(si, {2, 1, 2, 0, 0, 0, 1}).get()));
}

TEST(ProblemBuilderTest, GivenBoundsAreKept) {
  auto scene = boxes();
  scene.lowerBounds = {-10, -10, -10};
  scene.upperBounds = {10, 10, 10};
  const auto problem = rmpd::buildProblem(scene);
  EXPECT_EQ(problem->lowerBounds(), scene.lowerBounds);
  EXPECT_EQ(problem->upperBounds(), scene.upperBounds);
}

TEST(ProblemBuilderTest, BitmapResolutionSkipsNoCell) {
  rmpd::SceneDescription scene;
  scene.name = "grid";
  scene.space = rmpd::SpaceKind::R2;
  scene.bitmap.width = 300;
  scene.bitmap.height = 400;
  scene.bitmap.cellSize = 0.5;
  scene.bitmap.occupied.assign(300 * 400, 0);
  const auto problem = rmpd::buildProblem(scene);
  EXPECT_EQ(problem->lowerBounds(), (std::vector<double>{0, 0}));
  EXPECT_EQ(problem->upperBounds(), (std::vector<double>{150, 200}));
  // Half a cell over the diagonal (250).
  EXPECT_NEAR(problem->resolution(), 0.25 / 250.0, 1e-12);
  const auto si = problem->makeSpaceInformation(1);
  EXPECT_NEAR(si->getStateValidityCheckingResolution() * si->getMaximumExtent(), 0.25, 1e-9);
}

TEST(ProblemBuilderTest, InvalidScenesAreRejected) {
  auto noEnvironment = boxes();
  noEnvironment.environment = {};
  EXPECT_THROW(rmpd::buildProblem(noEnvironment), std::invalid_argument);
  auto noRobot = boxes();
  noRobot.robot.clear();
  EXPECT_THROW(rmpd::buildProblem(noRobot), std::invalid_argument);
  auto badQuery = boxes();
  badQuery.defaultQuery->goal = {1, 2, 3};
  EXPECT_THROW(rmpd::buildProblem(badQuery), std::invalid_argument);
  auto badBounds = boxes();
  badBounds.lowerBounds = {0, 0, 0};
  badBounds.upperBounds = {1, -1, 1};
  EXPECT_THROW(rmpd::buildProblem(badBounds), std::invalid_argument);
}

}  // namespace
