#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "common/core/Problem.h"
#include "tests/benchmarks/RunRecord.h"

namespace rmpd::bench {

/** The experiment-wide facts of one bench invocation. */
struct ExperimentInfo {
  std::string name;
  double timeLimit = 0.0;
  unsigned runs = 0;
  std::uint64_t seed = 0;
  double totalDuration = 0.0;  ///< seconds
  std::chrono::system_clock::time_point startTime;
  std::map<std::string, std::string> parameters;  ///< "name TYPE" -> value, e.g. "instances INTEGER"
};

/** Writes the runs as an OMPL benchmark log, through ompl::tools::Benchmark's own writer, so that
 * `ompl_benchmark_statistics FILE -d out.db` reads it and Planner Arena shows it.
 *
 * Why not Benchmark::benchmark(): it plans every planner on one shared SpaceInformation, times only
 * solve(), post-processes with its own simplifier and cannot run crmpd-par; our protocol needs a
 * fresh, seeded SpaceInformation per run, the project's post-processor inside the measured time, the
 * collision checks of post-processing, and the best-of-N runner. So the bench runs its own loop and
 * hands the records to Benchmark for writing. Per-run properties: OMPL's "time", "solved", "status",
 * "solution length", "simplification time", "simplified solution length", plus ours:
 * "first solution time", "planning time", "simplified solution qsmt", "collision checks" (planning
 * and post-processing) and "simplification stage". Unknown values are written as nan (NULL in the
 * database). Throws std::runtime_error naming the file when it cannot be written. */
void writeOmplBenchmarkLog(const std::string& file, const Problem& problem, const ExperimentInfo& info,
                           const std::vector<PlannerRuns>& planners);

}  // namespace rmpd::bench
