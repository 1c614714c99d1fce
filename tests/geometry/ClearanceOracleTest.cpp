// MeshScene as a ClearanceOracle against FCL's exact collision check: the capped distance must never
// call a colliding state free (at least 100,000 states of every scene, a tenth of them drawn next to
// contact, where a bound is tested hardest), must equal the exact distance below its cap, its cheap
// lower bounds (the field's proof, the distance of the robot's convex hull) must never exceed it, and the
// sweep bound must cover the travel of every robot vertex along interpolated motions; and a safety
// certificate's bound (a measured distance less the sweep to another state) must never exceed the
// exact distance there.
#include <gtest/gtest.h>
#include <ompl/base/StateSampler.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>

#include "common/core/Problem.h"
#include "common/core/SafetyCertificates.h"
#include "common/geometry/MeshScene.h"
#include "common/geometry/RigidPose.h"
#include "common/problems/ProblemBuilder.h"
#include "common/problems/SceneLoader.h"

namespace fs = std::filesystem;
namespace ob = ompl::base;

namespace {

constexpr int kStates = 100000;
constexpr int kNearContactEvery = 10;  // every 10th state is drawn next to a contact
constexpr int kExactComparisons = 1000;
constexpr int kMotions = 2000;
constexpr int kCertificates = 500;
constexpr int kCertifiedQueries = 2000;

std::vector<std::string> scenes() {
  std::vector<std::string> all = {"wallhole", "corridor", "cage"};
  const fs::path shared = fs::path(RMPD_SHARED_DIR) / "omplapp" / "3D";
  for (const char* name : {"Apartment", "Easy", "Twistycool", "Twistycooler"})
    if (fs::exists(shared / (std::string(name) + ".cfg"))) all.push_back((shared / (std::string(name) + ".cfg")).string());
  return all;
}

/** A state within 2^-10 of a segment's length of the boundary between a free and a colliding state. */
bool sampleNearContact(const ob::SpaceInformation& si, const rmpd::MeshScene& scene, ob::StateSampler& sampler,
                       ob::State* out, ob::State* free, ob::State* blocked) {
  sampler.sampleUniform(free);
  sampler.sampleUniform(blocked);
  bool freeOk = scene.isCollisionFree(free);
  if (freeOk == scene.isCollisionFree(blocked)) return false;
  if (!freeOk) std::swap(free, blocked);
  double lo = 0.0, hi = 1.0;  // free at lo, colliding at hi
  for (int i = 0; i < 10; ++i) {
    const double mid = 0.5 * (lo + hi);
    si.getStateSpace()->interpolate(free, blocked, mid, out);
    (scene.isCollisionFree(out) ? lo : hi) = mid;
  }
  si.getStateSpace()->interpolate(free, blocked, lo, out);
  return true;
}

class ClearanceOracle : public ::testing::TestWithParam<std::string> {};

TEST_P(ClearanceOracle, NeverCallsACollidingStateFreeAndIsExactBelowItsCap) {
  const auto description = rmpd::loadScene(GetParam());
  const auto problem = rmpd::buildProblem(description);
  const auto* scene = dynamic_cast<const rmpd::MeshScene*>(problem->scene().get());
  ASSERT_NE(scene, nullptr);
  // The hull's bound is tested on every robot, also where the scene does not use it (the gate is
  // about its cost, not its soundness).
  rmpd::MeshSceneOptions everyHull;
  everyHull.hullTrianglesPerFace = 0;
  const rmpd::MeshScene hullScene(description.space, description.environment, description.robot,
                                  problem->lowerBounds(), problem->upperBounds(), everyHull);
  ASSERT_TRUE(hullScene.hasHull());
  const auto si = problem->makeSpaceInformation(77);
  auto sampler = si->allocStateSampler();
  ob::State* state = si->allocState();
  ob::State* a = si->allocState();
  ob::State* b = si->allocState();
  ompl::RNG rng(5);
  const double scale = scene->lengthScale();
  int provedFree = 0, nearContact = 0, wrong = 0, inexact = 0, lowerAbove = 0, hullAbove = 0,
      hullProvedCap = 0;
  double smallestHullGap = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kStates; ++i) {
    if (i % kNearContactEvery == 0 && sampleNearContact(*si, *scene, *sampler, state, a, b))
      ++nearContact;
    else
      sampler->sampleUniform(state);
    const double cap = rng.uniformReal(1e-6, 0.5) * scale;
    const double bound = scene->distanceUpTo(state, cap);
    ASSERT_GE(bound, 0.0);
    ASSERT_LE(bound, cap);
    if (bound > 0.0) {
      ++provedFree;
      if (!scene->isCollisionFreeByFcl(rmpd::poseFromState(scene->space(), state))) ++wrong;
    }
    // The cheap lower bounds (the field's proof, the robot's hull) never above the capped distance:
    // those of the scene that uses the hull on every robot, which are the scene's own where it does.
    const double lower = hullScene.distanceLowerBound(state, cap);
    ASSERT_GE(lower, 0.0);
    ASSERT_LE(lower, cap);
    if (lower > bound) ++lowerAbove;
    const double hull = hullScene.hullDistanceUpTo(rmpd::poseFromState(scene->space(), state), cap);
    if (hull > bound) ++hullAbove;
    if (hull >= cap) ++hullProvedCap;
    if (hull > 0.0 && bound < cap) smallestHullGap = std::min(smallestHullGap, bound - hull);
    if (i < kExactComparisons) {
      const double exact = scene->distanceUpTo(state, std::numeric_limits<double>::infinity());
      if (std::abs(bound - std::min(exact, cap)) > 1e-9 * (1.0 + exact)) ++inexact;
    }
  }
  si->freeState(state);
  si->freeState(a);
  si->freeState(b);
  std::printf("[ clearance oracle ] %s: %d states (%d next to contact), %d proved free, %d of them in collision\n",
              GetParam().c_str(), kStates, nearContact, provedFree, wrong);
  std::printf(
      "[ clearance oracle ] %s: %s hull in use; the robot's hull proved the cap at %d states; below the "
      "cap, it came within %.3g of the exact distance (%.3g of the robot's radius, its guard taken off); "
      "%d lower bounds and %d hull bounds above it\n",
      GetParam().c_str(), scene->hasHull() ? "a" : "no", hullProvedCap, smallestHullGap,
      smallestHullGap / scale, lowerAbove, hullAbove);
  EXPECT_EQ(wrong, 0) << "the capped distance called colliding states free";
  EXPECT_EQ(inexact, 0) << "the capped distance differs from the exact one below the cap";
  EXPECT_EQ(lowerAbove, 0) << "distanceLowerBound() exceeded the capped exact distance";
  EXPECT_EQ(hullAbove, 0) << "the hull's distance exceeded the robot's capped exact distance";
  EXPECT_GT(provedFree, 0);
  EXPECT_GT(nearContact, kStates / kNearContactEvery / 20) << "too few states next to contact to say anything";
}

TEST_P(ClearanceOracle, FieldProofNeverCallsACollidingStateFreeNorOverstatesTheDistanceAndTheCheckIsFcls) {
  const auto problem = rmpd::buildProblem(rmpd::loadScene(GetParam()));
  const auto* scene = dynamic_cast<const rmpd::MeshScene*>(problem->scene().get());
  ASSERT_NE(scene, nullptr);
  const auto si = problem->makeSpaceInformation(80);
  auto sampler = si->allocStateSampler();
  ob::State* state = si->allocState();
  ob::State* previous = si->allocState();
  ob::State* a = si->allocState();
  ob::State* b = si->allocState();
  sampler->sampleUniform(previous);
  ompl::RNG rng(8);
  const double step = 0.01 * si->getMaximumExtent();
  int provedFree = 0, fclFree = 0, nearContact = 0, wrongFree = 0, provedClear = 0, wrongClear = 0,
      disagree = 0;
  for (int i = 0; i < kStates; ++i) {
    if (i % kNearContactEvery == 0 && sampleNearContact(*si, *scene, *sampler, state, a, b))
      ++nearContact;
    else if (i % 2 == 1)  // a random walk: what the scene's caches of the last query are for
      sampler->sampleUniformNear(state, previous, step);
    else
      sampler->sampleUniform(state);
    si->copyState(previous, state);
    const auto pose = rmpd::poseFromState(scene->space(), state);
    const bool free = scene->isCollisionFreeByFcl(pose);
    fclFree += free ? 1 : 0;
    disagree += scene->isCollisionFree(pose) == free ? 0 : 1;
    if (scene->fieldProvesClearance(pose, 0.0)) {
      ++provedFree;
      wrongFree += free ? 0 : 1;
    }
    if (i < kExactComparisons) {
      const double clearance = rng.uniformReal(0.0, 0.5) * scene->lengthScale();
      if (scene->fieldProvesClearance(pose, clearance)) {
        ++provedClear;
        if (!(scene->distanceUpTo(pose, std::numeric_limits<double>::infinity()) > clearance)) ++wrongClear;
      }
    }
  }
  for (auto* s : {state, previous, a, b}) si->freeState(s);
  std::printf(
      "[ field proof ] %s: %d states (%d next to contact), %d free by FCL, %d of them proved by the field "
      "(%d proved but colliding); %d of %d proved a random clearance (%d wrongly); the scene's check "
      "disagreed with FCL's on %d\n",
      GetParam().c_str(), kStates, nearContact, fclFree, provedFree, wrongFree, provedClear,
      kExactComparisons, wrongClear, disagree);
  EXPECT_EQ(wrongFree, 0) << "the field proved colliding states free";
  EXPECT_EQ(disagree, 0)
      << "isCollisionFree() (field proof, collision witnesses, FCL) differs from FCL alone";
  EXPECT_EQ(wrongClear, 0) << "the field proved a clearance FCL's exact distance does not have";
  EXPECT_GT(provedFree, 0);
}

TEST_P(ClearanceOracle, SweepBoundCoversEveryVertexAlongInterpolatedMotions) {
  const auto description = rmpd::loadScene(GetParam());
  const auto problem = rmpd::buildProblem(description);
  const auto* scene = dynamic_cast<const rmpd::MeshScene*>(problem->scene().get());
  ASSERT_NE(scene, nullptr);
  std::vector<Eigen::Vector3d> vertices;
  for (const auto& part : description.robot) vertices.insert(vertices.end(), part.vertices.begin(), part.vertices.end());
  const auto si = problem->makeSpaceInformation(78);
  auto sampler = si->allocStateSampler();
  ob::State* from = si->allocState();
  ob::State* to = si->allocState();
  ob::State* u = si->allocState();
  ob::State* v = si->allocState();
  ompl::RNG rng(6);
  double worst = 0.0;
  for (int i = 0; i < kMotions; ++i) {
    sampler->sampleUniform(from);
    if (i % 2 == 0) {
      sampler->sampleUniform(to);
    } else {  // short motions, where rounding matters most
      sampler->sampleUniformNear(to, from, rng.uniformReal(1e-6, 0.1) * si->getMaximumExtent());
    }
    const double bound = scene->sweepBound(from, to);
    const double fu = rng.uniform01();
    const double fv = rng.uniformReal(fu, 1.0);
    si->getStateSpace()->interpolate(from, to, fu, u);
    si->getStateSpace()->interpolate(from, to, fv, v);
    const auto pu = rmpd::poseFromState(scene->space(), u);
    const auto pv = rmpd::poseFromState(scene->space(), v);
    double travel = 0.0;
    for (const auto& p : vertices) travel = std::max(travel, (pu * p - pv * p).norm());
    const double allowed = (fv - fu) * bound;
    worst = std::max(worst, travel / std::max(allowed, 1e-300));
    ASSERT_LE(travel, allowed + 1e-12) << "motion " << i << " from " << fu << " to " << fv;
  }
  for (auto* s : {from, to, u, v}) si->freeState(s);
  std::printf("[ sweep bound ] %s: largest vertex travel %.4f of the bound over %d motions\n", GetParam().c_str(),
              worst, kMotions);
}

TEST_P(ClearanceOracle, SafetyCertificatesNeverBoundAboveTheExactDistance) {
  const auto description = rmpd::loadScene(GetParam());
  const auto problem = rmpd::buildProblem(description);
  const auto* scene = dynamic_cast<const rmpd::MeshScene*>(problem->scene().get());
  ASSERT_NE(scene, nullptr);
  const auto si = problem->makeSpaceInformation(79);
  auto sampler = si->allocStateSampler();
  const double largest = 0.25 * scene->lengthScale();  // what ContinuousMotionValidator asks at most
  rmpd::SafetyCertificates certificates(si.get(), *scene, largest);
  std::vector<std::pair<ob::State*, double>> measured;
  ob::State* a = si->allocState();
  ob::State* b = si->allocState();
  ompl::RNG rng(7);
  for (int i = 0; i < kCertificates; ++i) {
    ob::State* state = si->allocState();
    if (i % 2 != 0 || !sampleNearContact(*si, *scene, *sampler, state, a, b)) sampler->sampleUniform(state);
    const double distance = scene->distanceUpTo(state, largest);
    certificates.add(state, distance, distance < largest);
    if (distance > 0.0)
      measured.push_back({state, distance});
    else
      si->freeState(state);
  }
  ASSERT_GT(measured.size(), 0u);
  ob::State* query = si->allocState();
  ob::State* away = si->allocState();
  int covered = 0, exactHits = 0, wrong = 0;
  for (int i = 0; i < kCertifiedQueries; ++i) {
    const auto& [near, distance] = measured[rng.uniformInt(0, static_cast<int>(measured.size()) - 1)];
    // A step towards a random state that sweeps up to 1.5 times the measured distance: the bound
    // runs from the full distance to below zero.
    sampler->sampleUniform(away);
    const double step = i % 10 == 0 ? 0.0 : rng.uniformReal(0.0, 1.5) * distance / scene->sweepBound(near, away);
    si->getStateSpace()->interpolate(near, away, std::min(step, 1.0), query);
    if (!si->satisfiesBounds(query)) continue;
    const auto bound = certificates.lowerBound(query);
    if (!(bound.slack > 0.0)) continue;
    ++covered;
    if (bound.exact) ++exactHits;
    const double exact = scene->distanceUpTo(query, std::numeric_limits<double>::infinity());
    if (bound.slack > exact + 1e-9 * (1.0 + exact) || !scene->isCollisionFree(query)) ++wrong;
  }
  for (auto& m : measured) si->freeState(m.first);
  for (auto* s : {a, b, query, away}) si->freeState(s);
  std::printf("[ safety certificates ] %s: %d of %d states near a certificate covered (%d exact), %d above the "
              "exact distance\n",
              GetParam().c_str(), covered, kCertifiedQueries, exactHits, wrong);
  EXPECT_EQ(wrong, 0) << "a certificate bounded the distance from above";
  EXPECT_GT(covered, kCertifiedQueries / 10) << "too few covered states to say anything";
}

INSTANTIATE_TEST_SUITE_P(Scenes, ClearanceOracle, ::testing::ValuesIn(scenes()),
                         [](const testing::TestParamInfo<std::string>& test) {
                           return fs::path(test.param).stem().string();
                         });

}  // namespace
