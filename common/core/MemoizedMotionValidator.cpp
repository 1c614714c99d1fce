#include "common/core/MemoizedMotionValidator.h"

#include <stdexcept>
#include <utility>

namespace ob = ompl::base;

namespace rmpd {

MemoizedMotionValidator::MemoizedMotionValidator(ob::SpaceInformation* si, ob::MotionValidatorPtr base)
    : MotionValidator(si), base_(std::move(base)) {
  if (!base_) throw std::invalid_argument("MemoizedMotionValidator: no base validator");
}

bool MemoizedMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  StateValues key = motionValues(*si_->getStateSpace(), s1, s2);
  {
    const std::lock_guard lock(mutex_);
    if (const auto it = outcomes_.find(key); it != outcomes_.end()) {
      ++hits_;
      it->second ? valid_++ : invalid_++;
      return it->second;
    }
  }
  // Checked outside the lock: two threads may check the same new motion, and agree.
  const bool valid = base_->checkMotion(s1, s2);
  const std::lock_guard lock(mutex_);
  outcomes_.emplace(std::move(key), valid);
  valid ? valid_++ : invalid_++;
  return valid;
}

bool MemoizedMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                          std::pair<ob::State*, double>& lastValid) const {
  StateValues key = motionValues(*si_->getStateSpace(), s1, s2);
  {
    const std::lock_guard lock(mutex_);
    if (const auto it = outcomes_.find(key); it != outcomes_.end() && it->second) {
      ++hits_;
      valid_++;
      return true;
    }
  }
  const bool valid = base_->checkMotion(s1, s2, lastValid);
  const std::lock_guard lock(mutex_);
  if (valid) outcomes_.emplace(std::move(key), true);
  valid ? valid_++ : invalid_++;
  return valid;
}

std::size_t MemoizedMotionValidator::hits() const {
  const std::lock_guard lock(mutex_);
  return hits_;
}

}  // namespace rmpd
