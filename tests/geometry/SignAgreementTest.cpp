// The sign of the constant-time signed clearance against FCL's exact collision check, on uniformly
// random states (uniform in the bounds, uniform rotation) of the built-in scenes and of the shared
// OMPL.app problems. The issue asks for at least 99% on each; the figures are printed.
#include <gtest/gtest.h>
#include <ompl/base/StateSampler.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "common/core/Problem.h"
#include "common/problems/ProblemBuilder.h"
#include "common/problems/SceneLoader.h"

namespace fs = std::filesystem;

namespace {

constexpr int kSamples = 5000;

struct Agreement {
  double fraction = 0.0;
  int missed = 0;   ///< FCL: collision, clearance: free
  int phantom = 0;  ///< FCL: free, clearance: collision
  double freeFraction = 0.0;
};

Agreement measure(const rmpd::ProblemPtr& problem) {
  const auto si = problem->makeSpaceInformation(2024);
  auto sampler = si->allocStateSampler();
  auto* state = si->allocState();
  Agreement a;
  int agree = 0, free = 0;
  for (int i = 0; i < kSamples; ++i) {
    sampler->sampleUniform(state);
    const bool collisionFree = problem->scene()->isCollisionFree(state);
    const bool penetrating = problem->scene()->signedClearance(state) > 0.0;
    free += collisionFree ? 1 : 0;
    if (penetrating != collisionFree)
      ++agree;
    else if (collisionFree)
      ++a.phantom;
    else
      ++a.missed;
  }
  si->freeState(state);
  a.fraction = static_cast<double>(agree) / kSamples;
  a.freeFraction = static_cast<double>(free) / kSamples;
  return a;
}

void check(const std::string& name, const rmpd::ProblemPtr& problem) {
  const Agreement a = measure(problem);
  std::printf(
      "[ sign agreement ] %-14s %6.2f%% of %d uniformly random states (%.1f%% free; %d collisions read as "
      "free, %d free states read as collisions)\n",
      name.c_str(), 100.0 * a.fraction, kSamples, 100.0 * a.freeFraction, a.missed, a.phantom);
  std::fflush(stdout);
  EXPECT_GE(a.fraction, 0.99) << name;
  // Both signs occur, or the figure says nothing.
  EXPECT_GT(a.freeFraction, 0.01) << name;
  EXPECT_LT(a.freeFraction, 0.99) << name;
}

class BuiltinAgreement : public ::testing::TestWithParam<std::string> {};

TEST_P(BuiltinAgreement, SignAgreesWithFcl) {
  check(GetParam(), rmpd::buildProblem(rmpd::builtinScene(GetParam())));
}

INSTANTIATE_TEST_SUITE_P(Scenes, BuiltinAgreement, ::testing::Values("wallhole", "corridor"));

class SharedAgreement : public ::testing::TestWithParam<std::string> {};

TEST_P(SharedAgreement, SignAgreesWithFcl) {
  const fs::path cfg = fs::path(RMPD_SHARED_DIR) / "omplapp" / "3D" / (GetParam() + ".cfg");
  if (!fs::exists(cfg)) GTEST_SKIP() << "shared OMPL.app problem not found at " << cfg;
  check(GetParam(), rmpd::buildProblem(rmpd::loadScene(cfg.string())));
}

INSTANTIATE_TEST_SUITE_P(OmplApp, SharedAgreement,
                         ::testing::Values("Twistycooler", "Apartment", "Twistycool", "Easy"));

}  // namespace
