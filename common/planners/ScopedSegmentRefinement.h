#pragma once

#include <ompl/base/StateSpace.h>

#include <utility>
#include <vector>

namespace rmpd {

/** Multiplies the valid-segment-count factor of a state space, or of every leaf of a compound one, by
 * `factor` while in scope, so that motion checks sample `factor` times more densely (a compound
 * space's count is the largest of its components' counts). The finer samples include the coarser
 * ones. With `translationOnly`, only real-vector (sub)spaces are refined: on
 * SE(3) at OMPL.app's resolution the rotation is already sampled every 0.9 degrees while translation
 * steps 1% of the bounds' diagonal, so it is translation that lets a segment graze a thin wall, and
 * refining rotation too would multiply the checks of a rotating segment for nothing.
 * Not thread safe: nothing else may plan on the space meanwhile (each planner instance has its own,
 * see Problem::makeSpaceInformation()). */
class ScopedSegmentRefinement {
 public:
  ScopedSegmentRefinement(ompl::base::StateSpace& space, unsigned factor, bool translationOnly = false);
  ~ScopedSegmentRefinement();
  ScopedSegmentRefinement(const ScopedSegmentRefinement&) = delete;
  ScopedSegmentRefinement& operator=(const ScopedSegmentRefinement&) = delete;

 private:
  void apply(ompl::base::StateSpace& space, unsigned factor, bool translationOnly);
  std::vector<std::pair<ompl::base::StateSpace*, unsigned>> saved_;
};

}  // namespace rmpd
