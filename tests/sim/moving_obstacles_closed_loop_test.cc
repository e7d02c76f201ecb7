// Moving items in closed loop (issue 16, item 2; common/moving_obstacle.h, control/moving_prediction.h):
// the aUToPath stack (controllers/autopath.yaml) on the dynamic bicycle model (and once on the MuJoCo
// Bolt) meets a pedestrian who crosses the road in front of it, started when the car's front comes
// within a distance of where the pedestrian waits at the kerb. Near enough for a comfort stop, so near
// that only an emergency stop helps, and far ahead: no contact in any.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "../support/closed_loop.h"
#include "../support/straight_road.h"
#include "config/scenario_loader.h"
#include "plant/mujoco_plant.h"
#include "sim/runner.h"
#include "sim/world.h"

namespace autopath::sim {
namespace {

// A straight two-lane road (lane 0 is y 0 to 3.5), 200 m; a pedestrian waits at x = `x_m` on the right
// kerb (y = -0.8) and crosses both lanes once the car's front is within `trigger_m`: at 1.4 m/s, or,
// `lingering`, to the middle of the car's lane in 1.8 s, 0.1 m on in 4 s there, and on across in 5 s
// (a pedestrian the car must stop for: whenever it arrives, they are in its lane).
scenario::Scenario Crossing(double x_m, double trigger_m, bool lingering, std::uint64_t seed = 1) {
  const std::string x = std::to_string(x_m);
  const std::string timing = lingering ? "[" + x + ", 1.75], [" + x + ", 1.85], [" + x + ", 8.8]], times_s: [0, 1.8, 5.8, 10.8]"
                                       : "[" + x + ", 8.8]], speed_mps: 1.4";
  return config::LoadScenarioFromString(testing::StraightRoadYaml(200.0, 180.0, 60.0, seed) +
                                            "moving_obstacles:\n  - {id: ped, kind: pedestrian, path: [[" + x + ", -0.8], " +
                                            timing + ", trigger: {within_m: " + std::to_string(trigger_m) + "}}\n",
                                        "crossing.yaml");
}

const control::ControllerConfig& Stack() {
  static const control::ControllerConfig cc = testing::ShippedController("autopath");
  return cc;
}

RunResult Drive(const scenario::Scenario& sc) { return testing::RunOnBicycle(sc, "autopath"); }

// The car's speed when the pedestrian started (the first tick they are seen moving), and the slowest
// after it until the car's rear axle is past the crossing at `crossing_x_m`.
struct Encounter {
  double speed_at_trigger_mps = -1.0;
  double slowest_after_mps = 1e9;
};
Encounter EncounterOf(const RunResult& r, double crossing_x_m) {
  Encounter e;
  for (const TickRecord& rec : r.log) {
    const bool started = std::any_of(rec.moving.begin(), rec.moving.end(), [](const Obstacle& o) { return o.velocity.norm() > 0.0; });
    if (started && e.speed_at_trigger_mps < 0.0) e.speed_at_trigger_mps = rec.measurement.speed_mps;
    if (e.speed_at_trigger_mps >= 0.0 && rec.measurement.pose.x_m < crossing_x_m) {
      e.slowest_after_mps = std::min(e.slowest_after_mps, rec.measurement.speed_mps);
    }
  }
  return e;
}

void Print(const char* name, const RunResult& r, double crossing_x_m) {
  const RunMetrics& m = r.metrics;
  const Encounter e = EncounterOf(r, crossing_x_m);
  std::printf("%s: %s, collisions %d, emergency stops %d, min moving clearance %.2f m, speed at trigger %.1f m/s, "
              "slowest after %.2f m/s, %.1f s\n",
              name, m.end_reason.c_str(), m.collisions, m.emergency_stops, m.min_moving_clearance_m, e.speed_at_trigger_mps,
              e.slowest_after_mps, m.sim_time_s);
}

// Started 40 m ahead of the car at cruise, lingering in its lane: the car yields at comfort (no
// emergency), the pedestrian crosses on, the car drives on to the goal.
TEST(MovingObstaclesClosedLoop, APedestrianStartedAtAComfortDistanceIsStoppedForAtComfort) {
  const RunResult r = Drive(Crossing(100.0, 40.0, true));
  Print("comfort", r, 100.0);
  const RunMetrics& m = r.metrics;
  EXPECT_TRUE(m.success()) << m.end_reason;
  EXPECT_EQ(m.collisions, 0);
  EXPECT_EQ(m.emergency_stops, 0);
  EXPECT_GT(m.min_moving_clearance_m, 0.5);
  const Encounter e = EncounterOf(r, 100.0);
  EXPECT_GT(e.speed_at_trigger_mps, 8.0);   // at cruise when the pedestrian starts
  EXPECT_LT(e.slowest_after_mps, 2.0);      // and it yielded (1.3 m/s: they leave its lane as it comes to a stop)
}

// Started 15 m ahead of the car at cruise, lingering in its lane: no comfort stop ends in time; the minimum-risk stop's
// emergency limits stop the car short of the pedestrian.
TEST(MovingObstaclesClosedLoop, APedestrianStartedTooCloseForComfortIsStoppedForInAnEmergencyStop) {
  const RunResult r = Drive(Crossing(100.0, 15.0, true));
  Print("emergency", r, 100.0);
  const RunMetrics& m = r.metrics;
  EXPECT_EQ(m.collisions, 0);
  EXPECT_GT(m.min_moving_clearance_m, 0.0);
  EXPECT_GE(m.emergency_stops, 1);
  const Encounter e = EncounterOf(r, 100.0);
  EXPECT_GT(e.speed_at_trigger_mps, 8.0);
  EXPECT_TRUE(m.reached_goal) << m.end_reason;   // it drives on once the pedestrian has crossed
}

// Started when the car is 90 m away, crossing at 1.4 m/s: the pedestrian has crossed (or nearly) when the car arrives; it
// passes or slows briefly, never stops, and no emergency.
TEST(MovingObstaclesClosedLoop, APedestrianCrossingFarAheadIsPassedOrSlowedForBriefly) {
  const RunResult r = Drive(Crossing(150.0, 90.0, false));
  Print("far ahead", r, 150.0);
  const RunMetrics& m = r.metrics;
  EXPECT_TRUE(m.success()) << m.end_reason;
  EXPECT_EQ(m.collisions, 0);
  EXPECT_EQ(m.emergency_stops, 0);
  const Encounter e = EncounterOf(r, 150.0);
  EXPECT_GT(e.slowest_after_mps, 2.0);
}

// The same scenario and seed give the same bits: the pedestrian's trajectory, what perception reports
// and the car's.
TEST(MovingObstaclesClosedLoop, TheSameSeedGivesTheSameBits) {
  const RunResult a = Drive(Crossing(100.0, 40.0, true, 3));
  const RunResult b = Drive(Crossing(100.0, 40.0, true, 3));
  ASSERT_EQ(a.log.size(), b.log.size());
  for (std::size_t i = 0; i < a.log.size(); ++i) {
    const TickRecord &p = a.log[i], &q = b.log[i];
    ASSERT_EQ(p.measurement.pose.x_m, q.measurement.pose.x_m) << i;
    ASSERT_EQ(p.measurement.pose.y_m, q.measurement.pose.y_m) << i;
    ASSERT_EQ(p.measurement.speed_mps, q.measurement.speed_mps) << i;
    ASSERT_EQ(p.command.accel_mps2, q.command.accel_mps2) << i;
    ASSERT_EQ(p.moving_clearance_m, q.moving_clearance_m) << i;
    ASSERT_EQ(p.moving.size(), q.moving.size()) << i;
    for (std::size_t k = 0; k < p.moving.size(); ++k) {
      ASSERT_EQ(p.moving[k].pose.x_m, q.moving[k].pose.x_m) << i;
      ASSERT_EQ(p.moving[k].pose.y_m, q.moving[k].pose.y_m) << i;
    }
  }
}

// On the MuJoCo Bolt the pedestrian is a kinematic body the car could touch (a contact would count):
// the comfort case again, no contact.
TEST(MovingObstaclesClosedLoop, OnMujocoThePedestrianIsStoppedForWithoutContact) {
  const World world(Crossing(100.0, 40.0, true));
  plant::MujocoPlant plant({}, world.scenario().obstacles, world.scenario().moving_obstacles);
  auto ctrl = control::MakeController(Stack());
  const RunResult r = RunClosedLoop(world.Setup(Stack(), &plant), plant, *ctrl);
  Print("mujoco comfort", r, 100.0);
  const RunMetrics& m = r.metrics;
  EXPECT_TRUE(m.success()) << m.end_reason;
  EXPECT_EQ(m.collisions, 0);
  EXPECT_EQ(plant.obstacle_contact_steps(), 0);
  // The kinematic body walked the same path: at the run's end it stands at the path's last waypoint.
  ASSERT_EQ(plant.model()->nmocap, 1);
  EXPECT_NEAR(plant.data()->mocap_pos[0], 100.0, 1e-9);
  EXPECT_NEAR(plant.data()->mocap_pos[1], 8.8, 1e-9);
  EXPECT_EQ(m.emergency_stops, 0);
  EXPECT_GT(m.min_moving_clearance_m, 0.5);
  EXPECT_LT(EncounterOf(r, 100.0).slowest_after_mps, 2.0);
}

}  // namespace
}  // namespace autopath::sim
