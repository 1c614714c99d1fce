#include "common/planners/Rmpd.h"

#include <ompl/base/PlannerData.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Exception.h>

#include <stdexcept>

#include "common/planners/GaussianFreeStateSampler.h"
#include "common/planners/SingleQueryEndpoints.h"

namespace rmpd {

namespace ob = ompl::base;

Rmpd::Rmpd(const ob::SpaceInformationPtr& si) : Rmpd(si, "rmpd") {
  declareParam<unsigned>("sampling_attempts", this, &Rmpd::setSamplingAttempts, &Rmpd::getSamplingAttempts,
                         "1:1:100000");
}

Rmpd::Rmpd(const ob::SpaceInformationPtr& si, const std::string& name) : ob::Planner(si, name) {
  specs_.recognizedGoal = ob::GOAL_SAMPLEABLE_REGION;
  specs_.approximateSolutions = false;
  specs_.optimizingPaths = false;
  specs_.directed = true;
  declareParam<unsigned>("max_waypoints", this, &Rmpd::setMaxWaypoints, &Rmpd::getMaxWaypoints, "3:1:100000");
  declareParam<double>("sigma_fraction", this, &Rmpd::setSigmaFraction, &Rmpd::getSigmaFraction, "0.01:0.01:2.");
  declareParam<unsigned>("attempts", this, &Rmpd::setAttempts, &Rmpd::getAttempts, "0:1:1000000");
  addPlannerProgressProperty("attempts INTEGER", [this] { return std::to_string(attemptsMade_); });
}

Rmpd::~Rmpd() { freePath(); }

void Rmpd::setSigmaFraction(double f) {
  if (!(f > 0.0)) throw std::invalid_argument(getName() + ": sigma_fraction must be positive");
  sigmaFraction_ = f;
}

void Rmpd::setLocalSeed(std::uint64_t seed) {
  rng_.setLocalSeed(static_cast<std::uint_fast32_t>(seed ^ (seed >> 32)));
}

std::unique_ptr<MidpointSampler> Rmpd::allocMidpointSampler() {
  GaussianFreeStateSampler::Settings settings;
  settings.sigmaFraction = sigmaFraction_;
  settings.maxAttempts = samplingAttempts_;
  return std::make_unique<GaussianFreeStateSampler>(si_, *gaussian_, settings);
}

MidpointDisplacement::Settings Rmpd::displacementSettings() const {
  MidpointDisplacement::Settings settings;
  settings.maxWaypoints = maxWaypoints_;
  return settings;
}

void Rmpd::setup() {
  ob::Planner::setup();
  if (!gaussian_) gaussian_ = std::make_unique<LocalGaussianSampler>(si_);
}

void Rmpd::freePath() {
  for (auto* state : lastPath_) si_->freeState(state);
  lastPath_.clear();
}

void Rmpd::clear() {
  ob::Planner::clear();
  freePath();
  attemptsMade_ = 0;
}

ob::PlannerStatus Rmpd::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  // Built per solve() so that parameters set after setup() (params().setParams) take effect.
  displacement_.reset();
  midpointSampler_ = allocMidpointSampler();
  displacement_ = std::make_unique<MidpointDisplacement>(si_, *midpointSampler_, displacementSettings());

  // Algorithm 1, lines 1-2.
  const auto endpoints = SingleQueryEndpoints::take(*si_, pis_, pdef_, getName());
  if (endpoints.failure) return *endpoints.failure;
  ob::State* startCopy = si_->cloneState(endpoints.start);
  ob::State* goalCopy = si_->cloneState(endpoints.goal());

  ob::PlannerStatus status = ob::PlannerStatus::TIMEOUT;
  for (unsigned attempt = 0; (attempts_ == 0 || attempt < attempts_) && !ptc(); ++attempt) {
    ++attemptsMade_;
    const auto outcome = displacement_->plan(startCopy, goalCopy, ptc);
    if (outcome == MidpointDisplacement::Outcome::CONNECTED) {
      freePath();
      auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
      for (const auto* state : displacement_->path()) {
        lastPath_.push_back(si_->cloneState(state));
        path->append(state);
      }
      pdef_->addSolutionPath(path, false, 0.0, getName());
      status = ob::PlannerStatus::EXACT_SOLUTION;
      break;
    }
    if (outcome == MidpointDisplacement::Outcome::STOPPED) break;
    OMPL_DEBUG("%s: attempt %u failed: %u mid-points, %u of them in collision%s", getName().c_str(), attemptsMade_,
               displacement_->displacements(), displacement_->collidingCandidates(),
               displacement_->budgetExhausted() ? ", waypoint budget exhausted" : "");
  }
  si_->freeState(startCopy);
  si_->freeState(goalCopy);
  return status;
}

void Rmpd::getPlannerData(ob::PlannerData& data) const {
  ob::Planner::getPlannerData(data);
  for (std::size_t i = 0; i < lastPath_.size(); ++i) {
    if (i == 0)
      data.addStartVertex(ob::PlannerDataVertex(lastPath_[i]));
    else if (i + 1 == lastPath_.size())
      data.addGoalVertex(ob::PlannerDataVertex(lastPath_[i]));
    if (i > 0) data.addEdge(ob::PlannerDataVertex(lastPath_[i - 1]), ob::PlannerDataVertex(lastPath_[i]));
  }
}

}  // namespace rmpd
