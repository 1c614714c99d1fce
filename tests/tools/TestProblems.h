#pragma once

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include <cmath>
#include <initializer_list>
#include <memory>
#include <utility>

#include "common/bitmap/BitmapScene.h"
#include "common/bitmap/Narrow2dMap.h"
#include "common/core/Problem.h"

namespace rmpd::test {

// Half a cell between motion-check samples: the order of resolution a bitmap problem uses.
inline constexpr double kCellsPerCheck = 0.5;

/** A point-robot problem over `grid` (bounds its extent), motion checks every half cell. */
inline std::shared_ptr<Problem> makeBitmapProblem(const std::string& name, const OccupancyGrid& grid,
                                                  std::optional<Query> query) {
  const double w = grid.width * grid.cellSize, h = grid.height * grid.cellSize;
  const double extent = std::hypot(w, h);  // OMPL's maximum extent of a box
  return std::make_shared<Problem>(name, SpaceKind::R2, std::vector<double>{grid.originX, grid.originY},
                                   std::vector<double>{grid.originX + w, grid.originY + h},
                                   std::make_shared<BitmapScene>(grid), std::move(query),
                                   kCellsPerCheck * grid.cellSize / extent);
}

inline std::shared_ptr<Problem> makeNarrow2dProblem() {
  const SceneDescription desc = makeNarrow2dScene();
  return makeBitmapProblem(desc.name, desc.bitmap, desc.defaultQuery);
}

/** An independent check of an R2 path on a bitmap problem: every segment sampled at `step` world
 * units straight against the bitmap (no OMPL validity checker or motion validator involved). */
inline bool fineCheck(const Problem& problem, const std::vector<std::vector<double>>& path, double step) {
  const auto& scene = dynamic_cast<const BitmapScene&>(*problem.scene());
  auto inside = [&](double x, double y) {
    return x >= problem.lowerBounds()[0] && x <= problem.upperBounds()[0] && y >= problem.lowerBounds()[1] &&
           y <= problem.upperBounds()[1] && scene.isCollisionFreeAt(x, y);
  };
  if (path.empty()) return false;
  if (!inside(path[0][0], path[0][1])) return false;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const double dx = path[i + 1][0] - path[i][0], dy = path[i + 1][1] - path[i][1];
    const int n = std::max(1, static_cast<int>(std::ceil(std::hypot(dx, dy) / step)));
    for (int j = 1; j <= n; ++j)
      if (!inside(path[i][0] + dx * j / n, path[i][1] + dy * j / n)) return false;
  }
  return true;
}

/** Coordinate `k` of state `i` of a path in a RealVectorStateSpace. */
inline double coordinate(const ompl::geometric::PathGeometric& path, std::size_t i, unsigned k) {
  return path.getState(i)->as<ompl::base::RealVectorStateSpace::StateType>()->values[k];
}

/** True when every state of `path` is valid and every motion between two of them free, by `si`'s
 * checkers. */
inline bool isFreePath(const ompl::base::SpaceInformation& si, const ompl::geometric::PathGeometric& path) {
  for (std::size_t i = 0; i < path.getStateCount(); ++i)
    if (!si.isValid(path.getState(i))) return false;
  for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
    if (!si.checkMotion(path.getState(i), path.getState(i + 1))) return false;
  return true;
}

/** The unit square with a wall at 0.4 <= x <= 0.6 below y = `wallTop`, motions checked every
 * `resolution` of the extent; each validity check adds one to `*checks` when given. */
inline ompl::base::SpaceInformationPtr makeWalledSquare(double wallTop, double resolution, int* checks = nullptr) {
  auto space = std::make_shared<ompl::base::RealVectorStateSpace>(2);
  space->setBounds(0.0, 1.0);
  auto si = std::make_shared<ompl::base::SpaceInformation>(space);
  si->setStateValidityChecker([wallTop, checks](const ompl::base::State* s) {
    if (checks) ++*checks;
    const auto* v = s->as<ompl::base::RealVectorStateSpace::StateType>()->values;
    return !(v[0] >= 0.4 && v[0] <= 0.6 && v[1] < wallTop);
  });
  si->setStateValidityCheckingResolution(resolution);
  si->setup();
  return si;
}

/** The path through `points` in `si`'s space, a 2D real vector space. */
inline ompl::geometric::PathGeometric planarPath(const ompl::base::SpaceInformationPtr& si,
                                                 std::initializer_list<std::pair<double, double>> points) {
  ompl::geometric::PathGeometric path(si);
  ompl::base::State* state = si->allocState();
  for (const auto& [x, y] : points) {
    double* values = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
    values[0] = x;
    values[1] = y;
    path.append(state);
  }
  si->freeState(state);
  return path;
}

inline std::vector<std::vector<double>> toValues(const ompl::geometric::PathGeometric& path) {
  std::vector<std::vector<double>> out;
  for (std::size_t i = 0; i < path.getStateCount(); ++i) {
    const double* v = path.getState(i)->as<ompl::base::RealVectorStateSpace::StateType>()->values;
    out.push_back({v[0], v[1]});
  }
  return out;
}

}  // namespace rmpd::test
