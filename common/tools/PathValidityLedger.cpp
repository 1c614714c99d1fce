#include "common/tools/PathValidityLedger.h"

namespace og = ompl::geometric;
namespace ob = ompl::base;

namespace rmpd {

void PathValidityLedger::trust(const og::PathGeometric& input) {
  const auto& space = *si_->getStateSpace();
  const std::size_t n = input.getStateCount();
  for (std::size_t i = 0; i < n; ++i) validStates_.insert(stateValues(space, input.getState(i)));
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
  for (std::size_t i = 0; i + 1 < n; ++i)
    if (!si_->checkMotion(path.getState(i), path.getState(i + 1))) return false;
  return true;
}

}  // namespace rmpd
