#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/core/PoseTarget.h"
#include "common/core/SceneDescription.h"
#include "common/core/VersionedScene.h"
#include "common/tools/Objective.h"

/** The C++ view of the seven rmpd topics (idl/rmpd.idl): plain value types that server and client use
 * instead of the generated C structs. The Dds*<M> readers and writers convert on the way in and out;
 * field meanings are documented once, in rmpd.idl. */
namespace rmpd::msg {

enum class PlanStatus {
  SOLVED,
  TIMEOUT,
  NO_SOLUTION,
  INVALID_START,
  INVALID_GOAL,
  UNKNOWN_SCENE,
  SCENE_VERSION_MISMATCH,
  BAD_REQUEST,
  CANCELLED,
  OVERLOADED,
  SERVER_ERROR,
  SERVER_LOST
};

/** "SOLVED", "TIMEOUT", ...: the names the CLI prints and its --json "status" carries. */
std::string toString(PlanStatus status);
std::optional<PlanStatus> planStatusFromString(std::string_view text);

std::string toString(Objective objective);                        // "length" | "smoothness"
std::optional<Objective> objectiveFromString(std::string_view text);

/** Topic "rmpd_Scene", key: description.name. The core's own type: the scene store persists what
 * the topic carries, with no conversion between them. */
using Scene = VersionedScene;

/** Topic "rmpd_PlanRequest", key: clientId (a request is a sample of its client's instance). */
struct PlanRequest {
  std::string clientId;
  std::uint64_t requestId = 0;
  std::string scene;
  std::uint64_t sceneVersion = 0;  ///< 0 = any
  std::string planner;             ///< empty = the server's default
  std::vector<double> start;       ///< empty (with goal empty) = the scene's default query
  std::vector<double> goal;
  unsigned instances = 0;   ///< 0 = the server's default
  double timeBudget = 0.0;  ///< seconds, end to end on the server; must be > 0
  Objective objective = Objective::LENGTH;
  std::uint64_t seed = 0;
  bool postProcess = true;
  /** The serverId (from ServerStatus) that is to plan it; empty = the servers assign it (rmpd.idl,
   * "Fleet"). */
  std::string server;
  /** Robot padding: planning and post-processing keep at least this distance from the obstacles.
   * 0 = none; must be finite and >= 0, and needs a scene with distance queries (not a bitmap). */
  double clearanceMargin = 0.0;
  bool streamFeedback = false;  ///< publish PlanFeedback while planning it
  /// For an arm: the goal as a pose of its tool (then goal is empty).
  std::optional<PoseTarget> goalPose;
};

/** Topic "rmpd_PlanResult", key: clientId, partition resultPartition(clientId); requestId names the request. */
struct PlanResult {
  std::string clientId;
  std::uint64_t requestId = 0;
  PlanStatus status = PlanStatus::SERVER_ERROR;
  std::string message;
  std::vector<std::vector<double>> path;  ///< OMPL matrix format
  double length = 0.0;
  double qsmt = 0.0;
  std::uint64_t collisionChecks = 0;
  double planningTime = 0.0;  ///< the planners' own time, seconds
  double serverTime = 0.0;    ///< receipt of the request to publication of the result, seconds
  unsigned instancesRun = 0;
  unsigned instancesSolved = 0;
  std::string scene;
  std::uint64_t sceneVersion = 0;  ///< the version actually used
  std::string serverId;
  double clearance = -1.0;  ///< the path's smallest distance to the obstacles (pathClearance); -1 = unknown
  std::uint64_t postProcessingChecks = 0;  ///< the part of collisionChecks spent post-processing
};

/** Topic "rmpd_PlanFeedback", key: clientId, partition resultPartition(clientId): one
 * event of one planner instance while the request is planned (rmpd.idl). */
struct PlanFeedback {
  enum class Event { FIRST_SOLUTION, STAGE_DONE, INSTANCE_FINISHED, INSTANCE_FAILED };
  std::string clientId;
  std::uint64_t requestId = 0;
  std::uint64_t sequence = 0;  ///< 1, 2, ... per request
  unsigned instance = 0;
  Event event = Event::FIRST_SOLUTION;
  std::string stage;
  std::string message;
  double elapsed = 0.0;  ///< seconds since the server received the request
  std::uint64_t collisionChecks = 0;
  unsigned instancesSolved = 0;
  unsigned instances = 0;
  std::vector<std::vector<double>> path;  ///< a new best proved path, or empty
  double length = 0.0;
  double qsmt = 0.0;
  std::string serverId;
};

/** "first solution", "stage done", "instance finished", "instance failed". */
std::string toString(PlanFeedback::Event event);

/** Topic "rmpd_Cancel", key: clientId; (clientId, requestId) names the request to stop. */
struct Cancel {
  std::string clientId;
  std::uint64_t requestId = 0;
};

/** Topic "rmpd_Claim", key: serverId; (clientId, requestId) names the request; server to server. */
struct Claim {
  enum class State { PLANNING, ANSWERED };
  std::string clientId;
  std::uint64_t requestId = 0;
  std::string serverId;
  State state = State::PLANNING;
};

struct SceneInfo {
  std::string name;
  std::uint64_t version = 0;
  bool ready = false;  ///< collision structures and clearance field built
};

/** A scene upload the server refused: malformed, or its collision structures could not be built. */
struct SceneRejection {
  std::string name;
  std::uint64_t version = 0;
  std::string reason;
};

/** Topic "rmpd_ServerStatus", key: serverId. */
struct ServerStatus {
  std::string serverId;
  unsigned threads = 0;
  unsigned cores = 0;  ///< the cores requests plan with, one a planner instance
  unsigned queueDepth = 0;
  unsigned queueCapacity = 0;
  unsigned activeRequests = 0;
  std::uint64_t requestsServed = 0;
  std::vector<SceneInfo> scenes;
  std::vector<SceneRejection> rejectedScenes;  ///< latest per scene name, newest first
  std::uint64_t incarnation = 0;  ///< random, new at every start of the server
  std::vector<std::string> peers;  ///< the other servers this one sees live, by serverId
};

}  // namespace rmpd::msg
