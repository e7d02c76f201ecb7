#include "scenario/scenario.h"

#include <cmath>

#include "common/invalid_config.h"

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

bool UpstreamErrors::IsValid(std::string* error) const {
  auto in = [&](const char* field, double value, const Range& range) {
    return InRange(error, "UpstreamErrors", field, value, range);
  };
  return in("detection_sigma_m", detection_sigma_m, Range::Closed(0.0, 5.0)) &&
         in("miss_probability", miss_probability, Range{0.0, 1.0, false, true}) &&
         in("false_detections.rate_hz", false_rate_hz, Range::Closed(0.0, 100.0)) &&
         in("false_detections.size_m", false_size_m, Range::OpenClosed(0.0, 10.0)) &&
         in("false_detections.lifetime_s", false_lifetime_s, Range::OpenClosed(0.0, 60.0)) &&
         in("detection_latency_s", detection_latency_s, Range::Closed(0.0, 2.0)) &&
         in("drift_sigma_m", drift_sigma_m, Range::Closed(0.0, 5.0));
}

}  // namespace autopath::scenario
