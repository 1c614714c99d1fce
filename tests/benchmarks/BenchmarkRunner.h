#pragma once

#include <ompl/geometric/PathGeometric.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "common/core/Problem.h"
#include "tests/benchmarks/RunRecord.h"

namespace rmpd::bench {

/** Runs one planner once on one of a problem's queries (Problem::benchmarkQueries(): the default
 * query, or a benchmark's several) and measures it the paper's way: every planner gets a
 * fresh SpaceInformation (own counting checker, own seeded samplers), the same time limit, and the
 * same PathPostProcessor; success means an exact solution; the metrics are taken on the
 * post-processed path. OMPL planners and ours run single-threaded on the calling thread (OMPL's PRM
 * adds its own solution-checking thread); crmpd-par runs its instances on threads of its own. */
class BenchmarkRunner {
 public:
  struct Settings {
    double timeLimit = 0.5;
    std::uint64_t seed = 1;
    unsigned instances = 4;
    double margin = 0.0;  ///< clearance every planner and post-processing keep (CountingValidityChecker)
    std::vector<std::string> optimizeUntilLimit;
    /// Planner parameters by planner name (crmpd-par: its instances'), set on every run's planner.
    std::map<std::string, std::map<std::string, std::string>> plannerParams;
  };

  /** Throws std::invalid_argument when the problem has no query. Finds every pose goal's goal states
   * once here (the scene keeps them), so that no run's time includes that. */
  BenchmarkRunner(ProblemPtr problem, Settings settings);

  /** Throws std::invalid_argument naming an unknown planner and listing the known ones. */
  void checkPlannerName(const std::string& name) const;

  /** checkPlannerName(), then throws std::invalid_argument when the planner cannot plan in the
   * problem's space (unsupportedSpace()) or naming a parameter of
   * Settings::plannerParams that the planner does not have or rejects: call it for every planner
   * before the first run, so that a typo does not surface after the planners before it have run.
   * (run() applies the parameters again and throws the same error.) */
  void checkPlannerParameters(const std::string& name) const;

  /** The planner's parameters (or the runner's, for crmpd-par), for the log's common properties. */
  std::map<std::string, std::string> plannerSettings(const std::string& name) const;

  /** Run `runIndex` of `name` on query `queryIndex`. Its seed is derived from the base seed, the run
   * index and the query index only, so run i of every planner on a query starts from the same seed
   * (and a problem with one query has the seeds it always had). */
  RunRecord run(const std::string& name, unsigned runIndex, std::size_t queryIndex = 0) const;

  const Problem& problem() const { return *problem_; }
  const std::vector<Query>& queries() const { return queries_; }
  const Settings& settings() const { return settings_; }

 private:
  RunRecord runPlanner(const std::string& name, const Query& query, std::uint64_t seed) const;
  RunRecord runParallel(const Query& query, std::uint64_t seed) const;
  RunRecord runOmplApp(const Query& query, std::uint64_t seed) const;
  /** A solved run's post-processed path: its length, q_smt, clearance, states and proof cost. */
  void recordPath(RunRecord& record, const ompl::geometric::PathGeometric& path) const;
  bool optimizesUntilLimit(const std::string& name) const;
  const std::map<std::string, std::string>& paramsOf(const std::string& name) const;

  ProblemPtr problem_;
  std::vector<Query> queries_;
  Settings settings_;
};

}  // namespace rmpd::bench
