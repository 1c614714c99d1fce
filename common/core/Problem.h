#pragma once

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/core/Query.h"
#include "common/core/Scene.h"
#include "common/core/SpaceKind.h"

namespace rmpd {

/** One planning problem: a state space with bounds over a shared, read-only Scene, and a default
 * query. Every planner — ours and OMPL's — is run through it, so all of them see the same validity
 * checker, the same collision-check counting and the same motion-check resolution.
 *
 * Build one with buildProblem() (common/problems). Thread safe: all methods are const. */
class Problem {
 public:
  /** `resolution` is the motion-check resolution as a fraction of the space's maximum extent (OMPL's
   * setStateValidityCheckingResolution); the builder chooses it per scene kind and says why. The
   * bounds are the translation's, or for JOINTS the joints' limits (the scene's state space holds
   * them; these say what they are). `queries` are a benchmark's several queries (the pruning
   * problem's), when it has more than the default one. */
  Problem(std::string name, SpaceKind space, std::vector<double> lowerBounds, std::vector<double> upperBounds,
          std::shared_ptr<const Scene> scene, std::optional<Query> defaultQuery, double resolution,
          std::vector<Query> queries = {});

  const std::string& name() const { return name_; }
  SpaceKind space() const { return space_; }
  std::size_t stateDimension() const;
  const std::vector<double>& lowerBounds() const { return lower_; }
  const std::vector<double>& upperBounds() const { return upper_; }
  const std::optional<Query>& defaultQuery() const { return defaultQuery_; }
  /** What a benchmark of this problem runs: its queries when it has several, else the default query
   * alone (empty without one). */
  std::vector<Query> benchmarkQueries() const;
  double resolution() const { return resolution_; }
  const std::shared_ptr<const Scene>& scene() const { return scene_; }

  /** A fresh, set-up SpaceInformation for one planner instance: its own state space (samplers seeded
   * from `seed`, see SeededSamplerAllocator), its own CountingValidityChecker over the shared scene
   * and the scene's exact motion validator, or else the MiddleOutMotionValidator at resolution().
   * `margin` is the checker's clearance margin (robot padding, see CountingValidityChecker). */
  ompl::base::SpaceInformationPtr makeSpaceInformation(std::uint64_t seed = 0, double margin = 0.0) const;

  /** `values` in OMPL's matrix format as a state of `si`'s space. Quaternions are normalised.
   * Throws std::invalid_argument naming `what` on a wrong dimension, a non-finite value or a zero
   * quaternion. Bounds are not checked: a state out of bounds is the planner's INVALID_START. */
  ompl::base::ScopedState<> toState(const ompl::base::SpaceInformationPtr& si, const std::vector<double>& values,
                                    const std::string& what = "state") const;
  std::vector<double> toValues(const ompl::base::SpaceInformationPtr& si, const ompl::base::State* state) const;
  /** Every state of `path`, in order, as toValues() gives it: a path in OMPL's matrix format. */
  std::vector<std::vector<double>> toValues(const ompl::geometric::PathGeometric& path) const;

  /** A problem definition on `si` holding the query's start and goal (throws like toState()); a pose
   * goal is the scene's (Scene::makePoseGoal(); throws std::invalid_argument for a scene without a
   * tool, or a query with both a goal state and a pose). */
  ompl::base::ProblemDefinitionPtr makeProblemDefinition(const ompl::base::SpaceInformationPtr& si,
                                                         const Query& query) const;

  /** A new state space of the problem, bounds set, nothing else: cheap, for questions about the space
   * alone (which planners plan in it) where a SpaceInformation would set up checkers for nothing. */
  ompl::base::StateSpacePtr makeStateSpace() const;

 private:
  std::string name_;
  SpaceKind space_;
  std::vector<double> lower_;
  std::vector<double> upper_;
  std::shared_ptr<const Scene> scene_;
  std::optional<Query> defaultQuery_;
  double resolution_;
  std::vector<Query> queries_;
};

using ProblemPtr = std::shared_ptr<const Problem>;

}  // namespace rmpd
