// Every legal route plans (issue 13, item 1): seeded routes on the real Lanelet2 maps in ../shared/maps
// (support/map_routes.h: car lanes joined by Lanelet2's successor rule, 100 to 500 m apart along the
// road, start and goal at centreline points), each planned on an empty road with the lattice planner
// and with the hybrid planner as controllers/autopath.yaml configures them. Each must find a path that
// ends at the goal, is no costlier than the successor route the generator measured (the lattice holds
// that route edge for edge), keeps its points at most 1.6 m apart and turns no tighter than the Bolt at
// full lock on its own curves (start connection, lane changes, samples): only the map's own lanes may
// turn tighter, where the road does (the Kashiwanoha map's do, after the centreline smoothing of
// road_map.h: 10 of its 77 car lanes reach 0.22 to 0.38 1/m). Each test prints its map's row of the table in the closing note of issue 13.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "common/text_file.h"
#include "config/controller_loader.h"
#include "map/lanelet2_loader.h"
#include "map/map_index.h"
#include "planning/hybrid_planner.h"
#include "planning/lattice_planner.h"
#include "../support/map_routes.h"

namespace autopath::planning {
namespace {

using testing::MapRoute;

struct MapWorld {
  MapWorld(const std::string& file, const map::Lanelet2Options& options)
      : map(map::LoadLanelet2Map(ReadTextFile(file), file, options)), index(map), checker(vehicle, {}) {
    stack = config::LoadControllerConfig(std::string(AUTOPATH_SOURCE_DIR) + "/controllers/autopath.yaml").corridor_mpc;
    graph = BuildLattice(map, vehicle, stack.planning.lattice);
  }
  VehicleParams vehicle;
  control::MpcStackConfig stack;
  map::RoadMap map;
  map::MapIndex index;
  collision::CollisionChecker checker;
  LatticeGraph graph;
};

// The checks of the header on one plan; returns the path's largest curvature on the planners' own
// curves and counts its points on map turns tighter than full lock in `*tight_map_points`.
double ExpectRoutePlanned(const MapWorld& w, const MapRoute& route, const PlanResult& r, const char* planner,
                          int* tight_map_points) {
  const std::string what = std::string(planner) + ": " + testing::Describe(w.map, route);
  EXPECT_TRUE(r.IsSolutionUsable()) << what << ": " << r.message;
  if (!r.IsSolutionUsable() || r.path.size() < 2) return 0.0;
  const Pose2 start = route.start(w.map), goal = route.goal(w.map);
  EXPECT_LE(r.cost, route.road_m + 1e-6) << what;
  EXPECT_NEAR(r.length_m, r.path.back().s_m, 1e-9) << what;
  EXPECT_NEAR((r.path.front().pose.position() - start.position()).norm(), 0.0, 1e-9) << what;
  // The destination is the goal's map point or, on an overlapping lane, a point within its tolerance.
  EXPECT_LE((r.path.back().pose.position() - goal.position()).norm(), Destination{}.tolerance_m) << what;
  double max_curvature = 0.0;
  for (std::size_t i = 1; i < r.path.size(); ++i) {
    const double ds = (r.path[i].pose.position() - r.path[i - 1].pose.position()).norm();
    EXPECT_LE(ds, 1.6) << what << ", point " << i;
    EXPECT_NEAR(r.path[i].s_m - r.path[i - 1].s_m, ds, 1e-9) << what << ", point " << i;
    const double c = std::abs(r.path[i].curvature_1pm);
    if (c <= 1.0 / FullLockRadius(w.vehicle)) {
      max_curvature = std::max(max_curvature, c);
      continue;
    }
    // Tighter than full lock: only where the map's lane itself turns so (its lanes are the road; the
    // corridor MPC takes such a turn using the lane's width), never on a curve of the planner's own.
    const map::MapPoint& mp = w.map.points[w.index.Nearest(r.path[i].pose.position()).front()];
    EXPECT_LT((mp.pose.position() - r.path[i].pose.position()).norm(), 1e-9) << what << ", point " << i << ": " << c;
    EXPECT_NEAR(std::abs(mp.curvature_1pm), c, 1e-9) << what << ", point " << i;
    ++*tight_map_points;
  }
  return max_curvature;
}

void ExpectEveryRoutePlans(const char* name, const std::string& file, const map::Lanelet2Options& options,
                           std::uint64_t seed, int count) {
  const MapWorld w(file, options);
  const std::vector<MapRoute> routes = testing::DrawMapRoutes(w.map, seed, count, 100.0, 500.0);
  ASSERT_EQ(static_cast<int>(routes.size()), count) << name << ": too few routes 100-500 m long";
  int lattice_found = 0, hybrid_found = 0, lattice_changes = 0, tight = 0;
  double road_m = 0.0, max_curvature = 0.0;
  for (const MapRoute& route : routes) {
    const Destination goal{route.goal(w.map)};
    LatticePlanner lattice(w.graph, w.index, w.checker, w.vehicle, w.stack.planning.lattice, {});
    ASSERT_TRUE(lattice.SetDestination(goal)) << testing::Describe(w.map, route);
    const PlanResult lr = lattice.Plan(route.start(w.map), {1.0});
    const planning::PlannerSpec& spec = w.stack.planning.planner;
    HybridPlanner hybrid(w.graph, w.index, w.checker, w.vehicle, w.stack.planning.lattice, spec.hybrid);
    ASSERT_TRUE(hybrid.SetDestination(goal)) << testing::Describe(w.map, route);
    const PlanResult hr = hybrid.Plan(route.start(w.map), spec.Budget());
    max_curvature = std::max({max_curvature, ExpectRoutePlanned(w, route, lr, "lattice", &tight),
                              ExpectRoutePlanned(w, route, hr, "hybrid", &tight)});
    lattice_found += lr.IsSolutionUsable();
    hybrid_found += hr.IsSolutionUsable();
    lattice_changes += lr.lane_changes;
    road_m += route.road_m;
  }
  std::printf("| %-12s | %6zu | %8.0f | %7d | %6d | %12d | %14.3f | %16d |\n", name, routes.size(), road_m, lattice_found,
              hybrid_found, lattice_changes, max_curvature, tight);
}

void PrintHeader() {
  std::printf("| map          | routes | road (m) | lattice | hybrid | lane changes | max curv (1/m) | tight map points |\n");
}

TEST(MapRoutes, EveryLegalRouteOnKarlsruhePlans) {
  PrintHeader();
  ExpectEveryRoutePlans("Karlsruhe", std::string(AUTOPATH_SHARED_DIR) + "/maps/lanelet2_mapping_example.osm",
                        {49.0, 8.4, 1.0}, 7, 300);
}

TEST(MapRoutes, EveryLegalRouteOnKashiwanohaPlans) {
  PrintHeader();
  ExpectEveryRoutePlans("Kashiwanoha", std::string(AUTOPATH_SHARED_DIR) + "/maps/kashiwanoha_lanelet2_map.osm", {}, 7,
                        150);
}

}  // namespace
}  // namespace autopath::planning
