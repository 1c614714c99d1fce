// Unit tests of the bench's parts that need no planner: JSON, options, statistics, path files.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <iterator>
#include <map>
#include <sstream>
#include <limits>
#include <stdexcept>
#include <vector>

#include "tests/cmdline/CommandLineForTest.h"
#include "common/problems/SceneLoader.h"
#include "tests/benchmarks/BenchOptions.h"
#include "tests/benchmarks/HtmlPlot.h"
#include "tests/benchmarks/JsonReport.h"
#include "common/tools/MatrixPathFile.h"
#include "tests/benchmarks/PlannerSummary.h"
#include "tests/benchmarks/ResultTable.h"

namespace rb = rmpd::bench;
using Json = nlohmann::ordered_json;

namespace {

rb::BenchOptions parse(std::vector<const char*> args) {
  return rmpd::test::parseCommandLine(rb::parseBenchOptions, "rmpd-bench", std::move(args));
}

std::string parseError(std::vector<const char*> args) {
  return rmpd::test::commandLineError(rb::parseBenchOptions, "rmpd-bench", std::move(args));
}

}  // namespace

TEST(BenchJson, ReportHasNullMediansWithoutSolvedRuns) {
  rb::PlannerSummary none;
  none.name = "rrt";
  none.runs = 3;
  const auto report = Json::parse(rb::makeJsonReport("narrow2d", 3, 0.5, {none}).dump());
  const auto& planner = report.at("planners").at(0);
  EXPECT_EQ(planner.at("solved").get<std::int64_t>(), 0);
  for (const char* key : {"time_median_s", "time_mean_s", "length_median", "qsmt_median", "cc_median"})
    EXPECT_TRUE(planner.at(key).is_null()) << key;
  EXPECT_TRUE(report.at("time_limit").is_number_float());
}

TEST(BenchJson, WritesRealsWithAPointSoThatReadersTypeThemAsFloats) {
  rb::PlannerSummary one;
  one.name = "rrt";
  one.runs = 30;
  one.solved = 30;
  one.timeMedian = 12.0;
  one.timeMean = std::numeric_limits<double>::quiet_NaN();
  const std::string text = rb::makeJsonReport("narrow2d", 30, 30.0, {one}).dump(2);
  EXPECT_NE(text.find("\"time_limit\": 30.0"), std::string::npos) << text;
  EXPECT_NE(text.find("\"runs\": 30,"), std::string::npos) << text;
  EXPECT_NE(text.find("\"time_median_s\": 12.0"), std::string::npos) << text;
  EXPECT_NE(text.find("\"time_mean_s\": null"), std::string::npos) << "JSON has no NaN: " << text;
  EXPECT_LT(text.find("\"problem\""), text.find("\"planners\"")) << "keys in the schema's order";
}

TEST(BenchOptions, ParsesTheFlags) {
  const auto options = parse({"--problem", "narrow2d", "--planners", "rrt,crmpd-par", "--runs", "5", "--time",
                              "0.25", "--seed", "9", "--instances", "3", "--json", "out.json"});
  EXPECT_EQ(options.problem, "narrow2d");
  EXPECT_EQ(options.planners, (std::vector<std::string>{"rrt", "crmpd-par"}));
  EXPECT_EQ(options.runs, 5u);
  EXPECT_DOUBLE_EQ(*options.timeLimit, 0.25);
  EXPECT_EQ(options.seed, 9u);
  EXPECT_EQ(options.instances, 3u);
  EXPECT_EQ(options.jsonFile, "out.json");
  EXPECT_FALSE(parse({"--problem", "x", "--planners", "rrt"}).timeLimit.has_value());
}

TEST(BenchOptions, NamesTheBadFlag) {
  EXPECT_NE(parseError({"--problem", "x", "--planners", "rrt", "--runs", "0"}).find("--runs"), std::string::npos);
  EXPECT_NE(parseError({"--problem", "x", "--planners", "rrt", "--time", "-1"}).find("--time"), std::string::npos);
  EXPECT_NE(parseError({"--problem", "x", "--planners", "rrt", "--bogus"}).find("--bogus"), std::string::npos);
  EXPECT_NE(parseError({"--planners", "rrt"}).find("--problem"), std::string::npos);
  EXPECT_NE(parseError({"--problem", "x"}).find("--planners"), std::string::npos);
  EXPECT_NE(parseError({"--problem", "x", "--planners", "rrt", "--json"}).find("--json"), std::string::npos);
}

TEST(BenchOptions, ReadsListsRangesAndHelp) {
  const auto none = parse({"--problem", "x", "--planners", "rrt,,prm", "--optimize-until-limit", "none"});
  EXPECT_EQ(none.planners, (std::vector<std::string>{"rrt", "prm"}));
  EXPECT_TRUE(none.optimizeUntilLimit.empty());
  EXPECT_EQ(parse({"--problem", "x", "--planners", "rrt"}).optimizeUntilLimit,
            (std::vector<std::string>{"rrtstar"}));
  EXPECT_EQ(
      parse({"--problem", "x", "--planners", "rrt", "--optimize-until-limit", "rrt,prm"}).optimizeUntilLimit,
      (std::vector<std::string>{"rrt", "prm"}));
  EXPECT_EQ(parse({"--problem", "x", "--planners", "rrt", "--runs", "010"}).runs, 10u);  // decimal, not octal
  EXPECT_NE(parseError({"--problem", "x", "--planners", "rrt", "--seed", "-1"}).find("--seed"),
            std::string::npos);
  EXPECT_NE(parseError({"--problem", "x", "--planners", "rrt", "--margin", "-0.1"}).find("--margin"),
            std::string::npos);
  EXPECT_NE(parseError({"--problem", "x", "--planners", "rrt", "--time", "nan"}).find("--time"),
            std::string::npos);
  EXPECT_NE(parseError({"--problem", "x", "--planners", ","}).find("--planners"), std::string::npos);
  EXPECT_TRUE(parse({"--help"}).help);  // no --problem needed
  EXPECT_NE(rb::benchUsage().find("--optimize-until-limit"), std::string::npos);
}

TEST(BenchOptions, ParsesPlannerParameters) {
  const auto options = parse({"--problem", "x", "--planners", "crmpd-rrt,crmpd-par", "--param",
                              "crmpd-rrt.k=5", "--param", "crmpd-par.range=0.5=x"});
  EXPECT_EQ(options.plannerParams.at("crmpd-rrt").at("k"), "5");
  EXPECT_EQ(options.plannerParams.at("crmpd-par").at("range"), "0.5=x");  // the value may hold '='
}

TEST(BenchOptions, NamesTheBadPlannerParameter) {
  const std::vector<const char*> base = {"--problem", "x", "--planners", "rrt", "--param"};
  const auto errorFor = [&](const char* param) {
    auto args = base;
    args.push_back(param);
    return parseError(args);
  };
  EXPECT_NE(errorFor("rrt").find("PLANNER.KEY=VALUE"), std::string::npos);
  EXPECT_NE(errorFor("rrt.range").find("PLANNER.KEY=VALUE"), std::string::npos);
  EXPECT_NE(errorFor(".range=1").find("PLANNER.KEY=VALUE"), std::string::npos);
  EXPECT_NE(errorFor("rrt.=1").find("PLANNER.KEY=VALUE"), std::string::npos);
  EXPECT_NE(errorFor("prm.max_nearest_neighbors=8").find("'prm', which is not in --planners"), std::string::npos);
  EXPECT_NE(parseError({"--problem", "x", "--planners", "rrt", "--param", "rrt.range=1", "--param", "rrt.range=2"})
                .find("rrt.range twice"),
            std::string::npos);
}

TEST(BenchSummary, TimesOverEveryRunAtTheLimitAndPathMetricsOverSolvedRuns) {
  rb::PlannerRuns planner;
  planner.name = "p";
  for (double t : {3.0, 1.0, 2.0, 10.0}) {
    rb::RunRecord run;
    run.solved = t < 5.0;
    run.time = t;
    run.length = 2 * t;
    run.qsmt = t / 10;
    run.collisionChecks = static_cast<std::uint64_t>(100 * t);
    planner.runs.push_back(run);
  }
  const auto summary = rb::summarize(planner);
  EXPECT_EQ(summary.runs, 4u);
  EXPECT_EQ(summary.solved, 3u);
  EXPECT_DOUBLE_EQ(*summary.timeMedian, 2.5);  // the unsolved run counts at its time (the limit)
  EXPECT_DOUBLE_EQ(*summary.timeMean, 4.0);
  EXPECT_DOUBLE_EQ(*summary.timeSlowest, 10.0);
  EXPECT_DOUBLE_EQ(*summary.lengthMedian, 4.0);
  EXPECT_DOUBLE_EQ(*summary.ccMedian, 200.0);
  EXPECT_DOUBLE_EQ(*rb::median({4.0, 1.0, 3.0, 2.0}), 2.5);
  EXPECT_FALSE(rb::median({}).has_value());
}

TEST(BenchResultTable, NormalisesAStraightLinesQsmtAsZeroNotAsTheRoundingItCarries) {
  rb::PlannerSummary straight;
  straight.name = "straight";
  straight.lengthMedian = 14.0;
  straight.qsmtMedian = 3e-14;
  rb::PlannerSummary alsoStraight = straight;
  alsoStraight.name = "also-straight";
  alsoStraight.qsmtMedian = 5e-14;
  rb::PlannerSummary bent = straight;
  bent.name = "bent";
  bent.qsmtMedian = 0.02;
  std::ostringstream out;
  rb::printResultTable(out, "title", {straight, alsoStraight, bent});
  std::istringstream lines(out.str());
  std::string line;
  std::map<std::string, std::vector<std::string>> columns;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::vector<std::string> row{std::istream_iterator<std::string>(words), std::istream_iterator<std::string>()};
    if (!row.empty()) columns[row[0]] = row;
  }
  // name, Time, Length, q_smt: the planners have no time, so Time reads "-".
  EXPECT_EQ(columns.at("straight")[3], "1.00*");
  EXPECT_EQ(columns.at("also-straight")[3], "1.00*");
  EXPECT_EQ(columns.at("bent")[3], "inf");
}

TEST(BenchPathFile, RoundTripsExactly) {
  const std::vector<std::vector<double>> path = {{0.1, -2.5, 1e-12, 0.0, 0.0, 0.7071067811865476, 0.7071067811865476},
                                                 {1.0 / 3.0, 2.0, 3.0, 0.0, 0.0, 0.0, 1.0}};
  const auto file = (std::filesystem::path(testing::TempDir()) / "rmpd-bench-roundtrip.path").string();
  rmpd::writeMatrixPath(file, path);
  EXPECT_EQ(rmpd::readMatrixPath(file), path);
  std::filesystem::remove(file);
  EXPECT_THROW(rmpd::readMatrixPath(file), std::runtime_error);
}

// The HTML plot holds the SVG box plots and, for a 3D problem, the viewer page with each planner's
// shortest path in a frame's srcdoc (quotes escaped, so the attribute ends where the page does).
TEST(BenchHtmlPlot, HoldsTheBoxPlotsAndTheViewerWithEachPlannersShortestPath) {
  const rmpd::SceneDescription scene = rmpd::builtinScene("wallhole");
  rb::PlotInput input;
  input.title = "wallhole";
  input.timeLimit = 10.0;
  rb::PlannerRuns runs;
  runs.name = "crmpd-rrt";
  for (double length : {7.5, 6.9}) {
    rb::RunRecord run;
    run.solved = true;
    run.length = length;
    run.time = 0.1;
    run.path = {scene.defaultQuery->start, scene.defaultQuery->goal};
    runs.runs.push_back(run);
  }
  input.planners.push_back(runs);
  const std::string html = rb::renderHtmlPlot(input, scene);
  EXPECT_NE(html.find("<svg"), std::string::npos);
  const std::string open = "<iframe srcdoc=\"";
  const auto frame = html.find(open);
  ASSERT_NE(frame, std::string::npos);
  const auto end = html.find("\"></iframe>", frame + open.size());
  ASSERT_NE(end, std::string::npos);
  const std::string srcdoc = html.substr(frame + open.size(), end - frame - open.size());
  EXPECT_EQ(srcdoc.find('"'), std::string::npos) << "an unescaped quote ends the attribute early";
  EXPECT_NE(srcdoc.find("crmpd-rrt"), std::string::npos);
  EXPECT_NE(srcdoc.find("6.9"), std::string::npos) << "the shortest run's length";
}
