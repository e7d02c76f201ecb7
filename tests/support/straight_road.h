// A straight two-lane road for closed-loop tests built in code: the right edge on the x axis, lanes
// 3.5 m wide (lane 0 centred at y = 1.75, lane 1 at y = 5.25), road edges outside, a dashed line
// between; the car starts at standstill at x = 5 in lane 0 and the goal is in lane 0, 20 m before the
// road's end. The sensor and the time limit are Scenario's defaults.
// StraightRoadYaml is the same road as scenario YAML, for tests that add sections a scenario file
// has (upstream errors, traffic lights, moving obstacles) and load it with LoadScenarioFromString.
#pragma once

#include <cstdint>
#include <string>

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

// The scenario file's text of a straight two-lane road `length_m` long (lanes 3.5 m wide, lane 0 from
// y = 0 to 3.5, 12 m/s), the car at standstill at x = 5 in lane 0, the goal at `goal_x_m` in lane 0,
// the sensor 40 m over 1.75 rad; it ends with a newline, so more top-level keys may follow.
inline std::string StraightRoadYaml(double length_m, double goal_x_m, double time_limit_s, std::uint64_t seed) {
  return "road:\n"
         "  origin: {x_m: 0.0, y_m: 0.0, yaw_rad: 0.0}\n"
         "  lanes: 2\n"
         "  lane_width_m: 3.5\n"
         "  lines: [road_edge, dashed, road_edge]\n"
         "  speed_limit_mps: 12.0\n"
         "  segments: [{kind: straight, length_m: " + std::to_string(length_m) + "}]\n"
         "start: {x_m: 5.0, y_m: 1.75, yaw_rad: 0.0}\n"
         "goal: {x_m: " + std::to_string(goal_x_m) + ", y_m: 1.75, yaw_rad: 0.0}\n"
         "sensor: {range_m: 40.0, fov_rad: 1.75}\n"
         "time_limit_s: " + std::to_string(time_limit_s) + "\n"
         "seed: " + std::to_string(seed) + "\n";
}

}  // namespace autopath::testing
