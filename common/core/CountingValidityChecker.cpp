#include "common/core/CountingValidityChecker.h"

#include <ompl/base/SpaceInformation.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace rmpd {

CountingValidityChecker::CountingValidityChecker(ompl::base::SpaceInformation* si,
                                                 std::shared_ptr<const Scene> scene, double margin)
    : ompl::base::StateValidityChecker(si), scene_(std::move(scene)), margin_(margin) {
  if (!(margin_ >= 0.0) || !std::isfinite(margin_))
    throw std::invalid_argument("the clearance margin must be finite and at least 0, got " + std::to_string(margin_));
  if (margin_ > 0.0 && scene_->clearanceOracle() == nullptr)
    throw std::invalid_argument("this scene has no distance queries, so it cannot keep a clearance margin");
  specs_.clearanceComputationType = ompl::base::StateValidityCheckerSpecs::APPROXIMATE;
}

bool CountingValidityChecker::isValid(const ompl::base::State* state) const {
  checks_.fetch_add(1, std::memory_order_relaxed);
  if (!si_->satisfiesBounds(state) || !scene_->isCollisionFree(state)) return false;
  // The collision check first: it is cheaper than a distance query and settles most invalid states.
  return margin_ == 0.0 || scene_->clearanceOracle()->distanceUpTo(state, 2.0 * margin_) > margin_;
}

double CountingValidityChecker::clearance(const ompl::base::State* state) const {
  return -scene_->signedClearance(state);
}

std::uint64_t collisionChecks(const ompl::base::SpaceInformation& si) {
  const auto* checker = dynamic_cast<const CountingValidityChecker*>(si.getStateValidityChecker().get());
  return checker ? checker->collisionChecks() : 0;
}

}  // namespace rmpd
