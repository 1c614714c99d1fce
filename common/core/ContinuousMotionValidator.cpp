#include "common/core/ContinuousMotionValidator.h"

#include <ompl/base/SpaceInformation.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <stdexcept>
#include <utility>

#include "common/core/CountingValidityChecker.h"
#include "common/core/MiddleOutOrder.h"

namespace ob = ompl::base;

namespace rmpd {

namespace {

/** One stretch [a, b] of a motion still to be proved, with the slacks at its ends. */
struct Stretch {
  double a;
  double b;
  double slackA;
  double slackB;
  unsigned depth;
};

}  // namespace

namespace {

const ContinuousMotionValidator::Settings& checked(const ContinuousMotionValidator::Settings& settings) {
  if (!(settings.margin >= 0.0) || !std::isfinite(settings.margin))
    throw std::invalid_argument("ContinuousMotionValidator: the margin must be finite and at least 0");
  if (!(settings.contactTolerance > 0.0) || !std::isfinite(settings.contactTolerance))
    throw std::invalid_argument("ContinuousMotionValidator: the contact tolerance must be positive");
  if (!(settings.maxQueryDistance > settings.contactTolerance) || !std::isfinite(settings.maxQueryDistance))
    throw std::invalid_argument("ContinuousMotionValidator: the query distance must exceed the contact tolerance");
  if (settings.maxDepth == 0 || settings.maxDepth > 60)
    throw std::invalid_argument("ContinuousMotionValidator: the bisection depth must be in 1..60");
  // A query asks for more than the grazing slack, and no query asks for more than maxQueryDistance.
  if (!(settings.grazingSlack >= 0.0) || !(settings.grazingSlack <= 0.5 * settings.maxQueryDistance))
    throw std::invalid_argument(
        "ContinuousMotionValidator: the grazing slack must be in 0 .. half the largest query distance");
  return settings;
}

}  // namespace

ContinuousMotionValidator::ContinuousMotionValidator(ob::SpaceInformation* si, const ClearanceOracle& oracle,
                                                     Settings settings)
    : MotionValidator(si),
      oracle_(oracle),
      settings_(checked(settings)),
      counter_(dynamic_cast<const CountingValidityChecker*>(si->getStateValidityChecker().get())),
      // A query never asks for more than maxQueryDistance, so no certificate holds more.
      certificates_(si, oracle, settings_.maxQueryDistance) {}

void ContinuousMotionValidator::setGrazingSlack(double slack) {
  Settings settings = settings_;
  settings.grazingSlack = slack;
  settings_ = checked(settings);
}

double ContinuousMotionValidator::slack(const ob::State* state, double need) const {
  if (!si_->satisfiesBounds(state)) return 0.0;
  // A state must have more than the rejection slack to keep its motion, whatever its stretch needs.
  // Ask for a little more than is needed, so that a state that has it proves the stretch outright.
  const double reject = rejectionSlack();
  need = std::max(need, reject);
  const double cap = std::clamp(need + 2.0 * settings_.contactTolerance, 2.0 * settings_.contactTolerance,
                                settings_.maxQueryDistance);
  const SafetyCertificates::Bound known = certificates_.lowerBound(state);
  if (known.exact || (known.slack > reject && known.slack >= std::min(need, cap))) return known.slack;
  queries_.fetch_add(1, std::memory_order_relaxed);
  if (counter_ != nullptr) counter_->countCheck();
  // The oracle's cheap lower bound first. It decides a state it finds clear of the rejection slack:
  // below what the stretch needs, the stretch is split on the bound, as on an exact distance that
  // falls short. Only a state it cannot tell from a grazing one costs the exact distance.
  const double bound = oracle_.distanceLowerBound(state, settings_.margin + cap) - settings_.margin;
  if (bound > reject) {
    certificates_.add(state, bound, false);
    return bound;
  }
  const double distance = oracle_.distanceUpTo(state, settings_.margin + cap);
  const double slack = distance - settings_.margin;
  certificates_.add(state, slack, distance < settings_.margin + cap);
  return slack;
}

bool ContinuousMotionValidator::isKnownFreeOrValid(const ob::State* state) const {
  if (si_->satisfiesBounds(state) && certificates_.lowerBound(state).slack > 0.0) return true;
  return si_->isValid(state);
}

bool ContinuousMotionValidator::passesScreen(const ob::State* s1, const ob::State* s2) const {
  if (!isKnownFreeOrValid(s2)) return false;
  const auto& space = si_->getStateSpace();
  const int n = static_cast<int>(space->validSegmentCount(s1, s2));
  ob::State* work = si_->allocState();
  const bool free = visitMiddleOut(1, n - 1, [&](int j) {
    // A screen stops with the proof: an arm's long motion has thousands of states to screen.
    if (stopped()) return false;
    space->interpolate(s1, s2, static_cast<double>(j) / n, work);
    return isKnownFreeOrValid(work);
  });
  si_->freeState(work);
  return free;
}

void ContinuousMotionValidator::setStopCondition(std::function<bool()> stop) { stop_ = std::move(stop); }

bool ContinuousMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  if (stopped() || (settings_.screen && !passesScreen(s1, s2))) {
    invalid_++;
    return false;
  }
  const double sweep = oracle_.sweepBound(s1, s2);
  const double reserve = settings_.contactTolerance;
  const double reject = rejectionSlack();
  const double slack1 = slack(s1, 0.5 * sweep);
  const double slack2 = slack1 > reject ? slack(s2, 0.5 * sweep) : 0.0;
  bool valid = slack1 > reject && slack2 > reject;
  if (valid) {
    ob::State* work = si_->allocState();
    std::deque<Stretch> todo{{0.0, 1.0, slack1, slack2, 0}};
    while (valid && !todo.empty()) {
      if (stopped()) {
        valid = false;
        break;
      }
      const Stretch s = todo.front();
      todo.pop_front();
      const double travel = (s.b - s.a) * sweep;
      // Proved free with a reserve: every state of the stretch keeps more than half the tolerance.
      if (travel + reserve < s.slackA + s.slackB) continue;
      if (s.depth >= settings_.maxDepth) {
        valid = false;
        break;
      }
      const double middle = 0.5 * (s.a + s.b);
      si_->getStateSpace()->interpolate(s1, s2, middle, work);
      // The slack at the middle that proves both halves at once.
      const double slackMiddle = slack(work, 0.5 * travel - std::min(s.slackA, s.slackB));
      if (slackMiddle <= reject) {
        valid = false;
        break;
      }
      todo.push_back({s.a, middle, s.slackA, slackMiddle, s.depth + 1});
      todo.push_back({middle, s.b, slackMiddle, s.slackB, s.depth + 1});
    }
    si_->freeState(work);
  }
  valid ? valid_++ : invalid_++;
  return valid;
}

bool ContinuousMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                            std::pair<ob::State*, double>& lastValid) const {
  const double sweep = oracle_.sweepBound(s1, s2);
  const double tolerance = rejectionSlack();
  const double smallestStep = std::ldexp(1.0, -static_cast<int>(settings_.maxDepth));
  ob::State* work = si_->allocState();
  double t = 0.0;
  double slackT = stopped() ? 0.0 : slack(s1, sweep);
  bool valid = slackT > tolerance;
  // Conservative advancement: the robot at t keeps its slack for slack / sweep of the motion, so the
  // next state to measure is that far on; [t, next] is proved once the next state has any slack.
  while (valid && t < 1.0) {
    const double step = sweep > 0.0 ? slackT / sweep : 1.0;
    if (step < smallestStep || stopped()) {
      valid = false;
      break;
    }
    const double next = std::min(1.0, t + step);
    si_->getStateSpace()->interpolate(s1, s2, next, work);
    const double slackNext = slack(work, (1.0 - next) * sweep);
    if (slackNext <= tolerance) {
      valid = false;
      break;
    }
    t = next;
    slackT = slackNext;
  }
  if (!valid) {
    lastValid.second = t;
    if (lastValid.first != nullptr) si_->getStateSpace()->interpolate(s1, s2, t, lastValid.first);
  }
  si_->freeState(work);
  valid ? valid_++ : invalid_++;
  return valid;
}

}  // namespace rmpd
