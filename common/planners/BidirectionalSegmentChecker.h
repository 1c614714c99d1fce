#pragma once

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>

namespace rmpd {

/** RMPD's bidirectional local planner (Li et al., "RMPD - A Recursive Mid-Point Displacement Algorithm
 * for Path Planning", ICAPS 2018, Section 3.1): validates the straight segment between two states by
 * checking interpolated states from the middle outwards, alternately towards either end.
 *
 * Why from the middle: a blocked segment is usually blocked across its middle, and RMPD needs the
 * mid-point's validity next anyway; so the mid-point is checked first (and reported), then the states
 * j/n, j = 1..n-1, n = validSegmentCount(a, b), nearest the middle first. That is the same set of
 * states OMPL's DiscreteMotionValidator checks, so a segment passing here passes
 * PathGeometric::check() at the planning resolution. The end points are not checked: callers have
 * validated them.
 *
 * Not thread safe (one work state); one per planner instance. */
class BidirectionalSegmentChecker {
 public:
  struct Result {
    bool valid = false;          ///< every checked state was valid
    bool midpointValid = false;  ///< the exact mid-point's validity (checked first whenever n >= 2)
    bool stopped = false;        ///< the termination condition fired before the check completed
  };

  explicit BidirectionalSegmentChecker(ompl::base::SpaceInformationPtr si);
  ~BidirectionalSegmentChecker();
  BidirectionalSegmentChecker(const BidirectionalSegmentChecker&) = delete;
  BidirectionalSegmentChecker& operator=(const BidirectionalSegmentChecker&) = delete;

  /** Checks the open segment (a, b). When the segment is shorter than one validity-checking step
   * (n < 2) nothing lies between the validated end points: valid, and midpointValid is true. */
  Result check(const ompl::base::State* a, const ompl::base::State* b,
               const ompl::base::PlannerTerminationCondition& ptc) const;

 private:
  ompl::base::SpaceInformationPtr si_;
  ompl::base::State* work_;
};

}  // namespace rmpd
