#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include "common/core/SeededStateSampler.h"

namespace ob = ompl::base;

namespace {

std::vector<double> firstSamples(std::uint64_t seed) {
  auto space = std::make_shared<ob::SE3StateSpace>();
  ob::RealVectorBounds bounds(3);
  bounds.setLow(-10);
  bounds.setHigh(10);
  space->setBounds(bounds);
  rmpd::installSeededSamplers(*space, seed);
  auto sampler = space->allocStateSampler();
  ob::ScopedState<ob::SE3StateSpace> state(space);
  std::vector<double> out;
  for (int i = 0; i < 5; ++i) {
    sampler->sampleUniform(state.get());
    for (double v : state.reals()) out.push_back(v);
  }
  return out;
}

TEST(SeededStateSampler, SameSeedSameSamplesDifferentSeedDifferentSamples) {
  EXPECT_EQ(firstSamples(42), firstSamples(42));
  EXPECT_NE(firstSamples(42), firstSamples(43));
}

}  // namespace
