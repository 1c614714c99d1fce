#include "common/planners/BidirectionalSegmentChecker.h"

namespace rmpd {

BidirectionalSegmentChecker::BidirectionalSegmentChecker(ompl::base::SpaceInformationPtr si)
    : si_(std::move(si)), work_(si_->allocState()) {}

BidirectionalSegmentChecker::~BidirectionalSegmentChecker() { si_->freeState(work_); }

BidirectionalSegmentChecker::Result BidirectionalSegmentChecker::check(
    const ompl::base::State* a, const ompl::base::State* b, const ompl::base::PlannerTerminationCondition& ptc) const {
  Result result;
  const auto* space = si_->getStateSpace().get();
  const int n = static_cast<int>(space->validSegmentCount(a, b));
  if (n < 2) {
    result.valid = true;
    result.midpointValid = true;
    return result;
  }
  space->interpolate(a, b, 0.5, work_);
  result.midpointValid = si_->isValid(work_);
  if (!result.midpointValid) return result;

  // Offsets 0, -1, +1, -2, +2, ... from the middle index; for even n the middle index is the
  // mid-point already checked above.
  const int middle = n / 2;
  const bool evenCount = (n % 2) == 0;
  for (int offset = 0; offset <= middle; ++offset) {
    for (int side = -1; side <= 1; side += 2) {
      if (offset == 0 && side == 1) continue;
      const int j = middle + side * offset;
      if (j < 1 || j > n - 1) continue;
      if (evenCount && j == middle) continue;
      if (ptc()) {
        result.stopped = true;
        return result;
      }
      space->interpolate(a, b, static_cast<double>(j) / n, work_);
      if (!si_->isValid(work_)) return result;
    }
  }
  result.valid = true;
  return result;
}

}  // namespace rmpd
