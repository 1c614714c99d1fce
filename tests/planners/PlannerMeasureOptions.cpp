#include "tests/planners/PlannerMeasureOptions.h"

#include <CLI/CLI.hpp>
#include <limits>
#include <memory>
#include <stdexcept>

#include "common/cmdline/CommandLine.h"
#include "common/cmdline/DecimalInteger.h"
#include "common/cmdline/RealInterval.h"

namespace rmpd {

namespace {

using cmdline::DecimalInteger;
using cmdline::RealInterval;

std::unique_ptr<CLI::App> makeApp(PlannerMeasureOptions& options, std::vector<std::string>& params) {
  auto app = std::make_unique<CLI::App>(
      "rmpd-planner-measure: success rate, median time, #CC and raw length of planners on one problem over\n"
      "seeded runs. Medians are over solved runs; a second line gives time and #CC medians over all runs.",
      "rmpd-planner-measure");
  cmdline::useProjectDefaults(*app);
  app->add_option("--problem", options.problem, "narrow2d, wallhole, corridor or an OMPL.app .cfg")
      ->type_name("NAME|FILE")
      ->required();
  app->add_option("--planners", options.planners, "comma-separated (default rmpd,crmpd,crmpd-rrt,rrtconnect)")
      ->type_name("LIST")
      ->delimiter(',');
  app->add_option("--runs", options.runs, "runs per planner, at least 1 (default 20)")
      ->type_name("R")
      ->transform(DecimalInteger())
      ->check(CLI::Range(1u, std::numeric_limits<unsigned>::max()).description(""));
  app->add_option("--time", options.time, "seconds per run, > 0 (default 10)")
      ->type_name("T")
      ->check(RealInterval::positive());
  app->add_option("--seed", options.seed, "run r uses seed S + r (default 1)")
      ->type_name("S")
      ->transform(DecimalInteger());
  app->add_option("--param", params,
                  "a planner parameter, repeatable; set on every planner that declares the key")
      ->type_name("KEY=VALUE")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app->add_flag("--verbose", options.verbose, "every run, with the planner's progress properties");
  app->add_flag("--profile", options.profile,
                "the cost of one validity check and one clearance query on uniform states");
  app->add_flag("--post", options.post,
                "post-process every solution with rmpd::PathPostProcessor (the benchmark's):\n"
                "median post-processed length and post-processing time");
  return app;
}

}  // namespace

PlannerMeasureOptions parsePlannerMeasureOptions(int argc, const char* const* argv) {
  PlannerMeasureOptions options;
  std::vector<std::string> params;
  const auto app = makeApp(options, params);
  if (cmdline::parseCommandLine(*app, argc, argv) == cmdline::ParseOutcome::HELP) {
    options.help = true;
    return options;
  }
  for (const auto& kv : params) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos) throw std::invalid_argument("--param wants key=value, got " + kv);
    options.params[kv.substr(0, eq)] = kv.substr(eq + 1);  // a later value for the same key wins
  }
  return options;
}

std::string plannerMeasureUsage() {
  PlannerMeasureOptions unused;
  std::vector<std::string> params;
  return makeApp(unused, params)->help();
}

}  // namespace rmpd
