// CommonRoad scenarios in closed loop (issue 13, item 4): the tutorial on the MuJoCo Bolt (the parked
// vehicle passed, no contact, the goal region reached in its time window), each of the loading bay's 12
// planning problems tried on the bicycle plant (refused with the stated cause: the goals lie off the
// lanes, facing back towards them), and the hand-made 2018b sample (a lane change around the parked
// car into the goal rectangle, at standstill). About 15 s of CPU in all.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>

#include "config/controller_loader.h"
#include "config/scenario_loader.h"
#include "plant/bicycle_plant.h"
#include "plant/mujoco_plant.h"
#include "sim/runner.h"
#include "sim/world.h"

namespace autopath::sim {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

const std::string kRoot = AUTOPATH_SOURCE_DIR;
const std::string kShared = std::string(AUTOPATH_SHARED_DIR) + "/commonroad/";

struct Outcome {
  scenario::Scenario scenario;
  RunResult result;
};

Outcome RunProblem(const std::string& file, const std::string& problem, bool mujoco) {
  config::ScenarioOptions options;
  options.planning_problem = problem;
  Outcome o;
  o.scenario = config::LoadScenario(file, options);
  const control::ControllerConfig cc = config::LoadControllerConfig(kRoot + "/controllers/autopath.yaml");
  const World world(o.scenario);
  std::unique_ptr<plant::Plant> plant;
  if (mujoco) {
    plant = std::make_unique<plant::MujocoPlant>(plant::MujocoPlantConfig{}, o.scenario.obstacles);
  } else {
    plant = std::make_unique<plant::BicyclePlant>();
  }
  auto controller = control::MakeController(cc);
  o.result = RunClosedLoop(world.Setup(cc, plant.get()), *plant, *controller);
  return o;
}

TEST(CommonRoadClosedLoop, TheTutorialPassesTheParkedVehicleOnMujoco) {
  const Outcome o = RunProblem(kShared + "ZAM_Tutorial-1_2_T-1.xml", "100", true);
  const RunMetrics& m = o.result.metrics;
  EXPECT_TRUE(m.success()) << m.end_reason;
  EXPECT_EQ(m.end_reason, "goal reached");
  EXPECT_EQ(m.collisions, 0);
  EXPECT_EQ(m.contact_clearance_disagreements, 0);
  EXPECT_GT(m.min_obstacle_distance_m, 1.0);
  EXPECT_EQ(m.max_road_departure_m, 0.0);
  EXPECT_EQ(m.emergency_stops, 0);
  // In lanelet 1 from 3.5 s, the first moment the goal's time window allows, well past the parked car.
  EXPECT_NEAR(m.sim_time_s, 3.5, 1e-9);
  const plant::Measurement& last = o.result.log.back().measurement;
  EXPECT_GT(last.pose.x_m - 4.306, 30.0 + 2.25);   // the rear bumper beyond the parked car's front
  EXPECT_NEAR(last.pose.y_m, 0.0, 0.3);
  EXPECT_EQ(m.planning_problem, "100");
  EXPECT_THAT(m.ignored_dynamic_obstacles, ElementsAre("42", "44"));
  std::printf("tutorial (MuJoCo): %s at %.2f s, x %.1f m, min clearance %.2f m, %d collisions\n", m.end_reason.c_str(),
              m.sim_time_s, last.pose.x_m, m.min_obstacle_distance_m, m.collisions);
}

TEST(CommonRoadClosedLoop, EveryLoadingBayProblemIsTriedAndRefusedWithItsCause) {
  std::printf("%-8s %-9s %7s %10s  %s\n", "problem", "outcome", "time_s", "clearance", "cause");
  for (int id = 100; id <= 111; ++id) {
    const Outcome o = RunProblem(kShared + "ZAM_Loading_Bay-1_1_T.xml", std::to_string(id), false);
    const RunMetrics& m = o.result.metrics;
    EXPECT_FALSE(m.reached_goal) << id;
    EXPECT_EQ(m.collisions, 0) << id;
    EXPECT_EQ(m.max_road_departure_m, 0.0) << id;
    // The planner refuses the destination (its message names the goal); the note says why no lane point
    // can serve it.
    EXPECT_THAT(m.end_reason, HasSubstr("stopped: controller failed")) << id;
    EXPECT_THAT(m.end_reason, HasSubstr("goal")) << id;
    ASSERT_EQ(m.notes.size(), 1u) << id;
    EXPECT_THAT(m.notes.front(), HasSubstr("no car-lane map point puts the car's centre in the goal area")) << id;
    std::printf("%-8d %-9s %7.1f %10.2f  %s | %s\n", id, m.reached_goal ? "solved" : "refused", m.sim_time_s,
                m.min_obstacle_distance_m, m.end_reason.c_str(), m.notes.front().c_str());
  }
}

TEST(CommonRoad2018bClosedLoop, ChangesLanesAroundTheParkedCarAndStopsInTheGoalRectangle) {
  const Outcome o = RunProblem(kRoot + "/tests/data/commonroad/autopath_2018b.xml", "100", false);
  const RunMetrics& m = o.result.metrics;
  EXPECT_TRUE(m.success()) << m.end_reason;
  EXPECT_EQ(m.collisions, 0);
  EXPECT_GT(m.min_obstacle_distance_m, 0.3);
  const plant::Measurement& last = o.result.log.back().measurement;
  EXPECT_LE(last.speed_mps, 2.0 + scenario::kStandstillSlack_mps);
  const Vec2 centre = last.pose.Transform(VehicleParams{}.rear_axle_to_centre_m(), 0.0);
  EXPECT_TRUE(o.scenario.goal.region.front().areas.front().Contains(centre));
  double max_y = -1e9;
  for (const TickRecord& t : o.result.log) max_y = std::max(max_y, t.measurement.pose.y_m);
  EXPECT_GT(max_y, 2.5);   // it went into the left lane to pass lanelet 1's parked car
}

}  // namespace
}  // namespace autopath::sim
