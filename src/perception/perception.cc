#include "perception/perception.h"

#include <algorithm>
#include <cmath>

namespace autopath::perception {
namespace {

constexpr double kInset_m = 1e-3;

// Segment a-b against a circle: the nearest point of the segment to the centre is inside.
bool SegmentHitsCircle(const Vec2& c, double r, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((c - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - c).norm() < r;
}

// Segment a-b against an oriented box: slab test in the box's frame.
bool SegmentHitsBox(const Pose2& pose, double half_len, double half_wid, const Vec2& a, const Vec2& b) {
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
  auto to_local = [&](const Vec2& p) {
    const Vec2 d = p - pose.position();
    return Vec2(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
  };
  const Vec2 p = to_local(a), q = to_local(b), dir = q - p;
  double t0 = 0.0, t1 = 1.0;
  const double half[2] = {half_len, half_wid};
  for (int k = 0; k < 2; ++k) {
    if (std::abs(dir[k]) < 1e-12) {
      if (std::abs(p[k]) >= half[k]) return false;
      continue;
    }
    double ta = (-half[k] - p[k]) / dir[k], tb = (half[k] - p[k]) / dir[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 >= t1) return false;
  }
  return true;
}

}  // namespace

Pose2 SensorPose(const Pose2& rear_axle, const SensorMount& mount) {
  const Vec2 p = rear_axle.Transform(mount.forward_m, 0.0);
  return {p.x(), p.y(), rear_axle.yaw_rad};
}

bool SegmentHits(const Obstacle& o, const Vec2& a, const Vec2& b) {
  if (ShapeOf(o.kind) == ObstacleShape::kCylinder) return SegmentHitsCircle(o.pose.position(), o.radius_m, a, b);
  return SegmentHitsBox(o.pose, 0.5 * o.length_m, 0.5 * o.width_m, a, b);
}

std::vector<Vec2> OutlinePoints(const Obstacle& o, const Vec2& from) {
  std::vector<Vec2> pts;
  const Vec2 c = o.pose.position();
  if (ShapeOf(o.kind) == ObstacleShape::kCylinder) {
    pts.push_back(c);
    const Vec2 d = c - from;
    const double dist = d.norm();
    const double r = std::max(0.0, o.radius_m - kInset_m);
    if (dist > r) {
      pts.push_back(c - r * d / dist);  // the point nearest the sensor
      // Tangent points seen from `from`.
      const double base = std::atan2(-d.y(), -d.x());
      const double half = std::acos(r / dist);
      for (double sgn : {-1.0, 1.0}) pts.push_back(c + r * Vec2(std::cos(base + sgn * half), std::sin(base + sgn * half)));
    }
    return pts;
  }
  const double hl = std::max(0.0, 0.5 * o.length_m - kInset_m), hw = std::max(0.0, 0.5 * o.width_m - kInset_m);
  for (double fx : {-1.0, 0.0, 1.0}) {
    for (double fy : {-1.0, 0.0, 1.0}) {
      if (fx == 0.0 && fy == 0.0) continue;
      pts.push_back(o.pose.Transform(fx * hl, fy * hw));
    }
  }
  return pts;
}

bool InCone(const Pose2& sensor, const scenario::SensorCone& cone, const Vec2& p) {
  const Vec2 d = p - sensor.position();
  return d.norm() <= cone.range_m && std::abs(WrapAngle(std::atan2(d.y(), d.x()) - sensor.yaw_rad)) <= 0.5 * cone.fov_rad;
}

bool LineOfSight(const Vec2& from, const Vec2& to, const std::vector<Obstacle>& occluders, std::size_t skip) {
  for (std::size_t j = 0; j < occluders.size(); ++j) {
    if (j != skip && SegmentHits(occluders[j], from, to)) return false;
  }
  return true;
}

bool Visible(const Pose2& sensor, const scenario::SensorCone& cone, const std::vector<Obstacle>& occluders, const Vec2& p) {
  return InCone(sensor, cone, p) && LineOfSight(sensor.position(), p, occluders);
}

std::vector<Obstacle> Perceive(const Pose2& sensor, const scenario::SensorCone& cone, const std::vector<Obstacle>& world) {
  std::vector<Obstacle> seen;
  const Vec2 origin = sensor.position();
  for (std::size_t i = 0; i < world.size(); ++i) {
    for (const Vec2& p : OutlinePoints(world[i], origin)) {
      if (InCone(sensor, cone, p) && LineOfSight(origin, p, world, i)) {
        seen.push_back(world[i]);
        break;
      }
    }
  }
  return seen;
}

}  // namespace autopath::perception
