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

  bool IsValid(std::string* error) const;
};

double MinTurnRadius(const VehicleParams& vehicle, const LatticeConfig& config);

// Throws std::invalid_argument if `config` is not valid.
LatticeGraph BuildLattice(const map::RoadMap& map, const VehicleParams& vehicle, const LatticeConfig& config);

}  // namespace autopath::planning
