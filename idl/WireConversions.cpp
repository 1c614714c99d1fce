#include "idl/WireConversions.h"

#include <climits>
#include <stdexcept>
#include <string>

namespace rmpd::wire {

namespace {

// The generated sequences do not own what they point to when _release is false: dds_write only
// reads them, so the buffers of a message can be lent without copying.
template <class Seq, class T>
void lend(Seq& seq, const std::vector<T>& values, const char* what) {
  if (values.size() > UINT32_MAX) throw std::invalid_argument(std::string(what) + " is too long for the wire");
  seq._buffer = const_cast<T*>(values.data());
  seq._length = seq._maximum = static_cast<std::uint32_t>(values.size());
  seq._release = false;
}

char* lend(const std::string& text) { return const_cast<char*>(text.c_str()); }

std::string text(const char* chars) { return chars != nullptr ? std::string(chars) : std::string(); }

template <class T, class Seq>
std::vector<T> copied(const Seq& seq) {
  if (seq._length == 0 || seq._buffer == nullptr) return {};
  return std::vector<T>(seq._buffer, seq._buffer + seq._length);
}

TriangleMesh meshFromWire(const rmpd_wire_Mesh& wire, const std::string& what) {
  const std::uint32_t coords = wire.vertices._length;
  const std::uint32_t indices = wire.indices._length;
  if (coords % 3 != 0)
    throw std::invalid_argument(what + ": " + std::to_string(coords) + " vertex coordinates is not a multiple of 3");
  if (indices % 3 != 0)
    throw std::invalid_argument(what + ": " + std::to_string(indices) + " triangle indices is not a multiple of 3");
  if (coords / 3 > kMaxMeshVertices)
    throw std::invalid_argument(what + ": " + std::to_string(coords / 3) + " vertices exceed the limit of " +
                                std::to_string(kMaxMeshVertices));
  if (indices / 3 > kMaxMeshTriangles)
    throw std::invalid_argument(what + ": " + std::to_string(indices / 3) + " triangles exceed the limit of " +
                                std::to_string(kMaxMeshTriangles));
  TriangleMesh mesh;
  mesh.vertices.reserve(coords / 3);
  for (std::uint32_t i = 0; i < coords; i += 3)
    mesh.vertices.emplace_back(wire.vertices._buffer[i], wire.vertices._buffer[i + 1], wire.vertices._buffer[i + 2]);
  mesh.triangles.reserve(indices / 3);
  for (std::uint32_t i = 0; i < indices; i += 3) {
    const std::uint32_t* t = wire.indices._buffer + i;
    // An index beyond the vertex count is caught by TriangleMesh::validate(); one beyond int's range
    // must be caught here, before the narrowing makes it look valid.
    for (int k = 0; k < 3; ++k)
      if (t[k] >= coords / 3)
        throw std::invalid_argument(what + ": triangle " + std::to_string(i / 3) + " has vertex index " +
                                    std::to_string(t[k]) + ", out of range for " + std::to_string(coords / 3) +
                                    " vertices");
    mesh.triangles.emplace_back(static_cast<int>(t[0]), static_cast<int>(t[1]), static_cast<int>(t[2]));
  }
  return mesh;
}

/** A pose goal from its wire fields (PlanRequest's goal_pose and the Scene's default_goal_pose);
 * empty when `pose` is. Throws std::invalid_argument naming `what` on a malformed one. */
template <class Seq>
std::optional<PoseTarget> poseFromWire(const Seq& pose, double positionTolerance, double angleTolerance,
                                       const Seq& approachAxis, const std::string& what) {
  if (pose._length == 0) return std::nullopt;
  return poseTargetFromValues(copied<double>(pose), copied<double>(approachAxis), positionTolerance, angleTolerance,
                              what);
}

/** The wire's values of a pose goal (none without one): x y z qx qy qz qw, and the approach axis. */
void wirePoseValues(const std::optional<PoseTarget>& target, std::vector<double>& pose, std::vector<double>& axis) {
  pose = target ? poseValues(*target) : std::vector<double>{};
  axis = target ? approachAxisValues(*target) : std::vector<double>{};
}

/** A path of the wire (PlanResult, PlanFeedback) as states; throws std::invalid_argument beyond the limit. */
std::vector<std::vector<double>> pathOf(const dds_sequence_rmpd_wire_State& wire) {
  if (wire._length > kMaxPathStates)
    throw std::invalid_argument("path of " + std::to_string(wire._length) + " states exceeds the limit");
  std::vector<std::vector<double>> path;
  path.reserve(wire._length);
  for (std::uint32_t i = 0; i < wire._length; ++i) path.push_back(copied<double>(wire._buffer[i].values));
  return path;
}

/** Lends `path` to `wire` through `states`, which holds the per-state sequences and must outlive it. */
void lendPath(dds_sequence_rmpd_wire_State& wire, std::vector<rmpd_wire_State>& states,
              const std::vector<std::vector<double>>& path) {
  states.resize(path.size());
  for (std::size_t i = 0; i < path.size(); ++i) lend(states[i].values, path[i], "path state");
  lend(wire, states, "path");
}

void flatten(const TriangleMesh& mesh, std::vector<double>& vertices, std::vector<std::uint32_t>& indices) {
  vertices.reserve(mesh.vertices.size() * 3);
  for (const auto& v : mesh.vertices) vertices.insert(vertices.end(), {v.x(), v.y(), v.z()});
  indices.reserve(mesh.triangles.size() * 3);
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) indices.push_back(static_cast<std::uint32_t>(t[k]));
}

SpaceKind spaceFromWire(rmpd_wire_SpaceKind space, const std::string& what) {
  switch (space) {
    case rmpd_wire_SPACE_R2:
      return SpaceKind::R2;
    case rmpd_wire_SPACE_SE2:
      return SpaceKind::SE2;
    case rmpd_wire_SPACE_SE3:
      return SpaceKind::SE3;
    case rmpd_wire_SPACE_JOINTS:
      return SpaceKind::JOINTS;
  }
  throw std::invalid_argument(what + ": unknown state space " + std::to_string(static_cast<int>(space)));
}

rmpd_wire_SpaceKind spaceToWire(SpaceKind space) {
  switch (space) {
    case SpaceKind::R2:
      return rmpd_wire_SPACE_R2;
    case SpaceKind::SE2:
      return rmpd_wire_SPACE_SE2;
    case SpaceKind::JOINTS:
      return rmpd_wire_SPACE_JOINTS;
    case SpaceKind::SE3:
      break;
  }
  return rmpd_wire_SPACE_SE3;
}

}  // namespace

// ---- Scene ----

msg::Scene Traits<msg::Scene>::keyOf(const Wire& wire) {
  msg::Scene scene;
  scene.description.name = text(wire.name);
  scene.version = wire.version;  // not a key, but what a rejection of a malformed scene must name
  return scene;
}

msg::Scene Traits<msg::Scene>::fromWire(const Wire& wire) {
  msg::Scene scene = keyOf(wire);
  scene.version = wire.version;
  SceneDescription& d = scene.description;
  const std::string what = "scene '" + d.name + "'";
  d.space = spaceFromWire(wire.space, what);
  if (wire.bitmap.width > kMaxBitmapSide || wire.bitmap.height > kMaxBitmapSide)
    throw std::invalid_argument(what + ": bitmap of " + std::to_string(wire.bitmap.width) + "x" +
                                std::to_string(wire.bitmap.height) + " cells exceeds the limit of " +
                                std::to_string(kMaxBitmapSide) + " per side");
  d.bitmap.width = static_cast<int>(wire.bitmap.width);
  d.bitmap.height = static_cast<int>(wire.bitmap.height);
  d.bitmap.cellSize = wire.bitmap.cell_size;
  d.bitmap.originX = wire.bitmap.origin_x;
  d.bitmap.originY = wire.bitmap.origin_y;
  d.bitmap.occupied = copied<std::uint8_t>(wire.bitmap.occupied);
  if (d.space != SpaceKind::R2 || wire.environment.indices._length > 0)
    d.environment = meshFromWire(wire.environment, what + " environment");
  if (wire.robot._length > kMaxRobotParts)
    throw std::invalid_argument(what + ": " + std::to_string(wire.robot._length) + " robot parts exceed the limit of " +
                                std::to_string(kMaxRobotParts));
  for (std::uint32_t i = 0; i < wire.robot._length; ++i)
    d.robot.push_back(meshFromWire(wire.robot._buffer[i], what + " robot part " + std::to_string(i)));
  d.lowerBounds = copied<double>(wire.lower_bounds);
  d.upperBounds = copied<double>(wire.upper_bounds);
  d.armUrdf = text(wire.arm_urdf);
  d.toolLink = text(wire.tool_link);
  const auto goalPose = poseFromWire(wire.default_goal_pose, wire.default_goal_position_tolerance,
                                     wire.default_goal_angle_tolerance, wire.default_goal_approach_axis,
                                     what + " default goal pose");
  const bool hasGoal = wire.default_goal._length > 0 || goalPose;
  if (wire.default_start._length > 0 || hasGoal) {
    if (wire.default_start._length == 0 || !hasGoal)
      throw std::invalid_argument(what + ": a default query needs both a start and a goal");
    if (wire.default_goal._length > 0 && goalPose)
      throw std::invalid_argument(what + ": a default query has either a goal state or a goal pose, not both");
    d.defaultQuery = Query{copied<double>(wire.default_start), copied<double>(wire.default_goal), goalPose};
  }
  return scene;
}

Traits<msg::Scene>::OwnedWire::OwnedWire(const msg::Scene& scene) {
  const SceneDescription& d = scene.description;
  wire_.name = lend(d.name);
  wire_.version = scene.version;
  wire_.space = spaceToWire(d.space);
  if (d.bitmap.width < 0 || d.bitmap.height < 0) throw std::invalid_argument("scene '" + d.name + "': negative bitmap size");
  wire_.bitmap.width = static_cast<std::uint32_t>(d.bitmap.width);
  wire_.bitmap.height = static_cast<std::uint32_t>(d.bitmap.height);
  wire_.bitmap.cell_size = d.bitmap.cellSize;
  wire_.bitmap.origin_x = d.bitmap.originX;
  wire_.bitmap.origin_y = d.bitmap.originY;
  lend(wire_.bitmap.occupied, d.bitmap.occupied, "bitmap");
  flatten(d.environment, environment_.vertices, environment_.indices);
  lend(wire_.environment.vertices, environment_.vertices, "environment vertices");
  lend(wire_.environment.indices, environment_.indices, "environment indices");
  robot_.resize(d.robot.size());
  robotWire_.resize(d.robot.size());
  for (std::size_t i = 0; i < d.robot.size(); ++i) {
    flatten(d.robot[i], robot_[i].vertices, robot_[i].indices);
    lend(robotWire_[i].vertices, robot_[i].vertices, "robot vertices");
    lend(robotWire_[i].indices, robot_[i].indices, "robot indices");
  }
  lend(wire_.robot, robotWire_, "robot parts");
  lend(wire_.lower_bounds, d.lowerBounds, "lower bounds");
  lend(wire_.upper_bounds, d.upperBounds, "upper bounds");
  if (d.defaultQuery) {
    start_ = d.defaultQuery->start;
    goal_ = d.defaultQuery->goal;
  }
  lend(wire_.default_start, start_, "default start");
  lend(wire_.default_goal, goal_, "default goal");
  wire_.arm_urdf = lend(d.armUrdf);
  wire_.tool_link = lend(d.toolLink);
  const auto& goalPose = d.defaultQuery ? d.defaultQuery->goalPose : std::nullopt;
  wirePoseValues(goalPose, goalPose_, approachAxis_);
  lend(wire_.default_goal_pose, goalPose_, "default goal pose");
  lend(wire_.default_goal_approach_axis, approachAxis_, "default goal approach axis");
  wire_.default_goal_position_tolerance = goalPose ? goalPose->positionTolerance : 0.0;
  wire_.default_goal_angle_tolerance = goalPose ? goalPose->angleTolerance : 0.0;
}

// ---- PlanRequest ----

msg::PlanRequest Traits<msg::PlanRequest>::keyOf(const Wire& wire) {
  msg::PlanRequest request;
  request.clientId = text(wire.client_id);
  request.requestId = wire.request_id;
  request.server = text(wire.server);  // not a key, but who must answer even a malformed request
  return request;
}

msg::PlanRequest Traits<msg::PlanRequest>::fromWire(const Wire& wire) {
  msg::PlanRequest request = keyOf(wire);
  request.scene = text(wire.scene);
  request.sceneVersion = wire.scene_version;
  request.planner = text(wire.planner);
  request.start = copied<double>(wire.start);
  request.goal = copied<double>(wire.goal);
  request.instances = wire.instances;
  request.timeBudget = wire.time_budget_s;
  switch (wire.objective) {
    case rmpd_wire_OBJECTIVE_LENGTH:
      request.objective = Objective::LENGTH;
      break;
    case rmpd_wire_OBJECTIVE_SMOOTHNESS:
      request.objective = Objective::SMOOTHNESS;
      break;
    default:
      throw std::invalid_argument("unknown objective " + std::to_string(static_cast<int>(wire.objective)));
  }
  request.seed = wire.seed;
  request.postProcess = wire.post_process;
  request.clearanceMargin = wire.clearance_margin;
  request.streamFeedback = wire.stream_feedback;
  request.goalPose = poseFromWire(wire.goal_pose, wire.goal_position_tolerance, wire.goal_angle_tolerance,
                                  wire.goal_approach_axis, "goal pose");
  return request;
}

Traits<msg::PlanRequest>::OwnedWire::OwnedWire(const msg::PlanRequest& r) {
  wire_.client_id = lend(r.clientId);
  wire_.request_id = r.requestId;
  wire_.scene = lend(r.scene);
  wire_.scene_version = r.sceneVersion;
  wire_.planner = lend(r.planner);
  lend(wire_.start, r.start, "start");
  lend(wire_.goal, r.goal, "goal");
  wire_.instances = r.instances;
  wire_.time_budget_s = r.timeBudget;
  wire_.objective = r.objective == Objective::SMOOTHNESS ? rmpd_wire_OBJECTIVE_SMOOTHNESS : rmpd_wire_OBJECTIVE_LENGTH;
  wire_.seed = r.seed;
  wire_.post_process = r.postProcess;
  wire_.server = lend(r.server);
  wire_.clearance_margin = r.clearanceMargin;
  wire_.stream_feedback = r.streamFeedback;
  wirePoseValues(r.goalPose, goalPose_, approachAxis_);
  lend(wire_.goal_pose, goalPose_, "goal pose");
  lend(wire_.goal_approach_axis, approachAxis_, "goal approach axis");
  wire_.goal_position_tolerance = r.goalPose ? r.goalPose->positionTolerance : 0.0;
  wire_.goal_angle_tolerance = r.goalPose ? r.goalPose->angleTolerance : 0.0;
}

// ---- PlanResult ----

msg::PlanResult Traits<msg::PlanResult>::keyOf(const Wire& wire) {
  msg::PlanResult result;
  result.clientId = text(wire.client_id);
  result.requestId = wire.request_id;
  return result;
}

msg::PlanResult Traits<msg::PlanResult>::fromWire(const Wire& wire) {
  msg::PlanResult r = keyOf(wire);
  if (wire.status < rmpd_wire_STATUS_SOLVED || wire.status > rmpd_wire_STATUS_SERVER_LOST)
    throw std::invalid_argument("unknown plan status " + std::to_string(static_cast<int>(wire.status)));
  // The wire enum and msg::PlanStatus list the same values in the same order (static_asserts below).
  r.status = static_cast<msg::PlanStatus>(wire.status);
  r.message = text(wire.message);
  r.path = pathOf(wire.path);
  r.length = wire.length;
  r.qsmt = wire.qsmt;
  r.collisionChecks = wire.collision_checks;
  r.planningTime = wire.planning_time_s;
  r.serverTime = wire.server_time_s;
  r.instancesRun = wire.instances_run;
  r.instancesSolved = wire.instances_solved;
  r.scene = text(wire.scene);
  r.sceneVersion = wire.scene_version;
  r.serverId = text(wire.server_id);
  r.clearance = wire.clearance;
  r.postProcessingChecks = wire.post_processing_checks;
  return r;
}

static_assert(static_cast<int>(msg::PlanStatus::SOLVED) == rmpd_wire_STATUS_SOLVED);
static_assert(static_cast<int>(msg::PlanStatus::TIMEOUT) == rmpd_wire_STATUS_TIMEOUT);
static_assert(static_cast<int>(msg::PlanStatus::NO_SOLUTION) == rmpd_wire_STATUS_NO_SOLUTION);
static_assert(static_cast<int>(msg::PlanStatus::INVALID_START) == rmpd_wire_STATUS_INVALID_START);
static_assert(static_cast<int>(msg::PlanStatus::INVALID_GOAL) == rmpd_wire_STATUS_INVALID_GOAL);
static_assert(static_cast<int>(msg::PlanStatus::UNKNOWN_SCENE) == rmpd_wire_STATUS_UNKNOWN_SCENE);
static_assert(static_cast<int>(msg::PlanStatus::SCENE_VERSION_MISMATCH) == rmpd_wire_STATUS_SCENE_VERSION_MISMATCH);
static_assert(static_cast<int>(msg::PlanStatus::BAD_REQUEST) == rmpd_wire_STATUS_BAD_REQUEST);
static_assert(static_cast<int>(msg::PlanStatus::CANCELLED) == rmpd_wire_STATUS_CANCELLED);
static_assert(static_cast<int>(msg::PlanStatus::OVERLOADED) == rmpd_wire_STATUS_OVERLOADED);
static_assert(static_cast<int>(msg::PlanStatus::SERVER_ERROR) == rmpd_wire_STATUS_SERVER_ERROR);
static_assert(static_cast<int>(msg::PlanStatus::SERVER_LOST) == rmpd_wire_STATUS_SERVER_LOST);

Traits<msg::PlanResult>::OwnedWire::OwnedWire(const msg::PlanResult& r) {
  wire_.client_id = lend(r.clientId);
  wire_.request_id = r.requestId;
  wire_.status = static_cast<rmpd_wire_PlanStatus>(r.status);
  wire_.message = lend(r.message);
  lendPath(wire_.path, path_, r.path);
  wire_.length = r.length;
  wire_.qsmt = r.qsmt;
  wire_.collision_checks = r.collisionChecks;
  wire_.planning_time_s = r.planningTime;
  wire_.server_time_s = r.serverTime;
  wire_.instances_run = r.instancesRun;
  wire_.instances_solved = r.instancesSolved;
  wire_.scene = lend(r.scene);
  wire_.scene_version = r.sceneVersion;
  wire_.server_id = lend(r.serverId);
  wire_.clearance = r.clearance;
  wire_.post_processing_checks = r.postProcessingChecks;
}

// ---- PlanFeedback ----

msg::PlanFeedback Traits<msg::PlanFeedback>::keyOf(const Wire& wire) {
  msg::PlanFeedback feedback;
  feedback.clientId = text(wire.client_id);
  feedback.requestId = wire.request_id;
  return feedback;
}

msg::PlanFeedback Traits<msg::PlanFeedback>::fromWire(const Wire& wire) {
  msg::PlanFeedback f = keyOf(wire);
  if (wire.event < rmpd_wire_FEEDBACK_FIRST_SOLUTION || wire.event > rmpd_wire_FEEDBACK_INSTANCE_FAILED)
    throw std::invalid_argument("unknown feedback event " + std::to_string(static_cast<int>(wire.event)));
  f.event = static_cast<msg::PlanFeedback::Event>(wire.event);
  f.sequence = wire.event_number;
  f.instance = wire.instance;
  f.stage = text(wire.stage);
  f.message = text(wire.message);
  f.elapsed = wire.elapsed_s;
  f.collisionChecks = wire.collision_checks;
  f.instancesSolved = wire.instances_solved;
  f.instances = wire.instances;
  f.path = pathOf(wire.path);
  f.length = wire.length;
  f.qsmt = wire.qsmt;
  f.serverId = text(wire.server_id);
  return f;
}

static_assert(static_cast<int>(msg::PlanFeedback::Event::FIRST_SOLUTION) == rmpd_wire_FEEDBACK_FIRST_SOLUTION);
static_assert(static_cast<int>(msg::PlanFeedback::Event::STAGE_DONE) == rmpd_wire_FEEDBACK_STAGE_DONE);
static_assert(static_cast<int>(msg::PlanFeedback::Event::INSTANCE_FINISHED) == rmpd_wire_FEEDBACK_INSTANCE_FINISHED);
static_assert(static_cast<int>(msg::PlanFeedback::Event::INSTANCE_FAILED) == rmpd_wire_FEEDBACK_INSTANCE_FAILED);

Traits<msg::PlanFeedback>::OwnedWire::OwnedWire(const msg::PlanFeedback& f) {
  wire_.client_id = lend(f.clientId);
  wire_.request_id = f.requestId;
  wire_.event_number = f.sequence;
  wire_.instance = f.instance;
  wire_.event = static_cast<rmpd_wire_FeedbackEvent>(f.event);
  wire_.stage = lend(f.stage);
  wire_.message = lend(f.message);
  wire_.elapsed_s = f.elapsed;
  wire_.collision_checks = f.collisionChecks;
  wire_.instances_solved = f.instancesSolved;
  wire_.instances = f.instances;
  lendPath(wire_.path, path_, f.path);
  wire_.length = f.length;
  wire_.qsmt = f.qsmt;
  wire_.server_id = lend(f.serverId);
}

// ---- Cancel ----

msg::Cancel Traits<msg::Cancel>::fromWire(const Wire& wire) { return msg::Cancel{text(wire.client_id), wire.request_id}; }

Traits<msg::Cancel>::OwnedWire::OwnedWire(const msg::Cancel& cancel) {
  wire_.client_id = lend(cancel.clientId);
  wire_.request_id = cancel.requestId;
}

// ---- Claim ----

msg::Claim Traits<msg::Claim>::keyOf(const Wire& wire) {
  msg::Claim claim;
  claim.clientId = text(wire.client_id);
  claim.requestId = wire.request_id;
  return claim;
}

msg::Claim Traits<msg::Claim>::fromWire(const Wire& wire) {
  msg::Claim claim = keyOf(wire);
  if (wire.state != rmpd_wire_CLAIM_PLANNING && wire.state != rmpd_wire_CLAIM_ANSWERED)
    throw std::invalid_argument("unknown claim state " + std::to_string(static_cast<int>(wire.state)));
  claim.serverId = text(wire.server_id);
  claim.state = wire.state == rmpd_wire_CLAIM_ANSWERED ? msg::Claim::State::ANSWERED : msg::Claim::State::PLANNING;
  return claim;
}

Traits<msg::Claim>::OwnedWire::OwnedWire(const msg::Claim& claim) {
  wire_.client_id = lend(claim.clientId);
  wire_.request_id = claim.requestId;
  wire_.server_id = lend(claim.serverId);
  wire_.state = claim.state == msg::Claim::State::ANSWERED ? rmpd_wire_CLAIM_ANSWERED : rmpd_wire_CLAIM_PLANNING;
}

// ---- ServerStatus ----

msg::ServerStatus Traits<msg::ServerStatus>::keyOf(const Wire& wire) {
  msg::ServerStatus status;
  status.serverId = text(wire.server_id);
  return status;
}

msg::ServerStatus Traits<msg::ServerStatus>::fromWire(const Wire& wire) {
  msg::ServerStatus s = keyOf(wire);
  s.threads = wire.threads;
  s.cores = wire.cores;
  s.queueDepth = wire.queue_depth;
  s.queueCapacity = wire.queue_capacity;
  s.activeRequests = wire.active_requests;
  s.requestsServed = wire.requests_served;
  s.incarnation = wire.incarnation;
  for (std::uint32_t i = 0; i < wire.scenes._length; ++i) {
    const auto& info = wire.scenes._buffer[i];
    s.scenes.push_back(msg::SceneInfo{text(info.name), info.version, info.ready});
  }
  for (std::uint32_t i = 0; i < wire.rejected_scenes._length; ++i) {
    const auto& rejection = wire.rejected_scenes._buffer[i];
    s.rejectedScenes.push_back(msg::SceneRejection{text(rejection.name), rejection.version, text(rejection.reason)});
  }
  if (wire.peers._length > kMaxFleetPeers)
    throw std::invalid_argument("server " + s.serverId + " lists " + std::to_string(wire.peers._length) +
                                " peers, over the limit of " + std::to_string(kMaxFleetPeers));
  for (std::uint32_t i = 0; i < wire.peers._length; ++i) s.peers.push_back(text(wire.peers._buffer[i]));
  return s;
}

Traits<msg::ServerStatus>::OwnedWire::OwnedWire(const msg::ServerStatus& s) {
  wire_.server_id = lend(s.serverId);
  wire_.threads = s.threads;
  wire_.cores = s.cores;
  wire_.queue_depth = s.queueDepth;
  wire_.queue_capacity = s.queueCapacity;
  wire_.active_requests = s.activeRequests;
  wire_.requests_served = s.requestsServed;
  wire_.incarnation = s.incarnation;
  scenes_.resize(s.scenes.size());
  for (std::size_t i = 0; i < s.scenes.size(); ++i) {
    scenes_[i].name = lend(s.scenes[i].name);
    scenes_[i].version = s.scenes[i].version;
    scenes_[i].ready = s.scenes[i].ready;
  }
  lend(wire_.scenes, scenes_, "scenes");
  rejections_.resize(s.rejectedScenes.size());
  for (std::size_t i = 0; i < s.rejectedScenes.size(); ++i) {
    rejections_[i].name = lend(s.rejectedScenes[i].name);
    rejections_[i].version = s.rejectedScenes[i].version;
    rejections_[i].reason = lend(s.rejectedScenes[i].reason);
  }
  lend(wire_.rejected_scenes, rejections_, "rejected scenes");
  peers_.clear();
  for (const std::string& peer : s.peers) peers_.push_back(lend(peer));
  lend(wire_.peers, peers_, "peers");
}

}  // namespace rmpd::wire
