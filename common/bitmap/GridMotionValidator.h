#pragma once

#include <vector>

#include "common/core/ExactMotionValidator.h"

namespace rmpd {

/** An exact motion validator for a point robot on a bitmap: it walks every cell the segment crosses
 * (Amanatides & Woo's traversal) and checks one point of the segment inside each, through
 * si->isValid() so that every check is counted. A discrete check at any resolution can miss a
 * segment that clips an obstacle cell's corner; this cannot.
 *
 * Cells are checked from the middle of the segment outwards, alternately (as the paper's local
 * planner marches), skipping the first cell, which holds s1 (valid by the MotionValidator contract).
 * Thread safe. */
class GridMotionValidator : public ExactMotionValidator {
 public:
  GridMotionValidator(ompl::base::SpaceInformation* si, double originX, double originY, double cellSize);

  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& lastValid) const override;

 private:
  struct Span {
    double enter;
    double exit;
  };
  /** The parameter intervals [enter, exit] of the cells the segment crosses, in order along it. */
  std::vector<Span> traverse(const ompl::base::State* s1, const ompl::base::State* s2) const;

  double originX_;
  double originY_;
  double cellSize_;
};

}  // namespace rmpd
