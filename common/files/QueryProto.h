#pragma once

#include <string>

#include "common/core/Query.h"
#include "scene_store.pb.h"

namespace rmpd {

/** A query of the store's and the manifest's protobuf (a goal state, or an arm's goal pose) as the
 * core's, and back: one conversion for both files. Throws std::invalid_argument naming `what` on a
 * malformed pose (poseTargetFromValues()). */
Query queryFromProto(const store::Query& query, const std::string& what);
void queryToProto(const Query& query, store::Query& out);

}  // namespace rmpd
