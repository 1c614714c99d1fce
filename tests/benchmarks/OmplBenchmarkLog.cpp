#include "tests/benchmarks/OmplBenchmarkLog.h"

#include <ompl/config.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/tools/benchmark/MachineSpecs.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace rmpd::bench {

namespace {

std::string realText(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return "inf";
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

/** Gives the bench access to Benchmark's experiment record, so that OMPL's own writer formats it. */
class ExperimentLogWriter : public ompl::tools::Benchmark {
 public:
  explicit ExperimentLogWriter(ompl::geometric::SimpleSetup& setup) : ompl::tools::Benchmark(setup) {}
  CompleteExperiment& experiment() { return exp_; }
};

ompl::tools::Benchmark::RunProperties runProperties(const RunRecord& run) {
  ompl::tools::Benchmark::RunProperties properties;
  properties["time REAL"] = realText(run.time);
  properties["solved BOOLEAN"] = std::to_string(static_cast<int>(run.solved));
  properties["status ENUM"] = std::to_string(run.statusCode);
  properties["first solution time REAL"] = realText(run.firstSolutionTime);
  properties["planning time REAL"] = realText(run.planningTime);
  properties["simplification time REAL"] = realText(run.postProcessingTime);
  properties["solution length REAL"] = realText(run.rawLength);
  properties["simplified solution length REAL"] = realText(run.length);
  properties["simplified solution qsmt REAL"] = realText(run.qsmt);
  properties["collision checks INTEGER"] = std::to_string(run.collisionChecks);
  properties["replans INTEGER"] = std::to_string(run.replans);
  properties["repairs INTEGER"] = std::to_string(run.repairs);
  properties["detour rounds INTEGER"] = std::to_string(run.detourRounds);
  properties["polished BOOLEAN"] = std::to_string(static_cast<int>(run.polished));
  // Which of the problem's queries, from 1 (as --query counts them): the pruning problem has 13.
  properties["query index INTEGER"] = std::to_string(run.query + 1);
  // One token: the log separates values by "; " and the database's column is a plain string.
  std::string stage = run.postProcessingStage.empty() ? "none" : run.postProcessingStage;
  for (char& c : stage)
    if (c == ' ' || c == ';') c = '_';
  properties["simplification stage VARCHAR(32)"] = stage;
  return properties;
}

}  // namespace

void writeOmplBenchmarkLog(const std::string& file, const Problem& problem, const ExperimentInfo& info,
                           const std::vector<PlannerRuns>& planners) {
  const auto si = problem.makeSpaceInformation(info.seed);
  ompl::geometric::SimpleSetup setup(si);
  ExperimentLogWriter writer(setup);
  auto& experiment = writer.experiment();
  experiment.name = info.name;
  experiment.maxTime = info.timeLimit;
  experiment.maxMem = 0.0;  // not limited
  experiment.runCount = info.runs;
  experiment.totalDuration = info.totalDuration;
  experiment.seed = static_cast<std::uint_fast32_t>(info.seed);
  experiment.host = ompl::machine::getHostname();
  experiment.cpuInfo = ompl::machine::getCPUInfo();
  experiment.parameters = info.parameters;
  std::ostringstream setupText;
  setupText << "problem " << problem.name() << " (" << toString(problem.space()) << ")\n";
  si->printSettings(setupText);
  experiment.setupInfo = setupText.str();
  experiment.startTime = info.startTime;

  for (const auto& planner : planners) {
    ompl::tools::Benchmark::PlannerExperiment entry;
    entry.name = "geometric_" + planner.name;  // the prefix Planner Arena strips
    entry.common = planner.settings;
    for (const auto& run : planner.runs) entry.runs.push_back(runProperties(run));
    experiment.planners.push_back(std::move(entry));
  }
  std::ostringstream log;
  if (!writer.saveResultsToStream(log)) throw std::runtime_error("cannot format the OMPL log '" + file + "'");
  std::string text = log.str();
  // Debian's OMPL 1.5.2 defines OMPL_VERSION as "", so the writer's first line lacks the version
  // that Planner Arena reads; put it back from the numeric macros.
  const std::string versionLine = "OMPL version \n";
  if (text.rfind(versionLine, 0) == 0)
    text.replace(0, versionLine.size(), "OMPL version " + std::to_string(OMPL_MAJOR_VERSION) + "." +
                                            std::to_string(OMPL_MINOR_VERSION) + "." +
                                            std::to_string(OMPL_PATCH_VERSION) + "\n");
  std::ofstream out(file, std::ios::trunc);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write the OMPL log '" + file + "'");
}

}  // namespace rmpd::bench
