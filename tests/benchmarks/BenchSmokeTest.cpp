// The benchmark's smoke test: a few short runs of rmpd-bench on narrow2d and wallhole with every
// registered planner and crmpd-par. Checks the JSON report's schema (every key, every type), that
// the OMPL log goes through ompl_benchmark_statistics, and re-validates every saved path with a
// check of its own: each state in bounds and collision-free through the Problem's Scene and, on mesh
// scenes, every motion proved free by the independent ContinuousRecheck (not sampled: samples, even
// ten times finer than planning, miss a corner clipped between two of them). No timing asserts.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <ompl/base/ScopedState.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unistd.h>

#include "common/planners/PlannerRegistry.h"
#include "common/problems/ProblemBuilder.h"
#include "common/problems/SceneLoader.h"
#include "tests/benchmarks/BenchmarkRunner.h"
#include "tests/benchmarks/ContinuousRecheck.h"
#include "common/tools/MatrixPathFile.h"

namespace fs = std::filesystem;
namespace rb = rmpd::bench;
using Json = nlohmann::ordered_json;

namespace {

constexpr unsigned kRuns = 2;
std::string readFile(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/** Every registered planner that plans in the problem's space (STOMP does not in SE(3)), and
 * crmpd-par. */
std::string allPlanners(const std::string& problemName) {
  const auto problem = rmpd::buildProblem(rmpd::loadScene(problemName));
  const auto space = problem->makeStateSpace();
  std::string list;
  for (const auto& name : rmpd::plannerNames())
    if (rmpd::unsupportedSpace(name, *space).empty()) list += name + ",";
  return list + "crmpd-par";
}

bool onPath(const std::string& program) { return std::system(("command -v " + program + " >/dev/null 2>&1").c_str()) == 0; }

struct SmokeCase {
  std::string problem;
  double timeLimit;
  std::string planners;  ///< empty: every registered planner that plans in its space, and crmpd-par
};

// Readable CTest names instead of the parameter's bytes.
void PrintTo(const SmokeCase& smokeCase, std::ostream* out) { *out << smokeCase.problem; }

class BenchSmoke : public ::testing::TestWithParam<SmokeCase> {
 protected:
  void SetUp() override {
    dir_ = fs::path(testing::TempDir()) / ("rmpd-bench-smoke-" + GetParam().problem + "-" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }

  /** Runs the tool; returns its exit status. */
  int runBench() {
    std::ostringstream command;
    command << RMPD_BENCH_EXE << " --problem " << GetParam().problem << " --planners " << planners() << " --runs "
            << kRuns << " --time " << GetParam().timeLimit << " --seed 7 --instances 2 --quiet"
            << " --json " << dir_ / "report.json" << " --log " << dir_ / "bench.log" << " --plot "
            << dir_ / "plot.svg" << " --save-paths " << dir_ / "paths" << " >" << dir_ / "table.txt" << " 2>"
            << dir_ / "stderr.txt";
    const int status = std::system(command.str().c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  std::string planners() const {
    return GetParam().planners.empty() ? allPlanners(GetParam().problem) : GetParam().planners;
  }
  std::size_t plannerCount() const {
    const std::string list = planners();
    return static_cast<std::size_t>(std::count(list.begin(), list.end(), ',')) + 1;
  }

  fs::path dir_;
};

void expectKeys(const Json& object, const std::set<std::string>& keys, const std::string& what) {
  ASSERT_TRUE(object.is_object()) << what;
  std::set<std::string> seen;
  for (const auto& member : object.items()) {
    EXPECT_TRUE(keys.count(member.key())) << what << " has an unexpected key '" << member.key() << "'";
    EXPECT_TRUE(seen.insert(member.key()).second) << what << " repeats '" << member.key() << "'";
  }
  for (const auto& key : keys) EXPECT_TRUE(seen.count(key)) << what << " lacks '" << key << "'";
}

/** The independent re-check of one saved path: its ends, each state, and every motion proved free. */
void validatePath(const rmpd::Problem& problem, const rb::ContinuousRecheck& recheck,
                  const std::vector<std::vector<double>>& values, const std::string& what) {
  ASSERT_GE(values.size(), 2u) << what;
  const auto si = problem.makeSpaceInformation();
  std::vector<ompl::base::ScopedState<>> states;
  for (std::size_t i = 0; i < values.size(); ++i) {
    ASSERT_EQ(values[i].size(), problem.stateDimension()) << what << " state " << i;
    states.push_back(problem.toState(si, values[i]));
  }
  const auto& query = *problem.defaultQuery();
  EXPECT_LT(si->distance(states.front().get(), problem.toState(si, query.start).get()), 1e-6) << what << ": start";
  EXPECT_LT(si->distance(states.back().get(), problem.toState(si, query.goal).get()), 1e-6) << what << ": goal";
  const std::size_t translation = problem.lowerBounds().size();
  for (std::size_t i = 0; i < states.size(); ++i) {
    for (std::size_t d = 0; d < translation; ++d) {
      const double slack = 1e-9 * (problem.upperBounds()[d] - problem.lowerBounds()[d]);
      EXPECT_TRUE(values[i][d] >= problem.lowerBounds()[d] - slack && values[i][d] <= problem.upperBounds()[d] + slack)
          << what << ": state " << i << " is out of bounds in dimension " << d;
    }
    EXPECT_TRUE(problem.scene()->isCollisionFree(states[i].get())) << what << ": state " << i << " collides";
  }
  const auto outcome = recheck.check(values);
  if (outcome.failure)
    ADD_FAILURE() << what << ": motion " << outcome.failure->motion << " at " << outcome.failure->fraction << ": "
                  << outcome.failure->what;
}

}  // namespace

TEST_P(BenchSmoke, WritesTheReportLogPlotAndValidPaths) {
  const std::string problemName = GetParam().problem;
  const double timeLimit = GetParam().timeLimit;
  ASSERT_EQ(runBench(), 0) << readFile(dir_ / "stderr.txt");

  // The JSON schema of the benchmark issue, key for key and type for type.
  const auto report = Json::parse(readFile(dir_ / "report.json"));
  expectKeys(report, {"problem", "runs", "time_limit", "planners"}, "report");
  ASSERT_FALSE(HasFailure());
  EXPECT_EQ(report.at("problem").get<std::string>(), problemName);
  ASSERT_TRUE(report.at("runs").is_number_integer());
  EXPECT_EQ(report.at("runs").get<std::int64_t>(), kRuns);
  ASSERT_TRUE(report.at("time_limit").is_number_float());
  EXPECT_DOUBLE_EQ(report.at("time_limit").get<double>(), timeLimit);
  const auto& planners = report.at("planners");
  ASSERT_EQ(planners.size(), plannerCount());

  const auto description = rmpd::loadScene(problemName);
  const auto problem = rmpd::buildProblem(description);
  const rb::ContinuousRecheck recheck(description, problem);
  unsigned pathsChecked = 0;
  for (const auto& planner : planners) {
    expectKeys(
        planner,
        {"name", "runs", "solved", "time_median_s", "time_mean_s", "time_slowest_s", "length_median",
         "qsmt_median", "cc_median", "cc_post_median", "cc_proof_median", "clearance_min_median",
         "paths_rechecked", "paths_failing_recheck", "replans", "repairs", "detour_rounds", "polished_runs"},
        "planner entry");
    ASSERT_FALSE(HasFailure());
    ASSERT_TRUE(planner.at("name").is_string());
    const std::string name = planner.at("name").get<std::string>();
    ASSERT_TRUE(planner.at("runs").is_number_integer()) << name;
    ASSERT_TRUE(planner.at("solved").is_number_integer()) << name;
    EXPECT_EQ(planner.at("runs").get<std::int64_t>(), kRuns) << name;
    ASSERT_TRUE(planner.at("repairs").is_number_integer() && planner.at("detour_rounds").is_number_integer())
        << name;
    EXPECT_GE(planner.at("detour_rounds").get<std::int64_t>(), planner.at("repairs").get<std::int64_t>())
        << name << ": every repair draws a round of detours";
    const auto solved = planner.at("solved").get<std::int64_t>();
    EXPECT_GE(solved, 0) << name;
    EXPECT_LE(solved, kRuns) << name;
    ASSERT_TRUE(planner.at("polished_runs").is_number_integer()) << name;
    EXPECT_LE(planner.at("polished_runs").get<std::int64_t>(), solved) << name;
    if (name.rfind("crmpd-par", 0) != 0) {
      EXPECT_EQ(planner.at("polished_runs").get<std::int64_t>(), 0) << name << ": only the race polishes";
    }
    // Times count every run (an unsolved one at the limit), so they are there even without a solution.
    for (const char* key : {"time_median_s", "time_mean_s", "time_slowest_s"}) {
      ASSERT_TRUE(planner.at(key).is_number_float()) << name << "." << key;
      EXPECT_GT(planner.at(key).get<double>(), 0.0) << name << "." << key;
    }
    // Bitmaps have no distance queries, so no clearance; the mesh scenes always do.
    const bool hasDistances = problemName != "narrow2d";
    if (solved > 0 && hasDistances) {
      ASSERT_TRUE(planner.at("clearance_min_median").is_number_float()) << name;
      EXPECT_GT(planner.at("clearance_min_median").get<double>(), 0.0) << name << ": a proved path keeps off the walls";
    } else {
      EXPECT_TRUE(planner.at("clearance_min_median").is_null()) << name;
    }
    for (const char* key : {"length_median", "qsmt_median", "cc_median", "cc_post_median", "cc_proof_median"}) {
      const auto* value = &planner.at(key);
      if (solved == 0) {
        EXPECT_TRUE(value->is_null()) << name << "." << key << " must be null without a solved run";
      } else {
        ASSERT_TRUE(value->is_number_float()) << name << "." << key;
        EXPECT_TRUE(std::isfinite(value->get<double>())) << name << "." << key;
        EXPECT_GE(value->get<double>(), 0.0) << name << "." << key;
      }
    }
    // The bench re-checks every solved mesh path itself; only OMPL.app's sampled paths may fail it.
    const bool sampledBaseline = name == "ompl-rrtconnect";
    EXPECT_EQ(planner.at("paths_rechecked").get<std::int64_t>(), hasDistances ? solved : 0) << name;
    if (!sampledBaseline) {
      EXPECT_EQ(planner.at("paths_failing_recheck").get<std::int64_t>(), 0) << name;
    }
    if (solved > 0) {
      EXPECT_GE(planner.at("cc_median").get<double>(), 1.0) << name;
    }

    // One saved path per solved run, and each one valid.
    long saved = 0;
    for (unsigned run = 0; run < kRuns; ++run) {
      const fs::path file = dir_ / "paths" / (name + "-" + std::to_string(run) + ".path");
      if (!fs::exists(file)) continue;
      ++saved;
      if (sampledBaseline) continue;
      validatePath(*problem, recheck, rmpd::readMatrixPath(file.string()), file.filename().string());
      ++pathsChecked;
    }
    EXPECT_EQ(saved, solved) << name << ": one .path file per solved run";
  }
  std::cout << "[ smoke    ] " << problemName << ": " << pathsChecked << " saved paths re-validated\n"
            << readFile(dir_ / "table.txt");

  const std::string svg = readFile(dir_ / "plot.svg");
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  if (problem->space() == rmpd::SpaceKind::R2 && pathsChecked > 0) {
    EXPECT_NE(svg.find("<polyline"), std::string::npos);
  }

  // The log is OMPL's format: ompl_benchmark_statistics (ompl-demos) turns it into a database.
  const std::string log = readFile(dir_ / "bench.log");
  EXPECT_EQ(log.rfind("OMPL version", 0), 0u);
  if (!onPath("ompl_benchmark_statistics") || !onPath("python3")) {
    GTEST_SKIP() << "ompl_benchmark_statistics (Debian package ompl-demos) is not installed: log not converted";
  }
  const fs::path db = dir_ / "bench.db";
  const std::string convert = "ompl_benchmark_statistics " + (dir_ / "bench.log").string() + " -d " + db.string() +
                              " >" + (dir_ / "stats.txt").string() + " 2>&1";
  ASSERT_EQ(std::system(convert.c_str()), 0) << readFile(dir_ / "stats.txt");
  const std::string count = "python3 -c \"import sqlite3,sys; c=sqlite3.connect(sys.argv[1]); "
                            "print(c.execute('select count(*) from runs').fetchone()[0])\" " +
                            db.string() + " >" + (dir_ / "count.txt").string();
  ASSERT_EQ(std::system(count.c_str()), 0);
  EXPECT_EQ(std::stoul(readFile(dir_ / "count.txt")), planners.size() * kRuns);
}

// Every planner on narrow2d at the paper's 0.5 s and on wallhole (SE3) with a short limit: failures
// are allowed, only the outputs' form and the paths' validity are asserted. corridor with two
// planners that solve it within seconds, so that SE(3) paths are re-validated too, and OMPL.app's
// RRT-Connect, whose sampled paths are counted by the bench's re-check but may fail it.
INSTANTIATE_TEST_SUITE_P(Problems, BenchSmoke,
                         ::testing::Values(SmokeCase{"narrow2d", 0.5, ""}, SmokeCase{"wallhole", 1.0, ""},
                                           SmokeCase{"corridor", 5.0, "rrtconnect,crmpd-rrt,ompl-rrtconnect"}),
                         [](const auto& test) { return test.param.problem; });

TEST(BenchRunner, SetsPlannerParametersAndNamesABadOne) {
  const auto problem = rmpd::buildProblem(rmpd::loadScene("narrow2d"));
  rb::BenchmarkRunner::Settings settings;
  settings.plannerParams["crmpd-rrt"]["k"] = "5";
  settings.plannerParams["crmpd-par"]["k"] = "7";
  const rb::BenchmarkRunner runner(problem, settings);
  EXPECT_NO_THROW(runner.checkPlannerParameters("crmpd-rrt"));
  EXPECT_EQ(runner.plannerSettings("crmpd-rrt").at("k"), "5");
  EXPECT_EQ(runner.plannerSettings("crmpd-par").at("k"), "7");
  EXPECT_TRUE(runner.run("crmpd-rrt", 0).solved);

  settings.plannerParams["rrt"]["no_such_key"] = "1";
  settings.plannerParams["crmpd-rrt"]["k"] = "0";
  const rb::BenchmarkRunner bad(problem, settings);
  try {
    bad.checkPlannerParameters("rrt");
    ADD_FAILURE() << "an unknown parameter was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_key"), std::string::npos) << e.what();
  }
  try {
    bad.checkPlannerParameters("crmpd-rrt");
    ADD_FAILURE() << "a rejected value was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'k'"), std::string::npos) << e.what();
  }
  // The runs apply them too, not only the up-front check: a rejected value stops a run of each kind.
  EXPECT_THROW(bad.run("crmpd-rrt", 0), std::invalid_argument);
  settings.plannerParams["crmpd-par"]["k"] = "0";
  const rb::BenchmarkRunner badParallel(problem, settings);
  const auto parallel = badParallel.run("crmpd-par", 0);
  EXPECT_FALSE(parallel.solved);
  EXPECT_NE(parallel.status.find("'k'"), std::string::npos) << parallel.status;
}
