#include "common/tools/ParallelPlanner.h"

#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/geometric/PathGeometric.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <functional>
#include <limits>
#include <stdexcept>
#include <system_error>
#include <thread>

#include "common/core/CountingValidityChecker.h"
#include "common/core/EndpointValidity.h"
#include "common/core/SeededStateSampler.h"
#include "common/planners/PlannerParameters.h"
#include "common/planners/PlannerRegistry.h"
#include "common/planners/SeedablePlanner.h"
#include "common/tools/InstanceRace.h"
#include "common/tools/PathClearance.h"
#include "common/tools/PathMetrics.h"
#include "common/tools/PathPostProcessor.h"
#include "common/tools/PlanEventStream.h"
#include "common/tools/PlanUntilProved.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace rmpd {

namespace {

using Clock = std::chrono::steady_clock;

// The budget is end to end. Planning may use this share of it; post-processing may use the rest plus
// whatever planning left unused. A planner that stops at its first solution (RRT-Connect, RMPD)
// leaves post-processing nearly all of it; an anytime planner (RRT*) plans for 80% and still has
// 20% for shortcutting and smoothing, which take milliseconds on a bitmap and well under that share
// on the mesh scenes at the default 5 s. Without post-processing planning gets the whole budget.
constexpr double kPlanningShare = 0.8;

// One thread per instance; beyond this the request is a mistake (the machine has a few cores).
constexpr unsigned kMaxInstances = 64;

// Each instance's seed s seeds its SpaceInformation, whose samplers draw the seeds deriveSeed(s, 0),
// deriveSeed(s, 1), ... in allocation order. The planner's own RNG and the post-processor's take
// indices far beyond any sampler count, so that no two streams coincide.
constexpr std::uint64_t kPlannerSeedIndex = 1ULL << 40;
constexpr std::uint64_t kPostProcessSeedIndex = (1ULL << 40) + 1;
// Polishing passes take the indices after it, one each (polishLeader()).
constexpr std::uint64_t kFirstPolishSeedIndex = (1ULL << 40) + 2;

// The stage a PlanEvent names for a leading path polished by another instance (polishLeader()).
constexpr const char* kPolishedStage = "polished";
// A polishing pass that gains less than this fraction of the leader's objective value is the last:
// the next would gain less still, and the answer waits for every instance's thread.
constexpr double kMinPolishGain = 0.01;
// A pass on a path already shortcut costs about half of the improvement that made it; it starts only
// when the grace left holds that much, since a pass cut short gains little and still holds the answer
// back (README: Twistycooler, where passes fit the grace, and Apartment, where they do not).
constexpr double kPassShareOfImprovement = 0.5;

struct Instance {
  ob::SpaceInformationPtr si;
  ob::ProblemDefinitionPtr pdef;
  ob::PlannerPtr planner;
  InstanceOutcome outcome;
  std::optional<og::PathGeometric> path;  ///< the post-processed path, when solved
};

double secondsSince(Clock::time_point begin) {
  return std::chrono::duration<double>(Clock::now() - begin).count();
}

std::string statusName(ob::PlannerStatus::StatusType status) {
  return ob::PlannerStatus(status).asString();
}

double objectiveValue(const InstanceOutcome& o, Objective objective) {
  return objective == Objective::SMOOTHNESS ? o.qsmt : o.length;
}

double objectiveValue(const og::PathGeometric& path, Objective objective) {
  return objective == Objective::SMOOTHNESS ? smoothnessQsmt(path) : pathLength(path);
}

/** Makes `processed`'s path the one the instance returns. */
void keepPath(Instance& instance, const Problem& problem, const PathPostProcessor::Result& processed) {
  InstanceOutcome& out = instance.outcome;
  out.stage = processed.stage;
  out.length = pathLength(processed.path);
  out.qsmt = smoothnessQsmt(processed.path);
  out.path = problem.toValues(processed.path);
  instance.path = processed.path;
}

/** The race's polish (PlanOptions::raceGrace): post-processes the leading path once more on this
 * instance's SpaceInformation, with a seed of its own each pass, and makes a better result this
 * instance's path and the race's leader; until `finishPtc` fires or a pass gains less than
 * kMinPolishGain (shortcuts are random, but a pass that found little on a path shortcut this often
 * rarely leaves much to find). */
void polishLeader(unsigned index, Instance& instance, const Problem& problem, const PlanOptions& options,
                  const ob::PlannerTerminationCondition& finishPtc, InstanceRace& race,
                  PlanEventStream& events) {
  for (std::uint64_t pass = 0; !finishPtc(); ++pass) {
    const std::optional<InstanceRace::Leader> leader = race.leader(instance.si);
    if (!leader || race.secondsLeft() < kPassShareOfImprovement * leader->improvementSeconds) return;
    const PathPostProcessor polisher(
        instance.si, SeededSamplerAllocator::deriveSeed(instance.outcome.seed, kFirstPolishSeedIndex + pass));
    const auto passBegin = Clock::now();
    const PathPostProcessor::Result polished = polisher.improve(leader->path, finishPtc);
    const double value = objectiveValue(polished.path, options.objective);
    if (!(value < leader->value)) return;
    keepPath(instance, problem, polished);
    instance.outcome.polishedFrom = static_cast<int>(leader->instance);
    race.finished(index, value, polished.path, secondsSince(passBegin));
    if (events.active())
      events.stageDone(index, kPolishedStage, instance.outcome.path, instance.outcome.length,
                       instance.outcome.qsmt, collisionChecks(*instance.si));
    if (value > (1.0 - kMinPolishGain) * leader->value) return;
  }
}

void runInstance(unsigned index, Instance& instance, const Problem& problem, const PlanOptions& options,
                 const std::string& name, const ob::PlannerTerminationCondition& planPtc,
                 const ob::PlannerTerminationCondition& finishPtc, InstanceRace& race,
                 PlanEventStream& events) {
  const auto begin = Clock::now();
  InstanceOutcome& out = instance.outcome;
  std::uint64_t planningChecks = 0;  // set once planning is over and post-processing starts
  // The length of this instance's shortcut path: smoothing, the stage after it, changes the length by
  // a percent or so, so once another instance has finished a shorter path this one cannot win, and
  // its core is better spent polishing that path for the rest of the grace. (Smoothing is what a q_smt
  // objective is decided by: there the grace runs its course; and with an infinite grace every instance
  // finishes, for results reproducible from the seed.)
  double shortcutLength = std::numeric_limits<double>::infinity();
  const bool byLength = options.objective == Objective::LENGTH && std::isfinite(options.raceGrace);
  const bool polishes = options.postProcess && options.instances > 1 && std::isfinite(options.raceGrace) &&
                        options.raceGrace > 0.0;
  const ob::PlannerTerminationCondition postPtc(
      [&] { return finishPtc() || (byLength && race.decided() && shortcutLength > race.best()); });
  Clock::time_point provedAt = begin;  // when the last raw path was proved: its improvement began
  const auto stageDone = [&](const std::string& stage, const og::PathGeometric& path) {
    if (stage == PathPostProcessor::kProvedStage) provedAt = Clock::now();
    if (stage == PathPostProcessor::kShortcutStage) shortcutLength = pathLength(path);
    if (events.active())
      events.stageDone(index, stage, problem.toValues(path), pathLength(path), smoothnessQsmt(path),
                       collisionChecks(*instance.si));
  };
  try {
    instance.planner->setup();
    const PathPostProcessor processor(instance.si,
                                      SeededSamplerAllocator::deriveSeed(out.seed, kPostProcessSeedIndex));
    const ProvedPlan plan =
        planUntilProved(*instance.planner, *instance.pdef, planPtc, [&](const og::PathGeometric& raw) {
          planningChecks = collisionChecks(*instance.si);
          events.firstSolution(index, planningChecks);
          const PathPostProcessor::Result processed = options.postProcess
                                                          ? processor.process(raw, postPtc, stageDone)
                                                          : processor.certify(raw, finishPtc);
          if (!options.postProcess && processed.valid)
            stageDone(PathPostProcessor::kProvedStage, processed.path);
          return processed;
        });
    out.status = plan.status;
    out.replans = plan.replans;
    if (plan.processed) {
      const PathPostProcessor::Result& processed = *plan.processed;
      out.stage = processed.stage;
      if (processed.valid) {
        out.solved = true;
        keepPath(instance, problem, processed);
        race.finished(index, objectiveValue(out, options.objective), processed.path, secondsSince(provedAt));
      } else {
        out.message = processed.message;
      }
    } else if (out.status == ob::PlannerStatus::EXACT_SOLUTION ||
               out.status == ob::PlannerStatus::APPROXIMATE_SOLUTION) {
      // An approximate solution does not reach the goal: not solved.
      out.message = "no exact solution";
    }
    if (polishes && race.decided()) {
      // A polish is post-processing too, also for an instance whose planner found no path.
      if (planningChecks == 0) planningChecks = collisionChecks(*instance.si);
      polishLeader(index, instance, problem, options, finishPtc, race, events);
    }
  } catch (const std::exception& e) {
    out.status = ob::PlannerStatus::CRASH;
    out.message = "planner '" + name + "' threw: " + e.what();
  } catch (...) {
    out.status = ob::PlannerStatus::CRASH;
    out.message = "planner '" + name + "' threw an unknown exception";
  }
  out.stoppedByRace = !out.solved && race.decided();
  out.collisionChecks = collisionChecks(*instance.si);
  if (instance.path)
    events.finished(index, out.collisionChecks);
  else
    events.failed(index,
                  !out.message.empty()  ? out.message
                  : out.stoppedByRace   ? "stopped by the race"
                                        : statusName(out.status),
                  out.collisionChecks);
  if (planningChecks > 0) out.postProcessingChecks = out.collisionChecks - planningChecks;
  out.time = secondsSince(begin);
}

/** The status of a run in which no instance solved and no cancel came: the most telling one. */
ob::PlannerStatus::StatusType failureStatus(const std::vector<Instance>& instances) {
  for (auto status : {ob::PlannerStatus::CRASH, ob::PlannerStatus::INVALID_START,
                      ob::PlannerStatus::INVALID_GOAL, ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE})
    for (const auto& instance : instances)
      if (instance.outcome.status == status) return status;
  return ob::PlannerStatus::TIMEOUT;
}

void checkOptions(const PlanOptions& options) {
  if (options.instances == 0 || options.instances > kMaxInstances)
    throw std::invalid_argument("instances must be in 1.." + std::to_string(kMaxInstances) + ", got " +
                                std::to_string(options.instances));
  if (!(options.raceGrace >= 0.0))
    throw std::invalid_argument("the race grace must be at least 0, got " + std::to_string(options.raceGrace));
  if (!(options.timeLimit > 0.0) || !std::isfinite(options.timeLimit))
    throw std::invalid_argument("time limit must be positive and finite, got " +
                                std::to_string(options.timeLimit));
}

/** Everything that can be rejected is built before any thread starts: the planner name, its
 * parameters and the query (toState() throws std::invalid_argument on a malformed one). */
std::vector<Instance> buildInstances(const Problem& problem, const Query& query, const PlanOptions& options,
                                     const std::string& name) {
  std::vector<Instance> instances(options.instances);
  for (unsigned i = 0; i < options.instances; ++i) {
    Instance& instance = instances[i];
    instance.outcome.seed = SeededSamplerAllocator::deriveSeed(options.seed, i);
    instance.si = problem.makeSpaceInformation(instance.outcome.seed, options.clearanceMargin);
    instance.pdef = problem.makeProblemDefinition(instance.si, query);
    instance.planner = allocatePlanner(name, instance.si);
    setPlannerParameters(*instance.planner, name, options.params);
    if (auto* seedable = dynamic_cast<SeedablePlanner*>(instance.planner.get()))
      seedable->setLocalSeed(SeededSamplerAllocator::deriveSeed(instance.outcome.seed, kPlannerSeedIndex));
    instance.planner->setProblemDefinition(instance.pdef);
  }
  return instances;
}

/** INVALID_START or INVALID_GOAL, saying why, when the query's start or goal is not usable
 * (EndpointValidity); checked once, on the first instance, so that every planner reports them the
 * same way. Nothing when both are usable. */
/** Why the goal of `pdef` cannot be planned to, empty when it can (or when it is not given by
 * states, and its planners judge it): a goal state, or every one of several (an arm's pose goal). */
std::string goalProblem(const ob::SpaceInformation& si, const ob::ProblemDefinition& pdef) {
  const auto usable = firstUsableGoalState(si, pdef);
  if (!usable || *usable != nullptr) return {};
  const ob::Goal* goal = pdef.getGoal().get();
  if (const auto* single = dynamic_cast<const ob::GoalState*>(goal)) return "goal " + endpointProblem(si, single->getState());
  const auto& several = *goal->as<ob::GoalStates>();
  if (several.getStateCount() == 0) return "the goal pose has no valid inverse kinematics solution";
  return "none of the goal pose's " + std::to_string(several.getStateCount()) +
         " inverse kinematics solutions is usable: the first " + endpointProblem(si, several.getState(0));
}

std::optional<PlanOutcome> endpointFailure(const Problem& problem, const Instance& first) {
  const ob::State* start = first.pdef->getStartState(0);
  PlanOutcome outcome;
  std::string problemText = endpointProblem(*first.si, start);
  if (!problemText.empty()) {
    outcome.status = ob::PlannerStatus::INVALID_START;
    outcome.message = "start " + problemText;
  } else if (!(problemText = goalProblem(*first.si, *first.pdef)).empty()) {
    outcome.status = ob::PlannerStatus::INVALID_GOAL;
    outcome.message = problemText;
  } else {
    return std::nullopt;
  }
  outcome.message += " (scene '" + problem.name() + "')";
  outcome.collisionChecks = collisionChecks(*first.si);
  return outcome;
}

/** Runs every instance on a thread of its own until the race ends (InstanceRace), the budget is
 * spent or `isCancelled` says so, and waits for all of them. */
void runRace(std::vector<Instance>& instances, const Problem& problem, const PlanOptions& options,
             const std::string& name, Clock::time_point begin, const std::function<bool()>& isCancelled) {
  const auto limit =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options.timeLimit));
  const auto finalDeadline = begin + limit;
  const auto planDeadline = options.postProcess
                                ? begin + std::chrono::duration_cast<Clock::duration>(limit * kPlanningShare)
                                : finalDeadline;
  InstanceRace race(begin, options.raceGrace);
  PlanEventStream events(options.observer, options.objective, options.instances, begin);
  std::vector<std::thread> threads;
  threads.reserve(instances.size());
  for (unsigned index = 0; index < instances.size(); ++index) {
    Instance& instance = instances[index];
    // One condition object per thread; they share only the atomics and the caller's cancel.
    ob::PlannerTerminationCondition planPtc(
        [&, planDeadline] { return isCancelled() || race.decided() || Clock::now() >= planDeadline; });
    ob::PlannerTerminationCondition finishPtc(
        [&, finalDeadline] { return isCancelled() || race.over() || Clock::now() >= finalDeadline; });
    try {
      threads.emplace_back([index, &instance, &problem, &options, &name, planPtc, finishPtc, &race, &events] {
        runInstance(index, instance, problem, options, name, planPtc, finishPtc, race, events);
      });
    } catch (const std::system_error& e) {
      instance.outcome.status = ob::PlannerStatus::CRASH;
      instance.outcome.message = std::string("could not start a thread: ") + e.what();
    }
  }
  for (auto& thread : threads) thread.join();
}

/** The best solved instance's path by the objective, or the most telling failure, with a message
 * that counts what the instances did. */
PlanOutcome summarise(const std::vector<Instance>& instances, const PlanOptions& options, const std::string& name,
                      bool cancelled) {
  PlanOutcome outcome;
  outcome.instancesRun = static_cast<unsigned>(instances.size());
  std::map<std::string, unsigned> statusCounts;
  for (std::size_t i = 0; i < instances.size(); ++i) {
    const InstanceOutcome& o = instances[i].outcome;
    outcome.collisionChecks += o.collisionChecks;
    outcome.postProcessingChecks += o.postProcessingChecks;
    const bool rejected = !o.solved && o.status == ob::PlannerStatus::EXACT_SOLUTION;
    ++statusCounts[o.solved          ? "solved"
                   : o.stoppedByRace ? "stopped by the race"
                   : rejected        ? "rejected path"
                                     : statusName(o.status)];
    if (!instances[i].path) continue;
    ++outcome.instancesSolved;
    // Ties go to the lowest index, so that the choice does not depend on thread timing.
    if (outcome.bestInstance < 0 ||
        objectiveValue(o, options.objective) <
            objectiveValue(instances[outcome.bestInstance].outcome, options.objective))
      outcome.bestInstance = static_cast<int>(i);
  }
  std::string summary;
  for (const auto& [status, count] : statusCounts)
    summary += (summary.empty() ? "" : ", ") + std::to_string(count) + " " + status;
  summary = name + " x" + std::to_string(instances.size()) + ": " + summary;
  unsigned replans = 0;
  unsigned polishers = 0;
  for (const auto& instance : instances) {
    replans += instance.outcome.replans;
    if (instance.outcome.polishedFrom >= 0) ++polishers;
  }
  if (replans > 0) summary += " (" + std::to_string(replans) + " unproved paths planned anew)";
  // Said apart from the statuses above, which count each instance once, by what its planner did.
  if (polishers > 0) summary += "; " + std::to_string(polishers) + " polished the leading path";

  if (outcome.bestInstance >= 0) {
    const InstanceOutcome& best = instances[outcome.bestInstance].outcome;
    outcome.status = ob::PlannerStatus::EXACT_SOLUTION;
    outcome.path = best.path;
    outcome.length = best.length;
    outcome.qsmt = best.qsmt;
    outcome.message =
        summary + "; best: instance " + std::to_string(outcome.bestInstance) + " (" + best.stage +
        (best.polishedFrom >= 0 ? ", polished from instance " + std::to_string(best.polishedFrom) : "") + ")";
    if (cancelled) outcome.message += "; cancelled after a solution was found";
  } else if (cancelled) {
    outcome.status = ob::PlannerStatus::ABORT;
    outcome.message = summary + "; cancelled";
  } else {
    outcome.status = failureStatus(instances);
    outcome.message = summary;
    // Say why: the first instance message of the reported status, else the first message at all.
    const InstanceOutcome* why = nullptr;
    for (const auto& instance : instances)
      if (!instance.outcome.message.empty() &&
          (!why || (instance.outcome.status == outcome.status && why->status != outcome.status)))
        why = &instance.outcome;
    if (why) outcome.message += "; " + why->message;
  }
  return outcome;
}

}  // namespace

PlanOutcome planParallel(const Problem& problem, const Query& query, const PlanOptions& options,
                         const ob::PlannerTerminationCondition& cancel) {
  const auto begin = Clock::now();
  checkOptions(options);
  const std::string name = options.planner.empty() ? defaultPlannerName() : options.planner;
  std::vector<Instance> instances = buildInstances(problem, query, options, name);
  if (auto failure = endpointFailure(problem, instances.front())) {
    failure->planningTime = secondsSince(begin);
    return *failure;
  }

  // Once seen, a cancel stays seen: the caller's condition need not be latching.
  std::atomic<bool> cancelled{false};
  const auto isCancelled = [&] {
    if (cancelled.load()) return true;
    if (!cancel()) return false;
    cancelled.store(true);
    return true;
  };
  runRace(instances, problem, options, name, begin, isCancelled);

  PlanOutcome outcome = summarise(instances, options, name, cancelled.load());
  outcome.planningTime = secondsSince(begin);
  // Measured once, for the path returned, after the planning time: the race is over, so it costs no
  // instance its time, and the instances' threads are free to share it.
  if (outcome.bestInstance >= 0)
    if (const auto clearance = pathClearance(*instances[outcome.bestInstance].path, std::nullopt,
                                             kPathClearanceMaxQueries, options.instances))
      outcome.clearance = clearance->value;
  for (auto& instance : instances) outcome.instanceOutcomes.push_back(std::move(instance.outcome));
  return outcome;
}

}  // namespace rmpd
