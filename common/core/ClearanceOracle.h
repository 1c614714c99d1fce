#pragma once

#include <ompl/base/State.h>

#include <Eigen/Core>

namespace rmpd {

/** The two exact quantities that prove a motion free without sampling it (ContinuousMotionValidator):
 * how far the robot is from the obstacles, and how far any point of the robot can travel along a
 * motion. A scene that can answer both returns one from Scene::clearanceOracle().
 *
 * The implementation of this class must be thread safe: one oracle serves every planner instance. */
class ClearanceOracle {
 public:
  virtual ~ClearanceOracle() = default;

  /** The exact distance between the robot at `state` and the obstacles when it is below `cap`, else
   * `cap`; 0 when they touch or intersect. Never more than the true distance, so it is a lower bound
   * that the collision check agrees with: a positive value means the state is collision free. A
   * smaller cap costs less (only the parts of the scene within `cap` of the robot are looked at). */
  virtual double distanceUpTo(const ompl::base::State* state, double cap) const = 0;

  /** A lower bound on that distance, in 0 .. `cap`, from what costs a fraction of distanceUpTo(): `cap`
   * when it proves that much, else as much as it proves (0 when nothing). A proof needs only lower
   * bounds, and asks distanceUpTo() where this one is too small to decide. By default, nothing. */
  virtual double distanceLowerBound(const ompl::base::State* state, double cap) const {
    (void)state;
    (void)cap;
    return 0.0;
  }

  /** An upper bound on the distance any point of the robot travels along the motion from `from` to
   * `to`, as the state space interpolates it. The bound is linear in the motion: the part between
   * fractions u and v of it travels at most (v - u) times this. */
  virtual double sweepBound(const ompl::base::State* from, const ompl::base::State* to) const = 0;

  /** Where one point of the robot is at `state` (for a rigid body, its frame's origin). It travels no
   * farther than any point, so no farther than sweepBound(): states whose points lie far apart are
   * far apart in the bound too, which lets a cache of distances index them by this point. */
  virtual Eigen::Vector3d robotPoint(const ompl::base::State* state) const = 0;

  /** The robot's size (its radius): the unit in which a validator's tolerances are set, so that
   * they mean the same in a scene in metres and in one in centimetres. */
  virtual double lengthScale() const = 0;
};

}  // namespace rmpd
