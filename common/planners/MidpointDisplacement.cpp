#include "common/planners/MidpointDisplacement.h"

namespace rmpd {

namespace ob = ompl::base;

MidpointDisplacement::MidpointDisplacement(ob::SpaceInformationPtr si, MidpointSampler& sampler, Settings settings)
    : si_(std::move(si)), sampler_(sampler), settings_(settings), checker_(si_), midpoint_(si_->allocState()) {}

MidpointDisplacement::~MidpointDisplacement() {
  si_->freeState(midpoint_);
  for (auto* state : pool_) si_->freeState(state);
}

ob::State* MidpointDisplacement::take() {
  if (used_ == pool_.size()) pool_.push_back(si_->allocState());
  return pool_[used_++];
}

void MidpointDisplacement::append(const ob::State* state) {
  path_.push_back(state);
  const double distance = si_->distance(state, target_);
  if (distance < bestDistance_) {
    bestDistance_ = distance;
    bestPrefix_ = path_;
  }
}

MidpointDisplacement::Outcome MidpointDisplacement::plan(const ob::State* ps, const ob::State* pg,
                                                         const ob::PlannerTerminationCondition& ptc) {
  used_ = 0;
  displacements_ = 0;
  collidingCandidates_ = 0;
  budgetExhausted_ = false;
  stopped_ = false;
  target_ = pg;
  path_.clear();
  bestPrefix_.clear();
  bestDistance_ = si_->distance(ps, pg);
  path_.push_back(ps);
  bestPrefix_ = path_;
  if (ptc()) return Outcome::STOPPED;
  if (connect(ps, pg, ptc)) return Outcome::CONNECTED;
  return stopped_ ? Outcome::STOPPED : Outcome::FAILED;
}

bool MidpointDisplacement::connect(const ob::State* ps, const ob::State* pg, const ob::PlannerTerminationCondition& ptc) {
  const auto segment = checker_.check(ps, pg, ptc);
  if (segment.stopped) {
    stopped_ = true;
    return false;
  }
  if (segment.valid) {
    append(pg);
    return true;
  }
  for (unsigned alternative = 0; alternative < settings_.alternatives; ++alternative) {
    // The waypoint budget: p_s, p_g and every mid-point made so far.
    if (2 + displacements_ >= settings_.maxWaypoints) {
      budgetExhausted_ = true;
      return false;
    }
    if (ptc()) {
      stopped_ = true;
      return false;
    }
    ob::State* pf = take();
    ++displacements_;
    if (alternative == 0 && segment.midpointValid) {
      si_->getStateSpace()->interpolate(ps, pg, 0.5, pf);  // line 9: the free mid-point itself
    } else {
      si_->getStateSpace()->interpolate(ps, pg, 0.5, midpoint_);
      const CandidateValidity validity = sampler_.displace(ps, midpoint_, pg, pf, ptc);
      if (ptc()) {
        stopped_ = true;
        return false;
      }
      // Line 1 of the next level, for the one state it has not seen yet.
      const bool valid = validity == CandidateValidity::UNCHECKED ? si_->isValid(pf)
                                                                  : validity == CandidateValidity::VALID;
      if (!valid) {
        ++collidingCandidates_;
        continue;
      }
    }
    const std::size_t mark = path_.size();
    if (connect(ps, pf, ptc) && connect(pf, pg, ptc)) return true;
    if (stopped_) return false;
    path_.resize(mark);
  }
  return false;
}

}  // namespace rmpd
