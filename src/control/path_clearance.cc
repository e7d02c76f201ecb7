#include "control/path_clearance.h"

#include <algorithm>
#include <cmath>

namespace autopath::control {
namespace {

bool Same(const std::vector<Obstacle>& a, const std::vector<Obstacle>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const Obstacle& p, const Obstacle& q) {
    return p.id == q.id && p.pose.x_m == q.pose.x_m && p.pose.y_m == q.pose.y_m && p.pose.yaw_rad == q.pose.yaw_rad;
  });
}

}  // namespace

const char* ToString(Clearance::Limit limit) {
  switch (limit) {
    case Clearance::Limit::kBlocked: return "an obstacle";
    case Clearance::Limit::kUnknown: return "unseen ground";
    case Clearance::Limit::kEnd: return "the path's end";
  }
  return "?";
}

PathClearance::PathClearance(const VehicleParams& vehicle, const collision::CollisionConfig& collision,
                             const scenario::SensorCone& cone, const perception::SensorMount& mount)
    : vehicle_(vehicle), checker_(vehicle, collision), cone_(cone), mount_(mount) {}

void PathClearance::SetObstacles(const std::vector<Obstacle>& known) {
  if (!Same(known, checker_.obstacles())) checker_.SetObstacles(known);
}

Clearance PathClearance::Along(const std::vector<Pose2>& path, double from_s_m, const Pose2& car) const {
  Clearance c{Clearance::Limit::kEnd, from_s_m};
  if (path.size() < 2) return c;
  const Pose2 sensor = perception::SensorPose(car, mount_);
  const double bumper_m = vehicle_.rear_axle_to_front_m();
  const double step = checker_.config().edge_resolution_m;
  double seg_start = 0.0;   // arc length at path[i]
  double s = from_s_m;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Pose2& a = path[i];
    const Pose2& b = path[i + 1];
    const double len = (b.position() - a.position()).norm();
    for (; s <= seg_start + len; s += step) {
      const double t = len > 0.0 ? std::clamp((s - seg_start) / len, 0.0, 1.0) : 0.0;
      const Pose2 p{a.x_m + t * (b.x_m - a.x_m), a.y_m + t * (b.y_m - a.y_m),
                    WrapAngle(a.yaw_rad + t * WrapAngle(b.yaw_rad - a.yaw_rad))};
      const bool blocked = !checker_.IsPoseFree(p);
      if (blocked || !perception::Visible(sensor, cone_, checker_.obstacles(), p.Transform(bumper_m, 0.0))) {
        c.limit = blocked ? Clearance::Limit::kBlocked : Clearance::Limit::kUnknown;
        c.s_m = std::max(from_s_m, s - step);
        return c;
      }
    }
    seg_start += len;
  }
  c.s_m = std::max(from_s_m, seg_start);
  return c;
}

}  // namespace autopath::control
