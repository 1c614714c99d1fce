#include "common/core/SceneDescription.h"

#include <cmath>
#include <stdexcept>

namespace rmpd {

namespace {

void validateState(const std::vector<double>& state, SpaceKind space, const std::string& what) {
  if (state.size() != stateDimension(space))
    throw std::invalid_argument(what + " has " + std::to_string(state.size()) + " values, " + toString(space) +
                                " needs " + std::to_string(stateDimension(space)));
  for (double v : state)
    if (!std::isfinite(v)) throw std::invalid_argument(what + " holds a value that is not finite");
}

}  // namespace

void SceneDescription::validate() const {
  const std::string scene = "scene '" + name + "'";
  if (name.empty()) throw std::invalid_argument("scene name is empty");
  if (space == SpaceKind::R2) {
    bitmap.validate(scene);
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
  if (defaultQuery) {
    validateState(defaultQuery->start, space, scene + " default start");
    validateState(defaultQuery->goal, space, scene + " default goal");
  }
}

}  // namespace rmpd
