#pragma once

#include <ompl/base/Planner.h>
#include <ompl/util/RandomNumbers.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "common/planners/LocalGaussianSampler.h"
#include "common/planners/MidpointDisplacement.h"
#include "common/planners/MidpointSampler.h"
#include "common/planners/SeedablePlanner.h"

namespace rmpd {

/** RMPD, the Recursive Mid-Point Displacement planner, exactly Algorithm 1 of
 *   F. Li, A. V. Manerikar, A. C. Kak, "RMPD - A Recursive Mid-Point Displacement Algorithm for Path
 *   Planning", ICAPS 2018.
 * A single-path planner: it validates start and goal, connects them straight when it can, and
 * otherwise replaces the colliding mid-point by a nearby free state (GaussianFreeStateSampler) and
 * recurses on both halves, failing once the path holds N_max waypoints.
 *
 * Parameters (declareParam; defaults are the paper's where it gives one):
 *   max_waypoints      N_max = 100
 *   sigma_fraction     sigma = sigma_fraction * d(p_s, p_g), 1/6 (Section 4.1, "sigma proportional")
 *   sampling_attempts  GaussianFreeStateSampler's attempts before it returns its last failed
 *                      candidate: 100 (the paper gives no number)
 *   attempts           whole RMPD attempts per solve(): 1, the paper's single attempt (a failed
 *                      attempt returns TIMEOUT, OMPL's "failed to find a solution"); 0 repeats attempts
 *                      until the termination condition fires.
 *
 * Status: EXACT_SOLUTION; INVALID_START (no start, or every start in collision or out of bounds);
 * INVALID_GOAL; UNRECOGNIZED_GOAL_TYPE (the goal cannot be sampled); TIMEOUT when the attempts
 * failed or the termination condition fired first. */
class Rmpd : public ompl::base::Planner, public SeedablePlanner {
 public:
  explicit Rmpd(const ompl::base::SpaceInformationPtr& si);
  ~Rmpd() override;

  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void setup() override;
  void clear() override;
  void getPlannerData(ompl::base::PlannerData& data) const override;
  void setLocalSeed(std::uint64_t seed) override;

  void setMaxWaypoints(unsigned n) { maxWaypoints_ = n; }
  unsigned getMaxWaypoints() const { return maxWaypoints_; }
  void setSigmaFraction(double f);
  double getSigmaFraction() const { return sigmaFraction_; }
  void setSamplingAttempts(unsigned n) { samplingAttempts_ = n; }
  unsigned getSamplingAttempts() const { return samplingAttempts_; }
  void setAttempts(unsigned n) { attempts_ = n; }
  unsigned getAttempts() const { return attempts_; }

 protected:
  Rmpd(const ompl::base::SpaceInformationPtr& si, const std::string& name);

  /** The mid-point sampler of Algorithm 1, line 7; cRMPD overrides this. Called by solve(). */
  virtual std::unique_ptr<MidpointSampler> allocMidpointSampler();
  virtual MidpointDisplacement::Settings displacementSettings() const;

  LocalGaussianSampler& gaussian() { return *gaussian_; }

  ompl::RNG rng_;

 private:
  void freePath();

  unsigned maxWaypoints_ = 100;
  double sigmaFraction_ = 1.0 / 6.0;
  unsigned samplingAttempts_ = 100;
  unsigned attempts_ = 1;

  std::unique_ptr<LocalGaussianSampler> gaussian_;
  std::unique_ptr<MidpointSampler> midpointSampler_;
  std::unique_ptr<MidpointDisplacement> displacement_;
  std::vector<ompl::base::State*> lastPath_;  ///< the last solution, for getPlannerData()
  unsigned attemptsMade_ = 0;
};

}  // namespace rmpd
