#include "scenario/scenario.h"

#include <cmath>

namespace autopath::scenario {

const char* ToString(LineType type) {
  switch (type) {
    case LineType::kSolid: return "solid";
    case LineType::kDashed: return "dashed";
    case LineType::kRoadEdge: return "road_edge";
    case LineType::kCurb: return "curb";
    case LineType::kVirtual: return "virtual";
  }
  return "unknown";
}

const std::map<std::string, MapProjection>& MapProjectionNames() {
  static const std::map<std::string, MapProjection> kNames{
      {"tangent", MapProjection::kTangent}, {"mgrs", MapProjection::kMgrs}, {"local", MapProjection::kLocal}};
  return kNames;
}

const char* ToString(MapProjection projection) {
  for (const auto& [name, p] : MapProjectionNames()) {
    if (p == projection) return name.c_str();
  }
  return "unknown";
}

bool GoalReached(const Goal& goal, const Pose2& pose, double speed_mps, double t_s, double rear_axle_to_centre_m) {
  if (!goal.region.empty()) return InGoalRegion(goal.region, pose, speed_mps, t_s, rear_axle_to_centre_m);
  return (pose.position() - goal.pose.position()).norm() <= goal.tolerance_m &&
         std::abs(WrapAngle(pose.yaw_rad - goal.pose.yaw_rad)) <= goal.yaw_tolerance_rad &&
         std::abs(speed_mps) <= goal.max_speed_mps;
}

}  // namespace autopath::scenario
