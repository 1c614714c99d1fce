#include "common/files/QueryProto.h"

namespace rmpd {

namespace {

std::vector<double> values(const google::protobuf::RepeatedField<double>& field) {
  return std::vector<double>(field.begin(), field.end());
}

}  // namespace

Query queryFromProto(const store::Query& query, const std::string& what) {
  Query out{values(query.start()), values(query.goal())};
  if (query.has_goal_pose()) {
    const store::PoseGoal& goal = query.goal_pose();
    out.goalPose = poseTargetFromValues(values(goal.pose()), values(goal.approach_axis()), goal.position_tolerance(),
                                        goal.angle_tolerance(), what + " goal pose");
  }
  return out;
}

void queryToProto(const Query& query, store::Query& out) {
  out.mutable_start()->Add(query.start.begin(), query.start.end());
  out.mutable_goal()->Add(query.goal.begin(), query.goal.end());
  if (!query.goalPose) return;
  const PoseTarget& target = *query.goalPose;
  store::PoseGoal& goal = *out.mutable_goal_pose();
  for (double v : poseValues(target)) goal.add_pose(v);
  for (double v : approachAxisValues(target)) goal.add_approach_axis(v);
  goal.set_position_tolerance(target.positionTolerance);
  goal.set_angle_tolerance(target.angleTolerance);
}

}  // namespace rmpd
