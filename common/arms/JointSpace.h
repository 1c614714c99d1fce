#pragma once

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSpace.h>

#include <memory>
#include <vector>

#include "common/arms/ArmCollisionChecker.h"

namespace rmpd {

/** The arm's configuration space for OMPL: one real a joint within its limits, in the order of
 * ArmModel::joints(); a continuous joint is an SO(2) component, so that interpolation and distance
 * take the short way round. */
ompl::base::StateSpacePtr makeJointSpace(const ArmModel& arm);

/** The joint values of `state` (of a makeJointSpace() space), in joint order. */
std::vector<double> jointValues(const ompl::base::StateSpace& space, const ompl::base::State* state);

/** Sets `state` to `values` (one per joint; continuous ones are wrapped into (-pi, pi]). */
void setJointValues(const ompl::base::StateSpace& space, ompl::base::State* state, const std::vector<double>& values);

/** A SpaceInformation over makeJointSpace(checker.arm()) whose states are valid when within the limits
 * and free by `checker`; motions are checked at `resolution` (a fraction of the space's extent, OMPL's
 * setStateValidityCheckingResolution). */
ompl::base::SpaceInformationPtr makeArmSpaceInformation(std::shared_ptr<const ArmCollisionChecker> checker,
                                                        double resolution = 0.005);

}  // namespace rmpd
