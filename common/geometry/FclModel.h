#pragma once

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>

#include <memory>

#include "common/core/TriangleMesh.h"

namespace rmpd {

/** The BVH type OMPL.app uses for rigid bodies. For OBBRSS, fcl::collide() takes the two models by
 * const pointer and works on a traversal node of its own (the "oriented" path of FCL 0.7's
 * collision_func_matrix: it neither copies nor transforms the models), so one model may be shared by
 * every thread. */
using BvhModel = fcl::BVHModel<fcl::OBBRSSd>;

/** Builds an FCL BVH of `mesh` (its own frame). Throws std::invalid_argument when FCL rejects it. */
std::shared_ptr<const BvhModel> makeBvhModel(const TriangleMesh& mesh);

}  // namespace rmpd
