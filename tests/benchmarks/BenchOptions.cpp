#include "tests/benchmarks/BenchOptions.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <limits>
#include <memory>
#include <stdexcept>

#include "common/cmdline/CommandLine.h"
#include "common/cmdline/DecimalInteger.h"
#include "common/cmdline/RealInterval.h"

namespace rmpd::bench {

namespace {

using cmdline::DecimalInteger;
using cmdline::RealInterval;

/** "PLANNER.KEY=VALUE" into options.plannerParams. Planner names have no '.', keys no '='. */
void addPlannerParam(BenchOptions& options, const std::string& flag, const std::string& text) {
  const auto dot = text.find('.');
  const auto equals = text.find('=', dot == std::string::npos ? 0 : dot);
  if (dot == std::string::npos || dot == 0 || equals == std::string::npos || equals == dot + 1)
    throw std::invalid_argument(flag + " needs PLANNER.KEY=VALUE (e.g. crmpd-rrt.k=5), got '" + text + "'");
  const std::string planner = text.substr(0, dot);
  const std::string key = text.substr(dot + 1, equals - dot - 1);
  auto& params = options.plannerParams[planner];
  if (params.count(key)) throw std::invalid_argument(flag + " sets " + planner + "." + key + " twice");
  params[key] = text.substr(equals + 1);
}

/** Texts and counts that parseBenchOptions() turns into BenchOptions once CLI11 is done. */
struct Pending {
  std::vector<std::string> optimizeUntilLimit;
  std::vector<std::string> params;
};

/** rmpd-bench's options, bound to `options`; the help texts are its --help. */
std::unique_ptr<CLI::App> makeApp(BenchOptions& options, Pending& pending) {
  auto app = std::make_unique<CLI::App>(
      "rmpd-bench: the paper's benchmark, every planner through the same Problem, checker and "
      "post-processing",
      "rmpd-bench");
  cmdline::useProjectDefaults(*app);
  app->add_option("--problem", options.problem,
                  "built-in narrow2d, wallhole, corridor, or an OMPL.app rigid-body .cfg")
      ->type_name("NAME|FILE")
      ->required();
  app->add_option("--planners", options.planners,
                  "comma-separated, e.g. crmpd-rrt,crmpd-par,crmpd,rmpd,rrtconnect,rrt,rrtstar,prm\n"
                  "(any registered planner; crmpd-par = best-of-N over the default planner;\n"
                  "ompl-rrtconnect = OMPL's RRT-Connect as OMPL.app runs it, the user's baseline)")
      ->type_name("LIST")
      ->delimiter(',')
      ->required();
  app->add_option("--runs", options.runs,
                  "runs per planner, at least 1 (default 30); of every query, for a problem with several")
      ->type_name("R")
      ->transform(DecimalInteger())
      ->check(CLI::Range(1u, std::numeric_limits<unsigned>::max()).description(""));
  app->add_option_function<unsigned>(
         "--query", [&options](const unsigned& q) { options.query = q; },
         "only query Q (from 1) of a problem with several (the pruning problem's 13)")
      ->type_name("Q")
      ->transform(DecimalInteger())
      ->check(CLI::Range(1u, std::numeric_limits<unsigned>::max()).description(""));
  app->add_option_function<double>(
         "--time", [&options](const double& t) { options.timeLimit = t; },
         "seconds per run, > 0 (default 0.5 for 2D bitmaps, 60 for rigid bodies, 5 for arms)")
      ->type_name("T")
      ->check(RealInterval::positive());
  app->add_option("--seed", options.seed,
                  "base seed; run i of every planner uses a seed derived from S and i (default 1)")
      ->type_name("S")
      ->transform(DecimalInteger());
  app->add_option("--instances", options.instances, "instances of crmpd-par, at least 1 (default 4)")
      ->type_name("N")
      ->transform(DecimalInteger())
      ->check(CLI::Range(1u, std::numeric_limits<unsigned>::max()).description(""));
  app->add_option("--margin", options.margin,
                  "robot padding every planner and post-processing keep, >= 0 (default 0; not on bitmaps)")
      ->type_name("M")
      ->check(RealInterval::closed(0.0));
  app->add_option("--optimize-until-limit", pending.optimizeUntilLimit,
                  "planners that keep improving until the time limit (default rrtstar;\n"
                  "\"none\" for none); all others stop at their first exact solution")
      ->type_name("LIST")
      ->delimiter(',');
  app->add_option("--param", pending.params,
                  "a planner parameter (its declareParam name), repeatable; for crmpd-par it\n"
                  "goes to every instance, e.g. --param crmpd-rrt.k=5")
      ->type_name("PLANNER.KEY=VALUE")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app->add_option("--json", options.jsonFile,
                  "summary: times over every run (unsolved at the limit), path medians over solved runs")
      ->type_name("FILE");
  app->add_option("--log", options.logFile, "OMPL benchmark log (ompl_benchmark_statistics FILE -d out.db)")
      ->type_name("FILE");
  app->add_option("--plot", options.plotFile,
                  "box plots of time and length; for 2D bitmaps the map with each best path\n"
                  "(FILE.html: the same in a page, and for 3D problems each planner's shortest\n"
                  "path in the 3D viewer)")
      ->type_name("FILE.svg");
  app->add_option("--save-paths", options.savePathsDir,
                  "every solved post-processed path as DIR/<planner>-<run>.path, and a raw path\n"
                  "post-processing could not prove as DIR/<planner>-<run>.unproved-<k>.path")
      ->type_name("DIR");
  app->add_flag_callback(
      "--no-recheck", [&options] { options.recheck = false; },
      "skip the independent continuous re-check of every solved path (column\n"
      "\"clipped\": paths with a motion it cannot prove free / paths re-checked)");
  app->add_flag("--quiet", options.quiet, "no progress line on stderr");
  app->add_flag("--verbose", options.verbose, "OMPL's informational messages too");
  return app;
}

}  // namespace

BenchOptions parseBenchOptions(int argc, const char* const* argv) {
  BenchOptions options;
  Pending pending;
  const auto app = makeApp(options, pending);
  if (cmdline::parseCommandLine(*app, argc, argv) == cmdline::ParseOutcome::HELP) {
    options.help = true;
    return options;
  }
  // CLI11 drops a list's empty items: ",," is no planner at all.
  if (options.planners.empty()) throw std::invalid_argument("--planners needs a comma-separated list");
  if (app->count("--optimize-until-limit") > 0) {
    if (pending.optimizeUntilLimit == std::vector<std::string>{"none"})
      options.optimizeUntilLimit.clear();
    else if (pending.optimizeUntilLimit.empty())
      throw std::invalid_argument("--optimize-until-limit needs a comma-separated list or none");
    else
      options.optimizeUntilLimit = pending.optimizeUntilLimit;
  }
  for (const auto& param : pending.params) addPlannerParam(options, "--param", param);
  for (const auto& [planner, params] : options.plannerParams)
    if (std::find(options.planners.begin(), options.planners.end(), planner) == options.planners.end())
      throw std::invalid_argument("--param names planner '" + planner + "', which is not in --planners");
  return options;
}

std::string benchUsage() {
  BenchOptions unused;
  Pending pending;
  return makeApp(unused, pending)->help();
}

double defaultTimeLimit(SpaceKind space) {
  switch (space) {
    case SpaceKind::R2:
      return kDefaultTimeBitmap;
    case SpaceKind::JOINTS:
      return kDefaultTimeArm;
    case SpaceKind::SE2:
    case SpaceKind::SE3:
      break;
  }
  return kDefaultTimeRigidBody;
}

}  // namespace rmpd::bench
