#include "collision/collision_checker.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "common/invalid_config.h"

namespace autopath::collision {

bool CollisionConfig::IsValid(std::string* error) const {
  return InRange(error, "CollisionConfig", "safety_margin_m", safety_margin_m, Range{0.0, 5.0, false, true}) &&
         InRange(error, "CollisionConfig", "edge_resolution_m", edge_resolution_m, Range::OpenClosed(0.0, 2.0));
}

CollisionChecker::CollisionChecker(const VehicleParams& vehicle, const CollisionConfig& config)
    : vehicle_(vehicle), config_(config) {
  std::string error;
  if (!config.IsValid(&error)) throw std::invalid_argument(error);
}

void CollisionChecker::SetObstacles(const std::vector<Obstacle>& obstacles) {
  obstacles_ = obstacles;
  placed_.clear();
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const Obstacle& o = obstacles[i];
    const int index = static_cast<int>(i);
    auto round = [&](auto shape, const Vec2& centre, double reach) {
      const Vec2 r(reach, reach);
      placed_.push_back({shape, centre, reach, centre - r, centre + r, index});
    };
    switch (ShapeOf(o.kind)) {
      case ObstacleShape::kCylinder: round(Circle{o.pose.position(), o.radius_m}, o.pose.position(), o.radius_m); break;
      case ObstacleShape::kBox: {
        const Rectangle r = Rectangle::At(o.pose, o.length_m, o.width_m);
        round(r, r.centre, r.circumradius_m());
        break;
      }
      case ObstacleShape::kPolygon:
        for (const std::vector<Vec2>& local : o.pieces) {
          ConvexPolygon piece{ToWorld(o, local)};
          Vec2 lo = piece.vertices.front(), hi = lo;
          for (const Vec2& v : piece.vertices) {
            lo = lo.cwiseMin(v);
            hi = hi.cwiseMax(v);
          }
          const Vec2 centre = 0.5 * (lo + hi);
          double reach = 0.0;
          for (const Vec2& v : piece.vertices) reach = std::max(reach, (v - centre).norm());
          placed_.push_back({std::move(piece), centre, reach, lo, hi, index});
        }
        break;
    }
  }
}

namespace {

// Distance between two axis-aligned boxes (0 when they overlap).
double BoxGap(const Vec2& a_min, const Vec2& a_max, const Vec2& b_min, const Vec2& b_max) {
  const double dx = std::max({0.0, b_min.x() - a_max.x(), a_min.x() - b_max.x()});
  const double dy = std::max({0.0, b_min.y() - a_max.y(), a_min.y() - b_max.y()});
  return std::hypot(dx, dy);
}

}  // namespace

Rectangle CollisionChecker::Footprint(const Pose2& pose, double margin_m) const {
  const Vec2 c = pose.Transform(vehicle_.rear_axle_to_centre_m(), 0.0);
  return Rectangle::At({c.x(), c.y(), pose.yaw_rad}, vehicle_.length_m + 2 * margin_m, vehicle_.width_m + 2 * margin_m);
}

int CollisionChecker::PoseBlocker(const Pose2& pose) const {
  ++pose_checks_;
  const Rectangle grown = Footprint(pose, config_.safety_margin_m);
  const double reach = grown.circumradius_m();
  const Vec2 r(reach, reach), lo = grown.centre - r, hi = grown.centre + r;
  for (const Placed& p : placed_) {
    const double apart = reach + p.reach_m;
    if ((p.centre - grown.centre).squaredNorm() > apart * apart) continue;
    if ((p.box_min.array() > hi.array()).any() || (p.box_max.array() < lo.array()).any()) continue;
    if (std::visit([&](const auto& shape) { return Separation(grown, shape); }, p.shape) <= 0.0) return p.obstacle;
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
  const Vec2 r(reach, reach), lo = real.centre - r, hi = real.centre + r;
  ObstacleDistance best;
  for (const Placed& p : placed_) {
    if ((p.centre - real.centre).norm() - reach - p.reach_m >= best.distance_m) continue;   // cannot be nearer
    const double box_gap = BoxGap(lo, hi, p.box_min, p.box_max);   // a lower bound of a distance > 0
    if (box_gap > 0.0 && box_gap >= best.distance_m) continue;
    const double d = std::visit([&](const auto& shape) { return SignedDistance(real, shape); }, p.shape);
    if (d < best.distance_m) best = {d, p.obstacle};
  }
  return best;
}

}  // namespace autopath::collision
