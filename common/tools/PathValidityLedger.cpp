#include "common/tools/PathValidityLedger.h"

#include "common/core/MotionPiece.h"

namespace og = ompl::geometric;
namespace ob = ompl::base;

namespace rmpd {

void PathValidityLedger::trust(const og::PathGeometric& input) {
  const auto& space = *si_->getStateSpace();
  const std::size_t n = input.getStateCount();
  for (std::size_t i = 0; i < n; ++i) validStates_.insert(stateValues(space, input.getState(i)));
  accepted_ = input;
}

bool PathValidityLedger::isPieceOfAccepted(const ob::State* from, const ob::State* to) const {
  if (!piecesAreValid_) return false;
  for (std::size_t i = 0; i + 1 < accepted_.getStateCount(); ++i)
    if (isPieceOf(*si_, accepted_.getState(i), accepted_.getState(i + 1), from, to)) return true;
  return false;
}

bool PathValidityLedger::checkState(const ob::State* state) {
  StateValues key = stateValues(*si_->getStateSpace(), state);
  if (validStates_.count(key) != 0) return true;
  if (!si_->satisfiesBounds(state) || !si_->isValid(state)) return false;
  validStates_.insert(std::move(key));
  return true;
}

bool PathValidityLedger::check(const og::PathGeometric& path) {
  const std::size_t n = path.getStateCount();
  if (n == 0) return false;
  // Every state on its own first: a motion validator need not test a motion's end states.
  for (std::size_t i = 0; i < n; ++i)
    if (!checkState(path.getState(i))) return false;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const ob::State* from = path.getState(i);
    const ob::State* to = path.getState(i + 1);
    if (!isPieceOfAccepted(from, to) && !si_->checkMotion(from, to)) return false;
  }
  accepted_ = path;
  return true;
}

}  // namespace rmpd
