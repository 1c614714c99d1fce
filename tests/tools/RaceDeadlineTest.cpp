#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/tools/RaceDeadline.h"

namespace rmpd {
namespace {

using Clock = RaceDeadline::Clock;

TEST(RaceDeadline, TheFirstFinishedPathSetsTheDeadlineAndTheBestValueIsKept) {
  RaceDeadline race(Clock::now(), 0.0);
  EXPECT_FALSE(race.decided());
  EXPECT_FALSE(race.over());
  EXPECT_TRUE(std::isinf(race.best()));
  race.finished(5.0);
  EXPECT_TRUE(race.decided());
  EXPECT_TRUE(race.over());  // no grace: the race ended with the first path
  EXPECT_EQ(race.best(), 5.0);
  race.finished(7.0);
  EXPECT_EQ(race.best(), 5.0);
  race.finished(3.0);
  EXPECT_EQ(race.best(), 3.0);
}

TEST(RaceDeadline, TheGraceStretchesTheFirstTime) {
  const auto begin = Clock::now() - std::chrono::seconds(10);  // the first path came after 10 s
  RaceDeadline race(begin, 0.5);
  race.finished(1.0);
  EXPECT_TRUE(race.decided());
  EXPECT_FALSE(race.over());  // until 15 s after the beginning
}

TEST(RaceDeadline, AnInfiniteGraceSetsNoDeadlineButKeepsTheBest) {
  RaceDeadline race(Clock::now(), std::numeric_limits<double>::infinity());
  race.finished(2.0);
  EXPECT_FALSE(race.decided());
  EXPECT_FALSE(race.over());
  EXPECT_EQ(race.best(), 2.0);
}

}  // namespace
}  // namespace rmpd
