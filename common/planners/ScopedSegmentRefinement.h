#pragma once

#include <ompl/base/StateSpace.h>

#include <utility>
#include <vector>

namespace rmpd {

/** Multiplies the valid-segment-count factor of a state space and of all its subspaces by `factor`
 * while in scope, so that motion checks sample `factor` times more densely (a compound space takes
 * the largest of its components' counts, so every component needs the factor). The finer samples
 * include the coarser ones. Not thread safe: nothing else may plan on the space meanwhile (each
 * planner instance has its own, see Problem::makeSpaceInformation()). */
class ScopedSegmentRefinement {
 public:
  ScopedSegmentRefinement(ompl::base::StateSpace& space, unsigned factor);
  ~ScopedSegmentRefinement();
  ScopedSegmentRefinement(const ScopedSegmentRefinement&) = delete;
  ScopedSegmentRefinement& operator=(const ScopedSegmentRefinement&) = delete;

 private:
  void apply(ompl::base::StateSpace& space, unsigned factor);
  std::vector<std::pair<ompl::base::StateSpace*, unsigned>> saved_;
};

}  // namespace rmpd
