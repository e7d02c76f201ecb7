// A straight two-lane road for closed-loop tests built in code: the right edge on the x axis, lanes
// 3.5 m wide (lane 0 centred at y = 1.75, lane 1 at y = 5.25), road edges outside, a dashed line
// between; the car starts at standstill at x = 5 in lane 0 and the goal is in lane 0, 20 m before the
// road's end. The sensor and the time limit are Scenario's defaults.
#pragma once

#include "scenario/scenario.h"

namespace autopath::testing {

inline scenario::Scenario StraightRoad(double length_m) {
  scenario::Scenario sc;
  sc.name = "straight";
  scenario::RoadSpec r;
  r.num_lanes = 2;
  r.lines = {scenario::LineType::kRoadEdge, scenario::LineType::kDashed, scenario::LineType::kRoadEdge};
  r.lane_reversed = {false, false};
  r.speed_limit_mps = 10.0;
  r.segments = {{scenario::RoadSegment::Kind::kStraight, length_m, 0.0}};
  sc.road = r;
  sc.start = {5.0, 1.75, 0.0};
  sc.goal.pose = {length_m - 20.0, 1.75, 0.0};
  sc.time_limit_s = 60.0;
  return sc;
}

}  // namespace autopath::testing
