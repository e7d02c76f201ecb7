// Every legal route plans (issue 13, item 1), in closed loop: a sample of the seeded routes of
// tests/planning/map_routes_test (support/map_routes.h) driven by the aUToPath stack
// (controllers/autopath.yaml) on the MuJoCo Bolt from a standstill, with no obstacle. Each run must
// reach the goal with no road departure, no contact and no Table II limit exceeded
// (RunMetrics::success). Prints one table row per route.
// Routes through a lane whose centreline turns tighter than the Bolt's full lock (4.67 m at the rear
// axle: ten of Kashiwanoha's junction turns do, down to 3 m) are driven too, and counted: there the car
// cannot follow the centreline and must keep its body inside the lanelet on a wider line (the MPC's
// corridor and model: corridor.h, corridor_nlp.h).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "planning/lattice_builder.h"
#include "sim/world.h"
#include "../support/closed_loop.h"
#include "../support/map_routes.h"

namespace autopath {
namespace {

// Returns how many of the routes pass a lane tighter than full lock.
int ExpectRoutesDriven(const char* name, const std::string& file, std::optional<double> lat, std::optional<double> lon,
                        std::uint64_t seed, int count, double max_m) {
  scenario::Scenario base;
  base.map = scenario::MapFile{};
  base.map->path = file;
  base.map->origin_lat_deg = lat;
  base.map->origin_lon_deg = lon;
  const map::RoadMap map = sim::BuildMap(base);
  const double full_lock_1pm = 1.0 / planning::FullLockRadius(VehicleParams{});
  const std::vector<testing::MapRoute> routes = testing::DrawMapRoutes(map, seed, count, 100.0, max_m);
  if (static_cast<int>(routes.size()) != count) {
    ADD_FAILURE() << name << ": " << routes.size() << " routes drawn, " << count << " wanted";
    return 0;
  }
  int too_tight = 0;
  for (const testing::MapRoute& r : routes) too_tight += testing::MaxCurvature(map, r) > full_lock_1pm;
  std::printf("| map | route | road (m) | outcome | time (s) | max departure (m) | max lat accel (m/s^2) |\n");
  int driven = 0;
  for (std::size_t i = 0; i < routes.size(); ++i) {
    scenario::Scenario sc = base;
    sc.name = std::string(name) + "_route_" + std::to_string(i);
    sc.start = routes[i].start(map);
    sc.goal.pose = routes[i].goal(map);
    sc.time_limit_s = 30.0 + routes[i].road_m / 3.0;
    sc.seed = seed + i;
    const sim::RunMetrics m = testing::RunOnMujoco(sc, "autopath").metrics;
    driven += m.success();
    std::printf("| %s | %s | %.0f | %s | %.1f | %.3f | %.2f |\n", name, testing::Describe(map, routes[i]).c_str(), routes[i].road_m,
                m.success() ? "goal" : m.end_reason.c_str(), m.sim_time_s, m.max_road_departure_m, m.max_lat_accel_mps2);
    EXPECT_TRUE(m.success()) << sc.name << " (" << testing::Describe(map, routes[i]) << "): " << m.end_reason
                             << ", departure " << m.max_road_departure_m << " m, collisions " << m.collisions
                             << ", limits exceeded: " << m.limit_violations.size() << "; start " << sc.start.x_m << " "
                             << sc.start.y_m << " " << sc.start.yaw_rad << ", goal " << sc.goal.pose.x_m << " "
                             << sc.goal.pose.y_m << " " << sc.goal.pose.yaw_rad;
  }
  std::printf("%s: %d of %zu routes driven, %d of them through a lane tighter than full lock\n", name, driven,
              routes.size(), too_tight);
  return too_tight;
}

TEST(MapRoutesClosedLoop, KarlsruheRoutesAreDrivenToTheGoalOnTheRoad) {
  ExpectRoutesDriven("Karlsruhe", std::string(AUTOPATH_SHARED_DIR) + "/maps/lanelet2_mapping_example.osm", 49.0, 8.4, 21, 4, 250.0);
}

TEST(MapRoutesClosedLoop, KashiwanohaRoutesAreDrivenToTheGoalOnTheRoad) {
  // The seed's first four routes: two of them take a junction turn tighter than full lock.
  EXPECT_EQ(ExpectRoutesDriven("Kashiwanoha", std::string(AUTOPATH_SHARED_DIR) + "/maps/kashiwanoha_lanelet2_map.osm",
                               std::nullopt, std::nullopt, 21, 4, 150.0),
            2);
}

}  // namespace
}  // namespace autopath
