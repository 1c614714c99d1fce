#pragma once

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalStates.h>

#include <cstdint>
#include <memory>

#include "common/arms/ArmIk.h"
#include "common/core/PoseTarget.h"

namespace rmpd {

/** An end-effector pose goal as every planner here can plan to it: the joint-space states that put
 * the tool at `target`, found by inverse kinematics (`ik`, random restarts seeded by `seed`) before
 * planning, valid in `si` (within the limits, collision-free) and apart from each other — up to
 * `count` of them, from at most `attempts` IK solves. As OMPL's GoalStates (the set MoveIt gives its
 * sampling planners too): RRT-Connect, PRM and crmpd-rrt grow from each, RMPD, cRMPD and STOMP take
 * the first usable one (EndpointValidity), so ours and OMPL's plan to the same goal set. Empty when IK
 * found no valid state: planners then answer INVALID_GOAL. `si` must be over makeJointSpace(ik.arm()). */
std::shared_ptr<ompl::base::GoalStates> makePoseGoal(const ompl::base::SpaceInformationPtr& si,
                                                     const ArmIk& ik, const PoseTarget& target,
                                                     unsigned count, std::uint64_t seed,
                                                     unsigned attempts = 100);

}  // namespace rmpd
