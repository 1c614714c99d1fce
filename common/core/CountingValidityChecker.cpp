#include "common/core/CountingValidityChecker.h"

#include <ompl/base/SpaceInformation.h>

namespace rmpd {

CountingValidityChecker::CountingValidityChecker(ompl::base::SpaceInformation* si,
                                                 std::shared_ptr<const Scene> scene)
    : ompl::base::StateValidityChecker(si), scene_(std::move(scene)) {
  specs_.clearanceComputationType = ompl::base::StateValidityCheckerSpecs::APPROXIMATE;
}

bool CountingValidityChecker::isValid(const ompl::base::State* state) const {
  checks_.fetch_add(1, std::memory_order_relaxed);
  return si_->satisfiesBounds(state) && scene_->isCollisionFree(state);
}

double CountingValidityChecker::clearance(const ompl::base::State* state) const {
  return -scene_->signedClearance(state);
}

std::uint64_t collisionChecks(const ompl::base::SpaceInformation& si) {
  const auto* checker = dynamic_cast<const CountingValidityChecker*>(si.getStateValidityChecker().get());
  return checker ? checker->collisionChecks() : 0;
}

}  // namespace rmpd
