#pragma once

#include <ompl/base/SpaceInformation.h>

#include <functional>
#include <string>
#include <vector>

#include "common/planners/LocalGaussianSampler.h"
#include "common/planners/MidpointCost.h"
#include "common/planners/MidpointSampler.h"

namespace rmpd {

/** How the mid-point moves between iterations of CostAwareFreeStateSampler. */
enum class MidpointUpdate {
  AUTO,   ///< EGD on real-vector spaces, GREEDY on every other space (SE(2), SE(3), ...)
  EGD,    ///< Algorithm 2: p_m += sum_i w_i (p_i - p_m), softmax weights (real-vector spaces only)
  GREEDY,  ///< the paper's SE(3) variant: p_m becomes the lowest-cost of the K samples
  /// Not the paper's: an elitist (1+K) evolution strategy. The mid-point moves only to a better
  /// sample, and sigma shrinks by sigmaDecay after a batch without improvement, so the search can
  /// settle into a free region far narrower than the initial sigma (a hole in a wall).
  ADAPTIVE
};

/** How the softmax of Algorithm 2 scales costs before exponentiating (EGD only; GREEDY ignores h). */
enum class CostScaling {
  NONE,     ///< exp(-h f(p_i)), the paper's; h = 5 assumes costs of order 1 (a unit-scale map)
  SEGMENT,  ///< exp(-h f(p_i) / d(p_s, p_g)): h per segment length, the same behaviour at any scale
  RANGE     ///< exp(-h (f_i - min f) / (max f - min f)), STOMP's normalisation within one batch
};

std::string toString(MidpointUpdate update);
MidpointUpdate midpointUpdateFromString(const std::string& text);  ///< throws std::invalid_argument
std::string toString(CostScaling scaling);
CostScaling costScalingFromString(const std::string& text);  ///< throws std::invalid_argument

/** cRMPD's CostAwareFreeStateSampler(p_s, p_m, p_g) (the paper's Algorithm 2), with the greedy SE(3)
 * variant and the greedy initialisation of Section 4 (K samples around the mid-point first; the
 * lowest-cost one seeds the search).
 *
 *   c = inf; dp = 0; sigma = sigmaFraction * d(p_s, p_g)
 *   do: c_prev = c; p_m += dp; K samples p_i ~ N(p_m, sigma); w_i = softmax(-h f(p_i));
 *       dp = sum_i w_i (p_i - p_m); c = f(p_m)
 *   while c_prev - c > epsilon * d(p_s, p_g)  (and at most maxIterations times)
 *   return p_m
 *
 * The paper gives no epsilon: ours is relative to the segment length (costs are distances), so it means
 * the same at every scale. The returned state is not validity-checked (the next recursion level checks
 * it, as in the paper) unless `validationBudget` > 0.
 *
 * Two fixes of the complete variant (off by default, the paper's behaviour): keepBest returns the
 * lowest-cost state seen rather than the last mid-point (the loop stops on the first iteration that
 * did not improve, whose mid-point may be worse), and validationBudget checks up to that many of the
 * lowest-cost states seen, cheapest first, returning the first valid one — a colliding optimum no
 * longer ends the attempt when a free, slightly costlier sample was seen. */
class CostAwareFreeStateSampler : public MidpointSampler {
 public:
  struct Settings {
    double lambda = 0.5;
    double h = 5.0;
    unsigned k = 10;
    double sigmaFraction = 1.0 / 6.0;
    double epsilon = 1e-3;
    unsigned maxIterations = 100;
    MidpointUpdate update = MidpointUpdate::AUTO;
    CostScaling scaling = CostScaling::NONE;
    bool greedyInit = true;
    /// sigma_r for a segment of length d; empty: OMPL's sampleGaussian on the whole state (the paper's)
    std::function<double(double)> rotationSigma;
    bool keepBest = false;
    unsigned validationBudget = 0;
    // ADAPTIVE only:
    double sigmaDecay = 0.5;            ///< sigma's factor after a batch that found nothing cheaper
    double minSigmaRatio = 1.0 / 32.0;  ///< stop once sigma has shrunk below this fraction
  };

  CostAwareFreeStateSampler(ompl::base::SpaceInformationPtr si, LocalGaussianSampler& gaussian, Settings settings);
  ~CostAwareFreeStateSampler() override;

  CandidateValidity displace(const ompl::base::State* ps, const ompl::base::State* pm, const ompl::base::State* pg,
                             ompl::base::State* out, const ompl::base::PlannerTerminationCondition& ptc) override;

  const MidpointCost& cost() const { return cost_; }
  MidpointCost& cost() { return cost_; }
  /** Whether the update actually used on this space is EGD (after resolving AUTO). */
  bool usesEgd() const { return egd_; }

 private:
  ompl::base::State* take();
  /** Draws K samples around `mean` into the pool; returns the index of the first, costs in batchCosts_. */
  std::size_t sampleBatch(const ompl::base::State* ps, const ompl::base::State* mean,
                          const ompl::base::State* pg, double sigma, double rotationSigma,
                          const ompl::base::PlannerTerminationCondition& ptc);
  /** Keeps `state` for finish() when it reads what was seen; `cost` is exact or a lower bound. */
  void record(ompl::base::State* state, double cost, bool exact);
  /** The next cheapest state of the sorted seen_ from index `next` on, with its exact cost (a bound
   * met on the way is made exact and moved to its place); nullptr past the end. */
  ompl::base::State* cheapestFrom(std::size_t& next, const ompl::base::State* ps,
                                  const ompl::base::State* pg);
  CandidateValidity displaceAdaptive(const ompl::base::State* ps, const ompl::base::State* pm,
                                     const ompl::base::State* pg, ompl::base::State* out,
                                     const ompl::base::PlannerTerminationCondition& ptc);
  CandidateValidity finish(ompl::base::State* fallback, ompl::base::State* out, const ompl::base::State* ps,
                           const ompl::base::State* pg, const ompl::base::PlannerTerminationCondition& ptc);

  ompl::base::SpaceInformationPtr si_;
  LocalGaussianSampler& gaussian_;
  Settings settings_;
  MidpointCost cost_;
  bool egd_ = false;
  std::vector<ompl::base::State*> pool_;  ///< reused across calls; used_ of them are live in a call
  std::size_t used_ = 0;
  std::vector<double> batchCosts_;
  /// A state recorded for finish(): its cost, or a lower bound of it (a sample shown to cost more
  /// than its batch's cheapest), and when it was seen.
  struct Seen {
    double cost;
    std::size_t order;
    ompl::base::State* state;
    bool exact;
  };
  /// By cost, then the order seen: a stable sort by cost.
  static bool cheaper(const Seen& a, const Seen& b);
  std::vector<Seen> seen_;
};

}  // namespace rmpd
