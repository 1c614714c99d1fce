#pragma once

#include <ompl/base/MotionValidator.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>

#include "common/core/ClearanceOracle.h"
#include "common/core/SafetyCertificates.h"

namespace rmpd {

class CountingValidityChecker;

/** Proves motions free instead of sampling them: a motion is valid when the robot keeps more than
 * `margin` from the obstacles along all of it, not only at sample points.
 *
 * The proof (LaValle, Planning Algorithms, Section 5.3.4; Schwarzer, Saha and Latombe, "Adaptive
 * dynamic collision checking for single and multiple articulated robots in complex environments",
 * T-RO 2005): when the robot is at distance d_a at fraction a of the motion and d_b at fraction b,
 * and no robot point travels more than (b - a) * S between them (S = the oracle's sweep bound), the
 * stretch [a, b] is free whenever (b - a) * S + contactTolerance < (d_a - margin) + (d_b - margin), and
 * then every state of it keeps more than contactTolerance / 2 beyond the margin: a reserve that
 * makes a piece of a valid motion, interpolated anew from two of its states, valid too (isPieceOf;
 * the rounding moves no robot point by anything near it). Where the distances
 * do not add up to that, the stretch is split at its middle and each half is proved alone, breadth
 * first, so that a blocked motion is found blocked near its middle first, as with the middle-out
 * discrete check.
 *
 * Each distance query asks only for as much as the stretch needs (the oracle's cap), which keeps
 * queries near the cost of a collision check; `maxQueryDistance` bounds it, since a query that looks
 * far costs as much as an exact distance. The proof needs only lower bounds, so each query asks the
 * oracle's cheap one first (ClearanceOracle::distanceLowerBound(): a rigid robot's convex hull) and
 * the exact distance only where that one cannot tell the state from a grazing one. A stretch shorter than
 * 2^-maxDepth of the motion, or a distance within `contactTolerance` of the margin, is not proved: the motion
 * is reported invalid (a motion that grazes an obstacle that closely is not one a robot should execute).
 *
 * Every distance is kept as a safety certificate (SafetyCertificates): a later state close to one
 * already measured is given the slack the certificate proves, without a query, when that is as much
 * as the query was to ask for. The certificates live as long as the validator, so post-processing,
 * which keeps one validator for all its operators, reuses what each operator proved.
 *
 * Every distance query counts as one collision check on the SpaceInformation's
 * CountingValidityChecker (the one installed at construction); a look-up does not. Thread safe as
 * the oracle is. */
class ContinuousMotionValidator : public ompl::base::MotionValidator {
 public:
  struct Settings {
    double margin = 0.0;            ///< clearance every point of the motion keeps, workspace units
    double contactTolerance = 0.0;  ///< slack below which a distance proves nothing; > 0
    double maxQueryDistance = 0.0;  ///< the largest cap asked of the oracle; > 0
    unsigned maxDepth = 20;         ///< bisection depth at most, 2^-maxDepth of a motion
    /// A motion where the proof measures a slack at or below this (when above contactTolerance) is
    /// rejected as grazing an obstacle, though it might be proved with more queries; at most half
    /// of maxQueryDistance; see setGrazingSlack().
    double grazingSlack = 0.0;
    /// Screen each motion with the discrete check at the planning resolution before proving it.
    bool screen = true;
  };

  /** `oracle` must outlive the validator (the Scene that owns it is held by the problem). With
   * `screen`, a motion is first checked at the states the planners' middle-out discrete check
   * visits (MiddleOutMotionValidator), and one that fails there is invalid without a proof: that
   * finds most blocked motions with a few collision checks, each several times cheaper than a
   * distance query, and post-processing asks about many blocked shortcuts. A screened state that a
   * certificate proves free costs a look-up instead of a collision check. Throws
   * std::invalid_argument on settings out of range. */
  ContinuousMotionValidator(ompl::base::SpaceInformation* si, const ClearanceOracle& oracle, Settings settings);

  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  /** Conservative advancement from s1: the last valid state is the last one proved to be at more than
   * the margin, and every state before it along the motion is proved free too (each step ends at a
   * state with more than the tolerance, so the states it spans keep half of it, as above). */
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& lastValid) const override;

  /** A lower bound on the slack (distance - margin) of `state`, which is at least `need` when the
   * state has that much (or as much as a query may ask for): a certificate's bound when that is
   * enough, else the oracle's distance capped near `need`, counted as a collision check. Out of
   * bounds is a slack of 0. */
  double slack(const ompl::base::State* state, double need) const;

  /** Sets Settings::grazingSlack (throws std::invalid_argument outside 0 .. half of
   * maxQueryDistance, as the constructor does). Post-processing raises it for the motions its
   * operators make once the planner's own motions are proved: a shortcut that passes a wall closely
   * takes many queries to prove and leaves no room to execute it, while a planner's motion that
   * cannot be proved needs a detour. Not for a validator another thread checks with at the time. */
  void setGrazingSlack(double slack);

  /** Once `stop` returns true, a motion not yet proved is answered invalid (the advancement variant:
   * valid up to where it got), a proof under way gives up at its next stretch and a screen at its next
   * state. Post-processing sets it to its budget: past it, a raw path's proof fails anyway, an
   * operator's motions are optional (rejecting one costs only its gain), and one operator's call (a
   * shortcut pass, a smoothing step) then ends within a distance query or collision check of the
   * budget. Not for a validator another thread checks with at the time. */
  void setStopCondition(std::function<bool()> stop);

  const Settings& settings() const { return settings_; }
  const ClearanceOracle& oracle() const { return oracle_; }
  /// Distance queries made so far.
  std::uint64_t queries() const { return queries_.load(std::memory_order_relaxed); }
  const SafetyCertificates& certificates() const { return certificates_; }

 private:
  bool isKnownFreeOrValid(const ompl::base::State* state) const;
  /// The slack at or below which a measured state rejects the motion.
  double rejectionSlack() const { return std::max(settings_.contactTolerance, settings_.grazingSlack); }
  bool passesScreen(const ompl::base::State* s1, const ompl::base::State* s2) const;
  bool stopped() const { return stop_ && stop_(); }

  const ClearanceOracle& oracle_;
  Settings settings_;
  const CountingValidityChecker* counter_;  ///< si's checker, counting the queries; nullptr if another
  mutable std::atomic<std::uint64_t> queries_{0};
  mutable SafetyCertificates certificates_;
  std::function<bool()> stop_;
};

}  // namespace rmpd
