// The CLI's parsing and output, without DDS: argument forms, JSON keys and types, path files.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>

#include "client/cli/CliArguments.h"
#include "client/cli/ResultJson.h"
#include "common/tools/MatrixPathFile.h"
#include "tests/integration/Json.h"

namespace {

using rmpd::CliArguments;
using rmpd::parseCliArguments;
using rmpd::UsageError;
using rmpd::test::Json;
using rmpd::test::parseJson;

std::string usageMessage(const std::vector<std::string>& args) {
  try {
    parseCliArguments(args);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(CliArguments, ParsesScenePut) {
  const auto a = parseCliArguments({"--domain", "7", "scene", "put", "builtin:wallhole", "--name", "w"});
  EXPECT_EQ(a.command, CliArguments::Command::SCENE_PUT);
  EXPECT_EQ(a.domain, 7);
  EXPECT_EQ(a.sceneSpec, "builtin:wallhole");
  EXPECT_EQ(a.sceneName, "w");
  EXPECT_FALSE(a.sceneVersion.has_value());
}

TEST(CliArguments, ParsesEveryPlanOption) {
  const auto a = parseCliArguments({"--domain",
                                    "3",
                                    "plan",
                                    "--scene",
                                    "wallhole",
                                    "--start",
                                    "1 2 3 0 0 0 1",
                                    "--goal",
                                    "4,5,6,0,0,0,1",
                                    "--planner",
                                    "crmpd",
                                    "--instances",
                                    "4",
                                    "--time",
                                    "2.5",
                                    "--objective",
                                    "smoothness",
                                    "--seed",
                                    "42",
                                    "--json",
                                    "--out",
                                    "p.path"});
  EXPECT_EQ(a.command, CliArguments::Command::PLAN);
  EXPECT_EQ(a.scene, "wallhole");
  EXPECT_EQ(a.start, (std::vector<double>{1, 2, 3, 0, 0, 0, 1}));
  EXPECT_EQ(a.goal, (std::vector<double>{4, 5, 6, 0, 0, 0, 1}));
  EXPECT_EQ(a.planner, "crmpd");
  EXPECT_EQ(a.instances, 4u);
  EXPECT_DOUBLE_EQ(a.timeBudget, 2.5);
  EXPECT_EQ(a.objective, "smoothness");
  EXPECT_EQ(a.seed, 42u);
  EXPECT_TRUE(a.json);
  EXPECT_EQ(a.outFile, "p.path");
}

TEST(CliArguments, ParsesAnArmsScenePutAndPoseGoal) {
  const auto put = parseCliArguments({"scene", "put", "arm.urdf", "--environment", "tree.stl", "--environment",
                                      "wire.obj", "--tool", "ee_link"});
  EXPECT_EQ(put.environmentFiles, (std::vector<std::string>{"tree.stl", "wire.obj"}));
  EXPECT_EQ(put.toolLink, "ee_link");
  const auto plan = parseCliArguments({"plan", "--scene", "arm", "--start", "0 0 0 0 0 0", "--goal-pose",
                                       "0.4 0 0.3 0 0 0 1", "--approach-axis", "1 0 0"});
  EXPECT_EQ(plan.goalPose, (std::vector<double>{0.4, 0, 0.3, 0, 0, 0, 1}));
  EXPECT_EQ(plan.approachAxis, (std::vector<double>{1, 0, 0}));
  EXPECT_TRUE(plan.goal.empty());
}

TEST(CliArguments, ParsesStatus) {
  const auto a = parseCliArguments({"--domain", "9", "status", "--json"});
  EXPECT_EQ(a.command, CliArguments::Command::STATUS);
  EXPECT_TRUE(a.json);
}

TEST(CliArguments, PassesNonFiniteValuesOnForTheServerToJudge) {
  const auto a = parseCliArguments({"plan", "--scene", "s", "--start", "nan 0", "--goal", "inf 0"});
  EXPECT_TRUE(std::isnan(a.start[0]));
  EXPECT_TRUE(std::isinf(a.goal[0]));
}

TEST(CliArguments, ParsesViewAndPlanProgress) {
  const auto v = parseCliArguments({"view", "builtin:wallhole", "a.path", "b.path", "--out", "w.html"});
  EXPECT_EQ(v.command, CliArguments::Command::VIEW);
  EXPECT_EQ(v.sceneSpec, "builtin:wallhole");
  EXPECT_EQ(v.pathFiles, (std::vector<std::string>{"a.path", "b.path"}));
  EXPECT_EQ(v.outFile, "w.html");
  EXPECT_TRUE(parseCliArguments({"plan", "--scene", "s", "--progress"}).progress);
  EXPECT_NE(usageMessage({"view"}).find("SCENE is required"), std::string::npos);
  EXPECT_NE(usageMessage({"view", "builtin:wallhole", "--out", "w.html"}).find("PATH is required"),
            std::string::npos);
  EXPECT_NE(usageMessage({"view", "builtin:wallhole", "a.path"}).find("--out"), std::string::npos);
  EXPECT_NE(usageMessage({"view", "builtin:wallhole", "a.path", "--out", "w.html", "--frob"}).find("'--frob'"),
            std::string::npos);
}

TEST(CliArguments, NamesTheProblemInEveryUsageError) {
  EXPECT_NE(usageMessage({}).find("no command"), std::string::npos);
  EXPECT_NE(usageMessage({"frobnicate"}).find("unknown command 'frobnicate'"), std::string::npos);
  EXPECT_NE(usageMessage({"--domain", "x", "status"}).find("--domain"), std::string::npos);
  EXPECT_NE(usageMessage({"--domain", "999", "status"}).find("--domain: Value 999 not in range 0 to 232"),
            std::string::npos);
  EXPECT_NE(usageMessage({"scene", "put"}).find("SCENE is required"), std::string::npos);
  EXPECT_NE(usageMessage({"scene"}).find("scene needs a sub-command"), std::string::npos);
  EXPECT_NE(usageMessage({"scene", "get", "x"}).find("unknown scene sub-command"), std::string::npos);
  EXPECT_NE(usageMessage({"plan"}).find("--scene"), std::string::npos);
  EXPECT_NE(usageMessage({"plan", "--scene", "s", "--start", "1 2"}).find("give --start and a goal"),
            std::string::npos);
  EXPECT_NE(usageMessage({"plan", "--scene", "s", "--start", "0 0", "--goal", "1 1", "--goal-pose", "0 0 0 0 0 0 1"})
                .find("--goal or --goal-pose, not both"),
            std::string::npos);
  EXPECT_NE(usageMessage({"plan", "--scene", "s", "--start", "0 0", "--goal-pose", "0 0 0 0 0 0"}).find("a pose needs 7"),
            std::string::npos);
  EXPECT_NE(usageMessage({"plan", "--scene", "s", "--start", "0", "--goal-pose", "0 0 0 0 0 0 0"}).find("zero quaternion"),
            std::string::npos);
  EXPECT_NE(usageMessage({"plan", "--scene", "s", "--start", "0", "--goal", "1", "--approach-axis", "1 0 0"})
                .find("--approach-axis goes with --goal-pose"),
            std::string::npos);
  EXPECT_NE(usageMessage({"scene", "put", "builtin:wallhole", "--tool", "ee"}).find("go with an arm's FILE.urdf"),
            std::string::npos);
  EXPECT_NE(usageMessage({"scene", "put", "arm.urdf", "--tool", "ee"}).find("--environment MESH"), std::string::npos);
  EXPECT_NE(usageMessage({"plan", "--scene", "s", "--start", "1 a", "--goal", "1 2"}).find("'a'"),
            std::string::npos);
  EXPECT_NE(
      usageMessage({"plan", "--scene", "s", "--objective", "speed"}).find("speed not in {length,smoothness}"),
      std::string::npos);
  EXPECT_NE(usageMessage({"plan", "--scene", "s", "--instances", "-1"}).find("--instances"),
            std::string::npos);
  EXPECT_NE(usageMessage({"plan", "--scene", "s", "--time"}).find("--time: 1 required"), std::string::npos);
  EXPECT_NE(
      usageMessage({"plan", "--scene", "s", "--time", "soon"}).find("--time: expects a number, got 'soon'"),
      std::string::npos);
  EXPECT_NE(usageMessage({"plan", "--scene", "s", "--bogus"}).find("'--bogus'"), std::string::npos);
}

TEST(CliArguments, TakesTheCommonOptionsAfterTheCommandToo) {
  const auto a =
      parseCliArguments({"plan", "--scene", "s", "--domain", "5", "--wait", "2.5", "--config", "c.xml"});
  EXPECT_EQ(a.command, CliArguments::Command::PLAN);
  EXPECT_EQ(a.domain, 5);
  EXPECT_DOUBLE_EQ(a.waitSeconds, 2.5);
  EXPECT_EQ(a.configFile, "c.xml");
  const auto put = parseCliArguments({"scene", "put", "builtin:wallhole", "--wait", "3", "--version", "4"});
  EXPECT_EQ(put.command, CliArguments::Command::SCENE_PUT);
  EXPECT_DOUBLE_EQ(put.waitSeconds, 3.0);
  EXPECT_EQ(put.sceneVersion, std::optional<std::uint64_t>(4));
  // As before CLI11: a repeated option's last value wins.
  EXPECT_EQ(parseCliArguments({"--domain", "1", "status", "--domain", "2"}).domain, 2);
}

TEST(CliArguments, ReadsIntegersAsDecimalAndChecksTheCliOwnRanges) {
  EXPECT_EQ(parseCliArguments({"plan", "--scene", "s", "--seed", "010"}).seed, 10u);  // not octal
  EXPECT_NE(usageMessage({"plan", "--scene", "s", "--seed", "0x10"})
                .find("--seed: expects a non-negative integer, got '0x10'"),
            std::string::npos);
  EXPECT_NE(usageMessage({"plan", "--scene", "s", "--seed", "-1"}).find("got '-1'"), std::string::npos);
  EXPECT_NE(usageMessage({"plan", "--scene", "s", "--instances", "4294967296"}).find("--instances"),
            std::string::npos);
  EXPECT_NE(usageMessage({"scene", "put", "x.cfg", "--version", "0"}).find("0 means 'any'"),
            std::string::npos);
  EXPECT_NE(
      usageMessage({"--wait", "0", "status"}).find("--wait: expects a finite number in (0, 3600], got '0'"),
      std::string::npos);
  EXPECT_NE(usageMessage({"--wait", "nan", "status"}).find("--wait"), std::string::npos);
  EXPECT_NE(usageMessage({"--config", "", "status"}).find("--config: needs a Cyclone XML file"),
            std::string::npos);
  EXPECT_NE(usageMessage({"plan", "--scene", "s", "--start", "", "--goal", "1"}).find("--start"),
            std::string::npos);
  // The server judges these: any number passes.
  EXPECT_DOUBLE_EQ(
      parseCliArguments({"plan", "--scene", "s", "--time", "-1", "--margin", "-0.5"}).clearanceMargin, -0.5);
}

TEST(CliArguments, HelpIsTheHelpOfTheCommandAskedAbout) {
  const auto top = parseCliArguments({"--help"});
  EXPECT_EQ(top.command, CliArguments::Command::HELP);
  EXPECT_NE(top.helpText.find("plan"), std::string::npos);
  EXPECT_NE(top.helpText.find("exit status"), std::string::npos);
  const auto plan = parseCliArguments({"plan", "-h"});  // --scene is not required for help
  EXPECT_EQ(plan.command, CliArguments::Command::HELP);
  EXPECT_NE(plan.helpText.find("--objective"), std::string::npos);
  EXPECT_NE(parseCliArguments({"scene", "put", "--help"}).helpText.find("--version"), std::string::npos);
  EXPECT_NE(rmpd::cliUsage().find("--domain"), std::string::npos);
  try {
    parseCliArguments({"plan", "--scene", "s", "--objective", "speed"});
    FAIL() << "a bad --objective must be refused";
  } catch (const UsageError& e) {
    EXPECT_NE(e.usage().find("--objective"), std::string::npos) << "the error carries plan's help";
  }
}

TEST(ResultJson, HasExactlyTheAcceptanceKeysWithTheirTypes) {
  rmpd::msg::PlanResult r;
  r.status = rmpd::msg::PlanStatus::SOLVED;
  r.message = "";
  r.path = {{0, 0}, {1, 0.5}};
  r.length = 1.118;
  r.qsmt = 0.0;
  r.collisionChecks = 123;
  r.planningTime = 0.01;
  r.instancesRun = 4;
  r.sceneVersion = 1765000000000;
  r.serverId = "srv-1";
  const Json v = parseJson(rmpd::planResultJson(r));
  EXPECT_EQ(rmpd::test::keysOf(v),
            (std::vector<std::string>{"collision_checks", "instances", "length", "message", "path",
                                      "planning_time_s", "qsmt", "scene_version", "server", "status"}));
  EXPECT_EQ(v.at("status").get<std::string>(), "SOLVED");
  ASSERT_TRUE(v.at("path").is_array());
  ASSERT_EQ(v.at("path").size(), 2u);
  EXPECT_EQ(v.at("path")[1][1].get<double>(), 0.5);
  EXPECT_TRUE(v.at("length").is_number_float());
  EXPECT_TRUE(v.at("qsmt").is_number_float());
  EXPECT_TRUE(v.at("planning_time_s").is_number_float());
  EXPECT_TRUE(v.at("collision_checks").is_number_integer());
  EXPECT_TRUE(v.at("instances").is_number_integer());
  EXPECT_TRUE(v.at("scene_version").is_number_integer());
  EXPECT_EQ(v.at("scene_version").get<double>(), 1765000000000.0);
  EXPECT_EQ(v.at("server").get<std::string>(), "srv-1");
  EXPECT_EQ(rmpd::test::keysOf(parseJson(rmpd::planFailureJson("UNAVAILABLE", "no server"))), rmpd::test::keysOf(v));
}

TEST(ResultJson, ListsServersAndScenes) {
  rmpd::msg::ServerStatus s;
  s.serverId = "a";
  s.scenes = {{"wallhole", 5, true}};
  s.rejectedScenes = {{"broken", 2, "environment has no triangles"}};
  const Json v = parseJson(rmpd::serversJson({s}));
  const Json& server = v.at("servers")[0];
  EXPECT_EQ(server.at("server_id").get<std::string>(), "a");
  EXPECT_EQ(server.at("scenes")[0].at("version").get<double>(), 5.0);
  EXPECT_TRUE(server.at("scenes")[0].at("ready").get<bool>());
  EXPECT_EQ(server.at("rejected_scenes")[0].at("reason").get<std::string>(), "environment has no triangles");
}

TEST(PathFile, RoundTripsAtFullPrecision) {
  const std::string file = (std::filesystem::temp_directory_path() / "rmpd-cli-test.path").string();
  const std::vector<std::vector<double>> path = {{0.1, 1.0 / 3.0, -2e-9}, {1e10, 0, 3.14159265358979}};
  rmpd::writeMatrixPath(file, path);
  EXPECT_EQ(rmpd::readMatrixPath(file), path);
  std::filesystem::remove(file);
}

TEST(PathFile, NamesTheBadLine) {
  const std::string file = (std::filesystem::temp_directory_path() / "rmpd-cli-bad.path").string();
  {
    std::ofstream out(file);
    out << "1 2 3\n\n4 5\n";
  }
  try {
    rmpd::readMatrixPath(file);
    FAIL() << "a short line must be rejected";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(":3:"), std::string::npos) << e.what();
  }
  std::filesystem::remove(file);
  EXPECT_THROW(rmpd::readMatrixPath(file), std::runtime_error);
}

}  // namespace
