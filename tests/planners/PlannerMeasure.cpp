// rmpd-planner-measure: success rate, median time, median #CC and median raw length of planners on one
// problem over seeded runs. The planners' owner's measuring tool (profiles, the report's tables); the
// paper's benchmark with post-processing is rmpd-bench (tests/benchmarks).
//
//   rmpd-planner-measure --problem narrow2d|wallhole|corridor|FILE.cfg [--planners a,b,...] [--runs 20]
//                        [--time 10] [--seed 1] [--param key=value ...] [--verbose] [--profile] [--post]
// (PlannerMeasureOptions.cpp; --help lists them). Exit status: 0 measured, 2 a bad command line or any
// failure while measuring.
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/core/CountingValidityChecker.h"
#include "common/planners/PlannerRegistry.h"
#include "common/planners/SeedablePlanner.h"
#include "common/problems/ProblemBuilder.h"
#include "common/problems/SceneLoader.h"
#include "common/tools/PathPostProcessor.h"
#include "tests/planners/PlannerMeasureOptions.h"

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const rmpd::PlannerMeasureOptions o = rmpd::parsePlannerMeasureOptions(argc, argv);
    if (o.help) {
      std::cout << rmpd::plannerMeasureUsage();
      return 0;
    }
    ompl::msg::setLogLevel(o.verbose ? ompl::msg::LOG_DEBUG : ompl::msg::LOG_ERROR);
    const auto build0 = std::chrono::steady_clock::now();
    const auto problem = rmpd::buildProblem(rmpd::loadScene(o.problem));
    const double buildSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - build0).count();
    std::printf("problem %s (%s), built in %.2f s; %u runs, %.1f s limit, seeds %llu..%llu\n", problem->name().c_str(),
                rmpd::toString(problem->space()).c_str(), buildSeconds, o.runs, o.time,
                static_cast<unsigned long long>(o.seed), static_cast<unsigned long long>(o.seed + o.runs - 1));
    if (o.profile) {
      // The cost of one validity check and of one clearance query on uniformly random states.
      auto si = problem->makeSpaceInformation(o.seed);
      auto sampler = si->allocStateSampler();
      std::vector<ob::State*> states(2000);
      for (auto*& s : states) {
        s = si->allocState();
        sampler->sampleUniform(s);
      }
      unsigned valid = 0;
      auto t0 = std::chrono::steady_clock::now();
      for (auto* s : states) valid += si->isValid(s) ? 1 : 0;
      auto t1 = std::chrono::steady_clock::now();
      double sum = 0.0;
      for (auto* s : states) sum += si->getStateValidityChecker()->clearance(s);
      auto t2 = std::chrono::steady_clock::now();
      std::printf("profile: isValid %.1f us, clearance %.1f us per state; %.1f%% of uniform states valid (%g)\n",
                  1e6 * std::chrono::duration<double>(t1 - t0).count() / states.size(),
                  1e6 * std::chrono::duration<double>(t2 - t1).count() / states.size(),
                  100.0 * valid / states.size(), sum);
      for (auto* s : states) si->freeState(s);
    }
    std::printf("%-14s %8s %10s %10s %12s %10s %8s\n", "planner", "solved", "t_med[ms]", "t_max[ms]", "cc_med",
                "len_med", "states");
    for (const auto& name : o.planners) {
      std::vector<double> times, ccs, lengths, counts, postLengths, postTimes, allTimes, allCcs;
      double worst = 0.0;
      unsigned solved = 0, invalid = 0;
      for (unsigned r = 0; r < o.runs; ++r) {
        const std::uint64_t seed = o.seed + r;
        auto si = problem->makeSpaceInformation(seed);
        auto pdef = problem->makeProblemDefinition(si, *problem->defaultQuery());
        auto planner = rmpd::allocatePlanner(name, si);
        if (auto* seedable = dynamic_cast<rmpd::SeedablePlanner*>(planner.get())) seedable->setLocalSeed(seed);
        for (const auto& [key, value] : o.params)
          if (planner->params().hasParam(key) && !planner->params().setParam(key, value))
            throw std::invalid_argument("bad value for " + key);
        planner->setProblemDefinition(pdef);
        planner->setup();
        const auto begin = std::chrono::steady_clock::now();
        const auto status = planner->solve(ob::timedPlannerTerminationCondition(o.time));
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
        const bool ok = status == ob::PlannerStatus::EXACT_SOLUTION;
        allTimes.push_back(seconds);
        allCcs.push_back(static_cast<double>(rmpd::collisionChecks(*si)));
        std::string extra;
        if (ok) {
          auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
          if (!path->check()) ++invalid;
          ++solved;
          times.push_back(seconds);
          worst = std::max(worst, seconds);
          ccs.push_back(static_cast<double>(rmpd::collisionChecks(*si)));
          lengths.push_back(path->length());
          counts.push_back(static_cast<double>(path->getStateCount()));
          if (o.post) {
            const auto p0 = std::chrono::steady_clock::now();
            const auto processed = rmpd::PathPostProcessor(si, seed).process(*path, ob::plannerNonTerminatingCondition());
            postTimes.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - p0).count());
            postLengths.push_back(processed.path.length());
          }
        }
        if (o.verbose) {
          ob::Planner::PlannerProgressProperties props = planner->getPlannerProgressProperties();
          for (auto& [key, fn] : props) extra += " " + key + "=" + fn();
          std::printf("  %s run %u seed %llu: %s %.3f s cc %llu%s\n", name.c_str(), r,
                      static_cast<unsigned long long>(seed), status.asString().c_str(), seconds,
                      static_cast<unsigned long long>(rmpd::collisionChecks(*si)), extra.c_str());
        }
      }
      std::printf("%-14s %5u/%-3u %10.1f %10.1f %12.0f %10.2f %8.0f%s\n", name.c_str(), solved, o.runs, 1e3 * median(times),
                  1e3 * worst, median(ccs), median(lengths), median(counts),
                  invalid ? ("  (" + std::to_string(invalid) + " paths failed check()!)").c_str() : "");
      std::printf("%-14s all runs: time median %.1f ms, #CC median %.0f\n", "", 1e3 * median(allTimes), median(allCcs));
      if (o.post && !postLengths.empty())
        std::printf("%-14s post-processed: length median %.2f, post-processing median %.1f ms\n", "",
                    median(postLengths), 1e3 * median(postTimes));
      std::fflush(stdout);
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "rmpd-planner-measure: " << e.what() << "\n";
    return 2;
  }
}
