#include "common/tools/PathMetrics.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/base/spaces/SO3StateSpace.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace rmpd {

// q_smt, the paper's Section 4.1:
//   1. upsample the path to M waypoints theta_1..theta_M, consecutive ones equally spaced: arc length
//      in the state space's own distance (si->distance), each waypoint made by the space's own
//      interpolation along the segment it falls on;
//   2. apply the M x M second-order finite-difference matrix A;
//   3. sum the norms of the rows of A theta.
//
// Boundary rows. A as printed has first rows (1 0 0 ...), (-2 1 0 ...) and last rows (... 1 -2),
// (... 0 1): they are the second difference with theta_0 = theta_{M+1} = 0, so they add |theta_1|,
// |theta_2 - 2 theta_1|, ... - absolute positions, which depend on where the world's origin is and are
// not zero on a straight line (a straight line far from the origin would score as "rough"). We apply
// the interior rows only, theta_{k-1} - 2 theta_k + theta_{k+1} for k = 2..M-1 (M - 2 rows): the part
// of A that measures acceleration, zero exactly when the waypoints advance by equal steps, i.e. on a
// uniformly sampled straight line (a geodesic of the space).
//
// Rotation. For spaces with rotations, theta_{k+1} - theta_k is replaced by the difference of the two
// waypoints in the tangent space of the space's own metric, so that |theta_{k+1} - theta_k| matches
// OMPL's distance per component:
//   R^n:   b - a;
//   SO(2): the shortest signed angle from a to b (OMPL's SO(2) distance is its absolute value);
//   SO(3): the relative rotation q_a^-1 q_b as axis * (angle / 2), angle in [0, pi]. OMPL's SO(3)
//          distance is acos|<q_a, q_b>|, which is half the rotation angle, hence the half;
//   compound spaces (SE(2) = R^2 x SO(2), SE(3) = R^3 x SO(3)): the components' differences stacked,
//          each scaled by the component's weight in the compound (OMPL's: SE(2) translation 1,
//          rotation 0.5; SE(3) translation 1, rotation 1).
// So a rotation of 1 rad weighs like a translation of 0.5 space units, on SE(2) (weight 0.5) and on
// SE(3) (half angle), as in OMPL's own distances. The second difference is then the change of that increment
// between consecutive steps; for SO(3) the relative rotations are body-frame increments, constant along a
// geodesic (OMPL's slerp), so a uniformly sampled straight SE(3) motion also gives 0.

namespace {

void appendDifference(const ob::StateSpace* space, const ob::State* a, const ob::State* b, double weight,
                      std::vector<double>& out) {
  if (space->isCompound()) {
    const auto* compound = space->as<ob::CompoundStateSpace>();
    const auto* ca = a->as<ob::CompoundState>();
    const auto* cb = b->as<ob::CompoundState>();
    for (unsigned i = 0; i < compound->getSubspaceCount(); ++i)
      appendDifference(compound->getSubspace(i).get(), ca->components[i], cb->components[i],
                       weight * compound->getSubspaceWeight(i), out);
    return;
  }
  switch (space->getType()) {
    case ob::STATE_SPACE_REAL_VECTOR: {
      const unsigned n = space->getDimension();
      const double* va = a->as<ob::RealVectorStateSpace::StateType>()->values;
      const double* vb = b->as<ob::RealVectorStateSpace::StateType>()->values;
      for (unsigned i = 0; i < n; ++i) out.push_back(weight * (vb[i] - va[i]));
      return;
    }
    case ob::STATE_SPACE_SO2: {
      const double ya = a->as<ob::SO2StateSpace::StateType>()->value;
      const double yb = b->as<ob::SO2StateSpace::StateType>()->value;
      out.push_back(weight * std::remainder(yb - ya, 2.0 * M_PI));
      return;
    }
    case ob::STATE_SPACE_SO3: {
      const auto* qa = a->as<ob::SO3StateSpace::StateType>();
      const auto* qb = b->as<ob::SO3StateSpace::StateType>();
      Eigen::Quaterniond ea(qa->w, qa->x, qa->y, qa->z), eb(qb->w, qb->x, qb->y, qb->z);
      Eigen::Quaterniond rel = ea.normalized().conjugate() * eb.normalized();
      if (rel.w() < 0.0) rel.coeffs() = -rel.coeffs();  // q and -q are the same rotation: take the short way
      const Eigen::Vector3d v = rel.vec();
      const double s = v.norm();
      // angle / 2 = atan2(|v|, w); the tangent vector is axis * angle / 2.
      const Eigen::Vector3d tangent = s > 1e-15 ? Eigen::Vector3d(v * (std::atan2(s, rel.w()) / s)) : v;
      for (int i = 0; i < 3; ++i) out.push_back(weight * tangent[i]);
      return;
    }
    default:
      throw std::invalid_argument("q_smt: unsupported state space '" + space->getName() +
                                  "' (R^n, SO(2), SO(3) and their compounds are supported)");
  }
}

/** The path upsampled to `count` waypoints equally spaced in arc length. */
og::PathGeometric upsample(const og::PathGeometric& path, std::size_t count) {
  const auto& si = path.getSpaceInformation();
  const std::size_t n = path.getStateCount();
  std::vector<double> cumulative(n, 0.0);
  for (std::size_t i = 1; i < n; ++i)
    cumulative[i] = cumulative[i - 1] + si->distance(path.getState(i - 1), path.getState(i));
  const double total = cumulative.back();
  og::PathGeometric out(si);
  ob::State* state = si->allocState();
  std::size_t segment = 0;
  for (std::size_t k = 0; k < count; ++k) {
    if (k + 1 == count) {
      out.append(path.getState(n - 1));
      break;
    }
    const double s = total * static_cast<double>(k) / static_cast<double>(count - 1);
    while (segment + 2 < n && cumulative[segment + 1] < s) ++segment;
    const double length = cumulative[segment + 1] - cumulative[segment];
    const double t = length > 0.0 ? std::clamp((s - cumulative[segment]) / length, 0.0, 1.0) : 0.0;
    si->getStateSpace()->interpolate(path.getState(segment), path.getState(segment + 1), t, state);
    out.append(state);
  }
  si->freeState(state);
  return out;
}

}  // namespace

double pathLength(const og::PathGeometric& path) {
  return path.length();
}

double smoothnessQsmt(const og::PathGeometric& path, std::size_t waypoints) {
  if (waypoints < 3)
    throw std::invalid_argument("q_smt needs at least 3 waypoints, got " + std::to_string(waypoints));
  if (path.getStateCount() < 2 || !(path.length() > 0.0)) return 0.0;
  const og::PathGeometric theta = upsample(path, waypoints);
  const ob::StateSpace* space = path.getSpaceInformation()->getStateSpace().get();
  std::vector<double> previous, current;
  appendDifference(space, theta.getState(0), theta.getState(1), 1.0, previous);
  double qsmt = 0.0;
  for (std::size_t k = 1; k + 1 < waypoints; ++k) {
    current.clear();
    appendDifference(space, theta.getState(k), theta.getState(k + 1), 1.0, current);
    // (theta_{k+1} - theta_k) - (theta_k - theta_{k-1}) = theta_{k-1} - 2 theta_k + theta_{k+1}
    double squared = 0.0;
    for (std::size_t i = 0; i < current.size(); ++i)
      squared += (current[i] - previous[i]) * (current[i] - previous[i]);
    qsmt += std::sqrt(squared);
    previous.swap(current);
  }
  return qsmt;
}

}  // namespace rmpd
