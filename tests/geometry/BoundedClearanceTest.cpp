// Scene::signedClearance, which reads the robot's points ball by ball (PointCover), equal to reading
// every point; and Scene::signedClearanceUpTo, which cRMPD asks of candidates that only matter below a ceiling: equal to
// signedClearance() wherever that is at most the ceiling, and above the ceiling yet no larger than it
// elsewhere, on random states of every built-in scene (the pruning arm too) and of the shared OMPL.app
// problems. The states come in a random walk as well as uniformly, so that the scenes' start at the
// last deepest point is exercised both near and far from the last query.
#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/StateSampler.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <random>
#include <string>

#include "common/arms/ArmScene.h"
#include "common/arms/JointSpace.h"
#include "common/core/Problem.h"
#include "common/geometry/MeshScene.h"
#include "common/geometry/RigidPose.h"
#include "common/problems/ProblemBuilder.h"
#include "common/problems/SceneLoader.h"

namespace fs = std::filesystem;

namespace {

constexpr int kSamples = 20000;

/// The scene's f_clr read at every one of its points, skipping none (what its PointCover reads
/// must equal).
double everyPointRead(const rmpd::Problem& problem, const ompl::base::StateSpace& space,
                      const ompl::base::State* state) {
  if (const auto* mesh = dynamic_cast<const rmpd::MeshScene*>(problem.scene().get()))
    return mesh->field().largestPenetration(rmpd::poseFromState(mesh->space(), state), mesh->robotPoints());
  const auto* arm = dynamic_cast<const rmpd::ArmScene*>(problem.scene().get());
  if (arm == nullptr) throw std::logic_error("a scene that is neither a mesh nor an arm");
  const auto poses = arm->arm().linkPoses(rmpd::jointValues(space, state));
  double worst = -std::numeric_limits<double>::infinity();
  for (std::size_t l = 0; l < poses.size(); ++l)
    if (!arm->linkPoints()[l].empty())
      worst = std::max(worst, arm->field().largestPenetration(poses[l], arm->linkPoints()[l].points()));
  return worst;
}

void check(const rmpd::ProblemPtr& problem) {
  const auto si = problem->makeSpaceInformation(77);
  auto sampler = si->allocStateSampler();
  ompl::base::ScopedState<> state(si);
  ompl::base::ScopedState<> previous(si);
  sampler->sampleUniform(previous.get());
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double step = 0.02 * si->getMaximumExtent();
  int exactAnswers = 0;
  int stoppedEarly = 0;
  for (int i = 0; i < kSamples; ++i) {
    if (i % 2 == 0) {
      sampler->sampleUniform(state.get());
    } else {
      sampler->sampleUniformNear(state.get(), previous.get(), step);
    }
    si->copyState(previous.get(), state.get());
    const double exact = problem->scene()->signedClearance(state.get());
    ASSERT_EQ(exact, everyPointRead(*problem, *si->getStateSpace(), state.get())) << "state " << i;
    const double ceiling = exact + unit(rng) * (0.5 * std::abs(exact) + 0.01);
    const double bounded = problem->scene()->signedClearanceUpTo(state.get(), ceiling);
    if (exact <= ceiling) {
      ASSERT_EQ(bounded, exact) << "state " << i << ", ceiling " << ceiling;
      ++exactAnswers;
    } else {
      ASSERT_GT(bounded, ceiling) << "state " << i;
      ASSERT_LE(bounded, exact) << "state " << i;
      stoppedEarly += bounded < exact ? 1 : 0;
    }
  }
  EXPECT_GT(exactAnswers, kSamples / 4);
  EXPECT_GT(stoppedEarly, kSamples / 20) << "the scene should stop early above the ceiling";
}

class BuiltinBoundedClearance : public ::testing::TestWithParam<std::string> {};

TEST_P(BuiltinBoundedClearance, IsExactUpToTheCeilingAndALowerBoundAboveIt) {
  check(rmpd::buildProblem(rmpd::builtinScene(GetParam())));
}

INSTANTIATE_TEST_SUITE_P(Scenes, BuiltinBoundedClearance,
                         ::testing::Values("wallhole", "corridor", "cage", "pruning"));

class SharedBoundedClearance : public ::testing::TestWithParam<std::string> {};

TEST_P(SharedBoundedClearance, IsExactUpToTheCeilingAndALowerBoundAboveIt) {
  const fs::path cfg = fs::path(RMPD_SHARED_DIR) / "omplapp" / "3D" / (GetParam() + ".cfg");
  if (!fs::exists(cfg)) GTEST_SKIP() << "shared OMPL.app problem not found at " << cfg;
  check(rmpd::buildProblem(rmpd::loadScene(cfg.string())));
}

INSTANTIATE_TEST_SUITE_P(OmplApp, SharedBoundedClearance,
                         ::testing::Values("Twistycooler", "Apartment", "Twistycool", "Easy"));

}  // namespace
