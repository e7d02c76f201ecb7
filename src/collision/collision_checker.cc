#include "collision/collision_checker.h"

#include <stdexcept>

namespace autopath::collision {

bool CollisionConfig::IsValid(std::string* error) const {
  auto fail = [&](const std::string& m) {
    if (error) *error = "Invalid configuration. " + m;
    return false;
  };
  if (!(safety_margin_m >= 0.0 && safety_margin_m < 5.0)) {
    return fail("CollisionConfig::safety_margin_m = " + std::to_string(safety_margin_m) + ". Violated constraint: 0 <= x < 5");
  }
  if (!(edge_resolution_m > 0.0 && edge_resolution_m <= 2.0)) {
    return fail("CollisionConfig::edge_resolution_m = " + std::to_string(edge_resolution_m) + ". Violated constraint: 0 < x <= 2");
  }
  return true;
}

CollisionChecker::CollisionChecker(const VehicleParams& vehicle, const CollisionConfig& config)
    : vehicle_(vehicle), config_(config) {
  std::string error;
  if (!config.IsValid(&error)) throw std::invalid_argument(error);
}

void CollisionChecker::SetObstacles(const std::vector<Obstacle>& obstacles) {
  obstacles_ = obstacles;
  placed_.clear();
  for (const Obstacle& o : obstacles) {
    switch (ShapeOf(o.kind)) {
      case ObstacleShape::kCylinder:
        placed_.push_back({Circle{o.pose.position(), o.radius_m}, o.pose.position(), o.radius_m});
        break;
      case ObstacleShape::kBox: {
        const Rectangle r = Rectangle::At(o.pose, o.length_m, o.width_m);
        placed_.push_back({r, r.centre, r.circumradius_m()});
        break;
      }
    }
  }
}

Rectangle CollisionChecker::Footprint(const Pose2& pose, double margin_m) const {
  const Vec2 c = pose.Transform(vehicle_.rear_axle_to_centre_m(), 0.0);
  return Rectangle::At({c.x(), c.y(), pose.yaw_rad}, vehicle_.length_m + 2 * margin_m, vehicle_.width_m + 2 * margin_m);
}

int CollisionChecker::PoseBlocker(const Pose2& pose) const {
  ++pose_checks_;
  const Rectangle grown = Footprint(pose, config_.safety_margin_m);
  const double reach = grown.circumradius_m();
  for (std::size_t i = 0; i < placed_.size(); ++i) {
    const Placed& p = placed_[i];
    const double apart = reach + p.reach_m;
    if ((p.centre - grown.centre).squaredNorm() > apart * apart) continue;
    if (std::visit([&](const auto& shape) { return Separation(grown, shape); }, p.shape) <= 0.0) return static_cast<int>(i);
  }
  return -1;
}

bool CollisionChecker::IsPoseFree(const Pose2& pose) const { return PoseBlocker(pose) < 0; }

int CollisionChecker::PathBlocker(const std::vector<Pose2>& poses) const {
  if (poses.empty()) return -1;
  if (const int hit = PoseBlocker(poses.front()); hit >= 0) return hit;
  const double step = config_.edge_resolution_m;
  double carry = 0.0;   // path length since the last checked pose
  for (std::size_t i = 1; i < poses.size(); ++i) {
    const Pose2& a = poses[i - 1];
    const Pose2& b = poses[i];
    const double len = (b.position() - a.position()).norm();
    const double dyaw = WrapAngle(b.yaw_rad - a.yaw_rad);
    double s = step - carry;
    for (; s < len; s += step) {
      const double t = s / len;
      const int hit = PoseBlocker({a.x_m + t * (b.x_m - a.x_m), a.y_m + t * (b.y_m - a.y_m), WrapAngle(a.yaw_rad + t * dyaw)});
      if (hit >= 0) return hit;
    }
    carry = len - (s - step);
  }
  return carry < 1e-9 ? -1 : PoseBlocker(poses.back());
}

bool CollisionChecker::IsPathFree(const std::vector<Pose2>& poses) const { return PathBlocker(poses) < 0; }

ObstacleDistance CollisionChecker::Distance(const Pose2& pose) const {
  const Rectangle real = Footprint(pose, 0.0);
  const double reach = real.circumradius_m();
  ObstacleDistance best;
  for (std::size_t i = 0; i < placed_.size(); ++i) {
    const Placed& p = placed_[i];
    if ((p.centre - real.centre).norm() - reach - p.reach_m >= best.distance_m) continue;   // cannot be nearer
    const double d = std::visit([&](const auto& shape) { return SignedDistance(real, shape); }, p.shape);
    if (d < best.distance_m) best = {d, static_cast<int>(i)};
  }
  return best;
}

}  // namespace autopath::collision
