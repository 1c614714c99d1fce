#pragma once

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>

#include <mutex>
#include <unordered_map>

#include "common/core/MotionKey.h"

namespace rmpd {

/** Remembers the outcome of every motion its base validator checked, by the exact values of the two
 * end states, and answers a repeated motion from memory.
 *
 * Why: post-processing checks the same motions more than once — an operator checks a shortcut, and
 * the re-check of the operator's result checks it again; with motion checks refined for
 * post-processing, those repeats were a third of its collision checks. The base validator is
 * deterministic (the same end states give the same interpolated states), so the remembered answer
 * is the answer.
 *
 * The lastValid variant is answered from memory only for motions known to be valid (a remembered
 * invalid motion has no remembered last valid state); it remembers valid outcomes. For a bounded
 * task (one post-processing), not for planning: the memory grows with every distinct motion.
 * Thread safe. */
class MemoizedMotionValidator : public ompl::base::MotionValidator {
 public:
  MemoizedMotionValidator(ompl::base::SpaceInformation* si, ompl::base::MotionValidatorPtr base);

  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& lastValid) const override;

  /// Motions answered from memory so far.
  std::size_t hits() const;

 private:
  ompl::base::MotionValidatorPtr base_;
  mutable std::mutex mutex_;
  mutable std::unordered_map<StateValues, bool, StateValuesHash> outcomes_;
  mutable std::size_t hits_ = 0;
};

}  // namespace rmpd
