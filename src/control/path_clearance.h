// How far along a path the car may go on what it knows (issue 12, items 2 and 3): the arc length of
// the last pose before the first one that is blocked by a remembered obstacle or lies outside what
// the sensor sees now, or the path's end. The speed governor (control/stop_governor.h) keeps the
// speed references below the speed the car can stop from before it; the minimum-risk stop
// (control/stopping.h) stops the car before it. One function for both, so the car never plans to go
// where its stop would not.
//
// Choices:
// - Blocked: the footprint grown by the collision config's safety margin meets a known obstacle
//   (CollisionChecker::IsPoseFree), at poses every edge_resolution_m along the path.
// - Unknown: the pose's front bumper centre (the part of the car that gets there first) is outside
//   the sensor cone, or a known obstacle hides it from the sensor (perception::Visible). Only what the
//   sensor sees now counts: a stretch seen free and then left behind the cone's edge is unknown again.
//   That is conservative but never wrong, and it needs no memory of free space.
// - The first pose bad for either reason ends the walk; the last good one's arc length is returned
//   (the first pose itself when it is bad: the car has no clear room at all).
// Not thread-safe (the collision checker's query state).
#pragma once

#include <string>
#include <vector>

#include "collision/collision_checker.h"
#include "common/geometry.h"
#include "common/obstacle.h"
#include "common/vehicle_params.h"
#include "perception/perception.h"
#include "scenario/scenario.h"

namespace autopath::control {

struct Clearance {
  enum class Limit { kBlocked, kUnknown, kEnd };
  Limit limit = Limit::kEnd;
  double s_m = 0.0;                  // arc length from the path's first pose
};

const char* ToString(Clearance::Limit limit);

class PathClearance {
 public:
  // Throws std::invalid_argument for an invalid collision config.
  PathClearance(const VehicleParams& vehicle, const collision::CollisionConfig& collision,
                const scenario::SensorCone& cone, const perception::SensorMount& mount);

  // The obstacles known now (remembered from perception); rebuilds the collision model only when
  // they changed.
  void SetObstacles(const std::vector<Obstacle>& known);

  // Walks `path` (rear-axle poses in order) from arc length `from_s_m` for a car at `car` (where the
  // sensor is). An empty or one-pose path has no room: kEnd at from_s_m.
  Clearance Along(const std::vector<Pose2>& path, double from_s_m, const Pose2& car) const;

 private:
  VehicleParams vehicle_;
  collision::CollisionChecker checker_;
  scenario::SensorCone cone_;
  perception::SensorMount mount_;
};

}  // namespace autopath::control
