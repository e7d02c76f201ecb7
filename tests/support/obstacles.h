// Roadway items for tests, built one way: a barrel (a cylinder) and a box.
#pragma once

#include <string>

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

}  // namespace autopath::testing
