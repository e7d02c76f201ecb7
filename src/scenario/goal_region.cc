#include "scenario/goal_region.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/polygon.h"

namespace autopath::scenario {
namespace {

// `a` turned into [0, 2 pi).
double Turned(double a) {
  a = std::fmod(a, 2.0 * M_PI);
  return a < 0.0 ? a + 2.0 * M_PI : a;
}

}  // namespace

bool AngleInInterval(const Interval& i, double angle_rad) { return Turned(angle_rad - i.lo) <= i.hi - i.lo + 1e-12; }

double AngleOffInterval(const Interval& i, double angle_rad) {
  if (AngleInInterval(i, angle_rad)) return 0.0;
  return std::min(std::abs(WrapAngle(angle_rad - i.lo)), std::abs(WrapAngle(angle_rad - i.hi)));
}

bool GoalArea::Contains(const Vec2& p) const { return DistanceOutside(p) <= 1e-9; }

double GoalArea::DistanceOutside(const Vec2& p) const {
  switch (shape) {
    case Shape::kCircle: return std::max(0.0, (p - pose.position()).norm() - radius_m);
    case Shape::kRectangle: {
      const Vec2 d = p - pose.position();
      const Vec2 h = pose.heading();
      const double along = std::abs(d.dot(h)) - 0.5 * length_m;
      const double across = std::abs(h.x() * d.y() - h.y() * d.x()) - 0.5 * width_m;
      return std::hypot(std::max(along, 0.0), std::max(across, 0.0));
    }
    case Shape::kPolygon: return InPolygon(points, p) ? 0.0 : OutlineDistance(points, p);
  }
  return std::numeric_limits<double>::infinity();
}

double GoalArea::Depth(const Vec2& p) const {
  if (!Contains(p)) return 0.0;
  switch (shape) {
    case Shape::kCircle: return std::max(0.0, radius_m - (p - pose.position()).norm());
    case Shape::kRectangle: {
      const Vec2 d = p - pose.position();
      const Vec2 h = pose.heading();
      return std::max(0.0, std::min(0.5 * length_m - std::abs(d.dot(h)), 0.5 * width_m - std::abs(h.x() * d.y() - h.y() * d.x())));
    }
    case Shape::kPolygon: return OutlineDistance(points, p);
  }
  return 0.0;
}

Vec2 GoalArea::Centre() const {
  if (shape != Shape::kPolygon || points.empty()) return pose.position();
  Vec2 lo = points.front(), hi = lo;
  for (const Vec2& q : points) {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  return 0.5 * (lo + hi);
}

double GoalArea::Reach() const {
  switch (shape) {
    case Shape::kCircle: return radius_m;
    case Shape::kRectangle: return 0.5 * std::hypot(length_m, width_m);
    case Shape::kPolygon: {
      double r = 0.0;
      for (const Vec2& q : points) r = std::max(r, (q - Centre()).norm());
      return r;
    }
  }
  return 0.0;
}

bool InGoalRegion(const std::vector<GoalState>& region, const Pose2& pose, double speed_mps, double t_s,
                  double rear_axle_to_centre_m) {
  const Vec2 centre = pose.Transform(rear_axle_to_centre_m, 0.0);
  for (const GoalState& s : region) {
    if (s.time_s && !s.time_s->Contains(t_s)) continue;
    if (s.orientation_rad && !AngleInInterval(*s.orientation_rad, pose.yaw_rad)) continue;
    if (s.speed_mps && !(speed_mps >= s.speed_mps->lo - kStandstillSlack_mps && speed_mps <= s.speed_mps->hi + kStandstillSlack_mps)) {
      continue;
    }
    if (!s.areas.empty() && std::none_of(s.areas.begin(), s.areas.end(), [&](const GoalArea& a) { return a.Contains(centre); })) {
      continue;
    }
    return true;
  }
  return false;
}

}  // namespace autopath::scenario
