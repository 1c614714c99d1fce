// rmpd-bench: the paper's benchmark (Section 4, Tables 1-4), every planner through the same Problem,
// validity checker, collision-check counting and post-processing. See tests/benchmarks/README.md.

#include <ompl/util/RandomNumbers.h>
#include <ompl/util/Time.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include "common/core/SeededStateSampler.h"
#include "common/planners/PlannerRegistry.h"
#include "common/problems/ProblemBuilder.h"
#include "common/problems/SceneLoader.h"
#include "common/tools/SpdlogOutputHandler.h"
#include "tests/benchmarks/BenchOptions.h"
#include "tests/benchmarks/BenchmarkRunner.h"
#include "tests/benchmarks/ContinuousRecheck.h"
#include "tests/benchmarks/JsonReport.h"
#include "tests/benchmarks/OmplBenchmarkLog.h"
#include "tests/benchmarks/PaperTable.h"
#include "common/tools/MatrixPathFile.h"
#include "tests/benchmarks/PlannerSummary.h"
#include "tests/benchmarks/ProgressLine.h"
#include "tests/benchmarks/ResultTable.h"
#include "tests/benchmarks/HtmlPlot.h"
#include "tests/benchmarks/SvgPlot.h"

namespace {

using namespace rmpd;
using namespace rmpd::bench;

std::string displayName(const std::string& planner, const BenchOptions& options) {
  if (planner != kParallelPlannerName) return planner;
  return planner + " (" + std::to_string(options.instances) + "x " + defaultPlannerName() + ")";
}

/** What a solved run's progress line adds: the raw paths planned anew, and the detours drawn again. */
std::string repairNote(const RunRecord& record) {
  std::string note;
  if (record.replans > 0) note = std::to_string(record.replans) + " unproved paths planned anew";
  if (record.detourRounds > record.repairs) {
    if (!note.empty()) note += ", ";
    note += std::to_string(record.repairs) + " motions repaired in " + std::to_string(record.detourRounds) +
            " rounds of detours";
  }
  return note;
}

/** Writes whatever outputs were asked for, from the runs done so far. */
void writeOutputs(const BenchOptions& options, const SceneDescription& scene, const Problem& problem,
                  double timeLimit, const std::vector<PlannerRuns>& results, const ExperimentInfo& info) {
  std::vector<PlannerSummary> summaries;
  for (const auto& planner : results) summaries.push_back(summarize(planner));
  if (!options.jsonFile.empty())
    writeTextFile(options.jsonFile, makeJsonReport(options.problem, info.runs, timeLimit, summaries).dump(2));
  if (!options.logFile.empty()) writeOmplBenchmarkLog(options.logFile, problem, info, results);
  if (!options.plotFile.empty()) {
    PlotInput plot;
    plot.title = "rmpd-bench: " + problem.name() + ", " + std::to_string(info.runs) + " runs";
    plot.timeLimit = timeLimit;
    plot.planners = results;
    if (problem.space() == SpaceKind::R2) plot.bitmap = scene.bitmap;
    plot.query = problem.defaultQuery();
    const bool html = options.plotFile.size() >= 5 && options.plotFile.substr(options.plotFile.size() - 5) == ".html";
    writeTextFile(options.plotFile, html ? renderHtmlPlot(plot, scene) : renderSvgPlot(plot));
  }
}

int runBenchmark(const BenchOptions& options) {
  // Before any OMPL RNG exists: OMPL's planners seed their private RNGs from this one.
  ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(SeededSamplerAllocator::deriveSeed(options.seed, 1u << 20) | 1u));
  // stdout carries only the table; OMPL's messages go to stderr with the progress line.
  spdlog::set_default_logger(spdlog::stderr_color_mt("rmpd-bench"));
  spdlog::set_level(options.verbose ? spdlog::level::info : spdlog::level::warn);
  useSpdlogForOmpl();  // after set_level: it gives OMPL spdlog's level

  const auto wallStart = std::chrono::steady_clock::now();
  const SceneDescription scene = loadScene(options.problem);
  const ProblemPtr problem = buildProblem(scene);
  const double timeLimit = options.timeLimit.value_or(defaultTimeLimit(problem->space()));

  BenchmarkRunner::Settings settings;
  settings.timeLimit = timeLimit;
  settings.seed = options.seed;
  settings.instances = options.instances;
  settings.margin = options.margin;
  settings.optimizeUntilLimit = options.optimizeUntilLimit;
  settings.plannerParams = options.plannerParams;
  const BenchmarkRunner runner(problem, settings);
  std::set<std::string> seen;
  for (const auto& name : options.planners) {
    runner.checkPlannerParameters(name);
    if (!seen.insert(name).second) throw std::invalid_argument("planner '" + name + "' is listed twice");
  }
  if (!options.savePathsDir.empty()) std::filesystem::create_directories(options.savePathsDir);

  ExperimentInfo info;
  info.name = "rmpd-bench " + problem->name();
  info.timeLimit = timeLimit;
  // A problem with several queries (the pruning problem's 13) runs each of them --runs times, or only
  // the one --query names.
  if (options.query && *options.query > runner.queries().size())
    throw std::invalid_argument("--query " + std::to_string(*options.query) + ": problem '" + problem->name() + "' has " +
                                std::to_string(runner.queries().size()) + " queries");
  const std::size_t queries = options.query ? 1 : runner.queries().size();
  const std::size_t firstQuery = options.query ? *options.query - 1 : 0;
  info.runs = static_cast<unsigned>(options.runs * queries);
  info.seed = options.seed;
  info.startTime = ompl::time::now();
  info.parameters["instances INTEGER"] = std::to_string(options.instances);
  info.parameters["margin REAL"] = std::to_string(options.margin);

  std::cerr << "[rmpd-bench] " << problem->name() << " (" << toString(problem->space()) << "): "
            << options.planners.size() << " planners x " << options.runs << " runs"
            << (queries > 1 ? " x " + std::to_string(queries) + " queries" : std::string()) << ", " << timeLimit
            << " s per run, seed " << options.seed << "\n";

  // Every solved path is re-checked independently (outside the timings): a table reports how many
  // of each planner's paths clip an obstacle between the samples its validator looked at.
  std::optional<ContinuousRecheck> recheck;
  if (options.recheck) recheck.emplace(scene, problem);
  std::vector<PlannerRuns> results;
  for (const auto& name : options.planners) {
    PlannerRuns planner;
    planner.name = name;
    planner.settings = runner.plannerSettings(name);
    results.push_back(std::move(planner));
  }
  // Interleaved: run i of every planner, then run i + 1. A slow spell of a shared machine then falls
  // on every planner alike, and the ratios between them, which are what the tables compare, hold.
  ProgressLine progress(!options.quiet, info.runs);
  auto lastWrite = std::chrono::steady_clock::now();
  for (unsigned i = 0; i < info.runs; ++i) {
    const unsigned run = static_cast<unsigned>(i / queries);
    const std::size_t query = firstQuery + i % queries;
    for (auto& planner : results) {
      progress.beginRun(planner.name, i);
      RunRecord record = runner.run(planner.name, run, query);
      progress.endRun(record.solved, !record.solved ? record.status : repairNote(record));
      if (record.solved && recheck) {
        const ContinuousRecheck::Outcome outcome = recheck->check(record.path);
        record.rechecked = outcome.checked;
        if (outcome.failure)
          record.recheckFailure = outcome.failure->what + " in motion " + std::to_string(outcome.failure->motion) +
                                  " at " + std::to_string(outcome.failure->fraction);
      }
      if (!options.savePathsDir.empty()) {
        const std::string stem =
            planner.name + (runner.queries().size() > 1 ? "-q" + std::to_string(query + 1) : std::string()) +
            "-" + std::to_string(run);
        const std::filesystem::path dir(options.savePathsDir);
        if (record.solved) writeMatrixPath((dir / (stem + ".path")).string(), record.path);
        for (std::size_t k = 0; k < record.unprovedPaths.size(); ++k)
          writeMatrixPath((dir / (stem + ".unproved-" + std::to_string(k + 1) + ".path")).string(),
                          record.unprovedPaths[k]);
      }
      planner.runs.push_back(std::move(record));
    }
    const auto now = std::chrono::steady_clock::now();
    info.totalDuration = std::chrono::duration<double>(now - wallStart).count();
    // The outputs so far, once a minute: a long benchmark that is stopped keeps its finished rounds.
    if (i + 1 == info.runs || now - lastWrite > std::chrono::minutes(1)) {
      writeOutputs(options, scene, *problem, timeLimit, results, info);
      lastWrite = now;
    }
  }
  progress.finish();

  std::vector<PlannerSummary> summaries;
  for (const auto& planner : results) {
    summaries.push_back(summarize(planner));
    summaries.back().name = displayName(planner.name, options);
  }
  std::ostringstream title;
  title << "rmpd-bench " << options.problem << " (" << toString(problem->space()) << "): " << info.runs
        << " runs per planner" << (queries > 1 ? " (" + std::to_string(options.runs) + " of each of " + std::to_string(queries) + " queries)" : std::string()) << ", " << timeLimit << " s per run, seed " << options.seed
        << "; columns normalised to the best (*); times are medians over every run, an unsolved one at the limit, the rest medians over solved runs; wall time " << info.totalDuration << " s";
  printResultTable(std::cout, title.str(), summaries);
  if (const auto paper = paperTableFor(options.problem)) printPaperTable(std::cout, *paper);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  BenchOptions options;
  try {
    options = parseBenchOptions(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "rmpd-bench: " << e.what() << "\n";
    return 2;
  }
  if (options.help) {
    std::cout << benchUsage();
    return 0;
  }
  try {
    return runBenchmark(options);
  } catch (const std::exception& e) {
    std::cerr << "\nrmpd-bench: error: " << e.what() << "\n";
    return 1;
  }
}
