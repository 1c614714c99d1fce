#include "common/core/MotionPiece.h"

#include <algorithm>

namespace ob = ompl::base;

namespace rmpd {

namespace {

constexpr double kRelativeTolerance = 1e-10;

/** Whether `state` is the motion's state at the fraction its distance from `from` says. */
bool liesOn(const ob::SpaceInformation& si, const ob::State* from, const ob::State* to, double length,
            const ob::State* state, ob::State* work) {
  const double tolerance = kRelativeTolerance * length;
  const double fraction = si.distance(from, state) / length;
  if (fraction > 1.0 + kRelativeTolerance) return false;
  si.getStateSpace()->interpolate(from, to, std::min(fraction, 1.0), work);
  return si.distance(work, state) <= tolerance;
}

}  // namespace

bool isPieceOf(const ob::SpaceInformation& si, const ob::State* from, const ob::State* to,
               const ob::State* pieceFrom, const ob::State* pieceTo) {
  const double length = si.distance(from, to);
  if (!(length > 0.0)) return false;  // a motion that goes nowhere has no pieces worth finding
  ob::State* work = si.allocState();
  const bool piece = liesOn(si, from, to, length, pieceFrom, work) && liesOn(si, from, to, length, pieceTo, work);
  si.freeState(work);
  return piece;
}

}  // namespace rmpd
