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
//   parked pose (ParkedPose: nose in, the footprint centred along the slot and `park_offset_m` off its
//   centre line towards the side the car arrives from), appended after the map points, and park edges
//   into it from lane points. A park edge is a TurnInCurve (drivable_curve.h):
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
//   Occupied slots get no node and no edge. They are map data (the scenario's `occupied` list); the
//   world puts a parked car in each (map::ParkedCars, sim/world.h), which the planners check the park
//   edges against lazily, as every other edge.
// - Between parked cars (issue 16, item 0). What a Bolt can do, for 2.7 m slots beside 4.5 x 1.85 m
//   cars from a 7 m two-lane road (tests/planning/park_test.cc measures the edges): centred in the
//   slot, the Bolt has 0.89 m to either neighbour's body. On the quarter turn in, the inner side
//   clears the car it passes (the slot before) by about that much, but the outer front corner sweeps
//   round to the front corner of the next slot's car: a plain turn from the far lane that ends
//   centred touches it (-0.02 m at full lock and at 1.1 times it, +0.01 m at 1.2; at 1.3 no turn fits
//   the road). From the near lane no quarter turn fits at all (3.1 m across), and the stack drives
//   forwards only, so a two-step manoeuvre is out. Two things give room, and the stack needs both:
//   * the swing: as a driver swings wide, the edge first moves `park_swing_m` = 0.6 m away from the
//     lot over `park_swing_length_m` = 8 m (a HermiteCurve within MinTurnRadius; the body's far side
//     then 0.27 m from the far road edge), and turns in from there, so the turn ends 0.6 m further
//     out and the straight into the slot is 0.6 m longer. The corridor MPC cuts the turn (it pays for
//     steering more than for leaving the path, corridor/corridor.h): without the swing it stopped 6
//     degrees askew even with the park band, with it 3 to 4;
//   * the offset: a driver parks nearer the car they passed, and the parked pose `park_offset_m` =
//     0.15 m that way moves the outer corner's sweep off the car ahead. 0.3 m gives that car more
//     (0.34 m), but the MPC's askew stop then puts the rear corner over the passed car's slot line.
//   Together the edges clear the car ahead by 0.20 m (centred with the swing alone, 0.06 m), the car
//   passed stays 0.74 m from the parked body, and the body ends 0.31 m inside the nearer line. On the
//   MuJoCo car (`autopath bench course`, 8 trials) the body kept 0.44 m or more from the parked cars.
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
  // How far across the slot from its centre line the parked pose lies, towards the side the car
  // arrives from (see the header).
  double park_offset_m = 0.15;
  // The swing away from the lot before the turn (see the header): how far across, over how far ahead
  // (0 across: none).
  double park_swing_m = 0.6;
  double park_swing_length_m = 8.0;

  bool IsValid(std::string* error) const;
};

double MinTurnRadius(const VehicleParams& vehicle, const LatticeConfig& config);
// The Bolt's kinematic full-lock radius at the rear axle: wheelbase / tan(max steer).
double FullLockRadius(const VehicleParams& vehicle);

// Throws std::invalid_argument if `config` is not valid.
LatticeGraph BuildLattice(const map::RoadMap& map, const VehicleParams& vehicle, const LatticeConfig& config);

}  // namespace autopath::planning
