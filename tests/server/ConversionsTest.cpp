// Wire <-> message conversions (through the same OwnedWire/fromWire pair the readers and writers
// use), core conversions, and the one failure -> status mapping.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "common/problems/SceneLoader.h"
#include "idl/CoreConversions.h"
#include "idl/RequestFailure.h"
#include "idl/WireConversions.h"

namespace rmpd {
namespace {

/** The message of what `convert` throws (std::invalid_argument), empty when it throws nothing. */
template <class F>
std::string thrownMessage(F&& convert) {
  try {
    convert();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return {};
}

template <class M>
M throughWire(const M& message) {
  const typename wire::Traits<M>::OwnedWire owned(message);
  return wire::Traits<M>::fromWire(*owned.get());
}

TEST(WireConversionTest, ScenesSurviveTheWire) {
  for (const auto& name : builtinSceneNames()) {
    SCOPED_TRACE(name);
    const msg::Scene scene{builtinScene(name), 7};
    const msg::Scene back = throughWire(scene);
    EXPECT_EQ(back.version, 7u);
    EXPECT_EQ(back.description.name, scene.description.name);
    EXPECT_EQ(back.description.space, scene.description.space);
    EXPECT_EQ(back.description.environment.vertices, scene.description.environment.vertices);
    EXPECT_EQ(back.description.environment.triangles, scene.description.environment.triangles);
    ASSERT_EQ(back.description.robot.size(), scene.description.robot.size());
    EXPECT_EQ(back.description.bitmap.occupied, scene.description.bitmap.occupied);
    EXPECT_EQ(back.description.lowerBounds, scene.description.lowerBounds);
    ASSERT_EQ(back.description.defaultQuery.has_value(), scene.description.defaultQuery.has_value());
    EXPECT_EQ(back.description.armUrdf, scene.description.armUrdf);
    EXPECT_EQ(back.description.toolLink, scene.description.toolLink);
    if (const auto& pose = scene.description.defaultQuery->goalPose) {
      ASSERT_TRUE(back.description.defaultQuery->goalPose.has_value());
      EXPECT_TRUE(back.description.defaultQuery->goalPose->pose.isApprox(pose->pose, 1e-12));
      EXPECT_EQ(back.description.defaultQuery->goalPose->approachRollFree, pose->approachRollFree);
    }
    EXPECT_NO_THROW(back.description.validate());
  }
}

TEST(WireConversionTest, AGoalPoseSurvivesTheWireAndAMalformedOneIsRejectedByName) {
  msg::PlanRequest request;
  request.clientId = "arm-1";
  request.scene = "pruning";
  request.start = std::vector<double>(6, 0.0);
  PoseTarget target;
  target.pose.translation() = Eigen::Vector3d(0.4, -0.1, 0.3);
  target.pose.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  target.positionTolerance = 2e-3;
  target.angleTolerance = 0.05;
  target.approachRollFree = true;
  target.approachAxis = Eigen::Vector3d::UnitX();
  request.goalPose = target;
  const msg::PlanRequest back = throughWire(request);
  ASSERT_TRUE(back.goalPose.has_value());
  EXPECT_TRUE(back.goalPose->pose.isApprox(target.pose, 1e-12));
  EXPECT_EQ(back.goalPose->positionTolerance, 2e-3);
  EXPECT_EQ(back.goalPose->angleTolerance, 0.05);
  EXPECT_TRUE(back.goalPose->approachRollFree);
  EXPECT_EQ(back.goalPose->approachAxis, Eigen::Vector3d::UnitX());
  EXPECT_FALSE(throughWire(msg::PlanRequest{}).goalPose.has_value()) << "no pose: a goal state";

  const wire::Traits<msg::PlanRequest>::OwnedWire owned(request);
  rmpd_wire_PlanRequest bad = *owned.get();
  bad.goal_pose._length = 6;
  EXPECT_NE(thrownMessage([&] { wire::Traits<msg::PlanRequest>::fromWire(bad); }).find("a pose needs 7"), std::string::npos);
  bad = *owned.get();
  bad.goal_approach_axis._length = 2;
  EXPECT_NE(thrownMessage([&] { wire::Traits<msg::PlanRequest>::fromWire(bad); }).find("approach axis has 2 values"), std::string::npos);
  double zero[7] = {0, 0, 0, 0, 0, 0, 0};
  bad = *owned.get();
  bad.goal_pose._buffer = zero;
  EXPECT_NE(thrownMessage([&] { wire::Traits<msg::PlanRequest>::fromWire(bad); }).find("zero quaternion"), std::string::npos);
}

TEST(WireConversionTest, MalformedWireScenesAreRejectedWithTheProblem) {
  msg::Scene scene{builtinScene("wallhole"), 1};
  const wire::Traits<msg::Scene>::OwnedWire owned(scene);
  rmpd_wire_Scene bad = *owned.get();

  bad.environment.indices._length -= 1;  // not a multiple of 3
  EXPECT_THROW(wire::Traits<msg::Scene>::fromWire(bad), std::invalid_argument);
  bad = *owned.get();

  std::vector<std::uint32_t> indices(bad.environment.indices._buffer,
                                     bad.environment.indices._buffer + bad.environment.indices._length);
  indices[4] = 4'000'000'000u;  // beyond int and beyond the vertices
  bad.environment.indices._buffer = indices.data();
  try {
    wire::Traits<msg::Scene>::fromWire(bad);
    FAIL() << "an index out of range must be rejected";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("out of range"), std::string::npos) << e.what();
  }
  bad = *owned.get();

  bad.space = static_cast<rmpd_wire_SpaceKind>(9);
  EXPECT_THROW(wire::Traits<msg::Scene>::fromWire(bad), std::invalid_argument);
  bad = *owned.get();

  bad.bitmap.width = 1u << 30;  // absurd
  EXPECT_THROW(wire::Traits<msg::Scene>::fromWire(bad), std::invalid_argument);
  bad = *owned.get();

  bad.default_goal._length = 0;  // a start without a goal
  EXPECT_THROW(wire::Traits<msg::Scene>::fromWire(bad), std::invalid_argument);

  // The key-only view still names the scene, so that the rejection can say which.
  EXPECT_EQ(wire::Traits<msg::Scene>::keyOf(bad).description.name, "wallhole");
}

TEST(WireConversionTest, RequestsResultsCancelsAndStatusSurviveTheWire) {
  msg::PlanRequest request;
  request.clientId = "robot-7";
  request.requestId = 99;
  request.scene = "wallhole";
  request.sceneVersion = 3;
  request.planner = "crmpd";
  request.start = {1, 2, 3, 0, 0, 0, 1};
  request.goal = {4, 5, 6, 0, 0, 0, 1};
  request.instances = 4;
  request.timeBudget = 2.5;
  request.objective = Objective::SMOOTHNESS;
  request.seed = 1234567890123ull;
  request.postProcess = false;
  request.server = "rmpd-server@host:1";
  request.clearanceMargin = 0.125;
  const msg::PlanRequest r = throughWire(request);
  EXPECT_EQ(r.clearanceMargin, 0.125);
  EXPECT_EQ(r.server, request.server);
  EXPECT_EQ(r.clientId, request.clientId);
  EXPECT_EQ(r.requestId, request.requestId);
  EXPECT_EQ(r.scene, request.scene);
  EXPECT_EQ(r.sceneVersion, 3u);
  EXPECT_EQ(r.planner, "crmpd");
  EXPECT_EQ(r.start, request.start);
  EXPECT_EQ(r.goal, request.goal);
  EXPECT_EQ(r.instances, 4u);
  EXPECT_EQ(r.timeBudget, 2.5);
  EXPECT_EQ(r.objective, Objective::SMOOTHNESS);
  EXPECT_EQ(r.seed, request.seed);
  EXPECT_FALSE(r.postProcess);

  msg::PlanResult result;
  result.clientId = "robot-7";
  result.requestId = 99;
  result.status = msg::PlanStatus::SCENE_VERSION_MISMATCH;
  result.message = "scene 'x' is at version 4";
  result.path = {{0, 0}, {1, 1}, {2, 0}};
  result.length = 2.83;
  result.qsmt = 0.5;
  result.collisionChecks = 1u << 20;
  result.planningTime = 0.1;
  result.serverTime = 0.2;
  result.instancesRun = 4;
  result.instancesSolved = 3;
  result.scene = "x";
  result.sceneVersion = 4;
  result.serverId = "srv";
  result.clearance = 0.0625;
  result.postProcessingChecks = 1234;
  const msg::PlanResult back = throughWire(result);
  EXPECT_EQ(back.clearance, 0.0625);
  EXPECT_EQ(back.postProcessingChecks, 1234u);
  EXPECT_EQ(back.status, result.status);
  EXPECT_EQ(back.message, result.message);
  EXPECT_EQ(back.path, result.path);
  EXPECT_EQ(back.collisionChecks, result.collisionChecks);
  EXPECT_EQ(back.instancesSolved, 3u);
  EXPECT_EQ(back.serverId, "srv");
  EXPECT_EQ(back.serverTime, 0.2);

  const msg::Cancel cancel = throughWire(msg::Cancel{"robot-7", 99});
  EXPECT_EQ(cancel.clientId, "robot-7");
  EXPECT_EQ(cancel.requestId, 99u);

  msg::ServerStatus status;
  status.serverId = "srv";
  status.threads = 4;
  status.cores = 3;
  status.queueDepth = 2;
  status.queueCapacity = 64;
  status.activeRequests = 1;
  status.requestsServed = 10;
  status.scenes = {{"a", 1, true}, {"a", 2, false}};
  status.rejectedScenes = {{"b", 5, "empty mesh"}};
  status.peers = {"srv-2", "srv-3"};
  const msg::ServerStatus s = throughWire(status);
  EXPECT_EQ(s.serverId, "srv");
  EXPECT_EQ(s.queueCapacity, 64u);
  EXPECT_EQ(s.cores, 3u);
  ASSERT_EQ(s.scenes.size(), 2u);
  EXPECT_EQ(s.scenes[1].version, 2u);
  EXPECT_FALSE(s.scenes[1].ready);
  ASSERT_EQ(s.rejectedScenes.size(), 1u);
  EXPECT_EQ(s.rejectedScenes[0].reason, "empty mesh");
  EXPECT_EQ(s.peers, (std::vector<std::string>{"srv-2", "srv-3"}));
}

TEST(StatusMappingTest, PlannerVerdictsMapToWireStatuses) {
  using ompl::base::PlannerStatus;
  const std::vector<std::pair<PlannerStatus::StatusType, msg::PlanStatus>> table{
      {PlannerStatus::EXACT_SOLUTION, msg::PlanStatus::SOLVED},
      {PlannerStatus::TIMEOUT, msg::PlanStatus::TIMEOUT},
      {PlannerStatus::INVALID_START, msg::PlanStatus::INVALID_START},
      {PlannerStatus::INVALID_GOAL, msg::PlanStatus::INVALID_GOAL},
      {PlannerStatus::ABORT, msg::PlanStatus::CANCELLED},
      {PlannerStatus::APPROXIMATE_SOLUTION, msg::PlanStatus::NO_SOLUTION},
      {PlannerStatus::UNKNOWN, msg::PlanStatus::NO_SOLUTION},
      {PlannerStatus::CRASH, msg::PlanStatus::SERVER_ERROR},
      {PlannerStatus::UNRECOGNIZED_GOAL_TYPE, msg::PlanStatus::SERVER_ERROR},
  };
  for (const auto& [planner, wire] : table) {
    PlanOutcome outcome;
    outcome.status = planner;
    EXPECT_EQ(statusOf(outcome).status, wire) << PlannerStatus(planner).asString();
    EXPECT_FALSE(statusOf(outcome).message.empty());
  }
  PlanOutcome named;
  named.status = PlannerStatus::INVALID_START;
  named.message = "start is in collision";
  EXPECT_EQ(statusOf(named).message, "start is in collision");
}

TEST(StatusMappingTest, FailuresMapToWireStatusesInOnePlace) {
  const auto statusFor = [](auto exception) { return statusOf(std::make_exception_ptr(exception)); };
  EXPECT_EQ(statusFor(UnknownScene("u")).status, msg::PlanStatus::UNKNOWN_SCENE);
  EXPECT_EQ(statusFor(SceneVersionMismatch("v")).status, msg::PlanStatus::SCENE_VERSION_MISMATCH);
  EXPECT_EQ(statusFor(BadRequest("b")).status, msg::PlanStatus::BAD_REQUEST);
  EXPECT_EQ(statusFor(Overloaded("o")).status, msg::PlanStatus::OVERLOADED);
  EXPECT_EQ(statusFor(Cancelled("c")).status, msg::PlanStatus::CANCELLED);
  EXPECT_EQ(statusFor(ShuttingDown("s")).status, msg::PlanStatus::SERVER_ERROR);
  EXPECT_EQ(statusOf(Cancelled("named")).message, "named");
  EXPECT_EQ(statusFor(DeadlineExpired("d")).status, msg::PlanStatus::TIMEOUT);
  // The core's "bad input" is the client's fault; anything else is the server's.
  EXPECT_EQ(statusFor(std::invalid_argument("planner 'x' has no parameter 'y'")).status, msg::PlanStatus::BAD_REQUEST);
  EXPECT_EQ(statusFor(std::invalid_argument("named")).message, "named");
  EXPECT_EQ(statusFor(std::runtime_error("disk full")).status, msg::PlanStatus::SERVER_ERROR);
  EXPECT_NE(statusFor(std::runtime_error("disk full")).message.find("disk full"), std::string::npos);
  EXPECT_EQ(statusOf(std::make_exception_ptr(42)).status, msg::PlanStatus::SERVER_ERROR);
}

TEST(CoreConversionTest, RequestsBecomeOptionsAndQueries) {
  msg::PlanRequest request;
  request.scene = "s";
  request.planner = "rrt";
  request.instances = 3;
  request.timeBudget = 1.5;
  request.objective = Objective::SMOOTHNESS;
  request.seed = 9;
  request.postProcess = false;
  const PlanOptions options = planOptionsOf(request);
  EXPECT_EQ(options.planner, "rrt");
  EXPECT_EQ(options.instances, 3u);
  EXPECT_EQ(options.timeLimit, 1.5);
  EXPECT_EQ(options.objective, Objective::SMOOTHNESS);
  EXPECT_EQ(options.seed, 9u);
  EXPECT_FALSE(options.postProcess);

  const Query fallback{{0, 0}, {1, 1}};
  EXPECT_EQ(queryOf(request, fallback).goal, fallback.goal);
  EXPECT_THROW(queryOf(request, std::nullopt), BadRequest);
  request.start = {2, 2};
  EXPECT_THROW(queryOf(request, fallback), BadRequest);  // a start without a goal
  request.goal = {3, 3};
  EXPECT_EQ(queryOf(request, fallback).start, request.start);
}

TEST(CoreConversionTest, OutcomesBecomeResults) {
  msg::PlanRequest request;
  request.clientId = "c";
  request.requestId = 5;
  request.scene = "s";
  PlanOutcome outcome;
  outcome.status = ompl::base::PlannerStatus::EXACT_SOLUTION;
  outcome.path = {{0, 0}, {1, 1}};
  outcome.length = std::sqrt(2.0);
  outcome.collisionChecks = 77;
  outcome.instancesRun = 2;
  outcome.instancesSolved = 1;
  const msg::PlanResult result = resultOf(request, outcome);
  EXPECT_EQ(result.status, msg::PlanStatus::SOLVED);
  EXPECT_EQ(result.clientId, "c");
  EXPECT_EQ(result.requestId, 5u);
  EXPECT_EQ(result.path, outcome.path);
  EXPECT_EQ(result.collisionChecks, 77u);
  EXPECT_EQ(result.instancesSolved, 1u);

  outcome.status = ompl::base::PlannerStatus::TIMEOUT;
  const msg::PlanResult timeout = resultOf(request, outcome);
  EXPECT_EQ(timeout.status, msg::PlanStatus::TIMEOUT);
  EXPECT_TRUE(timeout.path.empty());  // only a solved result carries a path
}

TEST(MessagesTest, StatusNamesRoundTrip) {
  for (int i = 0; i <= static_cast<int>(msg::PlanStatus::SERVER_ERROR); ++i) {
    const auto status = static_cast<msg::PlanStatus>(i);
    EXPECT_EQ(msg::planStatusFromString(msg::toString(status)), status);
  }
  EXPECT_EQ(msg::toString(msg::PlanStatus::INVALID_GOAL), "INVALID_GOAL");
  EXPECT_FALSE(msg::planStatusFromString("nope"));
  EXPECT_EQ(msg::objectiveFromString("smoothness"), Objective::SMOOTHNESS);
  EXPECT_FALSE(msg::objectiveFromString("speed"));
}

}  // namespace
}  // namespace rmpd
