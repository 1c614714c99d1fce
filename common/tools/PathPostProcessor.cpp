#include "common/tools/PathPostProcessor.h"

#include <ompl/geometric/PathSimplifier.h>

#include <stdexcept>
#include <utility>
#include <vector>

#include "common/core/CertifiedMotions.h"
#include "common/core/CountingValidityChecker.h"
#include "common/planners/PathCertifier.h"
#include "common/tools/CornerRelaxer.h"
#include "common/tools/EndpointShortcutter.h"
#include "common/tools/PathValidityLedger.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace rmpd {

namespace {

/** OMPL's PathSimplifier with its RNG seeded by us (the member is protected; nothing else changes). */
class SeededPathSimplifier : public og::PathSimplifier {
 public:
  SeededPathSimplifier(const ob::SpaceInformationPtr& si, std::uint64_t seed) : og::PathSimplifier(si) {
    rng_.setLocalSeed(static_cast<std::uint_fast32_t>(seed ^ (seed >> 32)));
  }
};

// OMPL's simplify() repeats each shortcutting operator at most 5 times while it improves the path;
// we keep that bound per operator and per round.
constexpr unsigned kRepeats = 5;
constexpr unsigned kMaxRounds = 5;
// The ends are reconnected once per post-processing (EndpointShortcutter), bisecting the path 4 times
// an end: each try is a long motion, the costliest kind to prove or reject.
constexpr unsigned kEndBisections = 4;
// The corners are relaxed once, after shortcutting: a corner pushed out of the obstacles to 1 % of the
// robot's size, then 4 bisections of the way back, to a 16th of the push; the whole path's corner also
// from 4 of its vertices when the push from its line fails.
constexpr double kCornerPushClearance = 0.01;
constexpr unsigned kCornerBisections = 4;
constexpr unsigned kCornerVertexSeeds = 4;

/** The robot's size in the scene's workspace units: the scene's own when it has distance queries,
 * else the space's extent (a point robot's space is its workspace). */
double workspaceLengthScale(const ob::SpaceInformation& si) {
  const auto* checker = dynamic_cast<const CountingValidityChecker*>(si.getStateValidityChecker().get());
  if (checker != nullptr)
    if (const ClearanceOracle* oracle = checker->scene()->clearanceOracle()) return oracle->lengthScale();
  return si.getMaximumExtent();
}

// smoothBSpline() as OMPL's simplify() calls it: 3 subdivide-and-average steps, stopping when no
// state moves by more than 1% of the path length.
constexpr unsigned kSmoothingSteps = 3;
constexpr double kSmoothingMinChangeFraction = 0.01;

}  // namespace

PathPostProcessor::PathPostProcessor(ob::SpaceInformationPtr si, std::uint64_t seed)
    : si_(std::move(si)), seed_(seed) {
  if (!si_) throw std::invalid_argument("PathPostProcessor: no space information");
}

bool PathPostProcessor::isValid(const og::PathGeometric& path) const {
  const std::size_t n = path.getStateCount();
  if (n == 0) return false;
  // PathGeometric::check() validates the first state and then trusts the motion validator for the
  // others; check every state explicitly too, so that a motion validator that does not test its end
  // state cannot let one through.
  for (std::size_t i = 0; i < n; ++i)
    if (!si_->satisfiesBounds(path.getState(i)) || !si_->isValid(path.getState(i))) return false;
  for (std::size_t i = 0; i + 1 < n; ++i)
    if (!si_->checkMotion(path.getState(i), path.getState(i + 1))) return false;
  return path.check();
}

namespace {

/** Runs `op` on `path` and keeps its result only when `ledger` finds it valid: an operator whose
 * result clips an obstacle loses only its own gain. True when the path changed and was kept. */
template <typename Operator>
bool applyChecked(og::PathGeometric& path, PathValidityLedger& ledger, Operator&& op) {
  og::PathGeometric before(path);
  if (!op(path)) return false;
  if (ledger.check(path)) return true;
  path = before;
  return false;
}

}  // namespace

PathPostProcessor::Result PathPostProcessor::certifyInScope(const og::PathGeometric& raw,
                                                            const ScopedCertifiedMotions& proof,
                                                            const ob::PlannerTerminationCondition& ptc) const {
  if (raw.getSpaceInformation() != si_)
    throw std::invalid_argument("PathPostProcessor: the path belongs to another SpaceInformation");
  Result result{raw, "raw", {}, false, proof.certifying(), 0};
  const auto fail = [&](const char* stage, const char* message) {
    result.stage = stage;
    result.message = message;
    return result;
  };
  // Nothing to improve from an invalid path: shortcutting keeps invalid segments, smoothing may hide
  // them.
  bool statesValid = raw.getStateCount() > 0;
  for (std::size_t i = 0; i < raw.getStateCount() && statesValid; ++i)
    statesValid = si_->satisfiesBounds(raw.getState(i)) && si_->isValid(raw.getState(i));
  if (!statesValid) return fail(kInvalidStage, "the planner's path failed the validity check");
  if (proof.replaced()) {
    // The motions are proved now; one that cannot be is replaced by a detour, unless the planner's
    // own check at the planning resolution rejects it too (then the path was never valid).
    PathCertifier certifier(si_);
    const PathCertifier::Outcome outcome = certifier.certify(result.path, ptc, proof.replaced().get());
    result.detourRounds = certifier.detourRounds();
    switch (outcome) {
      case PathCertifier::Outcome::PROVED:
        break;
      case PathCertifier::Outcome::INVALID:
        result.path = raw;
        return fail(kInvalidStage, "the planner's path failed the validity check");
      case PathCertifier::Outcome::UNPROVED:
        return fail(kUnprovedStage, "a motion of the planner's path could not be proved free");
      case PathCertifier::Outcome::STOPPED:
        return fail(kStoppedStage, "the time ran out while the path was being proved free");
    }
    result.repairs = certifier.repairs();
  } else {
    // Exact (bitmaps) or sampled (scenes without distance queries): the installed validator decides.
    for (std::size_t i = 0; i + 1 < raw.getStateCount(); ++i)
      if (!si_->checkMotion(raw.getState(i), raw.getState(i + 1)))
        return fail(kInvalidStage, "the planner's path failed the validity check");
  }
  result.valid = true;
  return result;
}

PathPostProcessor::Result PathPostProcessor::certify(const og::PathGeometric& raw,
                                                     const ob::PlannerTerminationCondition& ptc) const {
  ScopedCertifiedMotions proof(si_);
  proof.stopProvingWhen(ptc);
  return certifyInScope(raw, proof, ptc);
}

PathPostProcessor::Result PathPostProcessor::process(const og::PathGeometric& raw,
                                                     const ob::PlannerTerminationCondition& ptc,
                                                     const StageObserver& onStage) const {
  const auto report = [&onStage](const std::string& stage, const og::PathGeometric& path) {
    if (onStage) onStage(stage, path);
  };
  // Everything below proves motions, and remembers each motion's outcome: an operator's accepted
  // motions are then free to re-check.
  ScopedCertifiedMotions proof(si_, /*remember=*/true);
  // No motion is worth proving past the budget: the raw path's proof then fails anyway, and one
  // operator's call (a shortcut pass, a smoothing step) may try hundreds of motions.
  proof.stopProvingWhen(ptc);
  Result result = certifyInScope(raw, proof, ptc);
  if (result.valid) report(kProvedStage, result.path);
  if (!result.valid || ptc) return result;
  return improveInScope(std::move(result), proof, ptc, onStage);
}

PathPostProcessor::Result PathPostProcessor::improve(const og::PathGeometric& proved,
                                                     const ob::PlannerTerminationCondition& ptc,
                                                     const StageObserver& onStage) const {
  if (proved.getSpaceInformation() != si_)
    throw std::invalid_argument("PathPostProcessor: the path belongs to another SpaceInformation");
  if (proved.getStateCount() == 0) throw std::invalid_argument("PathPostProcessor: an empty path to improve");
  ScopedCertifiedMotions proof(si_, /*remember=*/true);
  proof.stopProvingWhen(ptc);
  Result result{proved, kProvedStage, {}, true, proof.certifying(), 0};
  if (ptc) return result;
  return improveInScope(std::move(result), proof, ptc, onStage);
}

PathPostProcessor::Result PathPostProcessor::improveInScope(Result result, ScopedCertifiedMotions& proof,
                                                            const ob::PlannerTerminationCondition& ptc,
                                                            const StageObserver& onStage) const {
  const auto report = [&onStage](const std::string& stage, const og::PathGeometric& path) {
    if (onStage) onStage(stage, path);
  };
  // Every new motion from here on is an operator's: one that grazes a wall is not worth proving.
  proof.rejectGrazingMotions();
  const og::PathGeometric certified(result.path);
  PathValidityLedger ledger(si_, proof.piecesOfValidMotionsAreValid());
  ledger.trust(certified);
  SeededPathSimplifier simplifier(si_, seed_);

  // Stage 1, iterative shortcutting: vertex reduction, collapsing of close vertices and shortcuts
  // between random points on the path, repeated while a round still improves the path, and once the
  // two ends reconnected further along it. Each operator's result is re-checked at once: the
  // operators check the motions they create, but shortcutPath() also splits the motions it cuts
  // into, and the pieces, checked at their own sample points, can clip a corner that the whole
  // motion's samples stepped over.
  og::PathGeometric shortcut(certified);
  const auto reduceVertices = [&](og::PathGeometric& p) { return simplifier.reduceVertices(p); };
  const auto collapseCloseVertices = [&](og::PathGeometric& p) { return simplifier.collapseCloseVertices(p); };
  const auto shortcutPath = [&](og::PathGeometric& p) { return simplifier.shortcutPath(p); };
  const EndpointShortcutter endpointShortcutter(si_, kEndBisections);
  const auto shortcutEnds = [&](og::PathGeometric& p) { return endpointShortcutter.shortcutEnds(p); };
  bool shortened = false;
  bool endsTried = false;
  for (unsigned round = 0; round < kMaxRounds && !ptc; ++round) {
    bool changed = false;
    for (unsigned i = 0; i < kRepeats && !ptc && applyChecked(shortcut, ledger, reduceVertices); ++i) changed = true;
    if (!ptc && applyChecked(shortcut, ledger, collapseCloseVertices)) changed = true;
    for (unsigned i = 0; i < kRepeats && !ptc && applyChecked(shortcut, ledger, shortcutPath); ++i) changed = true;
    // The ends last, once the other operators have nothing left to gain (or in the last round): a
    // reconnection costs a few long motions, and it gains most on a path already short elsewhere.
    if (!ptc && (!changed || round + 1 == kMaxRounds) && !endsTried) {
      endsTried = true;
      if (applyChecked(shortcut, ledger, shortcutEnds)) changed = true;
    }
    if (!changed) break;
    shortened = true;
  }
  // Then the corners the shortcuts left, once (the whole path as one corner between its ends, then
  // each vertex between its neighbours), each moved to the near side of what blocks the straight
  // motion, or off one of the path's vertices. It is the only operator here that puts a vertex off
  // the path.
  const CornerRelaxer cornerRelaxer(si_, workspaceLengthScale(*si_), kCornerPushClearance, kCornerBisections,
                                    kCornerVertexSeeds);
  const auto relaxCorners = [&](og::PathGeometric& p) { return cornerRelaxer.relaxCorners(p); };
  if (!ptc && applyChecked(shortcut, ledger, relaxCorners)) shortened = true;
  if (shortened) {
    result.path = shortcut;
    result.stage = kShortcutStage;
    report(result.stage, result.path);
  }
  if (ptc) return result;

  // Stage 2, B-spline smoothing, one step at a time. A step subdivides the path and moves every other
  // state towards its neighbours' mid-point, checking the motions to the moved state but not those
  // around a state it leaves in place (those are pieces of checked motions, sampled at other points,
  // and can clip a corner the whole motion's samples stepped over). So each step's result is checked,
  // and a step that breaks validity is undone and ends the smoothing: the steps before it are kept
  // (checking only the whole result, one grazing piece used to discard all three steps).
  og::PathGeometric smoothed(shortcut);
  const double minChange = kSmoothingMinChangeFraction * smoothed.length();
  const auto smoothingStep = [&](og::PathGeometric& p) {
    const og::PathGeometric original(p);
    const std::size_t n = original.getStateCount();
    simplifier.smoothBSpline(p, 1, minChange);
    if (p.getStateCount() != 2 * n - 1) return false;  // too short to smooth: left untouched
    // The step subdivided (state k went to 2k, mid-points to the odd places) and moved some of the
    // original states. When none moved, it only subdivided: no gain, and its pieces would cost a check.
    for (std::size_t k = 1; k + 1 < n; ++k)
      if (!si_->equalStates(p.getState(2 * k), original.getState(k))) return true;
    p = original;
    return false;
  };
  bool smoothedAny = false;
  for (unsigned step = 0; step < kSmoothingSteps && !ptc && applyChecked(smoothed, ledger, smoothingStep); ++step)
    smoothedAny = true;
  if (smoothedAny) {
    result.path = smoothed;
    result.stage = kSmoothedStage;
    report(result.stage, result.path);
  }
  return result;
}

}  // namespace rmpd
