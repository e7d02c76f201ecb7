// Traffic lights in closed loop (issue 16, item 1): the aUToPath stack (controllers/autopath.yaml) on the
// dynamic bicycle model, and once on the MuJoCo Bolt, at a light on a straight road whose stop line
// crosses lane 0 at x = 80 m (its pole at (84, -3), beside the road). The stack sees the light only
// through perception; the metrics judge its crossings against the true phase.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "../support/closed_loop.h"
#include "../support/straight_road.h"
#include "config/scenario_loader.h"
#include "sim/runner.h"
#include "sim/world.h"

namespace autopath::sim {
namespace {

constexpr double kLine_m = 80.0;

// `phases` and `offset` are the light's; no light when `phases` is empty; `extra` more YAML.
scenario::Scenario Road(const std::string& phases, double offset_s, const std::string& extra = "") {
  std::string text = testing::StraightRoadYaml(200.0, 170.0, 60.0, 1);
  if (!phases.empty()) {
    text += "traffic_lights:\n  - {id: main, x_m: 84.0, y_m: -3.0, stop_line: [[80.0, 0.0], [80.0, 3.5]], phases: " + phases +
            ", offset_s: " + std::to_string(offset_s) + "}\n";
  }
  return config::LoadScenarioFromString(text + extra, "traffic_light_road.yaml");
}

RunResult Drive(const scenario::Scenario& sc, const std::string& controller = "autopath") {
  return testing::RunOnBicycle(sc, controller);
}

double Bumper(const TickRecord& r) { return r.measurement.pose.Transform(VehicleParams{}.rear_axle_to_front_m(), 0.0).x(); }

// The first tick at or after `t_s`.
const TickRecord& At(const RunResult& r, double t_s) {
  return *std::find_if(r.log.begin(), r.log.end(), [&](const TickRecord& rec) { return rec.t_s >= t_s - 1e-9; });
}

// The first tick whose bumper is at or past `x_m`.
const TickRecord& Reaching(const RunResult& r, double x_m) {
  const auto it = std::find_if(r.log.begin(), r.log.end(), [&](const TickRecord& rec) { return Bumper(rec) >= x_m; });
  return it == r.log.end() ? r.log.back() : *it;
}

// Red for the first 30 s, then green: the car stops with its bumper behind the line, stands, and goes on
// green to the goal, with no red-light violation.
void ExpectStopsOnRedAndGoesOnGreen(const RunResult& r) {
  const RunMetrics& m = r.metrics;
  EXPECT_TRUE(m.success()) << m.end_reason;
  EXPECT_EQ(m.red_light_violations, 0);
  const TickRecord& waiting = At(r, 29.0);
  EXPECT_LT(std::abs(waiting.measurement.speed_mps), 0.05);
  EXPECT_LT(Bumper(waiting), kLine_m);
  EXPECT_GT(Bumper(waiting), kLine_m - 3.0);   // at the line, not short of it
  for (const TickRecord& rec : r.log) {
    if (rec.t_s < 30.0) {
      EXPECT_LT(Bumper(rec), kLine_m) << "at " << rec.t_s << " s";
    }
  }
  std::printf("red: stopped %.2f m before the line, goal at %.1f s\n", kLine_m - Bumper(waiting), m.sim_time_s);
}

TEST(TrafficLightsClosedLoop, ARedLightIsStoppedAtAndLeftOnGreen) {
  ExpectStopsOnRedAndGoesOnGreen(Drive(Road("{red_s: 30.0, yellow_s: 4.0, green_s: 100.0}", 0.0)));
}

TEST(TrafficLightsClosedLoop, TheLatticePursuitStackStopsAtRedToo) {
  ExpectStopsOnRedAndGoesOnGreen(Drive(Road("{red_s: 30.0, yellow_s: 4.0, green_s: 100.0}", 0.0), "lattice_pursuit"));
}

// The lane follower (pure pursuit along the lane, without the stop governor) obeys no light: it crosses
// on red, the metric counts the crossing once, and the run is no success although it reaches the goal.
TEST(TrafficLightsClosedLoop, CrossingOnRedIsAViolation) {
  const RunResult r = Drive(Road("{red_s: 100.0, yellow_s: 4.0, green_s: 20.0}", 0.0), "lane_follower");
  EXPECT_EQ(r.metrics.red_light_violations, 1);
  EXPECT_TRUE(r.metrics.reached_goal) << r.metrics.end_reason;
  EXPECT_FALSE(r.metrics.success());
}

// Green all the way: the light changes nothing, the run is the same bits as with no light.
TEST(TrafficLightsClosedLoop, AGreenLightIsPassedWithoutSlowing) {
  const RunResult clean = Drive(Road("", 0.0));
  const RunResult green = Drive(Road("{red_s: 10.0, yellow_s: 4.0, green_s: 100.0}", 10.0));
  ASSERT_TRUE(clean.metrics.success()) << clean.metrics.end_reason;
  EXPECT_TRUE(green.metrics.success()) << green.metrics.end_reason;
  EXPECT_TRUE(std::any_of(green.log.begin(), green.log.end(), [](const TickRecord& rec) { return !rec.lights.empty(); }));
  ASSERT_EQ(green.log.size(), clean.log.size());
  for (std::size_t i = 0; i < clean.log.size(); ++i) {
    ASSERT_EQ(green.log[i].measurement.speed_mps, clean.log[i].measurement.speed_mps) << "at " << clean.log[i].t_s << " s";
  }
}

// The yellow starts when the bumper is `to_line_m` before the line in the run without a light.
RunResult YellowAt(const RunResult& clean, double to_line_m) {
  const double t = Reaching(clean, kLine_m - to_line_m).t_s;
  // Red 30, green 100, yellow 4: the yellow starts at cycle time 130, so at t with offset 130 - t.
  return Drive(Road("{red_s: 30.0, yellow_s: 4.0, green_s: 100.0}", 130.0 - t));
}

TEST(TrafficLightsClosedLoop, AYellowTooCloseToStopForIsPassed) {
  const RunResult clean = Drive(Road("", 0.0));
  const TickRecord& there = Reaching(clean, kLine_m - 8.0);
  // Table II braking from the cruise speed needs far more than 8 m.
  ASSERT_GT(BrakingDistance(there.measurement.speed_mps, 0.0, {3.0, 0.9}), 16.0);
  const RunResult r = YellowAt(clean, 8.0);
  EXPECT_TRUE(r.metrics.success()) << r.metrics.end_reason;
  EXPECT_EQ(r.metrics.red_light_violations, 0);
  const double t0 = there.t_s, t1 = Reaching(clean, kLine_m + 10.0).t_s;
  for (const TickRecord& rec : r.log) {
    if (rec.t_s >= t0 && rec.t_s <= t1) {
      EXPECT_GT(rec.measurement.speed_mps, 0.9 * there.measurement.speed_mps) << rec.t_s;
    }
  }
}

TEST(TrafficLightsClosedLoop, AYellowFarEnoughAheadIsStoppedFor) {
  const RunResult clean = Drive(Road("", 0.0));
  const RunResult r = YellowAt(clean, 45.0);
  EXPECT_EQ(r.metrics.red_light_violations, 0);
  const double yellow_t = Reaching(clean, kLine_m - 45.0).t_s;
  const TickRecord& red = At(r, yellow_t + 4.0 + 10.0);   // 10 s into the red
  EXPECT_LT(std::abs(red.measurement.speed_mps), 0.05);
  EXPECT_LT(Bumper(red), kLine_m);
  EXPECT_TRUE(r.metrics.limit_violations.empty());
}

// The light behind a parked van beside the road is seen only once the sight line clears the van (the
// sensor at x = 63.9 m: perception's test), not from the cone's range.
TEST(TrafficLightsClosedLoop, ALightBehindAParkedVanIsNotSeenUntilInView) {
  const std::string van = "obstacles:\n  - {id: van, kind: parked_car, x_m: 70.0, y_m: -1.5, length_m: 6.0, width_m: 2.2, height_m: 2.6}\n";
  const std::string green = "{red_s: 10.0, yellow_s: 4.0, green_s: 100.0}";
  auto first_seen = [](const RunResult& r) {
    const auto it = std::find_if(r.log.begin(), r.log.end(), [](const TickRecord& rec) { return !rec.lights.empty(); });
    return it == r.log.end() ? 1e9 : perception::SensorPose(it->measurement.pose, {}).x_m;
  };
  const RunResult open = Drive(Road(green, 10.0));
  const RunResult hidden = Drive(Road(green, 10.0, van));
  EXPECT_LT(first_seen(open), 46.0);
  EXPECT_GT(first_seen(hidden), 63.0);
  EXPECT_LT(first_seen(hidden), 66.0);
  EXPECT_TRUE(hidden.metrics.success()) << hidden.metrics.end_reason;
}

// One run on the MuJoCo Bolt, as the program builds it (the plant draws the light's lamps).
TEST(TrafficLightsClosedLoop, ARedLightIsStoppedAtOnMujoco) {
  ExpectStopsOnRedAndGoesOnGreen(testing::RunOnMujoco(Road("{red_s: 30.0, yellow_s: 4.0, green_s: 100.0}", 0.0), "autopath"));
}

}  // namespace
}  // namespace autopath::sim
