#include "common/planners/Stomp.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "common/planners/SingleQueryEndpoints.h"

namespace rmpd {

namespace ob = ompl::base;

namespace {

// stomp_core's floor for max S - min S: equal costs at a timestep give every rollout the same weight.
constexpr double kMinCostRange = 1e-8;

bool isRealVector(const ob::StateSpace& space) {
  return dynamic_cast<const ob::RealVectorStateSpace*>(&space) != nullptr;
}

bool isSo2(const ob::StateSpace& space) {
  return dynamic_cast<const ob::SO2StateSpace*>(&space) != nullptr;
}

}  // namespace

Stomp::Stomp(const ob::SpaceInformationPtr& si) : ob::Planner(si, "stomp") {
  specs_.recognizedGoal = ob::GOAL_SAMPLEABLE_REGION;
  specs_.approximateSolutions = true;
  specs_.optimizingPaths = false;
  specs_.directed = true;
  declareParam<unsigned>("num_timesteps", this, &Stomp::setNumTimesteps, &Stomp::getNumTimesteps, "3:1:1000");
  declareParam<unsigned>("num_iterations", this, &Stomp::setNumIterations, &Stomp::getNumIterations,
                         "1:1:100000");
  declareParam<unsigned>("num_iterations_after_valid", this, &Stomp::setNumIterationsAfterValid,
                         &Stomp::getNumIterationsAfterValid, "0:1:100000");
  declareParam<unsigned>("num_rollouts", this, &Stomp::setNumRollouts, &Stomp::getNumRollouts, "1:1:1000");
  declareParam<unsigned>("max_rollouts", this, &Stomp::setMaxRollouts, &Stomp::getMaxRollouts, "1:1:10000");
  declareParam<double>("exponentiated_cost_sensitivity", this, &Stomp::setExponentiatedCostSensitivity,
                       &Stomp::getExponentiatedCostSensitivity, "0.:0.5:1000.");
  declareParam<double>("control_cost_weight", this, &Stomp::setControlCostWeight,
                       &Stomp::getControlCostWeight, "0.:0.1:1000.");
  declareParam<std::string>("stddev", this, &Stomp::setStddev, &Stomp::getStddev);
  declareParam<double>("epsilon_fraction", this, &Stomp::setEpsilonFraction, &Stomp::getEpsilonFraction,
                       "0.:0.01:1.");
  addPlannerProgressProperty("iterations INTEGER", [this] { return std::to_string(iterations_); });
  addPlannerProgressProperty("best cost REAL", [this] { return std::to_string(bestCost_); });
}

Stomp::~Stomp() {
  freeSolution();
  for (auto* state : waypoints_) si_->freeState(state);
  if (work_ != nullptr) si_->freeState(work_);
}

void Stomp::setNumTimesteps(unsigned v) {
  if (v < 3)
    throw std::invalid_argument("stomp: num_timesteps must be at least 3 (start, one free waypoint, goal)");
  numTimesteps_ = v;
}

void Stomp::setNumRollouts(unsigned v) {
  if (v == 0) throw std::invalid_argument("stomp: num_rollouts must be at least 1");
  numRollouts_ = v;
}

void Stomp::setMaxRollouts(unsigned v) {
  if (v == 0) throw std::invalid_argument("stomp: max_rollouts must be at least 1");
  maxRollouts_ = v;
}

void Stomp::setExponentiatedCostSensitivity(double v) {
  if (!(v >= 0.0) || !std::isfinite(v))
    throw std::invalid_argument("stomp: exponentiated_cost_sensitivity must be finite and at least 0");
  h_ = v;
}

void Stomp::setControlCostWeight(double v) {
  if (!(v >= 0.0) || !std::isfinite(v))
    throw std::invalid_argument("stomp: control_cost_weight must be finite and at least 0");
  controlCostWeight_ = v;
}

void Stomp::setEpsilonFraction(double v) {
  if (!(v >= 0.0) || !std::isfinite(v))
    throw std::invalid_argument("stomp: epsilon_fraction must be finite and at least 0");
  epsilonFraction_ = v;
}

void Stomp::setStddev(const std::string& v) {
  if (v == "auto") {
    stddevValues_.clear();
    stddevText_ = v;
    return;
  }
  std::vector<double> values;
  std::stringstream in(v);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || item.find_first_not_of(" \t", used) != std::string::npos || !(value > 0.0) ||
        !std::isfinite(value))
      throw std::invalid_argument(
          "stomp: stddev must be \"auto\" or comma-separated positive numbers, got '" + v + "'");
    values.push_back(value);
  }
  const unsigned dimension = si_->getStateSpace()->getDimension();
  if (values.size() != 1 && values.size() != dimension)
    throw std::invalid_argument("stomp: stddev needs one value or " + std::to_string(dimension) +
                                " (one a dimension), got " + std::to_string(values.size()));
  stddevValues_ = std::move(values);
  stddevText_ = v;
}

void Stomp::setLocalSeed(std::uint64_t seed) {
  rng_.setLocalSeed(static_cast<std::uint_fast32_t>(seed ^ (seed >> 32)));
}

std::string Stomp::unsupportedSpace(const ob::StateSpace& space) {
  const std::string need =
      "stomp needs a vector joint space (a RealVectorStateSpace, or a compound of RealVectorStateSpace and "
      "SO2StateSpace components)";
  if (isRealVector(space)) return "";
  if (!space.isCompound()) return need + "; space '" + space.getName() + "' is neither";
  const auto& compound = *space.as<ob::CompoundStateSpace>();
  for (unsigned i = 0; i < compound.getSubspaceCount(); ++i) {
    const auto& sub = *compound.getSubspace(i);
    if (!isRealVector(sub) && !isSo2(sub))
      return need + "; component '" + sub.getName() + "' of space '" + space.getName() +
             "' is neither (a rotation in 3D is not a vector of reals)";
  }
  return "";
}

void Stomp::describeSpace() {
  axes_.clear();
  const auto& space = *si_->getStateSpace();
  spaceProblem_ = unsupportedSpace(space);
  if (!spaceProblem_.empty()) return;
  auto addReals = [this](const ob::StateSpace& reals, unsigned subspace) {
    const auto& bounds = reals.as<ob::RealVectorStateSpace>()->getBounds();
    for (unsigned j = 0; j < reals.getDimension(); ++j)
      axes_.push_back({subspace, j, false, bounds.low[j], bounds.high[j]});
  };
  compound_ = space.isCompound();
  if (!compound_) {
    addReals(space, 0);
    return;
  }
  const auto& compound = *space.as<ob::CompoundStateSpace>();
  for (unsigned i = 0; i < compound.getSubspaceCount(); ++i) {
    if (isSo2(*compound.getSubspace(i)))
      axes_.push_back({i, 0, true, -M_PI, M_PI});
    else
      addReals(*compound.getSubspace(i), i);
  }
}

void Stomp::setup() {
  ob::Planner::setup();
  // An unsupported space is reported by solve(), as a status: setup() cannot return one.
  describeSpace();
}

void Stomp::freeSolution() {
  for (auto* state : solution_) si_->freeState(state);
  solution_.clear();
}

void Stomp::clear() {
  ob::Planner::clear();
  freeSolution();
  rollouts_.clear();
  activeRollouts_ = 0;
  iterations_ = 0;
  bestCost_ = 0.0;
}

Eigen::VectorXd Stomp::toReals(const ob::State* state) const {
  Eigen::VectorXd reals(static_cast<Eigen::Index>(axes_.size()));
  for (std::size_t k = 0; k < axes_.size(); ++k) {
    const Axis& axis = axes_[k];
    const ob::State* part = compound_ ? state->as<ob::CompoundState>()->components[axis.subspace] : state;
    reals[static_cast<Eigen::Index>(k)] =
        axis.so2 ? part->as<ob::SO2StateSpace::StateType>()->value
                 : part->as<ob::RealVectorStateSpace::StateType>()->values[axis.index];
  }
  return reals;
}

void Stomp::fromReals(const Eigen::VectorXd& reals, ob::State* state) const {
  for (std::size_t k = 0; k < axes_.size(); ++k) {
    const Axis& axis = axes_[k];
    ob::State* part = compound_ ? state->as<ob::CompoundState>()->components[axis.subspace] : state;
    const double value = reals[static_cast<Eigen::Index>(k)];
    if (axis.so2) {
      // The trajectory keeps angles unwrapped (the goal within pi of the start); states hold them in [-pi,
      // pi).
      part->as<ob::SO2StateSpace::StateType>()->value = value;
      si_->getStateSpace()->as<ob::CompoundStateSpace>()->getSubspace(axis.subspace)->enforceBounds(part);
    } else {
      part->as<ob::RealVectorStateSpace::StateType>()->values[axis.index] = value;
    }
  }
}

void Stomp::buildMatrices(unsigned free) {
  const Eigen::Index m = free;
  // The paper's A, (m + 2) x m: the accelerations of the free waypoints with the fixed ends held at 0.
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(m + 2, m);
  for (Eigen::Index j = 0; j < m; ++j) {
    a(j, j) = 1.0;
    a(j + 1, j) = -2.0;
    a(j + 2, j) = 1.0;
  }
  const Eigen::MatrixXd r = a.transpose() * a;
  const Eigen::MatrixXd rInverse = r.llt().solve(Eigen::MatrixXd::Identity(m, m));
  // Normalised so that the largest variance is 1: stddev then is the noise's standard deviation where
  // it is largest (as stomp_moveit's generator scales it).
  const Eigen::MatrixXd covariance = rInverse / rInverse.cwiseAbs().maxCoeff();
  noiseFactor_ = covariance.llt().matrixL();
  projection_ = rInverse;
  for (Eigen::Index t = 0; t < m; ++t)
    projection_.col(t) /= static_cast<double>(m) * projection_.col(t).cwiseAbs().maxCoeff();
}

std::vector<double> Stomp::stddevs() const {
  if (stddevValues_.size() == axes_.size()) return stddevValues_;
  if (stddevValues_.size() == 1) return std::vector<double>(axes_.size(), stddevValues_.front());
  std::vector<double> out;
  for (const Axis& axis : axes_) out.push_back(0.1 * (axis.so2 ? 2.0 * M_PI : axis.upper - axis.lower));
  return out;
}

void Stomp::clipToBounds(Eigen::MatrixXd& values) const {
  for (std::size_t k = 0; k < axes_.size(); ++k)
    if (!axes_[k].so2)
      values.row(static_cast<Eigen::Index>(k)) =
          values.row(static_cast<Eigen::Index>(k)).cwiseMax(axes_[k].lower).cwiseMin(axes_[k].upper);
}

Eigen::VectorXd Stomp::costs(const Eigen::MatrixXd& values) {
  const Eigen::Index n = values.cols();
  const auto& space = *si_->getStateSpace();
  const auto& checker = *si_->getStateValidityChecker();
  for (Eigen::Index i = 0; i < n; ++i) fromReals(values.col(i), waypoints_[static_cast<std::size_t>(i)]);
  // Clearance owned by each waypoint: its own and that of the half segments on either side of it.
  // Without a clearance, stomp_moveit's binary cost: -1 marks an invalid state, 1 a valid one.
  Eigen::VectorXd clearance(n);
  auto measure = [&](const ob::State* state) {
    return clearanceCost_ ? checker.clearance(state) : (si_->isValid(state) ? 1.0 : -1.0);
  };
  for (Eigen::Index i = 1; i + 1 < n; ++i) clearance[i] = measure(waypoints_[static_cast<std::size_t>(i)]);
  for (Eigen::Index s = 0; s + 1 < n; ++s) {
    const unsigned k = space.validSegmentCount(waypoints_[static_cast<std::size_t>(s)],
                                               waypoints_[static_cast<std::size_t>(s + 1)]);
    for (unsigned j = 1; j < k; ++j) {
      const Eigen::Index owner = 2 * j <= k ? s : s + 1;
      if (owner == 0 || owner + 1 == n) continue;  // the fixed ends never move: their cost is no signal
      const double t = static_cast<double>(j) / k;
      fromReals((1.0 - t) * values.col(s) + t * values.col(s + 1), work_);
      clearance[owner] = std::min(clearance[owner], measure(work_));
    }
  }
  Eigen::VectorXd out = Eigen::VectorXd::Zero(n);
  for (Eigen::Index i = 1; i + 1 < n; ++i) {
    // The paper's speed term: cost per unit of path, so that moving fast through an obstacle is no cheaper.
    const double speed = 0.5 * (values.col(i + 1) - values.col(i - 1)).norm();
    const double obstacle =
        clearanceCost_ ? std::max(epsilon_ - clearance[i], 0.0) : (clearance[i] < 0.0 ? 1.0 : 0.0);
    const double acceleration = (values.col(i - 1) - 2.0 * values.col(i) + values.col(i + 1)).squaredNorm();
    out[i] = obstacle * speed + controlCostWeight_ * 0.5 * acceleration;
  }
  return out;
}

unsigned Stomp::validPrefix(const Eigen::MatrixXd& values) {
  const auto n = static_cast<unsigned>(values.cols());
  for (unsigned i = 0; i < n; ++i) fromReals(values.col(i), waypoints_[i]);
  for (unsigned i = 1; i < n; ++i)
    if (!si_->isValid(waypoints_[i]) || !si_->checkMotion(waypoints_[i - 1], waypoints_[i])) return i - 1;
  return n - 1;
}

bool Stomp::valid(const Eigen::MatrixXd& values) {
  const auto n = static_cast<unsigned>(values.cols());
  for (unsigned i = 0; i < n; ++i) fromReals(values.col(i), waypoints_[i]);
  // The waypoints first: one check each, and most invalid trajectories have an invalid waypoint.
  for (unsigned i = 1; i < n; ++i)
    if (!si_->isValid(waypoints_[i])) return false;
  for (unsigned i = 1; i < n; ++i)
    if (!si_->checkMotion(waypoints_[i - 1], waypoints_[i])) return false;
  return true;
}

bool Stomp::rollouts(const Eigen::MatrixXd& theta, const Eigen::VectorXd& thetaCosts,
                     const ob::PlannerTerminationCondition& ptc) {
  const unsigned fresh = numRollouts_;
  const unsigned capacity = std::max(maxRollouts_, fresh + 1);  // stomp_core's floor: room for theta
  // Layout: [fresh | kept | theta]. The candidates to keep are last iteration's fresh and kept ones.
  const unsigned stored = activeRollouts_ > 0 ? activeRollouts_ - 1 : 0;
  const unsigned keep = std::min(stored, capacity - fresh - 1);
  std::vector<unsigned> order(stored);
  std::iota(order.begin(), order.end(), 0u);
  // stomp_core ranks by exp(-h (S - min S) / (max S - min S)), which orders as the total cost does.
  std::stable_sort(order.begin(), order.end(),
                   [this](unsigned a, unsigned b) { return rollouts_[a].total < rollouts_[b].total; });
  std::vector<Rollout> kept;
  for (unsigned r = 0; r < keep; ++r) kept.push_back(std::move(rollouts_[order[r]]));
  for (unsigned r = 0; r < keep; ++r) {
    Rollout& rollout = rollouts_[fresh + r];
    rollout = std::move(kept[r]);
    // A kept rollout is a trajectory; its noise is about the current theta.
    rollout.noise = rollout.values - theta;
  }
  Rollout& current = rollouts_[fresh + keep];
  current.values = theta;
  current.noise = Eigen::MatrixXd::Zero(theta.rows(), theta.cols());
  current.costs = thetaCosts;
  current.total = thetaCosts.sum();

  const std::vector<double> sigma = stddevs();
  const Eigen::Index m = theta.cols() - 2;
  Eigen::VectorXd z(m);
  for (unsigned r = 0; r < fresh; ++r) {
    if (ptc()) return false;
    Rollout& rollout = rollouts_[r];
    rollout.noise = Eigen::MatrixXd::Zero(theta.rows(), theta.cols());
    for (Eigen::Index d = 0; d < theta.rows(); ++d) {
      for (Eigen::Index t = 0; t < m; ++t) z[t] = rng_.gaussian01();
      rollout.noise.row(d).segment(1, m) =
          sigma[static_cast<std::size_t>(d)] * (noiseFactor_ * z).transpose();
    }
    rollout.values = theta + rollout.noise;
    clipToBounds(rollout.values);
    rollout.noise = rollout.values - theta;
    rollout.costs = costs(rollout.values);
    rollout.total = rollout.costs.sum();
  }
  activeRollouts_ = fresh + keep + 1;
  return true;
}

void Stomp::reportPath(const Eigen::MatrixXd& values, unsigned last, const ob::State* start,
                       const ob::State* goal, bool approximate) {
  freeSolution();
  auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
  for (unsigned i = 0; i <= last; ++i) {
    ob::State* state = si_->allocState();
    // The ends exactly as given (converting the unwrapped goal back could differ in the last bit).
    if (i == 0)
      si_->copyState(state, start);
    else if (!approximate && i == last)
      si_->copyState(state, goal);
    else
      fromReals(values.col(i), state);
    solution_.push_back(state);
    path->append(state);
  }
  solutionReachesGoal_ = !approximate;
  const double difference = approximate ? si_->distance(solution_.back(), goal) : 0.0;
  pdef_->addSolutionPath(path, approximate, difference, getName());
}

ob::PlannerStatus Stomp::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  if (!spaceProblem_.empty()) {
    OMPL_ERROR("%s: %s", getName().c_str(), spaceProblem_.c_str());
    return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
  }
  const auto endpoints = SingleQueryEndpoints::take(*si_, pis_, pdef_, getName());
  if (endpoints.failure) return *endpoints.failure;
  iterations_ = 0;
  if (ptc()) return ob::PlannerStatus::TIMEOUT;

  const unsigned n = numTimesteps_;
  // Built per solve() so that parameters set after setup() (params().setParams) take effect.
  buildMatrices(n - 2);
  epsilon_ = epsilonFraction_ * si_->getMaximumExtent();
  clearanceCost_ = si_->getStateValidityChecker()->getSpecs().clearanceComputationType !=
                   ob::StateValidityCheckerSpecs::NONE;
  while (waypoints_.size() < n) waypoints_.push_back(si_->allocState());
  while (waypoints_.size() > n) {
    si_->freeState(waypoints_.back());
    waypoints_.pop_back();
  }
  if (work_ == nullptr) work_ = si_->allocState();

  const Eigen::VectorXd first = toReals(endpoints.start);
  Eigen::VectorXd last = toReals(endpoints.goal());
  for (std::size_t k = 0; k < axes_.size(); ++k)
    if (axes_[k].so2) {
      const auto i = static_cast<Eigen::Index>(k);
      last[i] = first[i] + std::remainder(last[i] - first[i], 2.0 * M_PI);
    }
  Eigen::MatrixXd theta(first.size(), n);
  for (unsigned i = 0; i < n; ++i) theta.col(i) = first + (last - first) * (static_cast<double>(i) / (n - 1));

  Eigen::VectorXd thetaCosts = costs(theta);
  bestCost_ = thetaCosts.sum();
  bool thetaValid = valid(theta);
  bool bestValid = thetaValid;  // stomp_core's parameters_valid_prev_
  Eigen::MatrixXd lastValid;
  if (thetaValid) lastValid = theta;
  rollouts_.assign(std::max(maxRollouts_, numRollouts_ + 1), Rollout());
  activeRollouts_ = 0;
  const Eigen::Index m = n - 2;
  unsigned validIterations = 0;
  for (unsigned iteration = 1; iteration <= numIterations_ && !ptc(); ++iteration) {
    if (!rollouts(theta, thetaCosts, ptc)) break;
    // Table 1, steps 3-4: per timestep, P_k = exp(-h (S_k - min S) / (max S - min S)), normalised;
    // delta theta~ = sum_k P_k eps_k; then delta theta = M delta theta~.
    Eigen::MatrixXd weighted = Eigen::MatrixXd::Zero(theta.rows(), m);
    std::vector<double> p(activeRollouts_);
    for (Eigen::Index i = 1; i <= m; ++i) {
      double low = std::numeric_limits<double>::infinity();
      double high = -std::numeric_limits<double>::infinity();
      for (unsigned r = 0; r < activeRollouts_; ++r) {
        low = std::min(low, rollouts_[r].costs[i]);
        high = std::max(high, rollouts_[r].costs[i]);
      }
      const double range = std::max(high - low, kMinCostRange);
      double sum = 0.0;
      for (unsigned r = 0; r < activeRollouts_; ++r)
        sum += p[r] = std::exp(-h_ * (rollouts_[r].costs[i] - low) / range);
      for (unsigned r = 0; r < activeRollouts_; ++r)
        weighted.col(i - 1) += (p[r] / sum) * rollouts_[r].noise.col(i);
    }
    const Eigen::MatrixXd previous = theta;
    theta.block(0, 1, theta.rows(), m) += weighted * projection_.transpose();
    clipToBounds(theta);
    const Eigen::VectorXd updatedCosts = costs(theta);
    thetaValid = valid(theta);
    ++iterations_;
    // stomp_core's computeOptimizedCost(): keep a lower cost; once valid, undo an update that is not.
    if (updatedCosts.sum() < bestCost_) {
      bestCost_ = updatedCosts.sum();
      bestValid = thetaValid;
      thetaCosts = updatedCosts;
    } else if (bestValid) {
      theta = previous;
      thetaValid = true;
    } else {
      thetaCosts = updatedCosts;
    }
    if (thetaValid) lastValid = theta;
    validIterations = thetaValid ? validIterations + 1 : 0;
    if (validIterations > numIterationsAfterValid_) break;
  }

  // A lower cost can still hide a colliding motion between samples: a valid trajectory seen earlier wins.
  if (!thetaValid && lastValid.size() > 0) {
    theta = lastValid;
    thetaValid = true;
  }
  if (thetaValid) {
    reportPath(theta, n - 1, endpoints.start, endpoints.goal(), false);
    return ob::PlannerStatus::EXACT_SOLUTION;
  }
  OMPL_DEBUG("%s: no valid trajectory after %u iterations (cost %g)", getName().c_str(), iterations_,
             bestCost_);
  if (iterations_ == 0) return ob::PlannerStatus::TIMEOUT;
  const unsigned prefix = validPrefix(theta);
  if (prefix == 0) return ob::PlannerStatus::TIMEOUT;
  reportPath(theta, prefix, endpoints.start, endpoints.goal(), true);
  return ob::PlannerStatus::APPROXIMATE_SOLUTION;
}

void Stomp::getPlannerData(ob::PlannerData& data) const {
  ob::Planner::getPlannerData(data);
  for (std::size_t i = 0; i < solution_.size(); ++i) {
    if (i == 0)
      data.addStartVertex(ob::PlannerDataVertex(solution_[i]));
    else if (i + 1 == solution_.size() && solutionReachesGoal_)
      data.addGoalVertex(ob::PlannerDataVertex(solution_[i]));
    else
      data.addVertex(ob::PlannerDataVertex(solution_[i]));
    if (i > 0) data.addEdge(ob::PlannerDataVertex(solution_[i - 1]), ob::PlannerDataVertex(solution_[i]));
  }
}

}  // namespace rmpd
