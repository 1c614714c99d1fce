#pragma once

namespace rmpd {

/** What "best" means when several planner instances each return a path: the shortest, or the
 * smoothest (q_smt, PathMetrics). */
enum class Objective { LENGTH, SMOOTHNESS };

}  // namespace rmpd
