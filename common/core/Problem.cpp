#include "common/core/Problem.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>

#include <cmath>
#include <stdexcept>

#include "common/core/CountingValidityChecker.h"
#include "common/core/MiddleOutMotionValidator.h"
#include "common/core/SeededStateSampler.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace rmpd {

Problem::Problem(std::string name, SpaceKind space, std::vector<double> lowerBounds,
                 std::vector<double> upperBounds, std::shared_ptr<const Scene> scene,
                 std::optional<Query> defaultQuery, double resolution, std::vector<Query> queries)
    : name_(std::move(name)),
      space_(space),
      lower_(std::move(lowerBounds)),
      upper_(std::move(upperBounds)),
      scene_(std::move(scene)),
      defaultQuery_(std::move(defaultQuery)),
      resolution_(resolution),
      queries_(std::move(queries)) {
  if (!scene_) throw std::invalid_argument("problem '" + name_ + "' has no scene");
  std::size_t boundsDimension = translationDimension(space_);
  if (space_ == SpaceKind::JOINTS) {
    const auto jointSpace = scene_->makeStateSpace();
    if (!jointSpace) throw std::invalid_argument("problem '" + name_ + "': its scene has no joint space");
    boundsDimension = jointSpace->getDimension();
  }
  if (lower_.size() != boundsDimension || upper_.size() != lower_.size())
    throw std::invalid_argument("problem '" + name_ + "': bounds of the wrong dimension");
  if (!(resolution_ > 0.0 && resolution_ <= 1.0))
    throw std::invalid_argument("problem '" + name_ + "': resolution must be in (0, 1]");
}

std::size_t Problem::stateDimension() const {
  return space_ == SpaceKind::JOINTS ? lower_.size() : rmpd::stateDimension(space_);
}

std::vector<Query> Problem::benchmarkQueries() const {
  if (!queries_.empty()) return queries_;
  if (defaultQuery_) return {*defaultQuery_};
  return {};
}

ob::StateSpacePtr Problem::makeStateSpace() const {
  if (space_ == SpaceKind::JOINTS) return scene_->makeStateSpace();
  ob::RealVectorBounds bounds(static_cast<unsigned>(lower_.size()));
  for (std::size_t i = 0; i < lower_.size(); ++i) {
    bounds.setLow(static_cast<unsigned>(i), lower_[i]);
    bounds.setHigh(static_cast<unsigned>(i), upper_[i]);
  }
  switch (space_) {
    case SpaceKind::R2: {
      auto s = std::make_shared<ob::RealVectorStateSpace>(2);
      s->setBounds(bounds);
      return s;
    }
    case SpaceKind::SE2: {
      auto s = std::make_shared<ob::SE2StateSpace>();
      s->setBounds(bounds);
      return s;
    }
    case SpaceKind::SE3: {
      auto s = std::make_shared<ob::SE3StateSpace>();
      s->setBounds(bounds);
      return s;
    }
    case SpaceKind::JOINTS:
      break;
  }
  throw std::logic_error("unknown space kind");
}

ob::SpaceInformationPtr Problem::makeSpaceInformation(std::uint64_t seed, double margin) const {
  auto space = makeStateSpace();
  installSeededSamplers(*space, seed);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<CountingValidityChecker>(si.get(), scene_, margin));
  auto validator = scene_->makeMotionValidator(si.get());
  si->setMotionValidator(validator ? validator : std::make_shared<MiddleOutMotionValidator>(si.get()));
  si->setStateValidityCheckingResolution(resolution_);
  si->setup();
  return si;
}

ob::ScopedState<> Problem::toState(const ob::SpaceInformationPtr& si, const std::vector<double>& values,
                                   const std::string& what) const {
  if (values.size() != stateDimension())
    throw std::invalid_argument(what + " has " + std::to_string(values.size()) + " values, " + toString(space_) +
                                " needs " + std::to_string(stateDimension()));
  for (double v : values)
    if (!std::isfinite(v)) throw std::invalid_argument(what + " holds a value that is not finite");
  std::vector<double> reals = values;
  if (space_ == SpaceKind::SE3) {
    const double norm = std::sqrt(reals[3] * reals[3] + reals[4] * reals[4] + reals[5] * reals[5] + reals[6] * reals[6]);
    if (norm < 1e-9) throw std::invalid_argument(what + " has a zero quaternion");
    for (int i = 3; i < 7; ++i) reals[i] /= norm;
  }
  // Wrap the yaw into SO(2)'s range; enforceBounds() would also clamp x and y and so hide a start
  // that lies out of bounds.
  if (space_ == SpaceKind::SE2) reals[2] = std::remainder(reals[2], 2.0 * M_PI);
  ob::ScopedState<> state(si);
  si->getStateSpace()->copyFromReals(state.get(), reals);
  // A continuous joint's angle, wrapped into SO(2)'s range; the other joints keep their values, so
  // that one beyond its limit is reported as such.
  if (space_ == SpaceKind::JOINTS) {
    const auto* joints = si->getStateSpace()->as<ob::CompoundStateSpace>();
    auto* components = state->as<ob::CompoundState>();
    for (unsigned i = 0; i < joints->getSubspaceCount(); ++i)
      if (joints->getSubspace(i)->getType() == ob::STATE_SPACE_SO2)
        joints->getSubspace(i)->enforceBounds(components->components[i]);
  }
  return state;
}

std::vector<double> Problem::toValues(const ob::SpaceInformationPtr& si, const ob::State* state) const {
  std::vector<double> reals;
  si->getStateSpace()->copyToReals(reals, state);
  return reals;
}

std::vector<std::vector<double>> Problem::toValues(const og::PathGeometric& path) const {
  std::vector<std::vector<double>> values;
  values.reserve(path.getStateCount());
  for (std::size_t i = 0; i < path.getStateCount(); ++i)
    values.push_back(toValues(path.getSpaceInformation(), path.getState(i)));
  return values;
}

ob::ProblemDefinitionPtr Problem::makeProblemDefinition(const ob::SpaceInformationPtr& si,
                                                        const Query& query) const {
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  if (!query.goalPose) {
    pdef->setStartAndGoalStates(toState(si, query.start, "start"), toState(si, query.goal, "goal"));
    return pdef;
  }
  if (!query.goal.empty()) throw std::invalid_argument("a query has either a goal state or a goal pose, not both");
  pdef->addStartState(toState(si, query.start, "start"));
  auto goal = scene_->makePoseGoal(si, *query.goalPose);
  if (!goal)
    throw std::invalid_argument("problem '" + name_ + "' has no tool to reach a goal pose (" + toString(space_) +
                                "): give a goal state");
  pdef->setGoal(goal);
  return pdef;
}

}  // namespace rmpd
