#pragma once

#include <ompl/base/Planner.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/datastructures/NearestNeighbors.h>
#include <ompl/util/RandomNumbers.h>

#include <chrono>
#include <cstdint>
#include <memory>
#include <vector>

#include "common/planners/CostAwareFreeStateSampler.h"
#include "common/planners/LocalGaussianSampler.h"
#include "common/planners/MidpointDisplacement.h"
#include "common/planners/SeedablePlanner.h"

namespace rmpd {

/** crmpd-rrt: the complete cRMPD variant, the project's default planner.
 *
 * The paper's Limitations (Li et al., ICAPS 2018, Section 4.5) name two ways past a single cRMPD's
 * failures: several attempts, and cRMPD as the local planner of a probabilistically complete
 * top-level planner such as RRT. This planner does both, in rounds, until the termination condition
 * fires:
 *
 *  1. one cRMPD attempt (Algorithm 1 with Algorithm 2's greedy mid-point search and the fixes below),
 *     of one of three kinds. With probability root_attempts (and always in the first round) from the
 *     start to the goal: a restart of the paper's direct attempt. With probability tree_attempts
 *     across the gap between the trees: from the node of one tree nearest a uniform sample to the
 *     other tree's node nearest to that. Otherwise an extend step: from the node of one tree nearest a
 *     uniform valid sample to that sample; when it gets there, an attempt from the sample to the other
 *     tree's nearest node follows (RRT-Connect's pattern, with cRMPD detours for straight lines).
 *     Extend steps carry the trees through passages far from both the start and the goal (a problem
 *     with several walls with holes in a row). Directions alternate. A failed attempt is not wasted:
 *     its connected prefix that got closest to the target joins the tree it started from;
 *  2. rrt_iterations iterations of RRT-Connect (Kuffner & LaValle, ICRA 2000) on the same two
 *     trees: extend one tree by a straight step of at most `range` towards a uniform sample, then
 *     greedily extend the other tree towards the new node. This layer alone is probabilistically
 *     complete, so the planner is too.
 *
 * The fixes of each attempt (measured on OMPL.app's Twistycool and Apartment, docs/crmpd-rrt-parameters.md):
 *  - rotation-aware sigma (rotation_sigma): translations get sigma = sigma_fraction * d(p_s, p_g),
 *    rotations their own sigma_r = rotation_sigma * min(1, 4 d / maximum extent), instead of OMPL's
 *    SE(3) sampleGaussian spending the translation's sigma on the rotation (a uniformly random
 *    orientation for any segment longer than a few units);
 *  - backtracking (alternatives): a colliding displaced mid-point, or a failed half below it, makes
 *    the segment try another displacement instead of ending the attempt (the paper's "a middle point,
 *    once chosen, can no longer be changed");
 *  - the mid-point search keeps its lowest-cost state and validity-checks up to validation_budget of
 *    the cheapest states it saw, cheapest first (a colliding optimum no longer ends the attempt);
 *  - h: SE(2)/SE(3) use the greedy update, where h plays no role; on real-vector spaces the softmax
 *    scales costs by the segment length (exp(-h f / d)), so h means the same at every map scale.
 *
 * The solution is checked at the problem's resolution, as every planner's is; PathPostProcessor then
 * proves each of its motions free (docs/certified-motions.md), for this planner as for OMPL's.
 *
 * Parameters (declareParam) and defaults, chosen by measurement on Twistycool, Apartment and
 * Twistycooler (the figures behind each: docs/crmpd-rrt-parameters.md):
 *   attempt_waypoints 200   N_max of each attempt
 *   alternatives      4     displacements per blocked segment (1 is the paper's)
 *   rotation_sigma    0.6   rad at segments of a quarter of the maximum extent; < 0 is OMPL's
 *                           whole-state sampleGaussian
 *   k 10, lambda 0.5, h 5, sigma_fraction 1/6   the paper's
 *   max_iterations    5     greedy iterations per mid-point
 *   validation_budget 5     cheapest candidates validity-checked per mid-point
 *   root_attempts 0.1, tree_attempts 0.2 (extend attempts the remaining 0.7), extend_range 0 (none)
 *   rrt_iterations    100   RRT-Connect iterations per round; range 0 = OMPL's default (0.2 of the
 *                           maximum extent)
 *   rrt_time_share    0.25  and beyond them, RRT-Connect iterations until the layer has had this
 *                           fraction of the round's attempt time: where attempts keep failing (a
 *                           trap), the complete layer still gets a fixed share of the time
 *   goal_roots        0     the goal tree grows from every listed goal state (an arm's IK
 *                           solutions of a pose goal), not only the first; a root attempt aims at
 *                           one of them at random (the first in the first round)
 *
 * Status as Rmpd: EXACT_SOLUTION, INVALID_START, INVALID_GOAL, UNRECOGNIZED_GOAL_TYPE, TIMEOUT. */
class CrmpdRrt : public ompl::base::Planner, public SeedablePlanner {
 public:
  explicit CrmpdRrt(const ompl::base::SpaceInformationPtr& si);
  ~CrmpdRrt() override;

  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void setup() override;
  void clear() override;
  void getPlannerData(ompl::base::PlannerData& data) const override;
  void setLocalSeed(std::uint64_t seed) override;

  /** The settings of this planner's cost-aware mid-point search at its default parameters: also those
   * of PathCertifier's detours, which face the same blocked segments. */
  static CostAwareFreeStateSampler::Settings defaultSamplerSettings(const ompl::base::SpaceInformationPtr& si);

  void setRange(double v) { range_ = v; }
  double getRange() const { return range_; }
  void setAttemptWaypoints(unsigned v) { attemptWaypoints_ = v; }
  unsigned getAttemptWaypoints() const { return attemptWaypoints_; }
  void setRootAttempts(double v);
  double getRootAttempts() const { return rootAttempts_; }
  void setTreeAttempts(double v);
  double getTreeAttempts() const { return treeAttempts_; }
  void setExtendRange(double v) { extendRange_ = v; }
  double getExtendRange() const { return extendRange_; }
  /** The goal tree's roots: up to this many of the goal's listed states (0: every one), as
   * RRT-Connect grows from each; 1 is a single goal, as in the paper. */
  void setGoalRoots(unsigned v) { goalRoots_ = v; }
  unsigned getGoalRoots() const { return goalRoots_; }
  void setRrtIterations(unsigned v) { rrtIterations_ = v; }
  /** After its rrt_iterations, the RRT-Connect layer of a round goes on until it has had this
   * fraction of the time the round's cRMPD attempt took (0: iterations only), so that where the
   * attempts keep failing, as in a trap, the complete layer still gets a share of the time. */
  void setRrtTimeShare(double v) { rrtTimeShare_ = v; }
  double getRrtTimeShare() const { return rrtTimeShare_; }
  unsigned getRrtIterations() const { return rrtIterations_; }
  void setAlternatives(unsigned v) { alternatives_ = v; }
  unsigned getAlternatives() const { return alternatives_; }
  void setK(unsigned v);
  unsigned getK() const { return k_; }
  void setLambda(double v) { lambda_ = v; }
  double getLambda() const { return lambda_; }
  void setH(double v) { h_ = v; }
  double getH() const { return h_; }
  void setSigmaFraction(double v);
  double getSigmaFraction() const { return sigmaFraction_; }
  void setMaxIterations(unsigned v) { maxIterations_ = v; }
  unsigned getMaxIterations() const { return maxIterations_; }
  void setValidationBudget(unsigned v) { validationBudget_ = v; }
  unsigned getValidationBudget() const { return validationBudget_; }
  void setRotationSigma(double v) { rotationSigma_ = v; }
  double getRotationSigma() const { return rotationSigma_; }

 private:
  struct Motion {
    ompl::base::State* state = nullptr;
    Motion* parent = nullptr;
    bool startTree = true;
  };
  using Tree = std::shared_ptr<ompl::NearestNeighbors<Motion*>>;

  enum class Grow { TRAPPED, ADVANCED, REACHED };

  Motion* addMotion(Tree& tree, const ompl::base::State* state, Motion* parent, bool startTree);
  /** The node of `tree` nearest `state`. */
  Motion* nearestTo(const Tree& tree, const ompl::base::State* state) const;
  /** Step 1 of a round: one cRMPD attempt of the kind the round draws (root, tree or extend, see
   * the class comment), from the start tree's side when `fromStart`; true when the trees connected. */
  bool cRmpdAttempt(std::uint64_t round, bool fromStart, Motion* startRoot, const std::vector<Motion*>& goalRoots,
                    const ompl::base::PlannerTerminationCondition& ptc);
  /** Step 2 of a round: rrt_iterations RRT-Connect iterations, then more until the layer has had
   * rrt_time_share of `attemptTime`; alternates `growStart`; true when the trees connected. */
  bool rrtConnectLayer(std::chrono::steady_clock::duration attemptTime, bool& growStart,
                       const ompl::base::PlannerTerminationCondition& ptc);
  /** RRT-Connect's extend: one straight step of at most range_ from the node of `tree` nearest
   * `target`; the new node in `added`. */
  Grow extend(Tree& tree, bool startTree, const ompl::base::State* target, Motion*& added);
  /** One cRMPD attempt from `from` (in its tree) to `to` (in the other); true when it connected. */
  bool attempt(Motion* from, Motion* to, const ompl::base::PlannerTerminationCondition& ptc);
  /** A cRMPD attempt from the node of `tree` nearest `target` (a valid state) to it: the extend step.
   * The connected prefix joins the tree; returns the node it ends at, `target`'s copy when reached. */
  Motion* attemptExtend(Tree& tree, bool startTree, const ompl::base::State* target, bool& reached,
                        const ompl::base::PlannerTerminationCondition& ptc);
  /** One RRT-Connect iteration; true when the trees connected. */
  bool rrtConnectIteration(bool growStart);
  /** Adds the states after the first of `chain` to `tree` as a chain hanging from `from`; returns the last. */
  Motion* addChain(Tree& tree, Motion* from, const std::vector<const ompl::base::State*>& chain, bool startTree);
  /** Start ... goal through `a` (in one tree), the local path `bridge` (from b's state to a's state),
   * and `b` (in the other tree). */
  void reportSolution(Motion* a, Motion* b, const std::vector<const ompl::base::State*>& bridge);
  void freeTrees();
  CostAwareFreeStateSampler::Settings samplerSettings() const;

  double range_ = 0.0;
  unsigned attemptWaypoints_ = 200;
  double rootAttempts_ = 0.1;
  double treeAttempts_ = 0.2;
  double extendRange_ = 0.0;
  unsigned rrtIterations_ = 100;
  double rrtTimeShare_ = 0.25;
  unsigned alternatives_ = 4;
  unsigned k_ = 10;
  double lambda_ = 0.5;
  double h_ = 5.0;
  double sigmaFraction_ = 1.0 / 6.0;
  unsigned maxIterations_ = 5;
  unsigned validationBudget_ = 5;
  double rotationSigma_ = 0.6;
  unsigned goalRoots_ = 0;

  ompl::RNG rng_;
  std::unique_ptr<LocalGaussianSampler> gaussian_;
  std::unique_ptr<CostAwareFreeStateSampler> midpointSampler_;
  std::unique_ptr<MidpointDisplacement> local_;
  Tree startTree_;
  Tree goalTree_;
  std::vector<Motion*> solution_;  ///< the motions at the two ends of the connection, for planner data
  std::uint64_t rounds_ = 0;
  std::uint64_t rrtIterationsDone_ = 0;
  ompl::base::StateSamplerPtr sampler_;
  ompl::base::State* work_ = nullptr;
  ompl::base::State* work2_ = nullptr;
};

}  // namespace rmpd
