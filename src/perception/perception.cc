#include "perception/perception.h"

#include <algorithm>
#include <cmath>

#include "common/polygon.h"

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

// Segment a-b against a polygon item: through its interior when an end lies strictly inside or the
// segment crosses an edge (a box test first: most items are far from most sight lines).
bool SegmentHitsPolygon(const Obstacle& o, const Vec2& a, const Vec2& b) {
  const Vec2 half(0.5 * o.length_m, 0.5 * o.width_m);
  const double c = std::cos(o.pose.yaw_rad), s = std::sin(o.pose.yaw_rad);
  const Vec2 reach(std::abs(c) * half.x() + std::abs(s) * half.y(), std::abs(s) * half.x() + std::abs(c) * half.y());
  const Vec2 lo = o.pose.position() - reach, hi = o.pose.position() + reach;
  if ((a.array().min(b.array()) > hi.array()).any() || (a.array().max(b.array()) < lo.array()).any()) return false;
  const std::vector<Vec2> ring = ToWorld(o, o.outline);
  auto strictly_inside = [&](const Vec2& p) { return InPolygon(ring, p) && OutlineDistance(ring, p) > 1e-9; };
  if (strictly_inside(a) || strictly_inside(b)) return true;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Vec2& p = ring[i];
    const Vec2& q = ring[(i + 1) % ring.size()];
    // A proper crossing: each segment's ends on either side of the other's line.
    const double d1 = (q - p).x() * (a - p).y() - (q - p).y() * (a - p).x();
    const double d2 = (q - p).x() * (b - p).y() - (q - p).y() * (b - p).x();
    const double d3 = (b - a).x() * (p - a).y() - (b - a).y() * (p - a).x();
    const double d4 = (b - a).x() * (q - a).y() - (b - a).y() * (q - a).x();
    if (((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))) return true;
  }
  // Through a corner into the interior: the midpoint test catches a segment entering at one corner and
  // leaving at another.
  return strictly_inside(0.5 * (a + b));
}

// A polygon item's outline points: its corners, pulled in along their bisectors, and points at most
// kPolygonSpacing_m apart along its edges, pulled in along the edges' normals (a wall hundreds of metres
// long beside the car has points in the cone although its corners are not).
constexpr double kPolygonSpacing_m = 1.0;

std::vector<Vec2> PolygonOutlinePoints(const Obstacle& o) {
  const std::vector<Vec2> ring = ToWorld(o, o.outline);   // counter-clockwise: the interior is on the left
  std::vector<Vec2> pts;
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& prev = ring[(i + n - 1) % n];
    const Vec2& v = ring[i];
    const Vec2& next = ring[(i + 1) % n];
    const Vec2 in = (prev - v).normalized(), out = (next - v).normalized();
    Vec2 bisector = in + out;
    const double turn = (v - prev).x() * (next - v).y() - (v - prev).y() * (next - v).x();
    if (bisector.norm() < 1e-9) bisector = Vec2(-out.y(), out.x());
    bisector.normalize();
    if (turn < 0.0) bisector = -bisector;   // a reflex corner: the interior lies the other way
    pts.push_back(v + kInset_m * bisector);
    const Vec2 e = next - v;
    const double len = e.norm();
    const int m = std::max(1, static_cast<int>(std::ceil(len / kPolygonSpacing_m)));
    const Vec2 normal = Vec2(-e.y(), e.x()) / len;
    for (int k = 0; k < m; ++k) pts.push_back(v + ((k + 0.5) / m) * e + kInset_m * normal);
  }
  return pts;
}

}  // namespace

Pose2 SensorPose(const Pose2& rear_axle, const SensorMount& mount) {
  const Vec2 p = rear_axle.Transform(mount.forward_m, 0.0);
  return {p.x(), p.y(), rear_axle.yaw_rad};
}

bool SegmentHits(const Obstacle& o, const Vec2& a, const Vec2& b) {
  switch (ShapeOf(o.kind)) {
    case ObstacleShape::kCylinder: return SegmentHitsCircle(o.pose.position(), o.radius_m, a, b);
    case ObstacleShape::kBox: return SegmentHitsBox(o.pose, 0.5 * o.length_m, 0.5 * o.width_m, a, b);
    case ObstacleShape::kPolygon: return SegmentHitsPolygon(o, a, b);
  }
  return false;
}

std::vector<Vec2> OutlinePoints(const Obstacle& o, const Vec2& from) {
  if (ShapeOf(o.kind) == ObstacleShape::kPolygon) return PolygonOutlinePoints(o);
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
