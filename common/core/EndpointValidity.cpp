#include "common/core/EndpointValidity.h"

#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include <sstream>
#include <vector>

namespace ob = ompl::base;

namespace rmpd {

namespace {

/** The translation of `state` and the bounds it must keep, for the spaces that have one. */
struct Translation {
  std::vector<double> values;
  const ob::RealVectorBounds* bounds = nullptr;
};

Translation translationOf(const ob::StateSpace& space, const ob::State* state) {
  Translation t;
  switch (space.getType()) {
    case ob::STATE_SPACE_REAL_VECTOR: {
      const auto& rv = *space.as<ob::RealVectorStateSpace>();
      const auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
      t.values.assign(values, values + rv.getDimension());
      t.bounds = &rv.getBounds();
      break;
    }
    case ob::STATE_SPACE_SE2: {
      const auto* s = state->as<ob::SE2StateSpace::StateType>();
      t.values = {s->getX(), s->getY()};
      t.bounds = &space.as<ob::SE2StateSpace>()->getBounds();
      break;
    }
    case ob::STATE_SPACE_SE3: {
      const auto* s = state->as<ob::SE3StateSpace::StateType>();
      t.values = {s->getX(), s->getY(), s->getZ()};
      t.bounds = &space.as<ob::SE3StateSpace>()->getBounds();
      break;
    }
    default:
      break;
  }
  return t;
}

std::string boundsProblem(const ob::StateSpace& space, const ob::State* state) {
  static const char* const kAxes[] = {"x", "y", "z"};
  const Translation t = translationOf(space, state);
  if (t.bounds != nullptr) {
    for (std::size_t i = 0; i < t.values.size() && i < t.bounds->low.size(); ++i) {
      if (t.values[i] >= t.bounds->low[i] && t.values[i] <= t.bounds->high[i]) continue;
      std::ostringstream message;
      message << "is out of bounds: ";
      if (i < 3)
        message << kAxes[i];
      else
        message << "coordinate " << i;
      message << " = " << t.values[i] << " is outside [" << t.bounds->low[i] << ", " << t.bounds->high[i]
              << "]";
      return message.str();
    }
    // The translation is inside: what is out is the rotation (SO(3) checks the quaternion's norm).
    if (space.getType() == ob::STATE_SPACE_SE3) return "has a rotation that is not a unit quaternion";
  }
  return "is out of bounds";
}

}  // namespace

std::string endpointProblem(const ob::SpaceInformation& si, const ob::State* state) {
  if (!si.satisfiesBounds(state)) return boundsProblem(*si.getStateSpace(), state);
  if (!si.isValid(state)) return "is in collision";
  return {};
}

const ob::State* firstUsableStart(const ob::SpaceInformation& si, const ob::ProblemDefinition& pdef) {
  for (unsigned i = 0; i < pdef.getStartStateCount(); ++i)
    if (isUsableEndpoint(si, pdef.getStartState(i))) return pdef.getStartState(i);
  return nullptr;
}

std::optional<std::vector<const ob::State*>> usableGoalStates(const ob::SpaceInformation& si,
                                                              const ob::ProblemDefinition& pdef) {
  const ob::Goal* goal = pdef.getGoal().get();
  std::vector<const ob::State*> usable;
  if (const auto* single = dynamic_cast<const ob::GoalState*>(goal)) {
    if (isUsableEndpoint(si, single->getState())) usable.push_back(single->getState());
    return usable;
  }
  if (const auto* several = dynamic_cast<const ob::GoalStates*>(goal)) {
    for (std::size_t i = 0; i < several->getStateCount(); ++i)
      if (isUsableEndpoint(si, several->getState(i))) usable.push_back(several->getState(i));
    return usable;
  }
  return std::nullopt;
}

std::optional<const ob::State*> firstUsableGoalState(const ob::SpaceInformation& si,
                                                     const ob::ProblemDefinition& pdef) {
  const auto usable = usableGoalStates(si, pdef);
  if (!usable) return std::nullopt;
  return usable->empty() ? nullptr : usable->front();
}

}  // namespace rmpd
