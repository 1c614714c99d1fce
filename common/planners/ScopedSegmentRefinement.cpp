#include "common/planners/ScopedSegmentRefinement.h"

namespace rmpd {

ScopedSegmentRefinement::ScopedSegmentRefinement(ompl::base::StateSpace& space, unsigned factor,
                                                 bool translationOnly) {
  apply(space, factor, translationOnly);
}

ScopedSegmentRefinement::~ScopedSegmentRefinement() {
  for (auto it = saved_.rbegin(); it != saved_.rend(); ++it) it->first->setValidSegmentCountFactor(it->second);
}

void ScopedSegmentRefinement::apply(ompl::base::StateSpace& space, unsigned factor, bool translationOnly) {
  if (space.isCompound()) {
    // A compound space's count is the largest of its components' (its own factor plays no part).
    auto* compound = space.as<ompl::base::CompoundStateSpace>();
    for (unsigned i = 0; i < compound->getSubspaceCount(); ++i)
      apply(*compound->getSubspace(i), factor, translationOnly);
    return;
  }
  if (translationOnly && space.getType() != ompl::base::STATE_SPACE_REAL_VECTOR) return;
  saved_.emplace_back(&space, space.getValidSegmentCountFactor());
  space.setValidSegmentCountFactor(space.getValidSegmentCountFactor() * factor);
}

}  // namespace rmpd
