#pragma once

#include <string>
#include <vector>

#include "common/core/Problem.h"

namespace rmpd::test {

/** Re-checks a path the server returned with the local planning core: every state valid (bounds and
 * collision) and every segment valid when sampled `densityFactor` times more finely than the
 * problem's motion-check resolution. Returns "" when the path is collision-free, else what is wrong
 * (which state or segment). Also checks that the path starts at `start` and ends at `goal` (within
 * `tolerance` in each value; empty = unchecked). */
std::string checkPath(const Problem& problem, const std::vector<std::vector<double>>& path,
                      const std::vector<double>& start = {}, const std::vector<double>& goal = {},
                      int densityFactor = 4, double tolerance = 1e-6);

}  // namespace rmpd::test
