// The free-space baselines of Table I (issue 5, item 2; paper section IV-B: "The free-space baseline
// uses out-of-the-box AIT*"): OMPL 1.5.2's AIT* and BIT*, stock (default batch sizes, rewire factors and
// informed sampling), on the same collision model, drivable area and objective as the lattice and the
// hybrid planner, behind the same Planner interface (planner.h) and returning the same PlanResult.
//
// Choices:
// - State space: Reeds-Shepp (SE(2), forward and reverse arcs and straights) with the lattice's
//   MinTurnRadius (the kinematic 4.67 m times LatticeConfig::turn_radius_margin, 7.0 m by default), so
//   every planner of the bench is held to the same curvature limit. Not Dubins: Debian's OMPL 1.5.2 is
//   built with assertions on and AIT* aborts the whole process on DubinsStateSpace (AITstar.cpp:810,
//   shared/DEPENDENCIES.md trap 6); a test guards that AIT* runs on Reeds-Shepp. Reeds-Shepp paths
//   may reverse: PathPoint has no gear, so the result counts the reversing length and the cusps.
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
// - Budget: solve() gets a PlannerTerminationCondition that ends at the TerminationCondition's budget
//   (counted from the start of Plan, set-up included, on its clock) or, with stop_at_first_solution,
//   once the intermediate solution callback has reported a solution. No solution within the budget is
//   kTimeout with no path, also when OMPL's iteration overran the budget and found one late (the
//   overrun is in time_s and the message).
// - Anytime figures: the intermediate solution callback records the time and length of every
//   improvement (PlanResult::improvements); the result is the best path at the end, the last of them.
// - Destination: the goal pose itself (its tolerances are not used), checked at each Plan against the
//   obstacles the checker holds then; SetDestination only stores it.
// - Seeds: OMPL planners and samplers draw from RNG instances seeded from one process-wide seed
//   generator, so Plan calls ompl::RNG::setSeed with the config's `seed` (mod 2^32 - 1, plus 1: OMPL
//   takes 32 bits and refuses 0) before it builds the space and the planner, and every Plan of a
//   baseline is the same run for its seed (the first solution exactly; the final one depends on how
//   many iterations fit the budget). This is global state: runs must be sequential, never concurrent.
//   OMPL reports an error each time the seed is set after the first RNG exists; Plan captures OMPL's
//   console output for the run (also global) and drops that one expected message.
// - Path conversion: each Reeds-Shepp piece is sampled every `path_step_m`; curvature is the steering
//   curvature (+1/r on a left arc, -1/r on a right one, 0 on a straight, whatever the gear); lane is the
//   lane of the nearest map point.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "collision/collision_checker.h"
#include "common/vehicle_params.h"
#include "map/map_index.h"
#include "planning/lattice_builder.h"
#include "planning/plan_result.h"
#include "planning/planner.h"

namespace autopath::planning {

enum class OmplPlanner { kAitStar, kBitStar };

// "aitstar", "bitstar" (the bench's planner names).
const char* ToString(OmplPlanner planner);

struct OmplBaselineConfig {
  OmplPlanner planner = OmplPlanner::kAitStar;
  bool stop_at_first_solution = false;
  std::uint64_t seed = 1;
  double path_step_m = 0.5;           // spacing of the returned PathPoints along each Reeds-Shepp piece

  // Ceres style: false and a message naming the field when a value is out of range.
  bool IsValid(std::string* error) const;
};

// Plan never throws: invalid_start / invalid_goal when a pose is off the drivable area or in collision
// (or no destination was set), timeout when no solution came within the budget, no_path when OMPL gave
// up for another reason (with its message). The result's improvements, reverse_length_m and cusps are
// this planner's figures (plan_result.h).
class OmplBaseline final : public Planner {
 public:
  // Everything given must outlive the baseline; `index` indexes the map planned on. Throws
  // std::invalid_argument if `config` is not valid or the map has no car lane.
  OmplBaseline(const map::MapIndex& index, const collision::CollisionChecker& checker, const VehicleParams& vehicle,
               const LatticeConfig& lattice, const OmplBaselineConfig& config);
  ~OmplBaseline() override;

  // The state validity test the planners use: footprint centre on a car lane and pose collision-free.
  bool IsStateValid(const Pose2& pose) const;
  bool OnDrivableArea(const Pose2& pose) const;

  double turning_radius_m() const { return turning_radius_m_; }

 private:
  struct DrivableArea;
  struct Problem;   // one run's OMPL objects (ompl_baseline.cc)

  bool DoSetDestination(const Destination& destination, std::string* message) override;
  PlanResult DoPlan(const Pose2& start, const TerminationCondition& condition) override;
  // The state space over the drivable area, its checks, the start and goal, the objective, the planner.
  std::unique_ptr<Problem> SetUp(const Pose2& start) const;
  // Appends OMPL's best path, sampled every path_step_m along each Reeds-Shepp piece, to `result`.
  void ConvertPath(const Problem& problem, PlanResult* result) const;

  const map::MapIndex* index_;
  const collision::CollisionChecker* checker_;
  VehicleParams vehicle_;
  OmplBaselineConfig config_;
  double turning_radius_m_;
  std::unique_ptr<DrivableArea> area_;
  std::optional<Pose2> goal_;
};

}  // namespace autopath::planning
