// The certification step of post-processing (PathCertifier), directly: a path whose motions can be
// proved is proved as it is; a motion through a wall that the planning check rejects too is the
// planner's error, reported INVALID, and the path is left as it was; a motion that clips a wall
// between its samples in a narrow passage is detoured, in further rounds where the first finds none.
#include <gtest/gtest.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>

#include <filesystem>

#include "common/core/CertifiedMotions.h"
#include "common/planners/PathCertifier.h"
#include "common/problems/ProblemBuilder.h"
#include "common/problems/SceneLoader.h"
#include "common/tools/MatrixPathFile.h"

namespace rmpd {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

TEST(PathCertifierTest, ProvesAFreePathAsItIsAndReportsAMotionThroughAWallAsInvalid) {
  const ProblemPtr problem = buildProblem(builtinScene("wallhole"));
  const ob::SpaceInformationPtr si = problem->makeSpaceInformation(3);
  const ob::MotionValidatorPtr planning = si->getMotionValidator();
  const Query& query = *problem->defaultQuery();
  const auto start = problem->toState(si, query.start, "start");
  const auto goal = problem->toState(si, query.goal, "goal");
  ASSERT_TRUE(si->isValid(start.get()) && si->isValid(goal.get()));
  ASSERT_FALSE(si->checkMotion(start.get(), goal.get())) << "the wall stands between the default query's ends";

  const ScopedCertifiedMotions proof(si);
  ASSERT_TRUE(proof.certifying());
  PathCertifier certifier(si);
  const ob::PlannerTerminationCondition never([] { return false; });

  // A short step beside the start, away from the wall: proved, nothing repaired.
  std::vector<double> beside = query.start;
  beside[1] += 0.2;
  const auto next = problem->toState(si, beside, "beside");
  ASSERT_TRUE(si->isValid(next.get()));
  og::PathGeometric free(si, start.get(), next.get());
  EXPECT_EQ(certifier.certify(free, never, planning.get()), PathCertifier::Outcome::PROVED);
  EXPECT_EQ(certifier.repairs(), 0u);
  EXPECT_EQ(free.getStateCount(), 2u);
  EXPECT_TRUE(si->checkMotion(free.getState(0), free.getState(1)));

  // Straight through the wall: the planning check rejects it too, so it is no path to repair.
  og::PathGeometric through(si, start.get(), goal.get());
  EXPECT_EQ(certifier.certify(through, never, planning.get()), PathCertifier::Outcome::INVALID);
  EXPECT_EQ(through.getStateCount(), 2u) << "left as it was";
  EXPECT_EQ(certifier.repairs(), 0u);
}

// A raw crmpd-rrt path of Twistycooler (rmpd-bench --param crmpd-rrt.rrt_time_share=0 --seed 73, run
// 23, saved by --save-paths as crmpd-rrt-22.unproved-1.path) that post-processing could not prove: its
// motion 74 -> 75 turns the bar by 2.2 degrees, is checked at its ends and its middle at the problem's
// resolution, and clips the passage's wall. One
// round of detours, widened up to the whole path, got around it under 10 of 12 seeds here; the rounds
// drawn again repair it under every one.
TEST(SharedPathCertifier, DetoursAroundAClippedMotionInTwistycoolersPassageInFurtherRounds) {
  namespace fs = std::filesystem;
  const fs::path cfg = fs::path(RMPD_SHARED_DIR) / "omplapp" / "3D" / "Twistycooler.cfg";
  if (!fs::exists(cfg)) GTEST_SKIP() << "shared OMPL.app problem not found at " << cfg;
  const ProblemPtr problem = buildProblem(loadScene(cfg.string()));
  const auto values = readMatrixPath(std::string(RMPD_TEST_DATA_DIR) + "/twistycooler-unproved-raw.path");
  const ob::PlannerTerminationCondition never([] { return false; });
  unsigned laterRounds = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const ob::SpaceInformationPtr si = problem->makeSpaceInformation(seed);
    const ob::MotionValidatorPtr planning = si->getMotionValidator();
    og::PathGeometric path(si);
    for (const auto& state : values) path.append(problem->toState(si, state).get());
    const std::size_t clipped = 74;
    ASSERT_TRUE(planning->checkMotion(path.getState(clipped), path.getState(clipped + 1)))
        << "the planning check passes the clipped motion";

    const ScopedCertifiedMotions proof(si);
    ASSERT_FALSE(si->checkMotion(path.getState(clipped), path.getState(clipped + 1))) << "the proof does not";
    PathCertifier certifier(si);
    ASSERT_EQ(certifier.certify(path, never, planning.get()), PathCertifier::Outcome::PROVED)
        << "seed " << seed;
    EXPECT_EQ(certifier.repairs(), 1u) << "seed " << seed;
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
      EXPECT_TRUE(si->checkMotion(path.getState(i), path.getState(i + 1)))
          << "seed " << seed << ", motion " << i;
    laterRounds += certifier.detourRounds() - certifier.repairs();
  }
  EXPECT_GT(laterRounds, 0u) << "some seed needed a second round";
}

}  // namespace
}  // namespace rmpd
