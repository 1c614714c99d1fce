#include "common/core/MotionPiece.h"

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/util/RandomNumbers.h>

#include <memory>

namespace ob = ompl::base;

namespace {

template <class Space>
ob::SpaceInformationPtr makeSpace(unsigned translationDimension) {
  auto space = std::make_shared<Space>();
  ob::RealVectorBounds bounds(translationDimension);
  bounds.setLow(-100.0);
  bounds.setHigh(100.0);
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([](const ob::State*) { return true; });
  si->setup();
  return si;
}

ob::SpaceInformationPtr makeSpace(bool se3) {
  return se3 ? makeSpace<ob::SE3StateSpace>(3) : makeSpace<ob::SE2StateSpace>(2);
}

// Pieces made as OMPL's operators make them (interpolated at fractions of the motion) are found, in
// either direction; a state moved off the motion, or past its end, is not on it.
TEST(MotionPiece, FindsInterpolatedPiecesAndNothingOffTheMotion) {
  ompl::RNG::setSeed(5);
  for (const bool se3 : {true, false}) {
    const auto si = makeSpace(se3);
    auto sampler = si->allocStateSampler();
    ob::ScopedState<> a(si), b(si), p(si), q(si), middle(si), off(si);
    ompl::RNG rng;
    int found = 0;
    int offFound = 0;
    for (int trial = 0; trial < 500; ++trial) {
      sampler->sampleUniform(a.get());
      sampler->sampleUniform(b.get());
      const double u = rng.uniform01();
      const double v = rng.uniform01();
      si->getStateSpace()->interpolate(a.get(), b.get(), u, p.get());
      si->getStateSpace()->interpolate(a.get(), b.get(), v, q.get());
      found += rmpd::isPieceOf(*si, a.get(), b.get(), p.get(), q.get()) ? 1 : 0;
      found += rmpd::isPieceOf(*si, a.get(), b.get(), q.get(), p.get()) ? 1 : 0;
      // Moved off the motion by 1e-6 of the space's extent in its first coordinate.
      off = q;
      off[0] = off[0] + 2e-4;
      offFound += rmpd::isPieceOf(*si, a.get(), b.get(), p.get(), off.get()) ? 1 : 0;
      // Past the end: b lies beyond the end of the motion from a to their mid-point.
      si->getStateSpace()->interpolate(a.get(), b.get(), 0.5, middle.get());
      offFound += rmpd::isPieceOf(*si, a.get(), middle.get(), a.get(), b.get()) ? 1 : 0;
    }
    EXPECT_EQ(found, 1000) << (se3 ? "SE3" : "SE2");
    EXPECT_EQ(offFound, 0) << (se3 ? "SE3" : "SE2");
  }
}

TEST(MotionPiece, AMotionThatGoesNowhereHasNoPieces) {
  const auto si = makeSpace(true);
  ob::ScopedState<> a(si);
  a.random();
  EXPECT_FALSE(rmpd::isPieceOf(*si, a.get(), a.get(), a.get(), a.get()));
}

}  // namespace
