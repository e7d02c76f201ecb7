// The vehicle's collision model (issue 4, item 4): the Bolt EUV's footprint rectangle (its real length
// and width, from VehicleParams) against the roadway items (cylinders for barrels and cones, boxes for
// barricades, signs and parked cars), with FCL. Poses are rear-axle poses; the footprint's centre is
// rear_axle_to_centre_m() ahead of the rear axle.
//
// Choices:
// - The check is planar. FCL works in 3D, so every shape is extruded to one common height, centred on
//   the ground plane: FCL's answers are then the planar ones (a low cone cannot be "passed over", and a
//   penetration is never resolved upwards).
// - Free/in-collision checks use the footprint grown by `safety_margin_m` on every side (a rectangle,
//   so the margin is exact along the sides and slightly conservative at the corners); distance queries
//   use the real footprint, so the runner's metrics measure what the car touches.
// - Obstacles sit in a dynamic AABB tree (FCL broad phase); SetObstacles rebuilds it and calls
//   update(), which FCL needs after objects change (shared/DEPENDENCIES.md, trap 7). FCL's default GJK
//   solver (GST_LIBCCD) is kept: GST_INDEP gave wrong signs on penetrating box/cylinder pairs.
// - Counters report how many poses were checked; the planners report them per plan.
// Not thread-safe (the counters and the query object are mutable state).
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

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
  // zero when touching, negative when penetrating (by about the penetration depth). +inf with no
  // obstacles.
  double distance_m = std::numeric_limits<double>::infinity();
  int obstacle = -1;                 // index into the obstacles given to SetObstacles, -1 if none
};

class CollisionChecker {
 public:
  // Throws std::invalid_argument if `config` is not valid (the config layer validates it first).
  CollisionChecker(const VehicleParams& vehicle, const CollisionConfig& config);
  ~CollisionChecker();
  CollisionChecker(CollisionChecker&&) noexcept;
  CollisionChecker& operator=(CollisionChecker&&) noexcept;

  // Replaces the obstacle set (e.g. when perception reports new items).
  void SetObstacles(const std::vector<Obstacle>& obstacles);
  const std::vector<Obstacle>& obstacles() const { return obstacles_; }

  // Whether the grown footprint at rear-axle pose `pose` is clear of every obstacle. Counts one check.
  bool IsPoseFree(const Pose2& pose) const;

  // Whether the poses along the polyline `poses` (rear-axle poses, in order) are clear, checked every
  // edge_resolution_m of path length and at both ends; position is interpolated linearly and yaw along
  // the shorter way. Stops at the first pose in collision. A single pose is checked as a pose.
  bool IsPathFree(const std::vector<Pose2>& poses) const;

  // Signed distance of the real footprint at `pose` to the nearest obstacle (see ObstacleDistance).
  // Never throws: where FCL's signed distance fails on touching shapes, a touching pair reads 0.
  ObstacleDistance Distance(const Pose2& pose) const;

  std::int64_t pose_checks() const { return pose_checks_; }
  void ResetCounters() const { pose_checks_ = 0; }

  const CollisionConfig& config() const { return config_; }
  const VehicleParams& vehicle() const { return vehicle_; }

 private:
  struct Fcl;
  VehicleParams vehicle_;
  CollisionConfig config_;
  std::vector<Obstacle> obstacles_;
  std::unique_ptr<Fcl> fcl_;
  mutable std::int64_t pose_checks_ = 0;
};

}  // namespace autopath::collision
