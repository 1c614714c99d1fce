#include "common/planners/BidirectionalSegmentChecker.h"

namespace rmpd {

BidirectionalSegmentChecker::BidirectionalSegmentChecker(ompl::base::SpaceInformationPtr si)
    : si_(std::move(si)), work_(si_->allocState()) {}

BidirectionalSegmentChecker::~BidirectionalSegmentChecker() { si_->freeState(work_); }

BidirectionalSegmentChecker::Result BidirectionalSegmentChecker::check(
    const ompl::base::State* a, const ompl::base::State* b, const ompl::base::PlannerTerminationCondition& ptc) const {
  Result result;
  if (ptc()) {
    result.stopped = true;
    return result;
  }
  si_->getStateSpace()->interpolate(a, b, 0.5, work_);
  result.midpointValid = si_->isValid(work_);
  if (!result.midpointValid) return result;
  result.valid = si_->checkMotion(a, b);
  return result;
}

}  // namespace rmpd
