#pragma once

#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include <unordered_set>
#include <utility>

#include "common/core/MotionKey.h"

namespace rmpd {

/** What one post-processing has established about the paths it produced: the states and motions
 * already found valid, and the input path's own motions, which are taken as they came.
 *
 * check() validates only what is new in a path: every state it has not seen valid (bounds and
 * validity) and every motion it has not seen valid (the SpaceInformation's motion validator, whatever
 * is installed when check() runs). So re-checking a path after each operator costs only the states
 * and motions that operator made.
 *
 * Why the input's motions are trusted: the post-processor promises never to make a path worse than
 * the one it was given, not to certify the input at a resolution finer than it was planned at. A
 * motion kept verbatim from the input is as valid as the input; every motion the post-processor
 * makes is checked at its resolution. Not thread safe: one ledger per post-processing. */
class PathValidityLedger {
 public:
  explicit PathValidityLedger(ompl::base::SpaceInformationPtr si) : si_(std::move(si)) {}

  /** Takes `input`'s states and motions as valid (call it with a path checked by the caller). */
  void trust(const ompl::geometric::PathGeometric& input);

  /** True when every state and motion of `path` is valid, checking only those not seen valid yet;
   * what passes is remembered. An empty path is invalid. */
  bool check(const ompl::geometric::PathGeometric& path);

 private:
  bool checkState(const ompl::base::State* state);
  bool checkMotion(const ompl::base::State* from, const ompl::base::State* to);

  ompl::base::SpaceInformationPtr si_;
  std::unordered_set<StateValues, StateValuesHash> validStates_;
  std::unordered_set<StateValues, StateValuesHash> validMotions_;
};

}  // namespace rmpd
