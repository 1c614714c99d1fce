#include "tests/benchmarks/BenchmarkRunner.h"

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "common/core/CountingValidityChecker.h"
#include "common/core/SeededStateSampler.h"
#include "common/planners/PlannerParameters.h"
#include "common/planners/PlannerRegistry.h"
#include "common/planners/SeedablePlanner.h"
#include "common/tools/ParallelPlanner.h"
#include "common/tools/PathClearance.h"
#include "common/tools/PathMetrics.h"
#include "common/tools/PathPostProcessor.h"
#include "common/tools/PlanUntilProved.h"
#include "tests/benchmarks/BenchOptions.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace rmpd::bench {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();

/** The checks that proving `path` (OMPL matrix format) free costs on a fresh SpaceInformation: no
 * certificates, no remembered motions. */
std::uint64_t checksToProve(const Problem& problem, double margin, const std::vector<std::vector<double>>& path) {
  const auto si = problem.makeSpaceInformation(0, margin);
  og::PathGeometric states(si);
  for (const auto& values : path) states.append(problem.toState(si, values).get());
  const PathPostProcessor prover(si, 0);
  prover.certify(states, ob::plannerNonTerminatingCondition());
  return collisionChecks(*si);
}

}  // namespace

BenchmarkRunner::BenchmarkRunner(ProblemPtr problem, Settings settings)
    : problem_(std::move(problem)), settings_(std::move(settings)) {
  if (!problem_) throw std::invalid_argument("benchmark: no problem");
  queries_ = problem_->benchmarkQueries();
  if (queries_.empty())
    throw std::invalid_argument("problem '" + problem_->name() + "' has no default start and goal to benchmark");
  const auto si = problem_->makeSpaceInformation(settings_.seed);
  for (const Query& query : queries_)
    if (query.goalPose) problem_->makeProblemDefinition(si, query);
  if (!(settings_.timeLimit > 0.0)) throw std::invalid_argument("benchmark: the time limit must be positive");
  if (settings_.instances == 0) throw std::invalid_argument("benchmark: crmpd-par needs at least one instance");
}

void BenchmarkRunner::checkPlannerName(const std::string& name) const {
  if (name == kParallelPlannerName || name == kOmplAppRrtConnectName || isKnownPlanner(name)) return;
  std::string known;
  for (const auto& planner : plannerNames()) known += planner + ", ";
  throw std::invalid_argument("unknown planner '" + name + "' (known: " + known + kParallelPlannerName + ", " +
                              kOmplAppRrtConnectName + ")");
}

void BenchmarkRunner::checkPlannerParameters(const std::string& name) const {
  checkPlannerName(name);
  const std::string unsupported = unsupportedSpace(name, *problem_->makeStateSpace());
  if (!unsupported.empty()) throw std::invalid_argument(unsupported + " (problem '" + problem_->name() + "')");
  if (paramsOf(name).empty()) return;
  if (name == kOmplAppRrtConnectName)
    throw std::invalid_argument(std::string(kOmplAppRrtConnectName) + " runs as OMPL.app does and takes no parameters");
  const std::string instanceName = name == kParallelPlannerName ? defaultPlannerName() : name;
  auto planner = allocatePlanner(instanceName, problem_->makeSpaceInformation(settings_.seed));
  setPlannerParameters(*planner, name, paramsOf(name));
}

const std::map<std::string, std::string>& BenchmarkRunner::paramsOf(const std::string& name) const {
  static const std::map<std::string, std::string> none;
  const auto it = settings_.plannerParams.find(name);
  return it == settings_.plannerParams.end() ? none : it->second;
}

bool BenchmarkRunner::optimizesUntilLimit(const std::string& name) const {
  const auto& list = settings_.optimizeUntilLimit;
  return std::find(list.begin(), list.end(), name) != list.end();
}

std::map<std::string, std::string> BenchmarkRunner::plannerSettings(const std::string& name) const {
  std::map<std::string, std::string> settings;
  if (name == kOmplAppRrtConnectName) {
    og::RRTConnect planner(problem_->makeSpaceInformation(settings_.seed));
    planner.params().getParams(settings);
    settings["motion_validator"] = "ompl::base::DiscreteMotionValidator";
    settings["post_processing"] = "ompl::geometric::SimpleSetup::simplifySolution()";
    return settings;
  }
  if (name == kParallelPlannerName) {
    settings["planner"] = defaultPlannerName();
    settings["instances"] = std::to_string(settings_.instances);
    settings["objective"] = "length";
    for (const auto& [key, value] : paramsOf(name)) settings[key] = value;
    return settings;
  }
  auto planner = allocatePlanner(name, problem_->makeSpaceInformation(settings_.seed));
  setPlannerParameters(*planner, name, paramsOf(name));
  planner->params().getParams(settings);
  settings["optimize_until_limit"] = std::to_string(static_cast<int>(optimizesUntilLimit(name)));
  return settings;
}

RunRecord BenchmarkRunner::run(const std::string& name, unsigned runIndex, std::size_t queryIndex) const {
  checkPlannerName(name);
  if (queryIndex >= queries_.size())
    throw std::invalid_argument("benchmark: query " + std::to_string(queryIndex + 1) + " of " +
                                std::to_string(queries_.size()));
  const Query& query = queries_[queryIndex];
  const std::uint64_t seed =
      SeededSamplerAllocator::deriveSeed(settings_.seed, runIndex + (static_cast<std::uint64_t>(queryIndex) << 32));
  RunRecord record = name == kParallelPlannerName     ? runParallel(query, seed)
                     : name == kOmplAppRrtConnectName ? runOmplApp(query, seed)
                                                      : runPlanner(name, query, seed);
  record.query = queryIndex;
  // The paper's protocol: an unsolved run is a failure at the time limit.
  if (!record.solved) record.time = settings_.timeLimit;
  return record;
}

RunRecord BenchmarkRunner::runPlanner(const std::string& name, const Query& query, std::uint64_t seed) const {
  RunRecord record;
  auto si = problem_->makeSpaceInformation(seed, settings_.margin);
  auto pdef = problem_->makeProblemDefinition(si, query);

  // Path length for everyone. A threshold nothing beats keeps an optimising planner improving until
  // the limit; an infinite threshold makes its first exact solution good enough (PRM would otherwise
  // keep densifying its roadmap for the whole limit).
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  objective->setCostThreshold(optimizesUntilLimit(name) ? ob::Cost(0.0) : objective->infiniteCost());
  pdef->setOptimizationObjective(objective);

  auto planner = allocatePlanner(name, si);
  setPlannerParameters(*planner, name, paramsOf(name));
  if (auto* seedable = dynamic_cast<SeedablePlanner*>(planner.get())) seedable->setLocalSeed(seed);
  planner->setProblemDefinition(pdef);

  const auto start = Clock::now();
  // Planners that report improvements (RRT*) tell us when the first one came; for the others the
  // first solution is the one they return.
  std::optional<double> firstSolution;
  pdef->setIntermediateSolutionCallback([&](const ob::Planner*, const std::vector<const ob::State*>&, const ob::Cost) {
    if (!firstSolution) firstSolution = secondsSince(start);
  });

  // A path post-processing cannot prove is planned anew (planUntilProved()); the run's first solution
  // is then the path that was proved, and its time includes the attempts before it.
  const ob::PlannerTerminationCondition ptc = ob::timedPlannerTerminationCondition(settings_.timeLimit);
  const PathPostProcessor postProcessor(si, seed);
  std::uint64_t planningChecks = 0;
  ProvedPlan plan;
  try {
    planner->setup();
    plan = planUntilProved(*planner, *pdef, ptc, [&](const og::PathGeometric& raw) {
      record.planningTime = secondsSince(start);
      record.rawLength = pathLength(raw);
      planningChecks = collisionChecks(*si);
      const auto postStart = Clock::now();
      auto processed = postProcessor.process(raw, ob::plannerNonTerminatingCondition());
      record.postProcessingTime = secondsSince(postStart);
      record.repairs += processed.repairs;
      record.detourRounds += processed.detourRounds;
      if (!processed.valid) firstSolution.reset();
      if (processed.stage == PathPostProcessor::kUnprovedStage)
        record.unprovedPaths.push_back(problem_->toValues(raw));
      return processed;
    });
  } catch (const std::exception& e) {
    plan.status = ob::PlannerStatus::CRASH;
    record.status = std::string("crash: ") + e.what();
  }
  record.replans = plan.replans;
  record.collisionChecks = collisionChecks(*si);
  record.statusCode = static_cast<int>(ob::PlannerStatus::StatusType(plan.status));
  if (record.status.empty()) record.status = plan.status.asString();
  if (!plan.processed) {
    record.solved = false;
    record.planningTime = secondsSince(start);
    record.rawLength = record.length = record.qsmt = record.postProcessingTime = record.clearance = kUnknown;
    record.firstSolutionTime = kUnknown;
    return record;
  }
  const PathPostProcessor::Result& processed = *plan.processed;
  record.firstSolutionTime = firstSolution.value_or(record.planningTime);
  record.postProcessingChecks = record.collisionChecks - planningChecks;
  if (!processed.valid) {
    // The planner's path failed the check, or could not be proved and the time left found no other:
    // not a solution, whatever the planner said.
    record.solved = false;
    record.status = "invalid path returned: " + processed.message;
    record.length = record.qsmt = record.clearance = kUnknown;
    return record;
  }
  record.solved = true;
  record.time = record.firstSolutionTime + record.postProcessingTime;
  record.postProcessingStage = processed.stage;
  recordPath(record, processed.path);
  return record;
}

void BenchmarkRunner::recordPath(RunRecord& record, const og::PathGeometric& path) const {
  record.length = pathLength(path);
  record.qsmt = smoothnessQsmt(path);
  const auto clearance = pathClearance(path);
  record.clearance = clearance ? clearance->value : kUnknown;
  record.path = problem_->toValues(path);
  record.proofChecks = checksToProve(*problem_, settings_.margin, record.path);
}

RunRecord BenchmarkRunner::runOmplApp(const Query& query, std::uint64_t seed) const {
  RunRecord record;
  auto si = problem_->makeSpaceInformation(seed, settings_.margin);
  si->setMotionValidator(std::make_shared<ob::DiscreteMotionValidator>(si));
  si->setup();
  og::SimpleSetup setup(si);
  const auto pdef = problem_->makeProblemDefinition(si, query);
  setup.getProblemDefinition()->addStartState(pdef->getStartState(0));
  setup.setGoal(pdef->getGoal());
  auto planner = std::make_shared<og::RRTConnect>(si);
  // Its samplers are the SpaceInformation's, seeded from `seed`; the simplifier draws from OMPL's
  // global RNG, as in OMPL.app.
  setup.setPlanner(planner);

  const auto start = Clock::now();
  ob::PlannerStatus status;
  try {
    status = setup.solve(ob::timedPlannerTerminationCondition(settings_.timeLimit));
  } catch (const std::exception& e) {
    status = ob::PlannerStatus::CRASH;
    record.status = std::string("crash: ") + e.what();
  }
  record.planningTime = record.firstSolutionTime = secondsSince(start);
  record.statusCode = static_cast<int>(ob::PlannerStatus::StatusType(status));
  if (record.status.empty()) record.status = status.asString();
  record.solved = status == ob::PlannerStatus::EXACT_SOLUTION && setup.haveExactSolutionPath();
  const std::uint64_t planningChecks = collisionChecks(*si);
  if (!record.solved) {
    record.firstSolutionTime = record.rawLength = record.length = record.qsmt = record.postProcessingTime =
        record.clearance = kUnknown;
    record.collisionChecks = planningChecks;
    return record;
  }
  record.rawLength = pathLength(setup.getSolutionPath());
  const auto postStart = Clock::now();
  setup.simplifySolution();
  record.postProcessingTime = secondsSince(postStart);
  record.collisionChecks = collisionChecks(*si);
  record.postProcessingChecks = record.collisionChecks - planningChecks;
  // As an OMPL.app user receives it: solved, whether or not its motions clip an obstacle between
  // samples (the bench's independent re-check says which do).
  const og::PathGeometric& path = setup.getSolutionPath();
  record.time = record.firstSolutionTime + record.postProcessingTime;
  record.postProcessingStage = "simplifySolution";
  recordPath(record, path);
  return record;
}

RunRecord BenchmarkRunner::runParallel(const Query& query, std::uint64_t seed) const {
  PlanOptions options;
  options.planner = defaultPlannerName();
  options.instances = settings_.instances;
  options.timeLimit = settings_.timeLimit;
  options.objective = Objective::LENGTH;
  options.seed = seed;
  options.postProcess = true;
  options.clearanceMargin = settings_.margin;
  options.params = paramsOf(kParallelPlannerName);

  RunRecord record;
  PlanOutcome outcome;
  try {
    outcome = planParallel(*problem_, query, options);
    record.status = ob::PlannerStatus(outcome.status).asString();
    if (!outcome.message.empty()) record.status += ": " + outcome.message;
  } catch (const std::exception& e) {
    outcome.status = ob::PlannerStatus::CRASH;
    record.status = std::string("crash: ") + e.what();
  }
  record.statusCode = static_cast<int>(outcome.status);
  record.solved = outcome.status == ob::PlannerStatus::EXACT_SOLUTION && !outcome.path.empty();
  // planParallel() measures the whole call: every instance's planning and post-processing. That is
  // the best-of-N's time to its (best) post-processed solution; its parts are not reported.
  record.planningTime = outcome.planningTime;
  record.time = outcome.planningTime;
  record.firstSolutionTime = record.postProcessingTime = record.rawLength = kUnknown;
  record.collisionChecks = outcome.collisionChecks;
  record.postProcessingChecks = outcome.postProcessingChecks;
  for (const InstanceOutcome& instance : outcome.instanceOutcomes) record.replans += instance.replans;
  if (record.solved) {
    record.length = outcome.length;
    record.qsmt = outcome.qsmt;
    record.clearance = outcome.clearance.value_or(kUnknown);
    record.polished =
        outcome.instanceOutcomes[static_cast<std::size_t>(outcome.bestInstance)].polishedFrom >= 0;
    record.postProcessingStage = "best of " + std::to_string(outcome.instancesSolved) + "/" +
                                 std::to_string(outcome.instancesRun) + (record.polished ? ", polished" : "");
    record.path = outcome.path;
    record.proofChecks = checksToProve(*problem_, settings_.margin, record.path);
  } else {
    record.length = record.qsmt = record.clearance = kUnknown;
  }
  return record;
}

}  // namespace rmpd::bench
