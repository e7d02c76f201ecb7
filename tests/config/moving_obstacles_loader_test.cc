// The scenario key `moving_obstacles` (issue 16, item 2): read with the kinds' default sizes, refused
// with the file, line and key, written back by the scenario writer; and the trajectory function every
// part of a run reads (common/moving_obstacle.h).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/moving_obstacle.h"
#include "config/scenario_loader.h"
#include "config/scenario_writer.h"
#include "scenario_text.h"

namespace autopath::config {
namespace {

using testing::ErrorOf;
using testing::Replace;

const std::string kWith = R"(road:
  origin: {x_m: 0.0, y_m: 0.0}
  lanes: 2
  lane_width_m: 3.5
  lines: [road_edge, dashed, road_edge]
  speed_limit_mps: 10.0
  segments: [{kind: straight, length_m: 100.0}]
start: {x_m: 5.0, y_m: 1.75}
goal: {x_m: 90.0, y_m: 1.75}
obstacles:
  - {id: b1, kind: barrel, x_m: 40.0, y_m: 1.75}
moving_obstacles:
  - {id: ped, kind: pedestrian, path: [[50, -1], [50, 9]], speed_mps: 1.4, trigger: {within_m: 30}}
  - {id: bike, kind: cyclist, path: [[20, 5], [60, 5], [60, 9]], times_s: [0, 8, 10], trigger: {at_s: 2}}
  - {id: van, kind: car, path: [[90, 5.25], [10, 5.25]], speed_mps: 5, length_m: 5.2}
sensor: {range_m: 40.0, fov_rad: 1.5}
time_limit_s: 30
)";

TEST(MovingObstaclesLoader, ReadsTheItemsWithTheirKindsDefaults) {
  const scenario::Scenario s = LoadScenarioFromString(kWith, "s.yaml");
  ASSERT_EQ(s.moving_obstacles.size(), 3u);
  const MovingObstacle& ped = s.moving_obstacles[0];
  EXPECT_EQ(ped.kind, ObstacleKind::kPedestrian);
  EXPECT_DOUBLE_EQ(ped.radius_m, 0.3);
  EXPECT_DOUBLE_EQ(ped.height_m, 1.75);
  EXPECT_DOUBLE_EQ(ped.speed_mps, 1.4);
  EXPECT_EQ(ped.trigger.kind, MovingTrigger::Kind::kDistance);
  EXPECT_DOUBLE_EQ(ped.trigger.distance_m, 30.0);
  const MovingObstacle& bike = s.moving_obstacles[1];
  EXPECT_DOUBLE_EQ(bike.length_m, 1.8);
  EXPECT_DOUBLE_EQ(bike.width_m, 0.6);
  EXPECT_EQ(bike.times_s, (std::vector<double>{0, 8, 10}));
  EXPECT_EQ(bike.trigger.kind, MovingTrigger::Kind::kTime);
  EXPECT_DOUBLE_EQ(bike.trigger.t_s, 2.0);
  const MovingObstacle& van = s.moving_obstacles[2];
  EXPECT_DOUBLE_EQ(van.length_m, 5.2);
  EXPECT_DOUBLE_EQ(van.width_m, 1.85);
  EXPECT_DOUBLE_EQ(van.trigger.t_s, 0.0);   // no trigger: at the start
}

TEST(MovingObstaclesLoader, RefusesBadItemsNamingFileLineAndKey) {
  EXPECT_EQ(ErrorOf(Replace(kWith, "kind: pedestrian", "kind: dog")),
            "s.yaml:13: moving_obstacles[0].kind: must be one of {car, cyclist, pedestrian}, got 'dog'");
  EXPECT_EQ(ErrorOf(Replace(kWith, "[[50, -1], [50, 9]]", "[[50, -1]]")),
            "s.yaml:13: moving_obstacles[0].path: needs at least two waypoints");
  EXPECT_EQ(ErrorOf(Replace(kWith, "[[50, -1], [50, 9]]", "[[50, -1], [50, -1]]")),
            "s.yaml:13: moving_obstacles[0].path: waypoint 1 repeats the one before");
  EXPECT_EQ(ErrorOf(Replace(kWith, "speed_mps: 1.4, ", "")),
            "s.yaml:13: moving_obstacles[0].speed_mps: exactly one of 'speed_mps' and 'times_s' must be given");
  EXPECT_EQ(ErrorOf(Replace(kWith, "speed_mps: 1.4", "speed_mps: 0")),
            "s.yaml:13: moving_obstacles[0].speed_mps: must be in (0, 40], got 0");
  EXPECT_EQ(ErrorOf(Replace(kWith, "times_s: [0, 8, 10]", "times_s: [0, 8]")),
            "s.yaml:14: moving_obstacles[1].times_s: needs one time per waypoint (3), got 2");
  EXPECT_EQ(ErrorOf(Replace(kWith, "times_s: [0, 8, 10]", "times_s: [1, 8, 10]")),
            "s.yaml:14: moving_obstacles[1].times_s: the first waypoint's time must be 0 (times count from the trigger)");
  EXPECT_EQ(ErrorOf(Replace(kWith, "times_s: [0, 8, 10]", "times_s: [0, 8, 8]")),
            "s.yaml:14: moving_obstacles[1].times_s: must increase strictly");
  EXPECT_EQ(ErrorOf(Replace(kWith, "trigger: {at_s: 2}", "trigger: {at_s: 2, within_m: 3}")),
            "s.yaml:14: moving_obstacles[1].trigger.at_s: exactly one of 'at_s' and 'within_m' must be given");
  EXPECT_EQ(ErrorOf(Replace(kWith, "length_m: 5.2", "radius_m: 1")), "s.yaml:15: moving_obstacles[2].radius_m: unknown key");
  EXPECT_EQ(ErrorOf(Replace(kWith, "id: van", "id: b1")), "s.yaml:15: moving_obstacles[2].id: duplicate obstacle id 'b1'");
}

// The writer writes scenarios over a map file (autopath import's): the same items on a Lanelet2 map.
TEST(MovingObstaclesLoader, TheWriterWritesThemBack) {
  const std::string label = std::string(AUTOPATH_SHARED_DIR) + "/maps/s.yaml";
  const std::string road = kWith.substr(0, kWith.find("start:"));
  const std::string text = Replace(kWith, road, "map:\n  lanelet2: kashiwanoha_lanelet2_map.osm\n");
  const scenario::Scenario a = LoadScenarioFromString(text, label);
  const scenario::Scenario b = LoadScenarioFromString(ScenarioToYaml(a, label), label);
  ASSERT_EQ(b.moving_obstacles.size(), a.moving_obstacles.size());
  for (std::size_t i = 0; i < a.moving_obstacles.size(); ++i) {
    const MovingObstacle &p = a.moving_obstacles[i], &q = b.moving_obstacles[i];
    EXPECT_EQ(q.id, p.id);
    EXPECT_EQ(q.kind, p.kind);
    EXPECT_EQ(q.radius_m, p.radius_m);
    EXPECT_EQ(q.length_m, p.length_m);
    EXPECT_EQ(q.width_m, p.width_m);
    EXPECT_EQ(q.height_m, p.height_m);
    EXPECT_EQ(q.waypoints, p.waypoints);
    EXPECT_EQ(q.speed_mps, p.speed_mps);
    EXPECT_EQ(q.times_s, p.times_s);
    EXPECT_EQ(q.trigger.kind, p.trigger.kind);
    EXPECT_EQ(q.trigger.t_s, p.trigger.t_s);
    EXPECT_EQ(q.trigger.distance_m, p.trigger.distance_m);
  }
}

TEST(MovingObstacle, MovesAlongItsPathOnceTriggeredAndStandsBeforeAndAfter) {
  const scenario::Scenario s = LoadScenarioFromString(kWith, "s.yaml");
  MovingWorld world(s.moving_obstacles);
  world.Update(0.0, Vec2(0.0, 1.75));   // the car's front 50 m from the pedestrian, 20 m from the cyclist's start
  Obstacle ped = world.Body(0, 5.0);
  EXPECT_EQ(ped.pose.position(), Vec2(50, -1));          // not triggered: at its first waypoint, standing
  EXPECT_EQ(ped.velocity, Vec2::Zero());
  EXPECT_NEAR(ped.pose.yaw_rad, M_PI / 2, 1e-12);
  world.Update(1.0, Vec2(25.0, 1.75));                    // 25 m away: within 30, triggered at 1 s
  ped = world.Body(0, 3.0);
  EXPECT_NEAR(ped.pose.y_m, -1.0 + 2.0 * 1.4, 1e-12);
  EXPECT_NEAR(ped.velocity.y(), 1.4, 1e-12);
  ped = world.Body(0, 100.0);
  EXPECT_EQ(ped.pose.position(), Vec2(50, 9));            // past its end: stands there
  EXPECT_EQ(ped.velocity, Vec2::Zero());
  // The cyclist by its times, from its 2 s trigger: at 6 s, half way along its first leg; at 11 s, half way along the second.
  world.Update(2.0, Vec2(30.0, 1.75));
  EXPECT_NEAR(world.Body(1, 6.0).pose.x_m, 40.0, 1e-12);
  EXPECT_NEAR(world.Body(1, 6.0).velocity.x(), 5.0, 1e-12);
  EXPECT_NEAR(world.Body(1, 11.0).pose.y_m, 7.0, 1e-12);
  EXPECT_NEAR(world.Body(1, 11.0).velocity.y(), 2.0, 1e-12);
  world.Reset();
  EXPECT_EQ(world.Body(1, 6.0).pose.position(), Vec2(20, 5));
  EXPECT_EQ(PredictedAt(world.Body(0, 0.0), 2.0).pose.position(), Vec2(50, -1));   // standing: it stays
}

}  // namespace
}  // namespace autopath::config
