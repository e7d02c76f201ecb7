// Issue 13 item 3 end to end: Autoware's Kashiwanoha map (left-hand traffic, 10 km/h, untyped bounds,
// right bounds stored backwards; ../shared/maps/README.md) driven with the aUToPath stack
// (controllers/autopath.yaml) on the MuJoCo Bolt, through a junction's right turn, clear and past a
// barrel: the goal reached, no collision, no road departure, within the Table II limits.
#include <gtest/gtest.h>

#include "../support/closed_loop.h"
#include "config/controller_loader.h"
#include "config/scenario_loader.h"

namespace autopath::sim {
namespace {

RunMetrics Drive(const std::string& name) {
  const scenario::Scenario sc = config::LoadScenario(std::string(AUTOPATH_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
  return testing::RunOnMujoco(sc, "autopath").metrics;
}

void ExpectArrivedOnTheRoad(const RunMetrics& m) {
  EXPECT_TRUE(m.success()) << m.end_reason;
  EXPECT_TRUE(m.reached_goal) << m.end_reason;
  EXPECT_EQ(m.collisions, 0);
  EXPECT_EQ(m.max_road_departure_m, 0.0);
  EXPECT_TRUE(m.limit_violations.empty());
}

TEST(Kashiwanoha, AutopathStackTakesTheJunctionsRightTurnOnMujoco) {
  const RunMetrics m = Drive("kashiwanoha_right_turn");
  ExpectArrivedOnTheRoad(m);
  EXPECT_GT(m.distance_travelled_m, 60.0);   // the route is about 70 m, the goal 2 m short of its end
}

TEST(Kashiwanoha, AutopathStackPassesABarrelInItsLaneOnMujoco) {
  const RunMetrics m = Drive("kashiwanoha_barrel");
  ExpectArrivedOnTheRoad(m);
  // The MPC keeps its rectangle mpc.margin_m from the barrel's boundary points; the clearance is the
  // footprint's less the body's sway (0.056 m on seeds 1-3 when this was written).
  const double mpc_margin_m =
      config::LoadControllerConfig(std::string(AUTOPATH_SOURCE_DIR) + "/controllers/autopath.yaml").corridor_mpc.mpc.margin_m;
  EXPECT_GT(m.min_obstacle_distance_m, mpc_margin_m - VehicleParams{}.body_sway_m);
}

}  // namespace
}  // namespace autopath::sim
