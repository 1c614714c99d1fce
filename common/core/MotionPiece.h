#pragma once

#include <ompl/base/SpaceInformation.h>

namespace rmpd {

/** True when the motion between `pieceFrom` and `pieceTo` runs along the motion from `from` to `to`:
 * both its states are that motion's states at some fractions (to within 1e-10 of the motion's length
 * in the space's metric, which covers the rounding of an interpolation made anew), so the piece
 * sweeps the same robot poses as part of it. OMPL's path operators make such pieces when they split
 * a motion (shortcutting between points on motions, B-spline subdivision).
 *
 * Needs a space whose interpolation runs along a geodesic at a constant rate, as OMPL's real vector,
 * SE(2) and SE(3) spaces do (each component is interpolated at the same fraction, and the distance
 * from `from` grows in proportion to it), which is what finds the fractions. */
bool isPieceOf(const ompl::base::SpaceInformation& si, const ompl::base::State* from, const ompl::base::State* to,
               const ompl::base::State* pieceFrom, const ompl::base::State* pieceTo);

}  // namespace rmpd
