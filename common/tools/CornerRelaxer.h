#pragma once

#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include <vector>

namespace rmpd {

/** A smoothing operator for the corners that shortcutting leaves: the vertices between two points of
 * a path replaced by one, placed next to the straight motion between those two points and pushed
 * just out of the obstacles that block it, and kept only when the path then turns less (the paper's
 * q_smt) and is no longer.
 *
 * Why: shortcutting makes a path taut around the obstacles, so its corners touch them, but it only
 * ever joins points of the path: a corner the planner left on the far side of an obstacle stays
 * there. B-spline smoothing moves a vertex only by more than 1 % of the path's length. The arm's path
 * to a goal inside a tree ends with such a corner: a few hundredths of a radian off the straight line
 * from the start, at 99 % of the way, then a sharp turn into the goal, where a path that passes the
 * branch on its near side turns far less.
 *
 * The straight motion's point of least clearance (the validity checker's clearance(), read at points
 * along it) is pushed up that clearance's gradient, less its part along the motion (central
 * differences, a step of the planners' check resolution), until it has `pushClearance` times the
 * scene's length scale; when the point or its two motions are not free, it is pushed again from the
 * line to twice that clearance, and to 4 times. From a free pushed point, the way back towards the
 * line is bisected `bisections` times for the free point nearest to it. A candidate that would not
 * make the path smoother is not checked at all, nor one whose bisection could not make the path
 * no longer; the result is kept only when it is no longer. The whole path is tried first, as one
 * corner between its two ends; when the push from its line fails, up to `vertexSeeds` of its vertices
 * (those with the shortest detour between the ends) are pushed and bisected back instead, since a
 * path that threads a passage the line's push cannot reach has its vertices in it. Then each vertex
 * is tried between its neighbours. A validity checker without a clearance (OMPL's default answers 0)
 * leaves every corner as it is.
 *
 * Motions are checked through the SpaceInformation's motion validator, in the direction the path
 * runs them, the shorter of a corner's two first. */
class CornerRelaxer {
 public:
  /** `lengthScale` is the workspace length in which the scene's clearance is measured (the robot's
   * size); `pushClearance` (> 0) is the clearance the push aims at, in that unit; `vertexSeeds` is
   * how many of the path's vertices seed the whole path's corner after its line. */
  CornerRelaxer(ompl::base::SpaceInformationPtr si, double lengthScale, double pushClearance = 0.01,
                unsigned bisections = 4, unsigned vertexSeeds = 4);

  /** Relaxes `path` as above: the whole path between its ends, then each corner, first to last; true
   * when the path changed. */
  bool relaxCorners(ompl::geometric::PathGeometric& path) const;

 private:
  /** Replaces the vertices between `first` and `last` of `path` by one, placed as above between those
   * two; true when it did. */
  bool relaxCorner(ompl::geometric::PathGeometric& path, std::size_t first, std::size_t last) const;

  /** A path's length and q_smt, which every seed of its corner is compared with. */
  struct Measures {
    double length;
    double qsmt;
  };

  /** Tries the corner between `first` and `last` of `path` (whose `measures` they are) from `seed`:
   * pushed, checked, bisected back towards `seed` as above. True when it found one; `moved` is then
   * `path` with that corner (else anything). */
  bool relaxFrom(const ompl::geometric::PathGeometric& path, const Measures& measures, std::size_t first,
                 std::size_t last, const ompl::base::State* seed, ompl::geometric::PathGeometric& moved) const;

  /** Moves `state`, a point of the straight motion from `from` to `to`, up the clearance's gradient
   * across that motion until its clearance reaches `target`; false when it could not. */
  bool pushClear(ompl::base::State* state, const ompl::base::State* from, const ompl::base::State* to,
                 double target) const;

  /** The gradient of the clearance at `values` (the state's reals, copyToReals), into `gradient`. */
  void clearanceGradient(const std::vector<double>& values, std::vector<double>& gradient) const;

  ompl::base::SpaceInformationPtr si_;
  double pushTarget_;  ///< the clearance a push aims at, workspace units
  unsigned bisections_;
  unsigned vertexSeeds_;  ///< vertices tried as a seed of a corner that replaces several
};

}  // namespace rmpd
