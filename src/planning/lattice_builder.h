// Builds the lattice over a road map (issue 4, item 2).
// - Follow edges join consecutive map points of a lane; junction edges join a lane's last point to the
//   first point of each successor lane.
// - Lane-change edges leave every map point of a lane towards its left and right neighbour when the
//   line between them allows it (Boundary::lane_change_allowed: dashed, same direction) and both lanes
//   are open to cars. Each goes `length` ahead along the neighbour, for every length in
//   `lane_change_lengths_m`, continuing into the neighbour's successor while it has exactly one (so
//   lane changes work on short Lanelet2 lanelets); it must cross the line before the source lane ends.
//   The shape is a HermiteCurve, kept only if its radius stays at or above MinTurnRadius: the Bolt's
//   kinematic turning radius (wheelbase / tan(max steer) = 4.67 m) times `turn_radius_margin`.
// - Park edges (issue 6, the in-car course): every free slot of a parking lot gets one node, its
//   parked pose (ParkedPose: nose in, the footprint centred in the slot), appended after the map
//   points, and park edges into it from lane points. A park edge is a TurnInCurve (drivable_curve.h):
//   a straight lead of less than one map step along the lane point's heading, a clothoid-arc-clothoid
//   turn, and a straight of at least `park_min_straight_m` along the slot into the parked pose, so the
//   car enters the slot aligned with it. Its turning radius is each of `park_radius_margins` times the
//   Bolt's full-lock radius (wheelbase / tan(max steer) = 4.67 m): at most one edge per lane and
//   margin (the lane point just before the turn must start). Choice where the paper is silent: the
//   lane-change margin (1.5, 7.0 m) cannot turn into a 2.7 m slot from a 7 m road at all (a quarter
//   turn from the far lane's centre has 6.6 m of room across the road), so parking uses its own
//   margins, from 1.0 (full lock) up (by default 1.1 and 1.2: the MPC keeps some steering to
//   correct with); each clothoid turns `park_transition_share` of the turn, which costs room (a share
//   of 0.1 needs 16 % more across the road than a plain arc) but keeps the steering rate bounded at
//   parking speed.
//   A park edge starts on any car lane whose lines towards the slot allow lane changes up to the road
//   edge it crosses into the lot (so on a two-lane road it leaves the far lane and crosses the near
//   one, as a driver swings wide into a perpendicular slot); no edge leads out of a slot.
//   Occupied slots get no node and no edge. They are map data (the scenario's `occupied` list): the
//   world holds no car there unless the scenario places a parked_car obstacle, which the planners then
//   check the park edges against lazily, as every other edge.
// - Cost: length, plus `lane_change_penalty_m` for a lane change.
// Lanes closed to cars (Lane::car_allowed false) get nodes but no edges.
#pragma once

#include <string>
#include <vector>

#include "common/vehicle_params.h"
#include "map/road_map.h"
#include "planning/lattice_graph.h"

namespace autopath::planning {

struct LatticeConfig {
  // 12 m is too tight for a 3.5 m lane at the default margin (radius 6.9 m < 7.0 m) and is kept for
  // narrower lanes. The largest curvature of a 3.5 m change is 6 D / L^2: over 30 m it gives 2.8 m/s^2
  // of lateral acceleration at 11 m/s (Table II allows 3), over 20 m the same at 7.5 m/s.
  std::vector<double> lane_change_lengths_m = {12.0, 20.0, 30.0};
  double lane_change_penalty_m = 2.0;
  double turn_radius_margin = 1.5;
  double curve_step_m = 1.0;             // spacing of the poses stored along a curve
  // Park edges: turning radii as multiples (>= 1) of the full-lock radius; clothoid share of the turn
  // (0 to 0.5); the least straight into the slot. Empty margins: no park edges.
  std::vector<double> park_radius_margins = {1.1, 1.2};
  double park_transition_share = 0.05;
  double park_min_straight_m = 0.5;

  bool IsValid(std::string* error) const;
};

double MinTurnRadius(const VehicleParams& vehicle, const LatticeConfig& config);
// The Bolt's kinematic full-lock radius at the rear axle: wheelbase / tan(max steer).
double FullLockRadius(const VehicleParams& vehicle);

// Throws std::invalid_argument if `config` is not valid.
LatticeGraph BuildLattice(const map::RoadMap& map, const VehicleParams& vehicle, const LatticeConfig& config);

}  // namespace autopath::planning
