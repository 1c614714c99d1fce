#include "common/core/RefinedMotionValidator.h"

#include <stdexcept>
#include <utility>

#include "common/core/ExactMotionValidator.h"
#include "common/core/MemoizedMotionValidator.h"

namespace ob = ompl::base;

namespace rmpd {

RefinedMotionValidator::RefinedMotionValidator(ob::SpaceInformation* si, ob::MotionValidatorPtr base,
                                               unsigned factor)
    : MotionValidator(si), base_(std::move(base)), factor_(factor) {
  if (!base_) throw std::invalid_argument("RefinedMotionValidator: no base validator");
  if (factor_ == 0) throw std::invalid_argument("RefinedMotionValidator: factor must be at least 1");
}

bool RefinedMotionValidator::checkBetween(const ob::State* s1, const ob::State* s2,
                                          double* lastValidFraction) const {
  const auto& space = si_->getStateSpace();
  // The base validator checked j/n, n = validSegmentCount; these are the k/(n*factor) between.
  const unsigned n = space->validSegmentCount(s1, s2) * factor_;
  ob::State* work = si_->allocState();
  bool valid = true;
  for (unsigned k = 1; k < n && valid; ++k) {
    if (k % factor_ == 0) continue;
    space->interpolate(s1, s2, static_cast<double>(k) / n, work);
    if (!si_->isValid(work)) {
      valid = false;
      if (lastValidFraction) *lastValidFraction = static_cast<double>(k - 1) / n;
    }
  }
  si_->freeState(work);
  return valid;
}

bool RefinedMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  const bool valid = base_->checkMotion(s1, s2) && (factor_ == 1 || checkBetween(s1, s2, nullptr));
  valid ? valid_++ : invalid_++;
  return valid;
}

bool RefinedMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                         std::pair<ob::State*, double>& lastValid) const {
  // Refined states before the base validator's first invalid one are checked by checkBetween()
  // only when the base passes; a base failure reports the base's last valid state, which may lie a
  // little beyond the first refined failure: callers (RRT's extension) re-check what they keep.
  bool valid = base_->checkMotion(s1, s2, lastValid);
  if (valid && factor_ > 1) {
    double fraction = 0.0;
    valid = checkBetween(s1, s2, &fraction);
    if (!valid) {
      lastValid.second = fraction;
      if (lastValid.first != nullptr) si_->getStateSpace()->interpolate(s1, s2, fraction, lastValid.first);
    }
  }
  valid ? valid_++ : invalid_++;
  return valid;
}

ScopedMotionRefinement::ScopedMotionRefinement(const ob::SpaceInformationPtr& si, unsigned factor, bool remember) {
  const auto& current = si->getMotionValidator();
  if (factor <= 1 || !current || std::dynamic_pointer_cast<ExactMotionValidator>(current)) return;
  si_ = si;
  original_ = current;
  ob::MotionValidatorPtr refined = std::make_shared<RefinedMotionValidator>(si_.get(), original_, factor);
  if (remember) refined = std::make_shared<MemoizedMotionValidator>(si_.get(), std::move(refined));
  si_->setMotionValidator(refined);
}

ScopedMotionRefinement::~ScopedMotionRefinement() {
  if (!si_) return;
  si_->setMotionValidator(original_);
  si_->setup();  // setMotionValidator() marks the SpaceInformation as not set up; nothing else changed
}

}  // namespace rmpd
