#pragma once

#include <string>

#include "common/planners/CostAwareFreeStateSampler.h"
#include "common/planners/Rmpd.h"

namespace rmpd {

/** cRMPD, the cost-aware RMPD of the paper (Section 3.2): Algorithm 1 with the colliding mid-point
 * replaced by CostAwareFreeStateSampler (Algorithm 2), with the greedy SE(3) update and the greedy
 * initialisation. Faithful to the paper by default: single attempt, no backtracking, OMPL's Gaussian
 * sampler on the whole state.
 *
 * Parameters, besides Rmpd's max_waypoints (N_max = 100), sigma_fraction (1/6) and attempts (1):
 *   lambda          0.5   weight of f_smt in f = f_clr + lambda f_smt
 *   h               5.0   softmax temperature of the EGD weights exp(-h f)
 *   k               10    samples per iteration
 *   epsilon         1e-3  stop once c_prev - c <= epsilon * d(p_s, p_g) (the paper gives no value)
 *   max_iterations  100   cap on Algorithm 2's do-while loop (the paper gives no value)
 *   update          auto  "egd" (Algorithm 2), "greedy" (the paper's SE(3) variant) or "auto" (EGD on
 *                         real-vector spaces, greedy on SE(2)/SE(3), where states cannot be averaged)
 *   greedy_init     true  K samples around the mid-point first; the lowest-cost seeds the search
 *   cost_scaling    none  "none" (the paper's exp(-h f)), "segment" (exp(-h f / d(p_s, p_g))) or
 *                         "range" (STOMP's per-batch normalisation); EGD only
 * and two fixes, off by default (see CostAwareFreeStateSampler):
 *   keep_best           false  return the lowest-cost state seen, not Algorithm 2's last mid-point
 *   validation_budget   0      validity-check up to this many of the lowest-cost states seen
 *
 * Requires a StateValidityChecker whose clearance() is constant time (CountingValidityChecker). */
class Crmpd : public Rmpd {
 public:
  explicit Crmpd(const ompl::base::SpaceInformationPtr& si);

  void setLambda(double v) { lambda_ = v; }
  double getLambda() const { return lambda_; }
  void setH(double v) { h_ = v; }
  double getH() const { return h_; }
  void setK(unsigned v);
  unsigned getK() const { return k_; }
  void setEpsilon(double v) { epsilon_ = v; }
  double getEpsilon() const { return epsilon_; }
  void setMaxIterations(unsigned v) { maxIterations_ = v; }
  unsigned getMaxIterations() const { return maxIterations_; }
  void setUpdate(const std::string& v) { update_ = midpointUpdateFromString(v); }
  std::string getUpdate() const { return toString(update_); }
  void setGreedyInit(bool v) { greedyInit_ = v; }
  bool getGreedyInit() const { return greedyInit_; }
  void setCostScaling(const std::string& v) { scaling_ = costScalingFromString(v); }
  std::string getCostScaling() const { return toString(scaling_); }
  void setKeepBest(bool v) { keepBest_ = v; }
  bool getKeepBest() const { return keepBest_; }
  void setValidationBudget(unsigned v) { validationBudget_ = v; }
  unsigned getValidationBudget() const { return validationBudget_; }

 protected:
  std::unique_ptr<MidpointSampler> allocMidpointSampler() override;

 private:
  double lambda_ = 0.5;
  double h_ = 5.0;
  unsigned k_ = 10;
  double epsilon_ = 1e-3;
  unsigned maxIterations_ = 100;
  MidpointUpdate update_ = MidpointUpdate::AUTO;
  bool greedyInit_ = true;
  CostScaling scaling_ = CostScaling::NONE;
  bool keepBest_ = false;
  unsigned validationBudget_ = 0;
  const CostAwareFreeStateSampler* sampler_ = nullptr;  ///< owned by Rmpd, for progress properties
};

}  // namespace rmpd
