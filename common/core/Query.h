#pragma once

#include <optional>
#include <vector>

#include "common/core/PoseTarget.h"

namespace rmpd {

/** A start state and a goal, in OMPL's matrix format (see stateDimension()): a goal state, or for an
 * arm a pose of its tool (`goalPose`, and then `goal` is empty), which the scene turns into the goal
 * states that reach it (Scene::makePoseGoal()). */
struct Query {
  std::vector<double> start;
  std::vector<double> goal;
  std::optional<PoseTarget> goalPose = std::nullopt;
};

}  // namespace rmpd
