#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "common/core/TriangleMesh.h"

namespace rmpd {

/** A shoot of the tree: a thin cylinder growing from `base` along `direction` (unit). */
struct Shoot {
  Eigen::Vector3d base;
  Eigen::Vector3d direction;
  double length = 0.0;
  double radius = 0.0;
  int scaffold = 0;  ///< the scaffold branch it grows on
};

/** A dormant apple tree trained on a trellis, as the paper's pruning experiment has it: a trunk,
 * scaffold branches along three trellis wires, thin upright shoots (the ones a pruner cuts) on the
 * scaffolds, the trellis' posts and the ground. Cylinders as 12-sided prisms. */
struct AppleTree {
  TriangleMesh mesh;
  std::vector<Shoot> shoots;
};

/** The tree for `seed`, in front of an arm whose base is at the origin (z up): its row runs along y
 * at x = `rowDistance`. The same seed always gives the same tree (the random numbers are this
 * file's own, not a library's distribution). */
AppleTree makeAppleTree(std::uint64_t seed, double rowDistance = 0.55);

}  // namespace rmpd
