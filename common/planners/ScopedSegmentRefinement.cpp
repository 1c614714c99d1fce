#include "common/planners/ScopedSegmentRefinement.h"

namespace rmpd {

ScopedSegmentRefinement::ScopedSegmentRefinement(ompl::base::StateSpace& space, unsigned factor) {
  apply(space, factor);
}

ScopedSegmentRefinement::~ScopedSegmentRefinement() {
  for (auto it = saved_.rbegin(); it != saved_.rend(); ++it) it->first->setValidSegmentCountFactor(it->second);
}

void ScopedSegmentRefinement::apply(ompl::base::StateSpace& space, unsigned factor) {
  saved_.emplace_back(&space, space.getValidSegmentCountFactor());
  space.setValidSegmentCountFactor(space.getValidSegmentCountFactor() * factor);
  if (space.isCompound()) {
    auto* compound = space.as<ompl::base::CompoundStateSpace>();
    for (unsigned i = 0; i < compound->getSubspaceCount(); ++i) apply(*compound->getSubspace(i), factor);
  }
}

}  // namespace rmpd
