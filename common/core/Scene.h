#pragma once

#include <ompl/base/Goal.h>
#include <ompl/base/MotionValidator.h>
#include <ompl/base/State.h>
#include <ompl/base/StateSpace.h>

#include "common/core/ClearanceOracle.h"
#include "common/core/PoseTarget.h"

namespace rmpd {

/** The obstacles and the robot of a problem, built once and then read-only.
 *
 * The implementation of this class must be thread safe: one Scene is shared by every planner
 * instance, on every thread, of every request that plans on it. */
class Scene {
 public:
  virtual ~Scene() = default;

  /** True when the robot at `state` touches no obstacle. Bounds are not checked here (the validity
   * checker does that first). `state` belongs to the Problem's state space. */
  virtual bool isCollisionFree(const ompl::base::State* state) const = 0;

  /** The paper's f_clr: positive in collision, negative in free space, its magnitude a workspace
   * distance (penetration depth estimate or distance to the nearest obstacle). Must run in constant
   * time per state: cRMPD evaluates it K times per mid-point iteration. */
  virtual double signedClearance(const ompl::base::State* state) const = 0;

  /** signedClearance() where it is at most `ceiling`; where it is above, the scene may stop early and
   * return any value above `ceiling` that is no larger than it. cRMPD asks this of candidates that
   * can only matter if they are cheaper than the best one so far. The default reads it whole. */
  virtual double signedClearanceUpTo(const ompl::base::State* state, double /*ceiling*/) const {
    return signedClearance(state);
  }

  /** A motion validator that is exact for this scene (e.g. a cell traversal on a bitmap), or nullptr
   * for the default: the middle-out discrete check at the problem's resolution. It must check
   * states through si->isValid() so that they are counted. */
  virtual ompl::base::MotionValidatorPtr makeMotionValidator(ompl::base::SpaceInformation* /*si*/) const {
    return nullptr;
  }

  /** Exact distance queries for proving motions free (ContinuousMotionValidator), or nullptr when
   * the scene has none; then makeMotionValidator() must be exact for motions to be proved. The
   * oracle lives as long as the scene. */
  virtual const ClearanceOracle* clearanceOracle() const { return nullptr; }

  /** For a scene whose configuration space is its robot's own (an arm's joints, SpaceKind::JOINTS):
   * a new state space of it, without bounds to set; nullptr for the others, whose space the Problem
   * makes from its kind and bounds. */
  virtual ompl::base::StateSpacePtr makeStateSpace() const { return nullptr; }

  /** The goal of reaching `target` with the robot's tool, on `si` (of this scene's problem), as goal
   * states every planner can use; nullptr when the scene's robot has no tool (rigid bodies, point
   * robots). Its states are the same for every call with the same target, whatever `si`'s seed, so
   * that every planner plans to the same goal set. */
  virtual ompl::base::GoalPtr makePoseGoal(const ompl::base::SpaceInformationPtr& /*si*/,
                                           const PoseTarget& /*target*/) const {
    return nullptr;
  }
};

}  // namespace rmpd
