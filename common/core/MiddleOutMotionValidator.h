#pragma once

#include <ompl/base/MotionValidator.h>

namespace rmpd {

/** The paper's bidirectional local planner as the motion validator of every planner: the end state
 * first, then the interpolated states j/n (n = validSegmentCount) from the middle outwards,
 * alternately towards either end (Li et al., Section 3.1: "marching from the middle point to the two
 * ends in an alternating fashion"). It checks the same states as OMPL's DiscreteMotionValidator, so
 * RMPD, cRMPD and OMPL's planners pay the same per segment and a path that passes here passes
 * PathGeometric::check(); only the order differs, and a blocked segment is usually blocked across
 * its middle, so it fails sooner.
 *
 * The lastValid variant marches from s1 in order, since it must find the first invalid state.
 * Thread safe. */
class MiddleOutMotionValidator : public ompl::base::MotionValidator {
 public:
  explicit MiddleOutMotionValidator(ompl::base::SpaceInformation* si) : MotionValidator(si) {}

  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& lastValid) const override;
};

}  // namespace rmpd
