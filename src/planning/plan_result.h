// What a planner returns (OMPL PlannerStatus / Ceres Summary style): a status with a message, the path
// and the figures of the search. Planners never throw while planning.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/geometry.h"

namespace autopath::planning {

enum class PlanStatus { kFound, kNoPath, kTimeout, kInvalidStart, kInvalidGoal };

// "found", "no_path", "timeout", "invalid_start", "invalid_goal" (the bench's JSON values).
const char* ToString(PlanStatus status);

struct PathPoint {
  Pose2 pose;                    // rear-axle pose
  double s_m = 0.0;              // arc length from the path's start
  double curvature_1pm = 0.0;    // signed, positive turning left
  int lane = -1;                 // map lane the point belongs to (the start connection: the lane it joins)
  // A point of a park manoeuvre (an EdgeKind::kPark edge, lattice_builder.h), from its lead on the lane
  // to the parked pose: the lot and the slot it parks in (RoadMap::parking_lots); -1 elsewhere.
  int parking_lot = -1;
  int parking_slot = -1;
};

struct PlanResult {
  PlanStatus status = PlanStatus::kNoPath;
  std::string message;
  std::vector<PathPoint> path;   // empty unless found
  double length_m = 0.0;
  double cost = 0.0;             // length plus lane-change penalties
  int lane_changes = 0;
  std::int64_t expansions = 0;   // nodes settled by the forward search
  std::int64_t edges_in_collision = 0;
  std::int64_t collision_checks = 0;   // footprint poses checked
  double time_s = 0.0;

  bool IsSolutionUsable() const { return status == PlanStatus::kFound; }
};

}  // namespace autopath::planning
