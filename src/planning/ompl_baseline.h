// The free-space baselines of Table I (issue 5, item 2; paper section IV-B: "The free-space baseline
// uses out-of-the-box AIT*"): OMPL 1.5.2's AIT* and BIT*, stock (default batch sizes, rewire factors and
// informed sampling), on the same collision model, drivable area and objective as the lattice and the
// hybrid planner, returning a PlanResult like them.
//
// Choices:
// - State space: Reeds-Shepp (SE(2), forward and reverse arcs and straights) with the lattice's
//   MinTurnRadius (the kinematic 4.67 m times LatticeConfig::turn_radius_margin, 7.0 m by default), so
//   every planner of the bench is held to the same curvature limit. Not Dubins: Debian's OMPL 1.5.2 is
//   built with assertions on and AIT* aborts the whole process on DubinsStateSpace (AITstar.cpp:810,
//   shared/DEPENDENCIES.md trap 6); a test guards that AIT* runs on Reeds-Shepp. Reeds-Shepp paths
//   may reverse: PlanResult has no gear, so OmplBaselineResult counts the reversing length and cusps.
// - Drivable area: the state space's bounds are the bounding box of the car lanes' boundaries, grown
//   by rear_axle_to_centre_m() because states are rear-axle poses; a state is valid when the footprint's
//   centre lies on a car lane (inside the polygon of its left and right boundaries, Boost.Geometry) and
//   CollisionChecker::IsPoseFree holds. Only the centre is held to the road, as the lattice's nodes and
//   the hybrid planner's samples are; the collision model keeps the car off the obstacles.
// - Motions: checked along the Reeds-Shepp curve every CollisionConfig::edge_resolution_m of its length
//   (the checker's own edge resolution) by a small motion validator of ours: OMPL's
//   ReedsSheppMotionValidator spaces its checks by the chord and the heading change instead, which
//   under-checks curves that loop and over-checks turns. The goal is the destination pose itself (an OMPL GoalState: AIT* and BIT* need a
//   sampleable goal), where the lattice ends too (its goal node is the map point at the goal).
// - Objective: path length (OMPL's PathLengthOptimizationObjective, the Reeds-Shepp length).
// - Budget: solve() gets a PlannerTerminationCondition that ends at the budget (counted from the start
//   of Plan, set-up included) or, with stop_at_first_solution, once the intermediate solution callback
//   has reported a solution. No solution within the budget is kTimeout with no path, also when OMPL's
//   iteration overran the budget and found one late (the overrun is in time_s and the message).
// - Anytime figures: the intermediate solution callback records the time and length of every
//   improvement; the result is the best path at the end, found at final_solution_s.
// - Seeds: OMPL planners and samplers draw from RNG instances seeded from one process-wide seed
//   generator, so Plan calls ompl::RNG::setSeed(seed) before it builds the space and the planner, and
//   a run is deterministic for its seed (the first solution exactly; the final one depends on how many
//   iterations fit the budget). This is global state: runs must be sequential, never concurrent.
//   OMPL reports an error each time the seed is set after the first RNG exists; Plan captures OMPL's
//   console output for the run (also global) and drops that one expected message.
// - Path conversion: each Reeds-Shepp piece is sampled every `path_step_m`; curvature is the steering
//   curvature (+1/r on a left arc, -1/r on a right one, 0 on a straight, whatever the gear); lane is the
//   lane of the nearest map point.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "collision/collision_checker.h"
#include "common/vehicle_params.h"
#include "map/map_index.h"
#include "planning/lattice_builder.h"
#include "planning/lattice_planner.h"
#include "planning/plan_result.h"

namespace autopath::planning {

enum class OmplPlanner { kAitStar, kBitStar };

// "aitstar", "bitstar" (the bench's planner names).
const char* ToString(OmplPlanner planner);

struct OmplBaselineConfig {
  OmplPlanner planner = OmplPlanner::kAitStar;
  double time_budget_s = 10.0;
  bool stop_at_first_solution = false;
  double path_step_m = 0.5;           // spacing of the returned PathPoints along each Reeds-Shepp piece

  // Ceres style: false and a message naming the field when a value is out of range.
  bool IsValid(std::string* error) const;
};

struct OmplSolution {
  double time_s = 0.0;                // from the start of Plan
  double length_m = 0.0;
};

struct OmplBaselineResult {
  PlanResult plan;                    // the best path at the end (status, path, length, counts, time_s)
  std::vector<OmplSolution> solutions;   // every improvement reported by the planner, in order
  double reverse_length_m = 0.0;      // of the returned path
  int cusps = 0;                      // changes of gear along the returned path

  bool has_first() const { return plan.IsSolutionUsable() && !solutions.empty(); }
  const OmplSolution& first() const { return solutions.front(); }
  const OmplSolution& final() const { return solutions.back(); }
};

class OmplBaseline {
 public:
  // Everything given must outlive the baseline; `index` indexes the map planned on. Throws
  // std::invalid_argument if `config` is not valid or the map has no car lane.
  OmplBaseline(const map::MapIndex& index, const collision::CollisionChecker& checker, const VehicleParams& vehicle,
               const LatticeConfig& lattice, const OmplBaselineConfig& config);
  ~OmplBaseline();
  OmplBaseline(const OmplBaseline&) = delete;
  OmplBaseline& operator=(const OmplBaseline&) = delete;

  // One seeded run from `start` (rear-axle pose) to `destination.pose` (its tolerances are not used:
  // the goal is the pose). OMPL's seed is seed mod (2^32 - 1) + 1 (OMPL takes 32 bits and refuses 0).
  // Never throws: invalid_start / invalid_goal when a pose is off the drivable area or in collision,
  // timeout when no solution came within the budget, no_path when OMPL gave up for another reason
  // (with its message).
  OmplBaselineResult Plan(const Pose2& start, const Destination& destination, std::uint64_t seed) const;

  // The state validity test the planners use: footprint centre on a car lane and pose collision-free.
  bool IsStateValid(const Pose2& pose) const;
  bool OnDrivableArea(const Pose2& pose) const;

  double turning_radius_m() const { return turning_radius_m_; }

 private:
  struct DrivableArea;
  const map::MapIndex* index_;
  const collision::CollisionChecker* checker_;
  VehicleParams vehicle_;
  OmplBaselineConfig config_;
  double turning_radius_m_;
  std::unique_ptr<DrivableArea> area_;
};

}  // namespace autopath::planning
