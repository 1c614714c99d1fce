#pragma once

#include <optional>
#include <string>
#include <vector>

#include "common/core/OccupancyGrid.h"
#include "common/core/Query.h"
#include "common/core/SpaceKind.h"
#include "common/core/TriangleMesh.h"

namespace rmpd {

/** Everything needed to build a planning problem, as plain data: what a scene loader produces, what
 * the wire carries and what the scene store persists. Building the collision structures from it is
 * buildProblem()'s job (common/problems). */
struct SceneDescription {
  std::string name;
  SpaceKind space = SpaceKind::SE3;
  OccupancyGrid bitmap;             ///< the obstacles when space == R2 (a point robot)
  TriangleMesh environment;         ///< the obstacles when space is SE2 or SE3, world frame
  /// SE2/SE3: rigid parts moving together, robot frame. JOINTS: the meshes the arm's URDF names, in
  /// urdfMeshFiles() order (common/arms/UrdfLoader.h), so that the arm is built without reading a file.
  std::vector<TriangleMesh> robot;
  /// JOINTS: the arm as URDF text (the environment is then in its root link's frame) and the link
  /// that goal poses place (its tool).
  std::string armUrdf;
  std::string toolLink;
  /// Translation bounds, translationDimension(space) values each. Empty means "infer": the bitmap's
  /// extent for R2, the environment's bounding box for meshes.
  std::vector<double> lowerBounds;
  std::vector<double> upperBounds;
  std::optional<Query> defaultQuery;
  /// A benchmark's queries when it has several (the pruning problem's 13); the first is the default.
  std::vector<Query> benchmarkQueries;

  /** Throws std::invalid_argument naming the first problem (empty mesh, index out of range, bad
   * bounds, query of the wrong dimension, non-finite numbers, an arm without URDF or tool). The
   * dimension of an arm's states is its URDF's: buildProblem() checks those. */
  void validate() const;
};

}  // namespace rmpd
