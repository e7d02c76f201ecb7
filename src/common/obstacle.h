// Roadway items as the scenario places them and as perception, collision checks and the plants see
// them. A barrel, a cone or a pillar is a vertical cylinder; a barricade, a sign and a parked car are
// boxes; a polygon item (a wall, a building, a kerbed island: CommonRoad's polygon obstacles, issue
// 13) is a vertical prism over a simple polygon.
#pragma once

#include <string>
#include <vector>

#include "common/geometry.h"

namespace autopath {

// kPedestrian, kCyclist and kCar are moving items (common/moving_obstacle.h); the others stand still.
enum class ObstacleKind { kBarrel, kCone, kBarricade, kSign, kParkedCar, kPillar, kPolygon, kPedestrian, kCyclist, kCar };

enum class ObstacleShape { kCylinder, kBox, kPolygon };

inline ObstacleShape ShapeOf(ObstacleKind kind) {
  switch (kind) {
    case ObstacleKind::kBarrel:
    case ObstacleKind::kCone:
    case ObstacleKind::kPillar:
    case ObstacleKind::kPedestrian: return ObstacleShape::kCylinder;
    case ObstacleKind::kPolygon: return ObstacleShape::kPolygon;
    default: return ObstacleShape::kBox;
  }
}

const char* ToString(ObstacleKind kind);

// A static item is identified by its id and pose: code that caches derived data (the collision
// model, the corridor) compares those.
struct Obstacle {
  std::string id;                 // unique within a scenario
  ObstacleKind kind = ObstacleKind::kBarrel;
  Pose2 pose;                     // centre of the footprint on the ground
  // Cylinder: radius_m and height_m; box: length_m (along yaw), width_m, height_m.
  // Polygon: `outline` (counter-clockwise, simple: common/polygon.h) and `pieces` (convex,
  // counter-clockwise, tiling the outline), both in the item's frame (forward, left of `pose`), and
  // height_m. MakePolygonObstacle sets `pose` to the centre of the outline's bounding box with yaw 0
  // and length_m x width_m to that box, so code that bounds an item by its box (a reach of half its
  // diagonal about `pose`) stays conservative for a polygon too.
  double radius_m = 0.0;
  double length_m = 0.0;
  double width_m = 0.0;
  double height_m = 0.0;
  std::vector<Vec2> outline = {};
  std::vector<std::vector<Vec2>> pieces = {};
  // A moving item's velocity (world frame, m/s) as perception reports it; zero for a static item.
  Vec2 velocity = Vec2::Zero();
};

// A polygon item over the world-frame ring `points` (any orientation, closed or not; see
// NormalizedPolygon). Throws std::invalid_argument when the ring is not a simple polygon with an area,
// or the height is not positive.
Obstacle MakePolygonObstacle(std::string id, const std::vector<Vec2>& points, double height_m);

// A polygon item's outline (or one of its pieces) in the world frame.
std::vector<Vec2> ToWorld(const Obstacle& o, const std::vector<Vec2>& local);

}  // namespace autopath
