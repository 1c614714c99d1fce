#include "common/core/SceneDescription.h"

#include <cmath>
#include <stdexcept>

namespace rmpd {

namespace {

void validateState(const std::vector<double>& state, SpaceKind space, const std::string& what) {
  if (space != SpaceKind::JOINTS && state.size() != stateDimension(space))
    throw std::invalid_argument(what + " has " + std::to_string(state.size()) + " values, " + toString(space) +
                                " needs " + std::to_string(stateDimension(space)));
  for (double v : state)
    if (!std::isfinite(v)) throw std::invalid_argument(what + " holds a value that is not finite");
}

void validatePose(const PoseTarget& target, const std::string& what) {
  if (!target.pose.matrix().allFinite() || !target.approachAxis.allFinite())
    throw std::invalid_argument(what + " holds a value that is not finite");
  if (!(target.positionTolerance > 0.0) || !(target.angleTolerance > 0.0))
    throw std::invalid_argument(what + ": its tolerances must be positive");
  if (target.approachRollFree && !(target.approachAxis.norm() > 1e-9))
    throw std::invalid_argument(what + ": its approach axis is zero");
}

void validateQuery(const Query& query, SpaceKind space, const std::string& what) {
  validateState(query.start, space, what + " start");
  if (!query.goalPose) {
    validateState(query.goal, space, what + " goal");
    return;
  }
  if (space != SpaceKind::JOINTS) throw std::invalid_argument(what + " has a goal pose, which only an arm can reach");
  if (!query.goal.empty()) throw std::invalid_argument(what + " has both a goal state and a goal pose");
  validatePose(*query.goalPose, what + " goal pose");
}

}  // namespace

void SceneDescription::validate() const {
  const std::string scene = "scene '" + name + "'";
  if (name.empty()) throw std::invalid_argument("scene name is empty");
  if (space == SpaceKind::R2) {
    bitmap.validate(scene);
  } else if (space == SpaceKind::JOINTS) {
    environment.validate(scene + " environment");
    if (armUrdf.empty()) throw std::invalid_argument(scene + ": the arm has no URDF");
    if (toolLink.empty()) throw std::invalid_argument(scene + ": the arm's tool link is not named");
    for (std::size_t i = 0; i < robot.size(); ++i) robot[i].validate(scene + " arm mesh " + std::to_string(i));
    if (!lowerBounds.empty())
      throw std::invalid_argument(scene + ": an arm's bounds are its joints' limits, from its URDF: give none");
  } else {
    environment.validate(scene + " environment");
    if (robot.empty()) throw std::invalid_argument(scene + ": robot has no meshes");
    for (std::size_t i = 0; i < robot.size(); ++i) robot[i].validate(scene + " robot part " + std::to_string(i));
  }
  if (lowerBounds.size() != upperBounds.size())
    throw std::invalid_argument(scene + ": lower and upper bounds differ in length");
  if (!lowerBounds.empty()) {
    if (lowerBounds.size() != translationDimension(space))
      throw std::invalid_argument(scene + ": bounds have " + std::to_string(lowerBounds.size()) + " values, " +
                                  toString(space) + " needs " + std::to_string(translationDimension(space)));
    for (std::size_t i = 0; i < lowerBounds.size(); ++i) {
      if (!std::isfinite(lowerBounds[i]) || !std::isfinite(upperBounds[i]))
        throw std::invalid_argument(scene + ": bounds are not finite");
      if (!(lowerBounds[i] < upperBounds[i]))
        throw std::invalid_argument(scene + ": lower bound " + std::to_string(i) + " is not below the upper bound");
    }
  }
  if (defaultQuery) validateQuery(*defaultQuery, space, scene + " default");
  for (std::size_t i = 0; i < benchmarkQueries.size(); ++i)
    validateQuery(benchmarkQueries[i], space, scene + " query " + std::to_string(i + 1));
}

}  // namespace rmpd
