#include "common/core/MiddleOutMotionValidator.h"

#include <ompl/base/SpaceInformation.h>

#include "common/core/MiddleOutOrder.h"

namespace ob = ompl::base;

namespace rmpd {

bool MiddleOutMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  if (!si_->isValid(s2)) {
    invalid_++;
    return false;
  }
  const auto& space = si_->getStateSpace();
  const int n = static_cast<int>(space->validSegmentCount(s1, s2));
  ob::State* work = si_->allocState();
  const bool valid = visitMiddleOut(1, n - 1, [&](int j) {
    space->interpolate(s1, s2, static_cast<double>(j) / n, work);
    return si_->isValid(work);
  });
  si_->freeState(work);
  valid ? valid_++ : invalid_++;
  return valid;
}

bool MiddleOutMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                           std::pair<ob::State*, double>& lastValid) const {
  const auto& space = si_->getStateSpace();
  const int n = static_cast<int>(space->validSegmentCount(s1, s2));
  ob::State* work = si_->allocState();
  bool valid = true;
  for (int j = 1; j <= n; ++j) {
    const double t = static_cast<double>(j) / n;
    space->interpolate(s1, s2, t, work);
    if (!si_->isValid(work)) {
      lastValid.second = static_cast<double>(j - 1) / n;
      if (lastValid.first != nullptr) space->interpolate(s1, s2, lastValid.second, lastValid.first);
      valid = false;
      break;
    }
  }
  si_->freeState(work);
  valid ? valid_++ : invalid_++;
  return valid;
}

}  // namespace rmpd
