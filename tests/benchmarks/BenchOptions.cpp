#include "tests/benchmarks/BenchOptions.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace rmpd::bench {

namespace {

std::vector<std::string> splitList(const std::string& flag, const std::string& text) {
  std::vector<std::string> items;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ','))
    if (!item.empty()) items.push_back(item);
  if (items.empty()) throw std::invalid_argument(flag + " needs a comma-separated list, got '" + text + "'");
  return items;
}

std::uint64_t parseUnsigned(const std::string& flag, const std::string& text, std::uint64_t minimum) {
  std::uint64_t value = 0;
  const char* last = text.data() + text.size();
  const auto result = std::from_chars(text.data(), last, value);
  if (text.empty() || result.ec != std::errc() || result.ptr != last)
    throw std::invalid_argument(flag + " needs a non-negative integer, got '" + text + "'");
  if (value < minimum)
    throw std::invalid_argument(flag + " must be at least " + std::to_string(minimum) + ", got " + text);
  return value;
}

double parsePositiveSeconds(const std::string& flag, const std::string& text) {
  double value = 0.0;
  const char* last = text.data() + text.size();
  const auto result = std::from_chars(text.data(), last, value);
  if (text.empty() || result.ec != std::errc() || result.ptr != last || !std::isfinite(value) || value <= 0.0)
    throw std::invalid_argument(flag + " needs a positive number of seconds, got '" + text + "'");
  return value;
}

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

}  // namespace

BenchOptions parseBenchOptions(int argc, const char* const* argv) {
  BenchOptions options;
  bool plannersGiven = false;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(flag + " needs a value");
      return argv[++i];
    };
    if (flag == "--help" || flag == "-h") {
      options.help = true;
    } else if (flag == "--problem") {
      options.problem = value();
    } else if (flag == "--planners") {
      options.planners = splitList(flag, value());
      plannersGiven = true;
    } else if (flag == "--runs") {
      options.runs = static_cast<unsigned>(parseUnsigned(flag, value(), 1));
    } else if (flag == "--time") {
      options.timeLimit = parsePositiveSeconds(flag, value());
    } else if (flag == "--seed") {
      options.seed = parseUnsigned(flag, value(), 0);
    } else if (flag == "--margin") {
      const std::string text = value();
      char* end = nullptr;
      options.margin = std::strtod(text.c_str(), &end);
      if (end == text.c_str() || *end != '\0' || !std::isfinite(options.margin) || options.margin < 0.0)
        throw std::invalid_argument("--margin needs a finite distance of at least 0, got '" + text + "'");
    } else if (flag == "--instances") {
      options.instances = static_cast<unsigned>(parseUnsigned(flag, value(), 1));
    } else if (flag == "--optimize-until-limit") {
      const std::string text = value();
      options.optimizeUntilLimit = text == "none" ? std::vector<std::string>{} : splitList(flag, text);
    } else if (flag == "--param") {
      addPlannerParam(options, flag, value());
    } else if (flag == "--json") {
      options.jsonFile = value();
    } else if (flag == "--log") {
      options.logFile = value();
    } else if (flag == "--plot") {
      options.plotFile = value();
    } else if (flag == "--save-paths") {
      options.savePathsDir = value();
    } else if (flag == "--no-recheck") {
      options.recheck = false;
    } else if (flag == "--quiet") {
      options.quiet = true;
    } else if (flag == "--verbose") {
      options.verbose = true;
    } else {
      throw std::invalid_argument("unknown option '" + flag + "' (see --help)");
    }
  }
  if (options.help) return options;
  if (options.problem.empty()) throw std::invalid_argument("--problem is required (see --help)");
  if (!plannersGiven) throw std::invalid_argument("--planners is required (see --help)");
  for (const auto& [planner, params] : options.plannerParams)
    if (std::find(options.planners.begin(), options.planners.end(), planner) == options.planners.end())
      throw std::invalid_argument("--param names planner '" + planner + "', which is not in --planners");
  return options;
}

std::string benchUsage() {
  return R"(rmpd-bench: the paper's benchmark, every planner through the same Problem, checker and post-processing

usage: rmpd-bench --problem NAME|FILE.cfg --planners LIST [options]

  --problem NAME|FILE     built-in narrow2d, wallhole, corridor, or an OMPL.app rigid-body .cfg
  --planners LIST         comma-separated, e.g. crmpd-rrt,crmpd-par,crmpd,rmpd,rrtconnect,rrt,rrtstar,prm
                          (any registered planner; crmpd-par = best-of-N over the default planner;
                          ompl-rrtconnect = OMPL's RRT-Connect as OMPL.app runs it, the user's baseline)
  --runs R                runs per planner (default 30)
  --time T                seconds per run (default 0.5 for 2D bitmaps, 60 for rigid bodies)
  --seed S                base seed; run i of every planner uses a seed derived from S and i (default 1)
  --instances N           instances of crmpd-par (default 4)
  --margin M              robot padding every planner and post-processing keep (default 0; not on bitmaps)
  --optimize-until-limit LIST
                          planners that keep improving until the time limit (default rrtstar;
                          "none" for none); all others stop at their first exact solution
  --param PLANNER.KEY=VALUE
                          a planner parameter (its declareParam name), repeatable; for crmpd-par it
                          goes to every instance, e.g. --param crmpd-rrt.k=5
  --json FILE             summary: times over every run (unsolved at the limit), path medians over solved runs
  --log FILE              OMPL benchmark log (ompl_benchmark_statistics FILE -d out.db)
  --plot FILE.svg         box plots of time and length; for 2D bitmaps the map with each best path
                          (FILE.html: the same in a page, and for 3D problems each planner's shortest
                          path in the 3D viewer)
  --save-paths DIR        every solved post-processed path as DIR/<planner>-<run>.path
  --no-recheck            skip the independent continuous re-check of every solved path (column
                          "clipped": paths with a motion it cannot prove free / paths re-checked)
  --quiet                 no progress line on stderr
  --verbose               OMPL's informational messages too
)";
}

}  // namespace rmpd::bench
