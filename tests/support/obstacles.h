// Roadway items for tests, built one way: a barrel (a cylinder) and a box; and the clearance of a
// rectangle to a barrel.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>

#include "common/geometry.h"
#include "common/obstacle.h"

namespace autopath::testing {

inline Obstacle MakeBarrel(double x_m, double y_m, double radius_m = 0.3, std::string id = "barrel") {
  Obstacle o;
  o.id = std::move(id);
  o.kind = ObstacleKind::kBarrel;
  o.pose = {x_m, y_m, 0.0};
  o.radius_m = radius_m;
  o.height_m = 1.0;
  return o;
}

inline Obstacle MakeBox(double x_m, double y_m, double yaw_rad, double length_m, double width_m,
                        ObstacleKind kind = ObstacleKind::kBarricade, std::string id = "box") {
  Obstacle o;
  o.id = std::move(id);
  o.kind = kind;
  o.pose = {x_m, y_m, yaw_rad};
  o.length_m = length_m;
  o.width_m = width_m;
  o.height_m = 1.0;
  return o;
}

// Distance from a rectangle (centre pose, half length along its heading, half width) to a barrel's
// circle; negative when they overlap.
inline double RectangleToBarrel(const Pose2& centre, double half_length_m, double half_width_m, const Obstacle& barrel) {
  const Vec2 rel = barrel.pose.position() - centre.position();
  const Vec2 h = centre.heading();
  const double du = std::max(std::abs(rel.dot(h)) - half_length_m, 0.0);
  const double dw = std::max(std::abs(h.x() * rel.y() - h.y() * rel.x()) - half_width_m, 0.0);
  return std::hypot(du, dw) - barrel.radius_m;
}

}  // namespace autopath::testing
