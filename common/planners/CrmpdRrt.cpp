#include "common/planners/CrmpdRrt.h"

#include <ompl/base/PlannerData.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/tools/config/SelfConfig.h>

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "common/planners/SingleQueryEndpoints.h"

namespace rmpd {

namespace ob = ompl::base;

CrmpdRrt::CrmpdRrt(const ob::SpaceInformationPtr& si) : ob::Planner(si, "crmpd-rrt") {
  specs_.recognizedGoal = ob::GOAL_SAMPLEABLE_REGION;
  specs_.approximateSolutions = false;
  specs_.directed = true;
  declareParam<double>("range", this, &CrmpdRrt::setRange, &CrmpdRrt::getRange, "0.:1.:10000.");
  declareParam<unsigned>("attempt_waypoints", this, &CrmpdRrt::setAttemptWaypoints, &CrmpdRrt::getAttemptWaypoints,
                         "3:1:100000");
  declareParam<double>("root_attempts", this, &CrmpdRrt::setRootAttempts, &CrmpdRrt::getRootAttempts, "0.:0.05:1.");
  declareParam<double>("extend_range", this, &CrmpdRrt::setExtendRange, &CrmpdRrt::getExtendRange, "0.:0.05:1.");
  declareParam<double>("tree_attempts", this, &CrmpdRrt::setTreeAttempts, &CrmpdRrt::getTreeAttempts, "0.:0.05:1.");
  declareParam<unsigned>("rrt_iterations", this, &CrmpdRrt::setRrtIterations, &CrmpdRrt::getRrtIterations,
                         "0:10:100000");
  declareParam<double>("rrt_time_share", this, &CrmpdRrt::setRrtTimeShare, &CrmpdRrt::getRrtTimeShare, "0.:0.25:10.");
  declareParam<unsigned>("goal_roots", this, &CrmpdRrt::setGoalRoots, &CrmpdRrt::getGoalRoots, "0:1:1000");
  declareParam<unsigned>("alternatives", this, &CrmpdRrt::setAlternatives, &CrmpdRrt::getAlternatives, "1:1:100");
  declareParam<unsigned>("k", this, &CrmpdRrt::setK, &CrmpdRrt::getK, "1:1:1000");
  declareParam<double>("lambda", this, &CrmpdRrt::setLambda, &CrmpdRrt::getLambda, "0.:0.1:100.");
  declareParam<double>("h", this, &CrmpdRrt::setH, &CrmpdRrt::getH, "0.:0.5:1000.");
  declareParam<double>("sigma_fraction", this, &CrmpdRrt::setSigmaFraction, &CrmpdRrt::getSigmaFraction,
                       "0.01:0.01:2.");
  declareParam<unsigned>("max_iterations", this, &CrmpdRrt::setMaxIterations, &CrmpdRrt::getMaxIterations,
                         "1:1:100000");
  declareParam<unsigned>("validation_budget", this, &CrmpdRrt::setValidationBudget, &CrmpdRrt::getValidationBudget,
                         "0:1:10000");
  declareParam<double>("rotation_sigma", this, &CrmpdRrt::setRotationSigma, &CrmpdRrt::getRotationSigma,
                       "-1.:0.1:3.2");
  addPlannerProgressProperty("rounds INTEGER", [this] { return std::to_string(rounds_); });
  addPlannerProgressProperty("rrt iterations INTEGER", [this] { return std::to_string(rrtIterationsDone_); });
  addPlannerProgressProperty("cost evaluations INTEGER", [this] {
    return std::to_string(midpointSampler_ ? midpointSampler_->cost().evaluations() : 0);
  });
  addPlannerProgressProperty("tree states INTEGER", [this] {
    return std::to_string((startTree_ ? startTree_->size() : 0) + (goalTree_ ? goalTree_->size() : 0));
  });
}

CrmpdRrt::~CrmpdRrt() {
  freeTrees();
  if (work_ != nullptr) si_->freeState(work_);
  if (work2_ != nullptr) si_->freeState(work2_);
}

void CrmpdRrt::setTreeAttempts(double v) {
  if (!(v >= 0.0 && v <= 1.0)) throw std::invalid_argument("crmpd-rrt: tree_attempts must be in [0, 1]");
  treeAttempts_ = v;
}

void CrmpdRrt::setRootAttempts(double v) {
  if (!(v >= 0.0 && v <= 1.0)) throw std::invalid_argument("crmpd-rrt: root_attempts must be in [0, 1]");
  rootAttempts_ = v;
}

void CrmpdRrt::setK(unsigned v) {
  if (v == 0) throw std::invalid_argument("crmpd-rrt: k must be at least 1");
  k_ = v;
}

void CrmpdRrt::setSigmaFraction(double v) {
  if (!(v > 0.0)) throw std::invalid_argument("crmpd-rrt: sigma_fraction must be positive");
  sigmaFraction_ = v;
}

void CrmpdRrt::setLocalSeed(std::uint64_t seed) {
  rng_.setLocalSeed(static_cast<std::uint_fast32_t>(seed ^ (seed >> 32)));
}

void CrmpdRrt::setup() {
  ob::Planner::setup();
  ompl::tools::SelfConfig sc(si_, getName());
  sc.configurePlannerRange(range_);
  auto distance = [this](const Motion* a, const Motion* b) { return si_->distance(a->state, b->state); };
  if (!startTree_) startTree_.reset(ompl::tools::SelfConfig::getDefaultNearestNeighbors<Motion*>(this));
  if (!goalTree_) goalTree_.reset(ompl::tools::SelfConfig::getDefaultNearestNeighbors<Motion*>(this));
  startTree_->setDistanceFunction(distance);
  goalTree_->setDistanceFunction(distance);
  if (!gaussian_) gaussian_ = std::make_unique<LocalGaussianSampler>(si_);
  if (!sampler_) sampler_ = si_->allocStateSampler();
  if (work_ == nullptr) work_ = si_->allocState();
  if (work2_ == nullptr) work2_ = si_->allocState();
}

void CrmpdRrt::freeTrees() {
  for (auto* tree : {&startTree_, &goalTree_}) {
    if (!*tree) continue;
    std::vector<Motion*> motions;
    (*tree)->list(motions);
    for (auto* m : motions) {
      si_->freeState(m->state);
      delete m;
    }
    (*tree)->clear();
  }
  solution_.clear();
}

void CrmpdRrt::clear() {
  ob::Planner::clear();
  freeTrees();
  rounds_ = 0;
  rrtIterationsDone_ = 0;
}

CostAwareFreeStateSampler::Settings CrmpdRrt::defaultSamplerSettings(const ob::SpaceInformationPtr& si) {
  return CrmpdRrt(si).samplerSettings();
}

CostAwareFreeStateSampler::Settings CrmpdRrt::samplerSettings() const {
  CostAwareFreeStateSampler::Settings s;
  s.lambda = lambda_;
  s.h = h_;
  s.k = k_;
  s.sigmaFraction = sigmaFraction_;
  s.maxIterations = maxIterations_;
  s.update = MidpointUpdate::AUTO;
  s.scaling = CostScaling::SEGMENT;
  s.greedyInit = true;
  s.keepBest = true;
  s.validationBudget = validationBudget_;
  if (rotationSigma_ >= 0.0) {
    const double extent = si_->getMaximumExtent();
    const double sigmaR = rotationSigma_;
    s.rotationSigma = [sigmaR, extent](double d) { return sigmaR * std::min(1.0, 4.0 * d / extent); };
  }
  return s;
}

CrmpdRrt::Motion* CrmpdRrt::addMotion(Tree& tree, const ob::State* state, Motion* parent, bool startTree) {
  auto* m = new Motion;
  m->state = si_->cloneState(state);
  m->parent = parent;
  m->startTree = startTree;
  tree->add(m);
  return m;
}

CrmpdRrt::Motion* CrmpdRrt::addChain(Tree& tree, Motion* from, const std::vector<const ob::State*>& chain,
                                     bool startTree) {
  Motion* last = from;
  for (std::size_t i = 1; i < chain.size(); ++i) last = addMotion(tree, chain[i], last, startTree);
  return last;
}

void CrmpdRrt::reportSolution(Motion* s, Motion* g, const std::vector<const ob::State*>& bridge) {
  auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
  std::vector<const ob::State*> head;
  for (Motion* m = s; m != nullptr; m = m->parent) head.push_back(m->state);
  for (auto it = head.rbegin(); it != head.rend(); ++it) path->append(*it);
  for (std::size_t i = 1; i + 1 < bridge.size(); ++i) path->append(bridge[i]);
  // RRT-Connect's connection ends in two copies of one state, one in each tree.
  Motion* tail = g;
  if (bridge.size() <= 2 && si_->equalStates(s->state, g->state)) tail = g->parent;
  for (Motion* m = tail; m != nullptr; m = m->parent) path->append(m->state);
  solution_ = {s, g};
  pdef_->addSolutionPath(path, false, 0.0, getName());
}

CrmpdRrt::Grow CrmpdRrt::extend(Tree& tree, bool startTree, const ob::State* target, Motion*& added) {
  Motion* near = nearestTo(tree, target);
  const double d = si_->distance(near->state, target);
  if (d < 1e-12) {
    added = near;
    return Grow::REACHED;
  }
  const ob::State* destination = target;
  if (d > range_) {
    si_->getStateSpace()->interpolate(near->state, target, range_ / d, work2_);
    destination = work2_;
  }
  // DiscreteMotionValidator checks the destination state first.
  if (!si_->checkMotion(near->state, destination)) return Grow::TRAPPED;
  added = addMotion(tree, destination, near, startTree);
  return destination == target ? Grow::REACHED : Grow::ADVANCED;
}

bool CrmpdRrt::rrtConnectIteration(bool growStart) {
  ++rrtIterationsDone_;
  Tree& grow = growStart ? startTree_ : goalTree_;
  Tree& other = growStart ? goalTree_ : startTree_;
  sampler_->sampleUniform(work_);
  Motion* added = nullptr;
  if (extend(grow, growStart, work_, added) == Grow::TRAPPED) return false;
  Motion* last = nullptr;
  Grow g = Grow::ADVANCED;
  while (g == Grow::ADVANCED) g = extend(other, !growStart, added->state, last);
  if (g != Grow::REACHED) return false;
  if (growStart)
    reportSolution(added, last, {added->state, last->state});
  else
    reportSolution(last, added, {last->state, added->state});
  return true;
}

bool CrmpdRrt::attempt(Motion* from, Motion* to, const ob::PlannerTerminationCondition& ptc) {
  const auto outcome = local_->plan(from->state, to->state, ptc);
  if (outcome == MidpointDisplacement::Outcome::CONNECTED) {
    // The path copies the states; the local planner keeps its own.
    std::vector<const ob::State*> bridge = local_->path();
    if (!from->startTree) std::reverse(bridge.begin(), bridge.end());
    if (from->startTree)
      reportSolution(from, to, bridge);
    else
      reportSolution(to, from, bridge);
    return true;
  }
  if (outcome == MidpointDisplacement::Outcome::FAILED)
    addChain(from->startTree ? startTree_ : goalTree_, from, local_->bestPrefix(), from->startTree);
  return false;
}

CrmpdRrt::Motion* CrmpdRrt::attemptExtend(Tree& tree, bool startTree, const ob::State* target, bool& reached,
                                           const ob::PlannerTerminationCondition& ptc) {
  Motion* from = nearestTo(tree, target);
  const auto outcome = local_->plan(from->state, target, ptc);
  reached = outcome == MidpointDisplacement::Outcome::CONNECTED;
  if (outcome == MidpointDisplacement::Outcome::STOPPED) return nullptr;
  return addChain(tree, from, reached ? local_->path() : local_->bestPrefix(), startTree);
}

CrmpdRrt::Motion* CrmpdRrt::nearestTo(const Tree& tree, const ob::State* state) const {
  Motion probe;
  probe.state = const_cast<ob::State*>(state);  // a key for the look-up only; never written through
  return tree->nearest(&probe);
}

bool CrmpdRrt::cRmpdAttempt(std::uint64_t round, bool fromStart, Motion* startRoot,
                            const std::vector<Motion*>& goalRoots, const ob::PlannerTerminationCondition& ptc) {
  const double kind = round == 0 ? 0.0 : rng_.uniform01();
  if (kind < rootAttempts_) {
    Motion* goalRoot = goalRoots.front();
    if (round != 0 && goalRoots.size() > 1)
      goalRoot = goalRoots[rng_.uniformInt(0, static_cast<int>(goalRoots.size()) - 1)];
    return attempt(fromStart ? startRoot : goalRoot, fromStart ? goalRoot : startRoot, ptc);
  }
  Tree& fromTree = fromStart ? startTree_ : goalTree_;
  Tree& toTree = fromStart ? goalTree_ : startTree_;
  sampler_->sampleUniform(work_);
  if (kind < rootAttempts_ + treeAttempts_) {
    Motion* from = nearestTo(fromTree, work_);
    return attempt(from, nearestTo(toTree, from->state), ptc);
  }
  if (extendRange_ > 0.0) {
    // Steer the target to within extend_range (a fraction of the maximum extent) of the tree.
    const Motion* near = nearestTo(fromTree, work_);
    const double d = si_->distance(near->state, work_);
    const double limit = extendRange_ * si_->getMaximumExtent();
    if (d > limit) {
      si_->getStateSpace()->interpolate(near->state, work_, limit / d, work2_);
      si_->copyState(work_, work2_);
    }
  }
  if (!si_->isValid(work_)) return false;
  bool reached = false;
  Motion* end = attemptExtend(fromTree, fromStart, work_, reached, ptc);
  return reached && attempt(end, nearestTo(toTree, end->state), ptc);
}

bool CrmpdRrt::rrtConnectLayer(std::chrono::steady_clock::duration attemptTime, bool& growStart,
                               const ob::PlannerTerminationCondition& ptc) {
  const auto layerStart = std::chrono::steady_clock::now();
  const auto share = std::chrono::duration_cast<std::chrono::steady_clock::duration>(rrtTimeShare_ * attemptTime);
  for (unsigned i = 0; !ptc() && (i < rrtIterations_ || std::chrono::steady_clock::now() - layerStart < share); ++i) {
    if (rrtConnectIteration(growStart)) return true;
    growStart = !growStart;
  }
  return false;
}

ob::PlannerStatus CrmpdRrt::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  // Each solve() starts afresh: trees of an earlier query are of no use to this single-query planner.
  freeTrees();
  local_.reset();
  midpointSampler_ = std::make_unique<CostAwareFreeStateSampler>(si_, *gaussian_, samplerSettings());
  local_ = std::make_unique<MidpointDisplacement>(si_, *midpointSampler_,
                                                  MidpointDisplacement::Settings{attemptWaypoints_, alternatives_});

  const auto endpoints = SingleQueryEndpoints::take(*si_, pis_, pdef_, getName());
  if (endpoints.failure) return *endpoints.failure;
  Motion* startRoot = addMotion(startTree_, endpoints.start, nullptr, true);
  std::vector<Motion*> goalRoots;
  for (const ob::State* goal : endpoints.goals)
    if (goalRoots_ == 0 || goalRoots.size() < goalRoots_)
      goalRoots.push_back(addMotion(goalTree_, goal, nullptr, false));

  bool growStart = true;
  for (std::uint64_t round = 0; !ptc(); ++round) {
    ++rounds_;
    const auto attemptStart = std::chrono::steady_clock::now();
    // Directions alternate; the first round is the paper's direct attempt, start to goal.
    const bool fromStart = round % 2 == 0;
    if (cRmpdAttempt(round, fromStart, startRoot, goalRoots, ptc)) return ob::PlannerStatus::EXACT_SOLUTION;
    if (rrtConnectLayer(std::chrono::steady_clock::now() - attemptStart, growStart, ptc))
      return ob::PlannerStatus::EXACT_SOLUTION;
  }
  return ob::PlannerStatus::TIMEOUT;
}

void CrmpdRrt::getPlannerData(ob::PlannerData& data) const {
  ob::Planner::getPlannerData(data);
  for (const auto* tree : {&startTree_, &goalTree_}) {
    if (!*tree) continue;
    std::vector<Motion*> motions;
    (*tree)->list(motions);
    for (const auto* m : motions) {
      if (m->parent == nullptr) {
        if (m->startTree)
          data.addStartVertex(ob::PlannerDataVertex(m->state, 1));
        else
          data.addGoalVertex(ob::PlannerDataVertex(m->state, 2));
      } else {
        const int tag = m->startTree ? 1 : 2;
        data.addEdge(ob::PlannerDataVertex(m->parent->state, tag), ob::PlannerDataVertex(m->state, tag));
      }
    }
  }
  if (solution_.size() == 2)
    data.addEdge(ob::PlannerDataVertex(solution_[0]->state, 1), ob::PlannerDataVertex(solution_[1]->state, 2));
}

}  // namespace rmpd
