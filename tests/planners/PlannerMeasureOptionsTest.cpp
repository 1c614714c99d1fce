// rmpd-planner-measure's command line: defaults, lists, --param, ranges, --help.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "tests/cmdline/CommandLineForTest.h"
#include "tests/planners/PlannerMeasureOptions.h"

namespace {

rmpd::PlannerMeasureOptions parse(std::vector<const char*> args) {
  return rmpd::test::parseCommandLine(rmpd::parsePlannerMeasureOptions, "rmpd-planner-measure", std::move(args));
}

std::string parseError(std::vector<const char*> args) {
  return rmpd::test::commandLineError(rmpd::parsePlannerMeasureOptions, "rmpd-planner-measure", std::move(args));
}

TEST(PlannerMeasureOptions, ParsesTheOptionsAndKeepsTheDefaults) {
  const auto defaults = parse({"--problem", "narrow2d"});
  EXPECT_EQ(defaults.planners, (std::vector<std::string>{"rmpd", "crmpd", "crmpd-rrt", "rrtconnect"}));
  EXPECT_EQ(defaults.runs, 20u);
  EXPECT_DOUBLE_EQ(defaults.time, 10.0);
  EXPECT_EQ(defaults.seed, 1u);
  const auto o = parse({"--problem", "wallhole", "--planners", "rrt,prm", "--runs", "3", "--time", "0.5",
                        "--seed", "9", "--param", "range=2", "--param", "k=a=b", "--param", "range=3",
                        "--verbose", "--profile", "--post"});
  EXPECT_EQ(o.problem, "wallhole");
  EXPECT_EQ(o.planners, (std::vector<std::string>{"rrt", "prm"}));
  EXPECT_EQ(o.runs, 3u);
  EXPECT_DOUBLE_EQ(o.time, 0.5);
  EXPECT_EQ(o.seed, 9u);
  EXPECT_EQ(o.params.at("range"), "3");  // the later value wins, as before
  EXPECT_EQ(o.params.at("k"), "a=b");
  EXPECT_TRUE(o.verbose && o.profile && o.post);
}

TEST(PlannerMeasureOptions, NamesTheBadOption) {
  EXPECT_NE(parseError({}).find("--problem is required"), std::string::npos);
  EXPECT_NE(parseError({"--problem", "x", "--runs", "-1"}).find("--runs"), std::string::npos);
  EXPECT_NE(parseError({"--problem", "x", "--runs", "0"}).find("--runs"), std::string::npos);
  EXPECT_NE(parseError({"--problem", "x", "--time", "5s"}).find("--time: expects a number, got '5s'"),
            std::string::npos);
  EXPECT_NE(parseError({"--problem", "x", "--param", "range"}).find("key=value"), std::string::npos);
  EXPECT_NE(parseError({"--problem", "x", "--frob"}).find("--frob"), std::string::npos);
  EXPECT_TRUE(parse({"--help"}).help);
  EXPECT_NE(rmpd::plannerMeasureUsage().find("--profile"), std::string::npos);
}

}  // namespace
