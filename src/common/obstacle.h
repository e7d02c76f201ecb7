// Roadway items as the scenario places them and as perception, collision checks and the plants see
// them. A barrel or a cone is a vertical cylinder; a barricade, a sign and a parked car are boxes.
#pragma once

#include <string>

#include "common/geometry.h"

namespace autopath {

enum class ObstacleKind { kBarrel, kCone, kBarricade, kSign, kParkedCar };

enum class ObstacleShape { kCylinder, kBox };

inline ObstacleShape ShapeOf(ObstacleKind kind) {
  return (kind == ObstacleKind::kBarrel || kind == ObstacleKind::kCone) ? ObstacleShape::kCylinder
                                                                          : ObstacleShape::kBox;
}

const char* ToString(ObstacleKind kind);

struct Obstacle {
  std::string id;                 // unique within a scenario
  ObstacleKind kind = ObstacleKind::kBarrel;
  Pose2 pose;                     // centre of the footprint on the ground
  // Cylinder: radius_m and height_m; box: length_m (along yaw), width_m, height_m.
  double radius_m = 0.0;
  double length_m = 0.0;
  double width_m = 0.0;
  double height_m = 0.0;
};

}  // namespace autopath
