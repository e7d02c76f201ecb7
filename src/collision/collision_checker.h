// The vehicle's collision model (issue 4, item 4): the Bolt EUV's footprint rectangle (its real length
// and width, from VehicleParams) against the roadway items (cylinders for barrels, cones and pillars,
// boxes for barricades, signs and parked cars, convex pieces for polygon items), in exact planar geometry. Poses are rear-axle poses; the footprint's centre is
// rear_axle_to_centre_m() ahead of the rear axle.
//
// Choices:
// - The check is planar and exact: the footprint is a rectangle, a cylinder a circle and a box a
//   rectangle, compared with the closed forms of collision/planar_shapes.h (rectangle-circle distance
//   field, separating axes and corner distances for two rectangles). FCL was used before; its signed
//   distance (libccd EPA) aborted the process on touching and penetrating boxes (FCL issues 322 and
//   578) and threw on degenerate faces, and its 3-D shapes had to be extruded to be planar.
// - Free/in-collision checks use the footprint grown by `safety_margin_m` on every side (a rectangle,
//   so the margin is exact along the sides and slightly conservative at the corners); distance queries
//   use the real footprint, so the runner's metrics measure what the car touches. Touching counts as
//   in collision.
// - A polygon item is the union of its convex pieces (common/polygon.h), each checked as a shape of
//   its own: apart, the smallest distance over the pieces is the polygon's; overlapping, the reported
//   depth is the deepest into one piece, which is negative (in collision) but may be smaller than the
//   union's penetration depth where the footprint straddles two pieces.
// - No broad-phase tree: a bounding-circle and a bounding-box test per shape skip those that cannot
//   meet or beat the nearest so far; with 256 obstacles a pose check takes about 0.2 us and a distance 2 us, with
//   FCL's AABB tree 3 and 100 us (tests/collision/collision_bench.cc). Scenarios hold tens.
// - Counters report how many poses were checked; the planners report them per plan.
// Not thread-safe (the counter is mutable state).
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <variant>
#include <vector>

#include "collision/planar_shapes.h"
#include "common/geometry.h"
#include "common/obstacle.h"
#include "common/vehicle_params.h"

namespace autopath::collision {

struct CollisionConfig {
  // Grown on every side of the footprint for free/in-collision checks. Scenario B's gap is 2.0 m for a
  // 1.77 m wide car, so a margin above 0.115 m closes it for every planner.
  double safety_margin_m = 0.1;
  double edge_resolution_m = 0.25;   // spacing of the pose checks along an edge

  // Ceres style: false and a message naming the field when a value is out of range.
  bool IsValid(std::string* error) const;
};

struct ObstacleDistance {
  // Signed distance from the real footprint to the nearest obstacle surface: positive when clear,
  // zero when touching, negative when penetrating (minus the penetration depth: the shortest
  // translation that separates them). +inf with no obstacles.
  double distance_m = std::numeric_limits<double>::infinity();
  int obstacle = -1;                 // index into the obstacles given to SetObstacles, -1 if none
};

class CollisionChecker {
 public:
  // Throws std::invalid_argument if `config` is not valid (the config layer validates it first).
  CollisionChecker(const VehicleParams& vehicle, const CollisionConfig& config);

  // Replaces the obstacle set (e.g. when perception reports new items).
  void SetObstacles(const std::vector<Obstacle>& obstacles);
  const std::vector<Obstacle>& obstacles() const { return obstacles_; }

  // Whether the grown footprint at rear-axle pose `pose` is clear of every obstacle. Counts one check.
  bool IsPoseFree(const Pose2& pose) const;

  // Whether the poses along the polyline `poses` (rear-axle poses, in order) are clear, checked every
  // edge_resolution_m of path length and at both ends; position is interpolated linearly and yaw along
  // the shorter way. Stops at the first pose in collision. A single pose is checked as a pose.
  bool IsPathFree(const std::vector<Pose2>& poses) const;
  // The same walks, saying which obstacle blocks: the index (into obstacles()) of one the grown
  // footprint meets at the pose, or at the path's first pose in collision; -1 when free.
  int PoseBlocker(const Pose2& pose) const;
  int PathBlocker(const std::vector<Pose2>& poses) const;

  // Signed distance of the real footprint at `pose` to the nearest obstacle (see ObstacleDistance):
  // exact to rounding, the penetration depth included. Never throws.
  ObstacleDistance Distance(const Pose2& pose) const;

  std::int64_t pose_checks() const { return pose_checks_; }
  void ResetCounters() const { pose_checks_ = 0; }

  const CollisionConfig& config() const { return config_; }
  const VehicleParams& vehicle() const { return vehicle_; }

 private:
  // An obstacle (or one convex piece of a polygon item) as a planar shape, with the radius of a circle
  // about its centre and the axis-aligned box that hold it.
  struct Placed {
    std::variant<Circle, Rectangle, ConvexPolygon> shape;
    Vec2 centre;
    double reach_m = 0.0;
    Vec2 box_min, box_max;
    int obstacle = -1;               // index into obstacles_
  };

  // The footprint at rear-axle pose `pose`, grown by `margin_m` on every side.
  Rectangle Footprint(const Pose2& pose, double margin_m) const;

  VehicleParams vehicle_;
  CollisionConfig config_;
  std::vector<Obstacle> obstacles_;
  std::vector<Placed> placed_;       // obstacles_ in the same order, a polygon item's pieces in a row
  mutable std::int64_t pose_checks_ = 0;
};

}  // namespace autopath::collision
