// What every planner returns (OMPL PlannerStatus / Ceres Summary style): a status with a message, the
// path and the figures of the search. Planners never throw while planning. One type for the lattice
// planner, the hybrid planner and the OMPL baselines (issue 14, item 1): the figures a planner does
// not produce stay at their zero values (a lattice plan draws no samples, only a Reeds-Shepp path
// reverses).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/geometry.h"
#include "planning/plan_trace.h"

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

// One solution better than those before it, as an anytime planner reports it.
struct Improvement {
  double time_s = 0.0;           // since Plan was called
  double length_m = 0.0;
  double cost = 0.0;             // the planner's own cost (the OMPL baselines': the length)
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
  // Every improved solution, in order, the last one `path` (empty unless found; the lattice planner's
  // one solution is its only entry).
  std::vector<Improvement> improvements;
  int iterations = 0;            // the hybrid planner's forward searches
  int samples_added = 0;         // the hybrid planner's samples kept
  int samples_rejected = 0;      // ... and drawn but in collision or illegal
  double reverse_length_m = 0.0; // the OMPL baselines' Reeds-Shepp path: length driven in reverse
  int cusps = 0;                 // ... and changes of gear along it
  std::optional<PlanTrace> trace;   // with HybridPlannerConfig::record_trace

  bool IsSolutionUsable() const { return status == PlanStatus::kFound; }
};

}  // namespace autopath::planning
