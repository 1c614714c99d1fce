#pragma once

#include <ompl/base/SpaceInformation.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <mutex>
#include <unordered_map>
#include <vector>

#include "common/core/ClearanceOracle.h"

namespace rmpd {

/** What earlier distance queries proved, kept so that later ones can be answered by a look-up
 * (Bialkowski, Otte, Karaman and Frazzoli, "Efficient collision checking in sampling-based motion
 * planning via safety certificates", IJRR 2016).
 *
 * A state c whose slack (distance to the obstacles minus the margin) was found to be at least s_c
 * certifies every state q with slack at least s_c - sweepBound(c, q): no point of the robot moves
 * farther than the sweep bound between the two, and the distance cannot shrink by more than any
 * point moves. Shortcutting and smoothing keep asking about states next to ones already measured,
 * and pay a look-up instead of an FCL distance query.
 *
 * The certificates are indexed by the oracle's robotPoint() on a grid whose cells are as wide as the
 * largest slack kept: a certificate can only cover states whose robot point lies in its own cell or
 * a neighbouring one; of a cell's certificates a look-up weighs the 512 newest. Thread safe (one mutex); holds at most `capacity` certificates and ignores the rest. */
class SafetyCertificates {
 public:
  /** A lower bound on a state's slack. `exact` when the state is one that was measured and its slack
   * is the true one (the query was not cut off at its cap), so no query can tell more. */
  struct Bound {
    double slack;
    bool exact;
  };

  /** `largestSlack` > 0 is the most any certificate keeps (a larger slack is kept as this much); the
   * grid's cell size. Throws std::invalid_argument when it is not positive and finite. */
  SafetyCertificates(ompl::base::SpaceInformation* si, const ClearanceOracle& oracle, double largestSlack,
                     std::size_t capacity = 1u << 16);
  ~SafetyCertificates();
  SafetyCertificates(const SafetyCertificates&) = delete;
  SafetyCertificates& operator=(const SafetyCertificates&) = delete;

  /** The best lower bound on the slack of `state` the certificates give; a slack of -infinity when
   * none covers it. */
  Bound lowerBound(const ompl::base::State* state) const;
  /** Keeps that `state` has at least `slack` (exactly `slack` when `exact`). A slack of 0 or less
   * certifies nothing and is not kept. */
  void add(const ompl::base::State* state, double slack, bool exact);

  std::size_t size() const;

 private:
  struct Certificate {
    ompl::base::State* state;
    Eigen::Vector3d point;
    double slack;
    bool exact;
  };
  using CellKey = std::uint64_t;
  CellKey cellOf(const Eigen::Vector3d& point, int dx, int dy, int dz) const;

  ompl::base::SpaceInformation* si_;
  const ClearanceOracle& oracle_;
  double cellSize_;
  std::size_t capacity_;
  mutable std::mutex mutex_;
  std::vector<Certificate> certificates_;
  std::unordered_map<CellKey, std::vector<std::size_t>> cells_;
};

}  // namespace rmpd
