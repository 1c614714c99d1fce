#include "common/arms/PoseGoal.h"

#include <ompl/base/ScopedState.h>

#include "common/arms/JointSpace.h"

namespace ob = ompl::base;

namespace rmpd {

namespace {

// Two IK solutions closer than this in joint space (radians, OMPL's distance) are one goal.
constexpr double kDistinct = 1e-2;

}  // namespace

std::shared_ptr<ob::GoalStates> makePoseGoal(const ob::SpaceInformationPtr& si, const ArmIk& ik,
                                             const PoseTarget& target, unsigned count, std::uint64_t seed,
                                             unsigned attempts) {
  auto goal = std::make_shared<ob::GoalStates>(si);
  ompl::RNG rng(seed);
  ob::ScopedState<> state(si);
  for (unsigned attempt = 0; attempt < attempts && goal->getStateCount() < count; ++attempt) {
    const auto q = ik.solve(target, rng);
    if (!q) continue;
    setJointValues(*si->getStateSpace(), state.get(), *q);
    if (!si->satisfiesBounds(state.get()) || !si->isValid(state.get())) continue;
    bool known = false;
    for (std::size_t i = 0; i < goal->getStateCount() && !known; ++i)
      known = si->distance(goal->getState(i), state.get()) < kDistinct;
    if (!known) goal->addState(state);
  }
  return goal;
}

}  // namespace rmpd
