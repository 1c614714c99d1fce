#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/core/Problem.h"
#include "common/core/SceneDescription.h"

namespace rmpd::bench {

/** An independent continuous re-check of a rigid-body path, written apart from the project's own
 * validators so that it can judge them: its own FCL models of the scene's meshes, FCL's exact
 * distance (no cap, fresh result each query), its own bound on how far a robot vertex travels (the
 * largest vertex norm times the rotation angle, plus the translation), and a bisection of every
 * motion until each stretch is proved free by the distances at its ends, down to 2^-20 of a motion.
 * An arm's path likewise: every link against the environment and the pairs of its self-collision
 * matrix, with a travel bound of its own over the URDF's joint offsets and FCL's shape bounds.
 * Bitmap paths (R2) are left to the exact cell traversal and pass here unchecked (`checked` false).
 *
 * Slow on purpose (an exact distance is several collision checks): for benchmark outputs and tests. */
class ContinuousRecheck {
 public:
  struct Failure {
    std::size_t motion = 0;  ///< index of the motion's first state
    double fraction = 0.0;   ///< where along the motion the proof stopped
    std::string what;        ///< "collision", "not provable at 2^-20", "state out of bounds", ...
  };
  struct Outcome {
    bool checked = false;           ///< false for bitmap scenes
    std::optional<Failure> failure;  ///< empty: every motion proved free
    double minDistance = 0.0;        ///< the smallest exact distance the bisection met
    std::size_t queries = 0;
  };

  ContinuousRecheck(const SceneDescription& scene, ProblemPtr problem);
  ~ContinuousRecheck();

  Outcome check(const std::vector<std::vector<double>>& path) const;

 private:
  struct Models;
  ProblemPtr problem_;
  std::unique_ptr<Models> models_;
};

}  // namespace rmpd::bench
