// Upload and plan through the real `rmpd` CLI and rmpd-server: every built-in scene, the shared
// Twistycooler, the exact --json keys, --out path files, `status`.
#include <gtest/gtest.h>

#include <filesystem>

#include "client/cli/PathFile.h"
#include "common/problems/ProblemBuilder.h"
#include "common/problems/SceneLoader.h"
#include "tests/integration/JsonValue.h"
#include "tests/integration/PathCheck.h"
#include "tests/integration/Service.h"

namespace {

using rmpd::test::JsonValue;
using rmpd::test::Service;

const std::vector<std::string> kPlanKeys = {
    "collision_checks", "instances", "length",        "message", "path",
    "planning_time_s",  "qsmt",      "scene_version", "server",  "status"};

std::vector<std::vector<double>> pathOf(const JsonValue& json) {
  std::vector<std::vector<double>> path;
  for (const auto& state : *json.at("path").array) {
    path.emplace_back();
    for (const auto& v : *state.array) path.back().push_back(v.number);
  }
  return path;
}

/** scene put, plan --json --out, then the path re-checked locally against the same scene. */
void uploadAndPlan(Service& service, const std::string& spec, const std::string& name, double budget) {
  const auto put = service.cli({"scene", "put", spec, "--wait", "60"}, 120.0);
  ASSERT_EQ(put.exitCode, 0) << put.out << put.err << "\nserver log:\n" << service.serverLog();
  EXPECT_NE(put.out.find(name + "@"), std::string::npos) << put.out;

  const std::string pathFile = service.workDir() + "/" + name + ".path";
  const auto plan = service.cli({"plan", "--scene", name, "--instances", "2", "--time",
                                 std::to_string(budget), "--seed", "7", "--json", "--out", pathFile},
                                budget + 60.0);
  ASSERT_EQ(plan.exitCode, 0) << plan.out << plan.err << "\nserver log:\n" << service.serverLog();
  const JsonValue json = rmpd::test::parseJson(plan.out);
  EXPECT_EQ(json.keys(), kPlanKeys);
  EXPECT_EQ(json.at("status").text, "SOLVED") << json.at("message").text;
  EXPECT_GT(json.at("length").number, 0.0);
  EXPECT_GT(json.at("collision_checks").number, 0.0);
  EXPECT_EQ(json.at("instances").number, 2.0);
  EXPECT_GT(json.at("scene_version").number, 0.0);
  EXPECT_FALSE(json.at("server").text.empty());

  const auto path = pathOf(json);
  EXPECT_EQ(rmpd::readMatrixPath(pathFile), path) << "--out must hold the path the JSON carries";
  const rmpd::SceneDescription scene = rmpd::loadScene(spec);
  ASSERT_TRUE(scene.defaultQuery.has_value());
  const auto problem = rmpd::buildProblem(scene);
  EXPECT_EQ(
      rmpd::test::checkPath(*problem, path, scene.defaultQuery->start, scene.defaultQuery->goal, 4, 1e-4),
      "");
}

TEST(ServiceScenes, UploadAndPlanOnEveryBuiltinScene) {
  Service service(171, "builtin");
  service.startServer(2);
  for (const auto& name : rmpd::builtinSceneNames()) {
    SCOPED_TRACE(name);
    uploadAndPlan(service, "builtin:" + name, name, 20.0);
  }
}

TEST(ServiceScenes, UploadAndPlanOnTheSharedTwistycooler) {
  const std::string cfg = Service::sharedDir() + "/omplapp/3D/Twistycooler.cfg";
  if (!std::filesystem::exists(cfg))
    GTEST_SKIP() << "shared OMPL.app problems not found at " << cfg << " (set RMPD_SHARED_DIR)";
  Service service(172, "twisty");
  service.startServer(2);
  uploadAndPlan(service, cfg, "Twistycooler", 60.0);
}

TEST(ServiceScenes, StatusListsTheServerAndItsScenes) {
  Service service(173, "status");
  service.startServer(2);
  ASSERT_EQ(service.cli({"scene", "put", "builtin:narrow2d", "--name", "n2"}).exitCode, 0);
  const auto status = service.cli({"status", "--json"});
  ASSERT_EQ(status.exitCode, 0) << status.err;
  const JsonValue json = rmpd::test::parseJson(status.out);
  ASSERT_EQ(json.at("servers").array->size(), 1u);
  const JsonValue& server = json.at("servers").array->front();
  EXPECT_EQ(server.at("threads").number, 2.0);
  bool listed = false;
  for (const auto& scene : *server.at("scenes").array)
    listed = listed || (scene.at("name").text == "n2" && scene.at("ready").boolean);
  EXPECT_TRUE(listed) << status.out;

  const auto text = service.cli({"status"});
  EXPECT_NE(text.out.find("scene n2@"), std::string::npos) << text.out;
}

TEST(ServiceScenes, ARePutGetsAHigherVersionAndIsUsed) {
  Service service(174, "reput");
  service.startServer(2);
  ASSERT_EQ(service.cli({"scene", "put", "builtin:wallhole"}).exitCode, 0);
  const auto first = rmpd::test::parseJson(service.cli({"plan", "--scene", "wallhole", "--json"}).out);
  ASSERT_EQ(service.cli({"scene", "put", "builtin:wallhole"}).exitCode, 0);
  const auto second = rmpd::test::parseJson(service.cli({"plan", "--scene", "wallhole", "--json"}).out);
  EXPECT_GT(second.at("scene_version").number, first.at("scene_version").number);

  // Planning against the old version now is a mismatch, named as such.
  const auto stale =
      service.cli({"plan", "--scene", "wallhole", "--json", "--scene-version",
                   std::to_string(static_cast<std::uint64_t>(first.at("scene_version").number))});
  EXPECT_EQ(stale.exitCode, 1);
  EXPECT_EQ(rmpd::test::parseJson(stale.out).at("status").text, "SCENE_VERSION_MISMATCH") << stale.out;
}

TEST(ServiceScenes, TheCliFailsClearlyWithoutAServer) {
  Service service(175, "noserver");
  const auto plan = service.cli({"plan", "--scene", "wallhole", "--json", "--wait", "1"}, 20.0);
  EXPECT_EQ(plan.exitCode, 3);
  EXPECT_NE(plan.err.find("no rmpd server found on DDS domain 175"), std::string::npos) << plan.err;
  const JsonValue json = rmpd::test::parseJson(plan.out);
  EXPECT_EQ(json.keys(), kPlanKeys);
  EXPECT_EQ(json.at("status").text, "UNAVAILABLE");

  const auto put = service.cli({"scene", "put", "builtin:wallhole", "--wait", "1"}, 20.0);
  EXPECT_EQ(put.exitCode, 3);
  EXPECT_NE(put.err.find("no rmpd server"), std::string::npos) << put.err;

  const auto bad = service.cli({"scene", "put", service.workDir() + "/missing.cfg"}, 20.0);
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_NE(bad.err.find("missing.cfg"), std::string::npos) << bad.err;
}

}  // namespace
