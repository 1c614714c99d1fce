#pragma once

#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

namespace rmpd {

/** A shortcut operator for the two ends of a path: the last state reconnected by one motion to the
 * earliest point along the path that reaches it free, then the first state to the latest such point.
 *
 * OMPL's shortcuts join random points of the path, so the new motions start and end on the old ones:
 * the path still leaves its first state and enters its last along the directions it had, unless two
 * vertices happen to be joined. A planner's path that ends with a short hook (cRMPD's random
 * displacement near a goal inside a tree) keeps that hook through shortcutting and smoothing, and
 * the turn costs smoothness (q_smt adds up a path's turning). Here each end's point is found by
 * bisecting the arc length between the farthest point tried and the nearest known to connect (the
 * first state itself tried only when every point tried connected), so an end costs at most
 * `bisections` + 1 motion checks. Feasibility need not be monotone along the path: the point found
 * is the earliest of those tried, and the path only ever gets shorter.
 *
 * Motions are checked through the SpaceInformation's motion validator; the new point lies on a
 * motion of the path, so its state is as valid as that motion. */
class EndpointShortcutter {
 public:
  explicit EndpointShortcutter(ompl::base::SpaceInformationPtr si, unsigned bisections = 4);

  /** Shortens both ends of `path` as above; true when the path changed. */
  bool shortcutEnds(ompl::geometric::PathGeometric& path) const;

 private:
  /** The goal end: `path` ends at the earliest point found that reaches its last state. With
   * `reversed`, `path` is the reversed path (the start's end) and motions are checked from its last
   * state. */
  bool shortcutLastState(ompl::geometric::PathGeometric& path, bool reversed) const;

  ompl::base::SpaceInformationPtr si_;
  unsigned bisections_;
};

}  // namespace rmpd
