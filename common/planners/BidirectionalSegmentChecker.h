#pragma once

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>

namespace rmpd {

/** RMPD's bidirectional local planner (Li et al., "RMPD - A Recursive Mid-Point Displacement Algorithm
 * for Path Planning", ICAPS 2018, Section 3.1): checks the mid-point (Algorithm 1 needs its validity
 * next anyway), then the segment through the space's motion validator, which Problem makes the
 * paper's middle-out march (MiddleOutMotionValidator) or an exact check where the scene has one
 * (GridMotionValidator on bitmaps). Going through the one motion validator keeps RMPD's segment
 * checks identical to those of every other planner, so #CC compares like with like, and a segment
 * passing here passes PathGeometric::check().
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

  /** Checks the segment (a, b); `a` must be valid (the MotionValidator contract). */
  Result check(const ompl::base::State* a, const ompl::base::State* b,
               const ompl::base::PlannerTerminationCondition& ptc) const;

 private:
  ompl::base::SpaceInformationPtr si_;
  ompl::base::State* work_;
};

}  // namespace rmpd
