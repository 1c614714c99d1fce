#pragma once

#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include <unordered_set>
#include <utility>

#include "common/core/MotionKey.h"

namespace rmpd {

/** What one post-processing has established about the states of the paths it produced: those
 * already found valid, the input path's among them.
 *
 * check() validates every state it has not seen valid (bounds and validity) and every motion through
 * the SpaceInformation's motion validator, whatever is installed when check() runs: post-processing
 * runs it behind a MemoizedMotionValidator (ScopedCertifiedMotions), which answers the motions
 * already checked from memory. So re-checking a path after each operator costs only the states and
 * motions that operator made.
 *
 * With `piecesAreValid` (the installed validator proves motions with a reserve of slack, as the
 * ContinuousMotionValidator does), a motion that is a piece of a motion of the last path the ledger
 * accepted (isPieceOf) is valid without a check: OMPL's operators split the motions they cut into,
 * and a piece of a motion proved free is free. Without it (motions sampled at points), a piece is
 * checked like any new motion, since its samples fall elsewhere. Not thread safe: one ledger per
 * post-processing. */
class PathValidityLedger {
 public:
  PathValidityLedger(ompl::base::SpaceInformationPtr si, bool piecesAreValid)
      : si_(std::move(si)), piecesAreValid_(piecesAreValid), accepted_(si_) {}

  /** Takes `input`'s states and motions as valid (call it with a path checked by the caller). */
  void trust(const ompl::geometric::PathGeometric& input);

  /** True when every state and motion of `path` is valid, checking only those not seen valid yet;
   * what passes is remembered. An empty path is invalid. */
  bool check(const ompl::geometric::PathGeometric& path);

 private:
  bool checkState(const ompl::base::State* state);
  bool isPieceOfAccepted(const ompl::base::State* from, const ompl::base::State* to) const;

  ompl::base::SpaceInformationPtr si_;
  bool piecesAreValid_;
  ompl::geometric::PathGeometric accepted_;  ///< the last path trusted or found valid
  std::unordered_set<StateValues, StateValuesHash> validStates_;
};

}  // namespace rmpd
