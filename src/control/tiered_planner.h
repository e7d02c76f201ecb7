// The planner a stack runs beside its control loop (planner_worker.h), with a preferred clearance
// (issue 12): each plan first searches with the footprint grown by `preferred_margin_m`, and only when
// that finds no path (or the start is not free with it) with the collision config's safety margin.
// A driver keeps well clear of a barrel when the road leaves room, and squeezes past it only when it
// does not: the safety suite's random barrel fields had the hybrid planner thread 2.0 to 2.1 m gaps
// between a barrel and the road edge (0.1 to 0.2 m either side of the Bolt) with the next lane empty,
// because its cost is length only, and the corridor MPC then met a corridor it could not hold at
// speed. A gap narrower than the car plus both preferred margins is still driven, with the safety
// margin, as before.
//
// Choices:
// - One planner per margin, each with its own collision checker (a planner keeps the collision
//   results and the edges it disabled for its life: they hold for one margin only). Both are built
//   at once; a preferred margin not above the safety margin gives one tier.
// - The result is the tier's that found the path; its work figures (collision checks, expansions,
//   time) are those of every tier run, so a modelled planner latency charges both searches.
// - Each tier's plan gets the whole TerminationCondition (its budget runs from that plan's start).
// - The supervisor keeps checking the path it follows with the safety margin: a path planned with the
//   preferred margin stays valid while the safety margin holds, and a replan prefers clearance again.
// Not thread-safe: one thread plans (the planner worker's).
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "collision/collision_checker.h"
#include "common/obstacle.h"
#include "common/vehicle_params.h"
#include "planning/plan_result.h"
#include "planning/planner.h"

namespace autopath::control {

class TieredPlanner {
 public:
  // Makes a planner, its destination set, that checks with `checker` (which outlives it).
  using Build = std::function<std::unique_ptr<planning::Planner>(const collision::CollisionChecker& checker)>;

  // Throws std::invalid_argument for an invalid collision config, a negative preferred margin or an
  // invalid condition.
  TieredPlanner(const VehicleParams& vehicle, const collision::CollisionConfig& collision, double preferred_margin_m,
                const Build& build, planning::TerminationCondition condition);

  planning::PlanResult Plan(const Pose2& start, const std::vector<Obstacle>& obstacles);

 private:
  struct Tier {
    double margin_m = 0.0;
    std::unique_ptr<collision::CollisionChecker> checker;
    std::unique_ptr<planning::Planner> planner;
  };
  std::vector<Tier> tiers_;   // the preferred margin first
  planning::TerminationCondition condition_;
};

}  // namespace autopath::control
