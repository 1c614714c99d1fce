#pragma once

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>

#include <cstdint>
#include <vector>

#include "common/planners/BidirectionalSegmentChecker.h"
#include "common/planners/MidpointSampler.h"

namespace rmpd {

/** The recursion of RMPD, Algorithm 1 of the paper, as a local planner between two valid states:
 *
 *   RMPD(theta, p_s, p_g):
 *     if p_s or p_g is in collision: return false
 *     if segment (p_s, p_g) is in collision:                 (BidirectionalSegmentChecker)
 *       p_m = interpolate(p_s, p_g, 1/2)
 *       p_f = p_m if p_m is free, else MidpointSampler(p_s, p_m, p_g)
 *       return RMPD(theta, p_s, p_f) and RMPD(theta, p_f, p_g)
 *     theta.append(p_g); return true
 *
 * Failure once the path holds maxWaypoints states (p_s, p_g and every mid-point created) without
 * connecting. Every state is validity-checked once: a new mid-point right after it is made (line 1 of
 * the next level), the end points by the caller.
 *
 * `alternatives` > 1 is the complete variant's backtracking (the paper's Limitations: a chosen
 * mid-point can never be revised): when a displaced mid-point collides, or either half below it fails,
 * the segment draws another displacement, up to `alternatives` in all, within the same waypoint
 * budget. 1 is the paper's.
 *
 * Not thread safe; one per planner instance. */
class MidpointDisplacement {
 public:
  enum class Outcome { CONNECTED, FAILED, STOPPED };

  struct Settings {
    unsigned maxWaypoints = 100;
    unsigned alternatives = 1;
  };

  MidpointDisplacement(ompl::base::SpaceInformationPtr si, MidpointSampler& sampler, Settings settings);
  ~MidpointDisplacement();
  MidpointDisplacement(const MidpointDisplacement&) = delete;
  MidpointDisplacement& operator=(const MidpointDisplacement&) = delete;

  /** Plans from `ps` to `pg`, both already known to be valid. States stay owned by this object and
   * valid until the next plan(). */
  Outcome plan(const ompl::base::State* ps, const ompl::base::State* pg,
               const ompl::base::PlannerTerminationCondition& ptc);

  /** After CONNECTED: ps, the waypoints, pg; every consecutive segment valid. */
  const std::vector<const ompl::base::State*>& path() const { return path_; }

  /** After FAILED or STOPPED: the connected prefix (from ps, every segment valid) whose last state got
   * closest to pg; at least ps. What a tree-based caller can keep of a failed attempt. */
  const std::vector<const ompl::base::State*>& bestPrefix() const { return bestPrefix_; }

  void setSettings(Settings settings) { settings_ = settings; }
  const Settings& settings() const { return settings_; }
  /** Mid-points created by the last plan(), discarded ones included. */
  unsigned displacements() const { return displacements_; }
  /** Displaced mid-points of the last plan() that were in collision. */
  unsigned collidingCandidates() const { return collidingCandidates_; }
  /** Whether the last plan() ran out of waypoints (rather than only meeting colliding candidates). */
  bool budgetExhausted() const { return budgetExhausted_; }

 private:
  bool connect(const ompl::base::State* ps, const ompl::base::State* pg,
               const ompl::base::PlannerTerminationCondition& ptc);
  void append(const ompl::base::State* state);
  ompl::base::State* take();

  ompl::base::SpaceInformationPtr si_;
  MidpointSampler& sampler_;
  Settings settings_;
  BidirectionalSegmentChecker checker_;
  ompl::base::State* midpoint_;
  std::vector<ompl::base::State*> pool_;
  std::size_t used_ = 0;
  std::vector<const ompl::base::State*> path_;
  std::vector<const ompl::base::State*> bestPrefix_;
  const ompl::base::State* target_ = nullptr;
  double bestDistance_ = 0.0;
  unsigned displacements_ = 0;
  unsigned collidingCandidates_ = 0;
  bool budgetExhausted_ = false;
  bool stopped_ = false;
};

}  // namespace rmpd
