#pragma once

#include "common/core/SceneDescription.h"

namespace rmpd::test {

/** "walled-off": a 2D map cut in two by a wall, its default query across it. No planner can connect
 * the halves, so a request on it runs until its budget, or until it is cancelled or its server dies. */
SceneDescription walledOffScene();

}  // namespace rmpd::test
