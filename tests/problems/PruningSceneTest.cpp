// The pruning problem: one seed, one tree; its home configuration is free and every query's pose has
// collision-free IK solutions that meet it.
#include <gtest/gtest.h>

#include "common/arms/ArmScene.h"
#include "common/problems/AppleTree.h"
#include "common/problems/ProblemBuilder.h"
#include "common/problems/PruningScene.h"

namespace rmpd {
namespace {

TEST(PruningSceneTest, TheSameSeedGivesTheSameTreeAndQueries) {
  const SceneDescription a = makePruningScene(7);
  const SceneDescription b = makePruningScene(7);
  ASSERT_EQ(a.environment.vertices.size(), b.environment.vertices.size());
  for (std::size_t i = 0; i < a.environment.vertices.size(); ++i)
    EXPECT_EQ(a.environment.vertices[i], b.environment.vertices[i]);
  ASSERT_EQ(a.benchmarkQueries.size(), kPruningQueries);
  for (std::size_t q = 0; q < kPruningQueries; ++q)
    EXPECT_TRUE(a.benchmarkQueries[q].goalPose->pose.isApprox(b.benchmarkQueries[q].goalPose->pose));
  EXPECT_NE(makePruningScene(8).environment.vertices.back(), a.environment.vertices.back()) << "another seed, another tree";
}

TEST(PruningSceneTest, HomeIsFreeAndEveryQueryHasValidGoalStatesThatMeetItsPose) {
  const SceneDescription scene = makePruningScene();
  const ProblemPtr problem = buildProblem(scene);
  const auto& arm = dynamic_cast<const ArmScene&>(*problem->scene());
  ASSERT_EQ(problem->benchmarkQueries().size(), kPruningQueries);
  EXPECT_TRUE(arm.isCollisionFree(scene.benchmarkQueries.front().start));
  for (std::size_t q = 0; q < kPruningQueries; ++q) {
    const PoseTarget& target = *scene.benchmarkQueries[q].goalPose;
    const auto goals = arm.goalConfigurations(target);
    EXPECT_FALSE(goals.empty()) << "query " << q + 1 << " at " << target.pose.translation().transpose();
    for (const auto& goal : goals) {
      EXPECT_TRUE(arm.isCollisionFree(goal));
      EXPECT_TRUE(arm.ik().error(target, goal).meets(target));
    }
  }
}

}  // namespace
}  // namespace rmpd
