#include "common/bitmap/GridMotionValidator.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <cmath>
#include <limits>

#include "common/core/MiddleOutOrder.h"

namespace ob = ompl::base;

namespace rmpd {

namespace {

// A cell the segment only touches at a corner has a zero-length span: nothing of the segment lies
// inside it (the corner point belongs to the next cell), so it is not checked.
constexpr double kMinSpan = 1e-12;

}  // namespace

GridMotionValidator::GridMotionValidator(ob::SpaceInformation* si, double originX, double originY, double cellSize)
    : ExactMotionValidator(si), originX_(originX), originY_(originY), cellSize_(cellSize) {}

std::vector<GridMotionValidator::Span> GridMotionValidator::traverse(const ob::State* s1, const ob::State* s2) const {
  const auto* a = s1->as<ob::RealVectorStateSpace::StateType>();
  const auto* b = s2->as<ob::RealVectorStateSpace::StateType>();
  const double x0 = (a->values[0] - originX_) / cellSize_, y0 = (a->values[1] - originY_) / cellSize_;
  const double x1 = (b->values[0] - originX_) / cellSize_, y1 = (b->values[1] - originY_) / cellSize_;
  std::vector<Span> spans;
  if (!std::isfinite(x0) || !std::isfinite(y0) || !std::isfinite(x1) || !std::isfinite(y1)) {
    spans.push_back({0.0, 1.0});
    return spans;
  }
  const double dx = x1 - x0, dy = y1 - y0;
  const double inf = std::numeric_limits<double>::infinity();
  const double ix = std::floor(x0), iy = std::floor(y0);
  const double tDeltaX = dx != 0.0 ? 1.0 / std::abs(dx) : inf;
  const double tDeltaY = dy != 0.0 ? 1.0 / std::abs(dy) : inf;
  double tMaxX = dx > 0.0 ? (ix + 1.0 - x0) / dx : dx < 0.0 ? (x0 - ix) / -dx : inf;
  double tMaxY = dy > 0.0 ? (iy + 1.0 - y0) / dy : dy < 0.0 ? (y0 - iy) / -dy : inf;
  // Every step crosses one grid line; a start exactly on a grid line adds a zero-length span.
  const auto cells = static_cast<std::size_t>(std::abs(std::floor(x1) - ix) + std::abs(std::floor(y1) - iy)) + 4;
  spans.reserve(cells);
  double t = 0.0;
  while (spans.size() < cells) {
    const double next = std::min({tMaxX, tMaxY, 1.0});
    spans.push_back({t, next});
    if (next >= 1.0) break;
    if (tMaxX < tMaxY)
      tMaxX += tDeltaX;
    else
      tMaxY += tDeltaY;
    t = next;
  }
  if (spans.back().exit < 1.0) spans.push_back({spans.back().exit, 1.0});  // rounding; never skip the end
  return spans;
}

bool GridMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  // s2's cell is among the spans; its bounds are checked here because a bound may cut a cell.
  if (!si_->satisfiesBounds(s2)) {
    invalid_++;
    return false;
  }
  const auto spans = traverse(s1, s2);
  const auto& space = si_->getStateSpace();
  ob::State* work = si_->allocState();
  // Span 0 holds s1, valid by the MotionValidator contract.
  const bool valid = visitMiddleOut(1, static_cast<int>(spans.size()) - 1, [&](int k) {
    const Span& span = spans[static_cast<std::size_t>(k)];
    if (span.exit - span.enter < kMinSpan) return true;
    space->interpolate(s1, s2, 0.5 * (span.enter + span.exit), work);
    return si_->isValid(work);
  });
  si_->freeState(work);
  valid ? valid_++ : invalid_++;
  return valid;
}

bool GridMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                      std::pair<ob::State*, double>& lastValid) const {
  const auto spans = traverse(s1, s2);
  const auto& space = si_->getStateSpace();
  ob::State* work = si_->allocState();
  bool valid = true;
  for (std::size_t k = 1; k < spans.size(); ++k) {
    if (spans[k].exit - spans[k].enter < kMinSpan) continue;
    space->interpolate(s1, s2, 0.5 * (spans[k].enter + spans[k].exit), work);
    if (!si_->isValid(work)) {
      // The last valid point lies just before the blocked cell starts.
      lastValid.second = std::max(0.0, spans[k].enter - kMinSpan);
      if (lastValid.first != nullptr) space->interpolate(s1, s2, lastValid.second, lastValid.first);
      valid = false;
      break;
    }
  }
  if (valid && !si_->satisfiesBounds(s2)) {
    lastValid.second = spans.back().enter;
    if (lastValid.first != nullptr) space->interpolate(s1, s2, lastValid.second, lastValid.first);
    valid = false;
  }
  si_->freeState(work);
  valid ? valid_++ : invalid_++;
  return valid;
}

}  // namespace rmpd
