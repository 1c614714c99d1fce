#include <gtest/gtest.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <cmath>
#include <limits>
#include <memory>

#include "common/tools/InstanceRace.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace rmpd {
namespace {

using Clock = InstanceRace::Clock;

/** A SpaceInformation of a 2-D space, one per instance as the parallel runner makes them. */
ob::SpaceInformationPtr planeSpaceInformation() {
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  space->setBounds(0.0, 10.0);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([](const ob::State*) { return true; });
  si->setup();
  return si;
}

/** A path of `states` states along the x axis (the race only copies it). */
og::PathGeometric straightPath(unsigned states, const ob::SpaceInformationPtr& si = planeSpaceInformation()) {
  og::PathGeometric path(si);
  ob::ScopedState<ob::RealVectorStateSpace> state(si->getStateSpace());
  for (unsigned i = 0; i < states; ++i) {
    state->values[0] = i;
    state->values[1] = 0.1 * i;
    path.append(state.get());
  }
  return path;
}

TEST(InstanceRace, TheFirstFinishedPathSetsTheDeadlineAndTheBestValueIsKept) {
  const og::PathGeometric path = straightPath(2);
  InstanceRace race(Clock::now(), 0.0);
  EXPECT_FALSE(race.decided());
  EXPECT_FALSE(race.over());
  EXPECT_TRUE(std::isinf(race.secondsLeft()));
  EXPECT_TRUE(std::isinf(race.best()));
  race.finished(0, 5.0, path, 0.0);
  EXPECT_TRUE(race.decided());
  EXPECT_TRUE(race.over());  // no grace: the race ended with the first path
  EXPECT_EQ(race.secondsLeft(), 0.0);
  EXPECT_EQ(race.best(), 5.0);
  race.finished(1, 7.0, path, 0.0);
  EXPECT_EQ(race.best(), 5.0);
  race.finished(1, 3.0, path, 0.0);
  EXPECT_EQ(race.best(), 3.0);
}

TEST(InstanceRace, TheGraceStretchesTheFirstTime) {
  const auto begin = Clock::now() - std::chrono::seconds(10);  // the first path came after 10 s
  InstanceRace race(begin, 0.5);
  race.finished(0, 1.0, straightPath(2), 0.0);
  EXPECT_TRUE(race.decided());
  EXPECT_FALSE(race.over());  // until 15 s after the beginning
  EXPECT_GT(race.secondsLeft(), 4.0);
  EXPECT_LE(race.secondsLeft(), 5.1);  // the first path came a few microseconds after 10 s
}

TEST(InstanceRace, AnInfiniteGraceSetsNoDeadlineButKeepsTheBest) {
  InstanceRace race(Clock::now(), std::numeric_limits<double>::infinity());
  race.finished(0, 2.0, straightPath(2), 0.0);
  EXPECT_FALSE(race.decided());
  EXPECT_FALSE(race.over());
  EXPECT_EQ(race.best(), 2.0);
}

TEST(InstanceRace, TheLeaderIsACopyOfTheBestPathOnTheCallersSpaceAndATieKeepsTheEarlierOne) {
  const ob::SpaceInformationPtr mine = planeSpaceInformation();
  InstanceRace race(Clock::now(), 0.1);
  EXPECT_FALSE(race.leader(mine).has_value());
  {
    const og::PathGeometric first = straightPath(3);
    race.finished(2, 4.0, first, 0.0);
  }                                        // the race's copy outlives the instance's path
  race.finished(0, 4.0, straightPath(5), 0.0);  // a tie: the earlier path stays
  race.finished(1, 6.0, straightPath(7), 0.0);  // worse
  auto leader = race.leader(mine);
  ASSERT_TRUE(leader.has_value());
  EXPECT_EQ(leader->instance, 2u);
  EXPECT_EQ(leader->value, 4.0);
  EXPECT_EQ(leader->path.getSpaceInformation(), mine);
  ASSERT_EQ(leader->path.getStateCount(), 3u);
  const og::PathGeometric expected = straightPath(3, mine);
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_TRUE(mine->equalStates(leader->path.getState(i), expected.getState(i)));

  race.finished(1, 1.5, straightPath(4), 0.25);
  leader = race.leader(mine);
  EXPECT_EQ(leader->instance, 1u);
  EXPECT_EQ(leader->improvementSeconds, 0.25);
  EXPECT_EQ(leader->path.getStateCount(), 4u);
  EXPECT_EQ(race.best(), 1.5);
}

}  // namespace
}  // namespace rmpd
