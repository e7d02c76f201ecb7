// Seeded legal routes on a real road map (issue 13, item 1): pairs of car lanes that Lanelet2's routing
// rule joins (a lanelet's successor starts at the nodes where it ends: RoadMap::Lane::successors), a
// given road distance apart, with the start and the goal at map points on their centrelines.
//
// Drawing: a random car lane with at least 3 points and a random inner point on it as the start; every
// inner point of every other car lane whose distance along the road (the rest of the start lane, then
// whole lanes through successors, shortest first: Dijkstra over lane starts) lies in [min_m, max_m]
// is a candidate goal, and one is drawn at random; a start with none is drawn again. Lane changes are
// not used, so each route is drivable without one (the planners may still change lanes).
//
// Determinism: everything comes from one std::mt19937_64 seeded with `seed`, in the order above.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <queue>
#include <random>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "map/road_map.h"
#include "scenario/scenario.h"

namespace autopath::testing {

struct MapRoute {
  int start_lane = -1, start_index = 0;   // the start is map point start_index of start_lane
  int goal_lane = -1, goal_index = 0;
  double road_m = 0.0;                    // along the centrelines, through successors
  std::vector<int> lanes;                 // the lanes driven, from start_lane to goal_lane

  Pose2 start(const map::RoadMap& map) const { return map.point(start_lane, start_index).pose; }
  Pose2 goal(const map::RoadMap& map) const { return map.point(goal_lane, goal_index).pose; }
};

inline std::vector<MapRoute> DrawMapRoutes(const map::RoadMap& map, std::uint64_t seed, int count, double min_m,
                                           double max_m) {
  std::mt19937_64 rng(seed);
  std::vector<int> car_lanes;
  for (int i = 0; i < static_cast<int>(map.lanes.size()); ++i) {
    if (map.lanes[i].car_allowed && map.lanes[i].num_points >= 3) car_lanes.push_back(i);
  }
  std::vector<MapRoute> routes;
  if (car_lanes.empty()) return routes;
  for (int attempt = 0; attempt < 100 * count && static_cast<int>(routes.size()) < count; ++attempt) {
    MapRoute r;
    r.start_lane = car_lanes[std::uniform_int_distribution<std::size_t>(0, car_lanes.size() - 1)(rng)];
    const map::Lane& sl = map.lanes[r.start_lane];
    r.start_index = std::uniform_int_distribution<int>(1, sl.num_points - 2)(rng);
    std::vector<double> to_start(map.lanes.size(), 1e18);   // road distance to each lane's first point
    std::vector<int> parent(map.lanes.size(), -1);
    using Entry = std::tuple<double, int, int>;              // distance, lane, the lane before it
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
    for (int s : sl.successors) queue.push({sl.length_m - map.point(r.start_lane, r.start_index).s_m, s, r.start_lane});
    while (!queue.empty()) {
      const auto [d, lane, from] = queue.top();
      queue.pop();
      if (d >= to_start[lane] || d > max_m || !map.lanes[lane].car_allowed) continue;
      to_start[lane] = d;
      parent[lane] = from;
      for (int s : map.lanes[lane].successors) queue.push({d + map.lanes[lane].length_m, s, lane});
    }
    std::vector<std::pair<int, int>> goals;
    for (int lane : car_lanes) {
      if (lane == r.start_lane || to_start[lane] > max_m) continue;
      for (int k = 1; k + 1 < map.lanes[lane].num_points; ++k) {
        const double d = to_start[lane] + map.point(lane, k).s_m;
        if (d >= min_m && d <= max_m) goals.push_back({lane, k});
      }
    }
    if (goals.empty()) continue;
    const auto [lane, k] = goals[std::uniform_int_distribution<std::size_t>(0, goals.size() - 1)(rng)];
    r.goal_lane = lane;
    r.goal_index = k;
    r.road_m = to_start[lane] + map.point(lane, k).s_m;
    for (int at = lane; at != r.start_lane; at = parent[at]) r.lanes.insert(r.lanes.begin(), at);
    r.lanes.insert(r.lanes.begin(), r.start_lane);
    routes.push_back(r);
  }
  return routes;
}

// The largest |curvature| of the centreline points of the lanes `route` drives.
inline double MaxCurvature(const map::RoadMap& map, const MapRoute& route) {
  double c = 0.0;
  for (int lane : route.lanes) {
    for (int k = 0; k < map.lanes[lane].num_points; ++k) c = std::max(c, std::abs(map.point(lane, k).curvature_1pm));
  }
  return c;
}

// "lanelet 45290 (inverted) -> lanelet 45260, 111.4 m" for messages and tables.
inline std::string Describe(const map::RoadMap& map, const MapRoute& r) {
  return map.lanes[r.start_lane].source_id + " -> " + map.lanes[r.goal_lane].source_id + ", " +
         std::to_string(static_cast<int>(r.road_m + 0.5)) + " m";
}

}  // namespace autopath::testing
