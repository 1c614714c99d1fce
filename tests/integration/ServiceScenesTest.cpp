// Upload and plan through the real `rmpd` CLI and rmpd-server: every built-in scene, the shared
// Twistycooler, the exact --json keys, --out path files, `status`.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "common/tools/MatrixPathFile.h"
#include "client/cli/SceneSource.h"
#include "common/arms/ArmScene.h"
#include "common/arms/Ur5Arm.h"
#include "common/problems/ProblemBuilder.h"
#include "common/problems/SceneLoader.h"
#include "tests/integration/Json.h"
#include "tests/integration/PathCheck.h"
#include "tests/integration/Service.h"

namespace {

using rmpd::test::Json;
using rmpd::test::Service;

const std::vector<std::string> kPlanKeys = {
    "collision_checks", "instances", "length",        "message", "path",
    "planning_time_s",  "qsmt",      "scene_version", "server",  "status"};

std::vector<std::vector<double>> pathOf(const Json& json) {
  std::vector<std::vector<double>> path;
  for (const auto& state : json.at("path")) {
    path.emplace_back();
    for (const auto& v : state) path.back().push_back(v.get<double>());
  }
  return path;
}

/** An axis-aligned box as a Wavefront OBJ (12 triangles), appended to `out` after `offset` vertices. */
void writeBox(std::ofstream& out, int offset, double x0, double y0, double z0, double x1, double y1,
              double z1) {
  for (int i = 0; i < 8; ++i)
    out << "v " << (i & 1 ? x1 : x0) << ' ' << (i & 2 ? y1 : y0) << ' ' << (i & 4 ? z1 : z0) << '\n';
  static const int faces[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                   {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& f : faces)
    out << "f " << offset + f[0] + 1 << ' ' << offset + f[1] + 1 << ' ' << offset + f[2] + 1 << '\n';
}

std::string valuesText(const std::vector<double>& state) {
  std::string out;
  char buffer[32];
  for (double v : state) {
    std::snprintf(buffer, sizeof buffer, "%.17g", v);
    if (!out.empty()) out += ' ';
    out += buffer;
  }
  return out;
}

/** scene put, plan --json --out (from `start` to `goal`, or the scene's default query when they are
 * empty), then the path re-checked locally against the same scene. */
void uploadAndPlan(Service& service, const std::string& spec, const std::string& name, double budget,
                   const std::vector<double>& start = {}, const std::vector<double>& goal = {}) {
  const auto put = service.cli({"scene", "put", spec, "--wait", "60"}, 120.0);
  ASSERT_EQ(put.exitCode, 0) << put.out << put.err << "\nserver log:\n" << service.serverLog();
  EXPECT_NE(put.out.find(name + "@"), std::string::npos) << put.out;

  const std::string pathFile = service.workDir() + "/" + name + ".path";
  std::vector<std::string> args{
      "plan",   "--scene", name,     "--instances", "2",     "--time", std::to_string(budget),
      "--seed", "7",       "--json", "--out",       pathFile};
  if (!start.empty()) args.insert(args.end(), {"--start", valuesText(start), "--goal", valuesText(goal)});
  const auto plan = service.cli(args, budget + 60.0);
  ASSERT_EQ(plan.exitCode, 0) << plan.out << plan.err << "\nserver log:\n" << service.serverLog();
  const Json json = rmpd::test::parseJson(plan.out);
  EXPECT_EQ(rmpd::test::keysOf(json), kPlanKeys);
  EXPECT_EQ(json.at("status").get<std::string>(), "SOLVED") << json.at("message").get<std::string>();
  EXPECT_GT(json.at("length").get<double>(), 0.0);
  EXPECT_GT(json.at("collision_checks").get<double>(), 0.0);
  EXPECT_EQ(json.at("instances").get<double>(), 2.0);
  EXPECT_GT(json.at("scene_version").get<double>(), 0.0);
  EXPECT_FALSE(json.at("server").get<std::string>().empty());

  const auto path = pathOf(json);
  EXPECT_EQ(rmpd::readMatrixPath(pathFile), path) << "--out must hold the path the JSON carries";
  const rmpd::SceneDescription scene = rmpd::loadSceneSource(spec);
  ASSERT_TRUE(scene.defaultQuery.has_value());
  const auto problem = rmpd::buildProblem(scene);
  EXPECT_EQ(rmpd::test::checkPath(*problem, path, start.empty() ? scene.defaultQuery->start : start,
                                  goal.empty() ? scene.defaultQuery->goal : goal, 4, 1e-4),
            "");
  // An arm's goal is a pose of its tool: the path ends where the tool meets it.
  if (const auto& target = scene.defaultQuery->goalPose; target && !path.empty()) {
    const auto& arm = dynamic_cast<const rmpd::ArmScene&>(*problem->scene());
    EXPECT_TRUE(arm.ik().error(*target, path.back()).meets(*target)) << "the path's end misses the goal pose";
  }
}

TEST(ServiceScenes, UploadAndPlanOnEveryBuiltinScene) {
  Service service(41, "builtin");
  service.startServer(2);
  for (const auto& name : rmpd::builtinSceneNames()) {
    SCOPED_TRACE(name);
    uploadAndPlan(service, "builtin:" + name, name, 20.0);
  }
}

TEST(ServiceScenes, UploadAndPlanOnTheSharedTwistycooler) {
  const std::string cfg = Service::sharedDir() + "/omplapp/3D/Twistycooler.cfg";
  const std::string reference = Service::sharedDir() + "/omplapp/3D/Twistycooler.path";
  if (!std::filesystem::exists(cfg) || !std::filesystem::exists(reference))
    GTEST_SKIP() << "shared OMPL.app problems not found at " << cfg << " (set RMPD_SHARED_DIR)";
  // The default query threads the twisty passage: beyond a minute for today's planners on two busy
  // cores. So the query runs from the start to a state of OMPL.app's own reference solution past the
  // first bends: the real meshes, uploaded and planned through, in seconds.
  const auto solution = rmpd::readMatrixPath(reference);
  ASSERT_GT(solution.size(), 21u) << reference;
  Service service(42, "twisty");
  service.startServer(2);
  uploadAndPlan(service, cfg, "Twistycooler", 30.0, solution.front(), solution[21]);
}

TEST(ServiceScenes, UploadAndPlanOnAProtobufTextManifest) {
  Service service(52, "manifest");
  service.startServer(2);
  // A 10 m room split by a wall with a gap above y = 4, and a 1 m cube for a robot.
  const std::string dir = service.workDir();
  {
    std::ofstream env(dir + "/room.obj");
    writeBox(env, 0, 4.8, 0.0, 0.0, 5.2, 4.0, 10.0);
    std::ofstream robot(dir + "/cube.obj");
    writeBox(robot, 0, -0.5, -0.5, -0.5, 0.5, 0.5, 0.5);
    std::ofstream manifest(dir + "/room.pbtxt");
    manifest << "name: \"room\"\nspace: \"SE3\"\nenvironment: \"room.obj\"\nrobot: \"cube.obj\"\n"
                "bounds { lower: [0, 0, 0] upper: [10, 10, 10] }\n"
                "default_query { start: [2, 2, 5, 0, 0, 0, 1] goal: [8, 2, 5, 0, 0, 0, 1] }\n";
  }
  uploadAndPlan(service, dir + "/room.pbtxt", "room", 20.0);
}

TEST(ServiceScenes, UploadAndPlanAnArmFromItsUrdfToAPoseGoal) {
  Service service(67, "arm-urdf");
  service.startServer(2);
  // UR5 beside a post; from a folded configuration to the tool pose of one on the post's other side.
  // Its tool is a mesh file: it travels with the scene, and the server reads no file.
  const std::string dir = service.workDir();
  {
    std::string xml = rmpd::ur5Urdf();
    const std::string toolBox = "<box size=\"0.12 0.02 0.03\"/>";
    ASSERT_NE(xml.find(toolBox), std::string::npos);
    xml.replace(xml.find(toolBox), toolBox.size(), "<mesh filename=\"meshes/tool.obj\"/>");
    std::ofstream(dir + "/ur5.urdf") << xml;
    std::filesystem::create_directories(dir + "/meshes");
    std::ofstream tool(dir + "/meshes/tool.obj");
    writeBox(tool, 0, -0.06, -0.01, -0.015, 0.06, 0.01, 0.015);
    std::ofstream post(dir + "/post.obj");
    writeBox(post, 0, 0.35, -0.05, -0.6, 0.45, 0.05, 0.9);
  }
  const std::vector<double> start = {0.0, -2.0, 2.2, -1.77, -1.5708, 0.0};
  const std::vector<double> goalJoints = {2.2, -1.2, 1.5, -1.8, -1.5708, 0.0};
  rmpd::SceneDescription local = rmpd::loadSceneSource(dir + "/ur5.urdf", "arm", {{dir + "/post.obj"}, "ee_link"});
  const auto problem = rmpd::buildProblem(local);
  const auto& arm = dynamic_cast<const rmpd::ArmScene&>(*problem->scene());
  ASSERT_TRUE(arm.isCollisionFree(start));
  ASSERT_TRUE(arm.isCollisionFree(goalJoints));
  rmpd::PoseTarget target;
  target.pose = arm.arm().linkPoses(goalJoints)[static_cast<std::size_t>(arm.toolLink())];
  const std::vector<double> pose = rmpd::poseValues(target);

  const auto put = service.cli({"scene", "put", dir + "/ur5.urdf", "--name", "arm", "--environment", dir + "/post.obj",
                                "--tool", "ee_link", "--wait", "60"},
                               120.0);
  ASSERT_EQ(put.exitCode, 0) << put.out << put.err << "\nserver log:\n" << service.serverLog();
  const auto plan = service.cli({"plan", "--scene", "arm", "--instances", "2", "--time", "20", "--seed", "3", "--json",
                                 "--start", valuesText(start), "--goal-pose", valuesText(pose)},
                                80.0);
  ASSERT_EQ(plan.exitCode, 0) << plan.out << plan.err << "\nserver log:\n" << service.serverLog();
  const Json json = rmpd::test::parseJson(plan.out);
  ASSERT_EQ(json.at("status").get<std::string>(), "SOLVED") << json.at("message").get<std::string>();
  const auto path = pathOf(json);
  EXPECT_EQ(rmpd::test::checkPath(*problem, path, start, {}, 4, 1e-4), "");
  ASSERT_FALSE(path.empty());
  EXPECT_TRUE(arm.ik().error(target, path.back()).meets(target)) << "the path's end misses the goal pose";

  // A goal pose for a rigid body's scene is refused by name.
  ASSERT_EQ(service.cli({"scene", "put", "builtin:wallhole"}, 120.0).exitCode, 0) << service.serverLog();
  const auto wrong = service.cli({"plan", "--scene", "wallhole", "--json", "--start", "0 0 0 0 0 0 1", "--goal-pose",
                                  valuesText(pose)},
                                 60.0);
  EXPECT_NE(wrong.out.find("only an arm's scene (joints) takes one"), std::string::npos) << wrong.out << wrong.err;
}

TEST(ServiceScenes, StatusListsTheServerAndItsScenes) {
  Service service(43, "status");
  service.startServer(2);
  ASSERT_EQ(service.cli({"scene", "put", "builtin:narrow2d", "--name", "n2"}).exitCode, 0);
  const auto status = service.cli({"status", "--json"});
  ASSERT_EQ(status.exitCode, 0) << status.err;
  const Json json = rmpd::test::parseJson(status.out);
  ASSERT_EQ(json.at("servers").size(), 1u);
  const Json& server = json.at("servers").front();
  EXPECT_EQ(server.at("threads").get<double>(), 2.0);
  bool listed = false;
  for (const auto& scene : server.at("scenes"))
    listed = listed || (scene.at("name").get<std::string>() == "n2" && scene.at("ready").get<bool>());
  EXPECT_TRUE(listed) << status.out;

  const auto text = service.cli({"status"});
  EXPECT_NE(text.out.find("scene n2@"), std::string::npos) << text.out;
}

TEST(ServiceScenes, ARePutGetsAHigherVersionAndIsUsed) {
  Service service(44, "reput");
  service.startServer(2);
  ASSERT_EQ(service.cli({"scene", "put", "builtin:wallhole"}).exitCode, 0);
  const auto first = rmpd::test::parseJson(service.cli({"plan", "--scene", "wallhole", "--json"}).out);
  ASSERT_EQ(service.cli({"scene", "put", "builtin:wallhole"}).exitCode, 0);
  const auto second = rmpd::test::parseJson(service.cli({"plan", "--scene", "wallhole", "--json"}).out);
  EXPECT_GT(second.at("scene_version").get<double>(), first.at("scene_version").get<double>());

  // Planning against the old version now is a mismatch, named as such.
  const auto stale =
      service.cli({"plan", "--scene", "wallhole", "--json", "--scene-version",
                   std::to_string(static_cast<std::uint64_t>(first.at("scene_version").get<double>()))});
  EXPECT_EQ(stale.exitCode, 1);
  EXPECT_EQ(rmpd::test::parseJson(stale.out).at("status").get<std::string>(), "SCENE_VERSION_MISMATCH") << stale.out;
}

TEST(ServiceScenes, TheCliFailsClearlyWithoutAServer) {
  Service service(45, "noserver");
  const auto plan = service.cli({"plan", "--scene", "wallhole", "--json", "--wait", "1"}, 20.0);
  EXPECT_EQ(plan.exitCode, 3);
  EXPECT_NE(plan.err.find("no rmpd server found on DDS domain 45"), std::string::npos) << plan.err;
  const Json json = rmpd::test::parseJson(plan.out);
  EXPECT_EQ(rmpd::test::keysOf(json), kPlanKeys);
  EXPECT_EQ(json.at("status").get<std::string>(), "UNAVAILABLE");

  const auto put = service.cli({"scene", "put", "builtin:wallhole", "--wait", "1"}, 20.0);
  EXPECT_EQ(put.exitCode, 3);
  EXPECT_NE(put.err.find("no rmpd server"), std::string::npos) << put.err;

  const auto bad = service.cli({"scene", "put", service.workDir() + "/missing.cfg"}, 20.0);
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_NE(bad.err.find("missing.cfg"), std::string::npos) << bad.err;
}

}  // namespace
