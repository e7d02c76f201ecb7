// Hand-made roads and paths for the corridor and MPC tests: a straight two-lane road along +x
// (lane 0 centred at y = 1.75 between the road edge y = 0 and the dashed line y = 3.5, lane 1 centred
// at y = 5.25 up to the road edge y = 7), optionally with a parking lot on the right, and paths over
// it.
#pragma once

#include <cmath>
#include <functional>
#include <vector>

#include "map/map_index.h"
#include "map/procedural_map.h"
#include "planning/lattice_builder.h"
#include "planning/lattice_planner.h"
#include "planning/plan_result.h"

namespace autopath::testing_road {

inline scenario::RoadSpec TwoLaneSpec(double length_m) {
  scenario::RoadSpec spec;
  spec.num_lanes = 2;
  spec.lane_width_m = 3.5;
  spec.lines = {scenario::LineType::kRoadEdge, scenario::LineType::kDashed, scenario::LineType::kRoadEdge};
  spec.lane_reversed = {false, false};
  spec.segments = {scenario::RoadSegment{scenario::RoadSegment::Kind::kStraight, length_m, 0.0}};
  return spec;
}

inline map::RoadMap TwoLaneRoad(double length_m = 200.0) { return map::BuildProceduralMap(TwoLaneSpec(length_m)); }

// TwoLaneRoad with the in-car course's parking lot on the right (y from 0 down to -5.5): six slots
// 2.7 m wide from x = 60, nose-in yaw -pi/2, all free.
inline map::RoadMap ParkingRoad() {
  scenario::RoadSpec spec = TwoLaneSpec(200.0);
  scenario::ParkingArea lot;
  lot.side = scenario::ParkingArea::Side::kRight;
  lot.start_s_m = 60.0;
  lot.num_slots = 6;
  spec.parking = lot;
  return map::BuildProceduralMap(spec);
}

// Along lane 1's centreline from x = 40, then the lattice's park edge from lane 1 into `slot` (at the
// default lattice config's first radius margin), as the planner returns it.
inline std::vector<planning::PathPoint> ParkPath(const map::RoadMap& map, int slot) {
  const planning::LatticeGraph g = planning::BuildLattice(map, VehicleParams{}, planning::LatticeConfig{});
  for (int e = 0; e < g.num_edges(); ++e) {
    const planning::LatticeEdge& edge = g.edge(e);
    if (edge.kind != planning::EdgeKind::kPark || edge.parking_slot != slot || g.node(edge.from).lane != 1) continue;
    planning::PlanResult result;
    for (int k = 0; map.point(1, k).pose.x_m < g.node(edge.from).pose.x_m - 1e-9; ++k) {
      const map::MapPoint& mp = map.point(1, k);
      if (mp.pose.x_m < 40.0) continue;
      planning::LatticeEdge follow;
      follow.poses = {mp.pose};
      follow.curvature_1pm = {0.0};
      follow.lanes = {1};
      planning::AppendEdgeToPath(follow, &result);
    }
    planning::AppendEdgeToPath(edge, &result);
    return result.path;
  }
  return {};
}

// A path y = lateral(x) for x in [x0, x1] every 1 m, rear-axle poses along the curve; `lane(x)` the
// lane label of each point.
inline std::vector<planning::PathPoint> PathAlong(double x0, double x1, const std::function<double(double)>& lateral,
                                                  const std::function<int(double)>& lane) {
  std::vector<planning::PathPoint> path;
  double s = 0.0;
  for (double x = x0; x <= x1 + 1e-9; x += 1.0) {
    const double y = lateral(x);
    const double slope = (lateral(x + 0.01) - lateral(x - 0.01)) / 0.02;
    const double curv = (lateral(x + 0.01) - 2.0 * y + lateral(x - 0.01)) / 1e-4 / std::pow(1.0 + slope * slope, 1.5);
    planning::PathPoint p;
    p.pose = {x, y, std::atan(slope)};
    if (!path.empty()) s += (p.pose.position() - path.back().pose.position()).norm();
    p.s_m = s;
    p.curvature_1pm = curv;
    p.lane = lane(x);
    path.push_back(p);
  }
  return path;
}

// Smooth step from 0 to 1 over [a, b].
inline double SmoothStep(double x, double a, double b) {
  const double t = std::clamp((x - a) / (b - a), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

inline std::vector<planning::PathPoint> CentrelinePath(double x0, double x1) {
  return PathAlong(x0, x1, [](double) { return 1.75; }, [](double) { return 0; });
}

// From lane 0 to lane 1 between x = 20 and x = 40.
inline std::vector<planning::PathPoint> LaneChangePath(double x0, double x1) {
  return PathAlong(
      x0, x1, [](double x) { return 1.75 + 3.5 * SmoothStep(x, 20.0, 40.0); },
      [](double x) { return x < 30.0 ? 0 : 1; });
}

// Out into lane 1 and back around something at x = 30 in lane 0 (a free-space detour: lane -1 off
// the centreline).
inline std::vector<planning::PathPoint> DetourPath(double x0, double x1) {
  return PathAlong(
      x0, x1, [](double x) { return 1.75 + 3.0 * (SmoothStep(x, 14.0, 26.0) - SmoothStep(x, 34.0, 46.0)); },
      [](double x) { return (x < 14.0 || x > 46.0) ? 0 : -1; });
}

}  // namespace autopath::testing_road
